/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Viewport cameras: hand-computed projections of a known pose in every view, the inverse
 * mapping, and that mouse navigation moves the view the way the pointer does. */
#include <math.h>

#include "camera.h"
#include "render-fixture.h"

#define W 200
#define H 100

static void
assert_pixel (const BCamera *cam, BVec3 p, double ex, double ey)
{
  double x = NAN, y = NAN, depth = NAN;

  g_assert_true (b_camera_project (cam, W, H, p, &x, &y, &depth));
  g_assert_cmpfloat_with_epsilon (x, ex, 1e-9);
  g_assert_cmpfloat_with_epsilon (y, ey, 1e-9);
  g_assert_cmpfloat (depth, >, 0);
  g_assert_cmpfloat (depth, <, 1);
}

/* An ortho camera at the fixture's hips: 1 unit above and below the target on a 200 x 100
 * viewport, so 50 pixels per unit and x spans -2..2. */
static BCamera
ortho_camera (BView view)
{
  BCamera cam;

  b_camera_init (&cam, view);
  cam.target = b_vec3 (0, 1, 0);
  cam.ortho_half_height = 1;
  return cam;
}

static void
test_project_front (void)
{
  BCamera cam = ortho_camera (B_VIEW_FRONT);
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);

  /* Front: screen x = 100 + 50 x, screen y = 50 - 50 (y - 1); z does not matter. */
  assert_pixel (&cam, b_pose_world_position (pose, FIX_HIPS), 100, 50);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_SPINE), 100, 25);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_NECK), 100, 5);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_ARM), 100, 10);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_HAND), 100, 10);
  assert_pixel (&cam, b_vec3 (1, 0.5, 3), 150, 75);
}

static void
test_project_side (void)
{
  BCamera cam = ortho_camera (B_VIEW_SIDE);
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  double d_arm, d_hand;

  /* Side, from +X: screen right is -Z, so screen x = 100 - 50 z. */
  assert_pixel (&cam, b_pose_world_position (pose, FIX_HIPS), 100, 50);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_ARM), 115, 10);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_HAND), 135, 10);
  assert_pixel (&cam, b_vec3 (5, 0.5, 1), 50, 75);
  /* Nearer the eye (larger x) is smaller depth. */
  g_assert_true (b_camera_project (&cam, W, H, b_vec3 (1, 1, 0), NULL, NULL, &d_arm));
  g_assert_true (b_camera_project (&cam, W, H, b_vec3 (-1, 1, 0), NULL, NULL, &d_hand));
  g_assert_cmpfloat (d_arm, <, d_hand);
}

static void
test_project_top (void)
{
  BCamera cam = ortho_camera (B_VIEW_TOP);
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);

  /* Top, looking down: screen x = 100 + 50 x, screen up is -Z: screen y = 50 + 50 z
   * (the target's z is 0; its height does not matter). */
  assert_pixel (&cam, b_pose_world_position (pose, FIX_HIPS), 100, 50);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_NECK), 100, 50);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_ARM), 100, 35);
  assert_pixel (&cam, b_pose_world_position (pose, FIX_HAND), 100, 15);
  assert_pixel (&cam, b_vec3 (-1, 7, 0.5), 50, 75);
}

static void
test_project_perspective (void)
{
  BCamera cam;
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  double x, y, d_near, d_far;

  /* Eye on +X, 4 units from the target (0, 1, 0), 90 deg vertical field of view: a point at
   * eye depth z_e lands at x = 100 (1 + (x_e / z_e) / 2), y = 50 (1 - y_e / z_e). */
  b_camera_init (&cam, B_VIEW_PERSPECTIVE);
  cam.target = b_vec3 (0, 1, 0);
  cam.yaw = G_PI / 2;
  cam.pitch = 0;
  cam.distance = 4;
  cam.fov_y = G_PI / 2;
  assert_pixel (&cam, b_pose_world_position (pose, FIX_HIPS), 100, 50);
  /* hand: x_e = 0.7 (screen right is -Z), y_e = 0.8, z_e = 4 */
  assert_pixel (&cam, b_pose_world_position (pose, FIX_HAND), 100 * (1 + 0.7 / 4 / 2),
                50 * (1 - 0.8 / 4));
  /* neck: y_e = 0.9 */
  assert_pixel (&cam, b_pose_world_position (pose, FIX_NECK), 100, 50 * (1 - 0.9 / 4));
  /* a point 2 units nearer: z_e = 2 */
  assert_pixel (&cam, b_vec3 (2, 2, -1), 100 * (1 + 1.0 / 2 / 2), 50 * (1 - 1.0 / 2));
  g_assert_true (b_camera_project (&cam, W, H, b_vec3 (2, 1, 0), &x, &y, &d_near));
  g_assert_true (b_camera_project (&cam, W, H, b_vec3 (-2, 1, 0), &x, &y, &d_far));
  g_assert_cmpfloat (d_near, <, d_far);
  /* behind the eye: no pixel */
  g_assert_false (b_camera_project (&cam, W, H, b_vec3 (6, 1, 0), &x, &y, NULL));
}

