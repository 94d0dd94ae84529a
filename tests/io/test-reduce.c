/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of resampling and error-bounded key reduction: the bounds hold when re-measured here,
 * independently of the reducer's own report. */
#include <math.h>

#include "bvh.h"
#include "reduce.h"
#include "sample.h"

#define DEG (G_PI / 180.0)

/* A chain of n bones along +Y, each 1 unit long. */
static BDocument *
make_chain (guint n, double duration, double rate)
{
  BDocument *doc = b_document_new ();
  for (guint i = 0; i < n; i++)
    {
      char name[16];
      g_snprintf (name, sizeof name, "b%u", i);
      b_document_add_bone (doc, name, (int) i - 1, b_vec3 (0, i == 0 ? 0 : 1, 0),
                           b_quat_identity (), B_EULER_XYZ);
    }
  b_document_add_clip (doc, b_clip_new ("clip", duration, rate, n));
  return doc;
}

static void
key_rotation (BClip *clip, guint bone, double t, BQuat q)
{
  BKey key = b_key_rotation (q);
  b_track_set_key (b_clip_track (clip, bone, B_TRACK_ROTATION), t, &key);
}

/* Max local-rotation angle and world-position distance, measured directly. */
static void
measure (const BDocument *doc, const BClip *a, const BClip *b, double *angle, double *dist)
{
  guint n = b_skeleton_n_bones (doc->skeleton);
  g_autoptr (BPose) pa = b_pose_new (n);
  g_autoptr (BPose) pb = b_pose_new (n);
  *angle = *dist = 0;
  guint frames = (guint) floor (a->duration * a->key_rate + 1e-9) + 1;
  for (guint f = 0; f < frames; f++)
    {
      double t = f / a->key_rate;
      b_sample_clip (doc->skeleton, a, t, -1, NULL, pa);
      b_sample_clip (doc->skeleton, b, t, -1, NULL, pb);
      for (guint i = 0; i < n; i++)
        {
          /* The relative rotation conj(a) * b, its angle by atan2 (acos is blind near 0). */
          BQuat r = pa->local[i].rotation, c = pb->local[i].rotation;
          double w = r.w * c.w + r.x * c.x + r.y * c.y + r.z * c.z;
          double x = r.w * c.x - r.x * c.w - r.y * c.z + r.z * c.y;
          double y = r.w * c.y + r.x * c.z - r.y * c.w - r.z * c.x;
          double z = r.w * c.z - r.x * c.y + r.y * c.x - r.z * c.w;
          *angle = MAX (*angle, 2 * atan2 (sqrt (x * x + y * y + z * z), fabs (w)));
          BMat4 wa = pa->world[i], wb = pb->world[i];
          double dx = wa.m[0][3] - wb.m[0][3], dy = wa.m[1][3] - wb.m[1][3],
                 dz = wa.m[2][3] - wb.m[2][3];
          *dist = MAX (*dist, sqrt (dx * dx + dy * dy + dz * dz));
        }
    }
}

static void
test_linear_spin_collapses (void)
{
  g_autoptr (BDocument) doc = make_chain (1, 2.0, 30);
  BClip *clip = b_document_clip (doc, 0);
  /* 90 deg over 2 s at constant speed: slerp between the ends reproduces every frame. */
  for (guint f = 0; f <= 60; f++)
    key_rotation (clip, 0, f / 30.0, b_quat_from_axis_angle (b_vec3 (0, 1, 0), f / 60.0 * G_PI / 2));
  BExportReport report;
  g_autoptr (BClip) reduced = b_clip_reduce (doc->skeleton, clip, 0.01 * DEG, 0, &report);
  g_assert_cmpuint (report.keys_before, ==, 61);
  g_assert_cmpuint (report.keys_after, ==, 2);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (reduced, 0, B_TRACK_ROTATION)), ==, 2);
  double angle, dist;
  measure (doc, clip, reduced, &angle, &dist);
  g_assert_cmpfloat (angle, <, 1e-9);
}

static void
test_angle_bound_holds (void)
{
  const double tolerances[] = { 0.1, 0.5, 1.0 };
  for (guint k = 0; k < G_N_ELEMENTS (tolerances); k++)
    {
      g_autoptr (BDocument) doc = make_chain (3, 4.0, 30);
      BClip *clip = b_document_clip (doc, 0);
      for (guint b = 0; b < 3; b++)
        for (guint f = 0; f <= 120; f++)
          {
            double t = f / 30.0;
            BEuler e = b_euler (0.8 * sin (1.3 * t + b), 0.5 * sin (2.1 * t), 0.3 * cos (0.7 * t * b));
            key_rotation (clip, b, t, b_euler_to_quat (e, B_EULER_XYZ));
          }
      double tol = tolerances[k] * DEG;
      BExportReport report;
      g_autoptr (BClip) reduced = b_clip_reduce (doc->skeleton, clip, tol, 0, &report);
      double angle, dist;
      measure (doc, clip, reduced, &angle, &dist);
      g_test_message ("tolerance %.2f deg: %u -> %u keys, measured %.4f deg", tolerances[k],
                      report.keys_before, report.keys_after, angle / DEG);
      g_assert_cmpfloat (angle, <=, tol);
      g_assert_cmpfloat (fabs (angle - report.max_angle_error), <, 1e-12);
      g_assert_cmpuint (report.keys_after, <, report.keys_before / 2);
      g_assert_cmpuint (report.keys_after, ==, b_clip_n_keys (reduced));
    }
}

