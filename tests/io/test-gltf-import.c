/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of glTF import: the shared sample files play as the spec's interpolation of their own
 * data (evaluated by gltf-reference.c), nodes and animations come in as bones and clips, and
 * every file of the malformed corpus fails with its located error. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gltf-reference.h"
#include "gltf.h"
#include "sample.h"
#include "test-gltf.h"

static BDocument *
load_string (const char *path, const char *json, GString *notes)
{
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_gltf_load_data_with_notes (path, json, strlen (json), notes, &error);
  g_assert_no_error (error);
  return doc;
}

/* Pose of every bone named like a node matches the reference evaluation at the keys and at
 * points between them. */
static void
check_against_reference (const char *path)
{
  g_autoptr (GString) notes = g_string_new (NULL);
  g_autofree char *data = NULL, *message = NULL;
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL;
  g_autoptr (RefGltf) ref = ref_gltf_load (path, &message);
  gsize length;
  guint checked = 0;

  g_assert_nonnull (ref);
  g_assert_true (g_file_get_contents (path, &data, &length, &error));
  doc = b_gltf_load_data_with_notes (path, data, length, notes, &error);
  g_assert_no_error (error);
  g_test_message ("%s: %u bones, %u clips; notes: %s", path, b_skeleton_n_bones (doc->skeleton),
                  b_document_n_clips (doc), notes->str);
  g_assert_cmpuint (b_document_n_clips (doc), ==, MAX (ref_gltf_n_animations (ref), 1));
  for (int a = 0; a < ref_gltf_n_animations (ref); a++)
    {
      const BClip *clip = b_document_clip (doc, a);
      g_autoptr (GArray) times = ref_gltf_times (ref, a);
      g_autoptr (BPose) pose = b_pose_new (b_skeleton_n_bones (doc->skeleton));
      double last = g_array_index (times, double, times->len - 1);

      g_assert_cmpfloat (clip->duration, ==, last);
      for (guint k = 0; k + 1 < times->len; k++)
        for (int f = 0; f < 4; f++)
          {
            double t0 = g_array_index (times, double, k), t1 = g_array_index (times, double, k + 1);
            double t = t0 + (t1 - t0) * f / 4.0;
            b_sample_clip (doc->skeleton, clip, t, -1, NULL, pose);
            for (int node = 0; node < ref_gltf_n_nodes (ref); node++)
              {
                g_autofree char *fallback = g_strdup_printf ("node %d", node);
                const char *name = ref_gltf_node_name (ref, node);
                int bone = b_skeleton_find (doc->skeleton, name != NULL ? name : fallback);
                double tr[3], q[4], s[3];
                const BTransform *x;

                if (bone < 0)
                  {
                    g_assert_false (ref_gltf_animates (ref, a, node, "rotation"));
                    g_assert_false (ref_gltf_animates (ref, a, node, "translation"));
                    continue;
                  }
                x = &pose->local[bone];
                ref_gltf_evaluate (ref, a, node, t, tr, q, s);
                g_assert_cmpfloat (b_quat_angle_between (x->rotation,
                                                         b_quat (q[0], q[1], q[2], q[3])),
                                   <, 1e-7);
                g_assert_cmpfloat (fabs (x->translation.x - tr[0]), <, 1e-9 * (1 + fabs (tr[0])));
                g_assert_cmpfloat (fabs (x->translation.y - tr[1]), <, 1e-9 * (1 + fabs (tr[1])));
                g_assert_cmpfloat (fabs (x->translation.z - tr[2]), <, 1e-9 * (1 + fabs (tr[2])));
                g_assert_cmpfloat (fabs (x->scale.x - s[0]), <, 1e-9 * (1 + fabs (s[0])));
                g_assert_cmpfloat (fabs (x->scale.y - s[1]), <, 1e-9 * (1 + fabs (s[1])));
                g_assert_cmpfloat (fabs (x->scale.z - s[2]), <, 1e-9 * (1 + fabs (s[2])));
                checked++;
              }
          }
    }
  g_assert_cmpuint (checked, >, 0);
}

