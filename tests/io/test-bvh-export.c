/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH export: BVH -> Broome -> BVH -> Broome round trips of every shared file (default and
 * forced channel orders, other frame rates), continuity through gimbal lock and full turns,
 * in-betweens exported as they play, rest rotations, End Sites, scale, and the errors. */
#include <math.h>
#include <string.h>

#include "bvh-check.h"

#define DEG (G_PI / 180.0)

static BQuat
axis_quat (int axis, double degrees)
{
  double h = degrees * DEG / 2;
  BQuat q = { 0, 0, 0, cos (h) };
  (&q.x)[axis] = sin (h);
  return q;
}

/* R = R(axis a0, v0) R(a1, v1) R(a2, v2): the first factor outermost, as BVH lists them. */
static BQuat
product (int a0, double v0, int a1, double v1, int a2, double v2)
{
  return b_quat_mul (b_quat_mul (axis_quat (a0, v0), axis_quat (a1, v1)), axis_quat (a2, v2));
}

static guint
count (const char *text, const char *word)
{
  guint n = 0;
  for (const char *p = strstr (text, word); p; p = strstr (p + 1, word))
    n++;
  return n;
}

static guint
n_frames_of (const BDocument *doc)
{
  const BClip *clip = b_document_clip (doc, 0);
  return (guint) floor (clip->duration * clip->key_rate + 1e-9) + 1;
}

/* Largest change of any channel value (degrees or units) from one frame to the next. */
static double
max_step (const char *text)
{
  g_autofree char *message = NULL;
  g_autoptr (BvhRef) ref = bvh_ref_parse (text, &message);
  g_assert_nonnull (ref);
  double step = 0;
  for (guint f = 1; f < ref->n_frames; f++)
    for (guint c = 0; c < ref->n_channels; c++)
      step = MAX (step, fabs (ref->values[f * ref->n_channels + c]
                              - ref->values[(f - 1) * ref->n_channels + c]));
  return step;
}

static void
test_shared_round_trip (void)
{
  g_autoptr (GPtrArray) files = bvh_check_shared_files ();
  for (guint i = 0; i < files->len; i++)
    {
      const char *path = g_ptr_array_index (files, i);
      gsize length;
      g_autofree char *text1 = bvh_check_read (path, &length);
      g_autoptr (BDocument) doc1 = bvh_check_import (path, text1, length);
      g_autofree char *text2 = bvh_check_export (doc1, NULL, &length);
      g_autoptr (BDocument) doc2 = bvh_check_import (path, text2, length);
      const BClip *c1 = b_document_clip (doc1, 0), *c2 = b_document_clip (doc2, 0);
      g_assert_cmpfloat (c1->key_rate, ==, c2->key_rate);
      g_assert_cmpuint (n_frames_of (doc1), ==, n_frames_of (doc2));
      g_assert_cmpuint (b_clip_n_keys (c1), ==, b_clip_n_keys (c2));
      for (guint b = 0; b < b_skeleton_n_bones (doc1->skeleton); b++)
        {
          g_assert_cmpstr (b_skeleton_bone (doc1->skeleton, b)->name, ==,
                           b_skeleton_bone (doc2->skeleton, b)->name);
          g_assert_cmpint (b_skeleton_bone (doc1->skeleton, b)->order, ==,
                           b_skeleton_bone (doc2->skeleton, b)->order);
          /* The first frame keeps the file's own numbers. */
          const BTrack *r1 = b_clip_track (c1, b, B_TRACK_ROTATION);
          const BTrack *r2 = b_clip_track (c2, b, B_TRACK_ROTATION);
          for (int k = 0; k < 3 && b_track_n_keys (r1) > 0; k++)
            g_assert_cmpfloat_with_epsilon (b_track_key (r1, 0)->hint.v[k],
                                            b_track_key (r2, 0)->hint.v[k], 1e-12);
        }
      if (!bvh_check_against_reference (doc2, text2, 1e-9)
          || !bvh_check_same_motion (doc1, c1->key_rate, doc2, c2->key_rate, n_frames_of (doc1),
                                     1e-9, 1e-9))
        return;
      /* Continuous angles: never a wrap of 360 degrees between frames. */
      double step = max_step (text2);
      g_test_message ("%s: largest channel step %.3f (file: %.3f)", path, step, max_step (text1));
      g_assert_cmpfloat (step, <, 180);

      g_autofree char *text3 = bvh_check_export (doc2, NULL, &length);
      g_autoptr (BDocument) doc3 = bvh_check_import (path, text3, length);
      if (!bvh_check_same_motion (doc1, c1->key_rate, doc3, b_document_clip (doc3, 0)->key_rate,
                                  n_frames_of (doc1), 1e-9, 1e-9))
        return;
    }
}

