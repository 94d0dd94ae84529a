/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeAutosave and BroomeRecovery: recovery files, their metadata, their locks, and when
 * they are written and removed. */

#include "config.h"

#include "broome-autosave.h"

#include <errno.h>
#include <fcntl.h>
#include <glib/gi18n.h>
#include <glib/gstdio.h>
#include <sys/file.h>
#include <unistd.h>

#include "atomic-file.h"
#include "broome-preferences.h"
#include "io.h"

/* Each object's files are ID.broome (the document), ID.info (GKeyFile metadata) and ID.lock,
 * which its owner holds an flock() on while it lives: the kernel drops the lock when the
 * process dies, however it dies, so a lock that can be taken marks an orphan. */
#define INFO_GROUP "Recovery"
#define ID_PREFIX "recovery-"

struct _BroomeAutosave
{
  GObject parent_instance;

  /* owned */
  BroomeDocument *document;
  GSettings *settings;
  char *dir;
  char *id;
  char *path;
  char *info_path;
  char *lock_path;
  char *untitled_name;
  int lock_fd;

  guint interval; /* seconds */
  guint min_gap;  /* seconds */
  gboolean interval_fixed;
  guint tick_id;
  guint gap_id;
  guint idle_id;
  gint64 last_write; /* monotonic microseconds of the last write's start; 0: none yet */
  gboolean dirty;    /* changed since the last write started */
  /* Changed since the last step ended: an open group (a drag) has unsaved work that the
   * document's modified flag only shows once the group ends. */
  gboolean in_step;
  gboolean writing;
  gboolean again; /* a write was asked for while one ran */
  gboolean closed_main;

  /* Shared with the writer thread, under write_lock; the writer holds it while it writes, so
   * removing the files waits for a write in progress. */
  GMutex write_lock;
  guint generation; /* bumped on every removal: queued writes of older states are dropped */
  gboolean closed;
};

G_DEFINE_FINAL_TYPE (BroomeAutosave, broome_autosave, G_TYPE_OBJECT)

enum
{
  WRITTEN,
  N_SIGNALS
};

static guint signals[N_SIGNALS];

typedef struct
{
  BroomeAutosave *self; /* the task's source object holds the reference */
  BDocument *doc;
  char *original;
  char *title;
  guint generation;
} WriteJob;

static void
write_job_free (WriteJob *job)
{
  b_document_free (job->doc);
  g_free (job->original);
  g_free (job->title);
  g_free (job);
}

static char *
cache_dir (void)
{
  return g_build_filename (g_get_user_cache_dir (), "broome", NULL);
}

/* Removes NAME.* temporaries an interrupted atomic write left beside NAME. */
static void
remove_temporaries (const char *dir, const char *name)
{
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  g_autofree char *prefix = g_strconcat (name, ".", NULL);
  const char *entry;

  if (d == NULL)
    return;
  while ((entry = g_dir_read_name (d)) != NULL)
    if (g_str_has_prefix (entry, prefix) && strlen (entry) == strlen (prefix) + 6)
      {
        g_autofree char *p = g_build_filename (dir, entry, NULL);
        g_unlink (p);
      }
}

static void
remove_recovery_files (const char *dir, const char *path, const char *info_path)
{
  g_autofree char *base = g_path_get_basename (path);
  g_autofree char *info_base = g_path_get_basename (info_path);

  g_unlink (path);
  g_unlink (info_path);
  remove_temporaries (dir, base);
  remove_temporaries (dir, info_base);
}

static gboolean
write_info (const char *info_path, const char *original, const char *title, GError **error)
{
  g_autoptr (GKeyFile) info = g_key_file_new ();
  g_autoptr (GDateTime) now = g_date_time_new_now_local ();
  g_autofree char *iso = g_date_time_format_iso8601 (now);
  g_autofree char *data = NULL;
  gsize length;

  g_key_file_set_integer (info, INFO_GROUP, "Version", 1);
  if (original != NULL)
    g_key_file_set_string (info, INFO_GROUP, "File", original);
  g_key_file_set_string (info, INFO_GROUP, "Title", title);
  g_key_file_set_string (info, INFO_GROUP, "Saved", iso);
  g_key_file_set_int64 (info, INFO_GROUP, "Pid", getpid ());
  data = g_key_file_to_data (info, &length, NULL);
  return b_atomic_write (info_path, data, length, error);
}

/* The metadata first, then the document: whenever a document is there, so is what names its
 * file (the first write of the document is never without it). A crash between the two leaves
 * the previous document with this write's time, at most one write late. */
