/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The window's file actions, the unsaved-changes question, loading in a thread, saving,
 * and closing; the Open button, recent files and drops are in broome-window-files-recent.c. */

#include "config.h"

#include <glib/gi18n.h>
#include <string.h>

#include "broome-export-dialog.h"
#include "broome-file-chooser.h"
#include "broome-preferences.h"
#include "broome-window-files.h"
#include "io.h"

/* A load that takes longer than this shows a progress dialog with Cancel. */
#define PROGRESS_DELAY_MS 300

typedef struct
{
  BroomeWindow *window; /* borrowed: the state lives as long as the window */
  BroomeAutosave *autosave;
  GtkFileChooserNative *chooser;
  GtkDialog *question;
  GtkDialog *progress;
  GtkProgressBar *progress_bar;
  GCancellable *load_cancellable;
  guint progress_delay_id;
  guint pulse_id;
  gboolean close_confirmed;
} Files;

#define FILES_KEY "broome-window-files"

static Files *
files_of (BroomeWindow *window)
{
  Files *files = g_object_get_data (G_OBJECT (window), FILES_KEY);
  g_assert (files != NULL);
  return files;
}

static BroomeDocument *
document_of (BroomeWindow *window)
{
  return broome_window_get_document (window);
}

static void
add_recent (GFile *file)
{
  g_autofree char *uri = g_file_get_uri (file);
  gtk_recent_manager_add_item (gtk_recent_manager_get_default (), uri);
}

/* The unsaved-changes question */

typedef struct
{
  BroomeWindow *window;
  BroomeProceedFunc func;
  gpointer user_data;
} Ask;

static void save_as (BroomeWindow *window, BroomeProceedFunc then, gpointer user_data);

static void
ask_finish (Ask *ask, gboolean proceed)
{
  ask->func (ask->window, proceed, ask->user_data);
  g_object_unref (ask->window);
  g_free (ask);
}

static void
after_save_as (BroomeWindow *window, gboolean saved, gpointer user_data)
{
  ask_finish (user_data, saved);
}

static void
on_question_response (GtkDialog *dialog, int response, Ask *ask)
{
  Files *files = files_of (ask->window);

  files->question = NULL;
  gtk_widget_destroy (GTK_WIDGET (dialog));
  if (response == GTK_RESPONSE_REJECT)
    ask_finish (ask, TRUE);
  else if (response != GTK_RESPONSE_ACCEPT)
    ask_finish (ask, FALSE);
  else if (broome_window_files_needs_save_as (ask->window))
    save_as (ask->window, after_save_as, ask);
  else
    ask_finish (ask, broome_window_files_save_to (
                         ask->window, broome_document_get_file (document_of (ask->window)), NULL));
}

void
broome_window_files_ask_unsaved (BroomeWindow *window, BroomeAskReason reason,
                                 BroomeProceedFunc func, gpointer user_data)
{
  Files *files;
  g_autofree char *name = NULL;
  g_autofree char *primary = NULL;
  GtkWidget *dialog;
  GtkWidget *discard;
  Ask *ask;

  g_return_if_fail (BROOME_IS_WINDOW (window));
  g_return_if_fail (func != NULL);

  files = files_of (window);
  if (!broome_document_get_modified (document_of (window)))
    {
      func (window, TRUE, user_data);
      return;
    }
  if (files->question != NULL)
    {
      /* One question at a time; a second request is a no. */
      gtk_window_present (GTK_WINDOW (files->question));
      func (window, FALSE, user_data);
      return;
    }

  /* The name the window shows ("Demo scene" for the demo). */
  if (broome_document_get_file (document_of (window)) == NULL
      && broome_window_get_untitled_name (window) != NULL)
    name = g_strdup (broome_window_get_untitled_name (window));
  else
    name = broome_document_dup_title (document_of (window));
  switch (reason)
    {
    case BROOME_ASK_QUIT:
      primary = g_strdup_printf (_ ("Save changes to “%s” before quitting?"), name);
      break;
    case BROOME_ASK_OPEN:
      primary = g_strdup_printf (_ ("Save changes to “%s” before opening another file?"), name);
      break;
    case BROOME_ASK_CLOSE:
    default:
      primary = g_strdup_printf (_ ("Save changes to “%s” before closing?"), name);
      break;
    }
  dialog = gtk_message_dialog_new (GTK_WINDOW (window),
                                   GTK_DIALOG_MODAL | GTK_DIALOG_DESTROY_WITH_PARENT,
                                   GTK_MESSAGE_QUESTION, GTK_BUTTONS_NONE, "%s", primary);
  gtk_message_dialog_format_secondary_text (
      GTK_MESSAGE_DIALOG (dialog), "%s",
      _ ("If you don’t save, the changes since the last save will be lost."));
  gtk_dialog_add_button (GTK_DIALOG (dialog), _ ("_Cancel"), GTK_RESPONSE_CANCEL);
  discard = gtk_dialog_add_button (GTK_DIALOG (dialog), _ ("_Discard"), GTK_RESPONSE_REJECT);
  gtk_style_context_add_class (gtk_widget_get_style_context (discard), "destructive-action");
  gtk_dialog_add_button (GTK_DIALOG (dialog), _ ("_Save"), GTK_RESPONSE_ACCEPT);
  gtk_dialog_set_default_response (GTK_DIALOG (dialog), GTK_RESPONSE_ACCEPT);

  ask = g_new0 (Ask, 1);
  ask->window = g_object_ref (window);
  ask->func = func;
  ask->user_data = user_data;
  files->question = GTK_DIALOG (dialog);
  g_signal_connect (dialog, "response", G_CALLBACK (on_question_response), ask);
  gtk_window_present (GTK_WINDOW (dialog));
}

