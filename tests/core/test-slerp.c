/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the interpolations in src/core/quat.h: slerp against its closed form and the two
 * classic bugs, slerp_long, nlerp, and the C1 continuity of squad splines. */
#include "quat.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Random tests: fixed seed (BROOME_TEST_SEED overrides it), printed with every failure. */
static guint32 seed = 20260613;

#define FAIL_IF(cond, ...)                                                                         \
  G_STMT_START                                                                                     \
  {                                                                                                \
    if (cond)                                                                                      \
      {                                                                                            \
        g_autofree char *msg_ = g_strdup_printf (__VA_ARGS__);                                     \
        g_test_fail_printf ("seed %u: %s", seed, msg_);                                            \
        return;                                                                                    \
      }                                                                                            \
  }                                                                                                \
  G_STMT_END

static BQuat
random_quat (GRand *rand)
{
  /* Shoemake's uniform sampling of the 3-sphere. */
  double u1 = g_rand_double (rand), u2 = g_rand_double (rand), u3 = g_rand_double (rand);
  double r1 = sqrt (1.0 - u1), r2 = sqrt (u1);

  return b_quat (r1 * sin (2 * G_PI * u2), r1 * cos (2 * G_PI * u2), r2 * sin (2 * G_PI * u3),
                 r2 * cos (2 * G_PI * u3));
}

static BVec3
random_unit_vec3 (GRand *rand)
{
  double z = g_rand_double_range (rand, -1, 1), a = g_rand_double_range (rand, 0, 2 * G_PI);
  double r = sqrt (1 - z * z);

  return b_vec3 (r * cos (a), r * sin (a), z);
}

static double
qdist (BQuat a, BQuat b)
{
  /* Component distance up to sign. */
  double p = fabs (a.x - b.x) + fabs (a.y - b.y) + fabs (a.z - b.z) + fabs (a.w - b.w);
  double m = fabs (a.x + b.x) + fabs (a.y + b.y) + fabs (a.z + b.z) + fabs (a.w + b.w);

  return MIN (p, m);
}

/* ---- interpolation ------------------------------------------------------------------------ */

/* The closed form [sin ((1-t) theta) a + sin (t theta) b] / sin (theta) after the hemisphere
 * flip, in long double. */
static BQuat
slerp_reference (BQuat a, BQuat b, double t, gboolean flip)
{
  long double d = (long double) a.x * b.x + (long double) a.y * b.y + (long double) a.z * b.z
                  + (long double) a.w * b.w;
  long double bx = b.x, by = b.y, bz = b.z, bw = b.w, ux, uy, uz, uw, s, theta, wa, wb, n;

  if (flip && d < 0)
    {
      d = -d;
      bx = -bx, by = -by, bz = -bz, bw = -bw;
    }
  ux = bx - d * a.x, uy = by - d * a.y, uz = bz - d * a.z, uw = bw - d * a.w;
  s = sqrtl (ux * ux + uy * uy + uz * uz + uw * uw);
  theta = atan2l (s, d);
  if (theta == 0)
    return a;
  wa = sinl ((1 - t) * theta) / sinl (theta);
  wb = sinl (t * theta) / sinl (theta);
  ux = wa * a.x + wb * bx, uy = wa * a.y + wb * by, uz = wa * a.z + wb * bz;
  uw = wa * a.w + wb * bw;
  n = sqrtl (ux * ux + uy * uy + uz * uz + uw * uw);
  return b_quat ((double) (ux / n), (double) (uy / n), (double) (uz / n), (double) (uw / n));
}

/* A unit quaternion at angle theta (in 4D) from a, in a random direction. */
static BQuat
quat_at_angle (GRand *rand, BQuat a, double theta)
{
  BQuat r = random_quat (rand);
  double d = b_quat_dot (r, a);
  BQuat u = b_quat_normalize (b_quat (r.x - d * a.x, r.y - d * a.y, r.z - d * a.z, r.w - d * a.w));

  return b_quat (cos (theta) * a.x + sin (theta) * u.x, cos (theta) * a.y + sin (theta) * u.y,
                 cos (theta) * a.z + sin (theta) * u.z, cos (theta) * a.w + sin (theta) * u.w);
}

