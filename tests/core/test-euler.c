/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/core/euler.h: Shoemake's encoding and the naming table taken literally, round
 * trips in all 24 orders at and near gimbal lock, the closest-to-hint filter against brute
 * force, and the known examples (Lander 1998, three.js, BVH). */
#include "euler.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Random tests: fixed seed (BROOME_TEST_SEED overrides it), printed with every failure. */
static guint32 seed = 19980301;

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

#define DEG (G_PI / 180.0)
enum
{
  X,
  Y,
  Z
};

/* The table of euler.h, one row per name, written out by hand: the product read left to
 * right, each factor an axis and the index of its angle. */
static const struct
{
  const char *name;
  BEulerOrder order;
  int axis[3], angle[3];
} table[] = {
  /* static frame: R = R_third (v2) R_second (v1) R_first (v0) */
  { "XYZ", B_EULER_XYZ, { Z, Y, X }, { 2, 1, 0 } },
  { "XZY", B_EULER_XZY, { Y, Z, X }, { 2, 1, 0 } },
  { "YZX", B_EULER_YZX, { X, Z, Y }, { 2, 1, 0 } },
  { "YXZ", B_EULER_YXZ, { Z, X, Y }, { 2, 1, 0 } },
  { "ZXY", B_EULER_ZXY, { Y, X, Z }, { 2, 1, 0 } },
  { "ZYX", B_EULER_ZYX, { X, Y, Z }, { 2, 1, 0 } },
  { "XYX", B_EULER_XYX, { X, Y, X }, { 2, 1, 0 } },
  { "XZX", B_EULER_XZX, { X, Z, X }, { 2, 1, 0 } },
  { "YZY", B_EULER_YZY, { Y, Z, Y }, { 2, 1, 0 } },
  { "YXY", B_EULER_YXY, { Y, X, Y }, { 2, 1, 0 } },
  { "ZXZ", B_EULER_ZXZ, { Z, X, Z }, { 2, 1, 0 } },
  { "ZYZ", B_EULER_ZYZ, { Z, Y, Z }, { 2, 1, 0 } },
  /* rotating frame: R = R_first (v0) R_second (v1) R_third (v2) */
  { "rXYZ", B_EULER_rXYZ, { X, Y, Z }, { 0, 1, 2 } },
  { "rXZY", B_EULER_rXZY, { X, Z, Y }, { 0, 1, 2 } },
  { "rYZX", B_EULER_rYZX, { Y, Z, X }, { 0, 1, 2 } },
  { "rYXZ", B_EULER_rYXZ, { Y, X, Z }, { 0, 1, 2 } },
  { "rZXY", B_EULER_rZXY, { Z, X, Y }, { 0, 1, 2 } },
  { "rZYX", B_EULER_rZYX, { Z, Y, X }, { 0, 1, 2 } },
  { "rXYX", B_EULER_rXYX, { X, Y, X }, { 0, 1, 2 } },
  { "rXZX", B_EULER_rXZX, { X, Z, X }, { 0, 1, 2 } },
  { "rYZY", B_EULER_rYZY, { Y, Z, Y }, { 0, 1, 2 } },
  { "rYXY", B_EULER_rYXY, { Y, X, Y }, { 0, 1, 2 } },
  { "rZXZ", B_EULER_rZXZ, { Z, X, Z }, { 0, 1, 2 } },
  { "rZYZ", B_EULER_rZYZ, { Z, Y, Z }, { 0, 1, 2 } },
};

static BMat3
axis_matrix (int axis, double a)
{
  double c = cos (a), s = sin (a);

  switch (axis)
    {
    case X:
      return (BMat3){ { { 1, 0, 0 }, { 0, c, -s }, { 0, s, c } } };
    case Y:
      return (BMat3){ { { c, 0, s }, { 0, 1, 0 }, { -s, 0, c } } };
    default:
      return (BMat3){ { { c, -s, 0 }, { s, c, 0 }, { 0, 0, 1 } } };
    }
}

