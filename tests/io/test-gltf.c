/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of glTF export: every interpolation written as the sampler that plays it, export ->
 * import giving back b_sample_clip's poses, options (scale, one clip, cancel, progress), and
 * the Khronos glTF-Validator's verdict on every export of the demo and the shared BVH files. */
#include <cjson/cJSON.h>
#include <glib/gstdio.h>
#include <locale.h>
#include <math.h>
#include <string.h>

#include "bvh.h"
#include "demo.h"
#include "gltf-private.h"
#include "gltf-reference.h"
#include "gltf.h"
#include "sample.h"
#include "test-gltf.h"

/* Float32 keeps 24 bits: values and times written as float32 give poses this close, with
 * room for the time rounding (a key moves by up to 1.2e-7 relative). */
#define FLOAT_ANGLE 2e-5
#define FLOAT_RELATIVE 2e-6
/* Baked parts are refined until the chord's midpoint is within the bake tolerance; between
 * the checked points the error stays within a small multiple of it. */
#define BAKE_ANGLE (4 * B_GLTF_BAKE_ANGLE_TOLERANCE + FLOAT_ANGLE)

char *
test_tmp_dir (void)
{
  g_autoptr (GError) error = NULL;
  char *dir = g_dir_make_tmp ("broome-gltf-XXXXXX", &error);
  g_assert_no_error (error);
  return dir;
}

void
test_tmp_remove (const char *dir)
{
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  const char *name;

  while (d != NULL && (name = g_dir_read_name (d)) != NULL)
    {
      g_autofree char *path = g_build_filename (dir, name, NULL);
      g_assert_cmpint (g_unlink (path), ==, 0);
    }
  g_assert_cmpint (g_rmdir (dir), ==, 0);
}

static guint
count_files (const char *dir)
{
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  guint n = 0;
  while (g_dir_read_name (d) != NULL)
    n++;
  return n;
}

static BDocument *
load_bvh (const char *name)
{
  g_autofree char *path = g_build_filename (g_getenv ("BROOME_SHARED_DATA"), "bvh", name, NULL);
  g_autofree char *data = NULL;
  g_autoptr (GError) error = NULL;
  gsize length;
  BDocument *doc;

  g_assert_true (g_file_get_contents (path, &data, &length, &error));
  doc = b_bvh_load_data (path, data, length, &error);
  g_assert_no_error (error);
  return doc;
}

static BDocument *
load_file (const char *path, GString *notes)
{
  g_autofree char *data = NULL;
  g_autoptr (GError) error = NULL;
  gsize length;
  BDocument *doc;

  g_assert_true (g_file_get_contents (path, &data, &length, &error));
  doc = b_gltf_load_data_with_notes (path, data, length, notes, &error);
  g_assert_no_error (error);
  g_assert_nonnull (doc);
  return doc;
}

static void
set_key (BClip *clip, guint bone, BTrackKind kind, double t, BKey key)
{
  b_track_set_key (b_clip_track (clip, bone, kind), t, &key);
}

static BKey
rot_key (BQuat q, BInterp interp)
{
  BKey k = b_key_rotation (b_quat_normalize (q));
  k.interp = interp;
  return k;
}

static BKey
vec_key (double x, double y, double z, BInterp interp)
{
  BKey k = b_key_vector (b_vec3 (x, y, z));
  k.interp = interp;
  return k;
}

static BQuat
axis_angle (double x, double y, double z, double degrees)
{
  return b_quat_from_axis_angle (b_vec3 (x, y, z), degrees * G_PI / 180);
}

/* One bone per way of interpolating; those whose name starts with "bake" are written baked. */
enum
{
  M_ROOT, M_HOLD, M_HOLD_SLERP, M_TURNS, M_BAKE_EULER, M_TANGENTS, M_BAKE_SQUAD, M_SPLINE,
  M_NEAR, M_SINGLE, M_ROOT2, M_ROOT2_CHILD, M_LONE, M_BAKE_MIXED, M_N
};
static const char *const mode_bones[] = {
  "root", "hold", "hold_slerp", "turns", "bake_euler", "tangents", "bake_squad", "spline",
  "near", "single", "second root", "child of second", "lone root", "bake_mixed",
};

