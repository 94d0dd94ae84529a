/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the .broome file: lossless round trips (the demo scene, a seeded random document,
 * awkward doubles), the malformed corpus with its expected locations, warnings, and the
 * demo scene itself. Saving (atomic replacement) is in test-broome-save.c. */
#include <math.h>
#include <string.h>

#include "broome-file.h"
#include "demo.h"
#include "json-locate.h"
#include "sample.h"

#define SEED 20260313u

static char *
read_text (const char *path, gsize *length)
{
  g_autoptr (GError) error = NULL;
  char *text = NULL;

  g_file_get_contents (path, &text, length, &error);
  g_assert_no_error (error);
  return text;
}

/* Fails naming the first line where two texts differ (the texts are thousands of lines). */
static void
assert_same_text (const char *a, const char *b)
{
  guint line = 1;
  const char *start = a;

  if (strcmp (a, b) == 0)
    return;
  for (gsize i = 0; a[i] == b[i]; i++)
    if (a[i] == '\n')
      {
        line++;
        start = a + i + 1;
      }
  g_autofree char *got = g_strndup (start, strcspn (start, "\n"));
  g_error ("texts differ at line %u: %s", line, got);
}

static BDocument *
load_text (const char *text, GString *warnings)
{
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_broome_load_data ("test.broome", text, strlen (text), warnings, &error);

  g_assert_no_error (error);
  g_assert_nonnull (doc);
  return doc;
}

/* Saves, loads and saves again: the same bytes, an equal document, no warnings. */
static void
assert_round_trip (const BDocument *doc)
{
  g_autoptr (GString) warnings = g_string_new (NULL);
  g_autofree char *first = b_broome_to_string (doc);
  g_autoptr (BDocument) back = load_text (first, warnings);
  g_autofree char *second = b_broome_to_string (back);

  g_assert_cmpstr (warnings->str, ==, "");
  g_assert_true (b_document_equal (doc, back));
  assert_same_text (first, second);
}

static void
test_demo_round_trip (void)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = b_demo_load (&error);
  g_autofree char *committed_path = g_test_build_filename (G_TEST_DIST, "..", "data",
                                                           "demo.broome", NULL);
  g_autofree char *committed = read_text (committed_path, NULL);
  g_autofree char *text = NULL;

  g_assert_no_error (error);
  /* The resource is data/demo.broome, and what Broome writes of it is that file again. */
  text = b_broome_to_string (doc);
  assert_same_text (text, committed);
  assert_round_trip (doc);
}

/* data/demo.broome is what tests/io/make-demo writes today. */
static void
test_demo_up_to_date (void)
{
  g_autofree char *generator = g_test_build_filename (G_TEST_BUILT, "io", "make-demo", NULL);
  g_autofree char *committed_path = g_test_build_filename (G_TEST_DIST, "..", "data",
                                                           "demo.broome", NULL);
  g_autofree char *committed = read_text (committed_path, NULL);
  g_autofree char *out = NULL, *err = NULL;
  g_autoptr (GError) error = NULL;
  char *argv[] = { generator, NULL };
  int status;

  g_spawn_sync (NULL, argv, NULL, G_SPAWN_DEFAULT, NULL, NULL, &out, &err, &status, &error);
  g_assert_no_error (error);
  g_assert_cmpstr (err, ==, "");
  g_assert_true (g_spawn_check_wait_status (status, NULL));
  if (strcmp (out, committed) != 0)
    g_test_message ("regenerate with: make-demo %s", committed_path);
  assert_same_text (out, committed);
}

static BVec3
rest_world_position (const BDocument *doc, const char *name)
{
  g_autoptr (BPose) pose = b_pose_new (b_skeleton_n_bones (doc->skeleton));
  int b = b_skeleton_find (doc->skeleton, name);

  g_assert_cmpint (b, >=, 0);
  b_pose_set_rest (pose, doc->skeleton);
  return b_pose_world_position (pose, (guint) b);
}