static BQuat
axis_quat (int axis, double a)
{
  return b_quat_from_axis_angle (b_vec3 (axis == X, axis == Y, axis == Z), a);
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

static BQuat
random_quat (GRand *rand)
{
  double u1 = g_rand_double (rand), u2 = g_rand_double (rand), u3 = g_rand_double (rand);
  double r1 = sqrt (1.0 - u1), r2 = sqrt (u1);

  return b_quat (r1 * sin (2 * G_PI * u2), r1 * cos (2 * G_PI * u2), r2 * sin (2 * G_PI * u3),
                 r2 * cos (2 * G_PI * u3));
}

static double
dist (BEuler a, BEuler b)
{
  return sqrt ((a.v[0] - b.v[0]) * (a.v[0] - b.v[0]) + (a.v[1] - b.v[1]) * (a.v[1] - b.v[1])
               + (a.v[2] - b.v[2]) * (a.v[2] - b.v[2]));
}

static gboolean
euler_is_nan (BEuler e)
{
  return isnan (e.v[0]) || isnan (e.v[1]) || isnan (e.v[2]);
}

static double
lock_value (BEulerOrder order, int which)
{
  if (b_euler_order_is_proper (order))
    return which ? G_PI : 0.0;
  return which ? G_PI_2 : -G_PI_2;
}

/* ---- names and encoding ------------------------------------------------------------------- */

static void
test_names (void)
{
  BEulerOrder o = B_EULER_ZYX;

  g_assert_cmpint (G_N_ELEMENTS (table), ==, B_EULER_N_ORDERS);
  for (guint n = 0; n < G_N_ELEMENTS (table); n++)
    {
      BEulerOrder found = B_EULER_N_ORDERS;
      gboolean rot = table[n].name[0] == 'r';
      const char *letters = table[n].name + rot;
      char product[64];
      int a[3];

      g_assert_cmpstr (b_euler_order_name (table[n].order), ==, table[n].name);
      g_assert_true (b_euler_order_from_name (table[n].name, &found));
      g_assert_cmpint (found, ==, table[n].order);
      g_assert_true (b_euler_order_is_valid (table[n].order));
      g_assert_cmpint (b_euler_order_is_rotating (table[n].order), ==, rot);
      g_assert_cmpint (b_euler_order_is_proper (table[n].order), ==, letters[0] == letters[2]);
      /* v[k] turns about the k-th letter. */
      for (int k = 0; k < 3; k++)
        g_assert_cmpint (b_euler_order_axis (table[n].order, k), ==, letters[k] - 'X');
      /* The product string is the table's product. */
      g_snprintf (product, sizeof product, "R%c\302\267R%c\302\267R%c", 'x' + table[n].axis[0],
                  'x' + table[n].axis[1], 'x' + table[n].axis[2]);
      g_assert_cmpstr (b_euler_order_product (table[n].order), ==, product);
      if (!rot)
        {
          for (int k = 0; k < 3; k++)
            a[k] = letters[k] - 'X';
          g_assert_true (b_euler_order_from_axes (a[0], a[1], a[2], &found));
          g_assert_cmpint (found, ==, table[n].order);
        }
    }
  g_assert_false (b_euler_order_from_name ("xyz", &o));
  g_assert_false (b_euler_order_from_name ("RXYZ", &o));
  g_assert_false (b_euler_order_from_name ("", &o));
  g_assert_false (b_euler_order_from_name (NULL, &o));
  g_assert_false (b_euler_order_from_axes (0, 0, 1, &o));
  g_assert_false (b_euler_order_from_axes (0, 1, 1, &o));
  g_assert_false (b_euler_order_from_axes (0, 1, 3, &o));
  g_assert_cmpint (o, ==, B_EULER_ZYX);
  g_assert_null (b_euler_order_name (B_EULER_N_ORDERS));
  g_assert_null (b_euler_order_product ((BEulerOrder) -1));
  g_assert_false (b_euler_order_is_valid (-1));
  g_assert_false (b_euler_order_is_valid (24));
}

/* Shoemake's EulGetOrd, written out again: the enum values must decode to their names. */
static void
test_shoemake_encoding (void)
{
  static const int safe[4] = { 0, 1, 2, 0 }, next[4] = { 1, 2, 0, 1 };

  for (int o = 0; o < B_EULER_N_ORDERS; o++)
    {
      int f = o & 1, s = (o >> 1) & 1, n = (o >> 2) & 1, i = safe[(o >> 3) & 3];
      int j = next[i + n], k = next[i + 1 - n], h = s ? i : k;
      char name[5];

      /* Static: letters i, j, h; rotating: the same product, read backwards, "r" prefix. */
      if (f)
        g_snprintf (name, sizeof name, "r%c%c%c", 'X' + h, 'X' + j, 'X' + i);
      else
        g_snprintf (name, sizeof name, "%c%c%c", 'X' + i, 'X' + j, 'X' + h);
      g_assert_cmpstr (b_euler_order_name ((BEulerOrder) o), ==, name);
    }
}

/* ---- composition -------------------------------------------------------------------------- */

static void
test_table_products (void)
{
  /* Angles of a few turns, and big ones (many turns; beyond 2e5 rad the library hands the
   * half angles to libm). */
  static const double range[] = { 7, 7, 1000, 3e5 };
  GRand *rand = g_rand_new_with_seed (seed);

  for (guint n = 0; n < G_N_ELEMENTS (table); n++)
    for (int trial = 0; trial < 4000; trial++)
      {
        double w = range[trial % G_N_ELEMENTS (range)];
        BEuler e = b_euler (g_rand_double_range (rand, -w, w), g_rand_double_range (rand, -w, w),
                            g_rand_double_range (rand, -w, w));
        BMat3 r = b_mat3_identity ();
        BQuat q = b_quat_identity ();

        for (int f = 0; f < 3; f++)
          {
            r = b_mat3_mul (r, axis_matrix (table[n].axis[f], e.v[table[n].angle[f]]));
            q = b_quat_mul (q, axis_quat (table[n].axis[f], e.v[table[n].angle[f]]));
          }
        FAIL_IF (mat3_dist (b_euler_to_mat3 (e, table[n].order), r) > 1e-14,
                 "%s: to_mat3 is not the product in the table", table[n].name);
        FAIL_IF (mat3_dist (b_quat_to_mat3 (b_euler_to_quat (e, table[n].order)), r) > 1e-14,
                 "%s: to_quat is not the product in the table", table[n].name);
        FAIL_IF (b_quat_angle_between (b_euler_to_quat (e, table[n].order), q) > 1e-14,
                 "%s: to_quat is not the quaternion product", table[n].name);
      }
  g_rand_free (rand);
}

/* ---- round trips -------------------------------------------------------------------------- */

static void
test_roundtrip (void)
{
  static const double near[] = { 0, 1e-15, 1e-12, 1e-10, 1e-9 };
  GRand *rand = g_rand_new_with_seed (seed);

  for (int o = 0; o < B_EULER_N_ORDERS; o++)
    {
      BEulerOrder order = (BEulerOrder) o;
      double worst = 0;

      for (int n = 0; n < 100000; n++)
        {
          BEuler e = b_euler (g_rand_double_range (rand, -2 * G_PI, 2 * G_PI),
                              g_rand_double_range (rand, -2 * G_PI, 2 * G_PI),
                              g_rand_double_range (rand, -2 * G_PI, 2 * G_PI));
          BQuat q1, q2;
          BEuler d;
          double err, lo, hi;

          /* A fifth at lock or within 1e-9 of it (either lock, either side). */
          if (n % 5 == 0)
            e.v[1] = lock_value (order, n % 2)
                     + near[(n / 10) % G_N_ELEMENTS (near)] * (n % 4 < 2 ? 1 : -1)
                           * g_rand_double (rand);
          q1 = b_euler_to_quat (e, order);
          d = n % 7 == 3 ? b_euler_from_mat3 (b_quat_to_mat3 (q1), order)
                         : b_euler_from_quat (q1, order);
          FAIL_IF (euler_is_nan (d), "%s: NaN from (%.17g, %.17g, %.17g)",
                   b_euler_order_name (order), e.v[0], e.v[1], e.v[2]);
          q2 = b_euler_to_quat (d, order);
          err = b_quat_angle_between (q1, q2);
          worst = MAX (worst, err);
          FAIL_IF (err > 1e-12, "%s: (%.17g, %.17g, %.17g) recomposes %g rad off",
                   b_euler_order_name (order), e.v[0], e.v[1], e.v[2], err);
          lo = b_euler_order_is_proper (order) ? 0 : -G_PI_2;
          hi = b_euler_order_is_proper (order) ? G_PI : G_PI_2;
          FAIL_IF (d.v[1] < lo || d.v[1] > hi || fabs (d.v[0]) > G_PI || fabs (d.v[2]) > G_PI
                       || d.v[0] == -G_PI || d.v[2] == -G_PI,
                   "%s: (%.17g, %.17g, %.17g) out of range", b_euler_order_name (order), d.v[0],
                   d.v[1], d.v[2]);
        }
      /* Uniform rotations, also through the matrix. */
      for (int n = 0; n < 10000; n++)
        {
          BQuat q = random_quat (rand);
          double e1
              = b_quat_angle_between (q, b_euler_to_quat (b_euler_from_quat (q, order), order));
          double e2 = b_quat_angle_between (
              q, b_euler_to_quat (b_euler_from_mat3 (b_quat_to_mat3 (q), order), order));

          FAIL_IF (e1 > 1e-12 || e2 > 1e-12, "%s: uniform %d", b_euler_order_name (order), n);
        }
      g_test_message ("%-4s worst recomposition %.2g rad", b_euler_order_name (order), worst);
    }
  g_rand_free (rand);
}

static void
test_lock_convention (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int o = 0; o < B_EULER_N_ORDERS; o++)
    for (int n = 0; n < 1000; n++)
      {
        BEulerOrder order = (BEulerOrder) o;
        BEuler e = b_euler (g_rand_double_range (rand, -G_PI, G_PI), lock_value (order, n % 2),
                            g_rand_double_range (rand, -G_PI, G_PI));
        BQuat q = b_euler_to_quat (e, order);
        BEuler d = b_euler_from_quat (q, order);

        /* At lock only v0 and v2 together are defined; the convention puts all in v0. */
        FAIL_IF (d.v[2] != 0, "%s: v2 = %g at lock", b_euler_order_name (order), d.v[2]);
        FAIL_IF (b_euler_lock_distance (d, order) > 1e-15, "%s: middle angle %.17g at lock",
                 b_euler_order_name (order), d.v[1]);
        FAIL_IF (b_quat_angle_between (q, b_euler_to_quat (d, order)) > 1e-14, "%s lock",
                 b_euler_order_name (order));
      }
  g_rand_free (rand);
}

