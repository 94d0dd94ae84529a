/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A small skeleton and pose the render tests share, with joint positions worked out by hand. */
#pragma once

#include "sample.h"
#include "scene.h"

G_BEGIN_DECLS

enum
{
  FIX_HIPS,
  FIX_SPINE,
  FIX_NECK,
  FIX_ARM,
  FIX_HAND,
  FIX_CTRL, /* sits on the hips' joint: makes no bone of its own from the hips */
  FIX_N_BONES,
};

/* hips at (0, 1, 0); spine (0, 0.5, 0) above it; neck (0, 0.4, 0) and arm (0.3, 0.3, 0) on
 * the spine; hand (0.4, 0, 0) on the arm; ctrl (0, 0, 0) on the hips. All order XYZ. */
BSkeleton *fixture_skeleton (void);
/* The rest pose with the hips turned 90 deg about +Y: joints hips (0, 1, 0), spine
 * (0, 1.5, 0), neck (0, 1.9, 0), arm (0, 1.8, -0.3), hand (0, 1.8, -0.7). */
BPose *fixture_pose (const BSkeleton *skeleton);
/* The joint positions fixture_pose() gives, written out. */
extern const BVec3 fixture_joints[FIX_N_BONES];

/* What several scene tests check and build with. */
gboolean fixture_vec_near (BVec3 a, BVec3 b, double eps);
/* Fails the test, printing both, when a and b are farther apart than eps. */
void fixture_assert_vec (BVec3 a, BVec3 b, double eps);
/* Bones (lines) of the scene in that layer. */
guint fixture_count_layer (const BScene *scene, BSceneLayer layer);
guint fixture_count_line_layer (const BScene *scene, BSceneLayer layer);
/* The spine turns about Z by 0, 20, 40, 60, 80 deg at keys 0, 0.5, 1, 1.5, 2 s; ctrl (off the
 * spine's chain) about X by 0, 30, 0 deg at 0, 1, 2 s; key rate 10. */
BClip *fixture_spine_clip (double duration);
/* The pose sampled at t (when there is a clip) and the scene built from it. */
void fixture_build (BScene *scene, const BSkeleton *s, const BClip *clip, double t, int selected,
                    const BSceneSettings *settings, BPose *pose);

G_END_DECLS
