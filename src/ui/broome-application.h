/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeApplication: the single-instance GtkApplication. Starting Broome opens the demo scene,
 * opening files (from the shell, also while Broome runs) loads each into a window, and the
 * command-line export options are handled before any window exists. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define BROOME_TYPE_APPLICATION (broome_application_get_type ())
G_DECLARE_FINAL_TYPE (BroomeApplication, broome_application, BROOME, APPLICATION, GtkApplication)

BroomeApplication *broome_application_new (void);

/* Loads path into a window: the unchanged demo window when there is one, else a new window.
 * A failed load keeps every open document and shows the located error in an info bar.
 * Returns the window that shows the result. */
GtkWindow *broome_application_open_path (BroomeApplication *self, const char *path);

G_END_DECLS
