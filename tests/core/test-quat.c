/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/core/quat.h: products, matrices (Shepperd at every trace sign), log/exp,
 * axis-angle edge cases, and slerp/nlerp/squad against closed forms and known bugs. */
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

static double
mat3_dist (BMat3 a, BMat3 b)
{
  double e = 0;

  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      e = MAX (e, fabs (a.m[i][j] - b.m[i][j]));
  return e;
}

static double
vec3_dist (BVec3 a, BVec3 b)
{
  return b_vec3_length (b_vec3_sub (a, b));
}

static BMat3
axis_matrix (int axis, double a)
{
  double c = cos (a), s = sin (a);

  switch (axis)
    {
    case 0:
      return (BMat3){ { { 1, 0, 0 }, { 0, c, -s }, { 0, s, c } } };
    case 1:
      return (BMat3){ { { c, 0, s }, { 0, 1, 0 }, { -s, 0, c } } };
    default:
      return (BMat3){ { { c, -s, 0 }, { s, c, 0 }, { 0, 0, 1 } } };
    }
}

/* ---- vectors and matrices ----------------------------------------------------------------- */

static void
test_vec3 (void)
{
  BVec3 a = b_vec3 (1, 2, 3), b = b_vec3 (-4, 0.5, 2);
  BVec3 c = b_vec3_cross (a, b);

  g_assert_cmpfloat (b_vec3_dot (a, b), ==, -4 + 1 + 6);
  g_assert_cmpfloat (c.x, ==, 2 * 2 - 3 * 0.5);
  g_assert_cmpfloat (c.y, ==, 3 * -4 - 1 * 2);
  g_assert_cmpfloat (c.z, ==, 1 * 0.5 - 2 * -4);
  g_assert_cmpfloat_with_epsilon (b_vec3_dot (c, a), 0, 1e-15);
  g_assert_cmpfloat (b_vec3_length (b_vec3 (3, 4, 12)), ==, 13);
  g_assert_cmpfloat_with_epsilon (b_vec3_length (b_vec3_normalize (a)), 1, 1e-15);
  g_assert_cmpfloat (b_vec3_normalize (b_vec3 (0, 0, 0)).x, ==, 0);
  g_assert_cmpfloat (b_vec3_lerp (a, b, 1).x, ==, b.x);
  g_assert_cmpfloat (b_vec3_lerp (a, b, 0).y, ==, a.y);
  g_assert_cmpfloat (b_vec3_lerp (a, b, 0.5).z, ==, 2.5);
  g_assert_cmpfloat (b_vec3_add (a, b).y, ==, 2.5);
  g_assert_cmpfloat (b_vec3_sub (a, b).x, ==, 5);
  g_assert_cmpfloat (b_vec3_scale (a, -2).z, ==, -6);
}

static void
test_mat (void)
{
  BMat3 a = axis_matrix (0, 0.3), b = axis_matrix (2, -1.1);
  BMat3 ab = b_mat3_mul (a, b);
  BVec3 v = b_vec3 (0.2, -0.7, 1.3);
  BQuat q = b_quat_normalize (b_quat (0.1, 0.2, -0.3, 0.9));
  BMat4 trs, m4;
  BVec3 p;

  /* Column vectors: (A B) v = A (B v). */
  g_assert_cmpfloat (
      vec3_dist (b_mat3_mul_vec3 (ab, v), b_mat3_mul_vec3 (a, b_mat3_mul_vec3 (b, v))), <, 1e-15);
  g_assert_cmpfloat (mat3_dist (b_mat3_mul (ab, b_mat3_transpose (ab)), b_mat3_identity ()), <,
                     1e-15);
  g_assert_cmpfloat (b_mat3_transpose (b).m[0][1], ==, b.m[1][0]);
  g_assert_cmpfloat (mat3_dist (b_mat3_mul (a, b_mat3_identity ()), a), ==, 0);

  /* translate * rotate * scale applied to a point: scale first, then rotate, then move. */
  trs = b_mat4_from_trs (b_vec3 (1, 2, 3), q, b_vec3 (2, 3, 4));
  p = b_mat4_mul_point (trs, v);
  g_assert_cmpfloat (
      vec3_dist (p, b_vec3_add (b_vec3 (1, 2, 3), b_quat_rotate (q, b_vec3 (0.4, -2.1, 5.2)))), <,
      1e-14);
  g_assert_cmpfloat (vec3_dist (b_mat4_get_translation (trs), b_vec3 (1, 2, 3)), ==, 0);
  g_assert_cmpfloat (
      mat3_dist (b_mat4_get_mat3 (b_mat4_from_trs (b_vec3 (5, 5, 5), q, b_vec3 (1, 1, 1))),
                 b_quat_to_mat3 (q)),
      ==, 0);
  m4 = b_mat4_mul (trs, b_mat4_identity ());
  g_assert_cmpmem (&m4, sizeof m4, &trs, sizeof trs);
  m4 = b_mat4_mul (b_mat4_from_trs (b_vec3 (1, 0, 0), b_quat_identity (), b_vec3 (1, 1, 1)),
                   b_mat4_from_trs (b_vec3 (0, 0, 0), b_quat_identity (), b_vec3 (2, 2, 2)));
  p = b_mat4_mul_point (m4, b_vec3 (1, 1, 1));
  g_assert_cmpfloat (vec3_dist (p, b_vec3 (3, 2, 2)), ==, 0);
}

