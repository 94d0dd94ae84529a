/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cross-check of the rotation library against graphene, an independent implementation in
 * float: every one of the 24 Euler orders both ways, plus slerp and matrix conversion. */
#include "euler.h"

#include <graphene.h>
#include <math.h>
#include <stdlib.h>

/* Random tests: fixed seed (BROOME_TEST_SEED overrides it), printed with every failure. */
static guint32 seed = 20141105;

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

/* Agreement required with graphene's float arithmetic. */
#define TOLERANCE 1e-5

/* Our names and graphene's. Graphene (1.10, Gohlke's transforms3d table after Shoemake) uses
 * the same names with an S or R prefix for the frame; its deprecated XYZ ... ZYX are aliases
 * of SXYZ ... SZYX. What graphene 1.10.8 really does, found by the tests below and by
 * reading graphene-euler.c (not assumed from the names):
 *
 *   our   graphene                    our   graphene
 *   XYZ   GRAPHENE_EULER_ORDER_SXYZ   rZYX  GRAPHENE_EULER_ORDER_RZYX
 *   XYX   GRAPHENE_EULER_ORDER_SXYX   rXYX  GRAPHENE_EULER_ORDER_RXYX
 *   XZY   GRAPHENE_EULER_ORDER_SXZY   rYZX  GRAPHENE_EULER_ORDER_RYZX
 *   XZX   GRAPHENE_EULER_ORDER_SXZX   rXZX  GRAPHENE_EULER_ORDER_RXZX
 *   YZX   GRAPHENE_EULER_ORDER_SYZX   rXZY  GRAPHENE_EULER_ORDER_RXZY
 *   YZY   GRAPHENE_EULER_ORDER_SYZY   rYZY  GRAPHENE_EULER_ORDER_RYZY
 *   YXZ   GRAPHENE_EULER_ORDER_SYXZ   rZXY  GRAPHENE_EULER_ORDER_RZXY
 *   YXY   GRAPHENE_EULER_ORDER_SYXY   rYXY  GRAPHENE_EULER_ORDER_RYXY
 *   ZXY   GRAPHENE_EULER_ORDER_SZXY   rYXZ  GRAPHENE_EULER_ORDER_RYXZ
 *   ZXZ   GRAPHENE_EULER_ORDER_SZXZ   rZXZ  GRAPHENE_EULER_ORDER_RZXZ
 *   ZYX   GRAPHENE_EULER_ORDER_SZYX   rXYZ  GRAPHENE_EULER_ORDER_RXYZ
 *   ZYZ   GRAPHENE_EULER_ORDER_SZYZ   rZYZ  GRAPHENE_EULER_ORDER_RZYZ
 *
 * - Matrices act on row vectors: graphene's row-major floats f[4 r + c] are our m[c][r].
 *   Quaternions are x, y, z, w like ours, and right-handed.
 * - Composing (graphene_euler_init_from_radians + graphene_euler_to_matrix): the x, y, z
 *   arguments are the angles about the X, Y and Z axes, whatever the order. Proper orders
 *   read both outer angles from the same axis, so only triples with v0 == v2 can be given.
 * - Decomposing (graphene_euler_init_from_quaternion / _from_matrix): graphene_euler_get_x,
 *   _y, _z then return v0, v1, v2 by position (not by axis), in degrees. Right for the 12
 *   Tait-Bryan orders; for proper orders its sy = sqrt (Mij^2 + Mik Mij) (a typo for Mik^2)
 *   is right only when Mik = 0, i.e. when the first applied angle (v0 static, v2 rotating)
 *   is +-90 deg, so proper orders are compared there.
 * - graphene_euler_to_quaternion ignores the axis permutation and is right only for SXYZ and
 *   RZYX, and graphene_quaternion_init_from_matrix loses digits near 180 deg: both are
 *   measured and reported below, never used as references. */