/* Saving */

gboolean
broome_window_files_needs_save_as (BroomeWindow *window)
{
  GFile *file;
  g_autofree char *path = NULL;

  g_return_val_if_fail (BROOME_IS_WINDOW (window), TRUE);

  file = broome_document_get_file (document_of (window));
  path = file != NULL ? g_file_get_path (file) : NULL;
  return path == NULL || b_format_from_path (path) != B_FORMAT_BROOME;
}

gboolean
broome_window_files_save_to (BroomeWindow *window, GFile *file, GError **error)
{
  BroomeDocument *document;
  g_autofree char *path = NULL;
  g_autoptr (GError) local = NULL;

  g_return_val_if_fail (BROOME_IS_WINDOW (window), FALSE);
  g_return_val_if_fail (G_IS_FILE (file), FALSE);

  document = document_of (window);
  path = g_file_get_path (file);
  if (path == NULL)
    {
      g_autofree char *uri = g_file_get_uri (file);
      g_set_error (&local, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED,
                   _ ("%s: only local files can be written"), uri);
    }
  else if (b_format_from_path (path) != B_FORMAT_BROOME)
    g_set_error (&local, B_IO_ERROR, B_IO_ERROR_FORMAT,
                 _ ("%s: Save writes .broome documents; use Export for other formats"), path);
  else if (b_io_save (broome_document_get_model (document), path, NULL, NULL, &local))
    {
      broome_document_set_file (document, file);
      broome_document_mark_saved (document);
      broome_window_set_is_demo (window, FALSE);
      broome_window_hide_message (window);
      add_recent (file);
      return TRUE;
    }
  broome_window_show_message (window, GTK_MESSAGE_ERROR, local->message);
  g_propagate_error (error, g_steal_pointer (&local));
  return FALSE;
}

typedef struct
{
  BroomeWindow *window;
  BroomeProceedFunc then;
  gpointer user_data;
} SaveAs;

/* A name typed without the extension gets it; replacing a file of that name is asked first,
 * since the chooser only asked about the name as typed. */
static GFile *
with_broome_extension (GtkWindow *parent, GFile *file)
{
  g_autofree char *path = g_file_get_path (file);
  g_autofree char *fixed = NULL;
  g_autoptr (GFile) result = NULL;
  GtkWidget *dialog;
  int response;

  if (path == NULL || b_format_from_path (path) == B_FORMAT_BROOME)
    return g_object_ref (file);
  fixed = g_strconcat (path, ".broome", NULL);
  result = g_file_new_for_path (fixed);
  if (!g_file_test (fixed, G_FILE_TEST_EXISTS))
    return g_steal_pointer (&result);
  dialog = gtk_message_dialog_new (parent, GTK_DIALOG_MODAL, GTK_MESSAGE_QUESTION, GTK_BUTTONS_NONE,
                                   _ ("Replace “%s”?"), g_file_peek_path (result));
  gtk_message_dialog_format_secondary_text (GTK_MESSAGE_DIALOG (dialog), "%s",
                                            _ ("A file with this name already exists."));
  gtk_dialog_add_buttons (GTK_DIALOG (dialog), _ ("_Cancel"), GTK_RESPONSE_CANCEL, _ ("_Replace"),
                          GTK_RESPONSE_ACCEPT, NULL);
  response = gtk_dialog_run (GTK_DIALOG (dialog));
  gtk_widget_destroy (dialog);
  return response == GTK_RESPONSE_ACCEPT ? g_steal_pointer (&result) : NULL;
}