static void
test_forced_orders (void)
{
  g_autoptr (GPtrArray) files = bvh_check_shared_files ();
  for (guint i = 0; i < files->len; i++)
    {
      const char *path = g_ptr_array_index (files, i);
      gsize length;
      g_autofree char *text = bvh_check_read (path, &length);
      g_autoptr (BDocument) doc = bvh_check_import (path, text, length);
      const BClip *clip = b_document_clip (doc, 0);
      for (int order = 0; order < B_EULER_N_ORDERS; order++)
        {
          BExportOptions options = { .bvh_order = order };
          if (b_euler_order_is_proper (order))
            {
              g_autoptr (GError) error = NULL;
              g_assert_null (b_bvh_to_string (doc, &options, &length, &error));
              g_assert_error (error, B_IO_ERROR, B_IO_ERROR_UNSUPPORTED);
              continue;
            }
          /* The static order with the same matrix, read from the letters directly. */
          char letters[4] = { 0 };
          for (int k = 0; k < 3; k++)
            letters[k] = (char) ('X'
                                 + b_euler_order_axis (
                                     order, b_euler_order_is_rotating (order) ? 2 - k : k));
          g_autofree char *out = bvh_check_export (doc, &options, &length);
          g_autoptr (BDocument) back = bvh_check_import (path, out, length);
          for (guint b = 0; b < b_skeleton_n_bones (back->skeleton); b++)
            if (b_track_n_keys (b_clip_track (b_document_clip (back, 0), b, B_TRACK_ROTATION)))
              g_assert_cmpstr (b_euler_order_name (b_skeleton_bone (back->skeleton, b)->order), ==,
                               letters);
          if (!bvh_check_same_motion (doc, clip->key_rate, back,
                                      b_document_clip (back, 0)->key_rate, n_frames_of (doc), 1e-9,
                                      1e-9))
            {
              g_test_message ("(%s forced to %s)", path, b_euler_order_name (order));
              return;
            }
        }
    }
}

static BDocument *
new_document (double duration, double key_rate)
{
  BDocument *doc = b_document_new ();
  b_document_add_clip (doc, b_clip_new ("clip", duration, key_rate, 0));
  return doc;
}

static void
set_rotation (BDocument *doc, guint bone, double t, BQuat q, BInterp interp)
{
  BKey key = b_key_rotation (q);
  key.interp = interp;
  b_track_set_key (b_clip_track (b_document_clip (doc, 0), bone, B_TRACK_ROTATION), t, &key);
}

static void
set_translation (BDocument *doc, guint bone, double t, BVec3 v, BInterp interp)
{
  BKey key = b_key_vector (v);
  key.interp = interp;
  b_track_set_key (b_clip_track (b_document_clip (doc, 0), bone, B_TRACK_TRANSLATION), t, &key);
}

/* Two bones whose middle angles pass through +-90 degrees, one key a frame: the export must
 * recompose to every key exactly and stay continuous across the lock. */