static BDocument *
make_modes_doc (void)
{
  BDocument *doc = b_document_new ();
  BClip *clip, *loop;

  /* Three roots: glTF gets three scene nodes, and with gltf_skin three skins. */
  for (guint i = 0; i < M_N; i++)
    b_document_add_bone (doc, mode_bones[i],
                         i == 0 || i == M_ROOT2 || i == M_LONE ? -1
                         : i == M_ROOT2_CHILD                  ? M_ROOT2
                                                               : 0,
                         b_vec3 (0.1 * i, 1, 0), axis_angle (0, 0, 1, 5.0 * i), B_EULER_XYZ);
  b_skeleton_bone (doc->skeleton, M_SPLINE)->rest_scale = b_vec3 (1, 2, 1);
  clip = b_clip_new ("modes", 2.5, 30, M_N);
  set_key (clip, M_ROOT, B_TRACK_ROTATION, 0, rot_key (axis_angle (0, 1, 0, 0), B_INTERP_SLERP));
  set_key (clip, M_ROOT, B_TRACK_ROTATION, 0.5,
           rot_key (axis_angle (0, 1, 0, 100), B_INTERP_SLERP));
  set_key (clip, M_ROOT, B_TRACK_ROTATION, 1, rot_key (axis_angle (1, 1, 0, 120), B_INTERP_SLERP));
  set_key (clip, M_ROOT, B_TRACK_ROTATION, 2, rot_key (axis_angle (1, 0, 0, -30), B_INTERP_SLERP));
  set_key (clip, M_ROOT, B_TRACK_TRANSLATION, 0, vec_key (0, 0, 0, B_INTERP_SLERP));
  set_key (clip, M_ROOT, B_TRACK_TRANSLATION, 1, vec_key (3, 1, -2, B_INTERP_SLERP));
  set_key (clip, M_ROOT, B_TRACK_TRANSLATION, 2, vec_key (3, 5, -2, B_INTERP_SLERP));

  set_key (clip, M_HOLD, B_TRACK_ROTATION, 0, rot_key (axis_angle (1, 0, 0, 10), B_INTERP_HOLD));
  set_key (clip, M_HOLD, B_TRACK_ROTATION, 0.7, rot_key (axis_angle (1, 0, 0, 80), B_INTERP_HOLD));
  set_key (clip, M_HOLD, B_TRACK_ROTATION, 1.3, rot_key (axis_angle (0, 0, 1, 40), B_INTERP_HOLD));
  set_key (clip, M_HOLD, B_TRACK_TRANSLATION, 0.1, vec_key (1, 2, 3, B_INTERP_HOLD));
  set_key (clip, M_HOLD, B_TRACK_TRANSLATION, 0.9, vec_key (-1, 2, 0, B_INTERP_HOLD));

  set_key (clip, M_HOLD_SLERP, B_TRACK_ROTATION, 0,
           rot_key (axis_angle (0, 1, 0, 20), B_INTERP_HOLD));
  set_key (clip, M_HOLD_SLERP, B_TRACK_ROTATION, 0.6,
           rot_key (axis_angle (0, 1, 0, 90), B_INTERP_SLERP));
  set_key (clip, M_HOLD_SLERP, B_TRACK_ROTATION, 1.2,
           rot_key (axis_angle (1, 0, 0, 45), B_INTERP_HOLD));
  set_key (clip, M_HOLD_SLERP, B_TRACK_ROTATION, 2,
           rot_key (axis_angle (1, 0, 0, 0), B_INTERP_SLERP));

  {
    /* Two turns and 90 degrees in 1.5 s, then a full turn between equal keys. */
    BKey k0 = rot_key (axis_angle (0, 0, 1, 10), B_INTERP_SLERP);
    BKey k1 = rot_key (axis_angle (0, 0, 1, 100), B_INTERP_SLERP);
    BKey k2 = rot_key (axis_angle (0, 0, 1, 100), B_INTERP_SLERP);
    k0.turns = 2;
    k1.turns = -1;
    k1.turn_axis = b_vec3 (1, 0, 0);
    set_key (clip, M_TURNS, B_TRACK_ROTATION, 0, k0);
    set_key (clip, M_TURNS, B_TRACK_ROTATION, 1.5, k1);
    set_key (clip, M_TURNS, B_TRACK_ROTATION, 2, k2);
  }

  for (int k = 0; k < 4; k++)
    {
      BEuler e = b_euler (0.3 * k, 1.2 * k - 1, 0.5 - 0.4 * k);
      BKey key = rot_key (b_euler_to_quat (e, B_EULER_XYZ), B_INTERP_EULER);
      key.hint = e;
      key.has_hint = TRUE;
      set_key (clip, M_BAKE_EULER, B_TRACK_ROTATION, 0.6 * k, key);
    }

  for (int k = 0; k < 3; k++)
    {
      BKey key = rot_key (axis_angle (1, k, 2, 40.0 * k), B_INTERP_CUBIC);
      key.has_tangents = TRUE;
      key.in_tangent = b_quat (0.1 * k, -0.2, 0.05, 0.01 * k);
      key.out_tangent = b_quat (-0.1, 0.3 * k, 0.2, -0.02);
      set_key (clip, M_TANGENTS, B_TRACK_ROTATION, 0.8 * k, key);
    }
  /* set_key realigns hemispheres; the tangents were written for these signs. */
  for (int k = 0; k < 4; k++)
    set_key (clip, M_BAKE_SQUAD, B_TRACK_ROTATION, 0.5 * k,
             rot_key (axis_angle (k, 1, 0.5, 60.0 * k), B_INTERP_CUBIC));

  set_key (clip, M_SPLINE, B_TRACK_TRANSLATION, 0, vec_key (0, 0, 0, B_INTERP_CUBIC));
  set_key (clip, M_SPLINE, B_TRACK_TRANSLATION, 0.4, vec_key (1, 2, 0, B_INTERP_CUBIC));
  set_key (clip, M_SPLINE, B_TRACK_TRANSLATION, 1.1, vec_key (-1, 0.5, 2, B_INTERP_CUBIC));
  set_key (clip, M_SPLINE, B_TRACK_TRANSLATION, 2, vec_key (0, 1, 1, B_INTERP_CUBIC));
  set_key (clip, M_SPLINE, B_TRACK_SCALE, 0, vec_key (1, 1, 1, B_INTERP_CUBIC));
  set_key (clip, M_SPLINE, B_TRACK_SCALE, 0.5, vec_key (2, 1, 1, B_INTERP_SLERP));
  set_key (clip, M_SPLINE, B_TRACK_SCALE, 1, vec_key (2, 3, 1, B_INTERP_HOLD));
  set_key (clip, M_SPLINE, B_TRACK_SCALE, 1.5, vec_key (1, 1, 0.5, B_INTERP_CUBIC));
  set_key (clip, M_SPLINE, B_TRACK_SCALE, 2, vec_key (1, 1, 1, B_INTERP_CUBIC));

  /* Keys closer than float32 can tell apart at 1 s (nearly equal values, or no float32
   * spacing could reproduce the jump between them). */
  set_key (clip, M_NEAR, B_TRACK_ROTATION, 0, rot_key (axis_angle (0, 1, 0, 0), B_INTERP_SLERP));
  set_key (clip, M_NEAR, B_TRACK_ROTATION, 1, rot_key (axis_angle (0, 1, 0, 30), B_INTERP_SLERP));
  set_key (clip, M_NEAR, B_TRACK_ROTATION, 1 + 2e-8,
           rot_key (axis_angle (0, 1, 0, 30.000001), B_INTERP_SLERP));
  set_key (clip, M_NEAR, B_TRACK_ROTATION, 1 + 4e-8,
           rot_key (axis_angle (0, 1, 0, 30.000002), B_INTERP_SLERP));
  set_key (clip, M_NEAR, B_TRACK_ROTATION, 2, rot_key (axis_angle (0, 1, 0, 90), B_INTERP_SLERP));

  set_key (clip, M_SINGLE, B_TRACK_TRANSLATION, 0.3, vec_key (0, 4, 0, B_INTERP_SLERP));

  /* A cubic part with tangents, then slerp: one LINEAR sampler, the cubic part baked. */
  {
    BKey k0 = rot_key (axis_angle (0, 1, 0, 0), B_INTERP_CUBIC);
    BKey k1 = rot_key (axis_angle (0, 1, 0, 60), B_INTERP_SLERP);
    k0.has_tangents = k1.has_tangents = TRUE;
    k0.out_tangent = b_quat (0.4, 0, 0, 0);
    k1.in_tangent = b_quat (0, 0.1, 0.3, 0);
    set_key (clip, M_BAKE_MIXED, B_TRACK_ROTATION, 0, k0);
    set_key (clip, M_BAKE_MIXED, B_TRACK_ROTATION, 1, k1);
    set_key (clip, M_BAKE_MIXED, B_TRACK_ROTATION, 2,
             rot_key (axis_angle (1, 0, 0, 60), B_INTERP_SLERP));
  }
  b_document_add_clip (doc, clip);

  b_document_add_clip (doc, b_clip_new ("empty", 1.5, 24, M_N));
  loop = b_clip_new ("loop", 1, 30, M_N);
  loop->loop = TRUE;
  set_key (loop, M_ROOT, B_TRACK_ROTATION, 0, rot_key (axis_angle (0, 1, 0, 0), B_INTERP_SLERP));
  set_key (loop, M_ROOT, B_TRACK_ROTATION, 0.5, rot_key (axis_angle (0, 1, 0, 90), B_INTERP_SLERP));
  set_key (loop, M_ROOT, B_TRACK_ROTATION, 1, rot_key (axis_angle (0, 1, 0, 0), B_INTERP_SLERP));
  b_document_add_clip (doc, loop);
  {
    g_autofree char *message = NULL;
    g_assert_true (b_document_validate (doc, &message));
  }
  return doc;
}