static void
test_import_shared (void)
{
  g_autofree char *dir = g_build_filename (g_getenv ("BROOME_SHARED_DATA"), "gltf", NULL);
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  const char *name;
  guint n = 0;

  g_assert_nonnull (d);
  while ((name = g_dir_read_name (d)) != NULL)
    if (g_str_has_suffix (name, ".glb") || g_str_has_suffix (name, ".gltf"))
      {
        g_autofree char *path = g_build_filename (dir, name, NULL);
        check_against_reference (path);
        n++;
      }
  g_assert_cmpuint (n, >=, 2);
}

/* A glTF text around a buffer of floats and shorts, for hand-made cases. */
typedef struct
{
  GByteArray *bin;
  GString *views, *accessors;
  int n;
} Builder;

static int
add_data (Builder *b, const void *data, gsize size, int ctype, guint count, const char *type,
          gboolean normalized)
{
  static const guint8 zeros[4] = { 0 };
  g_string_append_printf (b->views, "%s{\"buffer\": 0, \"byteOffset\": %u, \"byteLength\": %u}",
                          b->n ? ", " : "", b->bin->len, (guint) size);
  g_string_append_printf (b->accessors,
                          "%s{\"bufferView\": %d, \"componentType\": %d, \"count\": %u, "
                          "\"type\": \"%s\"%s}",
                          b->n ? ", " : "", b->n, ctype, count, type,
                          normalized ? ", \"normalized\": true" : "");
  g_byte_array_append (b->bin, data, size);
  g_byte_array_append (b->bin, zeros, (4 - b->bin->len % 4) % 4);
  return b->n++;
}

static int
add_floats (Builder *b, const float *v, guint count, const char *type)
{
  guint n = strcmp (type, "SCALAR") == 0 ? 1 : strcmp (type, "VEC3") == 0 ? 3 : 4;
  return add_data (b, v, sizeof (float) * count * n, 5126, count, type, FALSE);
}

static char *
finish (Builder *b, const char *uri, const char *rest)
{
  g_autofree char *b64 = g_base64_encode (b->bin->data, b->bin->len);
  g_autofree char *data_uri = g_strconcat ("data:application/octet-stream;base64,", b64, NULL);
  char *json = g_strdup_printf ("{\"asset\": {\"version\": \"2.0\"}, "
                                "\"buffers\": [{\"byteLength\": "
                                "%u, \"uri\": \"%s\"}], \"bufferViews\": [%s], \"accessors\": "
                                "[%s], %s}",
                                b->bin->len, uri ? uri : data_uri, b->views->str,
                                b->accessors->str, rest);
  return json;
}

static void
builder_clear (Builder *b)
{
  g_byte_array_unref (b->bin);
  g_string_free (b->views, TRUE);
  g_string_free (b->accessors, TRUE);
}

static void
assert_rest (const BDocument *doc, const char *name, int parent_index, BVec3 t, BQuat q, BVec3 s)
{
  int i = b_skeleton_find (doc->skeleton, name);
  const BBone *bone;

  g_assert_cmpint (i, >=, 0);
  bone = b_skeleton_bone (doc->skeleton, i);
  g_assert_cmpint (bone->parent, ==, parent_index);
  g_assert_cmpfloat (b_vec3_length (b_vec3_sub (bone->rest_translation, t)), <, 1e-12);
  g_assert_cmpfloat (b_quat_angle_between (bone->rest_rotation, q), <, 1e-7);
  g_assert_cmpfloat (b_vec3_length (b_vec3_sub (bone->rest_scale, s)), <, 1e-12);
}

