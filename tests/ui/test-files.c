/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The window's file work under X: a failed open or import leaves the document and its undo
 * history untouched and shows the located error; open, edit, the title's marker, save; an
 * import saves only through Save As; the close and quit questions; a cancelled load; the
 * export dialog's report, progress and Cancel (no file left); the Preferences window edits
 * every key; new windows take the default order, key rate and saved size. Skipped without an
 * X display (OpenGL is not needed). */

#include "config.h"

#include <glib/gstdio.h>
#include <gtk/gtk.h>
#include <string.h>

#include "broome-application.h"
#include "broome-export-dialog.h"
#include "broome-preferences.h"
#include "broome-window-files.h"
#include "io.h"
#include "test-ui-common.h"

static BroomeApplication *app;
static char *tmp_dir;

static BroomeWindow *
window_on (BDocument *doc, GFile *file)
{
  g_autoptr (BroomeDocument) document = broome_document_new (doc, file);
  BroomeWindow *window = broome_window_new (GTK_APPLICATION (app), document);

  /* Right of where the other GUI tests put their windows (0, 0, about 1290 wide): showing and
   * destroying windows over theirs would send them exposes, and redraws they do not expect. */
  gtk_window_move (GTK_WINDOW (window), 1300, 0);
  gtk_widget_show (GTK_WIDGET (window));
  test_drain (1);
  return window;
}

static char *
tmp_path (const char *name)
{
  return g_build_filename (tmp_dir, name, NULL);
}

static GFile *
shared_file (const char *relative)
{
  const char *root = g_getenv ("BROOME_SHARED_DATA");
  g_autofree char *path = g_build_filename (root != NULL ? root : "../shared/data", relative, NULL);
  return g_file_new_for_path (path);
}

static gboolean
not_loading (gpointer window)
{
  return !broome_window_files_is_loading (window);
}

static gboolean
has_dialog (gpointer window)
{
  return broome_window_files_get_dialog (window) != NULL;
}

static void
respond (BroomeWindow *window, int response)
{
  GtkDialog *dialog;

  g_assert_true (test_wait_for (has_dialog, window));
  dialog = broome_window_files_get_dialog (window);
  g_assert_true (GTK_IS_MESSAGE_DIALOG (dialog));
  gtk_dialog_response (dialog, response);
  test_drain (1);
}

static const char *
title_of (BroomeWindow *window)
{
  return gtk_header_bar_get_title (broome_window_get_header_bar (window));
}

static void
destroy_discarding (BroomeWindow *window)
{
  broome_window_files_confirm_close (window);
  gtk_widget_destroy (GTK_WIDGET (window));
  test_drain (1);
}

static GtkWidget *
find_recent_button (GtkWidget *widget)
{
  if (GTK_IS_MENU_BUTTON (widget)
      && g_strcmp0 (gtk_widget_get_tooltip_text (widget), "Recent files") == 0)
    return widget;
  if (GTK_IS_CONTAINER (widget))
    {
      g_autoptr (GList) children = gtk_container_get_children (GTK_CONTAINER (widget));
      for (GList *l = children; l != NULL; l = l->next)
        {
          GtkWidget *found = find_recent_button (l->data);
          if (found != NULL)
            return found;
        }
    }
  return NULL;
}

typedef struct
{
  GMenuModel *menu;
  const char *uri;
} RecentWait;

static gboolean
recent_lists (gpointer data)
{
  RecentWait *w = data;

  for (int i = 0; i < g_menu_model_get_n_items (w->menu); i++)
    {
      g_autoptr (GVariant) target
          = g_menu_model_get_item_attribute_value (w->menu, i, G_MENU_ATTRIBUTE_TARGET, NULL);
      if (target != NULL && g_str_equal (g_variant_get_string (target, NULL), w->uri))
        return TRUE;
    }
  return FALSE;
}

