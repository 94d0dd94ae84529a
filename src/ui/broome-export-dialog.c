/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeExportDialog: the export options, the worker thread with progress and Cancel, and
 * the report. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "broome-export-dialog.h"
#include "broome-file-chooser.h"
#include "broome-number-check.h"
#include "broome-preferences.h"

struct _BroomeExportDialog
{
  GtkDialog parent_instance;

  /* template widgets */
  GtkComboBoxText *format_combo;
  GtkComboBoxText *clip_combo;
  GtkSpinButton *fps_spin;
  GtkSpinButton *bake_fps_spin;
  GtkSpinButton *reduce_angle_spin;
  GtkSpinButton *reduce_distance_spin;
  GtkComboBoxText *bvh_order_combo;
  GtkSwitch *gltf_skin_switch;
  GtkWidget *bake_fps_label;
  GtkWidget *reduce_angle_label;
  GtkWidget *reduce_distance_label;
  GtkWidget *bvh_order_label;
  GtkWidget *gltf_skin_label;
  GtkRevealer *progress_revealer;
  GtkProgressBar *progress_bar;
  GtkLabel *result_label;
  GtkButton *cancel_button;
  GtkButton *export_button;

  /* owned */
  BroomeDocument *document;
  GtkFileChooserNative *chooser;
  GCancellable *cancellable;
  GTask *task; /* while an export runs */
  char *clip;  /* the options' clip name */
  char *result;
  BExportReport report;

  guint progress_id;
  double progress;
  gboolean close_when_done;
  gboolean disposed;
};

G_DEFINE_FINAL_TYPE (BroomeExportDialog, broome_export_dialog, GTK_TYPE_DIALOG)

enum
{
  FINISHED,
  N_SIGNALS
};

static guint signals[N_SIGNALS];

typedef struct
{
  BDocument *doc;
  char *path;
  char *clip;
  BExportOptions options;
  BExportReport report;
  gint progress; /* atomic: millionths of the fraction the writer reported; -1: none yet */
} ExportJob;

static void
export_job_free (ExportJob *job)
{
  b_document_free (job->doc);
  g_free (job->path);
  g_free (job->clip);
  g_free (job);
}

const char *
broome_export_format_extension (BFormat format)
{
  switch (format)
    {
    case B_FORMAT_GLTF:
      return "gltf";
    case B_FORMAT_GLB:
      return "glb";
    case B_FORMAT_BVH:
      return "bvh";
    case B_FORMAT_BROOME:
      return "broome";
    case B_FORMAT_UNKNOWN:
    default:
      return NULL;
    }
}

static BFormat
format_from_id (const char *id)
{
  if (g_strcmp0 (id, "glb") == 0)
    return B_FORMAT_GLB;
  if (g_strcmp0 (id, "bvh") == 0)
    return B_FORMAT_BVH;
  return B_FORMAT_GLTF;
}

BFormat
broome_export_dialog_get_format (BroomeExportDialog *self)
{
  g_return_val_if_fail (BROOME_IS_EXPORT_DIALOG (self), B_FORMAT_UNKNOWN);
  return format_from_id (gtk_combo_box_get_active_id (GTK_COMBO_BOX (self->format_combo)));
}

void
broome_export_dialog_set_format (BroomeExportDialog *self, BFormat format)
{
  const char *id = broome_export_format_extension (format);

  g_return_if_fail (BROOME_IS_EXPORT_DIALOG (self));
  g_return_if_fail (format == B_FORMAT_GLTF || format == B_FORMAT_GLB || format == B_FORMAT_BVH);
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->format_combo), id);
}

void
broome_export_dialog_set_clip (BroomeExportDialog *self, const char *clip)
{
  g_return_if_fail (BROOME_IS_EXPORT_DIALOG (self));
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->clip_combo), clip != NULL ? clip : "");
}

