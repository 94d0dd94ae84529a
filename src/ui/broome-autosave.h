/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeAutosave: keeps a recovery copy of one document's unsaved work in the user's cache
 * folder (g_get_user_cache_dir()/broome/), and BroomeRecovery: the copies a killed process
 * left behind, for the next start to offer back. */
#pragma once

#include <gio/gio.h>

#include "broome-document.h"

G_BEGIN_DECLS

#define BROOME_TYPE_AUTOSAVE (broome_autosave_get_type ())
G_DECLARE_FINAL_TYPE (BroomeAutosave, broome_autosave, BROOME, AUTOSAVE, GObject)

/* Seconds between two writes caused by edits (the end of each undo step); the periodic write
 * follows the "autosave-interval" setting. */
#define BROOME_AUTOSAVE_MIN_GAP 5

/* Watches document (a reference is taken): while it has unsaved changes they are written, with
 * the atomic write of Save, every "autosave-interval" seconds and at the end of an undo step
 * (at most once per BROOME_AUTOSAVE_MIN_GAP seconds); once nothing is unsaved (saved, or
 * undone to the saved state) the recovery files are removed. Each object has files of its
 * own, locked while it lives, so other windows and instances never take them for orphans. */
BroomeAutosave *broome_autosave_new (BroomeDocument *document);

/* The recovery document (.broome) and its metadata (GKeyFile: original file, title, time). */
const char *broome_autosave_get_path (BroomeAutosave *self);
const char *broome_autosave_get_info_path (BroomeAutosave *self);
/* What the metadata calls a document without a file ("Demo scene"); NULL: "Untitled". */
void broome_autosave_set_untitled_name (BroomeAutosave *self, const char *name);
/* Seconds of the periodic write and the gap between edit-driven writes; tests shorten them.
 * 0 for the gap writes at every step end. Changing the interval stops following the setting. */
void broome_autosave_set_interval (BroomeAutosave *self, guint seconds);
void broome_autosave_set_min_gap (BroomeAutosave *self, guint seconds);
/* Starts a write of the unsaved state now (in a worker thread, on a copy). FALSE when there
 * is nothing unsaved. "written" (a GError or NULL) is emitted when the write ends. */
gboolean broome_autosave_request (BroomeAutosave *self);
/* Writes synchronously; TRUE also when there is nothing unsaved (nothing is written then). */
gboolean broome_autosave_write_now (BroomeAutosave *self, GError **error);
/* The window closes or the user discarded the work: waits for a write in progress, removes
 * the files and stops watching. */
void broome_autosave_close (BroomeAutosave *self);

/* Unsaved work of a process that ended without removing it. */
typedef struct _BroomeRecovery BroomeRecovery;

/* Recovery files in dir (NULL: the cache folder) whose owner is gone, oldest first; each is
 * locked until freed, so two instances never offer the same one. */
GPtrArray *broome_recovery_find (const char *dir);
void broome_recovery_free (BroomeRecovery *recovery);
const char *broome_recovery_get_path (BroomeRecovery *recovery);
/* The file the work belongs to, or NULL for a document never saved. */
const char *broome_recovery_get_original (BroomeRecovery *recovery);
/* What the window showed as its name ("walk.broome", "Demo scene"). */
const char *broome_recovery_get_title (BroomeRecovery *recovery);
/* When the copy was written (local time). */
GDateTime *broome_recovery_get_saved (BroomeRecovery *recovery);
BDocument *broome_recovery_load (BroomeRecovery *recovery, GError **error);
/* Removes the files. */
void broome_recovery_discard (BroomeRecovery *recovery);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BroomeRecovery, broome_recovery_free)

G_END_DECLS