static void
test_import_structure (void)
{
  Builder b = { g_byte_array_new (), g_string_new (NULL), g_string_new (NULL), 0 };
  static const float times[] = { 0, 1.0f / 24, 2.0f / 24, 3.0f / 24 };
  /* q, then -q2 and q3 in the other hemisphere: the import flips them, playing the same. */
  static const float quats[] = { 0, 0, 0, 1, 0, -0.258819f, 0, -0.9659258f,
                                 0, 0.5f, 0, 0.8660254f, 0.5f, 0, 0, -0.8660254f };
  static const float steps[] = { 0, 1, 0, 2, 1, 0, 3, 3, 3, 0, 0, 4 };
  static const float cubic[] = { 0, 0, 0, 1, 1, 1, 1, 0, 0,  0, 0, 0, 2, 2, 2, 0, 0, 0 };
  static const float two[] = { 0, 0.5f };
  static const gint16 shorts[] = { 0, 0, 0, 32767, 0, 23170, 0, 23170 };
  static const float weights[] = { 0, 1 };
  g_autoptr (GString) notes = g_string_new (NULL);
  g_autoptr (BDocument) doc = NULL;
  g_autofree char *json = NULL;
  g_autoptr (BPose) pose = NULL;
  int a_t, a_q, a_steps, a_two, a_cubic, a_short, a_w;
  const BClip *walk;
  const BTrack *track;

  a_t = add_floats (&b, times, 4, "SCALAR");
  a_q = add_floats (&b, quats, 4, "VEC4");
  a_steps = add_floats (&b, steps, 4, "VEC3");
  a_two = add_floats (&b, two, 2, "SCALAR");
  a_cubic = add_floats (&b, cubic, 6, "VEC3");
  a_short = add_data (&b, shorts, sizeof shorts, 5122, 2, "VEC4", TRUE);
  a_w = add_data (&b, weights, sizeof weights, 5126, 2, "SCALAR", FALSE);
  {
    g_autofree char *rest = g_strdup_printf (
      "\"nodes\": ["
      /* 0: 90 degrees about z, scale 2, at (1, 2, 3), as a column-major matrix */
      "{\"name\": \"hips\", \"children\": [1, 2], \"matrix\": [0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2,"
      " 0, 1, 2, 3, 1]},"
      "{\"name\": \"a\", \"translation\": [0, 1, 0]},"
      "{\"name\": \"a\", \"children\": [3]},"
      "{\"rotation\": [0, 0, 0.7071068, 0.7071068]},"
      "{\"name\": \"mesh only\", \"mesh\": 0},"
      "{\"name\": \"camera\", \"camera\": 0, \"children\": [6]},"
      "{\"name\": \"under camera\", \"translation\": [0, 0, 5]}],"
      "\"animations\": ["
      "{\"name\": \"walk\", \"channels\": ["
      "{\"sampler\": 0, \"target\": {\"node\": 3, \"path\": \"rotation\"}},"
      "{\"sampler\": 1, \"target\": {\"node\": 1, \"path\": \"translation\"}},"
      "{\"sampler\": 2, \"target\": {\"node\": 4, \"path\": \"weights\"}}],"
      "\"samplers\": [{\"input\": %d, \"output\": %d}, "
      "{\"input\": %d, \"output\": %d, \"interpolation\": \"STEP\"}, "
      "{\"input\": %d, \"output\": %d}]},"
      "{\"channels\": ["
      "{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": \"scale\"}},"
      "{\"sampler\": 1, \"target\": {\"node\": 2, \"path\": \"rotation\"}}],"
      "\"samplers\": [{\"input\": %d, \"output\": %d, \"interpolation\": \"CUBICSPLINE\"},"
      "{\"input\": %d, \"output\": %d}]},"
      "{\"name\": \"walk\", \"channels\": ["
      "{\"sampler\": 0, \"target\": {\"node\": 6, \"path\": \"translation\"}}],"
      "\"samplers\": [{\"input\": %d, \"output\": %d, \"interpolation\": \"STEP\"}]}]",
      a_t, a_q, a_t, a_steps, a_two, a_w, a_two, a_cubic, a_two, a_short, a_t, a_steps);
    json = finish (&b, NULL, rest);
  }
  doc = load_string ("structure.gltf", json, notes);
  g_test_message ("notes: %s", notes->str);
  g_assert_nonnull (strstr (notes->str, "“weights” channel ignored"));
  g_assert_nonnull (strstr (notes->str, "1 mesh, camera or light node"));

  /* Bones: every node but the mesh; names made unique; hierarchy and rest as written. */
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, 6);
  g_assert_cmpint (b_skeleton_find (doc->skeleton, "mesh only"), ==, -1);
  assert_rest (doc, "hips", -1, b_vec3 (1, 2, 3), b_quat (0, 0, sin (G_PI / 4), cos (G_PI / 4)),
               b_vec3 (2, 2, 2));
  assert_rest (doc, "a", 0, b_vec3 (0, 1, 0), b_quat_identity (), b_vec3 (1, 1, 1));
  assert_rest (doc, "a.001", 0, b_vec3 (0, 0, 0), b_quat_identity (), b_vec3 (1, 1, 1));
  assert_rest (doc, "node 3", b_skeleton_find (doc->skeleton, "a.001"), b_vec3 (0, 0, 0),
               b_quat (0, 0, 0.7071068, 0.7071068), b_vec3 (1, 1, 1));
  assert_rest (doc, "under camera", b_skeleton_find (doc->skeleton, "camera"), b_vec3 (0, 0, 5),
               b_quat_identity (), b_vec3 (1, 1, 1));

  /* Clips: named, unique, key rate from the spacing, duration the last time. */
  g_assert_cmpuint (b_document_n_clips (doc), ==, 3);
  walk = b_document_clip (doc, 0);
  g_assert_cmpstr (walk->name, ==, "walk");
  g_assert_cmpstr (b_document_clip (doc, 1)->name, ==, "animation 2");
  g_assert_cmpstr (b_document_clip (doc, 2)->name, ==, "walk.001");
  g_assert_cmpfloat (walk->key_rate, ==, 24);
  g_assert_cmpfloat (walk->duration, ==, (double) (3.0f / 24));
  g_assert_cmpfloat (b_document_clip (doc, 1)->duration, ==, 0.5);

  /* Rotation keys sign-continuous, and still playing the spec's shortest-path slerp. */
  track = b_clip_track (walk, b_skeleton_find (doc->skeleton, "node 3"), B_TRACK_ROTATION);
  g_assert_cmpuint (b_track_n_keys (track), ==, 4);
  for (guint k = 1; k < 4; k++)
    g_assert_cmpfloat (b_quat_dot (b_track_key (track, k - 1)->value.q,
                                   b_track_key (track, k)->value.q), >=, 0);
  pose = b_pose_new (b_skeleton_n_bones (doc->skeleton));
  b_sample_clip (doc->skeleton, walk, 0.5f / 24, -1, NULL, pose);
  g_assert_cmpfloat (fabs (b_quat_angle_between (
                       pose->local[b_skeleton_find (doc->skeleton, "node 3")].rotation,
                       b_quat_identity ()) - G_PI / 12),
                     <, 1e-6);

  /* STEP translation holds. */
  b_sample_clip (doc->skeleton, walk, 1.9f / 24, -1, NULL, pose);
  g_assert_cmpfloat (pose->local[b_skeleton_find (doc->skeleton, "a")].translation.x, ==, 2);

  /* CUBICSPLINE scale: explicit tangents per second; between keys the Hermite curve. */
  {
    const BClip *c = b_document_clip (doc, 1);
    const BTrack *s = b_clip_track (c, 0, B_TRACK_SCALE);
    double u = 0.5, h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    double h01 = -2 * u * u * u + 3 * u * u;
    g_assert_true (b_track_key (s, 0)->has_tangents);
    g_assert_cmpfloat (b_track_key (s, 0)->out_tangent.x, ==, 1);
    g_assert_cmpint (b_track_key (s, 0)->interp, ==, B_INTERP_CUBIC);
    b_sample_clip (doc->skeleton, c, 0.25, -1, NULL, pose);
    g_assert_cmpfloat_with_epsilon (pose->local[0].scale.x, h00 * 1 + h10 * 0.5 * 1 + h01 * 2,
                                    1e-12);
    /* normalized SHORT rotation */
    b_sample_clip (doc->skeleton, c, 0.5, -1, NULL, pose);
    g_assert_cmpfloat (b_quat_angle_between (pose->local[b_skeleton_find (doc->skeleton,
                                                                          "a.001")].rotation,
                                             b_quat (0, sin (G_PI / 4), 0, cos (G_PI / 4))),
                       <, 1e-4);
  }
  builder_clear (&b);
}