static void
write_thread (GTask *task, gpointer source, gpointer task_data, GCancellable *cancellable)
{
  BroomeAutosave *self = source;
  WriteJob *job = task_data;
  GError *error = NULL;
  gboolean ok = TRUE;

  g_mutex_lock (&self->write_lock);
  if (!self->closed && job->generation == self->generation)
    {
      g_mkdir_with_parents (self->dir, 0700);
      ok = write_info (self->info_path, job->original, job->title, &error)
           && b_io_save (job->doc, self->path, NULL, NULL, &error);
    }
  g_mutex_unlock (&self->write_lock);
  if (ok)
    g_task_return_boolean (task, TRUE);
  else
    g_task_return_error (task, error);
}

static WriteJob *
write_job_new (BroomeAutosave *self)
{
  WriteJob *job = g_new0 (WriteJob, 1);
  GFile *file = broome_document_get_file (self->document);

  job->self = self;
  job->doc = b_document_copy (broome_document_get_model (self->document));
  job->original = file != NULL ? g_file_get_path (file) : NULL;
  if (file != NULL || self->untitled_name == NULL)
    job->title = broome_document_dup_title (self->document);
  else
    job->title = g_strdup (self->untitled_name);
  g_mutex_lock (&self->write_lock);
  job->generation = self->generation;
  g_mutex_unlock (&self->write_lock);
  return job;
}

static void
remove_files (BroomeAutosave *self)
{
  g_mutex_lock (&self->write_lock);
  self->generation++;
  remove_recovery_files (self->dir, self->path, self->info_path);
  g_mutex_unlock (&self->write_lock);
  self->dirty = FALSE;
}

static gboolean
has_unsaved (BroomeAutosave *self)
{
  return !self->closed_main && self->document != NULL
         && (broome_document_get_modified (self->document) || self->in_step);
}

static void
write_done (GObject *source, GAsyncResult *result, gpointer user_data)
{
  BroomeAutosave *self = BROOME_AUTOSAVE (source);
  g_autoptr (GError) error = NULL;

  self->writing = FALSE;
  if (!g_task_propagate_boolean (G_TASK (result), &error))
    g_warning ("autosave: %s", error->message);
  /* Saved (or undone to the saved state) while the copy was being written. */
  if (!self->closed_main && !has_unsaved (self))
    remove_files (self);
  g_signal_emit (self, signals[WRITTEN], 0, error);
  if (self->again)
    {
      self->again = FALSE;
      broome_autosave_request (self);
    }
}

gboolean
broome_autosave_request (BroomeAutosave *self)
{
  g_autoptr (GTask) task = NULL;

  g_return_val_if_fail (BROOME_IS_AUTOSAVE (self), FALSE);

  if (!has_unsaved (self))
    return FALSE;
  if (self->writing)
    {
      self->again = TRUE;
      return TRUE;
    }
  self->writing = TRUE;
  self->dirty = FALSE;
  self->last_write = g_get_monotonic_time ();
  task = g_task_new (self, NULL, write_done, NULL);
  g_task_set_source_tag (task, broome_autosave_request);
  g_task_set_task_data (task, write_job_new (self), (GDestroyNotify)write_job_free);
  g_task_run_in_thread (task, write_thread);
  return TRUE;
}

gboolean
broome_autosave_write_now (BroomeAutosave *self, GError **error)
{
  g_autoptr (GTask) task = NULL;

  g_return_val_if_fail (BROOME_IS_AUTOSAVE (self), FALSE);

  if (!has_unsaved (self))
    return TRUE;
  self->dirty = FALSE;
  self->last_write = g_get_monotonic_time ();
  task = g_task_new (self, NULL, NULL, NULL);
  g_task_set_task_data (task, write_job_new (self), (GDestroyNotify)write_job_free);
  g_task_run_in_thread_sync (task, write_thread);
  return g_task_propagate_boolean (task, error);
}

static gboolean
on_idle_write (gpointer user_data)
{
  BroomeAutosave *self = user_data;

  self->idle_id = 0;
  broome_autosave_request (self);
  return G_SOURCE_REMOVE;
}

static gboolean
on_gap_over (gpointer user_data)
{
  BroomeAutosave *self = user_data;

  self->gap_id = 0;
  if (self->dirty)
    broome_autosave_request (self);
  return G_SOURCE_REMOVE;
}

static gboolean
on_tick (gpointer user_data)
{
  BroomeAutosave *self = user_data;

  if (self->dirty)
    broome_autosave_request (self);
  return G_SOURCE_CONTINUE;
}

