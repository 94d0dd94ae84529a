/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeKeyframeDialog: time and Euler fields for one key, previewed live, committed on OK. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-key-edit.h"
#include "broome-keyframe-dialog.h"
#include "broome-number-check.h"

struct _BroomeKeyframeDialog
{
  GtkDialog parent_instance;

  /* template widgets */
  GtkLabel *heading_label;
  GtkWidget *time_label;
  GtkWidget *frame_label;
  GtkSpinButton *time_spin;
  GtkSpinButton *frame_spin;
  GtkLabel *rate_label;
  BroomeEulerFields *fields;
  GtkLabel *note_label;
  GtkWidget *ok_button;

  /* owned */
  BroomeDocument *document;

  guint bone;
  double old_time;    /* the key's time in the document, NAN before it exists */
  double time_before; /* the playhead when the dialog opened, for Cancel */
  gboolean syncing;   /* set while one time field follows the other */
};

G_DEFINE_FINAL_TYPE (BroomeKeyframeDialog, broome_keyframe_dialog, GTK_TYPE_DIALOG)

static const BClip *
model_clip (BroomeKeyframeDialog *self)
{
  const BDocument *model = broome_document_get_model (self->document);
  guint clip = broome_document_get_current_clip (self->document);
  return clip < b_document_n_clips (model) ? b_document_clip (model, clip) : NULL;
}

static double
key_rate (BroomeKeyframeDialog *self)
{
  const BClip *clip = model_clip (self);
  return clip != NULL && clip->key_rate > 0 ? clip->key_rate : 0;
}

static gboolean
current_edit (BroomeKeyframeDialog *self, BroomeRotationEdit *edit)
{
  edit->bone = self->bone;
  edit->old_time = self->old_time;
  edit->time = gtk_spin_button_get_value (self->time_spin);
  edit->order = broome_euler_fields_get_order (self->fields);
  edit->interp = broome_euler_fields_get_interp (self->fields);
  return broome_euler_fields_get_euler (self->fields, &edit->euler);
}

/* Says when the key would land on another one, which it then replaces. */
static void
update_note (BroomeKeyframeDialog *self, double time)
{
  const BClip *clip = model_clip (self);
  int other = clip ? broome_key_find (clip, self->bone, B_TRACK_ROTATION, time) : -1;
  gboolean collides = other >= 0 && (isnan (self->old_time) || fabs (time - self->old_time) > 1e-9);

  if (collides)
    {
      /* TRANSLATORS: %.3f is a time in seconds */
      g_autofree char *text = g_strdup_printf (_ ("OK replaces the key already at %.3f s."), time);
      gtk_label_set_text (self->note_label, text);
    }
  gtk_widget_set_visible (GTK_WIDGET (self->note_label), collides);
}

static void
preview (BroomeKeyframeDialog *self)
{
  BroomeRotationEdit edit;

  /* Widgets still report changes while the dialog is destroyed. */
  if (self->document == NULL || !current_edit (self, &edit))
    return;
  broome_rotation_edit_preview (self->document, &edit);
  broome_document_set_current_time (self->document, edit.time);
  update_note (self, edit.time);
}

static void
on_fields_changed (BroomeEulerFields *fields, BroomeKeyframeDialog *self)
{
  preview (self);
}

static void
on_time_spin_value_changed (GtkSpinButton *spin, BroomeKeyframeDialog *self)
{
  double rate;

  if (self->syncing || self->document == NULL)
    return;
  rate = key_rate (self);
  self->syncing = TRUE;
  if (rate > 0)
    gtk_spin_button_set_value (self->frame_spin, gtk_spin_button_get_value (spin) * rate);
  self->syncing = FALSE;
  preview (self);
}

static void
on_frame_spin_value_changed (GtkSpinButton *spin, BroomeKeyframeDialog *self)
{
  double rate;

  if (self->syncing || self->document == NULL)
    return;
  rate = key_rate (self);
  if (!(rate > 0))
    return;
  self->syncing = TRUE;
  gtk_spin_button_set_value (self->time_spin, gtk_spin_button_get_value (spin) / rate);
  self->syncing = FALSE;
  preview (self);
}