static void
test_slerp_endpoints (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int n = 0; n < 10000; n++)
    {
      BQuat a = random_quat (rand), b = random_quat (rand);
      BQuat r0 = b_quat_slerp (a, b, 0), r1 = b_quat_slerp (a, b, 1);
      BQuat bb = b_quat_align (b, a);

      FAIL_IF (memcmp (&r0, &a, sizeof a) != 0, "t = 0 is not a exactly (%d)", n);
      /* t = 1 is b itself, or -b when b was flipped to a's hemisphere. */
      FAIL_IF (memcmp (&r1, &bb, sizeof bb) != 0, "t = 1 is not b exactly (%d)", n);
      r0 = b_quat_slerp_long (a, b, 0);
      r1 = b_quat_slerp_long (a, b, 1);
      FAIL_IF (memcmp (&r0, &a, sizeof a) != 0 || memcmp (&r1, &b, sizeof b) != 0,
               "slerp_long endpoints (%d)", n);
    }
  g_rand_free (rand);
}

static void
test_slerp_closed_form (void)
{
  static const double ts[] = { 0.25, 0.5, 0.75 };
  GRand *rand = g_rand_new_with_seed (seed);
  double worst = 0;

  for (int n = 0; n < 100000; n++)
    {
      BQuat a = random_quat (rand), b = random_quat (rand);

      /* Every angle up to opposite, and a share of tiny ones. */
      if (n % 4 == 1)
        b = quat_at_angle (rand, a, pow (10.0, -g_rand_double_range (rand, 1, 15)));
      for (guint k = 0; k < G_N_ELEMENTS (ts); k++)
        {
          BQuat r = b_quat_slerp (a, b, ts[k]);
          double e = b_quat_angle_between (r, slerp_reference (a, b, ts[k], TRUE));

          worst = MAX (worst, e);
          FAIL_IF (e > 1e-13, "pair %d t %g: %g rad from the closed form", n, ts[k], e);
          FAIL_IF (fabs (b_quat_length (r) - 1) > 4.5e-16, "pair %d not unit", n);
        }
      /* Any t, and t beyond the ends (extrapolation). */
      for (int k = 0; k < 2; k++)
        {
          double t = k == 0 ? g_rand_double (rand) : g_rand_double_range (rand, -1.5, 2.5);
          double e = b_quat_angle_between (b_quat_slerp (a, b, t), slerp_reference (a, b, t, TRUE));

          worst = MAX (worst, e);
          FAIL_IF (e > 1e-13, "pair %d t %g: %g rad from the closed form", n, t, e);
        }
    }
  g_test_message ("largest slerp error vs the closed form: %.3g rad", worst);
  g_rand_free (rand);
}

static void
test_slerp_antipodal (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int n = 0; n < 10000; n++)
    {
      BQuat a = random_quat (rand);
      /* 4D angle between a and b past 90 deg: the rotation from a to b is the short way
       * only after flipping b. */
      double theta = g_rand_double_range (rand, G_PI_2 + 1e-6, G_PI);
      BQuat b = quat_at_angle (rand, a, theta);
      double full = b_quat_angle_between (a, b);

      g_assert_cmpfloat (b_quat_dot (a, b), <, 0);
      for (double t = 0.125; t < 1; t += 0.125)
        {
          BQuat r = b_quat_slerp (a, b, t);

          /* The short way: the rotation advances by t and (1 - t) of the short angle. */
          FAIL_IF (fabs (b_quat_angle_between (a, r) - t * full) > 1e-13, "short way %d", n);
          FAIL_IF (fabs (b_quat_angle_between (r, b) - (1 - t) * full) > 1e-13, "rest %d", n);
        }
    }
  /* Exactly opposite: -a is a itself, the short way does not move. */
  for (int n = 0; n < 1000; n++)
    {
      BQuat a = random_quat (rand);
      BQuat r = b_quat_slerp (a, b_quat_negate (a), g_rand_double (rand));

      FAIL_IF (b_quat_angle_between (a, r) > 1e-15, "-a %d", n);
    }
  g_rand_free (rand);
}