static const struct
{
  BEulerOrder ours;
  graphene_euler_order_t theirs;
  const char *name;
} orders[] = {
  { B_EULER_XYZ, GRAPHENE_EULER_ORDER_SXYZ, "SXYZ" },
  { B_EULER_XYX, GRAPHENE_EULER_ORDER_SXYX, "SXYX" },
  { B_EULER_XZY, GRAPHENE_EULER_ORDER_SXZY, "SXZY" },
  { B_EULER_XZX, GRAPHENE_EULER_ORDER_SXZX, "SXZX" },
  { B_EULER_YZX, GRAPHENE_EULER_ORDER_SYZX, "SYZX" },
  { B_EULER_YZY, GRAPHENE_EULER_ORDER_SYZY, "SYZY" },
  { B_EULER_YXZ, GRAPHENE_EULER_ORDER_SYXZ, "SYXZ" },
  { B_EULER_YXY, GRAPHENE_EULER_ORDER_SYXY, "SYXY" },
  { B_EULER_ZXY, GRAPHENE_EULER_ORDER_SZXY, "SZXY" },
  { B_EULER_ZXZ, GRAPHENE_EULER_ORDER_SZXZ, "SZXZ" },
  { B_EULER_ZYX, GRAPHENE_EULER_ORDER_SZYX, "SZYX" },
  { B_EULER_ZYZ, GRAPHENE_EULER_ORDER_SZYZ, "SZYZ" },
  { B_EULER_rZYX, GRAPHENE_EULER_ORDER_RZYX, "RZYX" },
  { B_EULER_rXYX, GRAPHENE_EULER_ORDER_RXYX, "RXYX" },
  { B_EULER_rYZX, GRAPHENE_EULER_ORDER_RYZX, "RYZX" },
  { B_EULER_rXZX, GRAPHENE_EULER_ORDER_RXZX, "RXZX" },
  { B_EULER_rXZY, GRAPHENE_EULER_ORDER_RXZY, "RXZY" },
  { B_EULER_rYZY, GRAPHENE_EULER_ORDER_RYZY, "RYZY" },
  { B_EULER_rZXY, GRAPHENE_EULER_ORDER_RZXY, "RZXY" },
  { B_EULER_rYXY, GRAPHENE_EULER_ORDER_RYXY, "RYXY" },
  { B_EULER_rYXZ, GRAPHENE_EULER_ORDER_RYXZ, "RYXZ" },
  { B_EULER_rZXZ, GRAPHENE_EULER_ORDER_RZXZ, "RZXZ" },
  { B_EULER_rXYZ, GRAPHENE_EULER_ORDER_RXYZ, "RXYZ" },
  { B_EULER_rZYZ, GRAPHENE_EULER_ORDER_RZYZ, "RZYZ" },
};

static BQuat
random_quat (GRand *rand)
{
  double u1 = g_rand_double (rand), u2 = g_rand_double (rand), u3 = g_rand_double (rand);
  double r1 = sqrt (1.0 - u1), r2 = sqrt (u1);

  return b_quat (r1 * sin (2 * G_PI * u2), r1 * cos (2 * G_PI * u2), r2 * sin (2 * G_PI * u3),
                 r2 * cos (2 * G_PI * u3));
}

static BQuat
from_graphene_quat (const graphene_quaternion_t *g)
{
  graphene_vec4_t v;

  graphene_quaternion_to_vec4 (g, &v);
  return b_quat (graphene_vec4_get_x (&v), graphene_vec4_get_y (&v), graphene_vec4_get_z (&v),
                 graphene_vec4_get_w (&v));
}

static void
to_graphene_quat (BQuat q, graphene_quaternion_t *g)
{
  graphene_quaternion_init (g, (float) q.x, (float) q.y, (float) q.z, (float) q.w);
}

static BMat3
from_graphene_matrix (const graphene_matrix_t *m)
{
  float f[16];
  BMat3 r;

  graphene_matrix_to_float (m, f);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      r.m[i][j] = f[4 * j + i];
  return r;
}

static void
to_graphene_matrix (BMat3 m, graphene_matrix_t *g)
{
  float f[16] = { 0 };

  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      f[4 * j + i] = (float) m.m[i][j];
  f[15] = 1;
  graphene_matrix_init_from_float (g, f);
}

/* Graphene's composition of our triple: each angle goes to the argument of its axis. */
static BQuat
graphene_compose (BEuler e, int n)
{
  float by_axis[3] = { 0, 0, 0 };
  graphene_euler_t ge;
  graphene_matrix_t m;

  for (int k = 2; k >= 0; k--) /* proper orders: v0 wins, as graphene reads it twice */
    by_axis[b_euler_order_axis (orders[n].ours, k)] = (float) e.v[k];
  graphene_euler_init_from_radians (&ge, by_axis[0], by_axis[1], by_axis[2], orders[n].theirs);
  graphene_euler_to_matrix (&ge, &m);
  return b_quat_from_mat3 (from_graphene_matrix (&m));
}