gboolean
broome_keyframe_dialog_apply (BroomeKeyframeDialog *self)
{
  BroomeRotationEdit edit;

  g_return_val_if_fail (BROOME_IS_KEYFRAME_DIALOG (self), FALSE);

  gtk_spin_button_update (self->time_spin);
  if (!broome_euler_fields_validate (self->fields) || !current_edit (self, &edit))
    {
      gtk_widget_error_bell (GTK_WIDGET (self));
      return FALSE;
    }
  broome_rotation_edit_commit (self->document, &edit,
                               isnan (self->old_time) ? _ ("Insert Keyframe") : _ ("Edit Keyframe"),
                               0);
  broome_document_set_current_time (self->document, edit.time);
  self->old_time = edit.time;
  self->time_before = edit.time;
  update_note (self, edit.time);
  return TRUE;
}

static void
broome_keyframe_dialog_response (GtkDialog *dialog, int response)
{
  BroomeKeyframeDialog *self = BROOME_KEYFRAME_DIALOG (dialog);

  switch (response)
    {
    case GTK_RESPONSE_APPLY:
      broome_keyframe_dialog_apply (self);
      return;
    case GTK_RESPONSE_OK:
      if (broome_keyframe_dialog_apply (self))
        gtk_widget_destroy (GTK_WIDGET (self));
      return;
    default:
      /* Cancel, Escape, the close button: the document never changed, only the view did. */
      broome_document_clear_preview (self->document);
      broome_document_set_current_time (self->document, self->time_before);
      gtk_widget_destroy (GTK_WIDGET (self));
      return;
    }
}

static void
broome_keyframe_dialog_dispose (GObject *object)
{
  BroomeKeyframeDialog *self = BROOME_KEYFRAME_DIALOG (object);

  if (self->document != NULL)
    broome_document_clear_preview (self->document);
  g_clear_object (&self->document);
  G_OBJECT_CLASS (broome_keyframe_dialog_parent_class)->dispose (object);
}

static void
broome_keyframe_dialog_class_init (BroomeKeyframeDialogClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  GtkDialogClass *dialog_class = GTK_DIALOG_CLASS (klass);

  object_class->dispose = broome_keyframe_dialog_dispose;
  dialog_class->response = broome_keyframe_dialog_response;

  g_type_ensure (BROOME_TYPE_EULER_FIELDS);
  gtk_widget_class_set_template_from_resource (
      widget_class, "/io/github/broome/Broome/broome-keyframe-dialog.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, heading_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, time_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, frame_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, time_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, frame_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, rate_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, fields);
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, note_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeKeyframeDialog, ok_button);
  gtk_widget_class_bind_template_callback (widget_class, on_fields_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_time_spin_value_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_frame_spin_value_changed);
}

static void
broome_keyframe_dialog_init (BroomeKeyframeDialog *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  /* Typed "inf" or an out-of-range number is refused or clamped with a message. */
  broome_number_check_all (GTK_WIDGET (self));
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->time_spin)), _ ("Time"));
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->frame_spin)), _ ("Frame"));
  self->old_time = NAN;
}