static void
on_save_as_response (GtkNativeDialog *chooser, int response, SaveAs *job)
{
  Files *files = files_of (job->window);
  gboolean saved = FALSE;

  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) chosen = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (chooser));
      g_autoptr (GFile) file = with_broome_extension (GTK_WINDOW (job->window), chosen);
      saved = file != NULL && broome_window_files_save_to (job->window, file, NULL);
    }
  broome_file_chooser_release (&files->chooser);
  if (job->then != NULL)
    job->then (job->window, saved, job->user_data);
  g_object_unref (job->window);
  g_free (job);
}

static GtkFileFilter *
filter_new (const char *name, const char *const *patterns)
{
  GtkFileFilter *filter = gtk_file_filter_new ();

  gtk_file_filter_set_name (filter, name);
  for (guint i = 0; patterns[i] != NULL; i++)
    gtk_file_filter_add_pattern (filter, patterns[i]);
  return filter;
}

static const char *const broome_patterns[] = { "*.broome", NULL };
static const char *const import_patterns[] = { "*.bvh", "*.gltf", "*.glb", NULL };
static const char *const all_patterns[] = { "*.broome", "*.bvh", "*.gltf", "*.glb", NULL };

static void
save_as (BroomeWindow *window, BroomeProceedFunc then, gpointer user_data)
{
  Files *files = files_of (window);
  GFile *file = broome_document_get_file (document_of (window));
  g_autofree char *name = NULL;
  SaveAs *job;

  if (files->chooser != NULL)
    {
      if (then != NULL)
        then (window, FALSE, user_data);
      return;
    }
  /* A document imported from walk.bvh is offered walk.broome beside it. */
  if (file != NULL)
    {
      g_autofree char *base = g_file_get_basename (file);
      char *dot = strrchr (base, '.');
      g_autoptr (GFile) folder = g_file_get_parent (file);

      if (dot != NULL && dot != base)
        *dot = '\0';
      name = g_strconcat (base, ".broome", NULL);
      files->chooser
          = gtk_file_chooser_native_new (_ ("Save As"), GTK_WINDOW (window),
                                         GTK_FILE_CHOOSER_ACTION_SAVE, _ ("_Save"), _ ("_Cancel"));
      if (folder != NULL)
        gtk_file_chooser_set_current_folder_file (GTK_FILE_CHOOSER (files->chooser), folder, NULL);
    }
  else
    {
      /* TRANSLATORS: the file name offered for a document never saved */
      name = g_strdup (_ ("Untitled.broome"));
      files->chooser
          = gtk_file_chooser_native_new (_ ("Save As"), GTK_WINDOW (window),
                                         GTK_FILE_CHOOSER_ACTION_SAVE, _ ("_Save"), _ ("_Cancel"));
    }
  gtk_native_dialog_set_modal (GTK_NATIVE_DIALOG (files->chooser), TRUE);
  gtk_file_chooser_set_do_overwrite_confirmation (GTK_FILE_CHOOSER (files->chooser), TRUE);
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (files->chooser),
                               filter_new (_ ("Broome animations"), broome_patterns));
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (files->chooser), name);

  job = g_new0 (SaveAs, 1);
  job->window = g_object_ref (window);
  job->then = then;
  job->user_data = user_data;
  g_signal_connect (files->chooser, "response", G_CALLBACK (on_save_as_response), job);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (files->chooser));
}

void
broome_window_files_save (BroomeWindow *window)
{
  g_return_if_fail (BROOME_IS_WINDOW (window));

  if (broome_window_files_needs_save_as (window))
    save_as (window, NULL, NULL);
  else
    broome_window_files_save_to (window, broome_document_get_file (document_of (window)), NULL);
}

/* Loading */

static void
stop_progress (Files *files)
{
  g_clear_handle_id (&files->progress_delay_id, g_source_remove);
  g_clear_handle_id (&files->pulse_id, g_source_remove);
  if (files->progress != NULL)
    {
      gtk_widget_destroy (GTK_WIDGET (files->progress));
      files->progress = NULL;
      files->progress_bar = NULL;
    }
}