static void
assert_quat_near (BQuat a, BQuat b, double tolerance)
{
  g_assert_cmpfloat (b_quat_angle_between (a, b), <, tolerance);
}

/* What the issue asks of the scene: a humanoid of about 20 bones (Y up, facing +Z, metres),
 * walk and wave keyed at 10 fps, and Lander's gimbal case. */
static void
test_demo_scene (void)
{
  static const char *const bones[] = {
    "hips",      "spine",     "chest",      "neck",        "head",      "shoulder_L",
    "upper_arm_L", "forearm_L", "hand_L",   "shoulder_R",  "upper_arm_R", "forearm_R",
    "hand_R",    "thigh_L",   "shin_L",     "foot_L",      "toe_L",     "thigh_R",
    "shin_R",    "foot_R",    "toe_R",
  };
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = b_demo_load (&error);

  g_assert_no_error (error);
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), >=, 18);
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), <=, 26);
  for (guint i = 0; i < G_N_ELEMENTS (bones); i++)
    g_assert_cmpint (b_skeleton_find (doc->skeleton, bones[i]), >=, 0);
  g_assert_cmpint (b_skeleton_bone (doc->skeleton, 0)->parent, ==, -1);

  /* Standing on the ground, head up, left (+X) hand to the left, toes forward (+Z). */
  g_assert_cmpfloat (rest_world_position (doc, "head").y, >, 1.4);
  g_assert_cmpfloat (fabs (rest_world_position (doc, "toe_L").y), <, 0.05);
  g_assert_cmpfloat (rest_world_position (doc, "hand_L").x, >, 0.5);
  g_assert_cmpfloat (rest_world_position (doc, "hand_R").x, <, -0.5);
  g_assert_cmpfloat (rest_world_position (doc, "toe_L").z,
                     >, rest_world_position (doc, "foot_L").z);

  int walk = b_document_find_clip (doc, "walk"), wave = b_document_find_clip (doc, "wave");
  int gimbal = b_document_find_clip (doc, "gimbal");
  g_assert_cmpint (walk, >=, 0);
  g_assert_cmpint (wave, >=, 0);
  g_assert_cmpint (gimbal, >=, 0);
  const BClip *w = b_document_clip (doc, (guint) walk);
  g_assert_true (w->loop);
  g_assert_cmpfloat (w->duration, ==, 1);
  g_assert_cmpfloat (b_document_clip (doc, (guint) wave)->duration, >=, 1.5);

  for (guint c = 0; c < b_document_n_clips (doc); c++)
    {
      const BClip *clip = b_document_clip (doc, c);
      g_assert_cmpfloat (clip->key_rate, ==, 10);
      for (guint b = 0; b < b_skeleton_n_bones (doc->skeleton); b++)
        for (int k = 0; k < B_TRACK_N_KINDS; k++)
          {
            const BTrack *track = b_clip_track (clip, b, (BTrackKind) k);
            guint n = b_track_n_keys (track);
            for (guint i = 0; i < n; i++)
              {
                double t = b_track_time (track, i) * 10;
                g_assert_cmpfloat (fabs (t - round (t)), <, 1e-9); /* on the 10 fps grid */
              }
            /* Every typed angle still shows back in the bone's dialog. */
            for (guint i = 0; k == B_TRACK_ROTATION && i < n; i++)
              g_assert_true (b_key_hint_matches (b_track_key (track, i),
                                                 b_skeleton_bone (doc->skeleton, b)->order));
            /* The walk closes its loop: the key at 1 s repeats the one at 0 s. */
            if (clip == w && n > 1 && k == B_TRACK_ROTATION)
              assert_quat_near (b_track_key (track, 0)->value.q,
                                b_track_key (track, n - 1)->value.q, 1e-12);
          }
    }
  /* The walk moves the legs in opposition. */
  const BTrack *thigh = b_clip_track (w, (guint) b_skeleton_find (doc->skeleton, "thigh_L"),
                                      B_TRACK_ROTATION);
  double swing = b_quat_angle_between (b_sample_rotation (thigh, 0, B_EULER_XYZ, -1, NULL),
                                       b_sample_rotation (thigh, 0.5, B_EULER_XYZ, -1, NULL));
  g_assert_cmpfloat (swing, >, 20 * G_PI / 180);

  /* Lander's case: (0,0,0) -> XYZ (180,0,180), which is (0,180,0). Halfway, Euler lerp gives
   * (90,0,90) and slerp gives (0,90,0). */
  const BClip *g = b_document_clip (doc, (guint) gimbal);
  guint marker = G_MAXUINT, keyed = 0;
  for (guint b = 0; b < b_skeleton_n_bones (doc->skeleton); b++)
    if (b_track_n_keys (b_clip_track (g, b, B_TRACK_ROTATION)) > 0)
      {
        marker = b;
        keyed++;
      }
  g_assert_cmpuint (keyed, ==, 1);
  const BTrack *t = b_clip_track (g, marker, B_TRACK_ROTATION);
  BEulerOrder order = b_skeleton_bone (doc->skeleton, marker)->order;
  g_assert_cmpuint (b_track_n_keys (t), ==, 2);
  g_assert_cmpint (b_track_key (t, 0)->interp, ==, B_INTERP_EULER);
  g_assert_true (b_track_key (t, 1)->has_hint);
  g_assert_cmpfloat (fabs (b_track_key (t, 1)->hint.v[0]), ==, G_PI);
  g_assert_cmpfloat (b_track_key (t, 1)->hint.v[1], ==, 0);
  g_assert_cmpfloat (fabs (b_track_key (t, 1)->hint.v[2]), ==, G_PI);
  assert_quat_near (b_track_key (t, 1)->value.q,
                    b_euler_to_quat (b_euler (0, G_PI, 0), B_EULER_XYZ), 1e-12);
  double h = b_track_time (t, 0) + 0.5 * (b_track_time (t, 1) - b_track_time (t, 0));
  assert_quat_near (b_sample_rotation (t, h, order, -1, NULL),
                    b_euler_to_quat (b_euler (G_PI / 2, 0, G_PI / 2), B_EULER_XYZ), 1e-9);
  assert_quat_near (b_sample_rotation (t, h, order, B_INTERP_SLERP, NULL),
                    b_euler_to_quat (b_euler (0, G_PI / 2, 0), B_EULER_XYZ), 1e-9);
}

