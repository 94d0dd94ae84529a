/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A named clip (walk, wave, ...): a duration, the key rate new keys snap to, whether it loops,
 * and per bone a rotation, translation and scale track (empty tracks mean the rest pose). */
#pragma once

#include "skeleton.h"
#include "track.h"

G_BEGIN_DECLS

typedef struct
{
  BTrack *tracks[B_TRACK_N_KINDS]; /* never NULL; may have no keys */
} BBoneTracks;

typedef struct
{
  char *name;
  double duration; /* seconds, > 0 */
  double key_rate; /* keys per second of the snapping grid, > 0 */
  gboolean loop;
  GArray *bones; /* BBoneTracks, one per skeleton bone, same indices */
} BClip;

BClip *b_clip_new (const char *name, double duration, double key_rate, guint n_bones);
BClip *b_clip_copy (const BClip *clip);
void b_clip_free (BClip *clip);
static inline BTrack *
b_clip_track (const BClip *clip, guint bone, BTrackKind kind)
{
  return g_array_index (clip->bones, BBoneTracks, bone).tracks[kind];
}
/* Replaces a track (takes ownership of track; frees the old one). */
void b_clip_set_track (BClip *clip, guint bone, BTrackKind kind, BTrack *track);
/* Puts track in (taking ownership) and hands the old one back: the swap commands use. */
BTrack *b_clip_swap_track (BClip *clip, guint bone, BTrackKind kind, BTrack *track);
/* Keeps the per-bone arrays in step with b_skeleton_insert_bone / remove_bone. The inserted
 * bone gets empty tracks (or takes ownership of the given ones when not NULL). */
void b_clip_insert_bone (BClip *clip, guint index, BBoneTracks *tracks);
void b_clip_remove_bone (BClip *clip, guint index);
/* Removes the bone's tracks and hands them to the caller (tracks filled, owned by caller). */
void b_clip_steal_bone (BClip *clip, guint index, BBoneTracks *tracks);
void b_clip_set_name (BClip *clip, const char *name);
guint b_clip_n_keys (const BClip *clip); /* all keys of all tracks */
/* Time of the last key of any track (0 with no keys). */
double b_clip_last_key_time (const BClip *clip);
/* t snapped to the key-rate grid (round (t * key_rate) / key_rate). */
double b_clip_snap (const BClip *clip, double t);
/* Name, duration, key rate, one BBoneTracks per bone, every track (b_track_validate). The
 * message (allocated) reads e.g. "clip \"walk\": bone 3: rotation key 7: ...". */
gboolean b_clip_validate (const BClip *clip, guint n_bones, char **message);
/* The same, naming bones by their names in skeleton when it is not NULL ("clip \"walk\":
 * bone \"hip\": rotation key 7: time 0.5 is not after 0.5"); n_bones is then ignored. */
gboolean b_clip_validate_bones (const BClip *clip, const BSkeleton *skeleton, guint n_bones,
                                char **message);
/* Equal names, bitwise equal duration and key rate, same loop flag, equal tracks. */
gboolean b_clip_equal (const BClip *a, const BClip *b);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BClip, b_clip_free)

G_END_DECLS
