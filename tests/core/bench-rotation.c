/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark (not a test): ns per call of slerp, nlerp and the Euler conversions against
 * graphene in the same run, with slerp's measured error against the closed form. */
#include "euler.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef HAVE_GRAPHENE
#include <graphene.h>
#endif

#define CALLS 250000 /* per run */
#define POOL 4096    /* inputs cycle through a pool that stays in cache */
#define RUNS 21      /* each figure is the median of RUNS runs: 5.25M calls in all */

static BQuat qa[POOL], qb[POOL], qc[POOL]; /* qc[i]: qb[(7 i) % POOL] aligned to qa[i] */
static double ts[POOL];
static BEuler eul[POOL];
#ifdef HAVE_GRAPHENE
static graphene_quaternion_t ga[POOL], gb[POOL], gc[POOL];
static float fts[POOL], feul[POOL][3];
#endif

/* Keeps the compiler from dropping calls whose results are unused. */
static volatile double sink;

/* Thread CPU time, not wall time: on a shared machine the wall clock also counts the time
 * other processes had the core. */
static double
now_ns (void)
{
  struct timespec ts_;

  clock_gettime (CLOCK_THREAD_CPUTIME_ID, &ts_);
  return ts_.tv_sec * 1e9 + ts_.tv_nsec;
}

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;

  return x < y ? -1 : x > y;
}

typedef double (*Loop) (void);

static double
run (Loop loop)
{
  double t0 = now_ns ();

  sink = loop ();
  return (now_ns () - t0) / CALLS;
}

/* ns per call of one loop of CALLS calls: the median over RUNS runs. With a second loop the
 * runs alternate, so that both see the same machine, and *ratio is the median of the
 * per-run ratios other/ours. */
static double ratio_lo, ratio_hi; /* spread of the per-run ratios of the last measure () */

static double
measure (Loop ours, Loop other, double *other_ns, double *ratio)
{
  double t[RUNS], u[RUNS], r[RUNS];

  ours (); /* warm up */
  if (other)
    other ();
  for (int i = 0; i < RUNS; i++)
    {
      t[i] = run (ours);
      if (other)
        {
          u[i] = run (other);
          r[i] = u[i] / t[i];
        }
    }
  qsort (t, RUNS, sizeof t[0], cmp_double);
  if (other)
    {
      qsort (u, RUNS, sizeof u[0], cmp_double);
      qsort (r, RUNS, sizeof r[0], cmp_double);
      *other_ns = u[RUNS / 2];
      *ratio = r[RUNS / 2];
      ratio_lo = r[0];
      ratio_hi = r[RUNS - 1];
    }
  return t[RUNS / 2];
}

/* The textbook slerp, for comparison: acos and two sines in double. */
static BQuat
slerp_plain (BQuat a, BQuat b, double t)
{
  double d = b_quat_dot (a, b), theta, s, wa, wb;

  if (d < 0)
    {
      b = b_quat_negate (b);
      d = -d;
    }
  if (d > 1 - 1e-12)
    return b_quat_nlerp (a, b, t);
  theta = acos (d);
  s = sin (theta);
  wa = sin ((1 - t) * theta) / s;
  wb = sin (t * theta) / s;
  return b_quat (wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z,
                 wa * a.w + wb * b.w);
}

static double
loop_slerp (void)
{
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    acc += b_quat_slerp (qa[i % POOL], qb[(i * 7) % POOL], ts[i % POOL]).x;
  return acc;
}

/* Keys as a track stores them, in one hemisphere (b_quat_align): the flip never happens, so
 * a branch on it is always predicted. */
static double
loop_slerp_aligned (void)
{
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    acc += b_quat_slerp (qa[i % POOL], qc[i % POOL], ts[i % POOL]).x;
  return acc;
}

static double
loop_slerp_plain (void)
{
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    acc += slerp_plain (qa[i % POOL], qb[(i * 7) % POOL], ts[i % POOL]).x;
  return acc;
}

static double
loop_nlerp (void)
{
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    acc += b_quat_nlerp (qa[i % POOL], qb[(i * 7) % POOL], ts[i % POOL]).x;
  return acc;
}

