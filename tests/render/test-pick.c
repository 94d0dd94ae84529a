/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Picking: a click on a projected joint or bone selects that bone, the nearer one when they
 * overlap, and empty space selects nothing. */
#include <math.h>

#include "render-fixture.h"
#include "scene.h"

#define W 400
#define H 200

static BCamera
camera (BView view)
{
  BCamera cam;

  /* 100 pixels per unit, the fixture's hips at the centre. */
  b_camera_init (&cam, view);
  cam.target = b_vec3 (0, 1, 0);
  cam.ortho_half_height = 1;
  return cam;
}

static void
test_joints_every_view (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);

  for (int v = 0; v < B_VIEW_N_VIEWS; v++)
    {
      BCamera cam = camera (v);

      if (v == B_VIEW_PERSPECTIVE)
        {
          cam.yaw = 1.1;
          cam.pitch = 0.3;
          cam.distance = 3;
        }
      for (guint b = 0; b < FIX_N_BONES; b++)
        {
          double x, y;
          int picked;

          g_assert_true (b_camera_project (&cam, W, H, fixture_joints[b], &x, &y, NULL));
          picked = b_scene_pick (&cam, W, H, s, pose, x + 2, y - 1);
          if (v == B_VIEW_TOP && b != FIX_ARM && b != FIX_HAND)
            /* seen from above the neck is on top of the spine's and hips' joints */
            g_assert_cmpint (picked, ==, FIX_NECK);
          /* ctrl shares the hips' joint; what is under the pointer there is either of them */
          else if (b == FIX_CTRL || b == FIX_HIPS)
            g_assert_true (picked == FIX_HIPS || picked == FIX_CTRL);
          else if (v == B_VIEW_FRONT && b == FIX_HAND)
            /* the arm's joint hides the hand's in the front view (nearer the eye) */
            g_assert_cmpint (picked, ==, FIX_ARM);
          else
            g_assert_cmpint (picked, ==, b);
        }
    }
}

static void
test_side_view (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  BCamera cam = camera (B_VIEW_SIDE);

  /* Side view pixels: x = 200 - 100 z, y = 100 - 100 (y - 1).
   * arm (230, 20), hand (270, 20), neck (200, 10), spine (200, 50), hips (200, 100). */
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 230, 20), ==, FIX_ARM);
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 270, 20), ==, FIX_HAND);
  /* halfway along arm -> hand, 20 px from either joint: the arm's bone */
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 250, 23), ==, FIX_ARM);
  /* halfway up hips -> spine: the hips' bone */
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 203, 75), ==, FIX_HIPS);
  /* the hand's leaf runs 0.2 further along -Z, to x = 290 */
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 286, 21), ==, FIX_HAND);
  /* 9 px right of the neck's joint hits it; 11 px misses it and its vertical leaf */
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 209, 10), ==, FIX_NECK);
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 211, 10), ==, -1);
  /* empty space */
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 20, 180), ==, -1);
  g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, 320, 150), ==, -1);
}

static void
test_behind_eye (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  BCamera cam = camera (B_VIEW_PERSPECTIVE);

  /* The eye inside the figure, looking away from it: nothing in front to pick. */
  cam.yaw = 0;
  cam.pitch = 0;
  cam.distance = 0.5;
  cam.target = b_vec3 (0, 1.5, -3);
  for (int x = 0; x < W; x += 25)
    for (int y = 0; y < H; y += 25)
      g_assert_cmpint (b_scene_pick (&cam, W, H, s, pose, x, y), ==, -1);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/render/pick/joints", test_joints_every_view);
  g_test_add_func ("/render/pick/side", test_side_view);
  g_test_add_func ("/render/pick/behind-eye", test_behind_eye);
  return g_test_run ();
}