static void
load_thread (GTask *task, gpointer source, gpointer task_data, GCancellable *cancellable)
{
  GFile *file = task_data;
  g_autofree char *path = g_file_get_path (file);
  g_autoptr (GString) warnings = g_string_new (NULL);
  GError *error = NULL;
  BDocument *doc;

  if (path == NULL)
    {
      g_autofree char *uri = g_file_get_uri (file);
      g_task_return_new_error (task, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED,
                               _ ("%s: only local files can be opened"), uri);
      return;
    }
  doc = b_io_load_with_warnings (path, warnings, &error);
  if (doc == NULL)
    {
      g_task_return_error (task, error);
      return;
    }
  /* The loader's warnings (normalised quaternions...) travel with the task. */
  g_object_set_data_full (G_OBJECT (task), "warnings",
                          g_string_free (g_steal_pointer (&warnings), FALSE), g_free);
  g_task_return_pointer (task, doc, (GDestroyNotify)b_document_free);
}

static void
load_done (GObject *source, GAsyncResult *result, gpointer user_data)
{
  BroomeWindow *window = BROOME_WINDOW (source);
  Files *files = files_of (window);
  GFile *file = g_task_get_task_data (G_TASK (result));
  g_autoptr (GError) error = NULL;
  BDocument *doc;
  const char *warnings;

  stop_progress (files);
  g_clear_object (&files->load_cancellable);
  doc = g_task_propagate_pointer (G_TASK (result), &error);
  if (doc == NULL)
    {
      /* Cancelled by the user: nothing to say, nothing changed. */
      if (!g_error_matches (error, G_IO_ERROR, G_IO_ERROR_CANCELLED))
        broome_window_show_message (window, GTK_MESSAGE_ERROR, error->message);
      return;
    }
  broome_document_replace (document_of (window), doc, file);
  broome_window_set_is_demo (window, FALSE);
  broome_window_hide_message (window);
  warnings = g_object_get_data (G_OBJECT (result), "warnings");
  if (warnings != NULL && *warnings != '\0')
    {
      g_autofree char *text = g_strstrip (g_strdup (warnings));
      broome_window_show_message (window, GTK_MESSAGE_WARNING, text);
    }
  add_recent (file);
}

static void
on_progress_response (GtkDialog *dialog, int response, Files *files)
{
  if (files->load_cancellable != NULL)
    g_cancellable_cancel (files->load_cancellable);
}

static gboolean
on_pulse (gpointer user_data)
{
  Files *files = user_data;
  gtk_progress_bar_pulse (files->progress_bar);
  return G_SOURCE_CONTINUE;
}

/* Loaders report no progress, so the bar pulses; Cancel stops waiting at once, and the
 * thread's result is dropped when it ends. */
static gboolean
show_progress (gpointer user_data)
{
  Files *files = user_data;
  GtkWidget *dialog;
  GtkWidget *box;
  GtkWidget *label;
  GtkWidget *bar;
  const char *name = g_object_get_data (G_OBJECT (files->load_cancellable), "name");
  g_autofree char *text = g_strdup_printf (_ ("Opening “%s”…"), name);

  files->progress_delay_id = 0;
  dialog = g_object_new (GTK_TYPE_DIALOG, "transient-for", files->window, "modal", TRUE, "title",
                         _ ("Opening"), "resizable", FALSE, "use-header-bar", FALSE, NULL);
  gtk_dialog_add_button (GTK_DIALOG (dialog), _ ("_Cancel"), GTK_RESPONSE_CANCEL);
  box = gtk_dialog_get_content_area (GTK_DIALOG (dialog));
  gtk_container_set_border_width (GTK_CONTAINER (box), 18);
  gtk_box_set_spacing (GTK_BOX (box), 12);
  label = gtk_label_new (text);
  gtk_label_set_xalign (GTK_LABEL (label), 0);
  bar = gtk_progress_bar_new ();
  gtk_widget_set_size_request (bar, 320, -1);
  gtk_container_add (GTK_CONTAINER (box), label);
  gtk_container_add (GTK_CONTAINER (box), bar);
  gtk_widget_show_all (box);
  files->progress = GTK_DIALOG (dialog);
  files->progress_bar = GTK_PROGRESS_BAR (bar);
  g_signal_connect (dialog, "response", G_CALLBACK (on_progress_response), files);
  files->pulse_id = g_timeout_add (100, on_pulse, files);
  gtk_window_present (GTK_WINDOW (dialog));
  return G_SOURCE_REMOVE;
}

