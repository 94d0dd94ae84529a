/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeTimeline: the strip under the viewports (cairo). A ruler in seconds and frames, a
 * summary row of every key and one row per keyed bone (the selected bone first), key markers
 * shaped and coloured by interpolation, ticks where playback samples between keys, and the
 * playhead. Drag on the ruler to scrub; click, Shift-click or drag a rubber band to select keys;
 * drag keys to retime them (snapped to the key rate, Shift for free); double-click or Enter
 * edits a key; the wheel scrolls, Ctrl+wheel zooms. Every edit is one undoable step.
 *
 * Accessible: name "Timeline", role slider, and the playhead time in the description
 * ("Playhead at 0.50 s, frame 5 of 10"). */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"
#include "broome-key-edit.h"

G_BEGIN_DECLS

#define BROOME_TYPE_TIMELINE (broome_timeline_get_type ())
G_DECLARE_FINAL_TYPE (BroomeTimeline, broome_timeline, BROOME, TIMELINE, GtkDrawingArea)

GtkWidget *broome_timeline_new (void);
BroomeDocument *broome_timeline_get_document (BroomeTimeline *self);
void broome_timeline_set_document (BroomeTimeline *self, BroomeDocument *document);

/* The mapping between clip time and widget x (pixels), for pointer handling and tests;
 * x_to_time clamps to the clip. */
double broome_timeline_time_to_x (BroomeTimeline *self, double time);
double broome_timeline_x_to_time (BroomeTimeline *self, double x);
/* The rows: bone index of each (-1 for the summary row), top to bottom; the centre y of a
 * bone's row, or -1 when the bone has no row (or it is scrolled out of view). */
guint broome_timeline_get_n_rows (BroomeTimeline *self);
int broome_timeline_get_row_bone (BroomeTimeline *self, guint row);
double broome_timeline_bone_y (BroomeTimeline *self, int bone);
/* Height of the ruler at the top, where a press scrubs. */
#define BROOME_TIMELINE_RULER_HEIGHT 24.0

/* Zoom: pixels per second (0: fit the clip to the width, the default); the time at the left
 * edge when zoomed. */
void broome_timeline_set_zoom (BroomeTimeline *self, double pixels_per_second);
double broome_timeline_get_zoom (BroomeTimeline *self);
void broome_timeline_set_scroll (BroomeTimeline *self, double start_time);
double broome_timeline_get_scroll (BroomeTimeline *self);

/* The rate, in frames per second, of the in-between ticks (the playback rate; 0: 60). */
void broome_timeline_set_inbetween_rate (BroomeTimeline *self, double rate);

/* Selected keys (of the current clip). */
const BroomeKeyRef *broome_timeline_get_selection (BroomeTimeline *self, guint *n_keys);
void broome_timeline_set_selection (BroomeTimeline *self, const BroomeKeyRef *keys, guint n_keys);
void broome_timeline_clear_selection (BroomeTimeline *self);
/* Selects the key of bone's track kind at time (adding to the selection or not); FALSE when
 * there is no such key. */
gboolean broome_timeline_select_key (BroomeTimeline *self, guint bone, BTrackKind kind, double time,
                                     gboolean add);

/* What the key bindings and the context menu do, also for the window's actions. Each edit is
 * one undo step; FALSE when there was nothing to do. */
gboolean broome_timeline_delete_selected (BroomeTimeline *self);
gboolean broome_timeline_copy (BroomeTimeline *self);
/* Pastes at the playhead: keys copied from one bone onto the selected bone (or their own),
 * from several onto theirs. The pasted keys become the selection. */
gboolean broome_timeline_paste (BroomeTimeline *self);
gboolean broome_timeline_set_selection_interp (BroomeTimeline *self, BInterp interp);
/* Moves the playhead to the previous / next key (of the selected bone, or of any bone). */
gboolean broome_timeline_goto_key (BroomeTimeline *self, int direction);
/* One frame of the key rate back (-1) or forward (+1). */
void broome_timeline_step (BroomeTimeline *self, int frames);
/* Opens Edit Keyframe on the first selected rotation key, or, with a bone selected, on its
 * key at the playhead (a new key there if it has none). FALSE with nothing to edit. */
gboolean broome_timeline_edit_key (BroomeTimeline *self);
/* The keys of the timeline's keyboard (Left/Right, Up/Down, Home/End, Enter, Delete,
 * Escape); home_end: also Home and End (the window keeps Home for "frame all" elsewhere). */
gboolean broome_timeline_handle_key (BroomeTimeline *self, GdkEventKey *event, gboolean home_end);

G_END_DECLS
