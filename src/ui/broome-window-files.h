/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The window's file work: New, Open, Import, Save, Save As, Export and Close as actions with
 * native file choosers, recent files, drag and drop, the Save / Discard / Cancel question,
 * loading in a worker thread with progress and Cancel, errors in the info bar, and the
 * window's autosave. */
#pragma once

#include <gtk/gtk.h>

#include "broome-autosave.h"
#include "broome-window.h"

G_BEGIN_DECLS

/* Once per window, from its constructed(): adds the win.* file actions, the Open button with
 * its recent-files menu, drag and drop, the close question and the autosave. */
void broome_window_files_init (BroomeWindow *window);
/* Once per application, from its startup(): app.new, app.preferences and the accelerators
 * of the file actions. */
void broome_window_files_install (GtkApplication *app);
/* app.quit: asks every window with unsaved changes in turn, then closes them all and quits;
 * Cancel in any question stops there. */
void broome_window_files_quit (GtkApplication *app);

/* A new window on a new document: one root bone in the default Euler order, one clip at the
 * default key rate (both from the settings). */
BroomeWindow *broome_window_files_new_window (GtkApplication *app);

/* What the actions do once a file is chosen (also drag and drop, recent files, tests). Opens
 * or imports file into this window after the unsaved-changes question: loaded in a worker
 * thread (a progress dialog with Cancel appears when it takes a while), then the document
 * is replaced; a failed load shows the located error in the info bar and leaves the document
 * and its history untouched. */
void broome_window_files_open (BroomeWindow *window, GFile *file);
gboolean broome_window_files_is_loading (BroomeWindow *window);
void broome_window_files_cancel_load (BroomeWindow *window);
/* Save: writes the document's .broome file, or asks for one (Save As) when the document has
 * none or came from another format. */
void broome_window_files_save (BroomeWindow *window);
gboolean broome_window_files_needs_save_as (BroomeWindow *window);
/* Writes a .broome file atomically; on success it becomes the document's file and the
 * document is saved. Errors also go to the info bar. */
gboolean broome_window_files_save_to (BroomeWindow *window, GFile *file, GError **error);

/* Calls func (window, TRUE) at once when nothing is unsaved; otherwise asks Save / Discard /
 * Cancel, and calls it with TRUE after a successful save or Discard, FALSE after Cancel. */
typedef void (*BroomeProceedFunc) (BroomeWindow *window, gboolean proceed, gpointer user_data);
typedef enum
{
  BROOME_ASK_CLOSE,
  BROOME_ASK_QUIT,
  BROOME_ASK_OPEN,
} BroomeAskReason;
void broome_window_files_ask_unsaved (BroomeWindow *window, BroomeAskReason reason,
                                      BroomeProceedFunc func, gpointer user_data);

/* The window closes without a question: its unsaved changes were already asked about. */
void broome_window_files_confirm_close (BroomeWindow *window);

/* Parts of broome_window_files_init() in broome-window-files-recent.c: the Open button
 * first in the header bar, with a menu of the recent files Broome opens (updated as the list
 * changes); and the window as a drop target, the first file dropped being opened. */
void broome_window_files_add_open_button (BroomeWindow *window);
void broome_window_files_accept_drops (BroomeWindow *window);

/* For tests: the question or progress dialog on screen (or NULL), and the autosave. */
GtkDialog *broome_window_files_get_dialog (BroomeWindow *window);
BroomeAutosave *broome_window_files_get_autosave (BroomeWindow *window);

G_END_DECLS