static void
test_import_rest_only (void)
{
  g_autoptr (BDocument) doc = load_string (
    "rest.gltf",
    "{\"asset\": {\"version\": \"2.0\"}, \"scene\": 0, \"scenes\": [{\"nodes\": [0]}], "
    "\"nodes\": [{\"name\": \"only\", \"scale\": [1, 2, 3]}]}",
    NULL);
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, 1);
  g_assert_cmpuint (b_document_n_clips (doc), ==, 1);
  g_assert_cmpstr (b_document_clip (doc, 0)->name, ==, "rest");
  g_assert_cmpfloat (b_document_clip (doc, 0)->duration, ==, 1);
  g_assert_cmpfloat (b_skeleton_bone (doc->skeleton, 0)->rest_scale.z, ==, 3);
}

/* An external .bin with an escaped name, and a sparse accessor. */
static void
test_import_external (void)
{
  Builder b = { g_byte_array_new (), g_string_new (NULL), g_string_new (NULL), 0 };
  static const float times[] = { 0, 1, 2 };
  static const float moves[] = { 0, 0, 0, 1, 1, 1, 2, 2, 2 };
  static const guint16 index[] = { 1, 0 };
  static const float replaced[] = { 5, 6, 7 };
  g_autofree char *dir = test_tmp_dir ();
  g_autofree char *bin = g_build_filename (dir, "my data.bin", NULL);
  g_autofree char *path = g_build_filename (dir, "ext.gltf", NULL);
  g_autofree char *json = NULL;
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL;
  const BTrack *track;
  int a_t, a_v;

  a_t = add_floats (&b, times, 3, "SCALAR");
  a_v = add_floats (&b, moves, 3, "VEC3");
  add_data (&b, index, sizeof index, 5123, 1, "SCALAR", FALSE);
  add_floats (&b, replaced, 1, "VEC3");
  {
    g_autofree char *rest = g_strdup_printf (
      "\"nodes\": [{\"name\": \"n\"}], \"animations\": [{\"channels\": [{\"sampler\": 0, "
      "\"target\": {\"node\": 0, \"path\": \"translation\"}}], \"samplers\": [{\"input\": %d, "
      "\"output\": %d}]}]",
      a_t, a_v);
    json = finish (&b, "my%20data.bin", rest);
  }
  /* The sparse part replaces element 1 with (5, 6, 7), from views 2 and 3. */
  {
    g_autofree char *from = g_strdup_printf ("\"count\": 3, \"type\": \"VEC3\"}");
    char *at = strstr (strstr (json, "\"accessors\""), "\"bufferView\": 1");
    g_autoptr (GString) s = g_string_new (NULL);
    char *end = strstr (at, from);
    g_assert_nonnull (end);
    g_string_append_len (s, json, end - json);
    g_string_append (s, "\"count\": 3, \"type\": \"VEC3\", \"sparse\": {\"count\": 1, \"indices\": "
                        "{\"bufferView\": 2, \"componentType\": 5123}, \"values\": "
                        "{\"bufferView\": 3}}}");
    g_string_append (s, end + strlen (from));
    g_free (json);
    json = g_string_free (g_steal_pointer (&s), FALSE);
  }
  g_assert_true (g_file_set_contents (bin, (const char *) b.bin->data, b.bin->len, &error));
  g_assert_true (g_file_set_contents (path, json, -1, &error));
  doc = b_gltf_load_data (path, json, strlen (json), &error);
  g_assert_no_error (error);
  track = b_clip_track (b_document_clip (doc, 0), 0, B_TRACK_TRANSLATION);
  g_assert_cmpuint (b_track_n_keys (track), ==, 3);
  g_assert_cmpfloat (b_track_key (track, 1)->value.v.x, ==, 5);
  g_assert_cmpfloat (b_track_key (track, 1)->value.v.z, ==, 7);
  g_assert_cmpfloat (b_track_key (track, 2)->value.v.y, ==, 2);
  builder_clear (&b);
  test_tmp_remove (dir);
}