/* ---- products ----------------------------------------------------------------------------- */

static void
test_quat_mul (void)
{
  BQuat i = b_quat (1, 0, 0, 0), j = b_quat (0, 1, 0, 0), k = b_quat (0, 0, 1, 0);
  BQuat r;
  GRand *rand = g_rand_new_with_seed (seed);

  /* Hamilton's rules ij = k, jk = i, ki = j, i^2 = -1. */
  r = b_quat_mul (i, j);
  g_assert_true (r.x == 0 && r.y == 0 && r.z == 1 && r.w == 0);
  r = b_quat_mul (j, k);
  g_assert_true (r.x == 1 && r.y == 0 && r.z == 0 && r.w == 0);
  r = b_quat_mul (k, i);
  g_assert_true (r.x == 0 && r.y == 1 && r.z == 0 && r.w == 0);
  r = b_quat_mul (i, i);
  g_assert_true (r.x == 0 && r.y == 0 && r.z == 0 && r.w == -1);
  r = b_quat_mul (j, i);
  g_assert_true (r.z == -1);

  for (int n = 0; n < 10000; n++)
    {
      BQuat a = random_quat (rand), b = random_quat (rand), c = random_quat (rand);
      BVec3 v = random_unit_vec3 (rand);
      BMat3 ma = b_quat_to_mat3 (a), mb = b_quat_to_mat3 (b);

      /* a * b applies b first, like the matrices. */
      FAIL_IF (mat3_dist (b_quat_to_mat3 (b_quat_mul (a, b)), b_mat3_mul (ma, mb)) > 1e-14,
               "mul %d vs matrices", n);
      FAIL_IF (
          vec3_dist (b_quat_rotate (b_quat_mul (a, b), v), b_quat_rotate (a, b_quat_rotate (b, v)))
              > 1e-14,
          "mul %d vs rotate", n);
      FAIL_IF (qdist (b_quat_mul (b_quat_mul (a, b), c), b_quat_mul (a, b_quat_mul (b, c))) > 1e-14,
               "associativity %d", n);
      FAIL_IF (vec3_dist (b_quat_rotate (a, v), b_mat3_mul_vec3 (ma, v)) > 1e-14, "rotate %d", n);
    }
  g_rand_free (rand);
}