/* A double from one of several families that printing must get right. */
static double
random_double (GRand *r)
{
  double d;
  guint64 bits;

  switch (g_rand_int_range (r, 0, 12))
    {
    case 0:
      return -0.0;
    case 1:
      return g_rand_int_range (r, 1, 100) * 4.9406564584124654e-324; /* subnormal */
    case 2:
      do
        {
          bits = ((guint64) g_rand_int (r) << 32) | g_rand_int (r);
          memcpy (&d, &bits, sizeof d);
        }
      while (!isfinite (d));
      return d;
    case 3:
      return 1.0 / g_rand_int_range (r, 1, 1000);
    case 4:
      return g_rand_int_range (r, -1000, 1000);
    default:
      return g_rand_double_range (r, -10, 10);
    }
}

static BQuat
random_unit_quat (GRand *r)
{
  BQuat q;
  do
    q = b_quat (g_rand_double_range (r, -1, 1), g_rand_double_range (r, -1, 1),
                g_rand_double_range (r, -1, 1), g_rand_double_range (r, -1, 1));
  while (b_quat_length (q) < 0.1);
  return b_quat_normalize (q);
}

static void
random_name (GRand *r, char *buf, gsize size, const char *prefix, guint i)
{
  static const char *const odd[] = { "ünïcødé ✓", "quote \" backslash \\ slash / tilde ~",
                                     "tab\tnew\nline", "control \x01\x1f", "~0~1" };
  if (i < G_N_ELEMENTS (odd) && g_rand_boolean (r))
    g_snprintf (buf, size, "%s %s", prefix, odd[i]);
  else
    g_snprintf (buf, size, "%s %u", prefix, i);
}