static void
start_load (BroomeWindow *window, GFile *file)
{
  Files *files = files_of (window);
  g_autoptr (GTask) task = NULL;

  files->load_cancellable = g_cancellable_new ();
  g_object_set_data_full (G_OBJECT (files->load_cancellable), "name", g_file_get_basename (file),
                          g_free);
  task = g_task_new (window, files->load_cancellable, load_done, NULL);
  g_task_set_source_tag (task, start_load);
  g_task_set_task_data (task, g_object_ref (file), g_object_unref);
  g_task_set_return_on_cancel (task, TRUE);
  files->progress_delay_id = g_timeout_add (PROGRESS_DELAY_MS, show_progress, files);
  g_task_run_in_thread (task, load_thread);
}

static void
after_open_question (BroomeWindow *window, gboolean proceed, gpointer user_data)
{
  g_autoptr (GFile) file = user_data;

  if (proceed && !broome_window_files_is_loading (window))
    start_load (window, file);
}

void
broome_window_files_open (BroomeWindow *window, GFile *file)
{
  g_return_if_fail (BROOME_IS_WINDOW (window));
  g_return_if_fail (G_IS_FILE (file));

  if (broome_window_files_is_loading (window))
    return;
  broome_window_files_ask_unsaved (window, BROOME_ASK_OPEN, after_open_question,
                                   g_object_ref (file));
}

gboolean
broome_window_files_is_loading (BroomeWindow *window)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (window), FALSE);
  return files_of (window)->load_cancellable != NULL;
}

void
broome_window_files_cancel_load (BroomeWindow *window)
{
  Files *files;

  g_return_if_fail (BROOME_IS_WINDOW (window));
  files = files_of (window);
  if (files->load_cancellable != NULL)
    g_cancellable_cancel (files->load_cancellable);
}

/* The choosers */

static void
on_open_response (GtkNativeDialog *chooser, int response, BroomeWindow *window)
{
  Files *files = files_of (window);

  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (chooser));
      broome_window_files_open (window, file);
    }
  broome_file_chooser_release (&files->chooser);
}

static void
choose_file_to_open (BroomeWindow *window, gboolean import)
{
  Files *files = files_of (window);
  GFile *current = broome_document_get_file (document_of (window));
  GtkFileChooser *chooser;

  if (files->chooser != NULL)
    return;
  files->chooser = gtk_file_chooser_native_new (
      import ? _ ("Import Animation") : _ ("Open"), GTK_WINDOW (window),
      GTK_FILE_CHOOSER_ACTION_OPEN, import ? _ ("_Import") : _ ("_Open"), _ ("_Cancel"));
  chooser = GTK_FILE_CHOOSER (files->chooser);
  gtk_native_dialog_set_modal (GTK_NATIVE_DIALOG (files->chooser), TRUE);
  if (import)
    {
      static const char *const bvh[] = { "*.bvh", NULL };
      static const char *const gltf[] = { "*.gltf", "*.glb", NULL };
      gtk_file_chooser_add_filter (chooser,
                                   filter_new (_ ("Animations (BVH, glTF)"), import_patterns));
      gtk_file_chooser_add_filter (chooser, filter_new (_ ("BVH motion capture"), bvh));
      gtk_file_chooser_add_filter (chooser, filter_new (_ ("glTF 2.0 (.gltf, .glb)"), gltf));
    }
  else
    {
      gtk_file_chooser_add_filter (chooser, filter_new (_ ("Broome animations"), broome_patterns));
      gtk_file_chooser_add_filter (chooser,
                                   filter_new (_ ("Every file Broome opens"), all_patterns));
    }
  if (current != NULL)
    {
      g_autoptr (GFile) folder = g_file_get_parent (current);
      if (folder != NULL)
        gtk_file_chooser_set_current_folder_file (chooser, folder, NULL);
    }
  g_signal_connect (files->chooser, "response", G_CALLBACK (on_open_response), window);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (files->chooser));
}

/* Actions */

static void
open_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  choose_file_to_open (user_data, FALSE);
}

static void
import_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  choose_file_to_open (user_data, TRUE);
}

