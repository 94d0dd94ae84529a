/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeDocument: the open document as the widgets see it. It owns the core BDocument and its
 * undo stack, the editing state shared by every view (current clip and time, selected bone)
 * and the pose sampled at that time, and turns the undo stack's callbacks into signals. */
#pragma once

#include <gio/gio.h>

#include "command.h"
#include "sample.h"
#include "undo.h"

G_BEGIN_DECLS

#define BROOME_TYPE_DOCUMENT (broome_document_get_type ())
G_DECLARE_FINAL_TYPE (BroomeDocument, broome_document, BROOME, DOCUMENT, GObject)

/* Takes ownership of doc, which must be valid (at least one clip). file may be NULL. */
BroomeDocument *broome_document_new (BDocument *doc, GFile *file);
/* Swaps in a freshly loaded document (takes ownership), forgets the history, resets clip 0,
 * time 0 and the selection, and emits "changed" with every flag, then "replaced". */
void broome_document_replace (BroomeDocument *self, BDocument *doc, GFile *file);

/* Borrowed; change it only through broome_document_push(). */
const BDocument *broome_document_get_model (BroomeDocument *self);
const BSkeleton *broome_document_get_skeleton (BroomeDocument *self);
const BClip *broome_document_get_clip (BroomeDocument *self);
/* The pose of the current clip at the current time (world transforms computed). */
const BPose *broome_document_get_pose (BroomeDocument *self);
/* Samples the current clip at clip time t (looping clips wrap) into pose, which must have
 * one slot per bone; interp_override is -1 or a BInterp (see b_sample_clip). */
void broome_document_sample (BroomeDocument *self, double t, int interp_override, BPose *pose);

GFile *broome_document_get_file (BroomeDocument *self);
void broome_document_set_file (BroomeDocument *self, GFile *file);
/* The file's display name, or "Untitled" (translated). */
char *broome_document_dup_title (BroomeDocument *self);

guint broome_document_get_current_clip (BroomeDocument *self);
void broome_document_set_current_clip (BroomeDocument *self, guint clip);
double broome_document_get_current_time (BroomeDocument *self);
/* Clamped to [0, duration of the current clip]. */
void broome_document_set_current_time (BroomeDocument *self, double time);
/* A change of the time made by pointing at the timeline (a click or drag on its ruler): as
 * broome_document_set_current_time, and broome_document_is_scrubbing is TRUE while the change
 * is signalled, for the views to tell a scrub from a step (broome_view_state_get_scene). */
void broome_document_scrub_to (BroomeDocument *self, double time);
gboolean broome_document_is_scrubbing (BroomeDocument *self);
/* -1: nothing selected. */
int broome_document_get_selected_bone (BroomeDocument *self);
void broome_document_set_selected_bone (BroomeDocument *self, int bone);

/* Applies cmd (takes ownership) through the undo stack. */
void broome_document_push (BroomeDocument *self, BCommand *cmd);
void broome_document_begin_group (BroomeDocument *self, const char *label);
void broome_document_end_group (BroomeDocument *self);
gboolean broome_document_can_undo (BroomeDocument *self);
gboolean broome_document_can_redo (BroomeDocument *self);
gboolean broome_document_undo (BroomeDocument *self);
gboolean broome_document_redo (BroomeDocument *self);
const char *broome_document_get_undo_label (BroomeDocument *self);
const char *broome_document_get_redo_label (BroomeDocument *self);
/* Bone edits with the checks the widgets share: FALSE with a translated G_IO_ERROR_INVALID_DATA
 * message for an empty or duplicate name, or a parent that would make a cycle. Nothing is
 * pushed when the value is already the bone's. */
gboolean broome_document_rename_bone (BroomeDocument *self, guint bone, const char *name,
                                      GError **error);
gboolean broome_document_reparent_bone (BroomeDocument *self, guint bone, int parent,
                                        GError **error);

gboolean broome_document_get_modified (BroomeDocument *self);
void broome_document_mark_saved (BroomeDocument *self);

/* Added with autosave: the document counts as modified until the next mark_saved (recovered
 * work was never saved); and the "step-ended" signal, emitted whenever the history moved by a
 * whole step (a command outside a group, the end of a group, undo, redo, save, replace). */
void broome_document_mark_unsaved (BroomeDocument *self);

/* Added by the keyframe editing (issue 6): a preview of an edit before it is committed (the
 * keyframe dialog's live preview, an arcball drag). Until cleared, the pose, get_skeleton,
 * get_clip and broome_document_sample show skeleton and clip (taken; either may be NULL for
 * the document's own; the document's bone count) instead of the document, which is never
 * touched, so clearing restores exactly what was shown before. Any command, undo or redo
 * drops the preview (it showed an edit of the state before). Emits pose-changed. */
void broome_document_set_preview (BroomeDocument *self, BSkeleton *skeleton, BClip *clip);
/* The same for an edit of a few tracks, without copying the rest of a long clip: the current
 * clip with tracks[i] (taken) in place of the track kinds[i] of bone bones[i]. */
void broome_document_set_preview_tracks (BroomeDocument *self, BSkeleton *skeleton, guint n_tracks,
                                         const guint *bones, const BTrackKind *kinds,
                                         BTrack **tracks);
void broome_document_clear_preview (BroomeDocument *self);
gboolean broome_document_has_preview (BroomeDocument *self);
/* Added by the keyframe editing (issue 6): -1 (the keys' own interpolation, the default) or a
 * BInterp that the shown pose is sampled with, e.g. B_INTERP_HOLD for the playback's "hold"
 * option (repeat the last key). Emits pose-changed. */
void broome_document_set_interp_override (BroomeDocument *self, int interp_override);
int broome_document_get_interp_override (BroomeDocument *self);

G_END_DECLS
