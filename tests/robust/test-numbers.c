/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numbers in, numbers out: random hostile tracks (huge and denormal times and values,
 * zero-length and huge quaternions, hostile tangents and turns) either fail b_track_validate or
 * sample to finite values at any time; documents with extreme values either fail to export
 * with an error or export to files without NaN or infinity that load back. */
#include <glib/gstdio.h>
#include <math.h>
#include <string.h>

#include "robust-util.h"
#include "sample.h"

#define SEED 7031u
#define N_TRACKS 3000

/* Values a hostile file or a careless caller might hand over. */
static const double hostile[] = {
  0,      -0.0,  1,      -1,      0.5,         1e-310, -4.9e-324, 2.2e-308,
  1e-300, 1e300, -1e300, 1.7e308, -1.7e308,    1e154,  1e-154,    3.4e38,
  1e15,   1e-15, G_PI,   1e6,     -123456.789, 7e307,  1e-5,      G_MAXDOUBLE,
};

static double
pick (GRand *r)
{
  /* Half the time an ordinary number, so that ordinary segments meet hostile ones. */
  if (g_rand_boolean (r))
    return g_rand_double_range (r, -10, 10);
  return hostile[g_rand_int_range (r, 0, G_N_ELEMENTS (hostile))];
}

static BQuat
pick_quat (GRand *r)
{
  switch (g_rand_int_range (r, 0, 4))
    {
    case 0:
      return b_quat (0, 0, 0, 0);
    case 1:
      return b_quat (pick (r), pick (r), pick (r), pick (r));
    case 2:
      return b_quat_normalize (b_quat (pick (r), pick (r), pick (r), pick (r)));
    default:
      return b_quat_from_axis_angle (b_vec3 (g_rand_double (r), 1, 0), pick (r));
    }
}

static BTrack *
hostile_track (GRand *r, BTrackKind kind)
{
  BTrack *track = b_track_new (kind);
  guint n = g_rand_int_range (r, 1, 6);
  double t = pick (r);

  for (guint i = 0; i < n; i++)
    {
      BKey key = kind == B_TRACK_ROTATION ? b_key_rotation (pick_quat (r))
                                          : b_key_vector (b_vec3 (pick (r), pick (r), pick (r)));
      key.interp = g_rand_int_range (r, 0, B_INTERP_N_MODES);
      if (g_rand_int_range (r, 0, 3) == 0)
        {
          key.has_tangents = TRUE;
          key.in_tangent = b_quat (pick (r), pick (r), pick (r), pick (r));
          key.out_tangent = b_quat (pick (r), pick (r), pick (r), pick (r));
        }
      if (kind == B_TRACK_ROTATION && g_rand_int_range (r, 0, 4) == 0)
        {
          key.turns = g_rand_int_range (r, -B_KEY_MAX_TURNS, B_KEY_MAX_TURNS + 1);
          key.turn_axis = b_vec3 (pick (r), pick (r), pick (r));
        }
      /* Appended as a loader would (no normalizing, no realignment), with times that grow
       * by hostile steps, so some collide (and fail validation) and some are far apart. */
      g_array_append_val (track->times, t);
      g_array_append_val (track->keys, key);
      t = g_rand_boolean (r) ? t + fabs (pick (r)) : nextafter (t, INFINITY);
    }
  return track;
}

static gboolean
finite_quat (BQuat q)
{
  return isfinite (q.x) && isfinite (q.y) && isfinite (q.z) && isfinite (q.w);
}

static gboolean
finite_vec3 (BVec3 v)
{
  return isfinite (v.x) && isfinite (v.y) && isfinite (v.z);
}

static void
dump_track (const BTrack *track)
{
  for (guint k = 0; k < b_track_n_keys (track); k++)
    {
      const BKey *key = b_track_key (track, k);
      g_printerr ("key %u: t %.17g value (%.17g, %.17g, %.17g, %.17g) interp %d tangents %d "
                  "(%g %g %g %g / %g %g %g %g) turns %d axis (%g %g %g)\n",
                  k, b_track_time (track, k), key->value.q.x, key->value.q.y, key->value.q.z,
                  key->value.q.w, key->interp, key->has_tangents, key->in_tangent.x,
                  key->in_tangent.y, key->in_tangent.z, key->in_tangent.w, key->out_tangent.x,
                  key->out_tangent.y, key->out_tangent.z, key->out_tangent.w, key->turns,
                  key->turn_axis.x, key->turn_axis.y, key->turn_axis.z);
    }
}