static void
test_alternate_and_lock_distance (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int o = 0; o < B_EULER_N_ORDERS; o++)
    for (int n = 0; n < 5000; n++)
      {
        BEulerOrder order = (BEulerOrder) o;
        BEuler e = b_euler_from_quat (random_quat (rand), order);
        BEuler a = b_euler_alternate (e, order), aa = b_euler_alternate (a, order);
        double da = dist (a, e);

        FAIL_IF (b_quat_angle_between (b_euler_to_quat (e, order), b_euler_to_quat (a, order))
                     > 1e-14,
                 "%s: alternate is another rotation", b_euler_order_name (order));
        FAIL_IF (da < 0.1, "%s: alternate is the same triple", b_euler_order_name (order));
        FAIL_IF (dist (aa, e) > 1e-14, "%s: alternate twice", b_euler_order_name (order));
        /* Same distance from lock on both branches. */
        FAIL_IF (fabs (b_euler_lock_distance (a, order) - b_euler_lock_distance (e, order)) > 1e-15,
                 "%s: lock distance differs between branches", b_euler_order_name (order));
      }
  g_assert_cmpfloat_with_epsilon (b_euler_lock_distance (b_euler (1, G_PI_2 - 0.1, 2), B_EULER_XYZ),
                                  0.1, 1e-15);
  g_assert_cmpfloat_with_epsilon (
      b_euler_lock_distance (b_euler (1, -G_PI_2 + 0.2, 2), B_EULER_rZXY), 0.2, 1e-15);
  g_assert_cmpfloat_with_epsilon (b_euler_lock_distance (b_euler (0, 1.5 * G_PI, 0), B_EULER_YXZ),
                                  0, 1e-15);
  g_assert_cmpfloat_with_epsilon (b_euler_lock_distance (b_euler (0, 0, 0), B_EULER_ZYX), G_PI_2,
                                  1e-15);
  g_assert_cmpfloat_with_epsilon (b_euler_lock_distance (b_euler (0, 0.3, 0), B_EULER_ZXZ), 0.3,
                                  1e-15);
  g_assert_cmpfloat_with_epsilon (b_euler_lock_distance (b_euler (0, G_PI - 0.1, 0), B_EULER_rYZY),
                                  0.1, 1e-15);
  g_assert_cmpfloat_with_epsilon (b_euler_lock_distance (b_euler (0, -0.2, 0), B_EULER_XYX), 0.2,
                                  1e-15);
  /* The formulas of the header. */
  {
    BEuler a = b_euler_alternate (b_euler (0.1, 0.2, 0.3), B_EULER_XYZ);
    BEuler p = b_euler_alternate (b_euler (0.1, 0.2, 0.3), B_EULER_ZXZ);

    g_assert_cmpfloat_with_epsilon (a.v[0], 0.1 - G_PI, 1e-15);
    g_assert_cmpfloat_with_epsilon (a.v[1], G_PI - 0.2, 1e-15);
    g_assert_cmpfloat_with_epsilon (a.v[2], 0.3 - G_PI, 1e-15);
    g_assert_cmpfloat_with_epsilon (p.v[0], 0.1 - G_PI, 1e-15);
    g_assert_cmpfloat_with_epsilon (p.v[1], -0.2, 1e-15);
    g_assert_cmpfloat_with_epsilon (p.v[2], 0.3 - G_PI, 1e-15);
  }
  g_rand_free (rand);
}