static void
test_failed_import_keeps_document (void)
{
  BroomeWindow *window = window_on (test_demo (), NULL);
  BroomeDocument *document = broome_window_get_document (window);
  g_autoptr (GFile) bad = g_file_new_build_filename (g_test_get_dir (G_TEST_DIST), "io", "data",
                                                     "bvh-bad", "unknown-channel.bvh", NULL);
  g_autofree char *bad_path = g_file_get_path (bad);
  g_autoptr (GFile) bad_glb = NULL;
  g_autoptr (BDocument) before = NULL;
  g_autofree char *undo_label = NULL;
  g_autofree char *where = NULL;
  const char *old_name;

  broome_document_push (document, b_command_rename_bone (0, "edited"));
  g_assert_true (broome_document_get_modified (document));
  before = b_document_copy (broome_document_get_model (document));
  undo_label = g_strdup (broome_document_get_undo_label (document));

  /* Unsaved changes: the question first; Discard, then the import fails. */
  broome_window_files_open (window, bad);
  respond (window, GTK_RESPONSE_REJECT);
  g_assert_true (test_wait_for (not_loading, window));
  where = g_strdup_printf ("%s:9:24: unknown channel", bad_path);
  g_assert_nonnull (broome_window_get_message (window));
  g_assert_true (strstr (broome_window_get_message (window), where) != NULL);

  g_assert_true (b_document_equal (broome_document_get_model (document), before));
  g_assert_true (broome_document_get_modified (document));
  g_assert_true (broome_document_can_undo (document));
  g_assert_cmpstr (broome_document_get_undo_label (document), ==, undo_label);
  g_assert_null (broome_document_get_file (document));
  g_assert_true (g_str_has_prefix (title_of (window), "• "));
  /* The history still undoes the edit made before the failed import. */
  g_assert_true (broome_document_undo (document));
  old_name = b_skeleton_bone (broome_document_get_skeleton (document), 0)->name;
  g_assert_cmpstr (old_name, !=, "edited");
  g_assert_false (broome_document_get_modified (document));

  /* Nothing unsaved: no question, and a glTF error is located too. */
  bad_glb = g_file_new_build_filename (g_test_get_dir (G_TEST_DIST), "io", "data", "gltf-bad",
                                       "glb-no-magic.glb", NULL);
  g_clear_pointer (&before, b_document_free);
  before = b_document_copy (broome_document_get_model (document));
  broome_window_files_open (window, bad_glb);
  g_assert_null (broome_window_files_get_dialog (window));
  g_assert_true (test_wait_for (not_loading, window));
  g_assert_true (strstr (broome_window_get_message (window), "glb-no-magic.glb") != NULL);
  g_assert_true (b_document_equal (broome_document_get_model (document), before));
  g_assert_true (broome_document_can_redo (document));
  destroy_discarding (window);
}

static void
test_open_edit_save (void)
{
  g_autoptr (BDocument) original = test_demo ();
  g_autofree char *path = tmp_path ("open-edit-save.broome");
  g_autoptr (GFile) file = g_file_new_for_path (path);
  BroomeWindow *window = window_on (test_demo (), NULL);
  BroomeDocument *document = broome_window_get_document (window);
  g_autoptr (BDocument) saved = NULL;
  g_autoptr (GError) error = NULL;
  g_autofree char *uri = NULL;
  RecentWait recent;

  g_assert_true (b_io_save (original, path, NULL, NULL, &error));
  g_assert_no_error (error);
  broome_window_files_open (window, file);
  g_assert_true (test_wait_for (not_loading, window));
  g_assert_null (broome_window_get_message (window));
  g_assert_true (g_file_equal (broome_document_get_file (document), file));
  g_assert_true (b_document_equal (broome_document_get_model (document), original));
  g_assert_cmpstr (title_of (window), ==, "open-edit-save.broome");
  g_assert_false (broome_window_files_needs_save_as (window));

  broome_document_push (document, b_command_rename_bone (1, "renamed"));
  g_assert_cmpstr (title_of (window), ==, "• open-edit-save.broome");
  broome_window_files_save (window);
  g_assert_false (broome_document_get_modified (document));
  g_assert_cmpstr (title_of (window), ==, "open-edit-save.broome");
  saved = b_io_load (path, &error);
  g_assert_no_error (error);
  g_assert_true (b_document_equal (saved, broome_document_get_model (document)));
  g_assert_cmpstr (b_skeleton_bone (saved->skeleton, 1)->name, ==, "renamed");

  /* Opened and saved: it is a recent file, in the Open button's menu of every window. */
  uri = g_file_get_uri (file);
  recent.uri = uri;
  recent.menu = gtk_menu_button_get_menu_model (
      GTK_MENU_BUTTON (find_recent_button (gtk_window_get_titlebar (GTK_WINDOW (window)))));
  g_assert_true (test_wait_for (recent_lists, &recent));
  destroy_discarding (window);
  g_unlink (path);
}