static void
check_samples (GRand *r, const BTrack *track, guint index)
{
  guint n = b_track_n_keys (track);
  double first = b_track_time (track, 0), last = b_track_time (track, n - 1);
  double times[16];
  guint n_times = 0;

  times[n_times++] = first;
  times[n_times++] = last;
  times[n_times++] = -1e300;
  times[n_times++] = 1e300;
  times[n_times++] = nextafter (first, -INFINITY);
  times[n_times++] = nextafter (last, INFINITY);
  times[n_times++] = first + (last - first) * 0.5;
  times[n_times++] = pick (r);
  for (guint i = 0; i + 1 < n && n_times < G_N_ELEMENTS (times); i++)
    {
      double a = b_track_time (track, i), b = b_track_time (track, i + 1);
      times[n_times++] = a + (b - a) * g_rand_double (r);
    }
  for (guint k = 0; k < n_times; k++)
    for (int interp = -1; interp < B_INTERP_N_MODES; interp++)
      {
        BEulerOrder order = (BEulerOrder)g_rand_int_range (r, 0, B_EULER_N_ORDERS);
        guint cursor = 0;
        if (!isfinite (times[k]))
          continue;
        if (track->kind == B_TRACK_ROTATION)
          {
            BQuat q = b_sample_rotation (track, times[k], order, interp, &cursor);
            if (!finite_quat (q) || fabs (b_quat_length (q) - 1) > 1e-9)
              dump_track (track);
            if (!finite_quat (q) || fabs (b_quat_length (q) - 1) > 1e-9)
              g_error ("seed %u, track %u (%u keys), interp %d, t = %.17g: rotation (%g, %g, "
                       "%g, %g)",
                       SEED, index, n, interp, times[k], q.x, q.y, q.z, q.w);
          }
        else
          {
            BVec3 v = b_sample_vector (track, times[k], interp, &cursor);
            /* Vectors may be as large as their keys, but never NaN or infinite. */
            if (!finite_vec3 (v))
              dump_track (track);
            if (!finite_vec3 (v))
              g_error ("seed %u, track %u (%u keys), interp %d, t = %.17g: %s (%g, %g, %g)", SEED,
                       index, n, interp, times[k], b_track_kind_name (track->kind), v.x, v.y, v.z);
          }
      }
}

/* The property: validate accepts only what samples to finite values everywhere. */
static void
test_hostile_tracks (void)
{
  g_autoptr (GRand) r = g_rand_new_with_seed (SEED);
  guint accepted = 0, zero_refused = 0;

  g_test_message ("seed %u", SEED);
  for (guint i = 0; i < N_TRACKS; i++)
    {
      g_autoptr (BTrack) track = hostile_track (r, (BTrackKind)(i % B_TRACK_N_KINDS));
      g_autofree char *message = NULL;
      gboolean zero = FALSE;

      for (guint k = 0; k < b_track_n_keys (track) && track->kind == B_TRACK_ROTATION; k++)
        if (b_quat_dot (b_track_key (track, k)->value.q, b_track_key (track, k)->value.q) == 0)
          zero = TRUE;
      if (!b_track_validate (track, &message))
        {
          g_assert_nonnull (message);
          zero_refused += zero;
          continue;
        }
      /* A zero-length quaternion has no direction to normalize to: validate must refuse it. */
      if (zero)
        g_error ("seed %u, track %u: a zero quaternion passed validation", SEED, i);
      accepted++;
      /* Rotations as every loader and command hands them over: normalized, hemispheres
       * aligned (validate accepts other lengths because loaders normalize after it). */
      if (track->kind == B_TRACK_ROTATION)
        {
          for (guint k = 0; k < b_track_n_keys (track); k++)
            b_track_key (track, k)->value.q = b_quat_normalize (b_track_key (track, k)->value.q);
          b_track_make_continuous (track);
        }
      check_samples (r, track, i);
    }
  g_test_message ("%u of %u hostile tracks valid and sampled; %u with a zero quaternion refused",
                  accepted, N_TRACKS, zero_refused);
  /* The generator must exercise both sides of the property. */
  g_assert_cmpuint (accepted, >, N_TRACKS / 10);
  g_assert_cmpuint (zero_refused, >, 0);
}

