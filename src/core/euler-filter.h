/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Euler filter: Blender's "discontinuity (Euler) filter" and "flip quaternions" in one pass
 * over a rotation track, so curves and dialogs show one continuous run of angles and every
 * in-between takes the short way. GL-free, like the rest of src/core. */
#pragma once

#include "command.h"

G_BEGIN_DECLS

/* Makes a rotation track continuous in two ways, without changing any rotation:
 * - quaternion signs: each key takes the hemisphere of the key before it (dot >= 0), except
 *   after a segment with turns, whose sign is part of the path (b_track_make_continuous);
 * - Euler hints: the first key keeps its hint while it matches (b_key_hint_matches), else it
 *   gets the plain decomposition; every later key gets the triple equivalent to its rotation
 *   nearest to the previous key's (b_euler_from_quat_hint: both branches, any whole turn on
 *   each angle), so no angle jumps by 360 deg or flips branch between neighbours.
 * Every key ends with a hint in order. Returns TRUE when anything changed (bitwise). Tracks
 * other than rotation are left alone (FALSE). */
gboolean b_euler_filter_track (BTrack *track, BEulerOrder order);

/* The command that filters the rotation track of bone in clip, in the bone's Euler order
 * (one undo step; group several bones with the undo stack's groups). NULL when the track is
 * already filtered, or clip or bone does not exist. */
BCommand *b_command_euler_filter (const BDocument *doc, guint clip, guint bone);

G_END_DECLS