static void
test_import_saves_as_broome (void)
{
  g_autoptr (GFile) walk = shared_file ("bvh/walk.bvh");
  g_autofree char *bvh_path = tmp_path ("copy.bvh");
  g_autofree char *broome_path = tmp_path ("walk.broome");
  g_autoptr (GFile) bvh_file = g_file_new_for_path (bvh_path);
  g_autoptr (GFile) broome_file = g_file_new_for_path (broome_path);
  BroomeWindow *window = window_on (test_demo (), NULL);
  BroomeDocument *document = broome_window_get_document (window);
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) saved = NULL;

  if (!g_file_query_exists (walk, NULL))
    {
      g_test_skip ("no shared walk.bvh");
      destroy_discarding (window);
      return;
    }
  broome_window_files_open (window, walk);
  g_assert_true (test_wait_for (not_loading, window));
  g_assert_null (broome_window_get_message (window));
  g_assert_true (g_file_equal (broome_document_get_file (document), walk));
  g_assert_cmpstr (title_of (window), ==, "walk.bvh");
  /* Save would overwrite the motion capture with a .broome: it asks for a name instead. */
  g_assert_true (broome_window_files_needs_save_as (window));
  g_assert_false (broome_window_files_save_to (window, bvh_file, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_FORMAT);
  g_assert_false (g_file_test (bvh_path, G_FILE_TEST_EXISTS));
  g_clear_error (&error);

  g_assert_true (broome_window_files_save_to (window, broome_file, &error));
  g_assert_no_error (error);
  g_assert_false (broome_window_files_needs_save_as (window));
  saved = b_io_load (broome_path, &error);
  g_assert_no_error (error);
  g_assert_true (b_document_equal (saved, broome_document_get_model (document)));
  destroy_discarding (window);
  g_unlink (broome_path);
}

static void
test_cancel_load (void)
{
  g_autoptr (GFile) walk = shared_file ("bvh/walk.bvh");
  BroomeWindow *window = window_on (test_demo (), NULL);
  BroomeDocument *document = broome_window_get_document (window);
  g_autoptr (BDocument) before = b_document_copy (broome_document_get_model (document));

  broome_window_files_open (window, walk);
  g_assert_true (broome_window_files_is_loading (window));
  broome_window_files_cancel_load (window);
  g_assert_true (test_wait_for (not_loading, window));
  g_assert_null (broome_window_get_message (window));
  g_assert_true (b_document_equal (broome_document_get_model (document), before));
  g_assert_null (broome_document_get_file (document));
  destroy_discarding (window);
}

static gboolean
is_null (gpointer pointer)
{
  return *(gpointer *)pointer == NULL;
}

static void
test_close_question (void)
{
  g_autofree char *path = tmp_path ("close.broome");
  g_autoptr (GFile) file = g_file_new_for_path (path);
  BroomeWindow *window = window_on (test_demo (), NULL);
  BroomeDocument *document = broome_window_get_document (window);
  BroomeAutosave *autosave = broome_window_files_get_autosave (window);
  g_autofree char *recovery = g_strdup (broome_autosave_get_path (autosave));
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) saved = NULL;

  g_autoptr (GKeyFile) info = g_key_file_new ();
  g_autofree char *title = NULL;

  g_object_add_weak_pointer (G_OBJECT (window), (gpointer *)&window);
  broome_window_set_untitled_name (window, "Demo scene");
  broome_document_push (document, b_command_rename_bone (0, "unsaved"));
  g_assert_true (broome_autosave_write_now (autosave, &error));
  g_assert_true (g_file_test (recovery, G_FILE_TEST_EXISTS));
  /* The recovery file knows the document by the name its window gives it. */
  g_assert_true (g_key_file_load_from_file (info, broome_autosave_get_info_path (autosave),
                                            G_KEY_FILE_NONE, &error));
  title = g_key_file_get_string (info, "Recovery", "Title", &error);
  g_assert_cmpstr (title, ==, "Demo scene");

  /* Cancel keeps the window and the work. */
  gtk_window_close (GTK_WINDOW (window));
  respond (window, GTK_RESPONSE_CANCEL);
  g_assert_nonnull (window);
  g_assert_true (broome_document_get_modified (document));
  g_assert_true (g_file_test (recovery, G_FILE_TEST_EXISTS));

  /* Discard closes it, and the recovery file goes with it. */
  gtk_window_close (GTK_WINDOW (window));
  respond (window, GTK_RESPONSE_REJECT);
  g_assert_true (test_wait_for (is_null, &window));
  g_assert_false (g_file_test (recovery, G_FILE_TEST_EXISTS));

  /* Save writes the document's file, then closes. */
  window = window_on (test_demo (), file);
  g_object_add_weak_pointer (G_OBJECT (window), (gpointer *)&window);
  broome_document_push (broome_window_get_document (window), b_command_rename_bone (0, "kept"));
  gtk_window_close (GTK_WINDOW (window));
  respond (window, GTK_RESPONSE_ACCEPT);
  g_assert_true (test_wait_for (is_null, &window));
  saved = b_io_load (path, &error);
  g_assert_no_error (error);
  g_assert_cmpstr (b_skeleton_bone (saved->skeleton, 0)->name, ==, "kept");
  g_unlink (path);
}

