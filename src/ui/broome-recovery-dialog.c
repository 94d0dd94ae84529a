/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeRecoveryDialog: a row per orphaned recovery file, Recover and Discard. */

#include "config.h"

#include <glib/gi18n.h>

#include "broome-autosave.h"
#include "broome-recovery-dialog.h"
#include "broome-window-files.h"

struct _BroomeRecoveryDialog
{
  GtkDialog parent_instance;

  GtkListBox *list;
  GtkLabel *heading;

  /* owned */
  GPtrArray *recoveries; /* BroomeRecovery, one per row, in row order */
  /* borrowed */
  GtkApplication *app;
  GtkWindow *parent;
};

G_DEFINE_FINAL_TYPE (BroomeRecoveryDialog, broome_recovery_dialog, GTK_TYPE_DIALOG)

char *
broome_recovery_describe_time (GDateTime *saved)
{
  g_autofree char *date = NULL;
  g_autofree char *time = NULL;

  g_return_val_if_fail (saved != NULL, NULL);

  date = g_date_time_format (saved, "%x");
  time = g_date_time_format (saved, "%X");
  /* TRANSLATORS: when the recovery copy was written: a date and a time in the local format */
  return g_strdup_printf (_ ("Last saved on %s at %s"), date, time);
}

static void
update_heading (BroomeRecoveryDialog *self)
{
  guint n = self->recoveries->len;
  g_autofree char *text
      = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE,
                                      "Broome was closed without saving the changes to a "
                                      "document. Recover them?",
                                      "Broome was closed without saving the changes to %u "
                                      "documents. Recover them?",
                                      n),
                         n);
  gtk_label_set_text (self->heading, text);
}

static int
row_index (BroomeRecoveryDialog *self, GtkWidget *button)
{
  GtkWidget *row = gtk_widget_get_ancestor (button, GTK_TYPE_LIST_BOX_ROW);
  return row != NULL ? gtk_list_box_row_get_index (GTK_LIST_BOX_ROW (row)) : -1;
}

static void
remove_row (BroomeRecoveryDialog *self, guint index)
{
  GtkListBoxRow *row = gtk_list_box_get_row_at_index (self->list, (int)index);

  g_ptr_array_remove_index (self->recoveries, index);
  gtk_widget_destroy (GTK_WIDGET (row));
  if (self->recoveries->len == 0)
    gtk_widget_destroy (GTK_WIDGET (self));
  else
    update_heading (self);
}

static void
show_row_error (BroomeRecoveryDialog *self, guint index, const char *message)
{
  GtkListBoxRow *row = gtk_list_box_get_row_at_index (self->list, (int)index);
  GtkLabel *label = g_object_get_data (G_OBJECT (row), "error-label");

  gtk_label_set_text (label, message);
  gtk_widget_show (GTK_WIDGET (label));
}

BroomeWindow *
broome_recovery_dialog_recover (BroomeRecoveryDialog *self, guint index)
{
  BroomeRecovery *recovery;
  g_autoptr (GError) error = NULL;
  g_autoptr (GFile) file = NULL;
  BroomeWindow *window = NULL;
  BroomeDocument *document;
  BDocument *doc;

  g_return_val_if_fail (BROOME_IS_RECOVERY_DIALOG (self), NULL);
  g_return_val_if_fail (index < self->recoveries->len, NULL);

  recovery = g_ptr_array_index (self->recoveries, index);
  doc = broome_recovery_load (recovery, &error);
  if (doc == NULL)
    {
      show_row_error (self, index, error->message);
      return NULL;
    }
  if (broome_recovery_get_original (recovery) != NULL)
    file = g_file_new_for_path (broome_recovery_get_original (recovery));

  if (BROOME_IS_WINDOW (self->parent)
      && broome_window_is_pristine_demo (BROOME_WINDOW (self->parent)))
    {
      window = BROOME_WINDOW (self->parent);
      broome_document_replace (broome_window_get_document (window), doc, file);
    }
  else
    {
      g_autoptr (BroomeDocument) fresh = broome_document_new (doc, file);
      window = broome_window_new (self->app, fresh);
    }
  broome_window_set_is_demo (window, FALSE);
  if (file == NULL)
    broome_window_set_untitled_name (window, broome_recovery_get_title (recovery));
  document = broome_window_get_document (window);
  /* The work was never saved to its file: it shows as unsaved until it is. */
  broome_document_mark_unsaved (document);

  /* The new window's own copy exists before the old one goes. */
  if (!broome_autosave_write_now (broome_window_files_get_autosave (window), &error))
    broome_window_show_message (window, GTK_MESSAGE_WARNING, error->message);
  else
    broome_recovery_discard (recovery);
  gtk_window_present (GTK_WINDOW (window));
  remove_row (self, index);
  return window;
}