/* ---- closest to hint ---------------------------------------------------------------------- */

static BEuler
random_triple (GRand *rand, double range)
{
  return b_euler (g_rand_double_range (rand, -range, range),
                  g_rand_double_range (rand, -range, range),
                  g_rand_double_range (rand, -range, range));
}

static void
test_hint_exact (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int o = 0; o < B_EULER_N_ORDERS; o++)
    for (int n = 0; n < 20000; n++)
      {
        BEulerOrder order = (BEulerOrder) o;
        BEuler h = random_triple (rand, 3 * G_PI);
        BQuat q;
        BEuler r;

        if (n % 4 == 0)
          h.v[1] = lock_value (order, n % 8 == 0);
        q = b_euler_to_quat (h, order);
        if (n % 2)
          q = b_quat_negate (q);
        r = b_euler_from_quat_hint (q, order, h);
        FAIL_IF (memcmp (&r, &h, sizeof h) != 0, "%s: hint (%.17g, %.17g, %.17g) not returned",
                 b_euler_order_name (order), h.v[0], h.v[1], h.v[2]);
      }
  g_rand_free (rand);
}

/* Brute force over both branches, every k * 2 pi on each angle, and (near lock) every split
 * of the coupled angle on a grid: the result must be a triple of q no farther from the hint
 * than any candidate that recomposes to q. */
