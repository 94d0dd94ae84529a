/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The arcball (src/render/arcball.h): pointer to ball, the drag quaternion turning by twice the
 * arc (half of it carries the press point onto the pointer), the view-to-world frame change in
 * every view, 5 deg snapping and the bone-local form of a world rotation. */
#include <math.h>
#include <stdlib.h>

#include "arcball.h"

#define DEG (G_PI / 180.0)

static guint32 seed = 1992;

static void
assert_vec (BVec3 a, BVec3 b, double tol)
{
  g_assert_cmpfloat_with_epsilon (a.x, b.x, tol);
  g_assert_cmpfloat_with_epsilon (a.y, b.y, tol);
  g_assert_cmpfloat_with_epsilon (a.z, b.z, tol);
}

static void
assert_same_rotation (BQuat a, BQuat b, double tol)
{
  if (b_quat_angle_between (a, b) > tol)
    g_test_fail_printf ("seed %u: (%g %g %g %g) and (%g %g %g %g) differ by %g rad", seed, a.x, a.y,
                        a.z, a.w, b.x, b.y, b.z, b.w, b_quat_angle_between (a, b));
}

static BQuat
random_quat (GRand *rand)
{
  BVec3 axis = b_vec3 (g_rand_double_range (rand, -1, 1), g_rand_double_range (rand, -1, 1),
                       g_rand_double_range (rand, -1, 1));
  return b_quat_from_axis_angle (axis, g_rand_double_range (rand, -G_PI, G_PI));
}

/* Window pixels have y down, the ball y up; the centre is the front pole. */
static void
test_map (void)
{
  assert_vec (b_arcball_map (100, 50, 40, 100, 50), b_vec3 (0, 0, 1), 1e-15);
  assert_vec (b_arcball_map (100, 50, 40, 140, 50), b_vec3 (1, 0, 0), 1e-15);
  assert_vec (b_arcball_map (100, 50, 40, 100, 10), b_vec3 (0, 1, 0), 1e-15);
  assert_vec (b_arcball_map (100, 50, 40, 100, 90), b_vec3 (0, -1, 0), 1e-15);
  /* Outside: the rim point in the pointer's direction. */
  assert_vec (b_arcball_map (100, 50, 40, 100 + 300, 50 - 400), b_vec3 (0.6, 0.8, 0), 1e-15);
  BVec3 v = b_arcball_map (100, 50, 40, 117, 62);
  g_assert_cmpfloat_with_epsilon (b_vec3_length (v), 1, 1e-15);
  g_assert_cmpfloat (v.z, >, 0);
}

/* From the centre to a point at arc theta: a turn of 2 theta about the view's up axis; half of
 * the drag rotation carries the press point to the pointer, and dragging back is the identity. */
static void
test_drag (void)
{
  BArcball ball;
  double theta = 25 * DEG;

  b_arcball_begin (&ball, 100, 50, 40, 100, 50);
  BQuat q = b_arcball_drag (&ball, 100 + 40 * sin (theta), 50);
  BVec3 axis;
  double angle;
  b_quat_to_axis_angle (q, &axis, &angle);
  assert_vec (axis, b_vec3 (0, 1, 0), 1e-12);
  g_assert_cmpfloat_with_epsilon (angle, 2 * theta, 1e-12);

  GRand *rand = g_rand_new_with_seed (seed);
  for (int i = 0; i < 200; i++)
    {
      double px = g_rand_double_range (rand, 0, 200), py = g_rand_double_range (rand, 0, 100);
      double x = g_rand_double_range (rand, 0, 200), y = g_rand_double_range (rand, 0, 100);
      b_arcball_begin (&ball, 100, 50, 45, px, py);
      BQuat d = b_arcball_drag (&ball, x, y);
      g_assert_cmpfloat_with_epsilon (b_quat_length (d), 1, 1e-15);
      /* The path as given: past a quarter of the ball the drag turns more than 180 deg. */
      BQuat half = b_quat_slerp_long (b_quat_identity (), d, 0.5);
      assert_vec (b_quat_rotate (half, ball.from), b_arcball_map (100, 50, 45, x, y), 1e-12);
      assert_same_rotation (b_arcball_drag (&ball, px, py), b_quat_identity (), 1e-7);
    }
  g_rand_free (rand);
}