static void
test_quit_question (void)
{
  BroomeWindow *clean = window_on (test_demo (), NULL);
  BroomeWindow *dirty = window_on (test_demo (), NULL);
  guint n_windows = g_list_length (gtk_application_get_windows (GTK_APPLICATION (app)));

  broome_document_push (broome_window_get_document (dirty), b_command_rename_bone (0, "x"));
  broome_window_files_quit (GTK_APPLICATION (app));
  /* Asked about the modified window only; Cancel stops quitting, nothing closes. */
  g_assert_null (broome_window_files_get_dialog (clean));
  respond (dirty, GTK_RESPONSE_CANCEL);
  g_assert_cmpuint (g_list_length (gtk_application_get_windows (GTK_APPLICATION (app))), ==,
                    n_windows);
  g_assert_true (broome_document_get_modified (broome_window_get_document (dirty)));
  destroy_discarding (clean);
  destroy_discarding (dirty);
}

typedef struct
{
  gboolean done;
  GError *error;
} Finished;

static void
on_finished (BroomeExportDialog *dialog, const GError *error, Finished *f)
{
  f->done = TRUE;
  g_clear_error (&f->error);
  if (error != NULL)
    f->error = g_error_copy (error);
}

static gboolean
is_done (gpointer f)
{
  return ((Finished *)f)->done;
}

static void
test_export_report (void)
{
  GSettings *settings = broome_preferences_get_settings ();
  BroomeWindow *window = window_on (test_demo (), NULL);
  BroomeExportDialog *dialog;
  g_autofree char *path = tmp_path ("report.glb");
  g_autofree char *format = NULL;
  g_autoptr (BDocument) exported = NULL;
  g_autoptr (GError) error = NULL;
  const BExportReport *report;
  Finished f = { 0 };

  /* The dialog starts from the remembered options. */
  g_settings_set_double (settings, "export-reduce-angle", 0.5);
  g_settings_set_string (settings, "export-last-format", "glb");
  dialog = BROOME_EXPORT_DIALOG (
      broome_export_dialog_new (GTK_WINDOW (window), broome_window_get_document (window)));
  g_assert_cmpint (broome_export_dialog_get_format (dialog), ==, B_FORMAT_GLB);
  g_signal_connect (dialog, "finished", G_CALLBACK (on_finished), &f);
  broome_export_dialog_set_format (dialog, B_FORMAT_GLTF);
  /* The name decides when it names another export format. */
  broome_export_dialog_export_to (dialog, path);
  g_assert_true (broome_export_dialog_is_running (dialog));
  g_assert_true (test_wait_for (is_done, &f));
  g_assert_no_error (f.error);
  g_assert_cmpint (broome_export_dialog_get_format (dialog), ==, B_FORMAT_GLB);

  report = broome_export_dialog_get_report (dialog);
  g_assert_cmpuint (report->keys_before, >, 0);
  g_assert_cmpuint (report->keys_after, >, 0);
  g_assert_cmpuint (report->keys_after, <=, report->keys_before);
  g_assert_cmpfloat (report->max_angle_error, <=, 0.5 * G_PI / 180 * (1 + 1e-9));
  g_assert_nonnull (strstr (broome_export_dialog_get_result (dialog), "report.glb"));
  g_assert_cmpfloat (broome_export_dialog_get_progress (dialog), ==, 1.0);
  exported = b_io_load (path, &error);
  g_assert_no_error (error);
  format = g_settings_get_string (settings, "export-last-format");
  g_assert_cmpstr (format, ==, "glb");
  g_settings_reset (settings, "export-reduce-angle");
  g_settings_reset (settings, "export-last-format");
  gtk_widget_destroy (GTK_WIDGET (dialog));
  destroy_discarding (window);
  g_unlink (path);
}