/* Graphene's decomposition of q, as our triple (positional, degrees in float). */
static BEuler
graphene_decompose (BQuat q, int n, gboolean through_matrix)
{
  graphene_euler_t ge;

  if (through_matrix)
    {
      graphene_matrix_t m;

      to_graphene_matrix (b_quat_to_mat3 (q), &m);
      graphene_euler_init_from_matrix (&ge, &m, orders[n].theirs);
    }
  else
    {
      graphene_quaternion_t g;

      to_graphene_quat (q, &g);
      graphene_euler_init_from_quaternion (&ge, &g, orders[n].theirs);
    }
  return b_euler (graphene_euler_get_x (&ge) * (G_PI / 180),
                  graphene_euler_get_y (&ge) * (G_PI / 180),
                  graphene_euler_get_z (&ge) * (G_PI / 180));
}

/* A random triple that graphene can take or give for order n (see the table comment). */
static BEuler
random_triple (GRand *rand, int n, gboolean decomposing)
{
  BEulerOrder o = orders[n].ours;
  BEuler e = b_euler (g_rand_double_range (rand, -G_PI, G_PI),
                      g_rand_double_range (rand, -G_PI_2, G_PI_2),
                      g_rand_double_range (rand, -G_PI, G_PI));

  if (!b_euler_order_is_proper (o))
    return e;
  e.v[1] = g_rand_double_range (rand, 0.01, G_PI - 0.01);
  if (decomposing)
    e.v[b_euler_order_is_rotating (o) ? 2 : 0] = g_rand_boolean (rand) ? G_PI_2 : -G_PI_2;
  else
    e.v[2] = e.v[0];
  return e;
}

static void
test_compose (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  g_assert_cmpint (G_N_ELEMENTS (orders), ==, B_EULER_N_ORDERS);
  for (guint n = 0; n < G_N_ELEMENTS (orders); n++)
    {
      double worst = 0;

      for (int i = 0; i < 20000; i++)
        {
          BEuler e = random_triple (rand, n, FALSE);
          double err
              = b_quat_angle_between (b_euler_to_quat (e, orders[n].ours), graphene_compose (e, n));

          worst = MAX (worst, err);
          FAIL_IF (err > TOLERANCE, "%s: (%.9g, %.9g, %.9g) composes %g rad from graphene's",
                   b_euler_order_name (orders[n].ours), e.v[0], e.v[1], e.v[2], err);
          /* Also through our matrix. */
          err = b_quat_angle_between (b_quat_from_mat3 (b_euler_to_mat3 (e, orders[n].ours)),
                                      graphene_compose (e, n));
          FAIL_IF (err > TOLERANCE, "%s: matrix composes %g rad from graphene's",
                   b_euler_order_name (orders[n].ours), err);
        }
      g_test_message ("%-4s = %s compose: worst %.2g rad", b_euler_order_name (orders[n].ours),
                      orders[n].name, worst);
    }
  g_rand_free (rand);
}

static void
test_decompose (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (guint n = 0; n < G_N_ELEMENTS (orders); n++)
    {
      BEulerOrder o = orders[n].ours;
      double worst = 0;
      int near_lock = 0;

      for (int i = 0; i < 20000; i++)
        {
          /* Uniform rotations for Tait-Bryan orders, graphene's valid family for proper. */
          BQuat q = b_euler_order_is_proper (o) || i % 2
                        ? b_euler_to_quat (random_triple (rand, n, TRUE), o)
                        : random_quat (rand);
          BEuler theirs, ours;
          double err;

          /* Graphene's float atan2s lose digits near lock, about 1e-7 rad / lock distance
           * (3e-5 rad at 1.5e-4 rad from it): keep 0.05 rad away. Our own accuracy there is
           * tested in test-euler. */
          if (b_euler_lock_distance (b_euler_from_quat (q, o), o) < 0.05)
            {
              near_lock++;
              continue;
            }
          theirs = graphene_decompose (q, n, i % 3 == 0);
          err = b_quat_angle_between (b_euler_to_quat (theirs, o), q);

          worst = MAX (worst, err);
          /* Their triple, composed by us, is q... */
          FAIL_IF (err > TOLERANCE, "%s: graphene's triple (%.9g, %.9g, %.9g) is %g rad off",
                   b_euler_order_name (o), theirs.v[0], theirs.v[1], theirs.v[2], err);
          /* ...and our triple, composed by graphene, too (proper orders: only the v0 == v2
           * family can be composed there). */
          if (b_euler_order_is_proper (o))
            {
              BEuler e = random_triple (rand, n, FALSE);

              q = b_euler_to_quat (e, o);
            }
          ours = b_euler_from_quat (q, o);
          err = b_quat_angle_between (graphene_compose (ours, n), q);
          FAIL_IF (err > TOLERANCE,
                   "%s: our triple (%.17g, %.17g, %.17g) is %g rad off in graphene",
                   b_euler_order_name (o), ours.v[0], ours.v[1], ours.v[2], err);
          /* The triples themselves agree up to the branch. */
          if (!b_euler_order_is_proper (o) && b_euler_lock_distance (ours, o) > 1e-2)
            {
              BEuler hinted = b_euler_from_quat_hint (b_euler_to_quat (theirs, o), o, ours);

              FAIL_IF (fabs (hinted.v[0] - ours.v[0]) + fabs (hinted.v[1] - ours.v[1])
                               + fabs (hinted.v[2] - ours.v[2])
                           > 100 * TOLERANCE,
                       "%s: triples differ beyond the branch", b_euler_order_name (o));
            }
        }
      g_test_message ("%-4s decompose: worst %.2g rad (%d of 20000 skipped near lock)",
                      b_euler_order_name (o), worst, near_lock);
    }
  g_rand_free (rand);
}