static void
test_hint_brute_force (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int o = 0; o < B_EULER_N_ORDERS; o++)
    for (int n = 0; n < 2000; n++)
      {
        BEulerOrder order = (BEulerOrder) o;
        BQuat q = random_quat (rand);
        BEuler h = random_triple (rand, 3 * G_PI);
        BEuler r = b_euler_from_quat_hint (q, order, h);
        BEuler e = b_euler_from_quat (q, order), branch[2];
        double best = G_MAXDOUBLE;

        branch[0] = e;
        branch[1] = b_euler_alternate (e, order);
        for (int b = 0; b < 2; b++)
          for (int k0 = -3; k0 <= 3; k0++)
            for (int k1 = -3; k1 <= 3; k1++)
              for (int k2 = -3; k2 <= 3; k2++)
                best = MIN (best, dist (b_euler (branch[b].v[0] + 2 * G_PI * k0,
                                                 branch[b].v[1] + 2 * G_PI * k1,
                                                 branch[b].v[2] + 2 * G_PI * k2),
                                        h));
        FAIL_IF (b_quat_angle_between (b_euler_to_quat (r, order), q) > 1e-12,
                 "%s: hint result is another rotation", b_euler_order_name (order));
        FAIL_IF (fabs (dist (r, h) - best) > 1e-12,
                 "%s: hint result %g from the hint, brute force %g", b_euler_order_name (order),
                 dist (r, h), best);
      }
  g_rand_free (rand);
}