static void
test_slerp_tiny_and_opposite (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int n = 0; n < 20000; n++)
    {
      BQuat a = random_quat (rand);
      double small = pow (10.0, -g_rand_double_range (rand, 4, 17));
      /* Nearly equal, and nearly opposite (which is the same rotation again). */
      BQuat b = n % 2 ? quat_at_angle (rand, a, small) : quat_at_angle (rand, a, G_PI - small);
      double t = g_rand_double (rand);
      BQuat r = b_quat_slerp (a, b, t);
      double full = b_quat_angle_between (a, b);

      FAIL_IF (isnan (r.x) || isnan (r.y) || isnan (r.z) || isnan (r.w), "NaN %d", n);
      FAIL_IF (fabs (b_quat_length (r) - 1) > 4.5e-16, "unit %d", n);
      FAIL_IF (fabs (b_quat_angle_between (a, r) - t * full) > 1e-15, "tiny %d", n);
      FAIL_IF (fabs (b_quat_angle_between (r, b) - (1 - t) * full) > 1e-15, "tiny rest %d", n);
    }
  /* Equal inputs. */
  {
    BQuat a = random_quat (rand);
    BQuat r = b_quat_slerp (a, a, 0.3);

    g_assert_cmpfloat (qdist (r, a), <, 4e-16);
  }
  g_rand_free (rand);
}

static void
test_slerp_unit_chain (void)
{
  GRand *rand = g_rand_new_with_seed (seed);
  BQuat pool[1024];
  BQuat q = random_quat (rand);
  double worst = 0;

  for (guint i = 0; i < G_N_ELEMENTS (pool); i++)
    pool[i] = random_quat (rand);
  /* Each result feeds the next call: any drift off the sphere would accumulate. */
  for (int n = 0; n < 1000000; n++)
    {
      double e;

      q = b_quat_slerp (q, pool[n & 1023], g_rand_double (rand));
      e = fabs (sqrt (b_quat_dot (q, q)) - 1);
      worst = MAX (worst, e);
      FAIL_IF (e > 1e-15, "chained slerp %d: |q| - 1 = %g", n, e);
    }
  for (int n = 0; n < 1000000; n++)
    {
      q = b_quat_nlerp (q, pool[n & 1023], g_rand_double (rand));
      FAIL_IF (fabs (sqrt (b_quat_dot (q, q)) - 1) > 1e-15, "chained nlerp %d", n);
    }
  g_test_message ("largest | |q| - 1 | over 1e6 chained slerps: %.3g", worst);
  g_rand_free (rand);
}

/* The two classic slerp bugs, to show the short-way check catches them. */
static BQuat
slerp_bug_flipped_copy (BQuat a, BQuat b, double t)
{
  /* Flips a copy of b and the dot, then interpolates towards the unflipped b. */
  double d = b_quat_dot (a, b), theta, wa, wb;
  BQuat c = b;

  if (d < 0)
    {
      c = b_quat_negate (b);
      d = -d;
    }
  (void) c;
  theta = acos (d);
  wa = sin ((1 - t) * theta) / sin (theta);
  wb = sin (t * theta) / sin (theta);
  return b_quat (wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z,
                 wa * a.w + wb * b.w);
}

static BQuat
slerp_bug_unused_flip (BQuat a, BQuat b, double t)
{
  /* Lander's demo: the flipped target is computed, then the original is used, so the path
   * goes the long way round. */
  double d = b_quat_dot (a, b), theta, wa, wb;
  BQuat to1 = d < 0 ? b_quat_negate (b) : b;

  (void) to1;
  theta = acos (d);
  wa = sin ((1 - t) * theta) / sin (theta);
  wb = sin (t * theta) / sin (theta);
  return b_quat (wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z,
                 wa * a.w + wb * b.w);
}

static gboolean
takes_short_way (BQuat (*slerp) (BQuat, BQuat, double))
{
  GRand *rand = g_rand_new_with_seed (seed);
  gboolean ok = TRUE;

  for (int n = 0; n < 1000 && ok; n++)
    {
      BQuat a = random_quat (rand);
      BQuat b = quat_at_angle (rand, a, g_rand_double_range (rand, G_PI_2 + 0.1, G_PI - 0.1));
      double full = b_quat_angle_between (a, b);

      for (double t = 0.25; t < 1; t += 0.25)
        {
          BQuat r = slerp (a, b, t);

          ok = ok && fabs (b_quat_length (r) - 1) < 1e-12
               && fabs (b_quat_angle_between (a, r) - t * full) < 1e-9
               && fabs (b_quat_angle_between (r, b) - (1 - t) * full) < 1e-9;
        }
    }
  g_rand_free (rand);
  return ok;
}

static void
test_slerp_known_bugs (void)
{
  g_assert_true (takes_short_way (b_quat_slerp));
  g_assert_false (takes_short_way (slerp_bug_flipped_copy));
  g_assert_false (takes_short_way (slerp_bug_unused_flip));
}

