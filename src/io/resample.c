/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Resampling a clip at a fixed rate ("store 10 fps, play 30+"), and the export preparation
 * that chains resampling and key reduction over a copy of the document. */
#include "config.h"

#include <math.h>

#include "reduce.h"
#include "sample.h"

/* Sub-steps used to follow a segment's path between two new keys, so that a segment that
 * turns more than 180 deg between them keeps its turns instead of taking the short way. */
#define PATH_STEPS 8

static guint
grid_count (double duration, double fps)
{
  /* The 1e-9 keeps a last frame that lands on the duration up to rounding. */
  return (guint) floor (duration * fps + 1e-9) + 1;
}

static double
grid_time (guint i, double fps)
{
  return i / fps;
}

/* How far the original track turns between t0 and t1 following its path, and the axis (in
 * the parent's frame, as BKey.turn_axis) it sets off about. */
static double
path_angle (const BTrack *track, double t0, double t1, BEulerOrder order, guint *cursor,
            BVec3 *direction)
{
  double total = 0;
  BQuat prev = b_sample_rotation (track, t0, order, -1, cursor);
  *direction = b_vec3 (1, 0, 0);
  for (int s = 1; s <= PATH_STEPS; s++)
    {
      double t = t0 + (t1 - t0) * s / PATH_STEPS;
      BQuat q = b_sample_rotation (track, t, order, -1, cursor);
      double step = b_quat_angle_between (prev, q);
      if (total == 0 && step > B_KEY_EQUAL_ANGLE)
        {
          BQuat d = b_quat_align (b_quat_mul (q, b_quat_conjugate (prev)), b_quat_identity ());
          *direction = b_vec3_normalize (b_vec3 (d.x, d.y, d.z));
        }
      total += step;
      prev = q;
    }
  return total;
}

/* Extra turns (BKey.turns) that make the segment from a to b travel `along` radians setting off
 * about `direction`, where the shortest way would not. */
static int
segment_turns (BQuat a, BQuat b, double along, BVec3 direction, gboolean *equal)
{
  BQuat d = b_quat_align (b_quat_mul (b, b_quat_conjugate (a)), b_quat_identity ());
  BVec3 v = b_vec3 (d.x, d.y, d.z);
  double theta = 2 * atan2 (b_vec3_length (v), d.w);
  *equal = theta < B_KEY_EQUAL_ANGLE;
  if (*equal)
    return (int) floor (along / (2 * G_PI) + 0.5);
  /* Setting off against the shortest axis means the path goes the other way round. */
  double sign = b_vec3_dot (direction, v) >= 0 ? 1 : -1;
  return (int) floor ((sign * along - theta) / (2 * G_PI) + 0.5);
}

static BTrack *
resample_rotation (const BTrack *track, const double *times, guint n, BEulerOrder order)
{
  BTrack *out = b_track_new (B_TRACK_ROTATION);
  guint cursor = 0, path_cursor = 0;
  BEuler hint = { { 0, 0, 0 } };
  gboolean have_hint = FALSE;

  for (guint i = 0; i < n; i++)
    {
      BQuat q = b_sample_rotation (track, times[i], order, -1, &cursor);
      BKey key = b_key_rotation (q);
      /* Keep the typed numbers' branch going so dialogs stay continuous. */
      int src = b_track_find_key (track, times[i], 1e-9);
      if (src >= 0 && b_track_key (track, src)->has_hint)
        hint = b_track_key (track, src)->hint;
      else
        hint = have_hint ? b_euler_from_quat_hint (q, order, hint) : b_euler_from_quat (q, order);
      have_hint = TRUE;
      key.hint = hint;
      key.has_hint = TRUE;
      guint index = b_track_set_key (out, times[i], &key);

      if (i > 0)
        {
          BKey *prev = b_track_key (out, index - 1);
          BVec3 direction;
          double along = path_angle (track, times[i - 1], times[i], order, &path_cursor,
                                     &direction);
          gboolean equal;
          int turns = segment_turns (prev->value.q, q, along, direction, &equal);
          if (turns != 0)
            {
              prev->turns = turns;
              if (equal)
                prev->turn_axis = direction;
            }
        }
    }
  b_track_make_continuous (out);
  return out;
}