static void
test_distance_bound_holds (void)
{
  g_autoptr (BDocument) doc = make_chain (6, 3.0, 30);
  BClip *clip = b_document_clip (doc, 0);
  for (guint b = 0; b < 6; b++)
    for (guint f = 0; f <= 90; f++)
      {
        double t = f / 30.0;
        key_rotation (clip, b, t,
                      b_quat_from_axis_angle (b_vec3 (1, 0.2 * b, 0), 0.6 * sin (2 * t + 0.5 * b)));
      }
  const double max_distance = 0.001;
  BExportReport report;
  g_autoptr (BClip) reduced = b_clip_reduce (doc->skeleton, clip, 5 * DEG, max_distance, &report);
  double angle, dist;
  measure (doc, clip, reduced, &angle, &dist);
  g_test_message ("%u -> %u keys, %.3g units", report.keys_before, report.keys_after, dist);
  g_assert_cmpfloat (dist, <=, max_distance);
  g_assert_cmpfloat (angle, <=, 5 * DEG);
  g_assert_cmpuint (report.keys_after, <, report.keys_before);
}

static void
test_special_keys_kept (void)
{
  g_autoptr (BDocument) doc = make_chain (1, 1.0, 10);
  BClip *clip = b_document_clip (doc, 0);
  for (guint f = 0; f <= 10; f++)
    key_rotation (clip, 0, f / 10.0, b_quat_from_axis_angle (b_vec3 (0, 0, 1), f * 0.01));
  BTrack *track = b_clip_track (clip, 0, B_TRACK_ROTATION);
  /* A cubic key in the middle shapes its neighbours: it and its segment must survive. */
  b_track_key (track, 5)->interp = B_INTERP_CUBIC;
  g_autoptr (BClip) reduced = b_clip_reduce (doc->skeleton, clip, 1 * DEG, 0, NULL);
  BTrack *out = b_clip_track (reduced, 0, B_TRACK_ROTATION);
  g_assert_cmpint (b_track_find_key (out, 0.5, 1e-9), >=, 0);
  g_assert_cmpint (b_track_find_key (out, 0.6, 1e-9), >=, 0);
}

static void
test_resample (void)
{
  g_autoptr (BDocument) doc = make_chain (2, 1.0, 10);
  BClip *clip = b_document_clip (doc, 0);
  for (guint f = 0; f <= 10; f++)
    key_rotation (clip, 1, f / 10.0, b_quat_from_axis_angle (b_vec3 (1, 0, 0), sin (f * 0.7)));
  BKey tkey = b_key_vector (b_vec3 (0, 0, 0));
  b_track_set_key (b_clip_track (clip, 0, B_TRACK_TRANSLATION), 0, &tkey);
  tkey = b_key_vector (b_vec3 (3, 0, 0));
  b_track_set_key (b_clip_track (clip, 0, B_TRACK_TRANSLATION), 1, &tkey);

  g_autoptr (BClip) fast = b_clip_resample (doc->skeleton, clip, 30);
  g_assert_cmpfloat (fast->key_rate, ==, 30);
  BTrack *rot = b_clip_track (fast, 1, B_TRACK_ROTATION);
  g_assert_cmpuint (b_track_n_keys (rot), ==, 31);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (fast, 0, B_TRACK_SCALE)), ==, 0);
  for (guint i = 0; i < b_track_n_keys (rot); i++)
    {
      double t = b_track_time (rot, i);
      g_assert_cmpfloat (fabs (t - i / 30.0), <, 1e-12);
      BQuat want = b_sample_rotation (b_clip_track (clip, 1, B_TRACK_ROTATION), t, B_EULER_XYZ, -1,
                                      NULL);
      g_assert_cmpfloat (b_quat_angle_between (b_track_key (rot, i)->value.q, want), <, 1e-12);
      g_assert_true (b_track_key (rot, i)->has_hint);
    }
  BVec3 mid = b_sample_vector (b_clip_track (fast, 0, B_TRACK_TRANSLATION), 0.5, -1, NULL);
  g_assert_cmpfloat (fabs (mid.x - 1.5), <, 1e-12);
}