static double
max_translation (const BDocument *doc)
{
  double m = 1;
  for (guint i = 0; i < b_skeleton_n_bones (doc->skeleton); i++)
    {
      BVec3 t = b_skeleton_bone (doc->skeleton, i)->rest_translation;
      m = MAX (m, MAX (fabs (t.x), MAX (fabs (t.y), fabs (t.z))));
    }
  for (guint c = 0; c < b_document_n_clips (doc); c++)
    for (guint i = 0; i < b_skeleton_n_bones (doc->skeleton); i++)
      {
        const BTrack *track = b_clip_track (b_document_clip (doc, c), i, B_TRACK_TRANSLATION);
        for (guint k = 0; k < b_track_n_keys (track); k++)
          {
            BVec3 t = b_track_key (track, k)->value.v;
            m = MAX (m, MAX (fabs (t.x), MAX (fabs (t.y), fabs (t.z))));
          }
      }
  return m;
}

static int
compare_double (gconstpointer a, gconstpointer b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

/* Every key time of the clip, and points between keys, in order. */
static GArray *
probe_times (const BClip *clip)
{
  g_autoptr (GArray) keys = g_array_new (FALSE, FALSE, sizeof (double));
  GArray *out = g_array_new (FALSE, FALSE, sizeof (double));
  static const double fractions[] = { 0, 0.13, 1.0 / 3, 0.5, 0.71, 0.97 };

  for (guint b = 0; b < clip->bones->len; b++)
    for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
      g_array_append_vals (keys, b_clip_track (clip, b, kind)->times->data,
                           b_track_n_keys (b_clip_track (clip, b, kind)));
  g_array_append_val (keys, clip->duration);
  g_array_append_val (keys, (double) { 0 });
  g_array_sort (keys, compare_double);
  for (guint i = 0; i + 1 < keys->len; i++)
    {
      double a = g_array_index (keys, double, i), b = g_array_index (keys, double, i + 1);
      if (b - a < 1e-6)
        continue;
      for (guint f = 0; f < G_N_ELEMENTS (fractions); f++)
        g_array_append_val (out, (double) { a + (b - a) * fractions[f] });
    }
  g_array_append_val (out, g_array_index (keys, double, keys->len - 1));
  return out;
}

/* Whether glTF can hold the rotation track exactly (hold and slerp, or hold and cubic with
 * tangents); otherwise parts of it are baked. Vector tracks are always exact. */
static gboolean
rotation_exact (const BTrack *track)
{
  gboolean linear = TRUE, cubic = TRUE;

  for (guint k = 0; k + 1 < b_track_n_keys (track); k++)
    {
      const BKey *key = b_track_key (track, k);
      linear &= key->interp == B_INTERP_HOLD || key->interp == B_INTERP_SLERP;
      cubic &= key->interp == B_INTERP_HOLD || (key->interp == B_INTERP_CUBIC && key->has_tangents);
    }
  return linear || cubic;
}

/* b_sample_clip of a and b agree at every probe time, bone by bone (by name). */
static void
compare_docs (const BDocument *a, const BDocument *b, double scale, const char *label)
{
  guint n = b_skeleton_n_bones (a->skeleton);
  g_autoptr (BPose) pa = b_pose_new (n);
  g_autoptr (BPose) pb = b_pose_new (b_skeleton_n_bones (b->skeleton));
  g_autofree int *map = g_new (int, n);
  double length = max_translation (a) * fabs (scale);

  g_assert_cmpuint (b_skeleton_n_bones (b->skeleton), ==, n);
  for (guint i = 0; i < n; i++)
    {
      map[i] = b_skeleton_find (b->skeleton, b_skeleton_bone (a->skeleton, i)->name);
      g_assert_cmpint (map[i], >=, 0);
      g_assert_cmpint (b_skeleton_bone (b->skeleton, map[i])->order, ==,
                       b_skeleton_bone (a->skeleton, i)->order);
    }
  for (guint c = 0; c < b_document_n_clips (a); c++)
    {
      const BClip *ca = b_document_clip (a, c);
      int cb_index = b_document_find_clip (b, ca->name);
      const BClip *cb;
      g_autoptr (GArray) times = probe_times (ca);

      g_assert_cmpint (cb_index, >=, 0);
      cb = b_document_clip (b, cb_index);
      g_assert_cmpfloat_with_epsilon (cb->duration, ca->duration, 1e-6 * (1 + ca->duration));
      g_assert_cmpfloat (cb->key_rate, ==, ca->key_rate);
      g_assert_cmpint (cb->loop, ==, ca->loop);
      for (guint k = 0; k < times->len; k++)
        {
          double t = g_array_index (times, double, k);
          /* Loops wrap at the duration; compare the last instant before it instead. */
          if (ca->loop && t >= ca->duration)
            t = ca->duration - 1e-4;
          b_sample_clip (a->skeleton, ca, t, -1, NULL, pa);
          b_sample_clip (b->skeleton, cb, t, -1, NULL, pb);
          for (guint i = 0; i < n; i++)
            {
              const BTransform *x = &pa->local[i], *y = &pb->local[map[i]];
              gboolean baked = !rotation_exact (b_clip_track (ca, i, B_TRACK_ROTATION));
              double angle = b_quat_angle_between (x->rotation, y->rotation);
              double dt = b_vec3_length (b_vec3_sub (b_vec3_scale (x->translation, scale),
                                                     y->translation));
              double ds = b_vec3_length (b_vec3_sub (x->scale, y->scale));
              if (angle > (baked ? BAKE_ANGLE : FLOAT_ANGLE) || dt > FLOAT_RELATIVE * length * 4
                  || ds > FLOAT_RELATIVE * 8)
                g_error ("%s: clip “%s”, bone “%s” at t=%.9g: rotation off by %g rad, "
                         "translation by %g, scale by %g",
                         label, ca->name, b_skeleton_bone (a->skeleton, i)->name, t, angle, dt,
                         ds);
            }
        }
    }
}

typedef struct
{
  const char *suffix;
  BFormat format;
  gboolean separate_bin;
} Container;

static const Container containers[] = {
  { ".gltf", B_FORMAT_GLTF, FALSE },
  { "-bin.gltf", B_FORMAT_GLTF, TRUE },
  { ".glb", B_FORMAT_GLB, FALSE },
};

/* Exports doc in every container, with and without skin; appends the paths to files. */
static void
export_all (const BDocument *doc, const char *dir, const char *stem, GPtrArray *files)
{
  for (guint c = 0; c < G_N_ELEMENTS (containers); c++)
    for (int skin = 0; skin < 2; skin++)
      {
        BExportOptions options;
        g_autoptr (GError) error = NULL;
        char *path = g_strdup_printf ("%s/%s%s%s", dir, stem, skin ? "-skin" : "",
                                      containers[c].suffix);
        b_export_options_init (&options);
        options.gltf_skin = skin;
        options.gltf_separate_bin = containers[c].separate_bin;
        g_assert_true (b_gltf_save (doc, path, containers[c].format, &options, &error));
        g_assert_no_error (error);
        g_ptr_array_add (files, path);
      }
}

static void
roundtrip (const BDocument *doc, const char *stem)
{
  g_autofree char *dir = test_tmp_dir ();
  g_autoptr (GPtrArray) files = g_ptr_array_new_with_free_func (g_free);

  export_all (doc, dir, stem, files);
  for (guint i = 0; i < files->len; i++)
    {
      g_autoptr (GString) notes = g_string_new (NULL);
      g_autoptr (BDocument) back = load_file (files->pdata[i], notes);
      compare_docs (doc, back, 1, files->pdata[i]);
      /* The bone mesh node is not a bone: it is dropped, and said so. */
      if (strstr (files->pdata[i], "-skin") != NULL)
        g_assert_nonnull (strstr (notes->str, "not imported"));
    }
  test_tmp_remove (dir);
}

static void
test_roundtrip_modes (void)
{
  g_autoptr (BDocument) doc = make_modes_doc ();
  roundtrip (doc, "modes");
}

static void
test_roundtrip_demo (void)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = b_demo_load (&error);
  g_assert_no_error (error);
  roundtrip (doc, "demo");
}