static void
test_gimbal_lock (void)
{
  g_autoptr (BDocument) doc = new_document (2, 30);
  b_document_add_bone (doc, "hip", -1, b_vec3 (0, 0, 0), b_quat_identity (), B_EULER_YXZ);
  b_document_add_bone (doc, "knee", 0, b_vec3 (0, -4, 0), b_quat_identity (), B_EULER_XYZ);
  b_document_add_bone (doc, "knee_end", 1, b_vec3 (0, -4, 0), b_quat_identity (), B_EULER_XYZ);
  double true_step = 0;
  for (guint f = 0; f <= 60; f++)
    {
      /* YXZ: R = Rz(v2) Rx(v1) Ry(v0); XYZ: R = Rz(v2) Ry(v1) Rx(v0). */
      double v0 = 40 * sin (f / 20.0), v1 = 60 + f, v2 = 20 + 0.5 * f;
      set_rotation (doc, 0, f / 30.0, product (2, v2, 0, v1, 1, v0), B_INTERP_SLERP);
      set_rotation (doc, 1, f / 30.0, product (2, -v2, 1, -v1, 0, v0), B_INTERP_SLERP);
      /* v1 moves 1, v2 0.5 degrees a frame; v0 up to 2. */
      if (f > 0)
        true_step = MAX (true_step, MAX (1.0, fabs (v0 - 40 * sin ((f - 1.0) / 20.0))));
    }
  gsize length;
  g_autofree char *text = bvh_check_export (doc, NULL, &length);
  g_assert_cmpuint (count (text, "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
                                 "Yrotation"),
                    ==, 1);
  g_assert_cmpuint (count (text, "CHANNELS 3 Zrotation Yrotation Xrotation"), ==, 1);
  double step = max_step (text);
  g_test_message ("largest step %.6f deg, the motion's own %.6f", step, true_step);
  g_assert_cmpfloat (step, <=, 2 * true_step);

  /* Exact: the text, read by the reference evaluator, is every key's rotation. */
  g_autofree char *message = NULL;
  g_autoptr (BvhRef) ref = bvh_ref_parse (text, &message);
  g_assert_nonnull (ref);
  g_assert_cmpuint (ref->n_frames, ==, 61);
  double local[3 * 9], world[3 * 3];
  for (guint f = 0; f <= 60; f++)
    {
      bvh_ref_pose (ref, f, world, local, NULL);
      for (guint b = 0; b < 2; b++)
        {
          BMat3 m = b_quat_to_mat3 (
              b_track_key (b_clip_track (b_document_clip (doc, 0), b, B_TRACK_ROTATION), f)
                  ->value.q);
          for (int k = 0; k < 9; k++)
            g_assert_cmpfloat_with_epsilon (local[b * 9 + k], m.m[k / 3][k % 3], 1e-12);
        }
    }
  g_autoptr (BDocument) back = bvh_check_import ("lock.bvh", text, length);
  bvh_check_same_motion (doc, 30, back, 30, 61, 1e-9, 1e-9);
}

/* Two full turns in 10 degree steps: the channel counts on to 720 instead of wrapping. */
static void
test_full_turns (void)
{
  g_autoptr (BDocument) doc = new_document (72 / 10.0, 10);
  b_document_add_bone (doc, "spinner", -1, b_vec3 (0, 0, 0), b_quat_identity (), B_EULER_ZXY);
  for (guint f = 0; f <= 72; f++)
    set_rotation (doc, 0, f / 10.0, product (1, 5, 0, -15, 2, 10.0 * f), B_INTERP_SLERP);
  gsize length;
  g_autofree char *text = bvh_check_export (doc, NULL, &length);
  g_autofree char *message = NULL;
  g_autoptr (BvhRef) ref = bvh_ref_parse (text, &message);
  g_assert_nonnull (ref);
  /* ZXY lists Yrotation Xrotation Zrotation after the positions. */
  for (guint f = 0; f <= 72; f++)
    {
      g_assert_cmpfloat_with_epsilon (bvh_ref_value (ref, f, 0, 3), 5, 1e-9);
      g_assert_cmpfloat_with_epsilon (bvh_ref_value (ref, f, 0, 4), -15, 1e-9);
      g_assert_cmpfloat_with_epsilon (bvh_ref_value (ref, f, 0, 5), 10.0 * f, 1e-9);
    }
}

/* Hold, Euler and cubic segments, sampled at a finer rate than the keys, export as they play
 * (the re-import at the frames equals b_sample_clip of the original there). */
static void
test_interpolations (void)
{
  g_autoptr (BDocument) doc = new_document (1.5, 2);
  b_document_add_bone (doc, "root", -1, b_vec3 (0, 1, 0), b_quat_identity (), B_EULER_XYZ);
  b_document_add_bone (doc, "arm", 0, b_vec3 (1, 0, 0), b_quat_identity (), B_EULER_ZXY);
  b_document_add_bone (doc, "arm_end", 1, b_vec3 (1, 0, 0), b_quat_identity (), B_EULER_XYZ);
  static const BInterp modes[] = { B_INTERP_HOLD, B_INTERP_EULER, B_INTERP_CUBIC, B_INTERP_SLERP };
  for (guint k = 0; k < 4; k++)
    {
      double t = k * 0.5;
      set_rotation (doc, 0, t, product (2, 30.0 * k, 1, 20.0 * k * k, 0, 10), modes[k]);
      set_rotation (doc, 1, t, product (1, -25.0 * k, 0, 40.0 * (k % 2), 2, 15), modes[3 - k]);
      set_translation (doc, 0, t, b_vec3 (t, t * t, -t), modes[(k + 2) % 4]);
    }
  BExportOptions options = { .bvh_order = -1, .fps = 20 };
  gsize length;
  g_autofree char *text = bvh_check_export (doc, &options, &length);
  g_assert_nonnull (strstr (text, "Frames: 31\n"));
  g_autoptr (BDocument) back = bvh_check_import ("interp.bvh", text, length);
  g_assert_cmpfloat (b_document_clip (back, 0)->key_rate, ==, 20);
  bvh_check_same_motion (doc, 20, back, 20, 31, 1e-9, 1e-9);
}