void
broome_recovery_dialog_discard (BroomeRecoveryDialog *self, guint index)
{
  g_return_if_fail (BROOME_IS_RECOVERY_DIALOG (self));
  g_return_if_fail (index < self->recoveries->len);

  broome_recovery_discard (g_ptr_array_index (self->recoveries, index));
  remove_row (self, index);
}

guint
broome_recovery_dialog_get_n_items (BroomeRecoveryDialog *self)
{
  g_return_val_if_fail (BROOME_IS_RECOVERY_DIALOG (self), 0);
  return self->recoveries->len;
}

static void
on_recover_clicked (GtkButton *button, BroomeRecoveryDialog *self)
{
  int index = row_index (self, GTK_WIDGET (button));
  if (index >= 0)
    broome_recovery_dialog_recover (self, (guint)index);
}

static void
on_discard_clicked (GtkButton *button, BroomeRecoveryDialog *self)
{
  int index = row_index (self, GTK_WIDGET (button));
  if (index >= 0)
    broome_recovery_dialog_discard (self, (guint)index);
}

static GtkWidget *
row_new (BroomeRecoveryDialog *self, BroomeRecovery *recovery)
{
  GtkWidget *row = gtk_list_box_row_new ();
  GtkWidget *grid = gtk_grid_new ();
  GtkWidget *title = gtk_label_new (NULL);
  g_autofree char *when = broome_recovery_describe_time (broome_recovery_get_saved (recovery));
  g_autofree char *markup
      = g_markup_printf_escaped ("<b>%s</b>", broome_recovery_get_title (recovery));
  GtkWidget *time = gtk_label_new (when);
  const char *original = broome_recovery_get_original (recovery);
  GtkWidget *where = gtk_label_new (original != NULL ? original : _ ("Never saved to a file"));
  GtkWidget *error = gtk_label_new (NULL);
  GtkWidget *buttons = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  GtkWidget *recover = gtk_button_new_with_mnemonic (_ ("_Recover"));
  GtkWidget *discard = gtk_button_new_with_mnemonic (_ ("_Discard"));
  GtkWidget *labels[] = { title, time, where, error };

  gtk_list_box_row_set_activatable (GTK_LIST_BOX_ROW (row), FALSE);
  gtk_grid_set_column_spacing (GTK_GRID (grid), 12);
  gtk_grid_set_row_spacing (GTK_GRID (grid), 2);
  g_object_set (grid, "margin", 12, NULL);
  gtk_label_set_markup (GTK_LABEL (title), markup);
  for (guint i = 0; i < G_N_ELEMENTS (labels); i++)
    {
      GtkWidget *label = labels[i];
      gtk_label_set_xalign (GTK_LABEL (label), 0);
      gtk_widget_set_hexpand (label, TRUE);
      gtk_label_set_selectable (GTK_LABEL (label), i > 0);
      gtk_label_set_ellipsize (GTK_LABEL (label),
                               i == 2 ? PANGO_ELLIPSIZE_MIDDLE : PANGO_ELLIPSIZE_NONE);
    }
  gtk_label_set_line_wrap (GTK_LABEL (error), TRUE);
  gtk_style_context_add_class (gtk_widget_get_style_context (where), "dim-label");
  gtk_style_context_add_class (gtk_widget_get_style_context (error), "error");
  gtk_style_context_add_class (gtk_widget_get_style_context (recover), "suggested-action");
  gtk_style_context_add_class (gtk_widget_get_style_context (discard), "destructive-action");
  gtk_widget_set_tooltip_text (recover, _ ("Open the unsaved work in a window"));
  gtk_widget_set_tooltip_text (discard, _ ("Delete the unsaved work for good"));
  gtk_widget_set_valign (buttons, GTK_ALIGN_CENTER);
  gtk_container_add (GTK_CONTAINER (buttons), discard);
  gtk_container_add (GTK_CONTAINER (buttons), recover);
  gtk_grid_attach (GTK_GRID (grid), title, 0, 0, 1, 1);
  gtk_grid_attach (GTK_GRID (grid), time, 0, 1, 1, 1);
  gtk_grid_attach (GTK_GRID (grid), where, 0, 2, 1, 1);
  gtk_grid_attach (GTK_GRID (grid), error, 0, 3, 2, 1);
  gtk_grid_attach (GTK_GRID (grid), buttons, 1, 0, 1, 3);
  gtk_container_add (GTK_CONTAINER (row), grid);
  gtk_widget_show_all (row);
  gtk_widget_hide (error);
  g_object_set_data (G_OBJECT (row), "error-label", error);
  g_signal_connect (recover, "clicked", G_CALLBACK (on_recover_clicked), self);
  g_signal_connect (discard, "clicked", G_CALLBACK (on_discard_clicked), self);
  return row;
}