static void
test_hint_near_lock (void)
{
  static const double near[] = { 0, 1e-15, 1e-14, 5e-14, 1e-12, 1e-9, 1e-6 };
  const int steps = 2000;
  GRand *rand = g_rand_new_with_seed (seed);

  for (int o = 0; o < B_EULER_N_ORDERS; o++)
    for (guint w = 0; w < G_N_ELEMENTS (near); w++)
      for (int n = 0; n < 4; n++)
        {
          BEulerOrder order = (BEulerOrder) o;
          BEuler e = random_triple (rand, G_PI), h = random_triple (rand, 2 * G_PI), r, d;
          /* euler.h: within 1e-13 rad of lock, every split counts as the same rotation. */
          gboolean at_lock = near[w] <= 1e-13;
          /* Off lock the split is defined only to ~1e-16 / (lock distance): the triple q was
           * built from is a candidate only that far. */
          double slack = 1e-15 / MAX (near[w], 1e-15);
          double best = G_MAXDOUBLE, best_built = G_MAXDOUBLE;
          BQuat q;

          e.v[1] = lock_value (order, n % 2) + (n < 2 ? near[w] : -near[w]);
          q = b_euler_to_quat (e, order);
          r = b_euler_from_quat_hint (q, order, h);
          d = b_euler_from_quat (q, order);
          FAIL_IF (b_quat_angle_between (b_euler_to_quat (r, order), q) > 1e-12,
                   "%s: near-lock hint result is another rotation", b_euler_order_name (order));

          /* Candidates: both branches of the decomposition and of the built triple; at lock
           * also v0 moved by lambda and v2 by -+lambda (either coupling sign) on a fine grid,
           * keeping the moves that are still q; each angle then shifted by 2 pi k nearest
           * the hint. */
          for (int b = 0; b < 4; b++)
            for (int sign = -1; sign <= 1; sign += 2)
              for (int s = at_lock ? -steps : 0; s <= (at_lock ? steps : 0); s++)
                {
                  BEuler c = b == 0   ? d
                             : b == 1 ? b_euler_alternate (d, order)
                             : b == 2 ? e
                                      : b_euler_alternate (e, order);
                  double lambda = G_PI * s / steps;

                  c.v[0] += lambda;
                  c.v[2] -= sign * lambda;
                  for (int k = 0; k < 3; k++)
                    c.v[k] += 2 * G_PI * nearbyint ((h.v[k] - c.v[k]) / (2 * G_PI));
                  if (dist (c, h) < (b < 2 ? best : best_built)
                      && b_quat_angle_between (b_euler_to_quat (c, order), q) <= 1e-12)
                    {
                      if (b < 2)
                        best = dist (c, h);
                      else
                        best_built = dist (c, h);
                    }
                }
          FAIL_IF (dist (r, h) > best + 1e-12 || dist (r, h) > best_built + 1e-12 + slack,
                   "%s, %g from lock: result %g from the hint, a candidate %g / %g",
                   b_euler_order_name (order), near[w], dist (r, h), best, best_built);
          /* At lock the grid finds the projection to within its step; off lock the result is
           * the nearer branch itself. */
          FAIL_IF (dist (r, h) < best - (at_lock ? 2 * G_PI / steps : 1e-12),
                   "%s, %g from lock: %g, candidates %g", b_euler_order_name (order), near[w],
                   dist (r, h), best);
        }
  g_rand_free (rand);
}

