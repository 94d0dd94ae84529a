/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A small skeleton and pose the render tests share, with joint positions worked out by hand. */
#include "render-fixture.h"

#include <math.h>

const BVec3 fixture_joints[FIX_N_BONES] = {
  [FIX_HIPS] = { 0, 1, 0 },   [FIX_SPINE] = { 0, 1.5, 0 }, [FIX_NECK] = { 0, 1.9, 0 },
  [FIX_ARM] = { 0, 1.8, -0.3 }, [FIX_HAND] = { 0, 1.8, -0.7 }, [FIX_CTRL] = { 0, 1, 0 },
};

BSkeleton *
fixture_skeleton (void)
{
  BSkeleton *s = b_skeleton_new ();
  BQuat id = b_quat_identity ();

  b_skeleton_add_bone (s, "hips", -1, b_vec3 (0, 1, 0), id, B_EULER_XYZ);
  b_skeleton_add_bone (s, "spine", FIX_HIPS, b_vec3 (0, 0.5, 0), id, B_EULER_XYZ);
  b_skeleton_add_bone (s, "neck", FIX_SPINE, b_vec3 (0, 0.4, 0), id, B_EULER_XYZ);
  b_skeleton_add_bone (s, "arm", FIX_SPINE, b_vec3 (0.3, 0.3, 0), id, B_EULER_XYZ);
  b_skeleton_add_bone (s, "hand", FIX_ARM, b_vec3 (0.4, 0, 0), id, B_EULER_XYZ);
  b_skeleton_add_bone (s, "ctrl", FIX_HIPS, b_vec3 (0, 0, 0), id, B_EULER_XYZ);
  b_skeleton_update_order (s);
  return s;
}

BPose *
fixture_pose (const BSkeleton *skeleton)
{
  BPose *pose = b_pose_new (b_skeleton_n_bones (skeleton));

  b_pose_set_rest (pose, skeleton);
  pose->local[FIX_HIPS].rotation = b_quat (0, sin (G_PI / 4), 0, cos (G_PI / 4));
  b_pose_compute_world (pose, skeleton);
  return pose;
}
