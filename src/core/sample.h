/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sampling: the pose of a clip at any time, each bone's local transform and its world
 * transform through the hierarchy. Clamped before the first and after the last key, wrapped
 * when the clip loops. No allocation per sample: the caller owns the pose and the cursor. */
#pragma once

#include "document.h"

G_BEGIN_DECLS

typedef struct
{
  BQuat rotation;
  BVec3 translation;
  BVec3 scale;
} BTransform;

typedef struct
{
  guint n_bones;
  BTransform *local; /* n_bones */
  BMat4 *world;      /* n_bones: parent world * translate * rotate * scale */
} BPose;

BPose *b_pose_new (guint n_bones);
void b_pose_free (BPose *pose);
/* Every bone at its rest transform, world transforms computed. */
void b_pose_set_rest (BPose *pose, const BSkeleton *skeleton);
/* world[] from local[] in the skeleton's evaluation order. */
void b_pose_compute_world (BPose *pose, const BSkeleton *skeleton);
/* The joint origin of a bone in world space. */
BVec3 b_pose_world_position (const BPose *pose, guint bone);
/* The rotation part of world[bone] (scale and shear removed; exact for uniform scales). */
BQuat b_pose_world_rotation (const BPose *pose, guint bone);

/* Remembers, per track, the segment of the previous sample so forward playback finds the
 * next one in O(1); any t works (it falls back to a binary search). It also keeps that
 * segment's constants (slerp arc, squad controls, lerp and Hermite terms), checked against
 * the track's serial (track.h) and the time range, so a step within a segment is one
 * comparison and the interpolation's arithmetic; and, for a rotation track played over
 * again (a loop, a scrub, a seek back), every segment's constants once computed, up to 64 MB
 * a cursor. While the clip holds the same track pointers as at the previous sample and no
 * serial was handed out since (b_track_serial_latest), the serials are not read again.
 * Results are the same bits as without a cursor. b_sample_cursor_reset after writing keys in
 * place without b_track_touch. */
typedef struct
{
  guint n_slots;
  guint *segment; /* n_bones * B_TRACK_N_KINDS */
} BSampleCursor;

BSampleCursor *b_sample_cursor_new (guint n_bones);
void b_sample_cursor_free (BSampleCursor *cursor);
void b_sample_cursor_reset (BSampleCursor *cursor);
/* Makes the cursor's table for bone's rotation track in clip now (when it has none yet, and
 * within the 64 MB), rather than at the first seek back into the track: zeroing its memory
 * there took 25 ms for 100 bones of 600 keys, in the middle of a click on the timeline. For
 * idle time after a clip is shown, a bone at a time; the poses sampled stay the same bits. */
void b_sample_cursor_prepare (BSampleCursor *cursor, const BClip *clip, guint bone);

/* The clip time that t plays: wrapped into [0, duration) for looping clips, else t. */
double b_clip_map_time (const BClip *clip, double t);

/* Pass interp_override = -1 to use each key's own interpolation, or a BInterp to sample
 * every segment that way (the interpolation comparison view). cursor may be NULL. At a key's
 * time (and clamped before the first / after the last) the key's value is returned as stored.
 * An empty track gives the identity / the zero vector (b_sample_clip uses the rest value). */
BQuat b_sample_rotation (const BTrack *track, double t, BEulerOrder order, int interp_override,
                         guint *cursor);
BVec3 b_sample_vector (const BTrack *track, double t, int interp_override, guint *cursor);

/* Local and world transforms of every bone at time t, which goes through b_clip_map_time
 * first (idempotent, so a time already mapped is fine). Bones whose track is empty keep their
 * rest value for that channel. A cursor made for fewer bones than the skeleton has is
 * ignored; pose must have at least as many bones. */
void b_sample_clip (const BSkeleton *skeleton, const BClip *clip, double t, int interp_override,
                    BSampleCursor *cursor, BPose *pose);
/* Added for playback that needs no world transforms (the benchmark's peers measure the same):
 * b_sample_clip without b_pose_compute_world, pose->world left as it was. */
void b_sample_clip_local (const BSkeleton *skeleton, const BClip *clip, double t,
                          int interp_override, BSampleCursor *cursor, BPose *pose);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BPose, b_pose_free)
G_DEFINE_AUTOPTR_CLEANUP_FUNC (BSampleCursor, b_sample_cursor_free)

G_END_DECLS