static void
restart_timer (BroomeAutosave *self)
{
  g_clear_handle_id (&self->tick_id, g_source_remove);
  if (!self->closed_main)
    self->tick_id = g_timeout_add_seconds (MAX (self->interval, 1), on_tick, self);
}

/* A whole undo step ended: write now, or when the gap since the last write is over. */
static void
on_step_ended (BroomeAutosave *self)
{
  gint64 gap = (gint64)self->min_gap * G_USEC_PER_SEC;
  gint64 since = g_get_monotonic_time () - self->last_write;

  self->in_step = FALSE;
  if (!has_unsaved (self))
    {
      remove_files (self);
      return;
    }
  self->dirty = TRUE;
  if (self->last_write == 0 || since >= gap)
    {
      if (self->idle_id == 0)
        self->idle_id = g_idle_add (on_idle_write, self);
    }
  else if (self->gap_id == 0)
    self->gap_id = g_timeout_add ((guint)((gap - since) / 1000) + 1, on_gap_over, self);
}

static void
on_changed (BroomeAutosave *self)
{
  self->dirty = TRUE;
  self->in_step = TRUE;
}

/* Another document was loaded in: what was unsaved went with the old one (the window asked
 * first), and the "changed" that replacing emits is not an edit. */
static void
on_replaced (BroomeAutosave *self)
{
  self->in_step = FALSE;
  self->dirty = FALSE;
  if (!has_unsaved (self))
    remove_files (self);
}

static void
on_modified (BroomeAutosave *self)
{
  if (!has_unsaved (self))
    remove_files (self);
}

static void
on_interval_setting (GSettings *settings, const char *key, BroomeAutosave *self)
{
  if (self->interval_fixed)
    return;
  self->interval = (guint)g_settings_get_int (settings, "autosave-interval");
  restart_timer (self);
}

static void
broome_autosave_dispose (GObject *object)
{
  BroomeAutosave *self = BROOME_AUTOSAVE (object);

  broome_autosave_close (self);
  g_clear_object (&self->settings);
  G_OBJECT_CLASS (broome_autosave_parent_class)->dispose (object);
}

static void
broome_autosave_finalize (GObject *object)
{
  BroomeAutosave *self = BROOME_AUTOSAVE (object);

  g_free (self->dir);
  g_free (self->id);
  g_free (self->path);
  g_free (self->info_path);
  g_free (self->lock_path);
  g_free (self->untitled_name);
  g_mutex_clear (&self->write_lock);
  G_OBJECT_CLASS (broome_autosave_parent_class)->finalize (object);
}

static void
broome_autosave_class_init (BroomeAutosaveClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);

  object_class->dispose = broome_autosave_dispose;
  object_class->finalize = broome_autosave_finalize;

  /* written (GError or NULL): a write started by broome_autosave_request() ended. */
  signals[WRITTEN] = g_signal_new ("written", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL,
                                   NULL, NULL, G_TYPE_NONE, 1, G_TYPE_ERROR);
}

static void
broome_autosave_init (BroomeAutosave *self)
{
  g_autofree char *uuid = g_uuid_string_random ();
  g_autofree char *base = NULL;

  g_mutex_init (&self->write_lock);
  self->lock_fd = -1;
  self->dir = cache_dir ();
  self->id = g_strconcat (ID_PREFIX, uuid, NULL);
  base = g_strconcat (self->id, ".broome", NULL);
  self->path = g_build_filename (self->dir, base, NULL);
  g_free (base);
  base = g_strconcat (self->id, ".info", NULL);
  self->info_path = g_build_filename (self->dir, base, NULL);
  g_free (base);
  base = g_strconcat (self->id, ".lock", NULL);
  self->lock_path = g_build_filename (self->dir, base, NULL);
  self->interval = 30;
  self->min_gap = BROOME_AUTOSAVE_MIN_GAP;
}