static void
test_export_cancel (void)
{
  g_autoptr (GFile) walk = shared_file ("bvh/walk.bvh");
  g_autofree char *walk_path = g_file_get_path (walk);
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_io_load (walk_path, &error);
  BroomeWindow *window;
  BroomeExportDialog *dialog;
  g_autofree char *dir = tmp_path ("cancel");
  g_autofree char *path = g_build_filename (dir, "walk.bvh", NULL);
  g_autoptr (GDir) listing = NULL;
  Finished f = { 0 };

  g_assert_no_error (error);
  g_mkdir (dir, 0700);
  window = window_on (doc, NULL);
  dialog = BROOME_EXPORT_DIALOG (
      broome_export_dialog_new (GTK_WINDOW (window), broome_window_get_document (window)));
  g_signal_connect (dialog, "finished", G_CALLBACK (on_finished), &f);
  broome_export_dialog_set_format (dialog, B_FORMAT_BVH);
  broome_export_dialog_export_to (dialog, path);
  broome_export_dialog_cancel (dialog);
  g_assert_true (test_wait_for (is_done, &f));
  g_assert_error (f.error, B_IO_ERROR, B_IO_ERROR_CANCELLED);
  /* Nothing in the folder: no file, no temporary. */
  listing = g_dir_open (dir, 0, NULL);
  g_assert_null (g_dir_read_name (listing));
  g_assert_nonnull (broome_export_dialog_get_result (dialog));
  g_clear_error (&f.error);

  /* The same export, not cancelled, writes the file. */
  f.done = FALSE;
  broome_export_dialog_export_to (dialog, path);
  g_assert_true (test_wait_for (is_done, &f));
  g_assert_no_error (f.error);
  g_assert_true (g_file_test (path, G_FILE_TEST_IS_REGULAR));
  gtk_widget_destroy (GTK_WIDGET (dialog));
  destroy_discarding (window);
  g_unlink (path);
  g_rmdir (dir);
}

static GtkFileChooser *
find_file_chooser (void)
{
  g_autoptr (GList) toplevels = gtk_window_list_toplevels ();

  for (GList *l = toplevels; l != NULL; l = l->next)
    if (GTK_IS_FILE_CHOOSER_DIALOG (l->data) && gtk_widget_get_visible (l->data))
      return GTK_FILE_CHOOSER (l->data);
  return NULL;
}

static gboolean
has_file_chooser (gpointer data)
{
  return find_file_chooser () != NULL;
}

/* Export... asks for the file with the format's filter; closing the chooser frees it, a
 * second later. The dialog's filter was unreferenced once too often: a critical (fatal here)
 * when the chooser went away, after an export or a Cancel. */
static void
set_flag (gpointer flag)
{
  *(gboolean *)flag = TRUE;
}

static gboolean
flag_set (gpointer flag)
{
  return *(gboolean *)flag;
}

static void
test_export_chooser (void)
{
  BroomeWindow *window = window_on (test_demo (), NULL);
  BroomeExportDialog *dialog;
  GtkFileChooser *chooser;
  GtkFileFilter *filter;
  gboolean destroyed;

  dialog = BROOME_EXPORT_DIALOG (
      broome_export_dialog_new (GTK_WINDOW (window), broome_window_get_document (window)));
  broome_export_dialog_set_format (dialog, B_FORMAT_BVH);
  gtk_widget_show (GTK_WIDGET (dialog));
  for (int i = 0; i < 2; i++)
    {
      gtk_dialog_response (GTK_DIALOG (dialog), GTK_RESPONSE_ACCEPT);
      g_assert_true (test_wait_for (has_file_chooser, NULL));
      chooser = find_file_chooser ();
      filter = gtk_file_chooser_get_filter (chooser);
      g_assert_true (GTK_IS_FILE_FILTER (filter));
      g_assert_nonnull (strstr (gtk_file_filter_get_name (filter), "BVH"));
      g_assert_nonnull (strstr (gtk_file_chooser_get_current_name (chooser), ".bvh"));
      destroyed = FALSE;
      g_signal_connect_swapped (chooser, "destroy", G_CALLBACK (set_flag), &destroyed);
      gtk_dialog_response (GTK_DIALOG (chooser), GTK_RESPONSE_CANCEL);
      test_drain (1);
      g_assert_false (broome_export_dialog_is_running (dialog));
      g_assert_true (gtk_widget_get_visible (GTK_WIDGET (dialog)));
      /* Gone, but only after its name entry's 150 ms timeout (broome-file-chooser.h). */
      g_assert_false (gtk_widget_get_visible (GTK_WIDGET (chooser)));
      for (int ms = 0; ms < 200; ms += 2)
        test_drain (1);
      g_assert_false (destroyed);
      g_assert_true (test_wait_for (flag_set, &destroyed));
    }
  gtk_widget_destroy (GTK_WIDGET (dialog));
  destroy_discarding (window);
}

