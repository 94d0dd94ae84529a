/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Letting go of a file chooser once it has answered. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

/* Hides *chooser, disconnects its "response" handlers, sets *chooser to NULL and drops the
 * reference a second later (nothing if *chooser is NULL). GTK 3's file chooser widget arms a
 * 150 ms timeout whenever its name entry changes, set_current_name included, and removes it
 * only when finalized, not when destroyed: a chooser destroyed in that window while a folder
 * query still holds it ran the timeout on a widget without its children, a critical
 * (gtk_tree_view_get_selection). Kept alive until then, the timeout finds it whole. */
void broome_file_chooser_release (GtkFileChooserNative **chooser);

G_END_DECLS