/* Rest rotations (as glTF brings them) are folded into the channels; keyless leaves become
 * End Sites, a leaf with keys stays a JOINT, a non-root with translation keys gets 6 channels;
 * every length is scaled. */
static void
test_rest_rotations_and_scale (void)
{
  g_autoptr (BDocument) doc = new_document (1, 4);
  BQuat r0 = product (0, 30, 1, 10, 2, 0), r1 = product (2, -45, 0, 5, 1, 0);
  b_document_add_bone (doc, "root", -1, b_vec3 (0, 1, 2), r0, B_EULER_XYZ);
  b_document_add_bone (doc, "mid", 0, b_vec3 (0, 2, 0), r1, B_EULER_rXYZ);
  b_document_add_bone (doc, "tip", 1, b_vec3 (0, 1.5, 0), r0, B_EULER_XYZ);
  b_document_add_bone (doc, "arm", 1, b_vec3 (1, 0, 0), r1, B_EULER_XYX);
  b_document_add_bone (doc, "slide", 0, b_vec3 (0, 0, 1), b_quat_identity (), B_EULER_YZX);
  for (guint k = 0; k <= 4; k++)
    {
      set_translation (doc, 0, k / 4.0, b_vec3 (k, 1, 2), B_INTERP_SLERP);
      set_rotation (doc, 3, k / 4.0, product (0, 10.0 * k, 2, 0, 1, 0), B_INTERP_SLERP);
      set_translation (doc, 4, k / 4.0, b_vec3 (0, 0.1 * k, 1), B_INTERP_SLERP);
    }
  BExportOptions options = { .bvh_order = -1, .scale = 2.5 };
  gsize length;
  g_autofree char *text = bvh_check_export (doc, &options, &length);
  g_assert_cmpuint (count (text, "End Site"), ==, 1);
  g_assert_cmpuint (count (text, "JOINT arm"), ==, 1);
  g_assert_cmpuint (count (text, "CHANNELS 6"), ==, 2);
  /* rXYZ is static ZYX (channels X Y Z); XYX cannot be written and falls back to ZXY. */
  g_assert_nonnull (strstr (text, "JOINT mid\n\t{\n\t\tOFFSET 0 5 0\n\t\tCHANNELS 3 Xrotation "
                                  "Yrotation Zrotation\n"));
  g_assert_nonnull (strstr (text, "CHANNELS 3 Zrotation Xrotation Yrotation\n"));
  g_autoptr (BDocument) back = bvh_check_import ("rest.bvh", text, length);
  static const char *const names[][2] = {
    { "root", "root" }, { "mid", "mid" },     { "tip", "mid_end" },
    { "arm", "arm" },   { "slide", "slide" },
  };
  g_autoptr (BPose) pa = b_pose_new (5);
  g_autoptr (BPose) pb = b_pose_new (5);
  for (guint f = 0; f <= 4; f++)
    {
      b_sample_clip (doc->skeleton, b_document_clip (doc, 0), f / 4.0, -1, NULL, pa);
      b_sample_clip (back->skeleton, b_document_clip (back, 0), f / 4.0, -1, NULL, pb);
      for (guint i = 0; i < G_N_ELEMENTS (names); i++)
        {
          int j = b_skeleton_find (back->skeleton, names[i][1]);
          g_assert_cmpint (j, >=, 0);
          BVec3 a = b_vec3_scale (b_pose_world_position (pa, i), 2.5);
          BVec3 b = b_pose_world_position (pb, (guint) j);
          g_assert_cmpfloat (b_vec3_length (b_vec3_sub (a, b)), <, 1e-9);
          if (i != 2)
            g_assert_cmpfloat (bvh_check_angle (pa->local[i].rotation, pb->local[j].rotation), <,
                               1e-9);
        }
    }
}