static void
test_preferences_every_key (void)
{
  GSettings *settings = broome_preferences_get_settings ();
  g_autoptr (GSettingsSchema) schema = NULL;
  g_auto (GStrv) keys = NULL;
  BroomePreferences *prefs;
  GtkWidget *widget;

  g_object_get (settings, "settings-schema", &schema, NULL);
  keys = g_settings_schema_list_keys (schema);
  prefs = BROOME_PREFERENCES (broome_preferences_new (NULL));
  g_assert_nonnull (prefs);
  for (guint i = 0; keys[i] != NULL; i++)
    {
      if (broome_preferences_get_widget (prefs, keys[i]) == NULL)
        g_test_message ("no widget for %s", keys[i]);
      g_assert_nonnull (broome_preferences_get_widget (prefs, keys[i]));
    }

  /* Both ways: the widget writes the key, the key moves the widget. */
  widget = broome_preferences_get_widget (prefs, "key-rate");
  gtk_spin_button_set_value (GTK_SPIN_BUTTON (widget), 24);
  g_assert_cmpfloat (g_settings_get_double (settings, "key-rate"), ==, 24);
  widget = broome_preferences_get_widget (prefs, "autosave-interval");
  gtk_spin_button_set_value (GTK_SPIN_BUTTON (widget), 45);
  g_assert_cmpint (g_settings_get_int (settings, "autosave-interval"), ==, 45);
  g_settings_set_int (settings, "onion-before", 5);
  widget = broome_preferences_get_widget (prefs, "onion-before");
  g_assert_cmpint (gtk_spin_button_get_value_as_int (GTK_SPIN_BUTTON (widget)), ==, 5);
  widget = broome_preferences_get_widget (prefs, "default-euler-order");
  g_assert_true (gtk_combo_box_set_active_id (GTK_COMBO_BOX (widget), "rZXY"));
  g_assert_cmpint (broome_preferences_get_default_order (), ==, B_EULER_rZXY);
  widget = broome_preferences_get_widget (prefs, "export-bvh-order");
  g_assert_true (gtk_combo_box_set_active_id (GTK_COMBO_BOX (widget), "ZXY"));
  g_assert_cmpstr (g_settings_get_string (settings, "export-bvh-order"), ==, "ZXY");

  gtk_widget_destroy (GTK_WIDGET (prefs));
  for (guint i = 0; keys[i] != NULL; i++)
    g_settings_reset (settings, keys[i]);
}

/* The onion-skin opacity is the alpha of the nearest ghosts in every view. */
static double
key_ghost_alpha (BroomeViewState *state)
{
  const BScene *scene = broome_view_state_get_scene (state);

  for (guint i = 0; i < scene->bones->len; i++)
    {
      const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);
      if (b->layer == B_SCENE_LAYER_GHOST_KEY_BEFORE || b->layer == B_SCENE_LAYER_GHOST_KEY_AFTER)
        return b->color.a;
    }
  return -1;
}

/* A window on the demo with the onion skin of the whole skeleton, halfway through the clip:
 * ghosts at the neighbouring keys. Its view state in *state; the caller resets
 * onion-whole-skeleton. */
static BroomeWindow *
onion_window (BroomeViewState **state)
{
  BroomeWindow *window = window_on (test_demo (), NULL);
  BroomeDocument *document = broome_window_get_document (window);

  *state = broome_quad_view_get_view_state (broome_window_get_quad_view (window));
  g_settings_set_boolean (broome_preferences_get_settings (), "onion-whole-skeleton", TRUE);
  g_object_set (*state, "onion-skin", TRUE, NULL);
  broome_document_set_current_time (document, broome_document_get_clip (document)->duration * 0.5);
  return window;
}