static void
test_roundtrip_bvh (void)
{
  g_autofree char *dir = g_build_filename (g_getenv ("BROOME_SHARED_DATA"), "bvh", NULL);
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  const char *name;
  guint n = 0;

  g_assert_nonnull (d);
  while ((name = g_dir_read_name (d)) != NULL)
    if (g_str_has_suffix (name, ".bvh"))
      {
        g_autoptr (BDocument) doc = load_bvh (name);
        roundtrip (doc, name);
        n++;
      }
  g_assert_cmpuint (n, >=, 4);
}

/* Each track written with the interpolation the issue asks for. */
static void
test_export_samplers (void)
{
  g_autoptr (BDocument) doc = make_modes_doc ();
  g_autofree char *dir = test_tmp_dir ();
  g_autofree char *path = g_build_filename (dir, "modes.glb", NULL);
  g_autoptr (GError) error = NULL;
  g_autofree char *message = NULL;
  g_autoptr (RefGltf) g = NULL;
  static const struct
  {
    int bone;
    const char *path, *interp;
    guint min_keys, max_keys;
  } expect[] = {
    { M_ROOT, "rotation", "LINEAR", 4, 4 },
    { M_ROOT, "translation", "LINEAR", 3, 3 },
    { M_HOLD, "rotation", "STEP", 3, 3 },
    { M_HOLD, "translation", "STEP", 2, 2 },
    /* each hold gets a key one float32 step before the next key */
    { M_HOLD_SLERP, "rotation", "LINEAR", 6, 6 },
    /* 810 and 360 degrees, in pieces of at most 90 degrees: 9 + 4 */
    { M_TURNS, "rotation", "LINEAR", 14, 14 },
    { M_BAKE_EULER, "rotation", "LINEAR", 55, 2000 },
    { M_TANGENTS, "rotation", "CUBICSPLINE", 3, 3 },
    { M_BAKE_SQUAD, "rotation", "LINEAR", 46, 2000 },
    { M_SPLINE, "translation", "CUBICSPLINE", 4, 4 },
    { M_SPLINE, "scale", "CUBICSPLINE", 6, 6 },
    { M_NEAR, "rotation", "LINEAR", 5, 5 },
    { M_SINGLE, "translation", "STEP", 1, 1 },
    { M_BAKE_MIXED, "rotation", "LINEAR", 32, 2000 },
  };

  g_assert_true (b_gltf_save (doc, path, B_FORMAT_GLB, NULL, &error));
  g_assert_no_error (error);
  g = ref_gltf_load (path, &message);
  g_assert_nonnull (g);
  g_assert_cmpint (ref_gltf_n_animations (g), ==, 3);
  for (guint i = 0; i < G_N_ELEMENTS (expect); i++)
    {
      guint n = ref_gltf_n_keys (g, 0, expect[i].bone, expect[i].path);
      /* The first channel also holds its last value to the clip's end (2.5 s). */
      guint pad = i == 0;
      g_test_message ("%s %s: %s, %u keys", mode_bones[expect[i].bone], expect[i].path,
                      ref_gltf_interpolation (g, 0, expect[i].bone, expect[i].path), n);
      g_assert_cmpstr (ref_gltf_interpolation (g, 0, expect[i].bone, expect[i].path), ==,
                       expect[i].interp);
      g_assert_cmpuint (n, >=, expect[i].min_keys + pad);
      g_assert_cmpuint (n, <=, expect[i].max_keys + pad);
    }
  /* The empty clip still has a channel (glTF needs one) lasting its duration. */
  {
    g_autoptr (GArray) times = ref_gltf_times (g, 1);
    g_assert_cmpuint (times->len, ==, 2);
    g_assert_cmpfloat (g_array_index (times, double, 1), ==, (float) 1.5);
  }
  /* The independent reading plays what Broome plays, everywhere. */
  {
    guint n = M_N;
    g_autoptr (BPose) pose = b_pose_new (n);
    const BClip *clip = b_document_clip (doc, 0);
    for (int k = 0; k <= 500; k++)
      {
        double t = 2.5 * k / 500;
        b_sample_clip (doc->skeleton, clip, t, -1, NULL, pose);
        for (guint b = 0; b < n; b++)
          {
            double tr[3], q[4], s[3];
            BQuat want = pose->local[b].rotation;
            ref_gltf_evaluate (g, 0, (int) b, t, tr, q, s);
            double angle = b_quat_angle_between (want, b_quat (q[0], q[1], q[2], q[3]));
            if (angle > (rotation_exact (b_clip_track (clip, b, B_TRACK_ROTATION)) ? FLOAT_ANGLE
                                                                                 : BAKE_ANGLE))
              g_error ("bone %s at %g: glTF plays a rotation %g rad away", mode_bones[b], t,
                       angle);
            g_assert_cmpfloat (fabs (tr[0] - pose->local[b].translation.x), <, 1e-5);
            g_assert_cmpfloat (fabs (tr[1] - pose->local[b].translation.y), <, 1e-5);
            g_assert_cmpfloat (fabs (s[0] - pose->local[b].scale.x), <, 1e-5);
            g_assert_cmpfloat (fabs (s[1] - pose->local[b].scale.y), <, 1e-5);
          }
      }
  }
  test_tmp_remove (dir);
}