BroomeAutosave *
broome_autosave_new (BroomeDocument *document)
{
  BroomeAutosave *self;

  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), NULL);

  self = g_object_new (BROOME_TYPE_AUTOSAVE, NULL);
  self->document = g_object_ref (document);
  g_signal_connect_object (document, "step-ended", G_CALLBACK (on_step_ended), self,
                           G_CONNECT_SWAPPED);
  g_signal_connect_object (document, "changed", G_CALLBACK (on_changed), self, G_CONNECT_SWAPPED);
  g_signal_connect_object (document, "notify::modified", G_CALLBACK (on_modified), self,
                           G_CONNECT_SWAPPED);
  g_signal_connect_object (document, "replaced", G_CALLBACK (on_replaced), self, G_CONNECT_SWAPPED);

  /* The lock comes first: it is what says these files have an owner. Without a cache folder
   * autosave still runs and reports its write errors. */
  g_mkdir_with_parents (self->dir, 0700);
  self->lock_fd = g_open (self->lock_path, O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (self->lock_fd >= 0 && flock (self->lock_fd, LOCK_EX | LOCK_NB) != 0)
    g_warning ("autosave: cannot lock %s: %s", self->lock_path, g_strerror (errno));

  self->settings = broome_preferences_get_settings ();
  if (self->settings != NULL)
    {
      g_object_ref (self->settings);
      self->interval = (guint)g_settings_get_int (self->settings, "autosave-interval");
      g_signal_connect_object (self->settings, "changed::autosave-interval",
                               G_CALLBACK (on_interval_setting), self, 0);
    }
  restart_timer (self);
  return self;
}

const char *
broome_autosave_get_path (BroomeAutosave *self)
{
  g_return_val_if_fail (BROOME_IS_AUTOSAVE (self), NULL);
  return self->path;
}

const char *
broome_autosave_get_info_path (BroomeAutosave *self)
{
  g_return_val_if_fail (BROOME_IS_AUTOSAVE (self), NULL);
  return self->info_path;
}

void
broome_autosave_set_untitled_name (BroomeAutosave *self, const char *name)
{
  g_return_if_fail (BROOME_IS_AUTOSAVE (self));
  g_free (self->untitled_name);
  self->untitled_name = g_strdup (name);
}

void
broome_autosave_set_interval (BroomeAutosave *self, guint seconds)
{
  g_return_if_fail (BROOME_IS_AUTOSAVE (self));
  g_return_if_fail (seconds > 0);
  self->interval_fixed = TRUE;
  self->interval = seconds;
  restart_timer (self);
}

void
broome_autosave_set_min_gap (BroomeAutosave *self, guint seconds)
{
  g_return_if_fail (BROOME_IS_AUTOSAVE (self));
  self->min_gap = seconds;
}

void
broome_autosave_close (BroomeAutosave *self)
{
  g_return_if_fail (BROOME_IS_AUTOSAVE (self));

  if (self->closed_main)
    return;
  self->closed_main = TRUE;
  g_clear_handle_id (&self->tick_id, g_source_remove);
  g_clear_handle_id (&self->gap_id, g_source_remove);
  g_clear_handle_id (&self->idle_id, g_source_remove);
  if (self->document != NULL)
    g_signal_handlers_disconnect_by_data (self->document, self);
  g_clear_object (&self->document);

  g_mutex_lock (&self->write_lock);
  self->closed = TRUE;
  self->generation++;
  remove_recovery_files (self->dir, self->path, self->info_path);
  g_mutex_unlock (&self->write_lock);

  if (self->lock_fd >= 0)
    {
      g_unlink (self->lock_path);
      close (self->lock_fd);
      self->lock_fd = -1;
    }
}

/* Recovery of orphans. */

struct _BroomeRecovery
{
  char *dir;
  char *id;
  char *path;
  char *info_path;
  char *lock_path;
  char *original;
  char *title;
  GDateTime *saved;
  int lock_fd;
};

void
broome_recovery_free (BroomeRecovery *recovery)
{
  if (recovery == NULL)
    return;
  if (recovery->lock_fd >= 0)
    close (recovery->lock_fd);
  g_free (recovery->dir);
  g_free (recovery->id);
  g_free (recovery->path);
  g_free (recovery->info_path);
  g_free (recovery->lock_path);
  g_free (recovery->original);
  g_free (recovery->title);
  g_clear_pointer (&recovery->saved, g_date_time_unref);
  g_free (recovery);
}

static int
compare_saved (gconstpointer a, gconstpointer b)
{
  const BroomeRecovery *ra = *(BroomeRecovery *const *)a;
  const BroomeRecovery *rb = *(BroomeRecovery *const *)b;
  return g_date_time_compare (ra->saved, rb->saved);
}

/* The metadata, where it can be read; the document's own time and a generic name otherwise
 * (metadata removed or damaged by hand: it is always written before the document). */