static void
test_basis (void)
{
  static const BVec3 forward[3] = { { 0, 0, -1 }, { -1, 0, 0 }, { 0, -1, 0 } };

  for (int v = 0; v < B_VIEW_N_VIEWS; v++)
    {
      BCamera cam;
      BVec3 f, r, u;

      b_camera_init (&cam, v);
      b_camera_basis (&cam, &f, &r, &u);
      /* right-handed and orthonormal: right x up = -forward */
      g_assert_cmpfloat_with_epsilon (b_vec3_dot (f, r), 0, 1e-12);
      g_assert_cmpfloat_with_epsilon (b_vec3_dot (f, u), 0, 1e-12);
      g_assert_cmpfloat_with_epsilon (b_vec3_dot (b_vec3_cross (r, u), f), -1, 1e-12);
      if (v < 3)
        g_assert_cmpfloat_with_epsilon (b_vec3_dot (f, forward[v]), 1, 1e-12);
      g_assert_true (b_camera_is_ortho (&cam) == (v != B_VIEW_PERSPECTIVE));
      g_assert_nonnull (b_view_label (v));
    }
}

static void
test_unproject (void)
{
  for (int v = 0; v < B_VIEW_N_VIEWS; v++)
    {
      BCamera cam;

      b_camera_init (&cam, v);
      cam.yaw = 0.7;
      cam.pitch = -0.3;
      for (int i = 0; i < 5; i++)
        {
          BVec3 p = b_vec3 (0.3 * i - 0.5, 1.2 - 0.2 * i, 0.1 * i * i - 0.4), back, origin, dir;
          double x, y, depth;

          g_assert_true (b_camera_project (&cam, W, H, p, &x, &y, &depth));
          back = b_camera_unproject (&cam, W, H, x, y, depth);
          g_assert_cmpfloat (b_vec3_length (b_vec3_sub (back, p)), <, 1e-6);
          /* p lies on the picking ray through its pixel */
          b_camera_ray (&cam, W, H, x, y, &origin, &dir);
          g_assert_cmpfloat_with_epsilon (b_vec3_length (dir), 1, 1e-12);
          g_assert_cmpfloat (b_vec3_length (b_vec3_cross (b_vec3_sub (p, origin), dir)), <, 1e-6);
        }
    }
}

static void
test_pan_follows_pointer (void)
{
  for (int v = 0; v < B_VIEW_N_VIEWS; v++)
    {
      BCamera cam;
      double x, y;

      b_camera_init (&cam, v);
      /* The target stays under the pointer that grabbed it. */
      g_assert_true (b_camera_project (&cam, W, H, cam.target, &x, &y, NULL));
      {
        BVec3 grabbed = cam.target;

        b_camera_pan (&cam, W, H, 30, -12);
        g_assert_true (b_camera_project (&cam, W, H, grabbed, &x, &y, NULL));
        g_assert_cmpfloat_with_epsilon (x, W / 2.0 + 30, 1e-9);
        g_assert_cmpfloat_with_epsilon (y, H / 2.0 - 12, 1e-9);
      }
    }
}