static void
test_quat_inverse (void)
{
  BQuat q = b_quat (1, -2, 3, 0.5), r;
  double n2 = b_quat_dot (q, q);

  r = b_quat_mul (q, b_quat_inverse (q));
  g_assert_cmpfloat (qdist (r, b_quat_identity ()), <, 1e-15);
  r = b_quat_inverse (q);
  g_assert_cmpfloat_with_epsilon (r.x, -1 / n2, 1e-16);
  g_assert_cmpfloat_with_epsilon (r.w, 0.5 / n2, 1e-16);
  r = b_quat_conjugate (q);
  g_assert_true (r.x == -1 && r.y == 2 && r.z == -3 && r.w == 0.5);
  r = b_quat_inverse (b_quat (0, 0, 0, 0));
  g_assert_true (r.x == 0 && r.y == 0 && r.z == 0 && r.w == 1);
  r = b_quat_negate (q);
  g_assert_true (r.x == -1 && r.y == 2 && r.z == -3 && r.w == -0.5);

  g_assert_cmpfloat_with_epsilon (b_quat_length (b_quat_normalize (q)), 1, 1e-15);
  g_assert_cmpfloat (b_quat_length (q), ==, sqrt (n2));
  r = b_quat_normalize (b_quat (0, 0, 0, 0));
  g_assert_true (r.w == 1 && r.x == 0);
  r = b_quat_normalize (b_quat (NAN, 0, 0, 1));
  g_assert_true (r.w == 1 && r.x == 0);
  r = b_quat_normalize (b_quat (1e-200, 0, 0, 0));
  g_assert_cmpfloat (r.x, ==, 1);
}

static void
test_quat_rotate (void)
{
  BQuat q = b_quat_from_axis_angle (b_vec3 (0, 0, 1), G_PI_2);
  BVec3 v = b_quat_rotate (q, b_vec3 (1, 0, 0));

  /* Right-handed: 90 deg about z takes x to y. */
  g_assert_cmpfloat (vec3_dist (v, b_vec3 (0, 1, 0)), <, 1e-15);
  v = b_quat_rotate (b_quat_from_axis_angle (b_vec3 (1, 0, 0), G_PI_2), b_vec3 (0, 1, 0));
  g_assert_cmpfloat (vec3_dist (v, b_vec3 (0, 0, 1)), <, 1e-15);
  v = b_quat_rotate (b_quat_from_axis_angle (b_vec3 (0, 1, 0), G_PI_2), b_vec3 (0, 0, 1));
  g_assert_cmpfloat (vec3_dist (v, b_vec3 (1, 0, 0)), <, 1e-15);
}

/* ---- matrices ----------------------------------------------------------------------------- */

static void
test_matrix_known (void)
{
  for (int axis = 0; axis < 3; axis++)
    {
      BVec3 ax = b_vec3 (axis == 0, axis == 1, axis == 2);

      for (double a = -3.0; a <= 3.0; a += 0.25)
        {
          BQuat q = b_quat_from_axis_angle (ax, a);

          g_assert_cmpfloat (mat3_dist (b_quat_to_mat3 (q), axis_matrix (axis, a)), <, 1e-15);
          g_assert_cmpfloat (qdist (b_quat_from_mat3 (axis_matrix (axis, a)), q), <, 1e-15);
        }
    }
}

static void
test_matrix_roundtrip (void)
{
  GRand *rand = g_rand_new_with_seed (seed);
  int branch_seen[4] = { 0 };

  for (int n = 0; n < 100000; n++)
    {
      BQuat q = random_quat (rand);
      BMat3 m = b_quat_to_mat3 (q);
      BQuat r = b_quat_from_mat3 (m);
      double tr = m.m[0][0] + m.m[1][1] + m.m[2][2];

      /* Note which of Shepperd's four cases the matrix falls in, to know all were covered. */
      if (tr >= m.m[0][0] && tr >= m.m[1][1] && tr >= m.m[2][2])
        branch_seen[0]++;
      else if (m.m[0][0] >= m.m[1][1] && m.m[0][0] >= m.m[2][2])
        branch_seen[1]++;
      else if (m.m[1][1] >= m.m[2][2])
        branch_seen[2]++;
      else
        branch_seen[3]++;
      FAIL_IF (qdist (q, r) > 2e-15, "matrix roundtrip %d: %g", n, qdist (q, r));
      FAIL_IF (fabs (b_quat_length (r) - 1) > 4.5e-16, "unit %d", n);
    }
  for (int b = 0; b < 4; b++)
    g_assert_cmpint (branch_seen[b], >, 1000);
  g_rand_free (rand);
}

/* Rotations near 180 deg make 1 + trace vanish: the naive w = sqrt (1 + tr)/2 then divides
 * by almost zero. */