void
broome_export_dialog_get_options (BroomeExportDialog *self, BExportOptions *options)
{
  const char *clip;
  const char *order;
  BEulerOrder o;

  g_return_if_fail (BROOME_IS_EXPORT_DIALOG (self));
  g_return_if_fail (options != NULL);

  b_export_options_init (options);
  clip = gtk_combo_box_get_active_id (GTK_COMBO_BOX (self->clip_combo));
  g_free (self->clip);
  self->clip = clip != NULL && *clip != '\0' ? g_strdup (clip) : NULL;
  options->clip = self->clip;
  options->fps = gtk_spin_button_get_value (self->fps_spin);
  options->bake_fps = gtk_spin_button_get_value (self->bake_fps_spin);
  options->reduce_angle = gtk_spin_button_get_value (self->reduce_angle_spin) * (G_PI / 180);
  options->reduce_distance = gtk_spin_button_get_value (self->reduce_distance_spin);
  order = gtk_combo_box_get_active_id (GTK_COMBO_BOX (self->bvh_order_combo));
  if (order != NULL && b_euler_order_from_name (order, &o))
    options->bvh_order = o;
  options->gltf_skin = gtk_switch_get_active (self->gltf_skin_switch);
}

/* Options that do not apply to the format are greyed out; BVH writes one clip. */
static void
update_sensitivity (BroomeExportDialog *self)
{
  gboolean bvh = broome_export_dialog_get_format (self) == B_FORMAT_BVH;
  gboolean running = self->task != NULL;
  GtkWidget *gltf_only[] = {
    GTK_WIDGET (self->bake_fps_spin),        self->bake_fps_label,
    GTK_WIDGET (self->reduce_angle_spin),    self->reduce_angle_label,
    GTK_WIDGET (self->reduce_distance_spin), self->reduce_distance_label,
    GTK_WIDGET (self->gltf_skin_switch),     self->gltf_skin_label,
  };

  for (guint i = 0; i < G_N_ELEMENTS (gltf_only); i++)
    gtk_widget_set_sensitive (gltf_only[i], !bvh);
  gtk_widget_set_sensitive (GTK_WIDGET (self->bvh_order_combo), bvh);
  gtk_widget_set_sensitive (self->bvh_order_label, bvh);
  gtk_widget_set_sensitive (GTK_WIDGET (self->export_button), !running);
}

static void
on_format_changed (BroomeExportDialog *self)
{
  const char *clip = gtk_combo_box_get_active_id (GTK_COMBO_BOX (self->clip_combo));

  /* A BVH file holds one clip: the one being edited, unless another was chosen. */
  if (broome_export_dialog_get_format (self) == B_FORMAT_BVH && g_strcmp0 (clip, "") == 0
      && broome_document_get_clip (self->document) != NULL)
    broome_export_dialog_set_clip (self, broome_document_get_clip (self->document)->name);
  update_sensitivity (self);
}

static void
load_settings (BroomeExportDialog *self)
{
  GSettings *settings = broome_preferences_get_settings ();
  g_autofree char *format = NULL;
  g_autofree char *order = NULL;

  if (settings == NULL)
    {
      gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->format_combo), "gltf");
      gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->bvh_order_combo), "");
      gtk_spin_button_set_value (self->bake_fps_spin, 30);
      return;
    }
  format = g_settings_get_string (settings, "export-last-format");
  order = g_settings_get_string (settings, "export-bvh-order");
  gtk_spin_button_set_value (self->fps_spin, g_settings_get_double (settings, "export-fps"));
  gtk_spin_button_set_value (self->bake_fps_spin,
                             g_settings_get_double (settings, "export-bake-fps"));
  gtk_spin_button_set_value (self->reduce_angle_spin,
                             g_settings_get_double (settings, "export-reduce-angle"));
  gtk_spin_button_set_value (self->reduce_distance_spin,
                             g_settings_get_double (settings, "export-reduce-distance"));
  if (!gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->bvh_order_combo), order))
    gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->bvh_order_combo), "");
  gtk_switch_set_active (self->gltf_skin_switch,
                         g_settings_get_boolean (settings, "export-gltf-skin"));
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->format_combo), format);
}