static void
test_hint_known (void)
{
  /* XYZ at +90 deg: R = Rz (v2 - v0) Ry (90), only v0 - v2 = 0.2 is defined. The hint
   * (0.1, 1.5, 0.9) projects onto that line at (0.6, pi/2, 0.4). */
  BQuat q = b_euler_to_quat (b_euler (0.5, G_PI_2, 0.3), B_EULER_XYZ);
  BEuler r = b_euler_from_quat_hint (q, B_EULER_XYZ, b_euler (0.1, 1.5, 0.9));

  g_assert_cmpfloat_with_epsilon (r.v[0], 0.6, 1e-14);
  g_assert_cmpfloat_with_epsilon (r.v[1], G_PI_2, 1e-14);
  g_assert_cmpfloat_with_epsilon (r.v[2], 0.4, 1e-14);

  /* Multiples of 360 deg follow the hint: the artist's 370 deg stays 370-ish. */
  q = b_euler_to_quat (b_euler (10.5 * DEG, 10 * DEG, -40 * DEG), B_EULER_YXZ);
  r = b_euler_from_quat_hint (q, B_EULER_YXZ, b_euler (370 * DEG, 10 * DEG, -400 * DEG));
  g_assert_cmpfloat_with_epsilon (r.v[0], 370.5 * DEG, 1e-13);
  g_assert_cmpfloat_with_epsilon (r.v[1], 10 * DEG, 1e-13);
  g_assert_cmpfloat_with_epsilon (r.v[2], -400 * DEG, 1e-13);

  /* The other branch when it is nearer: (180, 0, 180) from a hint near it. */
  q = b_euler_to_quat (b_euler (0, G_PI, 0), B_EULER_XYZ);
  r = b_euler_from_quat_hint (q, B_EULER_XYZ, b_euler (179 * DEG, 1 * DEG, 181 * DEG));
  g_assert_cmpfloat_with_epsilon (r.v[0], G_PI, 1e-13);
  g_assert_cmpfloat_with_epsilon (r.v[1], 0, 1e-13);
  g_assert_cmpfloat_with_epsilon (r.v[2], G_PI, 1e-13);
}

/* ---- known examples ----------------------------------------------------------------------- */