static void
read_info (BroomeRecovery *r)
{
  g_autoptr (GKeyFile) info = g_key_file_new ();
  g_autofree char *saved = NULL;

  if (g_key_file_load_from_file (info, r->info_path, G_KEY_FILE_NONE, NULL))
    {
      r->original = g_key_file_get_string (info, INFO_GROUP, "File", NULL);
      r->title = g_key_file_get_string (info, INFO_GROUP, "Title", NULL);
      saved = g_key_file_get_string (info, INFO_GROUP, "Saved", NULL);
      if (saved != NULL)
        r->saved = g_date_time_new_from_iso8601 (saved, NULL);
    }
  if (r->saved == NULL)
    {
      GStatBuf st;
      if (g_stat (r->path, &st) == 0)
        r->saved = g_date_time_new_from_unix_local (st.st_mtime);
      else
        r->saved = g_date_time_new_now_local ();
    }
  if (r->title == NULL)
    r->title = r->original != NULL ? g_path_get_basename (r->original) : g_strdup (_ ("Untitled"));
}

/* Takes the lock of id in dir; -1 when a live owner holds it. */
static int
take_lock (const char *lock_path)
{
  int fd = g_open (lock_path, O_RDWR | O_CREAT | O_CLOEXEC, 0600);

  if (fd < 0)
    return -1;
  if (flock (fd, LOCK_EX | LOCK_NB) != 0)
    {
      close (fd);
      return -1;
    }
  return fd;
}

GPtrArray *
broome_recovery_find (const char *dir)
{
  GPtrArray *found = g_ptr_array_new_with_free_func ((GDestroyNotify)broome_recovery_free);
  g_autofree char *folder = dir != NULL ? g_strdup (dir) : cache_dir ();
  g_autoptr (GDir) d = g_dir_open (folder, 0, NULL);
  const char *entry;

  if (d == NULL)
    return found;
  while ((entry = g_dir_read_name (d)) != NULL)
    {
      g_autofree char *id = NULL;
      g_autofree char *base = NULL;
      g_autofree char *lock_path = NULL;
      g_autofree char *path = NULL;
      BroomeRecovery *r;
      int fd;

      if (!g_str_has_prefix (entry, ID_PREFIX) || !g_str_has_suffix (entry, ".lock"))
        continue;
      id = g_strndup (entry, strlen (entry) - strlen (".lock"));
      lock_path = g_build_filename (folder, entry, NULL);
      fd = take_lock (lock_path);
      if (fd < 0)
        continue;
      base = g_strconcat (id, ".broome", NULL);
      path = g_build_filename (folder, base, NULL);
      if (!g_file_test (path, G_FILE_TEST_IS_REGULAR))
        {
          /* An owner that died before it had anything to save. */
          g_autofree char *info_base = g_strconcat (id, ".info", NULL);
          g_autofree char *info_path = g_build_filename (folder, info_base, NULL);
          remove_recovery_files (folder, path, info_path);
          g_unlink (lock_path);
          close (fd);
          continue;
        }
      r = g_new0 (BroomeRecovery, 1);
      r->dir = g_strdup (folder);
      r->id = g_steal_pointer (&id);
      r->path = g_steal_pointer (&path);
      g_free (base);
      base = g_strconcat (r->id, ".info", NULL);
      r->info_path = g_build_filename (folder, base, NULL);
      r->lock_path = g_steal_pointer (&lock_path);
      r->lock_fd = fd;
      read_info (r);
      g_ptr_array_add (found, r);
    }
  g_ptr_array_sort (found, compare_saved);
  return found;
}

const char *
broome_recovery_get_path (BroomeRecovery *recovery)
{
  g_return_val_if_fail (recovery != NULL, NULL);
  return recovery->path;
}

const char *
broome_recovery_get_original (BroomeRecovery *recovery)
{
  g_return_val_if_fail (recovery != NULL, NULL);
  return recovery->original;
}

const char *
broome_recovery_get_title (BroomeRecovery *recovery)
{
  g_return_val_if_fail (recovery != NULL, NULL);
  return recovery->title;
}

GDateTime *
broome_recovery_get_saved (BroomeRecovery *recovery)
{
  g_return_val_if_fail (recovery != NULL, NULL);
  return recovery->saved;
}

BDocument *
broome_recovery_load (BroomeRecovery *recovery, GError **error)
{
  g_return_val_if_fail (recovery != NULL, NULL);
  return b_io_load (recovery->path, error);
}

void
broome_recovery_discard (BroomeRecovery *recovery)
{
  g_return_if_fail (recovery != NULL);

  remove_recovery_files (recovery->dir, recovery->path, recovery->info_path);
  if (recovery->lock_fd >= 0)
    {
      g_unlink (recovery->lock_path);
      close (recovery->lock_fd);
      recovery->lock_fd = -1;
    }
}
