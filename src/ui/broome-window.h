/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeWindow: one editor window on one document: header bar and menus, the quad view, the
 * timeline, the bone outliner and properties, and an info bar for messages. */
#pragma once

#include <gtk/gtk.h>

#include "broome-bone-properties.h"
#include "broome-clip-chooser.h"
#include "broome-document.h"
#include "broome-outliner.h"
#include "broome-playback.h"
#include "broome-pose-panel.h"
#include "broome-quad-view.h"
#include "broome-timeline.h"

G_BEGIN_DECLS

#define BROOME_TYPE_WINDOW (broome_window_get_type ())
G_DECLARE_FINAL_TYPE (BroomeWindow, broome_window, BROOME, WINDOW, GtkApplicationWindow)

/* document: the document to edit (a reference is taken). */
BroomeWindow *broome_window_new (GtkApplication *application, BroomeDocument *document);
BroomeDocument *broome_window_get_document (BroomeWindow *self);

/* The name shown for a document without a file (e.g. "Demo scene"); NULL for "Untitled". */
void broome_window_set_untitled_name (BroomeWindow *self, const char *name);
/* TRUE for a window still showing the built-in demo unchanged: opening a file replaces it. */
gboolean broome_window_is_pristine_demo (BroomeWindow *self);
void broome_window_set_is_demo (BroomeWindow *self, gboolean is_demo);

/* Shows text (translated) in the info bar until closed or replaced. */
void broome_window_show_message (BroomeWindow *self, GtkMessageType type, const char *text);
void broome_window_hide_message (BroomeWindow *self);
/* The message shown, or NULL (for tests). */
const char *broome_window_get_message (BroomeWindow *self);

/* Parts, for tests and the later timeline, clip and file work. */
GtkHeaderBar *broome_window_get_header_bar (BroomeWindow *self);
BroomeQuadView *broome_window_get_quad_view (BroomeWindow *self);
BroomeOutliner *broome_window_get_outliner (BroomeWindow *self);
BroomeBoneProperties *broome_window_get_bone_properties (BroomeWindow *self);
BroomeTimeline *broome_window_get_timeline (BroomeWindow *self);
/* Added by the keyframe editing (issue 6): the transport bar under the views, the Pose panel in
 * the side bar and the header bar's clip chooser. */
BroomePlayback *broome_window_get_playback (BroomeWindow *self);
BroomePosePanel *broome_window_get_pose_panel (BroomeWindow *self);
BroomeClipChooser *broome_window_get_clip_chooser (BroomeWindow *self);

/* Added with autosave: the name set by broome_window_set_untitled_name (or NULL), which the
 * recovery file's metadata records for a document without a file. */
const char *broome_window_get_untitled_name (BroomeWindow *self);

G_END_DECLS