static void
test_onion_opacity (void)
{
  GSettings *settings = broome_preferences_get_settings ();
  BroomeViewState *state;
  BroomeWindow *window = onion_window (&state);

  g_assert_cmpfloat_with_epsilon (key_ghost_alpha (state),
                                  g_settings_get_double (settings, "onion-opacity"), 1e-6);
  g_settings_set_double (settings, "onion-opacity", 0.8);
  g_assert_cmpfloat_with_epsilon (key_ghost_alpha (state), 0.8, 1e-6);
  g_settings_set_double (settings, "onion-opacity", 0.1);
  g_assert_cmpfloat_with_epsilon (key_ghost_alpha (state), 0.1, 1e-6);
  g_settings_reset (settings, "onion-opacity");
  g_settings_reset (settings, "onion-whole-skeleton");
  destroy_discarding (window);
}

/* Bones of the in-between ghosts in the scene the views draw. */
static guint
inbetween_ghost_bones (BroomeViewState *state)
{
  const BScene *scene = broome_view_state_get_scene (state);
  guint n = 0;

  for (guint i = 0; i < scene->bones->len; i++)
    {
      BSceneLayer layer = g_array_index (scene->bones, BSceneBone, i).layer;

      n += layer == B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE
           || layer == B_SCENE_LAYER_GHOST_INBETWEEN_AFTER;
    }
  return n;
}

/* "Ghost the in-betweens" off leaves the key ghosts only; on, the in-betweens come back. */
static void
test_onion_inbetweens (void)
{
  GSettings *settings = broome_preferences_get_settings ();
  BroomeViewState *state;
  BroomeWindow *window = onion_window (&state);

  g_assert_true (g_settings_get_boolean (settings, "onion-inbetweens"));
  g_assert_cmpuint (inbetween_ghost_bones (state), >, 0);
  g_assert_cmpfloat (key_ghost_alpha (state), >, 0);
  g_settings_set_boolean (settings, "onion-inbetweens", FALSE);
  g_assert_cmpuint (inbetween_ghost_bones (state), ==, 0);
  g_assert_cmpfloat (key_ghost_alpha (state), >, 0);
  g_settings_reset (settings, "onion-inbetweens");
  g_assert_cmpuint (inbetween_ghost_bones (state), >, 0);
  g_settings_reset (settings, "onion-whole-skeleton");
  destroy_discarding (window);
}

static void
test_new_window_defaults (void)
{
  GSettings *settings = broome_preferences_get_settings ();
  BroomeWindow *window;
  const BDocument *doc;
  int width, height;

  g_settings_set_string (settings, "default-euler-order", "ZXY");
  g_settings_set_double (settings, "key-rate", 24);
  g_settings_set_int (settings, "window-width", 900);
  g_settings_set_int (settings, "window-height", 640);
  window = broome_window_files_new_window (GTK_APPLICATION (app));
  gtk_window_move (GTK_WINDOW (window), 1300, 0);
  doc = broome_document_get_model (broome_window_get_document (window));
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, 1);
  g_assert_cmpint (b_skeleton_bone (doc->skeleton, 0)->order, ==, B_EULER_ZXY);
  g_assert_cmpfloat (b_document_clip (doc, 0)->key_rate, ==, 24);
  g_assert_false (broome_document_get_modified (broome_window_get_document (window)));
  gtk_window_get_default_size (GTK_WINDOW (window), &width, &height);
  g_assert_cmpint (width, ==, 900);
  g_assert_cmpint (height, ==, 640);

  /* The size it had when it closed is the next window's (the window may not go below its
   * minimum size, so the size asked for is only where it goes). */
  gtk_window_resize (GTK_WINDOW (window), 1500, 900);
  for (int i = 0; i < 200; i++)
    {
      test_drain (1);
      gtk_window_get_size (GTK_WINDOW (window), &width, &height);
      if (width == 1500 && height == 900)
        break;
      g_usleep (5000);
    }
  g_assert_cmpint (width, !=, 900);
  gtk_widget_destroy (GTK_WIDGET (window));
  test_drain (1);
  g_assert_cmpint (g_settings_get_int (settings, "window-width"), ==, width);
  g_assert_cmpint (g_settings_get_int (settings, "window-height"), ==, height);
  g_assert_false (g_settings_get_boolean (settings, "window-maximized"));
  g_settings_reset (settings, "default-euler-order");
  g_settings_reset (settings, "key-rate");
  g_settings_reset (settings, "window-width");
  g_settings_reset (settings, "window-height");
}

