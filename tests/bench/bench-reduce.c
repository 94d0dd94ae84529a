/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark (not a test) of figure 3: key reduction (b_clip_reduce) of BVH files at 0.5 deg
 * with 1 mm of joint position (the files are in centimetres: 0.1), and at 0.1, 0.5 and 1 deg
 * alone: CPU time, keys kept and the measured errors, next to uniform decimation at the same
 * bound (the largest step whose error, by b_clip_measure_error at every frame, stays within
 * it). Usage: bench-reduce [--json=FILE] FILE.bvh... (default: the shared BVH files). */
#include "bench-common.h"

#include <math.h>
#include <string.h>

#include "io.h"
#include "reduce.h"

#define DEG (G_PI / 180)

typedef struct
{
  double angle_deg, distance; /* distance <= 0: unbounded */
} Bound;

static const Bound bounds[] = { { 0.5, 0.1 }, { 0.1, 0 }, { 0.5, 0 }, { 1.0, 0 } };

static int
cmp_double (gconstpointer a, gconstpointer b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return x < y ? -1 : x > y;
}

/* Every key time of the clip (a BVH clip: the frames), sorted, unique. */
static GArray *
frame_times (const BClip *clip)
{
  GArray *all = g_array_new (FALSE, FALSE, sizeof (double));
  guint n = 0;

  for (guint b = 0; b < clip->bones->len; b++)
    for (int k = 0; k < B_TRACK_N_KINDS; k++)
      {
        const BTrack *track = b_clip_track (clip, b, k);
        g_array_append_vals (all, track->times->data, b_track_n_keys (track));
      }
  g_array_sort (all, cmp_double);
  for (guint i = 0; i < all->len; i++)
    if (n == 0 || g_array_index (all, double, i) != g_array_index (all, double, n - 1))
      g_array_index (all, double, n++) = g_array_index (all, double, i);
  g_array_set_size (all, n);
  return all;
}

/* Every step-th key of every track, and the last. */
static BClip *
decimate (const BClip *clip, guint step)
{
  BClip *out = b_clip_copy (clip);

  for (guint b = 0; b < out->bones->len; b++)
    for (int k = 0; k < B_TRACK_N_KINDS; k++)
      {
        const BTrack *src = b_clip_track (clip, b, k);
        BTrack *dst = b_track_new (k);
        guint n = b_track_n_keys (src);
        for (guint i = 0; i < n; i++)
          if (i % step == 0 || i + 1 == n)
            b_track_set_key (dst, b_track_time (src, i), b_track_key (src, i));
        b_clip_set_track (out, b, k, dst);
      }
  return out;
}

typedef struct
{
  char *file;
  guint keys;
  Bound bound;
  double reduce_ms, reduce_angle_deg, reduce_distance;
  guint reduce_keys;
  guint step, decimate_keys;
  double decimate_angle_deg, decimate_distance;
} Row;

static gboolean
within (double angle, double distance, const Bound *bound)
{
  /* A hair of slack for the rounding of the bound itself. */
  return angle <= bound->angle_deg * DEG * (1 + 1e-9)
         && (bound->distance <= 0 || distance <= bound->distance * (1 + 1e-9));
}