static void
test_import_corpus (void)
{
  g_autofree char *dir = g_test_build_filename (G_TEST_DIST, "io", "data", "gltf-bad", NULL);
  g_autofree char *manifest_path = g_build_filename (dir, "MANIFEST", NULL);
  g_autofree char *manifest = NULL;
  g_auto (GStrv) lines = NULL;
  static const char *const codes[] = { "PARSE", "INVALID", "UNSUPPORTED", "LIMIT" };
  static const BIoError values[] = { B_IO_ERROR_PARSE, B_IO_ERROR_INVALID,
                                     B_IO_ERROR_UNSUPPORTED, B_IO_ERROR_LIMIT };
  guint n = 0;

  g_assert_true (g_file_get_contents (manifest_path, &manifest, NULL, NULL));
  lines = g_strsplit (manifest, "\n", -1);
  for (guint i = 0; lines[i] != NULL; i++)
    {
      g_auto (GStrv) f = NULL;
      g_autofree char *path = NULL, *data = NULL, *prefix = NULL;
      g_autoptr (GError) error = NULL;
      g_autoptr (BDocument) doc = NULL;
      gsize length;
      int code = -1;

      if (lines[i][0] == '#' || lines[i][0] == '\0')
        continue;
      f = g_strsplit (lines[i], "\t", 3);
      g_assert_cmpuint (g_strv_length (f), ==, 3);
      for (guint c = 0; c < G_N_ELEMENTS (codes); c++)
        if (strcmp (f[1], codes[c]) == 0)
          code = values[c];
      g_assert_cmpint (code, >=, 0);
      path = g_build_filename (dir, f[0], NULL);
      g_assert_true (g_file_get_contents (path, &data, &length, NULL));
      doc = b_gltf_load_data (path, data, length, &error);
      g_assert_null (doc);
      g_assert_nonnull (error);
      g_test_message ("%s", error->message);
      if (!g_error_matches (error, B_IO_ERROR, code) || strstr (error->message, f[2]) == NULL)
        g_error ("%s: expected %s error containing “%s”, got: %s", f[0], f[1], f[2],
                 error->message);
      /* Located: the file, then line:column of the JSON value, or the GLB part. */
      prefix = g_strconcat (path, ":", NULL);
      g_assert_true (g_str_has_prefix (error->message, prefix));
      if (f[2][0] == '/' || strcmp (f[1], "PARSE") == 0 || strcmp (f[1], "LIMIT") == 0)
        {
          const char *p = error->message + strlen (prefix);
          if (!g_str_has_prefix (p, " GLB") && !g_str_has_prefix (p, " not a binary"))
            {
              guint line = 0, col = 0;
              g_assert_cmpint (sscanf (p, "%u:%u:", &line, &col), ==, 2);
              g_assert_cmpuint (line, >=, 1);
              g_assert_cmpuint (col, >=, 1);
            }
        }
      n++;
    }
  g_assert_cmpuint (n, >=, 20);
}

void
test_gltf_import_register (void)
{
  g_test_add_func ("/io/gltf/import/shared", test_import_shared);
  g_test_add_func ("/io/gltf/import/structure", test_import_structure);
  g_test_add_func ("/io/gltf/import/rest-only", test_import_rest_only);
  g_test_add_func ("/io/gltf/import/external", test_import_external);
  g_test_add_func ("/io/gltf/import/corpus", test_import_corpus);
}