/* Every button the window shows has a tooltip, except the window controls, the switcher's
 * page tabs and the buttons inside combo boxes (the list they open says what they are); a
 * hidden info bar shows nothing. */
static void
collect_untipped (GtkWidget *widget, GPtrArray *missing)
{
  if (!gtk_widget_get_visible (widget) || GTK_IS_COMBO_BOX (widget)
      || GTK_IS_STACK_SWITCHER (widget) || GTK_IS_TREE_VIEW (widget)
      || (GTK_IS_INFO_BAR (widget) && !gtk_info_bar_get_revealed (GTK_INFO_BAR (widget))))
    return;
  if (GTK_IS_BUTTON (widget)
      && !gtk_style_context_has_class (gtk_widget_get_style_context (widget), "titlebutton")
      && gtk_widget_get_tooltip_text (widget) == NULL
      && gtk_widget_get_tooltip_markup (widget) == NULL)
    {
      AtkObject *accessible = gtk_widget_get_accessible (widget);
      const char *name = atk_object_get_name (accessible);
      g_ptr_array_add (missing, g_strdup_printf ("%s “%s”", G_OBJECT_TYPE_NAME (widget),
                                                 name != NULL ? name : "?"));
    }
  if (GTK_IS_CONTAINER (widget))
    {
      g_autoptr (GList) children = gtk_container_get_children (GTK_CONTAINER (widget));
      for (GList *l = children; l != NULL; l = l->next)
        collect_untipped (l->data, missing);
    }
}

static void
test_tooltips (void)
{
  BroomeWindow *window = window_on (test_demo (), NULL);
  g_autoptr (GPtrArray) missing = g_ptr_array_new_with_free_func (g_free);

  /* A selected bone, so the panels that need one show their buttons. */
  broome_document_set_selected_bone (broome_window_get_document (window), 0);
  test_drain (1);
  collect_untipped (GTK_WIDGET (window), missing);
  collect_untipped (gtk_window_get_titlebar (GTK_WINDOW (window)), missing);
  for (guint i = 0; i < missing->len; i++)
    g_test_message ("no tooltip: %s", (char *)g_ptr_array_index (missing, i));
  g_assert_cmpuint (missing->len, ==, 0);
  destroy_discarding (window);
}

int
main (int argc, char **argv)
{
  g_autofree char *cache = NULL;
  g_autofree char *data = NULL;
  int status;

  /* Recovery files and recent files of its own, set before GLib reads them. */
  tmp_dir = g_dir_make_tmp ("broome-files-XXXXXX", NULL);
  cache = g_build_filename (tmp_dir, "cache", NULL);
  data = g_build_filename (tmp_dir, "data", NULL);
  g_setenv ("XDG_CACHE_HOME", cache, TRUE);
  g_setenv ("XDG_DATA_HOME", data, TRUE);
  if (!test_gtk_init (&argc, &argv))
    return 0;
  if (broome_preferences_get_settings () == NULL)
    return test_skip_all (
        "the io.github.broome.Broome schema is not compiled (GSETTINGS_SCHEMA_DIR)");

  app = test_application_new ();

  g_test_add_func ("/ui/window/tooltips", test_tooltips);
  g_test_add_func ("/ui/files/failed-import-keeps-document", test_failed_import_keeps_document);
  g_test_add_func ("/ui/files/open-edit-save", test_open_edit_save);
  g_test_add_func ("/ui/files/import-saves-as-broome", test_import_saves_as_broome);
  g_test_add_func ("/ui/files/cancel-load", test_cancel_load);
  g_test_add_func ("/ui/files/close-question", test_close_question);
  g_test_add_func ("/ui/files/quit-question", test_quit_question);
  g_test_add_func ("/ui/export/report", test_export_report);
  g_test_add_func ("/ui/export/cancel", test_export_cancel);
  g_test_add_func ("/ui/export/chooser", test_export_chooser);
  g_test_add_func ("/ui/preferences/every-key", test_preferences_every_key);
  g_test_add_func ("/ui/preferences/new-window-defaults", test_new_window_defaults);
  g_test_add_func ("/ui/preferences/onion-opacity", test_onion_opacity);
  g_test_add_func ("/ui/preferences/onion-inbetweens", test_onion_inbetweens);
  status = g_test_run ();

  g_clear_object (&app);
  return status;
}