static void
open_recent_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  g_autoptr (GFile) file = g_file_new_for_uri (g_variant_get_string (param, NULL));
  broome_window_files_open (user_data, file);
}

static void
save_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  broome_window_files_save (user_data);
}

static void
save_as_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  save_as (user_data, NULL, NULL);
}

static void
export_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  BroomeWindow *window = user_data;
  GtkWidget *dialog = broome_export_dialog_new (GTK_WINDOW (window), document_of (window));
  gtk_window_present (GTK_WINDOW (dialog));
}

static void
close_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  gtk_window_close (GTK_WINDOW (user_data));
}

static const GActionEntry file_entries[] = {
  { "open", open_activated },       { "open-recent", open_recent_activated, "s" },
  { "import", import_activated },   { "save", save_activated },
  { "save-as", save_as_activated }, { "export", export_activated },
  { "close", close_activated },
};

/* Closing */

static void
after_close_question (BroomeWindow *window, gboolean proceed, gpointer user_data)
{
  if (!proceed)
    return;
  files_of (window)->close_confirmed = TRUE;
  gtk_window_close (GTK_WINDOW (window));
}

static gboolean
on_delete_event (GtkWidget *widget, GdkEvent *event, gpointer user_data)
{
  BroomeWindow *window = BROOME_WINDOW (widget);
  Files *files = files_of (window);

  if (files->close_confirmed || !broome_document_get_modified (document_of (window)))
    return GDK_EVENT_PROPAGATE;
  broome_window_files_ask_unsaved (window, BROOME_ASK_CLOSE, after_close_question, NULL);
  return GDK_EVENT_STOP;
}

/* A window that goes (closed, or quitting) leaves no recovery file: its work was saved or
 * discarded by the user's answer. */
static void
on_destroy (GtkWidget *widget, gpointer user_data)
{
  Files *files = user_data;

  stop_progress (files);
  if (files->question != NULL)
    gtk_dialog_response (files->question, GTK_RESPONSE_CANCEL);
  if (files->load_cancellable != NULL)
    g_cancellable_cancel (files->load_cancellable);
  broome_file_chooser_release (&files->chooser);
  broome_autosave_close (files->autosave);
}

static void
on_title_changed (GtkWindow *window, GParamSpec *pspec, Files *files)
{
  broome_autosave_set_untitled_name (files->autosave,
                                     broome_window_get_untitled_name (BROOME_WINDOW (window)));
}

static void
files_free (Files *files)
{
  g_clear_object (&files->load_cancellable);
  g_clear_object (&files->autosave);
  g_free (files);
}

void
broome_window_files_init (BroomeWindow *window)
{
  Files *files;

  g_return_if_fail (BROOME_IS_WINDOW (window));
  g_return_if_fail (g_object_get_data (G_OBJECT (window), FILES_KEY) == NULL);

  files = g_new0 (Files, 1);
  files->window = window;
  files->autosave = broome_autosave_new (document_of (window));
  g_object_set_data_full (G_OBJECT (window), FILES_KEY, files, (GDestroyNotify)files_free);

  g_action_map_add_action_entries (G_ACTION_MAP (window), file_entries, G_N_ELEMENTS (file_entries),
                                   window);
  broome_window_files_add_open_button (window);
  broome_window_files_accept_drops (window);
  g_signal_connect (window, "delete-event", G_CALLBACK (on_delete_event), NULL);
  g_signal_connect (window, "destroy", G_CALLBACK (on_destroy), files);
  /* The title follows the untitled name ("Demo scene"), which the recovery file records. */
  g_signal_connect (window, "notify::title", G_CALLBACK (on_title_changed), files);
  on_title_changed (GTK_WINDOW (window), NULL, files);
  broome_preferences_track_window (GTK_WINDOW (window));
}

GtkDialog *
broome_window_files_get_dialog (BroomeWindow *window)
{
  Files *files;

  g_return_val_if_fail (BROOME_IS_WINDOW (window), NULL);
  files = files_of (window);
  return files->question != NULL ? files->question : files->progress;
}

BroomeAutosave *
broome_window_files_get_autosave (BroomeWindow *window)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (window), NULL);
  return files_of (window)->autosave;
}

void
broome_window_files_confirm_close (BroomeWindow *window)
{
  g_return_if_fail (BROOME_IS_WINDOW (window));
  files_of (window)->close_confirmed = TRUE;
}