static void
test_matrix_near_180 (void)
{
  static const double offsets[] = { 0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3 };
  GRand *rand = g_rand_new_with_seed (seed);

  for (int axis = 0; axis < 3; axis++)
    for (guint o = 0; o < G_N_ELEMENTS (offsets); o++)
      for (int sign = -1; sign <= 1; sign += 2)
        for (int n = 0; n < 50; n++)
          {
            /* The axis itself, then axes tilted by up to 1e-3 from it. */
            BVec3 ax = b_vec3 (axis == 0, axis == 1, axis == 2);
            double angle = sign * (G_PI - offsets[o]);
            BQuat q, r;
            BMat3 m;

            if (n > 0)
              ax = b_vec3_normalize (
                  b_vec3_add (ax, b_vec3_scale (random_unit_vec3 (rand), 1e-3 * n / 50.0)));
            q = b_quat_from_axis_angle (ax, angle);
            m = b_quat_to_mat3 (q);
            g_assert_cmpfloat (m.m[0][0] + m.m[1][1] + m.m[2][2], <, -0.99);
            r = b_quat_from_mat3 (m);
            FAIL_IF (qdist (q, r) > 2e-15, "near 180 axis %d offset %g: %g", axis, offsets[o],
                     qdist (q, r));
            FAIL_IF (b_quat_angle_between (q, r) > 1e-15, "near 180 angle");
            /* The matrix built from r is m again. */
            FAIL_IF (mat3_dist (b_quat_to_mat3 (r), m) > 2e-15, "near 180 matrix");
          }
  g_rand_free (rand);
}

/* ---- log, exp, angle, canonical ----------------------------------------------------------- */

static void
test_log_exp (void)
{
  GRand *rand = g_rand_new_with_seed (seed);
  BQuat l, e;

  l = b_quat_log (b_quat_identity ());
  g_assert_true (l.x == 0 && l.y == 0 && l.z == 0 && l.w == 0);
  e = b_quat_exp (b_quat (0, 0, 0, 0));
  g_assert_true (e.x == 0 && e.y == 0 && e.z == 0 && e.w == 1);
  /* (axis * angle/2, 0) */
  l = b_quat_log (b_quat_from_axis_angle (b_vec3 (0, 2, 0), 1.5));
  g_assert_cmpfloat_with_epsilon (l.y, 0.75, 1e-15);
  g_assert_cmpfloat (fabs (l.x) + fabs (l.z) + fabs (l.w), ==, 0);
  e = b_quat_exp (b_quat_log (b_quat (0, 0, 0, -1)));
  g_assert_cmpfloat (qdist (e, b_quat (0, 0, 0, -1)), <, 1e-15);
  g_assert_cmpfloat (e.w, <, 0);

  for (int n = 0; n < 100000; n++)
    {
      BQuat q = random_quat (rand);
      double scale = pow (10.0, -g_rand_double_range (rand, 0, 12));
      BQuat small = b_quat_exp (b_quat (q.x * scale, q.y * scale, q.z * scale, 0));

      e = b_quat_exp (b_quat_log (q));
      /* Exact sign: exp (log q) is q, not -q. */
      FAIL_IF (fabs (e.x - q.x) + fabs (e.y - q.y) + fabs (e.z - q.z) + fabs (e.w - q.w) > 4e-15,
               "exp log %d", n);
      l = b_quat_log (small);
      FAIL_IF (fabs (l.x - q.x * scale) > 1e-15 * scale + 1e-300, "log small %d", n);
    }
  g_rand_free (rand);
}