static BKey
random_key (GRand *r, BTrackKind kind)
{
  BKey key;

  if (kind == B_TRACK_ROTATION)
    {
      key = b_key_rotation (random_unit_quat (r));
      if (g_rand_int_range (r, 0, 3) == 0)
        {
          key.hint = b_euler (random_double (r), random_double (r), random_double (r));
          key.has_hint = TRUE;
        }
      if (g_rand_int_range (r, 0, 10) == 0)
        {
          key.turns = g_rand_int_range (r, -3, 4);
          key.turn_axis = b_vec3 (random_double (r), random_double (r), random_double (r));
        }
    }
  else
    key = b_key_vector (b_vec3 (random_double (r), random_double (r), random_double (r)));
  key.interp = (guint8) g_rand_int_range (r, 0, B_INTERP_N_MODES);
  if (g_rand_int_range (r, 0, 5) == 0)
    {
      gboolean w = kind == B_TRACK_ROTATION;
      key.in_tangent = b_quat (random_double (r), random_double (r), random_double (r),
                               w ? random_double (r) : 0);
      key.out_tangent = b_quat (random_double (r), random_double (r), random_double (r),
                                w ? random_double (r) : 0);
      key.has_tangents = TRUE;
    }
  return key;
}

/* n_bones bones whose parents often come after them, clips with n_keys keys in all. */
static BDocument *
random_document (guint seed, guint n_bones, guint n_keys)
{
  g_autoptr (GRand) r = g_rand_new_with_seed (seed);
  BDocument *doc = b_document_new ();
  g_autofree guint *perm = g_new (guint, n_bones);
  char name[64];

  for (guint i = 0; i < n_bones; i++)
    {
      random_name (r, name, sizeof name, "bone", i);
      b_document_add_bone (doc, name, -1,
                           b_vec3 (random_double (r), random_double (r), random_double (r)),
                           g_rand_boolean (r) ? b_quat_identity () : random_unit_quat (r),
                           (BEulerOrder) g_rand_int_range (r, 0, B_EULER_N_ORDERS));
      if (g_rand_int_range (r, 0, 4) == 0)
        b_skeleton_bone (doc->skeleton, i)->rest_scale = b_vec3 (random_double (r), 1, 2);
      perm[i] = i;
    }
  /* A random tree over a random permutation of the indices. */
  for (guint i = n_bones; i > 1; i--)
    {
      guint j = (guint) g_rand_int_range (r, 0, (gint32) i), tmp = perm[i - 1];
      perm[i - 1] = perm[j];
      perm[j] = tmp;
    }
  for (guint k = 1; k < n_bones; k++)
    if (g_rand_int_range (r, 0, 20) != 0)
      b_skeleton_bone (doc->skeleton, perm[k])->parent
        = (int) perm[g_rand_int_range (r, 0, (gint32) k)];
  b_skeleton_update_order (doc->skeleton);

  for (guint c = 0; c < 3; c++)
    {
      random_name (r, name, sizeof name, "clip", c);
      BClip *clip = b_clip_new (name, g_rand_double_range (r, 0.01, 100),
                                c == 0 ? 29.97 : g_rand_double_range (r, 1, 120), n_bones);
      clip->loop = g_rand_boolean (r);
      b_document_add_clip (doc, clip);
    }
  for (guint total = 0; total < n_keys;)
    {
      BClip *clip = b_document_clip (doc, (guint) g_rand_int_range (r, 0, 3));
      BTrackKind kind = (BTrackKind) g_rand_int_range (r, 0, B_TRACK_N_KINDS);
      BTrack *track = b_clip_track (clip, (guint) g_rand_int_range (r, 0, (gint32) n_bones), kind);
      if (b_track_n_keys (track) > 0)
        continue;
      guint n = MIN (n_keys - total, (guint) g_rand_int_range (r, 1, 80));
      double t = g_rand_boolean (r) ? 0 : g_rand_double_range (r, 0, 2);
      for (guint i = 0; i < n; i++, t += g_rand_double_range (r, 1e-6, 0.1))
        {
          BKey key = random_key (r, kind);
          b_track_set_key (track, t, &key);
        }
      total += n;
    }
  return doc;
}

