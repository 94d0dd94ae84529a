/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Error-bounded key reduction: drop keys while the re-interpolated clip stays within an
 * angle of the original local rotations and a distance of the original world joint positions
 * at every original frame, then prove it by re-sampling the whole clip. */
#include "config.h"

#include <math.h>

#include "reduce.h"
#include "sample.h"

/* Without a distance bound, vector tracks lose only keys that linear interpolation
 * reproduces to this fraction of the skeleton's size: runs that are linear already. */
#define VECTOR_EXACT_FRACTION 1e-6
/* Each retry halves the distance-derived tolerances; after this many the clip is kept. */
#define MAX_TIGHTENINGS 16

typedef struct
{
  const BSkeleton *skeleton;
  const BClip *clip;
  double *times; /* the original frames: key-rate grid and every key time, sorted, unique */
  guint n_times;
} Frames;

static int
compare_doubles (gconstpointer a, gconstpointer b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

static void
frames_init (Frames *f, const BSkeleton *skeleton, const BClip *clip)
{
  g_autoptr (GArray) times = g_array_new (FALSE, FALSE, sizeof (double));
  guint n_grid = (guint) floor (clip->duration * clip->key_rate + 1e-9) + 1;
  for (guint i = 0; i < n_grid; i++)
    {
      double t = i / clip->key_rate;
      g_array_append_val (times, t);
    }
  for (guint b = 0; b < clip->bones->len; b++)
    for (int k = 0; k < B_TRACK_N_KINDS; k++)
      g_array_append_vals (times, b_clip_track (clip, b, k)->times->data,
                           b_track_n_keys (b_clip_track (clip, b, k)));
  g_array_sort (times, compare_doubles);
  guint n = 0;
  double *t = (double *) times->data;
  for (guint i = 0; i < times->len; i++)
    if (n == 0 || t[i] - t[n - 1] > 1e-9)
      t[n++] = t[i];
  f->skeleton = skeleton;
  f->clip = clip;
  f->n_times = n;
  f->times = g_memdup2 (t, n * sizeof (double));
}

/* Reach of each bone: the farthest rest-pose joint below it, so a rotation error of e
 * radians at the bone moves no descendant joint by more than about e * reach. Depth: how many
 * animated bones lie on the longest chain through it, since their errors add up. */
static void
chain_measures (const BSkeleton *s, double *reach, guint *depth)
{
  guint n = b_skeleton_n_bones (s);
  g_autoptr (BPose) pose = b_pose_new (n);
  b_pose_set_rest (pose, s);
  for (guint i = 0; i < n; i++)
    {
      reach[i] = 0;
      depth[i] = 1;
    }
  for (guint d = 0; d < n; d++)
    {
      BVec3 p = b_pose_world_position (pose, d);
      guint steps = 1;
      for (int a = b_skeleton_bone (s, d)->parent; a >= 0; a = b_skeleton_bone (s, a)->parent)
        {
          double r = b_vec3_length (b_vec3_sub (p, b_pose_world_position (pose, a)));
          reach[a] = MAX (reach[a], r);
          steps++;
        }
      /* Every bone on this root-to-d chain sees the whole chain's count of contributors. */
      for (int a = d; a >= 0; a = b_skeleton_bone (s, a)->parent)
        depth[a] = MAX (depth[a], steps);
    }
}

static double
skeleton_size (const BSkeleton *s)
{
  guint n = b_skeleton_n_bones (s);
  g_autoptr (BPose) pose = b_pose_new (n);
  b_pose_set_rest (pose, s);
  double size = 0;
  for (guint i = 0; i < n; i++)
    size = MAX (size, b_vec3_length (b_pose_world_position (pose, i)));
  return size > 0 ? size : 1;
}

static gboolean
removable_mode (const BKey *key)
{
  /* Keys that shape their neighbours' segments (splines, Euler lerps) or carry turns stay. */
  return (key->interp == B_INTERP_SLERP || key->interp == B_INTERP_HOLD) && key->turns == 0;
}

static double
value_error (const BTrack *track, const BKey *a, const BKey *b, double u, const BKey *truth)
{
  if (track->kind == B_TRACK_ROTATION)
    {
      BQuat q = a->interp == B_INTERP_HOLD ? a->value.q : b_quat_slerp (a->value.q, b->value.q, u);
      return b_quat_angle_between (q, truth->value.q);
    }
  BVec3 v = a->interp == B_INTERP_HOLD ? a->value.v : b_vec3_lerp (a->value.v, b->value.v, u);
  return b_vec3_length (b_vec3_sub (v, truth->value.v));
}

/* Greedy: from each kept key, reach as far as the next key can while every original frame
 * in between stays within tolerance of what the original track plays there. */
static BTrack *
reduce_track (const BTrack *track, const Frames *f, BEulerOrder order, double tolerance)
{
  guint n = b_track_n_keys (track);
  if (n <= 2)
    return b_track_copy (track);

  /* What the original plays at every frame (as keys, so errors compare like with like). */
  g_autofree BKey *truth = g_new (BKey, f->n_times);
  guint cursor = 0;
  for (guint i = 0; i < f->n_times; i++)
    truth[i] = track->kind == B_TRACK_ROTATION
                 ? b_key_rotation (b_sample_rotation (track, f->times[i], order, -1, &cursor))
                 : b_key_vector (b_sample_vector (track, f->times[i], -1, &cursor));

  g_autoptr (GArray) keep = g_array_new (FALSE, FALSE, sizeof (guint));
  guint anchor = 0, frame = 0;
  g_array_append_val (keep, anchor);
  while (anchor < n - 1)
    {
      const BKey *a = b_track_key (track, anchor);
      double ta = b_track_time (track, anchor);
      guint next = anchor + 1;
      if (removable_mode (a))
        {
          while (frame < f->n_times && f->times[frame] <= ta + 1e-12)
            frame++;
          for (guint j = anchor + 2; j < n; j++)
            {
              /* Every key skipped must be of a kind we may drop, with the anchor's mode. */
              const BKey *skipped = b_track_key (track, j - 1);
              if (!removable_mode (skipped) || skipped->interp != a->interp)
                break;
              const BKey *b = b_track_key (track, j);
              double tb = b_track_time (track, j);
              gboolean ok = TRUE;
              for (guint k = frame; k < f->n_times && f->times[k] < tb - 1e-12 && ok; k++)
                ok = value_error (track, a, b, (f->times[k] - ta) / (tb - ta), &truth[k])
                     <= tolerance;
              if (!ok)
                break;
              next = j;
            }
        }
      g_array_append_val (keep, next);
      anchor = next;
    }

  if (keep->len == n)
    return b_track_copy (track);
  BTrack *out = b_track_new (track->kind);
  for (guint i = 0; i < keep->len; i++)
    {
      guint k = g_array_index (keep, guint, i);
      b_track_set_key (out, b_track_time (track, k), b_track_key (track, k));
    }
  return out;
}

void
b_clip_measure_error (const BSkeleton *skeleton, const BClip *reference, const BClip *candidate,
                      const double *times, guint n_times, double *max_angle,
                      double *max_distance)
{
  guint n = b_skeleton_n_bones (skeleton);
  g_autoptr (BPose) pa = b_pose_new (n);
  g_autoptr (BPose) pb = b_pose_new (n);
  g_autoptr (BSampleCursor) ca = b_sample_cursor_new (n);
  g_autoptr (BSampleCursor) cb = b_sample_cursor_new (n);
  double angle = 0, distance = 0;

  for (guint i = 0; i < n_times; i++)
    {
      b_sample_clip (skeleton, reference, times[i], -1, ca, pa);
      b_sample_clip (skeleton, candidate, times[i], -1, cb, pb);
      for (guint b = 0; b < n; b++)
        {
          angle = MAX (angle, b_quat_angle_between (pa->local[b].rotation, pb->local[b].rotation));
          BVec3 d = b_vec3_sub (b_pose_world_position (pa, b), b_pose_world_position (pb, b));
          distance = MAX (distance, b_vec3_length (d));
        }
    }
  if (max_angle != NULL)
    *max_angle = angle;
  if (max_distance != NULL)
    *max_distance = distance;
}

static BClip *
reduce_with (const Frames *f, const double *rot_tol, const double *vec_tol)
{
  BClip *out = b_clip_copy (f->clip);
  for (guint b = 0; b < f->clip->bones->len; b++)
    for (int k = 0; k < B_TRACK_N_KINDS; k++)
      {
        const BTrack *track = b_clip_track (f->clip, b, k);
        double tol = k == B_TRACK_ROTATION ? rot_tol[b] : vec_tol[b];
        b_clip_set_track (out, b, k,
                          reduce_track (track, f, b_skeleton_bone (f->skeleton, b)->order, tol));
      }
  return out;
}

BClip *
b_clip_reduce (const BSkeleton *skeleton, const BClip *clip, double max_angle,
               double max_distance, BExportReport *report)
{
  g_return_val_if_fail (skeleton != NULL && clip != NULL, NULL);
  g_return_val_if_fail (clip->bones->len == b_skeleton_n_bones (skeleton), NULL);

  guint n = b_skeleton_n_bones (skeleton);
  Frames f;
  frames_init (&f, skeleton, clip);
  g_autofree double *reach = g_new (double, n);
  g_autofree guint *depth = g_new (guint, n);
  g_autofree double *rot_tol = g_new (double, n);
  g_autofree double *vec_tol = g_new (double, n);
  chain_measures (skeleton, reach, depth);
  double exact = VECTOR_EXACT_FRACTION * skeleton_size (skeleton);
  gboolean angle_bound = max_angle > 0, distance_bound = max_distance > 0;

  BClip *best = NULL;
  double angle = 0, distance = 0;
  /* The chain share is a worst case (all errors adding up in line); start bolder and let
   * the measurement decide, halving until the bound holds. */
  double factor = distance_bound ? 8 : 1;
  for (int attempt = 0; attempt <= MAX_TIGHTENINGS && best == NULL; attempt++, factor *= 0.5)
    {
      for (guint b = 0; b < n; b++)
        {
          /* The distance budget is shared by every animated bone on the chain. */
          double share = factor * max_distance / depth[b];
          double r = angle_bound ? max_angle : G_MAXDOUBLE;
          if (distance_bound && reach[b] > 0)
            r = MIN (r, share / reach[b]);
          rot_tol[b] = r == G_MAXDOUBLE ? G_PI : r;
          vec_tol[b] = distance_bound ? share : exact;
        }
      BClip *candidate = reduce_with (&f, rot_tol, vec_tol);
      b_clip_measure_error (skeleton, clip, candidate, f.times, f.n_times, &angle, &distance);
      if ((!angle_bound || angle <= max_angle) && (!distance_bound || distance <= max_distance))
        best = candidate;
      else
        b_clip_free (candidate);
    }
  if (best == NULL)
    {
      /* Never reached in practice (the last factor, 2^-13, keeps almost every key), but the
       * promise is a bound, so the original is the answer when nothing else meets it. */
      best = b_clip_copy (clip);
      angle = distance = 0;
    }

  if (report != NULL)
    {
      report->keys_before = b_clip_n_keys (clip);
      report->keys_after = b_clip_n_keys (best);
      report->max_angle_error = angle;
      report->max_distance_error = distance;
    }
  g_free (f.times);
  return best;
}