static void
save_settings (BroomeExportDialog *self)
{
  GSettings *settings = broome_preferences_get_settings ();
  const char *order = gtk_combo_box_get_active_id (GTK_COMBO_BOX (self->bvh_order_combo));

  if (settings == NULL)
    return;
  g_settings_set_string (settings, "export-last-format",
                         broome_export_format_extension (broome_export_dialog_get_format (self)));
  g_settings_set_double (settings, "export-fps", gtk_spin_button_get_value (self->fps_spin));
  g_settings_set_double (settings, "export-bake-fps",
                         gtk_spin_button_get_value (self->bake_fps_spin));
  g_settings_set_double (settings, "export-reduce-angle",
                         gtk_spin_button_get_value (self->reduce_angle_spin));
  g_settings_set_double (settings, "export-reduce-distance",
                         gtk_spin_button_get_value (self->reduce_distance_spin));
  g_settings_set_string (settings, "export-bvh-order", order != NULL ? order : "");
  g_settings_set_boolean (settings, "export-gltf-skin",
                          gtk_switch_get_active (self->gltf_skin_switch));
}

static void
show_result (BroomeExportDialog *self, const char *text)
{
  g_free (self->result);
  self->result = g_strdup (text);
  gtk_label_set_text (self->result_label, text);
  gtk_widget_set_visible (GTK_WIDGET (self->result_label), text != NULL);
}

static char *
describe_report (const ExportJob *job, BFormat format)
{
  g_autofree char *name = g_path_get_basename (job->path);
  const BExportReport *r = &job->report;
  GString *text = g_string_new (NULL);

  g_string_append_printf (text, _ ("Exported “%s”."), name);
  if (format == B_FORMAT_BVH)
    {
      g_string_append_c (text, '\n');
      if (job->options.fps > 0)
        g_string_append_printf (
            text, _ ("BVH stores every frame: sampled at %g frames per second."), job->options.fps);
      else
        g_string_append (text, _ ("BVH stores every frame: sampled at the clip’s key rate."));
      return g_string_free (text, FALSE);
    }
  g_string_append_c (text, '\n');
  g_string_append_printf (text, _ ("Keys kept: %u of %u."), r->keys_after, r->keys_before);
  if (job->options.fps > 0 || job->options.reduce_angle > 0 || job->options.reduce_distance > 0)
    {
      g_string_append_c (text, '\n');
      g_string_append_printf (text,
                              _ ("Largest measured error: %.4g° of bone rotation, %.4g units of "
                                 "joint position."),
                              r->max_angle_error * (180 / G_PI), r->max_distance_error);
    }
  return g_string_free (text, FALSE);
}

static void
stop_progress (BroomeExportDialog *self)
{
  g_clear_handle_id (&self->progress_id, g_source_remove);
  gtk_revealer_set_reveal_child (self->progress_revealer, FALSE);
}

static void
export_thread (GTask *task, gpointer source, gpointer task_data, GCancellable *cancellable)
{
  ExportJob *job = task_data;
  GError *error = NULL;

  job->options.cancellable = cancellable;
  if (b_io_save (job->doc, job->path, &job->options, &job->report, &error))
    g_task_return_boolean (task, TRUE);
  else
    g_task_return_error (task, error);
}

static void
on_job_progress (double fraction, gpointer user_data)
{
  ExportJob *job = user_data;
  g_atomic_int_set (&job->progress, (gint)lround (CLAMP (fraction, 0.0, 1.0) * 1e6));
}

/* The writer reports from its thread; the bar reads it here. Until it does (the reduction
 * runs first, without progress) the bar pulses. */
static gboolean
on_progress_tick (gpointer user_data)
{
  BroomeExportDialog *self = user_data;
  ExportJob *job = g_task_get_task_data (self->task);
  gint p = g_atomic_int_get (&job->progress);

  if (p < 0)
    gtk_progress_bar_pulse (self->progress_bar);
  else
    {
      self->progress = MAX (self->progress, p / 1e6);
      gtk_progress_bar_set_fraction (self->progress_bar, self->progress);
    }
  return G_SOURCE_CONTINUE;
}