static void
test_frame_counts (void)
{
  /* Keys only at 0: one frame, whatever the duration. */
  g_autoptr (BDocument) doc = new_document (2, 30);
  b_document_add_bone (doc, "still", -1, b_vec3 (0, 0, 0), b_quat_identity (), B_EULER_XYZ);
  set_rotation (doc, 0, 0, product (2, 30, 1, 20, 0, 10), B_INTERP_SLERP);
  gsize length;
  g_autofree char *text = bvh_check_export (doc, NULL, &length);
  g_assert_nonnull (strstr (text, "Frames: 1\n"));
  g_assert_true (g_str_has_suffix (text, "\n0 0 0 30 20 10\n"));

  /* A clip without keys still writes its rest pose. */
  g_autoptr (BDocument) empty = new_document (2, 30);
  b_document_add_bone (empty, "rest", -1, b_vec3 (1, 2, 3), b_quat_identity (), B_EULER_XYZ);
  g_autofree char *rest = bvh_check_export (empty, NULL, &length);
  g_assert_nonnull (strstr (rest, "Frames: 1\n"));
  g_assert_true (g_str_has_suffix (rest, "\n0 0 0 0 0 0\n"));
  g_autoptr (BDocument) back = bvh_check_import ("rest.bvh", rest, length);
  g_assert_cmpfloat (b_document_clip (back, 0)->key_rate, ==, 30);

  /* Keys to the end: floor (duration * rate) + 1 frames. */
  set_rotation (doc, 0, 2, b_quat_identity (), B_INTERP_SLERP);
  g_autofree char *moving = bvh_check_export (doc, NULL, &length);
  g_assert_nonnull (strstr (moving, "Frames: 61\n"));
}

static void
progress (double fraction, gpointer user_data)
{
  GArray *seen = user_data;
  g_array_append_val (seen, fraction);
}

