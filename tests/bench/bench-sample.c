/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark (not a test): microseconds per pose of b_sample_clip_local (the local transform of
 * every bone, the work three.js's AnimationMixer.update and ozz's SamplingJob do) for 100 and
 * 1000 bones, forward playback at 60 Hz and random seeks, for hold, slerp and cubic keys, with
 * the sampled rotations' error against an exact evaluation, and on its own the time of
 * b_pose_compute_world (the world transforms b_sample_clip adds).
 * Usage: bench-sample [--json=FILE] [--write-clip=PREFIX] [--only=BONES-INTERP]
 * (PREFIX-100.json, PREFIX-1000.json: the slerp clips as JSON keyframes, for the three.js peer;
 * --only=1000-hold,1000-slerp runs those cases alone, for profiling them apart from the
 * others). */
#include "bench-common.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sample.h"

#include "../common/exact-slerp.h"

#define DURATION 10.0
#define KEY_RATE 30.0
#define PLAY_RATE 60.0
#define RUNS 9
#define SEED 8008

static volatile double sink;

typedef struct
{
  guint n_bones;
  BInterp interp;
  double forward_us, random_us;
  double cold_us;   /* the first forward pass with a new cursor (its tables still empty) */
  double world_us;  /* b_pose_compute_world alone, not included in either figure */
  double max_error; /* radians, against the exact evaluation of the interpolation */
} Result;

/* The reference for one bone at t: found by a linear scan (not the sampler's search), then
 * the key (hold), the long-double slerp, or squad from the core's own control points. */
static void
reference (const BTrack *track, double t, BInterp interp, long double out[4])
{
  guint n = b_track_n_keys (track), i = 0;
  BQuat q;

  if (t <= b_track_time (track, 0) || t >= b_track_time (track, n - 1))
    {
      q = b_track_key (track, t <= b_track_time (track, 0) ? 0 : n - 1)->value.q;
      interp = B_INTERP_HOLD;
    }
  else
    {
      while (b_track_time (track, i + 1) <= t)
        i++;
      q = b_track_key (track, i)->value.q;
    }
  if (interp == B_INTERP_HOLD)
    {
      long double l = sqrtl ((long double) q.x * q.x + (long double) q.y * q.y
                             + (long double) q.z * q.z + (long double) q.w * q.w);
      out[0] = q.x / l, out[1] = q.y / l, out[2] = q.z / l, out[3] = q.w / l;
      return;
    }
  double t0 = b_track_time (track, i), t1 = b_track_time (track, i + 1);
  double u = (t - t0) / (t1 - t0);
  BQuat q1 = b_track_key (track, i + 1)->value.q;
  if (interp == B_INTERP_SLERP)
    {
      exact_slerp (q, q1, u, out);
      return;
    }
  BQuat qp = i > 0 ? b_quat_align (b_track_key (track, i - 1)->value.q, q) : q;
  BQuat a1 = b_quat_align (q1, q);
  BQuat qn = i + 2 < n ? b_quat_align (b_track_key (track, i + 2)->value.q, a1) : a1;
  BQuat r = b_quat_squad (q, a1, b_quat_squad_control (qp, q, a1),
                          b_quat_squad_control (q, a1, qn), u);
  out[0] = r.x, out[1] = r.y, out[2] = r.z, out[3] = r.w;
}

static double
pose_error (const BDocument *doc, const BPose *pose, double t, BInterp interp)
{
  const BClip *clip = b_document_clip (doc, 0);
  double worst = 0;

  for (guint b = 0; b < pose->n_bones; b++)
    {
      long double want[4];
      reference (b_clip_track (clip, b, B_TRACK_ROTATION), t, interp, want);
      worst = MAX (worst, angle_to (pose->local[b].rotation, want, NULL));
    }
  return worst;
}

/* us per pose over n_poses poses at times[], median of RUNS runs. */
static double
time_poses (const BDocument *doc, const double *times, guint n_poses, BSampleCursor *cursor,
            BPose *pose)
{
  const BClip *clip = b_document_clip (doc, 0);
  double runs[RUNS];

  for (guint r = 0; r < RUNS; r++)
    {
      double t0 = bench_cpu_seconds ();
      for (guint i = 0; i < n_poses; i++)
        b_sample_clip_local (doc->skeleton, clip, times[i], -1, cursor, pose);
      runs[r] = (bench_cpu_seconds () - t0) * 1e6 / n_poses;
      sink += pose->local[pose->n_bones - 1].rotation.x;
    }
  return bench_median (runs, RUNS);
}