static void
test_random_round_trip (void)
{
  g_test_message ("seed %u", SEED);
  g_autoptr (BDocument) doc = random_document (SEED, 100, 10000);
  g_autofree char *message = NULL;
  guint keys = 0;

  for (guint c = 0; c < b_document_n_clips (doc); c++)
    keys += b_clip_n_keys (b_document_clip (doc, c));
  g_assert_cmpuint (keys, ==, 10000);
  if (!b_document_validate (doc, &message))
    g_error ("seed %u: generated document invalid: %s", SEED, message);
  assert_round_trip (doc);
}

static void
test_doubles (void)
{
  static const double special[] = {
    0.0, -0.0, 1.0, -1.0, 0.1, 1.0 / 3, 2.0 / 3, 1e-300, 1e300, 1.7976931348623157e308,
    2.2250738585072014e-308, 4.9406564584124654e-324, 123456789012345678.0, 9007199254740993.0,
    0.30000000000000004, G_PI, 100, 1e21, 1e-7,
  };
  g_autoptr (GRand) r = g_rand_new_with_seed (SEED);
  g_autoptr (GString) out = g_string_new (NULL);

  g_test_message ("seed %u", SEED);
  for (guint i = 0; i < 200000; i++)
    {
      double d = i < G_N_ELEMENTS (special) ? special[i] : random_double (r), back;
      g_string_truncate (out, 0);
      b_json_append_double (out, d);
      back = g_ascii_strtod (out->str, NULL);
      if (memcmp (&back, &d, sizeof d) != 0)
        g_error ("seed %u: %.17g printed as %s reads back as %.17g", SEED, d, out->str, back);
      /* JSON numbers: no "inf", no leading "+", no bare "." */
      g_assert_true (strspn (out->str, "-0123456789.e+") == out->len);
    }
  g_string_truncate (out, 0);
  b_json_append_double (out, 0.1);
  g_assert_cmpstr (out->str, ==, "0.1"); /* the shortest form, not 0.10000000000000001 */
  g_string_truncate (out, 0);
  b_json_append_double (out, -0.0);
  g_assert_cmpstr (out->str, ==, "-0");
}

typedef struct
{
  char *file;
  char *location; /* "LINE:COL: POINTER" */
  BIoError code;
  char *fragment;
} BadCase;

static void
bad_case_free (gpointer data)
{
  BadCase *c = data;
  g_free (c->file);
  g_free (c->location);
  g_free (c->fragment);
  g_free (c);
}

static void
test_bad_file (gconstpointer data)
{
  const BadCase *c = data;
  g_autofree char *path = g_test_build_filename (G_TEST_DIST, "io", "data", "broome-bad",
                                                 c->file, NULL);
  g_autoptr (GString) warnings = g_string_new ("earlier warning\n");
  g_autoptr (GError) error = NULL;
  g_autofree char *prefix = g_strdup_printf ("%s:%s: ", c->file, c->location);
  gsize length;
  g_autofree char *text = read_text (path, &length);
  BDocument *doc = b_broome_load_data (c->file, text, length, warnings, &error);

  g_assert_null (doc);
  g_assert_error (error, B_IO_ERROR, (gint) c->code);
  if (!g_str_has_prefix (error->message, prefix) || !strstr (error->message, c->fragment))
    g_error ("%s: expected \"%s...%s...\", got \"%s\"", c->file, prefix, c->fragment,
             error->message);
  g_assert_null (strchr (error->message, '\n'));
  /* A failed load adds no warnings. */
  g_assert_cmpstr (warnings->str, ==, "earlier warning\n");
}

