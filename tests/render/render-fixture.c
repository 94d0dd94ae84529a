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

gboolean
fixture_vec_near (BVec3 a, BVec3 b, double eps)
{
  return b_vec3_length (b_vec3_sub (a, b)) <= eps;
}

void
fixture_assert_vec (BVec3 a, BVec3 b, double eps)
{
  if (!fixture_vec_near (a, b, eps))
    g_error ("(%g, %g, %g) != (%g, %g, %g)", a.x, a.y, a.z, b.x, b.y, b.z);
}

guint
fixture_count_layer (const BScene *scene, BSceneLayer layer)
{
  guint n = 0;

  for (guint i = 0; i < scene->bones->len; i++)
    n += g_array_index (scene->bones, BSceneBone, i).layer == layer;
  return n;
}

guint
fixture_count_line_layer (const BScene *scene, BSceneLayer layer)
{
  guint n = 0;

  for (guint i = 0; i < scene->lines->len; i++)
    n += g_array_index (scene->lines, BSceneLine, i).layer == layer;
  return n;
}

/* The spine turns about Z by 0, 20, 40, 60, 80 deg at keys 0, 0.5, 1, 1.5, 2 s; ctrl (off the
 * spine's chain) about X by 0, 30, 0 deg at 0, 1, 2 s. */
BClip *
fixture_spine_clip (double duration)
{
  BClip *clip = b_clip_new ("bend", duration, 10, FIX_N_BONES);
  BTrack *track = b_clip_track (clip, FIX_SPINE, B_TRACK_ROTATION);
  BTrack *ctrl = b_clip_track (clip, FIX_CTRL, B_TRACK_ROTATION);

  for (int k = 0; k < 5; k++)
    {
      BKey key = b_key_rotation (b_quat_from_axis_angle (b_vec3 (0, 0, 1), 20 * k * G_PI / 180));

      b_track_set_key (track, 0.5 * k, &key);
    }
  for (int k = 0; k < 3; k++)
    {
      BKey key = b_key_rotation (b_quat_from_axis_angle (b_vec3 (1, 0, 0), (k == 1) * 30 * G_PI / 180));

      b_track_set_key (ctrl, k, &key);
    }
  return clip;
}

void
fixture_build (BScene *scene, const BSkeleton *s, const BClip *clip, double t, int selected,
       const BSceneSettings *settings, BPose *pose)
{
  BSceneInput in = { s, pose, clip, t, selected, settings };

  if (clip != NULL)
    b_sample_clip (s, clip, t, -1, NULL, pose);
  b_scene_build (scene, &in);
}