/* One skin per root; together the skins' joints are every bone once; each inverse bind
 * matrix undoes its joint's rest transform. */
static void
test_export_skin (void)
{
  g_autoptr (BDocument) doc = make_modes_doc ();
  g_autofree char *dir = test_tmp_dir ();
  g_autofree char *path = g_build_filename (dir, "skin.glb", NULL);
  g_autofree guint *seen = g_new0 (guint, M_N);
  g_autoptr (BPose) rest = b_pose_new (M_N);
  g_autoptr (GError) error = NULL;
  g_autofree char *message = NULL;
  g_autoptr (RefGltf) g = NULL;
  BExportOptions options;

  b_export_options_init (&options);
  options.gltf_skin = TRUE;
  g_assert_true (b_gltf_save (doc, path, B_FORMAT_GLB, &options, &error));
  g_assert_no_error (error);
  g = ref_gltf_load (path, &message);
  g_assert_nonnull (g);
  g_assert_cmpint (ref_gltf_n_skins (g), ==, 3);
  /* the bones, then one mesh node per skin */
  g_assert_cmpint (ref_gltf_n_nodes (g), ==, M_N + 3);
  b_pose_set_rest (rest, doc->skeleton);
  for (int s = 0; s < 3; s++)
    {
      GArray *joints = ref_gltf_skin_joints (g, s);
      const double *ibm = ref_gltf_skin_ibm (g, s);
      for (guint j = 0; j < joints->len; j++)
        {
          int bone = g_array_index (joints, int, j);
          const BMat4 *w = &rest->world[bone];
          g_assert_cmpint (bone, >=, 0);
          g_assert_cmpint (bone, <, M_N);
          seen[bone]++;
          for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++)
              {
                double sum = 0;
                for (int k = 0; k < 4; k++)
                  sum += ibm[16 * j + k * 4 + r] * w->m[k][c];
                g_assert_cmpfloat (fabs (sum - (r == c)), <, 1e-5);
              }
        }
    }
  for (guint i = 0; i < M_N; i++)
    g_assert_cmpuint (seen[i], ==, 1);
  test_tmp_remove (dir);
}