static BIoError
code_from_name (const char *name)
{
  static const char *const names[] = { "parse", "invalid", "unsupported", "limit" };
  for (guint i = 0; i < G_N_ELEMENTS (names); i++)
    if (strcmp (name, names[i]) == 0)
      return (BIoError) i; /* same order as BIoError */
  g_error ("unknown error kind %s in MANIFEST", name);
}

static guint
add_bad_cases (void)
{
  g_autofree char *path = g_test_build_filename (G_TEST_DIST, "io", "data", "broome-bad",
                                                 "MANIFEST", NULL);
  g_autofree char *text = read_text (path, NULL);
  g_auto (GStrv) lines = g_strsplit (text, "\n", -1);
  guint n = 0;

  for (guint i = 0; lines[i] != NULL; i++)
    {
      if (lines[i][0] == '\0' || lines[i][0] == '#')
        continue;
      g_auto (GStrv) f = g_strsplit (lines[i], "\t", -1);
      g_assert_cmpuint (g_strv_length (f), ==, 4);
      BadCase *c = g_new0 (BadCase, 1);
      c->file = g_strdup (f[0]);
      c->location = g_strdup (f[1]);
      c->code = code_from_name (f[2]);
      c->fragment = g_strdup (f[3]);
      g_autofree char *test_path = g_strdup_printf ("/io/broome/bad/%s", c->file);
      g_test_add_data_func_full (test_path, c, test_bad_file, bad_case_free);
      n++;
    }
  return n;
}

#define MINIMAL_HEAD \
  "{\"format\": \"broome\", \"version\": 1, \"bones\": [\n" \
  "{\"name\": \"a\", \"parent\": null, \"rest_translation\": [0, 0, 0], " \
  "\"rest_rotation\": [0, 0, 0, 2], \"order\": \"XYZ\"}],\n" \
  "\"clips\": [{\"name\": \"c\", \"duration\": 1, \"key_rate\": 10, \"loop\": false, " \
  "\"tracks\": [{\"bone\": \"a\", \"channel\": \"rotation\", \"keys\": [\n"

/* Non-unit quaternions are normalized and sign flips undone, each with a located warning. */
static void
test_warnings (void)
{
  const char *text = MINIMAL_HEAD
    "{\"time\": 0, \"value\": [0, 0, 0.6, 0.8], \"interp\": \"slerp\"},\n"
    "{\"time\": 1, \"value\": [0, 0, -3, -4], \"interp\": \"slerp\"}]}]}]}\n";
  g_autoptr (GString) warnings = g_string_new (NULL);
  g_autoptr (BDocument) doc = load_text (text, warnings);
  const BTrack *t = b_clip_track (b_document_clip (doc, 0), 0, B_TRACK_ROTATION);
  g_auto (GStrv) lines = g_strsplit (warnings->str, "\n", -1);

  g_assert_cmpuint (g_strv_length (lines), ==, 4);
  g_assert_true (g_str_has_prefix (lines[0], "test.broome:2:79: /bones/0/rest_rotation: "));
  g_assert_true (g_str_has_prefix (lines[1], "test.broome:5:22: /clips/0/tracks/0/keys/1/value: "));
  g_assert_nonnull (strstr (lines[1], "length 5"));
  g_assert_true (g_str_has_prefix (lines[2], "test.broome:5:22: /clips/0/tracks/0/keys/1/value: "));
  g_assert_nonnull (strstr (lines[2], "sign"));
  g_assert_cmpstr (lines[3], ==, "");
  g_assert_cmpfloat (b_skeleton_bone (doc->skeleton, 0)->rest_rotation.w, ==, 1);
  BQuat q = b_track_key (t, 1)->value.q;
  g_assert_cmpfloat_with_epsilon (q.z, 0.6, 1e-15);
  g_assert_cmpfloat_with_epsilon (q.w, 0.8, 1e-15);
}

