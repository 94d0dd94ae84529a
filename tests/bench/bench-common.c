/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Timing helpers and the seeded mocap-like clip the C benchmarks and the JavaScript peers
 * share. */
#include "bench-common.h"

#include <math.h>
#include <stdlib.h>
#include <time.h>

double
bench_cpu_seconds (void)
{
  struct timespec ts;

  clock_gettime (CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

double
bench_wall_seconds (void)
{
  struct timespec ts;

  clock_gettime (CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;

  return x < y ? -1 : x > y;
}

double
bench_percentile (double *values, guint n, double p)
{
  g_return_val_if_fail (n > 0, NAN);
  qsort (values, n, sizeof values[0], cmp_double);
  /* Nearest rank. */
  guint k = (guint) ceil (p * n);
  return values[CLAMP (k, 1, n) - 1];
}

double
bench_median (double *values, guint n)
{
  g_return_val_if_fail (n > 0, NAN);
  qsort (values, n, sizeof values[0], cmp_double);
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

BDocument *
bench_mocap_document (guint n_bones, double duration, double key_rate, BInterp interp,
                      guint32 seed)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);
  BDocument *doc = b_document_new ();
  guint n_keys = (guint) floor (duration * key_rate + 1e-9) + 1;

  for (guint b = 0; b < n_bones; b++)
    {
      g_autofree char *name = g_strdup_printf ("bone%u", b);
      /* Chains of four (a limb, a finger) each hanging from a random earlier bone. */
      int parent = b == 0            ? -1
                   : b % 4 == 1      ? g_rand_int_range (rand, 0, (gint32) b)
                                     : (int) b - 1;
      BVec3 offset = b == 0 ? b_vec3 (0, 90, 0) : b_vec3 (0, 4 + g_rand_double (rand) * 6, 0);

      b_document_add_bone (doc, name, parent, offset, b_quat_identity (), B_EULER_XYZ);
    }
  BClip *clip = b_clip_new ("bench", duration, key_rate, n_bones);
  b_document_add_clip (doc, clip);

  for (guint b = 0; b < n_bones; b++)
    {
      BTrack *track = b_clip_track (clip, b, B_TRACK_ROTATION);
      double base[3], amp[3], freq[3], phase[3];

      for (int k = 0; k < 3; k++)
        {
          base[k] = g_rand_double_range (rand, -0.5, 0.5);
          amp[k] = g_rand_double_range (rand, 0.1, 1.0);
          freq[k] = g_rand_double_range (rand, 0.2, 1.5);
          phase[k] = g_rand_double_range (rand, 0, 2 * G_PI);
        }
      g_array_set_size (track->times, 0);
      for (guint i = 0; i < n_keys; i++)
        {
          double t = i / key_rate;
          BEuler e;
          for (int k = 0; k < 3; k++)
            e.v[k] = base[k] + amp[k] * sin (2 * G_PI * freq[k] * t + phase[k]);
          BKey key = b_key_rotation (b_euler_to_quat (e, B_EULER_XYZ));
          key.interp = (guint8) interp;
          b_track_set_key (track, t, &key);
        }
    }
  BTrack *root = b_clip_track (clip, 0, B_TRACK_TRANSLATION);
  for (guint i = 0; i < n_keys; i++)
    {
      double t = i / key_rate;
      BKey key
          = b_key_vector (b_vec3 (40 * sin (0.3 * t), 90 + 3 * sin (4 * t), 60 * t / duration));
      key.interp = (guint8) interp;
      b_track_set_key (root, t, &key);
    }
  return doc;
}

static void
write_track (FILE *f, const BTrack *track, guint bone, gboolean rotation)
{
  fprintf (f, "{\"bone\":%u,\"times\":[", bone);
  for (guint i = 0; i < b_track_n_keys (track); i++)
    fprintf (f, "%s%.17g", i ? "," : "", b_track_time (track, i));
  fprintf (f, "],\"values\":[");
  for (guint i = 0; i < b_track_n_keys (track); i++)
    {
      const BKey *k = b_track_key (track, i);
      if (rotation)
        fprintf (f, "%s%.17g,%.17g,%.17g,%.17g", i ? "," : "", k->value.q.x, k->value.q.y,
                 k->value.q.z, k->value.q.w);
      else
        fprintf (f, "%s%.17g,%.17g,%.17g", i ? "," : "", k->value.v.x, k->value.v.y,
                 k->value.v.z);
    }
  fprintf (f, "]}");
}

gboolean
bench_write_clip_json (const BDocument *doc, const char *path, GError **error)
{
  const BSkeleton *s = doc->skeleton;
  const BClip *clip = b_document_clip (doc, 0);
  FILE *f = fopen (path, "w");
  gboolean first;

  if (f == NULL)
    {
      g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_FAILED, "%s: cannot write", path);
      return FALSE;
    }
  fprintf (f, "{\"duration\":%.17g,\"bones\":[", clip->duration);
  for (guint b = 0; b < b_skeleton_n_bones (s); b++)
    {
      const BBone *bone = b_skeleton_bone (s, b);
      fprintf (f, "%s{\"name\":\"%s\",\"parent\":%d,\"rest\":[%.17g,%.17g,%.17g]}", b ? "," : "",
               bone->name, bone->parent, bone->rest_translation.x, bone->rest_translation.y,
               bone->rest_translation.z);
    }
  for (int kind = B_TRACK_ROTATION; kind <= B_TRACK_TRANSLATION; kind++)
    {
      fprintf (f, "],\"%s\":[", kind == B_TRACK_ROTATION ? "rotations" : "translations");
      first = TRUE;
      for (guint b = 0; b < b_skeleton_n_bones (s); b++)
        {
          const BTrack *track = b_clip_track (clip, b, kind);
          if (b_track_n_keys (track) == 0)
            continue;
          if (!first)
            fputc (',', f);
          first = FALSE;
          write_track (f, track, b, kind == B_TRACK_ROTATION);
        }
    }
  fprintf (f, "]}\n");
  if (fclose (f) != 0)
    {
      g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_FAILED, "%s: write failed", path);
      return FALSE;
    }
  return TRUE;
}