/* A looping clip played at any finite time maps into [0, duration). */
static void
test_clip_time (void)
{
  static const double durations[] = { 1e-300, 4.9e-324, 1, 1e300, G_MAXDOUBLE };
  static const double times[] = { 0, -0.0, 1e-320, -1e-320, 1, -1, 1e300, -1e300, G_MAXDOUBLE };

  for (guint d = 0; d < G_N_ELEMENTS (durations); d++)
    for (guint t = 0; t < G_N_ELEMENTS (times); t++)
      {
        g_autoptr (BClip) clip = b_clip_new ("loop", durations[d], 30, 0);
        clip->loop = TRUE;
        double m = b_clip_map_time (clip, times[t]);
        if (!isfinite (m) || m < 0 || !(m < durations[d] || m == 0))
          g_error ("duration %g, t = %g: mapped to %.17g", durations[d], times[t], m);
      }
}

/* The Euler filter follows a hint by whole turns only while that stays exact: a file's
 * 1e300 degrees must not turn the next key into garbage (BVH export starts from the hint). */
static void
test_huge_hint (void)
{
  static const double hints[] = { 1e300, -1.7e308, 1e20, 1e7, -1e6 };
  static const double targets[] = { 0, 0.3, -2.5, G_PI_2 };

  for (guint h = 0; h < G_N_ELEMENTS (hints); h++)
    for (guint t = 0; t < G_N_ELEMENTS (targets); t++)
      for (int order = 0; order < B_EULER_N_ORDERS; order++)
        {
          BEuler hint = b_euler (hints[h], -hints[h] * 0.5, 0.25);
          BQuat q = b_euler_to_quat (b_euler (targets[t], 0.1, -targets[t]), order);
          BEuler e = b_euler_from_quat_hint (q, order, hint);
          double d = b_quat_angle_between (b_euler_to_quat (e, order), q);
          if (!(d <= 1e-9))
            g_error ("hint %g, order %s: the triple (%g, %g, %g) is %g rad from the rotation",
                     hints[h], b_euler_order_name (order), e.v[0], e.v[1], e.v[2], d);
        }
}

G_GNUC_NULL_TERMINATED static BDocument *
one_bone_document (const char *first_field, ...)
{
  BDocument *doc = b_document_new ();
  BClip *clip;
  va_list args;

  b_document_add_bone (doc, "a", -1, b_vec3 (0, 1, 0), b_quat_identity (), B_EULER_XYZ);
  b_document_add_bone (doc, "b", 0, b_vec3 (0, 1, 0), b_quat_identity (), B_EULER_XYZ);
  clip = b_clip_new ("c", 1, 30, 2);
  b_document_add_clip (doc, clip);
  va_start (args, first_field);
  for (const char *f = first_field; f != NULL; f = va_arg (args, const char *))
    {
      double v = va_arg (args, double);
      BBone *bone = b_skeleton_bone (doc->skeleton, 1);
      BTrack *tr = b_clip_track (clip, 1, B_TRACK_TRANSLATION);
      if (strcmp (f, "rest") == 0)
        bone->rest_translation = b_vec3 (v, -v, v);
      else if (strcmp (f, "translation") == 0)
        {
          BKey a = b_key_vector (b_vec3 (v, 0, -v)), b = b_key_vector (b_vec3 (-v, v, 0));
          b_track_set_key (tr, 0, &a);
          b_track_set_key (tr, 1, &b);
        }
      else if (strcmp (f, "cubic") == 0)
        {
          BKey a = b_key_vector (b_vec3 (0, 0, 0)), b = b_key_vector (b_vec3 (1, 1, 1));
          a.interp = B_INTERP_CUBIC;
          a.has_tangents = b.has_tangents = TRUE;
          a.out_tangent = b.in_tangent = b_quat (v, v, v, 0);
          b_track_set_key (tr, 0, &a);
          b_track_set_key (tr, 1, &b);
        }
      else if (strcmp (f, "time") == 0)
        {
          BKey a = b_key_vector (b_vec3 (0, 0, 0)), b = b_key_vector (b_vec3 (1, 1, 1));
          b_track_set_key (tr, 0, &a);
          b_track_set_key (tr, v, &b);
          clip->duration = v;
        }
      else
        g_assert_not_reached ();
    }
  va_end (args);
  g_autofree char *message = NULL;
  if (!b_document_validate (doc, &message))
    g_error ("test document invalid: %s", message);
  return doc;
}