static void
test_angle_between (void)
{
  BQuat a = b_quat_from_axis_angle (b_vec3 (1, 2, 3), 0.7);

  /* Rounding in the product leaves ~1e-17 of vector part. */
  g_assert_cmpfloat (b_quat_angle_between (a, a), <, 1e-16);
  g_assert_cmpfloat (b_quat_angle_between (a, b_quat_negate (a)), <, 1e-16);
  g_assert_cmpfloat_with_epsilon (
      b_quat_angle_between (b_quat_identity (), b_quat_from_axis_angle (b_vec3 (1, 0, 0), G_PI_2)),
      G_PI_2, 1e-15);
  g_assert_cmpfloat_with_epsilon (b_quat_angle_between (b_quat_identity (), b_quat (0, 1, 0, 0)),
                                  G_PI, 1e-15);
  /* 3 deg about x followed by 0.6 rad about x: 0.6 rad apart; past pi it wraps round. */
  g_assert_cmpfloat_with_epsilon (
      b_quat_angle_between (b_quat_from_axis_angle (b_vec3 (1, 0, 0), 0.3),
                            b_quat_from_axis_angle (b_vec3 (1, 0, 0), 0.9)),
      0.6, 1e-15);
  g_assert_cmpfloat_with_epsilon (
      b_quat_angle_between (b_quat_from_axis_angle (b_vec3 (0, 0, 1), -2.0),
                            b_quat_from_axis_angle (b_vec3 (0, 0, 1), 2.0)),
      2 * G_PI - 4.0, 1e-15);
  /* Tiny angles keep their digits (2 acos (dot) would give 0 or 2e-8 here). */
  for (double t = 1e-12; t < 1e-3; t *= 10)
    {
      BQuat b = b_quat_mul (b_quat_from_axis_angle (b_vec3 (0, 1, 1), t), a);

      g_assert_cmpfloat (fabs (b_quat_angle_between (a, b) - t), <, 1e-15 * t + 3e-16);
    }
}

static void
test_canonical (void)
{
  BQuat c;

  c = b_quat_canonical (b_quat (1, 2, 3, -0.5));
  g_assert_true (c.w == 0.5 && c.x == -1);
  c = b_quat_canonical (b_quat (1, 2, 3, 0.5));
  g_assert_true (c.w == 0.5 && c.x == 1);
  c = b_quat_canonical (b_quat (-1, 2, 3, 0));
  g_assert_true (c.x == 1 && c.y == -2);
  c = b_quat_canonical (b_quat (0, -1, 3, 0));
  g_assert_true (c.y == 1 && c.z == -3);
  c = b_quat_canonical (b_quat (0, 0, -1, 0));
  g_assert_true (c.z == 1);
  c = b_quat_canonical (b_quat (0, 0, 1, 0));
  g_assert_true (c.z == 1);

  c = b_quat_align (b_quat (0, 0, 0.6, -0.8), b_quat_identity ());
  g_assert_true (c.w == 0.8 && c.z == -0.6);
  c = b_quat_align (b_quat (0, 0, 0.6, 0.8), b_quat_identity ());
  g_assert_true (c.w == 0.8 && c.z == 0.6);
  c = b_quat_align (b_quat (0, 0, 0.6, -0.8), b_quat (0, 0, 1, 0));
  g_assert_true (c.w == -0.8);
}

/* ---- axis-angle --------------------------------------------------------------------------- */

static void
test_axis_angle_identity (void)
{
  BVec3 axis = b_vec3 (7, 7, 7);
  double angle = 7;
  BQuat q;

  b_quat_to_axis_angle (b_quat_identity (), &axis, &angle);
  g_assert_true (axis.x == 1 && axis.y == 0 && axis.z == 0 && angle == 0);
  b_quat_to_axis_angle (b_quat (0, 0, 0, -1), &axis, &angle);
  g_assert_true (axis.x == 1 && angle == 0);
  q = b_quat_from_axis_angle (b_vec3 (0, 0, 0), 1.0);
  g_assert_true (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 1);
  q = b_quat_from_axis_angle (b_vec3 (0, 3, 0), 0.0);
  g_assert_true (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 1);
}

static void
test_axis_angle_180 (void)
{
  BVec3 axis;
  double angle;

  b_quat_to_axis_angle (b_quat (0, 1, 0, 0), &axis, &angle);
  g_assert_cmpfloat (angle, ==, G_PI);
  g_assert_true (axis.x == 0 && axis.y == 1 && axis.z == 0);
  b_quat_to_axis_angle (b_quat_from_axis_angle (b_vec3 (1, 1, 0), G_PI), &axis, &angle);
  g_assert_cmpfloat_with_epsilon (angle, G_PI, 1e-15);
  g_assert_cmpfloat (vec3_dist (axis, b_vec3_normalize (b_vec3 (1, 1, 0))), <, 1e-15);
  /* -180 deg is +180 deg about the opposite axis... or the same axis: angle stays in [0, pi]. */
  b_quat_to_axis_angle (b_quat_from_axis_angle (b_vec3 (0, 0, 1), -G_PI + 1e-9), &axis, &angle);
  g_assert_cmpfloat_with_epsilon (angle, G_PI - 1e-9, 1e-15);
  g_assert_cmpfloat (axis.z, ==, -1);
  /* 270 deg is 90 deg the other way. */
  b_quat_to_axis_angle (b_quat_from_axis_angle (b_vec3 (0, 0, 1), 1.5 * G_PI), &axis, &angle);
  g_assert_cmpfloat_with_epsilon (angle, G_PI_2, 1e-15);
  g_assert_cmpfloat (axis.z, ==, -1);
}

