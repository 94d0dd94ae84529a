/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Keyframe tracks: the editable form of one animated channel of one bone (rotation,
 * translation or scale), as parallel arrays of times and keys sorted by time. */
#pragma once

#include "euler.h"

G_BEGIN_DECLS

typedef enum
{
  B_TRACK_ROTATION,
  B_TRACK_TRANSLATION,
  B_TRACK_SCALE,
  B_TRACK_N_KINDS,
} BTrackKind;

/* How the segment that starts at a key is interpolated. Names in files: "hold", "euler",
 * "slerp", "cubic". */
typedef enum
{
  B_INTERP_HOLD,  /* repeat the key until the next one */
  B_INTERP_EULER, /* component-wise lerp of the bone's Euler angles (flawed, kept to show it) */
  B_INTERP_SLERP, /* slerp for rotations, lerp for vectors (the default) */
  B_INTERP_CUBIC, /* C1 spline: squad for rotations, Catmull-Rom Hermite for vectors, or the
                   * key's explicit Hermite tangents (glTF CUBICSPLINE) when it has them */
  B_INTERP_N_MODES,
} BInterp;

const char *b_interp_name (BInterp interp);
gboolean b_interp_from_name (const char *name, BInterp *interp);
const char *b_track_kind_name (BTrackKind kind); /* "rotation", "translation", "scale" */

/* One key. Rotation tracks use value.q (unit, sign-continuous with the previous key unless
 * the previous segment has turns); translation and scale tracks use value.v. */
typedef struct
{
  union
  {
    BQuat q;
    BVec3 v;
  } value;
  /* Explicit Hermite tangents in units per second (glTF CUBICSPLINE in/out tangents),
   * used by B_INTERP_CUBIC when has_tangents; vectors use x, y, z. */
  BQuat in_tangent;
  BQuat out_tangent;
  /* Rotation only: the Euler triple (radians, in the bone's display order) the artist typed;
   * shown back by dialogs while it still recomposes to value.q. */
  BEuler hint;
  /* Rotation only: extra full turns of the segment starting here, on top of the shortest
   * path (negative: the other way round). The path turns about the shortest path's axis, or
   * about turn_axis when the two keys are equal (both axes in the parent's frame, the frame
   * the key rotations map into: q(u) = rotation (axis, u * angle) * q0). 0 for an ordinary
   * segment. A segment with turns is sampled along that arc at constant speed whatever its
   * interpolation, except hold (b_track_segment_arc). */
  BVec3 turn_axis;
  gint32 turns;
  guint8 interp; /* BInterp */
  guint8 has_hint;
  guint8 has_tangents;
} BKey;

/* A key with default fields: slerp, no hint, no tangents, no turns. */
BKey b_key_rotation (BQuat q);
BKey b_key_vector (BVec3 v);
/* TRUE when the key has a hint and it recomposes (in order) to value.q within
 * B_KEY_HINT_TOLERANCE per component, q and -q alike: the dialog may show it back. */
#define B_KEY_HINT_TOLERANCE 1e-9
gboolean b_key_hint_matches (const BKey *key, BEulerOrder order);
/* Keys closer than this (radians) are equal for turns: the path needs turn_axis. */
#define B_KEY_EQUAL_ANGLE 2e-9
/* More turns than this in one segment are invalid (exporters split turns into pieces). */
#define B_KEY_MAX_TURNS 1000

typedef struct
{
  BTrackKind kind;
  GArray *times; /* double seconds, strictly ascending */
  GArray *keys;  /* BKey, parallel to times */
  /* Unique to this track's current keys: a new value (from one counter for all tracks) at
   * creation, copy and every change made through the functions below, so derived data (the
   * sampling cursor's segment cache) knows whether it is still current by one comparison.
   * Code that writes times or keys in place calls b_track_touch afterwards. */
  guint64 serial;
} BTrack;

BTrack *b_track_new (BTrackKind kind);
BTrack *b_track_copy (const BTrack *track);
void b_track_free (BTrack *track);
/* Bitwise on every field a key uses: not a vector key's w, the hint without has_hint, the
 * tangents without has_tangents, turn_axis without turns (no file stores those). */
gboolean b_track_equal (const BTrack *a, const BTrack *b);
static inline guint
b_track_n_keys (const BTrack *track)
{
  return track->times->len;
}
static inline double
b_track_time (const BTrack *track, guint i)
{
  return g_array_index (track->times, double, i);
}
static inline BKey *
b_track_key (const BTrack *track, guint i)
{
  return &g_array_index (track->keys, BKey, i);
}
/* Inserts at time or replaces the key already at that time (|dt| <= 1e-9, the key keeps its
 * time); returns its index. Rotation keys are normalized and aligned to the previous key's
 * hemisphere (and the next key realigned) unless a segment has turns. */
guint b_track_set_key (BTrack *track, double time, const BKey *key);
/* The keys after the gap are realigned to the key before it. */
void b_track_remove_key (BTrack *track, guint index);
/* Index of the key at time within tolerance, or -1. */
int b_track_find_key (const BTrack *track, double time, double tolerance);
/* Index of the last key with time <= t, or -1 before the first key. Binary search. */
int b_track_find_segment (const BTrack *track, double t);
/* The arc of rotation segment index (keys index and index + 1) as sampling follows it for
 * slerp and for segments with turns: q(u) = rotation (axis, u * angle) * q0, axis unit in
 * the parent's frame, angle the signed total theta + 2 pi turns (theta in [0, pi] the
 * shortest path). Returns FALSE (axis (1, 0, 0), angle 0) when the keys are equal and there
 * are no turns or no turn axis. */
gboolean b_track_segment_arc (const BTrack *track, guint index, BVec3 *axis, double *angle);
/* Flips rotation key signs so consecutive keys have dot >= 0 (except across segments
 * with turns). */
void b_track_make_continuous (BTrack *track);
/* FALSE with a message (allocated) naming the first bad key, e.g. "rotation key 7: time 0.5
 * is not after 0.5": times not finite or not strictly ascending, non-finite values, tangents
 * or hints, zero-length quaternion, bad interpolation, too many turns, turns between equal
 * keys without a turn axis. Non-unit quaternions are accepted (loaders normalize). */
gboolean b_track_validate (const BTrack *track, char **message);

/* Added for the sampling cache: gives the track a new serial, for code that changed its
 * times or keys in place (through b_track_key or the arrays) rather than through the
 * functions above. */
void b_track_touch (BTrack *track);
/* Added for the sampling cache: the serial handed out last, to any track. While it stays the
 * same no track anywhere was made, copied or changed (through these functions or
 * b_track_touch), so every track a cache saw still has the serial it saw. */
guint64 b_track_serial_latest (void);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BTrack, b_track_free)

G_END_DECLS