static void
test_slerp_long (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int n = 0; n < 10000; n++)
    {
      BQuat a = random_quat (rand), b = random_quat (rand);
      double t = g_rand_double_range (rand, -0.5, 1.5);
      BQuat r = b_quat_slerp_long (a, b, t);
      BQuat mid = b_quat_normalize (b_quat (a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w));
      BQuat m = b_quat_slerp_long (a, b, 0.5);

      /* No flip: the midpoint is (a + b)/|a + b| whatever the sign of the dot. */
      FAIL_IF (fabs (m.x - mid.x) + fabs (m.y - mid.y) + fabs (m.z - mid.z) + fabs (m.w - mid.w)
                   > 1e-13,
               "long midpoint %d", n);
      FAIL_IF (b_quat_angle_between (r, slerp_reference (a, b, t, FALSE)) > 1e-13, "long %d", n);
      FAIL_IF (fabs (b_quat_length (r) - 1) > 4.5e-16, "long unit %d", n);
    }
  /* Exactly opposite: the path is any half circle; it must still be unit and end at b. */
  {
    BQuat a = b_quat_normalize (b_quat (0.1, 0.2, 0.3, 0.4)), b = b_quat_negate (a);
    BQuat m = b_quat_slerp_long (a, b, 0.5), e = b_quat_slerp_long (a, b, 1 - 1e-12);

    g_assert_cmpfloat (fabs (b_quat_dot (m, a)), <, 1e-15);
    g_assert_cmpfloat_with_epsilon (b_quat_length (m), 1, 1e-15);
    g_assert_cmpfloat (qdist (e, b), <, 1e-11);
  }
  g_rand_free (rand);
}

static void
test_nlerp (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int n = 0; n < 10000; n++)
    {
      BQuat a = random_quat (rand), b = random_quat (rand);
      BQuat r = b_quat_nlerp (a, b, 0.5), s = b_quat_slerp (a, b, 0.5);
      BQuat q = b_quat_nlerp (a, b, 0.3);

      /* At t = 1/2 both lie on the bisector; elsewhere nlerp stays on the short arc. */
      FAIL_IF (b_quat_angle_between (r, s) > 1e-14, "nlerp midpoint %d", n);
      FAIL_IF (fabs (b_quat_length (q) - 1) > 4.5e-16, "nlerp unit %d", n);
      FAIL_IF (b_quat_angle_between (a, q) > b_quat_angle_between (a, b) * 0.5, "nlerp arc %d", n);
      FAIL_IF (b_quat_angle_between (b_quat_nlerp (a, b, 0), a) > 1e-15, "nlerp t=0 %d", n);
      FAIL_IF (b_quat_angle_between (b_quat_nlerp (a, b, 1), b) > 1e-15, "nlerp t=1 %d", n);
    }
  g_rand_free (rand);
}

/* ---- squad -------------------------------------------------------------------------------- */

typedef BQuat (*Segment) (const BQuat *keys, const BQuat *ctl, int i, double t);

static BQuat
squad_segment (const BQuat *keys, const BQuat *ctl, int i, double t)
{
  return b_quat_squad (keys[i], keys[i + 1], ctl[i], ctl[i + 1], t);
}

static BQuat
slerp_segment (const BQuat *keys, const BQuat *ctl, int i, double t)
{
  return b_quat_slerp (keys[i], keys[i + 1], t);
}

/* Largest jump of the derivative at the inner keys, from second-order one-sided differences
 * on each side (error about h^2, far below the jumps that matter). */
static double
worst_c1_jump (Segment seg, const BQuat *keys, const BQuat *ctl, int n_keys)
{
  const double h = 1e-4;
  double worst = 0;

  for (int i = 1; i < n_keys - 1; i++)
    {
      BQuat l0 = seg (keys, ctl, i - 1, 1), l1 = seg (keys, ctl, i - 1, 1 - h),
            l2 = seg (keys, ctl, i - 1, 1 - 2 * h);
      BQuat r0 = seg (keys, ctl, i, 0), r1 = seg (keys, ctl, i, h), r2 = seg (keys, ctl, i, 2 * h);
      double dl[4] = { 3 * l0.x - 4 * l1.x + l2.x, 3 * l0.y - 4 * l1.y + l2.y,
                       3 * l0.z - 4 * l1.z + l2.z, 3 * l0.w - 4 * l1.w + l2.w };
      double dr[4] = { -3 * r0.x + 4 * r1.x - r2.x, -3 * r0.y + 4 * r1.y - r2.y,
                       -3 * r0.z + 4 * r1.z - r2.z, -3 * r0.w + 4 * r1.w - r2.w };
      double jump = 0;

      g_assert_cmpfloat (qdist (l0, r0), <, 1e-15); /* C0 */
      for (int c = 0; c < 4; c++)
        jump = MAX (jump, fabs (dl[c] - dr[c]) / (2 * h));
      worst = MAX (worst, jump);
    }
  return worst;
}

