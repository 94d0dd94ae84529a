/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeKeyframeDialog: "Edit Keyframe", the Euler dialog for one bone's rotation key. The
 * artist types the time and the angles in any order; while it is open the viewports show the
 * edit (a document preview: the document itself is untouched), Cancel drops it and puts the
 * playhead back, so everything is exactly as before; Apply and OK each commit one undo step.
 * The dialog opens on the numbers the artist typed last time (the key's hint) while they still
 * make the key's rotation. Accessible names: "Time", "Frame", then those of BroomeEulerFields. */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"
#include "broome-euler-fields.h"

G_BEGIN_DECLS

#define BROOME_TYPE_KEYFRAME_DIALOG (broome_keyframe_dialog_get_type ())
G_DECLARE_FINAL_TYPE (BroomeKeyframeDialog, broome_keyframe_dialog, BROOME, KEYFRAME_DIALOG,
                      GtkDialog)

/* A modal dialog on bone's rotation key at time in the current clip, or, when there is no key
 * there, on the pose at that time (OK then inserts the key). Moves the playhead to time. */
BroomeKeyframeDialog *broome_keyframe_dialog_new (GtkWindow *parent, BroomeDocument *document,
                                                  guint bone, double time);

BroomeEulerFields *broome_keyframe_dialog_get_fields (BroomeKeyframeDialog *self);
GtkSpinButton *broome_keyframe_dialog_get_time_spin (BroomeKeyframeDialog *self);
guint broome_keyframe_dialog_get_bone (BroomeKeyframeDialog *self);
/* What Apply does: validates the fields (marking bad ones) and commits; FALSE when a field is
 * bad (nothing is stored). */
gboolean broome_keyframe_dialog_apply (BroomeKeyframeDialog *self);

G_END_DECLS