static BVec3
view_to_world_vec (const BCamera *cam, BVec3 v)
{
  BVec3 f, r, u;
  b_camera_basis (cam, &f, &r, &u);
  return b_vec3_add (b_vec3_add (b_vec3_scale (r, v.x), b_vec3_scale (u, v.y)),
                     b_vec3_scale (f, -v.z));
}

/* Rotating in view space then mapping to the world equals mapping first and rotating by the
 * world quaternion, in all four views (the perspective one turned and tilted). */
static void
test_view_to_world (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int view = 0; view < B_VIEW_N_VIEWS; view++)
    {
      BCamera cam;
      b_camera_init (&cam, view);
      cam.yaw = 0.7;
      cam.pitch = -0.4;
      for (int i = 0; i < 50; i++)
        {
          BQuat qv = random_quat (rand);
          BQuat qw = b_arcball_view_to_world (qv, &cam);
          BVec3 v = b_vec3 (g_rand_double_range (rand, -1, 1), g_rand_double_range (rand, -1, 1),
                            g_rand_double_range (rand, -1, 1));
          assert_vec (b_quat_rotate (qw, view_to_world_vec (&cam, v)),
                      view_to_world_vec (&cam, b_quat_rotate (qv, v)), 1e-12);
        }
    }

  /* The front view: a drag to the right turns the figure about world +Y. */
  BCamera front;
  BArcball ball;
  b_camera_init (&front, B_VIEW_FRONT);
  b_arcball_begin (&ball, 0, 0, 10, 0, 0);
  BQuat w = b_arcball_view_to_world (b_arcball_drag (&ball, 5, 0), &front);
  BVec3 axis;
  double angle;
  b_quat_to_axis_angle (w, &axis, &angle);
  assert_vec (axis, b_vec3 (0, 1, 0), 1e-12);
  /* The top view looks down -Y with screen up along -Z: a drag up tips the point nearest
   * the viewer (world +Y) toward screen up. */
  BCamera top;
  b_camera_init (&top, B_VIEW_TOP);
  w = b_arcball_view_to_world (b_arcball_drag (&ball, 0, -5), &top);
  BVec3 nose = b_quat_rotate (w, b_vec3 (0, 1, 0));
  g_assert_cmpfloat (nose.z, <, -0.1);
  g_rand_free (rand);
}

static void
test_snap (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int i = 0; i < 500; i++)
    {
      BQuat q = random_quat (rand);
      if (g_rand_boolean (rand))
        q = b_quat_negate (q);
      BQuat s = b_arcball_snap (q, 5 * DEG);
      BVec3 qa, sa;
      double qangle, sangle;
      b_quat_to_axis_angle (q, &qa, &qangle);
      b_quat_to_axis_angle (s, &sa, &sangle);
      double steps = sangle / (5 * DEG);
      g_assert_cmpfloat_with_epsilon (steps, round (steps), 1e-9);
      g_assert_cmpfloat (fabs (sangle - qangle), <=, 2.5 * DEG + 1e-12);
      if (sangle > 0)
        assert_vec (sa, qa, 1e-12);
    }
  BQuat tiny = b_quat_from_axis_angle (b_vec3 (0, 0, 1), 2 * DEG);
  g_assert_cmpfloat (b_arcball_snap (tiny, 5 * DEG).w, ==, 1);
  g_rand_free (rand);
}

/* The bone's world rotation parent * local turns by exactly the drag. */
static void
test_rotate_local (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int i = 0; i < 200; i++)
    {
      BQuat parent = random_quat (rand), local = random_quat (rand), delta = random_quat (rand);
      BQuat next = b_arcball_rotate_local (local, parent, delta);
      assert_same_rotation (b_quat_mul (parent, next),
                            b_quat_mul (delta, b_quat_mul (parent, local)), 1e-7);
      g_assert_cmpfloat_with_epsilon (b_quat_length (next), 1, 1e-15);
    }
  g_rand_free (rand);
}

int
main (int argc, char **argv)
{
  const char *s = g_getenv ("BROOME_TEST_SEED");

  if (s)
    seed = (guint32)strtoul (s, NULL, 10);
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/render/arcball/map", test_map);
  g_test_add_func ("/render/arcball/drag", test_drag);
  g_test_add_func ("/render/arcball/view-to-world", test_view_to_world);
  g_test_add_func ("/render/arcball/snap", test_snap);
  g_test_add_func ("/render/arcball/rotate-local", test_rotate_local);
  return g_test_run ();
}