static double
loop_euler_to_quat (void)
{
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    acc += b_euler_to_quat (eul[i % POOL], B_EULER_XYZ).x;
  return acc;
}

static double
loop_quat_to_euler (void)
{
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    acc += b_euler_from_quat (qa[i % POOL], B_EULER_XYZ).v[0];
  return acc;
}

#ifdef HAVE_GRAPHENE
/* Reads x of a result without a library call (graphene_quaternion_to_vec4 would add its own
 * cost to graphene's figures): the private fields are x, y, z, w floats. */
static inline float
first_float (const void *p)
{
  float f[4];

  memcpy (f, p, sizeof f);
  return f[0];
}

static double
loop_g_slerp (void)
{
  graphene_quaternion_t r;
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    {
      graphene_quaternion_slerp (&ga[i % POOL], &gb[(i * 7) % POOL], fts[i % POOL], &r);
      acc += first_float (&r);
    }
  return acc;
}

static double
loop_g_slerp_aligned (void)
{
  graphene_quaternion_t r;
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    {
      graphene_quaternion_slerp (&ga[i % POOL], &gc[i % POOL], fts[i % POOL], &r);
      acc += first_float (&r);
    }
  return acc;
}

static double
loop_g_euler_to_quat (void)
{
  graphene_euler_t e;
  graphene_quaternion_t r;
  double acc = 0;

  /* SXYZ: graphene_euler_to_quaternion is right only for SXYZ and RZYX (test-graphene). */
  for (int i = 0; i < CALLS; i++)
    {
      const float *f = feul[i % POOL];

      graphene_euler_init_from_radians (&e, f[0], f[1], f[2], GRAPHENE_EULER_ORDER_SXYZ);
      graphene_euler_to_quaternion (&e, &r);
      acc += first_float (&r);
    }
  return acc;
}

static double
loop_g_quat_to_euler (void)
{
  graphene_euler_t e;
  double acc = 0;

  for (int i = 0; i < CALLS; i++)
    {
      graphene_euler_init_from_quaternion (&e, &ga[i % POOL], GRAPHENE_EULER_ORDER_SXYZ);
      acc += graphene_euler_get_alpha (&e);
    }
  return acc;
}
#endif

/* Rotation angle between r and the closed-form slerp, in long double. */
static double
slerp_error (BQuat a, BQuat b, double t, BQuat r)
{
  long double d = (long double) a.x * b.x + (long double) a.y * b.y + (long double) a.z * b.z
                  + (long double) a.w * b.w;
  long double bx = b.x, by = b.y, bz = b.z, bw = b.w, ux, uy, uz, uw, s, theta, wa, wb, n, rn;
  long double dm = 0, ds = 0;

  if (d < 0)
    {
      d = -d;
      bx = -bx, by = -by, bz = -bz, bw = -bw;
    }
  ux = bx - d * a.x, uy = by - d * a.y, uz = bz - d * a.z, uw = bw - d * a.w;
  s = sqrtl (ux * ux + uy * uy + uz * uz + uw * uw);
  theta = atan2l (s, d);
  wa = theta > 0 ? sinl ((1 - t) * theta) / sinl (theta) : 1 - t;
  wb = theta > 0 ? sinl (t * theta) / sinl (theta) : t;
  ux = wa * a.x + wb * bx, uy = wa * a.y + wb * by, uz = wa * a.z + wb * bz;
  uw = wa * a.w + wb * bw;
  n = sqrtl (ux * ux + uy * uy + uz * uz + uw * uw);
  rn = sqrtl ((long double) r.x * r.x + (long double) r.y * r.y + (long double) r.z * r.z
              + (long double) r.w * r.w);
  {
    long double p[4] = { r.x / rn, r.y / rn, r.z / rn, r.w / rn };
    long double q[4] = { ux / n, uy / n, uz / n, uw / n };

    for (int k = 0; k < 4; k++)
      {
        dm += (p[k] - q[k]) * (p[k] - q[k]);
        ds += (p[k] + q[k]) * (p[k] + q[k]);
      }
  }
  /* 4D angle 2 atan2 (|p - q|, |p + q|), the nearer of q and -q; the rotation turns twice
   * that. */
  return (double) (4 * atan2l (sqrtl (fminl (dm, ds)), sqrtl (fmaxl (dm, ds))));
}