static void
run_file (const char *path, GArray *rows)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = b_io_load (path, &error);

  if (doc == NULL)
    {
      g_printerr ("%s\n", error->message);
      return;
    }
  const BClip *clip = b_document_clip (doc, 0);
  GArray *times = frame_times (clip);

  for (guint k = 0; k < G_N_ELEMENTS (bounds); k++)
    {
      const Bound *bound = &bounds[k];
      BExportReport report = { 0 };
      Row row = { g_path_get_basename (path), b_clip_n_keys (clip), *bound };

      double t0 = bench_cpu_seconds ();
      g_autoptr (BClip) reduced = b_clip_reduce (doc->skeleton, clip, bound->angle_deg * DEG,
                                                 bound->distance, &report);
      row.reduce_ms = (bench_cpu_seconds () - t0) * 1e3;
      row.reduce_keys = report.keys_after;
      row.reduce_angle_deg = report.max_angle_error / DEG;
      row.reduce_distance = report.max_distance_error;

      /* Uniform decimation: grow the step until the error leaves the bound. */
      row.step = 1;
      row.decimate_keys = b_clip_n_keys (clip);
      for (guint step = 2; step < times->len; step++)
        {
          g_autoptr (BClip) d = decimate (clip, step);
          double angle, distance;
          b_clip_measure_error (doc->skeleton, clip, d, (const double *) times->data, times->len,
                                &angle, &distance);
          if (!within (angle, distance, bound))
            break;
          row.step = step;
          row.decimate_keys = b_clip_n_keys (d);
          row.decimate_angle_deg = angle / DEG;
          row.decimate_distance = distance;
        }
      g_array_append_val (rows, row);
      printf ("%-24s %8u %6.2f %6.2f %10.1f %8u %7.3f %8.4f %5u %8u %7.3f %8.4f\n", row.file,
              row.keys, bound->angle_deg, bound->distance, row.reduce_ms, row.reduce_keys,
              row.reduce_angle_deg, row.reduce_distance, row.step, row.decimate_keys,
              row.decimate_angle_deg, row.decimate_distance);
      fflush (stdout);
    }
  g_array_unref (times);
}

int
main (int argc, char **argv)
{
  g_autoptr (GPtrArray) files = g_ptr_array_new_with_free_func (g_free);
  g_autoptr (GArray) rows = g_array_new (FALSE, FALSE, sizeof (Row));
  const char *json = NULL;

  for (int i = 1; i < argc; i++)
    if (g_str_has_prefix (argv[i], "--json="))
      json = argv[i] + 7;
    else
      g_ptr_array_add (files, g_strdup (argv[i]));
  if (files->len == 0)
    {
      const char *data = g_getenv ("BROOME_SHARED_DATA");
      static const char *const shared[] = { "cmu-jumping-jacks.bvh", "dab-mixed-orders.bvh",
                                            "mocapbank.bvh", "walk.bvh" };
      for (guint i = 0; data && i < G_N_ELEMENTS (shared); i++)
        g_ptr_array_add (files, g_build_filename (data, "bvh", shared[i], NULL));
      if (files->len == 0)
        {
          g_printerr ("usage: %s [--json=FILE] FILE.bvh... (or set BROOME_SHARED_DATA)\n",
                      argv[0]);
          return 2;
        }
    }

  printf ("key reduction vs uniform decimation at the same bound (CPU time; errors measured "
          "at every frame)\n");
  printf ("%-24s %8s %6s %6s %10s %8s %7s %8s %5s %8s %7s %8s\n", "file", "keys", "deg", "dist",
          "reduce ms", "kept", "err deg", "err dist", "step", "kept", "err deg", "err dist");
  for (guint i = 0; i < files->len; i++)
    run_file (files->pdata[i], rows);

  if (json != NULL)
    {
      FILE *f = fopen (json, "w");
      if (f == NULL)
        return 1;
      fprintf (f, "[");
      for (guint i = 0; i < rows->len; i++)
        {
          Row *r = &g_array_index (rows, Row, i);
          fprintf (f,
                   "%s{\"file\":\"%s\",\"keys\":%u,\"angle_deg\":%g,\"distance\":%g,"
                   "\"reduce_ms\":%.6g,\"reduce_keys\":%u,\"reduce_err_deg\":%.6g,"
                   "\"reduce_err_distance\":%.6g,\"decimate_step\":%u,\"decimate_keys\":%u,"
                   "\"decimate_err_deg\":%.6g,\"decimate_err_distance\":%.6g}",
                   i ? "," : "", r->file, r->keys, r->bound.angle_deg, r->bound.distance,
                   r->reduce_ms, r->reduce_keys, r->reduce_angle_deg, r->reduce_distance, r->step,
                   r->decimate_keys, r->decimate_angle_deg, r->decimate_distance);
          g_free (r->file);
        }
      fprintf (f, "]\n");
      fclose (f);
    }
  return 0;
}