/* What graphene gets wrong, measured so that a fixed graphene shows up in the log. */
static void
test_report_defects (void)
{
  GRand *rand = g_rand_new_with_seed (seed);
  GString *wrong = g_string_new (NULL);
  double worst180 = 0;

  for (guint n = 0; n < G_N_ELEMENTS (orders); n++)
    {
      double worst = 0;

      for (int i = 0; i < 1000; i++)
        {
          BEuler e = random_triple (rand, n, FALSE);
          float by_axis[3];
          graphene_euler_t ge;
          graphene_quaternion_t g;

          for (int k = 2; k >= 0; k--)
            by_axis[b_euler_order_axis (orders[n].ours, k)] = (float) e.v[k];
          graphene_euler_init_from_radians (&ge, by_axis[0], by_axis[1], by_axis[2],
                                            orders[n].theirs);
          graphene_euler_to_quaternion (&ge, &g);
          worst = MAX (worst, b_quat_angle_between (from_graphene_quat (&g),
                                                    b_euler_to_quat (e, orders[n].ours)));
        }
      if (worst > TOLERANCE)
        g_string_append_printf (wrong, " %s", b_euler_order_name (orders[n].ours));
    }
  g_test_message ("graphene_euler_to_quaternion disagrees with its own to_matrix in:%s",
                  wrong->str);
  for (int i = 0; i < 1000; i++)
    {
      BQuat q = b_quat_from_axis_angle (b_vec3 (g_rand_double_range (rand, -1, 1),
                                                g_rand_double_range (rand, -1, 1),
                                                g_rand_double_range (rand, -1, 1)),
                                        G_PI - 1e-3 * g_rand_double (rand));
      graphene_matrix_t m;
      graphene_quaternion_t g;

      to_graphene_matrix (b_quat_to_mat3 (q), &m);
      graphene_quaternion_init_from_matrix (&g, &m);
      worst180 = MAX (worst180, b_quat_angle_between (from_graphene_quat (&g), q));
      /* Ours, from the same float-rounded matrix, stays at float accuracy. */
      FAIL_IF (b_quat_angle_between (b_quat_from_mat3 (from_graphene_matrix (&m)), q) > TOLERANCE,
               "our matrix conversion near 180 deg");
    }
  g_test_message ("graphene_quaternion_init_from_matrix within 1e-3 rad of 180 deg: worst %.2g rad",
                  worst180);
  g_string_free (wrong, TRUE);
  g_rand_free (rand);
}

static void
test_slerp (void)
{
  GRand *rand = g_rand_new_with_seed (seed);
  double worst = 0;

  for (int i = 0; i < 100000; i++)
    {
      BQuat a = random_quat (rand), b = random_quat (rand);
      double t = g_rand_double (rand);
      graphene_quaternion_t ga, gb, gr;
      double err;

      to_graphene_quat (a, &ga);
      to_graphene_quat (b, &gb);
      graphene_quaternion_slerp (&ga, &gb, (float) t, &gr);
      err = b_quat_angle_between (from_graphene_quat (&gr), b_quat_slerp (a, b, t));
      worst = MAX (worst, err);
      FAIL_IF (err > TOLERANCE, "slerp %d (dot %g, t %g): %g rad from graphene's", i,
               b_quat_dot (a, b), t, err);
    }
  g_test_message ("slerp: worst %.2g rad from graphene's", worst);
  g_rand_free (rand);
}

int
main (int argc, char **argv)
{
  const char *s = g_getenv ("BROOME_TEST_SEED");

  if (s)
    seed = (guint32) strtoul (s, NULL, 10);
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/core/graphene/euler/compose", test_compose);
  g_test_add_func ("/core/graphene/euler/decompose", test_decompose);
  g_test_add_func ("/core/graphene/slerp", test_slerp);
  g_test_add_func ("/core/graphene/defects", test_report_defects);
  return g_test_run ();
}