static void
on_progress (double fraction, gpointer data)
{
  GArray *seen = data;
  g_array_append_val (seen, fraction);
}

static void
cancel_halfway (double fraction, gpointer data)
{
  if (fraction > 0.5)
    g_cancellable_cancel (data);
}

static void
test_export_options (void)
{
  g_autoptr (BDocument) doc = make_modes_doc ();
  g_autofree char *dir = test_tmp_dir ();
  g_autofree char *path = g_build_filename (dir, "o.gltf", NULL);
  g_autoptr (GArray) seen = g_array_new (FALSE, FALSE, sizeof (double));
  g_autoptr (GCancellable) cancel = g_cancellable_new ();
  BExportOptions options;

  /* Scale multiplies lengths, rest and keys alike. */
  b_export_options_init (&options);
  options.scale = 0.01;
  options.progress = on_progress;
  options.progress_data = seen;
  {
    g_autoptr (GError) error = NULL;
    g_autoptr (BDocument) back = NULL;
    g_assert_true (b_gltf_save (doc, path, B_FORMAT_GLTF, &options, &error));
    back = load_file (path, NULL);
    compare_docs (doc, back, 0.01, "scale 0.01");
    g_assert_cmpfloat_with_epsilon (b_skeleton_bone (back->skeleton, M_SPLINE)->rest_translation.x,
                                    0.01 * 0.1 * M_SPLINE, 1e-9);
    g_assert_cmpuint (seen->len, >, 3);
    for (guint i = 1; i < seen->len; i++)
      g_assert_cmpfloat (g_array_index (seen, double, i), >=,
                         g_array_index (seen, double, i - 1));
    g_assert_cmpfloat (g_array_index (seen, double, seen->len - 1), ==, 1.0);
  }

  /* One clip only. */
  b_export_options_init (&options);
  options.clip = "loop";
  {
    g_autoptr (GError) error = NULL;
    g_autoptr (BDocument) back = NULL;
    g_assert_true (b_gltf_save (doc, path, B_FORMAT_GLTF, &options, &error));
    back = load_file (path, NULL);
    g_assert_cmpuint (b_document_n_clips (back), ==, 1);
    g_assert_cmpstr (b_document_clip (back, 0)->name, ==, "loop");
    options.clip = "no such clip";
    g_assert_false (b_gltf_save (doc, path, B_FORMAT_GLTF, &options, &error));
    g_assert_error (error, B_IO_ERROR, B_IO_ERROR_INVALID);
  }
  g_assert_cmpint (g_unlink (path), ==, 0);

  /* Cancelled before or during the export: an error and no file at all. */
  for (int when = 0; when < 2; when++)
    {
      g_autoptr (GError) error = NULL;
      g_autofree char *bin_path = g_build_filename (dir, "c.bin", NULL);
      g_autofree char *gltf_path = g_build_filename (dir, "c.gltf", NULL);
      g_cancellable_reset (cancel);
      b_export_options_init (&options);
      options.gltf_separate_bin = TRUE;
      options.cancellable = cancel;
      if (when == 0)
        g_cancellable_cancel (cancel);
      else
        {
          options.progress = cancel_halfway;
          options.progress_data = cancel;
        }
      g_assert_false (b_gltf_save (doc, gltf_path, B_FORMAT_GLTF, &options, &error));
      g_assert_error (error, B_IO_ERROR, B_IO_ERROR_CANCELLED);
      g_assert_cmpuint (count_files (dir), ==, 0);
    }

  /* Nothing that is not a finite float32 is ever written. */
  {
    g_autoptr (GError) error = NULL;
    BTrack *track = b_clip_track (b_document_clip (doc, 0), M_HOLD, B_TRACK_TRANSLATION);
    b_track_key (track, 1)->value.v.y = 1e39; /* finite as a double, infinite as a float */
    g_assert_false (b_gltf_save (doc, path, B_FORMAT_GLB, NULL, &error));
    g_assert_error (error, B_IO_ERROR, B_IO_ERROR_INVALID);
    g_test_message ("%s", error->message);
    g_assert_cmpuint (count_files (dir), ==, 0);
  }
  test_tmp_remove (dir);
}