static void
export_done (GObject *source, GAsyncResult *result, gpointer user_data)
{
  BroomeExportDialog *self = BROOME_EXPORT_DIALOG (source);
  g_autoptr (GTask) task = g_steal_pointer (&self->task);
  ExportJob *job = g_task_get_task_data (task);
  g_autoptr (GError) error = NULL;
  gint p = g_atomic_int_get (&job->progress);

  if (self->disposed)
    return;
  if (p >= 0)
    self->progress = MAX (self->progress, p / 1e6);
  stop_progress (self);
  g_clear_object (&self->cancellable);
  gtk_button_set_label (self->cancel_button, _ ("_Close"));
  if (g_task_propagate_boolean (task, &error))
    {
      g_autofree char *text = describe_report (job, b_format_from_path (job->path));
      g_autofree char *uri = g_filename_to_uri (job->path, NULL, NULL);

      self->report = job->report;
      show_result (self, text);
      if (uri != NULL)
        gtk_recent_manager_add_item (gtk_recent_manager_get_default (), uri);
    }
  else if (g_error_matches (error, B_IO_ERROR, B_IO_ERROR_CANCELLED)
           || g_error_matches (error, G_IO_ERROR, G_IO_ERROR_CANCELLED))
    show_result (self, _ ("Export cancelled: no file was written."));
  else
    show_result (self, error->message);
  update_sensitivity (self);
  g_signal_emit (self, signals[FINISHED], 0, error);
  if (self->close_when_done)
    gtk_widget_destroy (GTK_WIDGET (self));
}

/* The extension follows the format chosen; a name typed with another export format's
 * extension chooses that format instead. */
static char *
fix_extension (BroomeExportDialog *self, const char *path)
{
  BFormat typed = b_format_from_path (path);
  BFormat format = broome_export_dialog_get_format (self);

  if (typed == B_FORMAT_GLTF || typed == B_FORMAT_GLB || typed == B_FORMAT_BVH)
    {
      if (typed != format)
        broome_export_dialog_set_format (self, typed);
      return g_strdup (path);
    }
  return g_strconcat (path, ".", broome_export_format_extension (format), NULL);
}

void
broome_export_dialog_export_to (BroomeExportDialog *self, const char *path)
{
  ExportJob *job;

  g_return_if_fail (BROOME_IS_EXPORT_DIALOG (self));
  g_return_if_fail (path != NULL);
  g_return_if_fail (self->task == NULL);

  job = g_new0 (ExportJob, 1);
  job->path = fix_extension (self, path);
  broome_export_dialog_get_options (self, &job->options);
  job->clip = g_strdup (job->options.clip);
  job->options.clip = job->clip;
  job->options.progress = on_job_progress;
  job->options.progress_data = job;
  job->progress = -1;
  job->doc = b_document_copy (broome_document_get_model (self->document));
  save_settings (self);

  self->progress = 0;
  self->cancellable = g_cancellable_new ();
  self->task = g_task_new (self, self->cancellable, export_done, NULL);
  g_task_set_source_tag (self->task, broome_export_dialog_export_to);
  g_task_set_task_data (self->task, job, (GDestroyNotify)export_job_free);
  /* What the writer did decides: a file it finished is there even if Cancel came late. */
  g_task_set_check_cancellable (self->task, FALSE);

  show_result (self, NULL);
  gtk_progress_bar_set_fraction (self->progress_bar, 0);
  gtk_progress_bar_set_text (self->progress_bar, _ ("Exporting…"));
  gtk_revealer_set_reveal_child (self->progress_revealer, TRUE);
  gtk_button_set_label (self->cancel_button, _ ("_Cancel"));
  update_sensitivity (self);
  self->progress_id = g_timeout_add (100, on_progress_tick, self);
  g_task_run_in_thread (self->task, export_thread);
}