static void
test_axis_angle_w_above_one (void)
{
  BVec3 axis;
  double angle;

  /* w a few ulp above 1 (rounding after a product): acos (w) would be NaN. */
  b_quat_to_axis_angle (b_quat (0, 0, 0, 1.0000000000000004), &axis, &angle);
  g_assert_true (angle == 0 && axis.x == 1);
  b_quat_to_axis_angle (b_quat (3e-9, 0, 0, 1.0000000000000002), &axis, &angle);
  g_assert_false (isnan (angle));
  g_assert_cmpfloat_with_epsilon (angle, 6e-9, 1e-20);
  g_assert_true (axis.x == 1 && axis.y == 0);
  b_quat_to_axis_angle (b_quat (0, -2e-12, 0, -1.0000000000000002), &axis, &angle);
  g_assert_cmpfloat_with_epsilon (angle, 4e-12, 1e-22);
  g_assert_cmpfloat (axis.y, ==, 1);
}

static void
test_axis_angle_roundtrip (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int n = 0; n < 100000; n++)
    {
      BVec3 ax = random_unit_vec3 (rand), ax2;
      double angle = g_rand_double_range (rand, 0, G_PI), angle2;
      BQuat q
          = b_quat_from_axis_angle (b_vec3_scale (ax, g_rand_double_range (rand, 0.1, 10)), angle);

      FAIL_IF (fabs (b_quat_length (q) - 1) > 4e-16, "unit %d", n);
      b_quat_to_axis_angle (q, &ax2, &angle2);
      FAIL_IF (angle2 < 0 || angle2 > G_PI, "range %d", n);
      FAIL_IF (fabs (angle2 - angle) > 2e-15, "angle %d: %g vs %g", n, angle2, angle);
      FAIL_IF (vec3_dist (ax, ax2) > 1e-15 / MAX (sin (angle / 2), 1e-3), "axis %d", n);
      b_quat_to_axis_angle (b_quat_negate (q), &ax2, &angle2);
      FAIL_IF (fabs (angle2 - angle) > 2e-15, "negated angle %d", n);
    }
  g_rand_free (rand);
}

int
main (int argc, char **argv)
{
  const char *s = g_getenv ("BROOME_TEST_SEED");

  if (s)
    seed = (guint32) strtoul (s, NULL, 10);
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/core/vec3/ops", test_vec3);
  g_test_add_func ("/core/mat/ops", test_mat);
  g_test_add_func ("/core/quat/mul", test_quat_mul);
  g_test_add_func ("/core/quat/inverse", test_quat_inverse);
  g_test_add_func ("/core/quat/rotate", test_quat_rotate);
  g_test_add_func ("/core/quat/matrix/known", test_matrix_known);
  g_test_add_func ("/core/quat/matrix/roundtrip", test_matrix_roundtrip);
  g_test_add_func ("/core/quat/matrix/near-180", test_matrix_near_180);
  g_test_add_func ("/core/quat/log-exp", test_log_exp);
  g_test_add_func ("/core/quat/angle-between", test_angle_between);
  g_test_add_func ("/core/quat/canonical", test_canonical);
  g_test_add_func ("/core/quat/axis-angle/identity", test_axis_angle_identity);
  g_test_add_func ("/core/quat/axis-angle/180", test_axis_angle_180);
  g_test_add_func ("/core/quat/axis-angle/w-above-one", test_axis_angle_w_above_one);
  g_test_add_func ("/core/quat/axis-angle/roundtrip", test_axis_angle_roundtrip);
  return g_test_run ();
}