static void
test_errors (void)
{
  g_autoptr (BDocument) doc = new_document (1, 30);
  b_document_add_bone (doc, "a", -1, b_vec3 (0, 0, 0), b_quat_identity (), B_EULER_XYZ);
  set_rotation (doc, 0, 1, product (0, 90, 1, 0, 2, 0), B_INTERP_SLERP);
  gsize length;
  g_autoptr (GError) error = NULL;
  BExportOptions options = { .bvh_order = -1, .clip = "nope" };
  g_assert_null (b_bvh_to_string (doc, &options, &length, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_INVALID);
  g_clear_error (&error);

  options = (BExportOptions){ .bvh_order = B_EULER_ZXZ };
  g_assert_null (b_bvh_to_string (doc, &options, &length, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_UNSUPPORTED);
  g_clear_error (&error);

  g_autoptr (GCancellable) cancellable = g_cancellable_new ();
  g_cancellable_cancel (cancellable);
  options = (BExportOptions){ .bvh_order = -1, .cancellable = cancellable };
  g_assert_null (b_bvh_to_string (doc, &options, &length, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_CANCELLED);
  g_clear_error (&error);

  g_autoptr (GArray) seen = g_array_new (FALSE, FALSE, sizeof (double));
  options = (BExportOptions){
    .bvh_order = -1, .fps = 1000, .progress = progress, .progress_data = seen
  };
  g_autofree char *text = bvh_check_export (doc, &options, &length);
  g_assert_cmpuint (seen->len, >=, 2);
  for (guint i = 1; i < seen->len; i++)
    g_assert_cmpfloat (g_array_index (seen, double, i), >=, g_array_index (seen, double, i - 1));
  g_assert_cmpfloat (g_array_index (seen, double, seen->len - 1), ==, 1);

  g_autoptr (BDocument) no_clip = b_document_new ();
  b_document_add_bone (no_clip, "a", -1, b_vec3 (0, 0, 0), b_quat_identity (), B_EULER_XYZ);
  g_assert_null (b_bvh_to_string (no_clip, NULL, &length, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_INVALID);
}

/* Names that would break the grammar are cleaned; the clip option picks the clip. */
static void
test_names_and_clip_choice (void)
{
  g_autoptr (BDocument) doc = new_document (1, 1);
  b_document_add_bone (doc, "two\nlines {x}", -1, b_vec3 (0, 0, 0), b_quat_identity (),
                       B_EULER_XYZ);
  b_document_add_bone (doc, " Left Arm ", 0, b_vec3 (0, 1, 0), b_quat_identity (), B_EULER_XYZ);
  BClip *second = b_clip_new ("second", 1, 1, 2);
  BKey key = b_key_rotation (product (1, 33, 0, 0, 2, 0));
  b_track_set_key (b_clip_track (second, 1, B_TRACK_ROTATION), 0.0, &key);
  b_track_set_key (b_clip_track (second, 1, B_TRACK_ROTATION), 1.0, &key);
  b_document_add_clip (doc, second);
  BExportOptions options = { .bvh_order = -1, .clip = "second" };
  gsize length;
  g_autofree char *text = bvh_check_export (doc, &options, &length);
  g_assert_nonnull (strstr (text, "ROOT two_lines _x_\n"));
  g_assert_nonnull (strstr (text, "JOINT Left Arm\n"));
  g_autoptr (BDocument) back = bvh_check_import ("names.bvh", text, length);
  g_assert_cmpstr (b_skeleton_bone (back->skeleton, 1)->name, ==, "Left Arm");
  g_assert_nonnull (strstr (text, "Frames: 2\n"));
  g_assert_true (g_str_has_suffix (text, "\n0 0 0 0 0 0 0 33 0\n"));
}

static void
test_order_helpers (void)
{
  struct
  {
    const char *letters, *order;
  } good[] = {
    { "ZXY", "YXZ" }, { "zyx", "XYZ" }, { "XYZ", "ZYX" },
    { "YZX", "XZY" }, { "XZY", "YZX" }, { "YXZ", "ZXY" },
  };
  for (guint i = 0; i < G_N_ELEMENTS (good); i++)
    {
      BEulerOrder order;
      g_assert_true (b_bvh_order_from_channels (good[i].letters, &order));
      g_assert_cmpstr (b_euler_order_name (order), ==, good[i].order);
    }
  static const char *const bad[] = { "XYX", "XY", "XYZW", "ABC", "", "XXY" };
  for (guint i = 0; i < G_N_ELEMENTS (bad); i++)
    {
      BEulerOrder order = B_EULER_XYZ;
      g_assert_false (b_bvh_order_from_channels (bad[i], &order));
    }
  BEulerOrder out;
  g_assert_true (b_bvh_channel_order (B_EULER_rXYZ, TRUE, &out));
  g_assert_cmpint (out, ==, B_EULER_ZYX);
  g_assert_true (b_bvh_channel_order (B_EULER_rZXY, TRUE, &out));
  g_assert_cmpint (out, ==, B_EULER_YXZ);
  g_assert_true (b_bvh_channel_order (B_EULER_XZY, TRUE, &out));
  g_assert_cmpint (out, ==, B_EULER_XZY);
  g_assert_false (b_bvh_channel_order (B_EULER_rZXZ, TRUE, &out));
  g_assert_true (b_bvh_channel_order (B_EULER_rZXZ, FALSE, &out));
  g_assert_cmpint (out, ==, B_EULER_YXZ);
}

/* --export-fps: a 120 fps file written at 30 fps holds its in-betweens at those times. */
static void
test_other_rate (void)
{
  g_autofree char *path = bvh_check_shared_path ("walk.bvh");
  if (!path)
    return;
  gsize length;
  g_autofree char *text = bvh_check_read (path, &length);
  g_autoptr (BDocument) doc = bvh_check_import (path, text, length);
  BExportOptions options = { .bvh_order = -1, .fps = 30 };
  g_autofree char *out = bvh_check_export (doc, &options, &length);
  g_autoptr (BDocument) back = bvh_check_import (path, out, length);
  guint frames = (guint) floor (b_document_clip (doc, 0)->duration * 30 + 1e-9) + 1;
  g_assert_cmpuint (n_frames_of (back), ==, frames);
  bvh_check_same_motion (doc, 30, back, 30, frames, 1e-9, 1e-9);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/io/bvh/export/shared-round-trip", test_shared_round_trip);
  g_test_add_func ("/io/bvh/export/forced-orders", test_forced_orders);
  g_test_add_func ("/io/bvh/export/other-rate", test_other_rate);
  g_test_add_func ("/io/bvh/export/gimbal-lock", test_gimbal_lock);
  g_test_add_func ("/io/bvh/export/full-turns", test_full_turns);
  g_test_add_func ("/io/bvh/export/interpolations", test_interpolations);
  g_test_add_func ("/io/bvh/export/rest-rotations-and-scale", test_rest_rotations_and_scale);
  g_test_add_func ("/io/bvh/export/frame-counts", test_frame_counts);
  g_test_add_func ("/io/bvh/export/names-and-clip", test_names_and_clip_choice);
  g_test_add_func ("/io/bvh/export/order-helpers", test_order_helpers);
  g_test_add_func ("/io/bvh/export/errors", test_errors);
  return g_test_run ();
}