gboolean
broome_export_dialog_is_running (BroomeExportDialog *self)
{
  g_return_val_if_fail (BROOME_IS_EXPORT_DIALOG (self), FALSE);
  return self->task != NULL;
}

void
broome_export_dialog_cancel (BroomeExportDialog *self)
{
  g_return_if_fail (BROOME_IS_EXPORT_DIALOG (self));
  if (self->cancellable != NULL)
    g_cancellable_cancel (self->cancellable);
}

const char *
broome_export_dialog_get_result (BroomeExportDialog *self)
{
  g_return_val_if_fail (BROOME_IS_EXPORT_DIALOG (self), NULL);
  return self->result;
}

const BExportReport *
broome_export_dialog_get_report (BroomeExportDialog *self)
{
  g_return_val_if_fail (BROOME_IS_EXPORT_DIALOG (self), NULL);
  return &self->report;
}

double
broome_export_dialog_get_progress (BroomeExportDialog *self)
{
  g_return_val_if_fail (BROOME_IS_EXPORT_DIALOG (self), 0);
  return self->progress;
}

static void
on_chooser_response (GtkNativeDialog *chooser, int response, BroomeExportDialog *self)
{
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (chooser));
      g_autofree char *path = g_file_get_path (file);

      if (path != NULL)
        broome_export_dialog_export_to (self, path);
      else
        show_result (self, _ ("Only local files can be written."));
    }
  broome_file_chooser_release (&self->chooser);
}

static void
choose_file (BroomeExportDialog *self)
{
  BFormat format = broome_export_dialog_get_format (self);
  const char *ext = broome_export_format_extension (format);
  GFile *file = broome_document_get_file (self->document);
  /* Floating: the chooser takes it (an autoptr here unreferenced the chooser's one). */
  GtkFileFilter *filter = gtk_file_filter_new ();
  g_autofree char *filter_name = gtk_combo_box_text_get_active_text (self->format_combo);
  g_autofree char *pattern = g_strconcat ("*.", ext, NULL);
  g_autofree char *stem = NULL;
  g_autofree char *name = NULL;

  if (file != NULL)
    {
      g_autofree char *base = g_file_get_basename (file);
      char *dot = strrchr (base, '.');
      if (dot != NULL && dot != base)
        *dot = '\0';
      stem = g_strdup (base);
    }
  else
    stem = g_strdup (_ ("animation"));
  name = g_strconcat (stem, ".", ext, NULL);

  self->chooser
      = gtk_file_chooser_native_new (_ ("Export Animation"), GTK_WINDOW (self),
                                     GTK_FILE_CHOOSER_ACTION_SAVE, _ ("_Export"), _ ("_Cancel"));
  gtk_native_dialog_set_modal (GTK_NATIVE_DIALOG (self->chooser), TRUE);
  gtk_file_chooser_set_do_overwrite_confirmation (GTK_FILE_CHOOSER (self->chooser), TRUE);
  gtk_file_filter_set_name (filter, filter_name);
  gtk_file_filter_add_pattern (filter, pattern);
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (self->chooser), filter);
  if (file != NULL)
    {
      g_autoptr (GFile) folder = g_file_get_parent (file);
      if (folder != NULL)
        gtk_file_chooser_set_current_folder_file (GTK_FILE_CHOOSER (self->chooser), folder, NULL);
    }
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (self->chooser), name);
  g_signal_connect (self->chooser, "response", G_CALLBACK (on_chooser_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (self->chooser));
}

static void
broome_export_dialog_response (GtkDialog *dialog, int response)
{
  BroomeExportDialog *self = BROOME_EXPORT_DIALOG (dialog);

  if (response == GTK_RESPONSE_ACCEPT)
    {
      if (self->task == NULL && self->chooser == NULL)
        choose_file (self);
    }
  else if (self->task != NULL)
    broome_export_dialog_cancel (self);
  else if (response != GTK_RESPONSE_DELETE_EVENT)
    gtk_widget_destroy (GTK_WIDGET (self));
}

