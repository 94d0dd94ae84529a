/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Key edits shared by the keyframe dialog, the Pose panel, the timeline and the arcball: the
 * Euler triple a key shows, a rotation key edit as a preview and as one undoable step, and the
 * multi-key operations (move, delete, interpolation, paste, Euler filter) as command groups. */
#pragma once

#include "broome-document.h"

G_BEGIN_DECLS

/* A key by what it belongs to; times identify keys (b_track_find_key, 1e-9 s). */
typedef struct
{
  guint bone;
  BTrackKind kind;
  double time;
} BroomeKeyRef;

/* Index of the key of bone's track kind at time in clip, or -1. */
int broome_key_find (const BClip *clip, guint bone, BTrackKind kind, double time);

/* The same rotation as e (in from) expressed in order to, closest to the old numbers: angle by
 * angle about the same axis when both orders are Tait-Bryan (each axis once), position by
 * position otherwise. Changing the order in a dialog re-expresses, it never reinterprets. */
BEuler broome_euler_reexpress (BEuler e, BEulerOrder from, BEulerOrder to);
/* The triple the fields show for key index of a rotation track: its hint while it matches
 * (b_key_hint_matches), else the decomposition nearest the triple shown for the key before
 * (unrolled from the last key whose hint matches), so neighbouring keys read continuously. */
BEuler broome_key_shown_euler (const BTrack *track, guint index, BEulerOrder order);
/* The triple for rotation q of the track at time t (a sampled pose): the key's triple when t is
 * on a key, else the one of q nearest the key before t (or after, before the first key). */
BEuler broome_track_euler_at (const BTrack *track, double t, BQuat q, BEulerOrder order);

/* What the dialog, the Pose panel and an arcball drag commit: the bone's rotation key at
 * old_time (NAN: a new key) replaced by one at time with rotation euler (in order, radians) and
 * interp. A different order also changes the bone's order and re-expresses the hints of its
 * other rotation keys, in every clip, in the same step. */
typedef struct
{
  guint bone;
  double old_time;
  double time;
  BEulerOrder order;
  BEuler euler;
  BInterp interp;
} BroomeRotationEdit;

/* Shows the edit without changing the document (broome_document_set_preview_tracks: only the
 * edited track is copied). */
void broome_rotation_edit_preview (BroomeDocument *document, const BroomeRotationEdit *edit);
/* Clears any preview and pushes the edit as one undo step labelled label; merge_tag non-zero
 * lets consecutive edits with that tag merge into one step (a dragged spin button). */
void broome_rotation_edit_commit (BroomeDocument *document, const BroomeRotationEdit *edit,
                                  const char *label, guint merge_tag);

/* A key of the current rotation track sampled at time: the pose there, keyed (Insert
 * Keyframe). The hint continues the neighbouring keys. Returns the edit for it. */
BroomeRotationEdit broome_rotation_edit_at (BroomeDocument *document, guint bone, double time);

/* Multi-key edits on the current clip, each one undo step (a group of set_track commands, one
 * per track touched). FALSE when nothing changes (nothing is pushed). */
/* Moves keys by dt seconds; times stay in [0, duration] (dt is clamped so the keys keep their
 * spacing), keys moved onto others replace them. new_refs (may be NULL) gets the keys' new
 * references, n of them. */
gboolean broome_keys_move (BroomeDocument *document, const BroomeKeyRef *keys, guint n, double dt,
                           BroomeKeyRef *new_refs);
/* Shows the keys moved by dt without changing the document (a drag's preview); returns the dt
 * the clamping allows. */
double broome_keys_preview_move (BroomeDocument *document, const BroomeKeyRef *keys, guint n,
                                 double dt);
gboolean broome_keys_delete (BroomeDocument *document, const BroomeKeyRef *keys, guint n);
gboolean broome_keys_set_interp (BroomeDocument *document, const BroomeKeyRef *keys, guint n,
                                 BInterp interp);
/* Filters the Euler hints of one bone (bone >= 0) or of every bone (-1) in the current clip
 * (b_command_euler_filter); returns how many tracks changed. */
guint broome_keys_filter_euler (BroomeDocument *document, int bone);

/* Copied keys, independent of any document: times relative to the earliest key. */
typedef struct _BroomeKeyClipboard BroomeKeyClipboard;
BroomeKeyClipboard *broome_key_clipboard_copy (BroomeDocument *document, const BroomeKeyRef *keys,
                                               guint n);
void broome_key_clipboard_free (BroomeKeyClipboard *clipboard);
guint broome_key_clipboard_get_n_keys (const BroomeKeyClipboard *clipboard);
/* Pastes with the earliest key at time. Keys copied from one bone go onto target_bone when it is
 * >= 0 (another bone), keys from several bones onto the bones of the same names. Hints are
 * re-expressed when the target bone has another order. Keys past the clip's end are dropped.
 * new_refs (may be NULL, room for every copied key) gets the pasted keys; *n_new their count.
 * FALSE when nothing could be pasted. */
gboolean broome_key_clipboard_paste (const BroomeKeyClipboard *clipboard, BroomeDocument *document,
                                     double time, int target_bone, BroomeKeyRef *new_refs,
                                     guint *n_new);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BroomeKeyClipboard, broome_key_clipboard_free)

G_END_DECLS