static void
test_squad_c1 (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int n = 0; n < 200; n++)
    {
      int n_keys = 4 + n % 4;
      BQuat keys[8], ctl[8];
      double squad_jump, slerp_jump;

      keys[0] = random_quat (rand);
      for (int i = 1; i < n_keys; i++)
        {
          /* Steps of up to 90 deg, kept in one hemisphere as squad_control expects. */
          BQuat step = b_quat_from_axis_angle (random_unit_vec3 (rand),
                                               g_rand_double_range (rand, 0.1, G_PI_2));
          keys[i] = b_quat_align (b_quat_mul (step, keys[i - 1]), keys[i - 1]);
        }
      ctl[0] = keys[0];
      ctl[n_keys - 1] = keys[n_keys - 1];
      for (int i = 1; i < n_keys - 1; i++)
        ctl[i] = b_quat_squad_control (keys[i - 1], keys[i], keys[i + 1]);

      for (int i = 0; i < n_keys - 1; i++)
        {
          BQuat e0 = b_quat_squad (keys[i], keys[i + 1], ctl[i], ctl[i + 1], 0);
          BQuat e1 = b_quat_squad (keys[i], keys[i + 1], ctl[i], ctl[i + 1], 1);

          FAIL_IF (qdist (e0, keys[i]) > 1e-15 || qdist (e1, keys[i + 1]) > 1e-15,
                   "squad misses its keys (%d)", n);
        }
      squad_jump = worst_c1_jump (squad_segment, keys, ctl, n_keys);
      slerp_jump = worst_c1_jump (slerp_segment, keys, ctl, n_keys);
      FAIL_IF (squad_jump > 1e-6, "squad spline %d: derivative jumps by %g at a key", n,
               squad_jump);
      /* Piecewise slerp through the same keys has corners: the check can see them. */
      FAIL_IF (slerp_jump < 1e-2, "piecewise slerp %d looks C1 (%g)", n, slerp_jump);
    }
  g_rand_free (rand);
}

static void
test_squad_control (void)
{
  /* Keys on one great circle at equal steps: the control point is the key itself (the
   * tangent terms cancel), so squad reduces to slerp there. */
  BVec3 ax = b_vec3_normalize (b_vec3 (1, -2, 0.5));
  BQuat q0 = b_quat_from_axis_angle (ax, 0.2), q1 = b_quat_from_axis_angle (ax, 0.7),
        q2 = b_quat_from_axis_angle (ax, 1.2);
  BQuat s = b_quat_squad_control (q0, q1, q2);
  BQuat bent = b_quat_squad_control (q0, q1, b_quat_from_axis_angle (b_vec3 (0, 0, 1), 1.2));

  g_assert_cmpfloat (qdist (s, q1), <, 1e-15);
  g_assert_cmpfloat (b_quat_angle_between (bent, q1), >, 0.05);
  g_assert_cmpfloat_with_epsilon (b_quat_length (bent), 1, 1e-15);
}

int
main (int argc, char **argv)
{
  const char *s = g_getenv ("BROOME_TEST_SEED");

  if (s)
    seed = (guint32) strtoul (s, NULL, 10);
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/core/quat/slerp/endpoints", test_slerp_endpoints);
  g_test_add_func ("/core/quat/slerp/closed-form", test_slerp_closed_form);
  g_test_add_func ("/core/quat/slerp/antipodal", test_slerp_antipodal);
  g_test_add_func ("/core/quat/slerp/tiny-and-opposite", test_slerp_tiny_and_opposite);
  g_test_add_func ("/core/quat/slerp/unit-chain", test_slerp_unit_chain);
  g_test_add_func ("/core/quat/slerp/known-bugs", test_slerp_known_bugs);
  g_test_add_func ("/core/quat/slerp/long", test_slerp_long);
  g_test_add_func ("/core/quat/nlerp", test_nlerp);
  g_test_add_func ("/core/quat/squad/control", test_squad_control);
  g_test_add_func ("/core/quat/squad/c1", test_squad_c1);
  return g_test_run ();
}