static void
broome_recovery_dialog_response (GtkDialog *dialog, int response)
{
  /* "Decide Later" or closing: the copies stay for the next start. */
  gtk_widget_destroy (GTK_WIDGET (dialog));
}

static void
broome_recovery_dialog_finalize (GObject *object)
{
  BroomeRecoveryDialog *self = BROOME_RECOVERY_DIALOG (object);

  if (self->parent != NULL)
    g_object_remove_weak_pointer (G_OBJECT (self->parent), (gpointer *)&self->parent);
  g_clear_pointer (&self->recoveries, g_ptr_array_unref);
  G_OBJECT_CLASS (broome_recovery_dialog_parent_class)->finalize (object);
}

static void
broome_recovery_dialog_class_init (BroomeRecoveryDialogClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkDialogClass *dialog_class = GTK_DIALOG_CLASS (klass);

  object_class->finalize = broome_recovery_dialog_finalize;
  dialog_class->response = broome_recovery_dialog_response;
}

static void
broome_recovery_dialog_init (BroomeRecoveryDialog *self)
{
  GtkWidget *area = gtk_dialog_get_content_area (GTK_DIALOG (self));
  GtkWidget *scrolled = gtk_scrolled_window_new (NULL, NULL);
  GtkWidget *heading = gtk_label_new (NULL);
  GtkWidget *list = gtk_list_box_new ();

  gtk_window_set_title (GTK_WINDOW (self), _ ("Recover Unsaved Work"));
  gtk_window_set_default_size (GTK_WINDOW (self), 560, -1);
  gtk_container_set_border_width (GTK_CONTAINER (area), 18);
  gtk_box_set_spacing (GTK_BOX (area), 12);
  gtk_label_set_xalign (GTK_LABEL (heading), 0);
  gtk_label_set_line_wrap (GTK_LABEL (heading), TRUE);
  gtk_label_set_max_width_chars (GTK_LABEL (heading), 60);
  gtk_list_box_set_selection_mode (GTK_LIST_BOX (list), GTK_SELECTION_NONE);
  gtk_scrolled_window_set_policy (GTK_SCROLLED_WINDOW (scrolled), GTK_POLICY_NEVER,
                                  GTK_POLICY_AUTOMATIC);
  gtk_scrolled_window_set_propagate_natural_height (GTK_SCROLLED_WINDOW (scrolled), TRUE);
  gtk_scrolled_window_set_max_content_height (GTK_SCROLLED_WINDOW (scrolled), 400);
  gtk_scrolled_window_set_shadow_type (GTK_SCROLLED_WINDOW (scrolled), GTK_SHADOW_IN);
  gtk_container_add (GTK_CONTAINER (scrolled), list);
  gtk_container_add (GTK_CONTAINER (area), heading);
  gtk_container_add (GTK_CONTAINER (area), scrolled);
  gtk_widget_show_all (area);
  gtk_dialog_add_button (GTK_DIALOG (self), _ ("Decide _Later"), GTK_RESPONSE_CLOSE);
  self->list = GTK_LIST_BOX (list);
  self->heading = GTK_LABEL (heading);
}

GtkWidget *
broome_recovery_dialog_new (GtkApplication *app, GtkWindow *parent, GPtrArray *recoveries)
{
  BroomeRecoveryDialog *self;

  g_return_val_if_fail (GTK_IS_APPLICATION (app), NULL);
  g_return_val_if_fail (parent == NULL || GTK_IS_WINDOW (parent), NULL);
  g_return_val_if_fail (recoveries != NULL, NULL);

  self = g_object_new (BROOME_TYPE_RECOVERY_DIALOG, "transient-for", parent, "modal", TRUE,
                       "use-header-bar", FALSE, NULL);
  self->app = app;
  self->parent = parent;
  self->recoveries = recoveries;
  if (parent != NULL)
    g_object_add_weak_pointer (G_OBJECT (parent), (gpointer *)&self->parent);
  for (guint i = 0; i < recoveries->len; i++)
    gtk_container_add (GTK_CONTAINER (self->list),
                       row_new (self, g_ptr_array_index (recoveries, i)));
  update_heading (self);
  return GTK_WIDGET (self);
}

GtkWidget *
broome_recovery_dialog_offer (GtkApplication *app, GtkWindow *parent)
{
  static gboolean offered;
  g_autoptr (GPtrArray) found = NULL;
  GtkWidget *dialog;

  g_return_val_if_fail (GTK_IS_APPLICATION (app), NULL);

  if (offered || (g_application_get_flags (G_APPLICATION (app)) & G_APPLICATION_NON_UNIQUE))
    return NULL;
  offered = TRUE;
  found = broome_recovery_find (NULL);
  if (found->len == 0)
    return NULL;
  dialog = broome_recovery_dialog_new (app, parent, g_steal_pointer (&found));
  gtk_window_present (GTK_WINDOW (dialog));
  return dialog;
}