/* Loaders build a new document; the one the caller holds never changes. */
static void
test_failed_load_keeps_document (void)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = b_demo_load (&error);
  g_autoptr (BDocument) before = b_document_copy (doc);
  const char *bad
    = MINIMAL_HEAD "{\"time\": 0, \"value\": [0, 0, 0, 0], \"interp\": \"slerp\"}]}]}]}";

  g_assert_no_error (error);
  BDocument *other = b_broome_load_data ("bad.broome", bad, strlen (bad), NULL, &error);
  g_assert_null (other);
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_INVALID);
  g_assert_true (b_document_equal (doc, before));
}

/* More bones than B_IO_MAX_BONES is refused before any is built. */
static void
test_bone_limit (void)
{
  g_autoptr (GString) text = g_string_new ("{\"format\": \"broome\", \"version\": 1, \"bones\": [");
  g_autoptr (GError) error = NULL;

  for (guint i = 0; i <= B_IO_MAX_BONES; i++)
    g_string_append (text, i == 0 ? "0" : ",0");
  g_string_append (text, "], \"clips\": []}");
  g_assert_null (b_broome_load_data ("big.broome", text->str, text->len, NULL, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT);
  g_assert_true (g_str_has_prefix (error->message, "big.broome:1:45: /bones: "));
}

/* Many clips of many bones: each would hold a track per bone, so the product is limited. */
static void
test_clip_bone_limit (void)
{
  g_autoptr (GString) text = g_string_new ("{\"format\": \"broome\", \"version\": 1, \"bones\": [");
  g_autoptr (GError) error = NULL;
  guint n = 1025; /* 1025 * 1025 > B_IO_MAX_CLIP_BONES */

  g_assert_cmpuint (n * n, >, B_IO_MAX_CLIP_BONES);
  for (guint i = 0; i < n; i++)
    g_string_append_printf (text,
                            "%s{\"name\": \"b%u\", \"parent\": null, "
                            "\"rest_translation\": [0, 0, 0], "
                            "\"rest_rotation\": [0, 0, 0, 1], \"order\": \"XYZ\"}",
                            i == 0 ? "" : ",", i);
  g_string_append (text, "],\n\"clips\": [");
  for (guint i = 0; i < n; i++)
    g_string_append_printf (text,
                            "%s{\"name\": \"c%u\", \"duration\": 1, \"key_rate\": 1, "
                            "\"loop\": false, \"tracks\": []}",
                            i == 0 ? "" : ",", i);
  g_string_append (text, "]}");
  g_assert_null (b_broome_load_data ("many.broome", text->str, text->len, NULL, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT);
  g_assert_true (g_str_has_prefix (error->message, "many.broome:2:10: /clips: "));
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/io/broome/demo/round-trip", test_demo_round_trip);
  g_test_add_func ("/io/broome/demo/up-to-date", test_demo_up_to_date);
  g_test_add_func ("/io/broome/demo/scene", test_demo_scene);
  g_test_add_func ("/io/broome/round-trip/random", test_random_round_trip);
  g_test_add_func ("/io/broome/round-trip/doubles", test_doubles);
  g_test_add_func ("/io/broome/warnings", test_warnings);
  g_test_add_func ("/io/broome/failed-load-keeps-document", test_failed_load_keeps_document);
  g_test_add_func ("/io/broome/limit/bones", test_bone_limit);
  g_test_add_func ("/io/broome/limit/clip-bones", test_clip_bone_limit);
  g_assert_cmpuint (add_bad_cases (), >=, 30);
  return g_test_run ();
}