/* Closing while the export runs cancels it; the dialog goes once the thread has stopped. */
static gboolean
broome_export_dialog_delete_event (GtkWidget *widget, GdkEventAny *event)
{
  BroomeExportDialog *self = BROOME_EXPORT_DIALOG (widget);

  if (self->task == NULL)
    return GDK_EVENT_PROPAGATE;
  self->close_when_done = TRUE;
  broome_export_dialog_cancel (self);
  return GDK_EVENT_STOP;
}

static void
broome_export_dialog_dispose (GObject *object)
{
  BroomeExportDialog *self = BROOME_EXPORT_DIALOG (object);

  /* The task keeps this object alive until the thread stops; it only needs to stop soon. */
  self->disposed = TRUE;
  broome_export_dialog_cancel (self);
  g_clear_object (&self->cancellable);
  broome_file_chooser_release (&self->chooser);
  g_clear_handle_id (&self->progress_id, g_source_remove);
  g_clear_object (&self->document);
  G_OBJECT_CLASS (broome_export_dialog_parent_class)->dispose (object);
}

static void
broome_export_dialog_finalize (GObject *object)
{
  BroomeExportDialog *self = BROOME_EXPORT_DIALOG (object);

  g_free (self->clip);
  g_free (self->result);
  G_OBJECT_CLASS (broome_export_dialog_parent_class)->finalize (object);
}

static void
broome_export_dialog_class_init (BroomeExportDialogClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  GtkDialogClass *dialog_class = GTK_DIALOG_CLASS (klass);

  object_class->dispose = broome_export_dialog_dispose;
  object_class->finalize = broome_export_dialog_finalize;
  widget_class->delete_event = broome_export_dialog_delete_event;
  dialog_class->response = broome_export_dialog_response;

  /* finished (GError or NULL): an export ended; the error is B_IO_ERROR_CANCELLED after
   * Cancel. */
  signals[FINISHED] = g_signal_new ("finished", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0,
                                    NULL, NULL, NULL, G_TYPE_NONE, 1, G_TYPE_ERROR);

  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-export-dialog.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, format_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, clip_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, fps_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, bake_fps_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, reduce_angle_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, reduce_distance_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, bvh_order_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, gltf_skin_switch);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, bake_fps_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, reduce_angle_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, reduce_distance_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, bvh_order_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, gltf_skin_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, progress_revealer);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, progress_bar);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, result_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, cancel_button);
  gtk_widget_class_bind_template_child (widget_class, BroomeExportDialog, export_button);
}

static void
broome_export_dialog_init (BroomeExportDialog *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  /* Typed "inf" or an out-of-range number is refused or clamped with a message. */
  broome_number_check_all (GTK_WIDGET (self));
  broome_preferences_fill_bvh_orders (self->bvh_order_combo);
  g_signal_connect_swapped (self->format_combo, "changed", G_CALLBACK (on_format_changed), self);
}

static void
fill_clips (BroomeExportDialog *self)
{
  const BDocument *doc = broome_document_get_model (self->document);

  gtk_combo_box_text_append (self->clip_combo, "", _ ("All clips"));
  for (guint c = 0; c < b_document_n_clips (doc); c++)
    {
      const char *name = b_document_clip (doc, c)->name;
      gtk_combo_box_text_append (self->clip_combo, name, name);
    }
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->clip_combo), "");
}

GtkWidget *
broome_export_dialog_new (GtkWindow *parent, BroomeDocument *document)
{
  BroomeExportDialog *self;

  g_return_val_if_fail (parent == NULL || GTK_IS_WINDOW (parent), NULL);
  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), NULL);

  self = g_object_new (BROOME_TYPE_EXPORT_DIALOG, "transient-for", parent, "use-header-bar", TRUE,
                       NULL);
  self->document = g_object_ref (document);
  fill_clips (self);
  load_settings (self);
  on_format_changed (self);
  return GTK_WIDGET (self);
}