static void
test_zoom_orbit (void)
{
  BCamera cam, before;

  b_camera_init (&cam, B_VIEW_FRONT);
  before = cam;
  b_camera_zoom (&cam, -B_CAMERA_WHEEL_PIXELS);
  g_assert_cmpfloat_with_epsilon (cam.ortho_half_height,
                                  before.ortho_half_height * pow (1.01, -20), 1e-12);
  g_assert_cmpfloat (cam.distance, <, before.distance);
  /* orbit does nothing in an ortho view */
  before = cam;
  b_camera_orbit (&cam, 40, 10);
  g_assert_cmpmem (&cam, sizeof cam, &before, sizeof before);

  b_camera_init (&cam, B_VIEW_PERSPECTIVE);
  cam.yaw = 0;
  cam.pitch = 0;
  b_camera_orbit (&cam, -180, 60);
  g_assert_cmpfloat_with_epsilon (cam.yaw, G_PI / 2, 1e-12);
  g_assert_cmpfloat_with_epsilon (cam.pitch, G_PI / 6, 1e-12);
  /* the pitch stops short of straight down, where the basis would break */
  b_camera_orbit (&cam, 0, 10000);
  g_assert_cmpfloat (cam.pitch, <, G_PI / 2);
  g_assert_cmpfloat (cam.pitch, >, G_PI / 2 - 0.1);
}

static void
test_frame_box (void)
{
  BVec3 min = b_vec3 (-0.3, 0.0, -0.2), max = b_vec3 (0.5, 1.8, 0.4);

  for (int v = 0; v < B_VIEW_N_VIEWS; v++)
    {
      BCamera cam;
      double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;

      b_camera_init (&cam, v);
      cam.target = b_vec3 (10, -4, 3);
      cam.ortho_half_height = 50;
      b_camera_set_view (&cam, v);
      b_camera_frame_box (&cam, W, H, min, max);
      for (int i = 0; i < 8; i++)
        {
          BVec3 c = b_vec3 (i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z);
          double x, y;

          g_assert_true (b_camera_project (&cam, W, H, c, &x, &y, NULL));
          lo_x = MIN (lo_x, x);
          hi_x = MAX (hi_x, x);
          lo_y = MIN (lo_y, y);
          hi_y = MAX (hi_y, y);
        }
      /* inside the viewport, and filling a good part of it in one direction */
      g_assert_cmpfloat (lo_x, >=, 0);
      g_assert_cmpfloat (hi_x, <=, W);
      g_assert_cmpfloat (lo_y, >=, 0);
      g_assert_cmpfloat (hi_y, <=, H);
      g_assert_cmpfloat (MAX ((hi_x - lo_x) / W, (hi_y - lo_y) / H), >, 0.5);
    }
}

static void
test_set_view_keeps_size (void)
{
  BCamera cam;
  double before;

  b_camera_init (&cam, B_VIEW_PERSPECTIVE);
  b_camera_zoom (&cam, 35);
  before = b_camera_pixel_size (&cam, H);
  b_camera_set_view (&cam, B_VIEW_TOP);
  g_assert_cmpint (cam.view, ==, B_VIEW_TOP);
  g_assert_cmpfloat_with_epsilon (b_camera_pixel_size (&cam, H), before, 1e-12);
}

static void
test_to_gl (void)
{
  BMat4 m;
  float f[16];

  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++)
      m.m[r][c] = r * 10 + c;
  b_render_mat4_to_gl (m, f);
  /* column-major: element (row 1, column 3) is at 3 * 4 + 1 */
  g_assert_cmpfloat (f[13], ==, 13);
  g_assert_cmpfloat (f[3], ==, 30);
  g_assert_cmpfloat (f[0], ==, 0);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/render/camera/project/front", test_project_front);
  g_test_add_func ("/render/camera/project/side", test_project_side);
  g_test_add_func ("/render/camera/project/top", test_project_top);
  g_test_add_func ("/render/camera/project/perspective", test_project_perspective);
  g_test_add_func ("/render/camera/basis", test_basis);
  g_test_add_func ("/render/camera/unproject", test_unproject);
  g_test_add_func ("/render/camera/pan", test_pan_follows_pointer);
  g_test_add_func ("/render/camera/zoom-orbit", test_zoom_orbit);
  g_test_add_func ("/render/camera/frame-box", test_frame_box);
  g_test_add_func ("/render/camera/set-view", test_set_view_keeps_size);
  g_test_add_func ("/render/camera/to-gl", test_to_gl);
  return g_test_run ();
}
