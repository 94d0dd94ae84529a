/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeClipChooser: the header bar's clip button. It shows the current clip's name; its popover
 * lists the clips (a click makes one current) and adds, duplicates, renames and deletes clips
 * and sets the current one's duration, key rate and loop flag, each an undoable command.
 * Accessible names: "Clips" (the button), "Clip list", "Add", "Duplicate", "Delete", "Name",
 * "Duration", "Key rate". */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"

G_BEGIN_DECLS

#define BROOME_TYPE_CLIP_CHOOSER (broome_clip_chooser_get_type ())
G_DECLARE_FINAL_TYPE (BroomeClipChooser, broome_clip_chooser, BROOME, CLIP_CHOOSER, GtkBin)

GtkWidget *broome_clip_chooser_new (void);
void broome_clip_chooser_set_document (BroomeClipChooser *self, BroomeDocument *document);
/* New clips take their key rate from this settings object's "key-rate" (else 10 keys/s). */
void broome_clip_chooser_set_settings (BroomeClipChooser *self, GSettings *settings);

/* What the popover's buttons do, for the window's actions and tests. add and duplicate make the
 * new clip current; delete refuses the last clip; rename refuses an empty or taken name with a
 * translated G_IO_ERROR_INVALID_DATA message. Each is one undo step. */
gboolean broome_clip_chooser_add (BroomeClipChooser *self);
gboolean broome_clip_chooser_duplicate (BroomeClipChooser *self);
gboolean broome_clip_chooser_delete (BroomeClipChooser *self);
gboolean broome_clip_chooser_rename (BroomeClipChooser *self, const char *name, GError **error);

GtkMenuButton *broome_clip_chooser_get_button (BroomeClipChooser *self);

G_END_DECLS
