/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeRecoveryDialog: after a crash, offers the unsaved work the killed process left in
 * the cache folder, one row per document with when it was saved, and Recover / Discard. */
#pragma once

#include <gtk/gtk.h>

#include "broome-window.h"

G_BEGIN_DECLS

#define BROOME_TYPE_RECOVERY_DIALOG (broome_recovery_dialog_get_type ())
G_DECLARE_FINAL_TYPE (BroomeRecoveryDialog, broome_recovery_dialog, BROOME, RECOVERY_DIALOG,
                      GtkDialog)

/* Once per process, when the first window shows: looks for orphaned recovery files and, if
 * there are any, shows the dialog transient for parent. Only the primary instance of the
 * (single-instance) application asks; a G_APPLICATION_NON_UNIQUE one (tests, scripts) never
 * does. Returns the dialog, or NULL. */
GtkWidget *broome_recovery_dialog_offer (GtkApplication *app, GtkWindow *parent);

/* A dialog for recoveries (a GPtrArray of BroomeRecovery, taken). */
GtkWidget *broome_recovery_dialog_new (GtkApplication *app, GtkWindow *parent,
                                       GPtrArray *recoveries);
/* Rows left to decide on. */
guint broome_recovery_dialog_get_n_items (BroomeRecoveryDialog *self);
/* Recovers item index: opens it in the parent when that still shows the untouched demo, else
 * in a new window, as unsaved changes to its original file; the window's autosave takes it
 * over before the old copy is removed. Returns the window, or NULL (the error is shown). */
BroomeWindow *broome_recovery_dialog_recover (BroomeRecoveryDialog *self, guint index);
/* Removes the copy of item index. */
void broome_recovery_dialog_discard (BroomeRecoveryDialog *self, guint index);

/* "Last saved on DATE at TIME", the words shown for when a copy was written. */
char *broome_recovery_describe_time (GDateTime *saved);

G_END_DECLS