static Result
run_case (guint n_bones, BInterp interp, const char *clip_json)
{
  g_autoptr (BDocument) doc = bench_mocap_document (n_bones, DURATION, KEY_RATE, interp, SEED);
  const BClip *clip = b_document_clip (doc, 0);
  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n_bones);
  g_autoptr (BPose) pose = b_pose_new (n_bones);
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED + n_bones);
  /* Enough poses that a run takes milliseconds, whole passes over the clip. */
  guint per_pass = (guint) (DURATION * PLAY_RATE);
  guint n_poses = n_bones >= 1000 ? per_pass : 4 * per_pass;
  double *forward = g_new (double, n_poses), *random = g_new (double, n_poses);
  Result res = { n_bones, interp, 0, 0, 0, 0, 0 };

  if (clip_json != NULL)
    {
      g_autoptr (GError) error = NULL;
      if (!bench_write_clip_json (doc, clip_json, &error))
        g_printerr ("%s\n", error->message);
    }
  for (guint i = 0; i < n_poses; i++)
    {
      forward[i] = (i % per_pass) / PLAY_RATE;
      random[i] = g_rand_double_range (rand, 0, DURATION);
    }

  /* Accuracy first, over one forward pass and a share of the seeks, with fresh state. */
  for (guint i = 0; i < per_pass; i++)
    {
      b_sample_clip_local (doc->skeleton, clip, forward[i], -1, cursor, pose);
      res.max_error = MAX (res.max_error, pose_error (doc, pose, forward[i], interp));
    }
  for (guint i = 0; i < n_poses; i += 7)
    {
      b_sample_clip_local (doc->skeleton, clip, random[i], -1, cursor, pose);
      res.max_error = MAX (res.max_error, pose_error (doc, pose, random[i], interp));
    }

  {
    /* The cursor keeps each segment's constants once computed: a player looping a clip, or
     * scrubbing over it, pays for them on the first pass only. That pass on its own: */
    double runs[RUNS];
    for (guint r = 0; r < RUNS; r++)
      {
        g_autoptr (BSampleCursor) fresh = b_sample_cursor_new (n_bones);
        double t0 = bench_cpu_seconds ();
        for (guint i = 0; i < per_pass; i++)
          b_sample_clip_local (doc->skeleton, clip, forward[i], -1, fresh, pose);
        runs[r] = (bench_cpu_seconds () - t0) * 1e6 / per_pass;
      }
    res.cold_us = bench_median (runs, RUNS);
  }
  res.forward_us = time_poses (doc, forward, n_poses, cursor, pose);
  res.random_us = time_poses (doc, random, n_poses, cursor, pose);
  {
    double runs[RUNS];
    for (guint r = 0; r < RUNS; r++)
      {
        double t0 = bench_cpu_seconds ();
        for (guint i = 0; i < n_poses; i++)
          b_pose_compute_world (pose, doc->skeleton);
        runs[r] = (bench_cpu_seconds () - t0) * 1e6 / n_poses;
      }
    res.world_us = bench_median (runs, RUNS);
  }
  g_free (forward);
  g_free (random);
  return res;
}

int
main (int argc, char **argv)
{
  static const guint sizes[] = { 100, 1000 };
  static const BInterp interps[] = { B_INTERP_HOLD, B_INTERP_SLERP, B_INTERP_CUBIC };
  const char *json = NULL, *clip_prefix = NULL, *only = NULL;
  Result results[G_N_ELEMENTS (sizes) * G_N_ELEMENTS (interps)];
  guint n = 0;

  for (int i = 1; i < argc; i++)
    {
      if (g_str_has_prefix (argv[i], "--json="))
        json = argv[i] + 7;
      else if (g_str_has_prefix (argv[i], "--write-clip="))
        clip_prefix = argv[i] + 13;
      else if (g_str_has_prefix (argv[i], "--only="))
        only = argv[i] + 7;
      else
        {
          g_printerr ("usage: %s [--json=FILE] [--write-clip=PREFIX] [--only=BONES-INTERP]\n",
                      argv[0]);
          return 2;
        }
    }

  printf ("pose sampling (b_sample_clip_local: local transforms; world: b_pose_compute_world "
          "alone), us per pose (thread CPU time), median of %d runs; clip %g s, keys at %g Hz, "
          "playback at %g Hz\n",
          RUNS, DURATION, KEY_RATE, PLAY_RATE);
  printf ("%6s %7s %12s %12s %12s %10s %14s\n", "bones", "interp", "forward us", "random us",
          "1st pass us", "world us", "max error rad");
  for (guint s = 0; s < G_N_ELEMENTS (sizes); s++)
    for (guint k = 0; k < G_N_ELEMENTS (interps); k++)
      {
        g_autofree char *name = g_strdup_printf (",%u-%s,", sizes[s], b_interp_name (interps[k]));
        g_autofree char *list = g_strdup_printf (",%s,", only ? only : "");
        if (only != NULL && strstr (list, name) == NULL)
          continue;
        g_autofree char *path = clip_prefix && interps[k] == B_INTERP_SLERP
                                    ? g_strdup_printf ("%s-%u.json", clip_prefix, sizes[s])
                                    : NULL;
        Result r = run_case (sizes[s], interps[k], path);
        results[n++] = r;
        printf ("%6u %7s %12.3f %12.3f %12.3f %10.3f %14.2g\n", r.n_bones,
                b_interp_name (r.interp), r.forward_us, r.random_us, r.cold_us, r.world_us,
                r.max_error);
        fflush (stdout);
      }

  if (json != NULL)
    {
      FILE *f = fopen (json, "w");
      if (f == NULL)
        {
          g_printerr ("%s: cannot write\n", json);
          return 1;
        }
      fprintf (f, "{\"duration\":%g,\"key_rate\":%g,\"play_rate\":%g,\"cases\":[", DURATION,
               KEY_RATE, PLAY_RATE);
      for (guint i = 0; i < n; i++)
        fprintf (f,
                 "%s{\"bones\":%u,\"interp\":\"%s\",\"forward_us\":%.6g,\"random_us\":%.6g,"
                 "\"first_pass_us\":%.6g,\"world_us\":%.6g,\"max_error_rad\":%.6g}",
                 i ? "," : "", results[i].n_bones, b_interp_name (results[i].interp),
                 results[i].forward_us, results[i].random_us, results[i].cold_us,
                 results[i].world_us, results[i].max_error);
      fprintf (f, "]}\n");
      fclose (f);
    }
  return 0;
}