/* glTF-Validator: 0 errors and 0 warnings on every export. */
static void
test_validator (void)
{
  /* tests/meson.build points this at tests/node/node_modules in the source tree. */
  g_autofree char *fallback = g_test_build_filename (G_TEST_DIST, "node", "node_modules", NULL);
  const char *modules = g_getenv ("BROOME_NODE_MODULES") ? g_getenv ("BROOME_NODE_MODULES")
                                                         : fallback;
  g_autofree char *node = g_find_program_in_path ("node");
  g_autofree char *script = g_test_build_filename (G_TEST_DIST, "io", "validate-gltf.mjs", NULL);
  g_autofree char *check = NULL, *dir = NULL, *out = NULL, *err = NULL;
  g_autofree char *bvh_dir = g_build_filename (g_getenv ("BROOME_SHARED_DATA"), "bvh", NULL);
  g_autoptr (GPtrArray) files = g_ptr_array_new_with_free_func (g_free);
  g_autoptr (GPtrArray) argv = g_ptr_array_new ();
  g_autoptr (GError) error = NULL;
  g_autoptr (GDir) d = NULL;
  g_autoptr (BDocument) modes = make_modes_doc ();
  g_autoptr (BDocument) demo = NULL;
  const char *name;
  cJSON *reports, *report;
  int status;
  guint problems = 0;

  check = g_build_filename (modules, "gltf-validator", "package.json", NULL);
  if (node == NULL || !g_file_test (check, G_FILE_TEST_EXISTS))
    {
      /* TAP: a skipped test, which meson counts as skipped (exit status 77 would be an error
       * under protocol 'tap'). */
      g_test_skip ("node or tests/node/node_modules/gltf-validator missing "
                   "(build-aux/dev test installs them)");
      return;
    }
  dir = test_tmp_dir ();
  demo = b_demo_load (&error);
  g_assert_no_error (error);
  export_all (demo, dir, "demo", files);
  export_all (modes, dir, "modes", files);
  d = g_dir_open (bvh_dir, 0, NULL);
  while ((name = g_dir_read_name (d)) != NULL)
    if (g_str_has_suffix (name, ".bvh"))
      {
        g_autoptr (BDocument) doc = load_bvh (name);
        export_all (doc, dir, name, files);
      }

  g_ptr_array_add (argv, node);
  g_ptr_array_add (argv, script);
  for (guint i = 0; i < files->len; i++)
    g_ptr_array_add (argv, files->pdata[i]);
  g_ptr_array_add (argv, NULL);
  g_assert_true (g_spawn_sync (NULL, (char **) argv->pdata, NULL, G_SPAWN_DEFAULT, NULL, NULL,
                               &out, &err, &status, &error));
  g_assert_no_error (error);
  if (!g_spawn_check_wait_status (status, NULL))
    g_error ("the validator failed: %s", err);
  reports = cJSON_Parse (out);
  g_assert_nonnull (reports);
  g_assert_cmpint (cJSON_GetArraySize (reports), ==, (int) files->len);
  cJSON_ArrayForEach (report, reports)
  {
    const cJSON *issues = cJSON_GetObjectItem (report, "issues"), *msg;
    int n_errors = cJSON_GetObjectItem (issues, "numErrors")->valueint;
    int n_warnings = cJSON_GetObjectItem (issues, "numWarnings")->valueint;

    g_test_message ("%s: %d errors, %d warnings, %d infos, %d hints", report->string, n_errors,
                    n_warnings, cJSON_GetObjectItem (issues, "numInfos")->valueint,
                    cJSON_GetObjectItem (issues, "numHints")->valueint);
    cJSON_ArrayForEach (msg, cJSON_GetObjectItem (issues, "messages"))
    {
      int severity = cJSON_GetObjectItem (msg, "severity")->valueint;
      const cJSON *pointer = cJSON_GetObjectItem (msg, "pointer");
      if (severity <= 1)
        g_printerr ("%s: %s %s at %s: %s\n", report->string,
                    severity == 0 ? "error" : "warning",
                    cJSON_GetObjectItem (msg, "code")->valuestring,
                    pointer != NULL ? pointer->valuestring : "-",
                    cJSON_GetObjectItem (msg, "message")->valuestring);
    }
    problems += n_errors + n_warnings;
  }
  cJSON_Delete (reports);
  g_assert_cmpuint (problems, ==, 0);
  test_tmp_remove (dir);
}

int
main (int argc, char **argv)
{
  setlocale (LC_ALL, "");
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/io/gltf/export/samplers", test_export_samplers);
  g_test_add_func ("/io/gltf/export/options", test_export_options);
  g_test_add_func ("/io/gltf/export/skin", test_export_skin);
  g_test_add_func ("/io/gltf/roundtrip/modes", test_roundtrip_modes);
  g_test_add_func ("/io/gltf/roundtrip/demo", test_roundtrip_demo);
  g_test_add_func ("/io/gltf/roundtrip/bvh", test_roundtrip_bvh);
  g_test_add_func ("/io/gltf/validator", test_validator);
  test_gltf_import_register ();
  return g_test_run ();
}