static BTrack *
resample_vector (const BTrack *track, const double *times, guint n)
{
  BTrack *out = b_track_new (track->kind);
  guint cursor = 0;
  for (guint i = 0; i < n; i++)
    {
      BKey key = b_key_vector (b_sample_vector (track, times[i], -1, &cursor));
      b_track_set_key (out, times[i], &key);
    }
  return out;
}

BClip *
b_clip_resample (const BSkeleton *skeleton, const BClip *clip, double fps)
{
  g_return_val_if_fail (skeleton != NULL && clip != NULL, NULL);
  g_return_val_if_fail (fps > 0 && isfinite (fps), NULL);

  double end = clip->duration;
  guint n = grid_count (end, fps);
  g_autofree double *times = g_new (double, n + 1);
  for (guint i = 0; i < n; i++)
    times[i] = grid_time (i, fps);
  /* A duration off the grid still gets its own last key, so the clip ends where it did. */
  if (end - times[n - 1] > 1e-9)
    times[n++] = end;

  BClip *out = b_clip_copy (clip);
  out->key_rate = fps;
  for (guint b = 0; b < clip->bones->len; b++)
    for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
      {
        const BTrack *track = b_clip_track (clip, b, kind);
        if (b_track_n_keys (track) == 0)
          continue;
        BTrack *fresh = kind == B_TRACK_ROTATION
                          ? resample_rotation (track, times, n, b_skeleton_bone (skeleton, b)->order)
                          : resample_vector (track, times, n);
        b_clip_set_track (out, b, kind, fresh);
      }
  return out;
}

BDocument *
b_document_prepare_export (const BDocument *doc, const BExportOptions *options,
                           BExportReport *report)
{
  g_return_val_if_fail (doc != NULL && options != NULL, NULL);

  BDocument *out = b_document_copy (doc);
  BExportReport total = { 0 };
  for (guint c = 0; c < out->clips->len; c++)
    {
      BClip *clip = g_ptr_array_index (out->clips, c);
      if (options->clip != NULL && g_strcmp0 (clip->name, options->clip) != 0)
        {
          total.keys_before += b_clip_n_keys (clip);
          total.keys_after += b_clip_n_keys (clip);
          continue;
        }
      const BClip *original = b_document_clip (doc, c);
      BClip *work = clip;
      guint before = b_clip_n_keys (original);
      BExportReport one = { before, before, 0, 0 };

      if (options->fps > 0)
        work = b_clip_resample (out->skeleton, original, options->fps);
      if (options->reduce_angle > 0 || options->reduce_distance > 0)
        {
          BClip *reduced = b_clip_reduce (out->skeleton, work, options->reduce_angle,
                                          options->reduce_distance, &one);
          if (work != clip)
            b_clip_free (work);
          work = reduced;
        }
      one.keys_before = before;
      one.keys_after = b_clip_n_keys (work);
      if (work != clip)
        {
          /* Measure against the original clip at its own frames, not the resampled one. */
          g_autoptr (GArray) times = g_array_new (FALSE, FALSE, sizeof (double));
          guint n = grid_count (original->duration, original->key_rate);
          for (guint i = 0; i < n; i++)
            {
              double t = grid_time (i, original->key_rate);
              g_array_append_val (times, t);
            }
          b_clip_measure_error (out->skeleton, original, work, (double *) times->data, times->len,
                                &one.max_angle_error, &one.max_distance_error);
          g_ptr_array_index (out->clips, c) = work;
          b_clip_free (clip);
        }
      total.keys_before += one.keys_before;
      total.keys_after += one.keys_after;
      total.max_angle_error = MAX (total.max_angle_error, one.max_angle_error);
      total.max_distance_error = MAX (total.max_distance_error, one.max_distance_error);
    }
  if (report != NULL)
    *report = total;
  return out;
}
