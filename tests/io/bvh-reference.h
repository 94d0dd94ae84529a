/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A second, deliberately plain BVH evaluator for the tests: it shares no code with src/io or
 * the rotation library (whitespace tokens, strtod, recursive descent, 3x3 matrices built
 * from the channels as listed), so a mistake in the importer shows up as a difference. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

typedef struct
{
  char *name; /* as in the file (one token); NULL for an End Site */
  int parent; /* -1 for a root */
  gboolean end_site;
  double offset[3];
  int n_channels;
  char kind[6]; /* 'p' position or 'r' rotation */
  int axis[6];  /* 0 = X, 1 = Y, 2 = Z */
} BvhRefJoint;

typedef struct
{
  guint n_joints; /* joints and End Sites in file order */
  BvhRefJoint *joints;
  guint n_channels; /* values per frame */
  guint n_frames;
  double frame_time;
  double *values; /* n_frames * n_channels, as in the file (degrees) */
} BvhRef;

/* NULL and an allocated message when the text is not a BVH file this evaluator reads. */
BvhRef *bvh_ref_parse (const char *text, char **error);
void bvh_ref_free (BvhRef *ref);
/* The value of channel `channel` (0-based, in file order) of joint j at frame f. */
double bvh_ref_value (const BvhRef *ref, guint frame, guint joint, int channel);
/* world_position: n_joints * 3; local_rotation: n_joints * 9 (row-major, column vectors);
 * world_rotation: n_joints * 9 or NULL. */
void bvh_ref_pose (const BvhRef *ref, guint frame, double *world_position, double *local_rotation,
                   double *world_rotation);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BvhRef, bvh_ref_free)

G_END_DECLS