static void
test_lander (void)
{
  BEuler zero = b_euler (0, 0, 0);
  BEuler a = b_euler (0, 180 * DEG, 0), b = b_euler (180 * DEG, 0, 180 * DEG);
  BQuat qa = b_euler_to_quat (a, B_EULER_XYZ), qb = b_euler_to_quat (b, B_EULER_XYZ);
  BEuler ha = b_euler_lerp (zero, a, 0.5), hb = b_euler_lerp (zero, b, 0.5);
  BQuat sa = b_quat_slerp (b_quat_identity (), qa, 0.5);
  BQuat sb = b_quat_slerp (b_quat_identity (), qb, 0.5);

  /* Same orientation... */
  g_assert_cmpfloat (b_quat_angle_between (qa, qb), <, 1e-15);
  /* ...but halfway from zero by Euler lerp: (0, 90, 0) and (90, 0, 90), two poses 90 deg
   * apart (the second is 120 deg about (1, 1, 1)). */
  g_assert_cmpfloat_with_epsilon (ha.v[1], 90 * DEG, 1e-15);
  g_assert_true (ha.v[0] == 0 && ha.v[2] == 0);
  g_assert_cmpfloat_with_epsilon (hb.v[0], 90 * DEG, 1e-15);
  g_assert_cmpfloat_with_epsilon (hb.v[2], 90 * DEG, 1e-15);
  g_assert_true (hb.v[1] == 0);
  g_assert_cmpfloat_with_epsilon (
      b_quat_angle_between (b_euler_to_quat (ha, B_EULER_XYZ), b_euler_to_quat (hb, B_EULER_XYZ)),
      90 * DEG, 1e-14);
  /* Slerp does not care which triple was stored. */
  g_assert_cmpfloat (b_quat_angle_between (sa, sb), <, 1e-15);
  g_assert_cmpfloat_with_epsilon (b_quat_angle_between (b_quat_identity (), sa), 90 * DEG, 1e-15);
}

static void
test_threejs_and_bvh (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int n = 0; n < 10000; n++)
    {
      double a = g_rand_double_range (rand, -G_PI, G_PI),
             b = g_rand_double_range (rand, -G_PI, G_PI),
             c = g_rand_double_range (rand, -G_PI, G_PI);
      /* three.js Euler (a, b, c, "XYZ") and Lander's Listing 1: q = qx qy qz. */
      BQuat three = b_quat_mul (b_quat_mul (axis_quat (X, a), axis_quat (Y, b)), axis_quat (Z, c));
      /* BVH "Zrotation Yrotation Xrotation": R = Rz Ry Rx. */
      BQuat bvh = b_quat_mul (b_quat_mul (axis_quat (Z, c), axis_quat (Y, b)), axis_quat (X, a));

      FAIL_IF (b_quat_angle_between (three, b_euler_to_quat (b_euler (c, b, a), B_EULER_ZYX))
                   > 1e-14,
               "three.js XYZ is not our ZYX");
      FAIL_IF (b_quat_angle_between (three, b_euler_to_quat (b_euler (a, b, c), B_EULER_rXYZ))
                   > 1e-14,
               "three.js XYZ is not our rXYZ");
      FAIL_IF (b_quat_angle_between (bvh, b_euler_to_quat (b_euler (a, b, c), B_EULER_XYZ)) > 1e-14,
               "BVH ZYX channels are not our XYZ");
      /* And not our XYZ with the same angles (unless they commute by chance). */
      FAIL_IF (fabs (a) > 0.1 && fabs (c) > 0.1 && fabs (b) > 0.1 && fabs (fabs (b) - G_PI) > 0.1
                   && b_quat_angle_between (three, b_euler_to_quat (b_euler (a, b, c), B_EULER_XYZ))
                          < 1e-6,
               "three.js XYZ equals our XYZ?");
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

  g_test_add_func ("/core/euler/names", test_names);
  g_test_add_func ("/core/euler/shoemake-encoding", test_shoemake_encoding);
  g_test_add_func ("/core/euler/table-products", test_table_products);
  g_test_add_func ("/core/euler/roundtrip", test_roundtrip);
  g_test_add_func ("/core/euler/lock-convention", test_lock_convention);
  g_test_add_func ("/core/euler/alternate", test_alternate_and_lock_distance);
  g_test_add_func ("/core/euler/hint/exact", test_hint_exact);
  g_test_add_func ("/core/euler/hint/brute-force", test_hint_brute_force);
  g_test_add_func ("/core/euler/hint/near-lock", test_hint_near_lock);
  g_test_add_func ("/core/euler/hint/known", test_hint_known);
  g_test_add_func ("/core/euler/lander", test_lander);
  g_test_add_func ("/core/euler/threejs-bvh", test_threejs_and_bvh);
  return g_test_run ();
}