static void
test_resample_keeps_turns (void)
{
  g_autoptr (BDocument) doc = make_chain (1, 1.0, 1);
  BClip *clip = b_document_clip (doc, 0);
  BTrack *track = b_clip_track (clip, 0, B_TRACK_ROTATION);
  key_rotation (clip, 0, 0, b_quat_identity ());
  key_rotation (clip, 0, 1, b_quat_identity ());
  b_track_key (track, 0)->turns = 2;
  b_track_key (track, 0)->turn_axis = b_vec3 (0, 0, 1);
  /* Two keys a second apart cannot hold two turns; at 2 fps each half second is one turn. */
  g_autoptr (BClip) slow = b_clip_resample (doc->skeleton, clip, 2);
  BTrack *out = b_clip_track (slow, 0, B_TRACK_ROTATION);
  g_assert_cmpuint (b_track_n_keys (out), ==, 3);
  BQuat eighth = b_sample_rotation (out, 1.0 / 8, B_EULER_XYZ, -1, NULL);
  BQuat want = b_quat_from_axis_angle (b_vec3 (0, 0, 1), G_PI / 2);
  g_assert_cmpfloat (b_quat_angle_between (eighth, want), <, 1e-6);
}

static void
test_prepare_export_report (void)
{
  g_autoptr (BDocument) doc = make_chain (2, 2.0, 30);
  BClip *clip = b_document_clip (doc, 0);
  for (guint f = 0; f <= 60; f++)
    key_rotation (clip, 1, f / 30.0, b_quat_from_axis_angle (b_vec3 (0, 1, 0), f / 60.0));
  BClip *other = b_clip_new ("other", 1, 10, 2);
  b_document_add_clip (doc, other);
  key_rotation (other, 0, 0, b_quat_identity ());
  key_rotation (other, 0, 0.5, b_quat_identity ());
  key_rotation (other, 0, 1, b_quat_identity ());

  BExportOptions options;
  b_export_options_init (&options);
  options.reduce_angle = 0.1 * DEG;
  options.clip = "clip";
  BExportReport report;
  g_autoptr (BDocument) out = b_document_prepare_export (doc, &options, &report);
  g_assert_cmpuint (report.keys_before, ==, 61 + 3);
  g_assert_cmpuint (report.keys_after, ==, 2 + 3); /* "other" was not asked for */
  g_assert_cmpfloat (report.max_angle_error, <=, 0.1 * DEG);
  /* The source document is untouched. */
  g_assert_cmpuint (b_clip_n_keys (b_document_clip (doc, 0)), ==, 61);
  g_assert_cmpuint (b_clip_n_keys (b_document_clip (out, 1)), ==, 3);
}

static void
test_shared_bvh (void)
{
  const char *dir = g_getenv ("BROOME_SHARED_DATA");
  g_autofree char *bvh_dir = g_build_filename (dir ? dir : ".", "bvh", NULL);
  g_autoptr (GDir) d = g_dir_open (bvh_dir, 0, NULL);
  if (d == NULL)
    {
      g_test_skip ("shared BVH data not found");
      return;
    }
  const char *name;
  while ((name = g_dir_read_name (d)) != NULL)
    {
      g_autofree char *path = g_build_filename (bvh_dir, name, NULL);
      g_autofree char *data = NULL;
      gsize len;
      g_assert_true (g_file_get_contents (path, &data, &len, NULL));
      g_autoptr (GError) error = NULL;
      g_autoptr (BDocument) doc = b_bvh_load_data (path, data, len, &error);
      g_assert_no_error (error);
      const BClip *clip = b_document_clip (doc, 0);
      /* 0.5 deg and 1 mm; the files are in centimetres. */
      BExportReport report;
      g_autoptr (BClip) reduced = b_clip_reduce (doc->skeleton, clip, 0.5 * DEG, 0.1, &report);
      double angle, dist;
      measure (doc, clip, reduced, &angle, &dist);
      g_test_message ("%s: %u -> %u keys, %.3f deg, %.4f cm", name, report.keys_before,
                      report.keys_after, angle / DEG, dist);
      g_assert_cmpfloat (angle, <=, 0.5 * DEG);
      g_assert_cmpfloat (dist, <=, 0.1);
      g_assert_cmpuint (report.keys_after, <, report.keys_before);
    }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/io/reduce/linear-spin-collapses", test_linear_spin_collapses);
  g_test_add_func ("/io/reduce/angle-bound", test_angle_bound_holds);
  g_test_add_func ("/io/reduce/distance-bound", test_distance_bound_holds);
  g_test_add_func ("/io/reduce/special-keys-kept", test_special_keys_kept);
  g_test_add_func ("/io/reduce/shared-bvh", test_shared_bvh);
  g_test_add_func ("/io/resample/30fps", test_resample);
  g_test_add_func ("/io/resample/keeps-turns", test_resample_keeps_turns);
  g_test_add_func ("/io/export/prepare-report", test_prepare_export_report);
  return g_test_run ();
}
