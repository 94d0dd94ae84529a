/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A small skeleton and pose the render tests share, with joint positions worked out by hand. */
#pragma once

#include "sample.h"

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

G_END_DECLS
