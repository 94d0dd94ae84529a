/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomePosePanel: the side-bar panel that shows the selected bone's rotation at the playhead
 * in the Euler fields (as the keyframe dialog does) for quick edits: changing a field keys the
 * bone at the playhead, snapped to the clip's key rate, one undo step per field session (a
 * dragged or repeatedly clicked spin button merges). It follows playback, scrubbing and
 * arcball drags. */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"
#include "broome-euler-fields.h"

G_BEGIN_DECLS

#define BROOME_TYPE_POSE_PANEL (broome_pose_panel_get_type ())
G_DECLARE_FINAL_TYPE (BroomePosePanel, broome_pose_panel, BROOME, POSE_PANEL, GtkBin)

GtkWidget *broome_pose_panel_new (void);
void broome_pose_panel_set_document (BroomePosePanel *self, BroomeDocument *document);
BroomeEulerFields *broome_pose_panel_get_fields (BroomePosePanel *self);
/* Starts a new undo step for the next edit (the fields do this when one is entered). */
void broome_pose_panel_new_step (BroomePosePanel *self);

G_END_DECLS