static void
setup (BroomeKeyframeDialog *self, guint bone, double time)
{
  const BSkeleton *skeleton = broome_document_get_model (self->document)->skeleton;
  const BBone *b = b_skeleton_bone (skeleton, bone);
  const BClip *clip = model_clip (self);
  const BTrack *track = b_clip_track (clip, bone, B_TRACK_ROTATION);
  int index = b_track_find_key (track, time, 1e-9);
  double rate = key_rate (self);
  g_autofree char *heading = NULL;
  g_autofree char *rate_text = NULL;
  GtkSizeGroup *group = broome_euler_fields_get_label_size_group (self->fields);

  self->bone = bone;
  self->time_before = broome_document_get_current_time (self->document);

  if (index >= 0)
    {
      const BKey *key = b_track_key (track, (guint)index);
      self->old_time = b_track_time (track, (guint)index);
      broome_euler_fields_set (self->fields, b->order,
                               broome_key_shown_euler (track, (guint)index, b->order),
                               (BInterp)key->interp);
      /* TRANSLATORS: dialog heading; %s is a bone name */
      heading = g_markup_printf_escaped (_ ("Rotation key of <b>%s</b>"), b->name);
    }
  else
    {
      BroomeRotationEdit edit = broome_rotation_edit_at (self->document, bone, time);
      broome_euler_fields_set (self->fields, edit.order, edit.euler, edit.interp);
      /* TRANSLATORS: dialog heading for a key that OK will create; %s is a bone name */
      heading = g_markup_printf_escaped (_ ("New rotation key of <b>%s</b>"), b->name);
      gtk_window_set_title (GTK_WINDOW (self), _ ("Insert Keyframe"));
    }
  gtk_label_set_markup (self->heading_label, heading);

  self->syncing = TRUE;
  gtk_adjustment_configure (gtk_spin_button_get_adjustment (self->time_spin), time, 0,
                            clip->duration, rate > 0 ? 1 / rate : 0.1, rate > 0 ? 10 / rate : 1, 0);
  gtk_adjustment_configure (gtk_spin_button_get_adjustment (self->frame_spin), time * rate, 0,
                            clip->duration * rate, 1, 10, 0);
  gtk_spin_button_set_value (self->time_spin, isnan (self->old_time) ? time : self->old_time);
  gtk_spin_button_set_value (self->frame_spin,
                             (isnan (self->old_time) ? time : self->old_time) * rate);
  self->syncing = FALSE;
  gtk_widget_set_sensitive (GTK_WIDGET (self->frame_spin), rate > 0);
  /* TRANSLATORS: next to the Frame field: the clip's key rate in keys per second */
  rate_text = g_strdup_printf (_ ("at %g keys/s"), rate);
  gtk_label_set_text (self->rate_label, rate_text);

  /* The time rows line up with the fields' rows. */
  gtk_size_group_add_widget (group, self->time_label);
  gtk_size_group_add_widget (group, self->frame_label);
  broome_document_set_current_time (self->document, isnan (self->old_time) ? time : self->old_time);
}

BroomeKeyframeDialog *
broome_keyframe_dialog_new (GtkWindow *parent, BroomeDocument *document, guint bone, double time)
{
  BroomeKeyframeDialog *self;

  g_return_val_if_fail (parent == NULL || GTK_IS_WINDOW (parent), NULL);
  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), NULL);
  g_return_val_if_fail (broome_document_get_clip (document) != NULL, NULL);
  g_return_val_if_fail (bone < b_skeleton_n_bones (broome_document_get_skeleton (document)), NULL);

  self = g_object_new (BROOME_TYPE_KEYFRAME_DIALOG, "use-header-bar", FALSE, NULL);
  if (parent != NULL)
    gtk_window_set_transient_for (GTK_WINDOW (self), parent);
  self->document = g_object_ref (document);
  broome_document_clear_preview (document);
  setup (self, bone, time);
  return self;
}

BroomeEulerFields *
broome_keyframe_dialog_get_fields (BroomeKeyframeDialog *self)
{
  g_return_val_if_fail (BROOME_IS_KEYFRAME_DIALOG (self), NULL);
  return self->fields;
}

GtkSpinButton *
broome_keyframe_dialog_get_time_spin (BroomeKeyframeDialog *self)
{
  g_return_val_if_fail (BROOME_IS_KEYFRAME_DIALOG (self), NULL);
  return self->time_spin;
}

guint
broome_keyframe_dialog_get_bone (BroomeKeyframeDialog *self)
{
  g_return_val_if_fail (BROOME_IS_KEYFRAME_DIALOG (self), 0);
  return self->bone;
}