/* A number token in a text file: "nan" or "inf" in any case, with a sign or not. */
static gboolean
has_non_finite_token (const char *text, gsize length)
{
  for (gsize i = 0; i + 3 <= length; i++)
    if ((g_ascii_strncasecmp (text + i, "nan", 3) == 0
         || g_ascii_strncasecmp (text + i, "inf", 3) == 0)
        && (i == 0 || !g_ascii_isalpha (text[i - 1])))
      return TRUE;
  return FALSE;
}

typedef struct
{
  const char *name;
  double scale;
  BDocument *(*make) (void);
} ExportCase;

static BDocument *
huge_rest (void)
{
  return one_bone_document ("rest", 1e308, NULL);
}

static BDocument *
huge_translation (void)
{
  return one_bone_document ("translation", 1.7e308, NULL);
}

static BDocument *
opposite_rest_and_translation (void)
{
  /* BVH writes position channels relative to the OFFSET: 1.7e308 - (-1.7e308) overflows. */
  return one_bone_document ("rest", -1.7e308, "translation", 1.7e308, NULL);
}

static BDocument *
huge_tangents (void)
{
  return one_bone_document ("cubic", 1e308, NULL);
}

static BDocument *
float32_edge (void)
{
  return one_bone_document ("translation", 3.4e38, "rest", 3.4e38, NULL);
}

static BDocument *
long_clip (void)
{
  return one_bone_document ("time", 1e300, NULL);
}

static BDocument *
tiny_values (void)
{
  return one_bone_document ("translation", 4.9e-324, "rest", 1e-310, NULL);
}

static const ExportCase export_cases[] = {
  { "huge-rest", 1, huge_rest },
  { "huge-rest-scaled", 10, huge_rest },
  { "huge-translation", 1, huge_translation },
  { "opposite-rest-translation", 1, opposite_rest_and_translation },
  { "huge-tangents", 1, huge_tangents },
  { "float32-edge", 1, float32_edge },
  { "float32-edge-scaled", 2, float32_edge },
  { "long-clip", 1, long_clip },
  { "tiny-values", 1, tiny_values },
  { "tiny-values-scaled", 1e-10, tiny_values },
};

static const char *const export_files[] = { "x.broome", "x.bvh", "x.gltf", "x.glb" };

/* Refused with an error, or written finite and loadable: never NaN or infinity in a file. */
static void
test_export_finite (gconstpointer data)
{
  const ExportCase *c = data;
  g_autofree char *folder = robust_make_folder ();
  g_autoptr (BDocument) doc = c->make ();

  for (guint f = 0; f < G_N_ELEMENTS (export_files); f++)
    {
      g_autofree char *path = g_build_filename (folder, export_files[f], NULL);
      g_autoptr (GError) error = NULL;
      g_autofree char *text = NULL;
      BExportOptions options;
      gsize length;

      b_export_options_init (&options);
      options.scale = c->scale;
      if (!b_io_save (doc, path, &options, NULL, &error))
        {
          g_assert_nonnull (error);
          g_assert_true (error->domain == B_IO_ERROR);
          g_test_message ("%s %s: refused: %s", c->name, export_files[f], error->message);
          g_assert_false (g_file_test (path, G_FILE_TEST_EXISTS));
          continue;
        }
      g_assert_no_error (error);
      g_file_get_contents (path, &text, &length, &error);
      g_assert_no_error (error);
      if (!g_str_has_suffix (path, ".glb") && has_non_finite_token (text, length))
        g_error ("%s %s: the file holds a non-finite number:\n%.3000s", c->name, export_files[f],
                 text);
      g_autoptr (BDocument) back = b_io_load (path, &error);
      if (back == NULL)
        g_error ("%s %s: written but does not load: %s", c->name, export_files[f], error->message);
      g_test_message ("%s %s: written and read back", c->name, export_files[f]);
      g_remove (path);
    }
  robust_remove_folder (folder);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/robust/numbers/hostile-tracks", test_hostile_tracks);
  g_test_add_func ("/robust/numbers/clip-time", test_clip_time);
  g_test_add_func ("/robust/numbers/huge-hint", test_huge_hint);
  for (guint i = 0; i < G_N_ELEMENTS (export_cases); i++)
    {
      g_autofree char *name = g_strdup_printf ("/robust/numbers/export/%s", export_cases[i].name);
      g_test_add_data_func (name, &export_cases[i], test_export_finite);
    }
  return g_test_run ();
}