static BQuat
random_quat (GRand *rand)
{
  double u1 = g_rand_double (rand), u2 = g_rand_double (rand), u3 = g_rand_double (rand);
  double r1 = sqrt (1.0 - u1), r2 = sqrt (u1);

  return b_quat (r1 * sin (2 * G_PI * u2), r1 * cos (2 * G_PI * u2), r2 * sin (2 * G_PI * u3),
                 r2 * cos (2 * G_PI * u3));
}

int
main (void)
{
  GRand *rand = g_rand_new_with_seed (1998);
  double ours_err = 0, plain_err = 0, g_err = 0;
  double t_slerp, t_plain, t_nlerp, t_e2q, t_q2e;
  gboolean goal;

  for (int i = 0; i < POOL; i++)
    {
      qa[i] = random_quat (rand);
      qb[i] = random_quat (rand);
      ts[i] = g_rand_double (rand);
      eul[i] = b_euler (g_rand_double_range (rand, -G_PI, G_PI),
                        g_rand_double_range (rand, -G_PI_2, G_PI_2),
                        g_rand_double_range (rand, -G_PI, G_PI));
    }
  for (int i = 0; i < POOL; i++)
    {
      qc[i] = b_quat_align (qb[(i * 7) % POOL], qa[i]);
#ifdef HAVE_GRAPHENE
      graphene_quaternion_init (&gc[i], qc[i].x, qc[i].y, qc[i].z, qc[i].w);
      graphene_quaternion_init (&ga[i], qa[i].x, qa[i].y, qa[i].z, qa[i].w);
      graphene_quaternion_init (&gb[i], qb[i].x, qb[i].y, qb[i].z, qb[i].w);
      fts[i] = (float) ts[i];
      for (int k = 0; k < 3; k++)
        feul[i][k] = (float) eul[i].v[k];
#endif
    }

  /* Accuracy over the pool pairs plus the hardest cases: opposite rotations (4D angle pi/2
   * after the flip) and tiny angles. */
  for (int i = 0; i < 200000; i++)
    {
      BQuat a = qa[i % POOL], b = qb[(i * 7) % POOL];
      double t = i % 5 == 0 ? g_rand_double (rand) : ts[i % POOL];

      if (i % 3 == 1)
        {
          /* b at a 4D angle near 90 deg (rotations 180 deg apart) or tiny from a. */
          double theta = i % 2 ? G_PI_2 - 1e-3 * g_rand_double (rand)
                               : pow (10, -g_rand_double_range (rand, 1, 12));
          BQuat r = random_quat (rand);
          double d = b_quat_dot (r, a);
          BQuat u = b_quat_normalize (
              b_quat (r.x - d * a.x, r.y - d * a.y, r.z - d * a.z, r.w - d * a.w));

          b = b_quat (cos (theta) * a.x + sin (theta) * u.x, cos (theta) * a.y + sin (theta) * u.y,
                      cos (theta) * a.z + sin (theta) * u.z, cos (theta) * a.w + sin (theta) * u.w);
        }
      ours_err = MAX (ours_err, slerp_error (a, b, t, b_quat_slerp (a, b, t)));
      plain_err = MAX (plain_err, slerp_error (a, b, t, slerp_plain (a, b, t)));
#ifdef HAVE_GRAPHENE
      {
        graphene_quaternion_t x, y, r;
        graphene_vec4_t v;

        graphene_quaternion_init (&x, a.x, a.y, a.z, a.w);
        graphene_quaternion_init (&y, b.x, b.y, b.z, b.w);
        graphene_quaternion_slerp (&x, &y, (float) t, &r);
        graphene_quaternion_to_vec4 (&r, &v);
        /* Against the closed form of graphene's own float inputs would be fairer still;
         * this is its error against the double inputs. */
        g_err = MAX (g_err,
                     slerp_error (a, b, t,
                                  b_quat (graphene_vec4_get_x (&v), graphene_vec4_get_y (&v),
                                          graphene_vec4_get_z (&v), graphene_vec4_get_w (&v))));
      }
#endif
    }

  printf ("rotation benchmark: ns per call (thread CPU time), median of %d runs of %d calls,\n"
          "ours and graphene's alternating run by run (ratio: median of the per-run ratios)\n",
          RUNS, CALLS);
#ifdef HAVE_GRAPHENE
  {
    double g_slerp, g_e2q, g_q2e, r_slerp, r_e2q, r_q2e, t_al, g_al, r_al;

    double lo[4], hi[4];

    t_slerp = measure (loop_slerp, loop_g_slerp, &g_slerp, &r_slerp);
    lo[0] = ratio_lo, hi[0] = ratio_hi;
    t_al = measure (loop_slerp_aligned, loop_g_slerp_aligned, &g_al, &r_al);
    lo[1] = ratio_lo, hi[1] = ratio_hi;
    t_plain = measure (loop_slerp_plain, NULL, NULL, NULL);
    t_nlerp = measure (loop_nlerp, NULL, NULL, NULL);
    t_e2q = measure (loop_euler_to_quat, loop_g_euler_to_quat, &g_e2q, &r_e2q);
    lo[2] = ratio_lo, hi[2] = ratio_hi;
    t_q2e = measure (loop_quat_to_euler, loop_g_quat_to_euler, &g_q2e, &r_q2e);
    lo[3] = ratio_lo, hi[3] = ratio_hi;

    printf ("%-24s %10s %10s %12s %14s\n", "", "broome", "graphene", "graphene/us",
            "(runs min-max)");
    printf ("%-24s %10.2f %10.2f %12.2f %8.2f-%.2f\n", "slerp (random pairs)", t_slerp, g_slerp,
            r_slerp, lo[0], hi[0]);
    printf ("%-24s %10.2f %10.2f %12.2f %8.2f-%.2f\n", "slerp (one hemisphere)", t_al, g_al, r_al,
            lo[1], hi[1]);
    printf ("%-24s %10.2f %10s %12s\n", "slerp (plain acos/sin)", t_plain, "-", "-");
    printf ("%-24s %10.2f %10s %12s\n", "nlerp", t_nlerp, "-", "-");
    printf ("%-24s %10.2f %10.2f %12.2f %8.2f-%.2f\n", "Euler XYZ -> quat", t_e2q, g_e2q, r_e2q,
            lo[2], hi[2]);
    printf ("%-24s %10.2f %10.2f %12.2f %8.2f-%.2f\n", "quat -> Euler XYZ", t_q2e, g_q2e, r_q2e,
            lo[3], hi[3]);
    printf ("(graphene has no nlerp; its Euler figures are for SXYZ, and it works in float)\n");
    printf ("slerp error vs closed form (rotation angle, rad): broome %.2g, plain %.2g, "
            "graphene %.2g\n",
            ours_err, plain_err, g_err);
    goal = ours_err <= 2e-7 && r_slerp > 1.0 && r_al > 1.0;
    printf ("goal (slerp error <= 2e-7 rad and faster than graphene's): %s\n",
            goal ? "met" : "NOT met");
  }
#else
  t_slerp = measure (loop_slerp, NULL, NULL, NULL);
  t_plain = measure (loop_slerp_plain, NULL, NULL, NULL);
  t_nlerp = measure (loop_nlerp, NULL, NULL, NULL);
  t_e2q = measure (loop_euler_to_quat, NULL, NULL, NULL);
  t_q2e = measure (loop_quat_to_euler, NULL, NULL, NULL);
  printf ("%-24s %10.2f\n%-24s %10.2f\n%-24s %10.2f\n%-24s %10.2f\n%-24s %10.2f\n", "slerp",
          t_slerp, "slerp (plain acos/sin)", t_plain, "nlerp", t_nlerp, "Euler XYZ -> quat", t_e2q,
          "quat -> Euler XYZ", t_q2e);
  printf ("slerp error vs closed form: broome %.2g, plain %.2g rad\n", ours_err, plain_err);
  printf ("graphene not found: no comparison, goal not checked\n");
  (void) goal;
  (void) g_err;
#endif
  g_rand_free (rand);
  return 0;
}
