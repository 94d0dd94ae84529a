/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomePosePanel: the Euler fields on the selected bone at the playhead. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-key-edit.h"
#include "broome-pose-panel.h"

struct _BroomePosePanel
{
  GtkBin parent_instance;

  /* template widgets */
  GtkStack *stack;
  GtkLabel *heading_label;
  GtkLabel *state_label;
  BroomeEulerFields *fields;

  /* owned */
  BroomeDocument *document;

  guint merge_tag;  /* one undo step per field session */
  double tag_time;  /* the key time merge_tag edits: another key is another step */
  gboolean pushing; /* set while our own edit comes back from the document */
  gulong pose_id;
  gulong selection_id;
  gulong clip_id;
};

G_DEFINE_FINAL_TYPE (BroomePosePanel, broome_pose_panel, GTK_TYPE_BIN)

static void
refresh (BroomePosePanel *self)
{
  int bone = self->document ? broome_document_get_selected_bone (self->document) : -1;
  const BClip *clip = self->document ? broome_document_get_clip (self->document) : NULL;
  const BSkeleton *skeleton;
  const BBone *b;
  const BTrack *track;
  double t;
  int key;
  BQuat q;
  g_autofree char *heading = NULL;

  if (self->pushing)
    return;
  if (bone < 0 || clip == NULL)
    {
      gtk_stack_set_visible_child_name (self->stack, "empty");
      return;
    }
  gtk_stack_set_visible_child_name (self->stack, "bone");
  skeleton = broome_document_get_skeleton (self->document);
  b = b_skeleton_bone (skeleton, (guint)bone);
  track = b_clip_track (clip, (guint)bone, B_TRACK_ROTATION);
  t = broome_document_get_current_time (self->document);
  key = b_track_find_key (track, t, 1e-9);
  q = broome_document_get_pose (self->document)->local[bone].rotation;

  /* TRANSLATORS: Pose panel heading: bone name, time in seconds, frame at the key rate */
  heading = g_markup_printf_escaped (_ ("<b>%s</b>  %.2f s · frame %g"), b->name, t,
                                     round (t * clip->key_rate * 100) / 100);
  gtk_label_set_markup (self->heading_label, heading);
  gtk_label_set_text (self->state_label, key >= 0 ? _ ("Key") : _ ("In-between"));
  gtk_widget_set_tooltip_text (GTK_WIDGET (self->state_label),
                               key >= 0 ? _ ("The playhead is on a key of this bone")
                                        : _ ("No key here: an edit adds one at the nearest frame "
                                             "of the key rate"));

  if (key >= 0)
    broome_euler_fields_set (
        self->fields, b->order,
        b_euler_from_quat_hint (q, b->order, broome_key_shown_euler (track, (guint)key, b->order)),
        (BInterp)b_track_key (track, (guint)key)->interp);
  else
    {
      int segment = b_track_find_segment (track, t);
      BInterp interp
          = segment >= 0 ? (BInterp)b_track_key (track, (guint)segment)->interp : B_INTERP_SLERP;
      broome_euler_fields_set (self->fields, b->order,
                               broome_track_euler_at (track, t, q, b->order), interp);
    }
}

static void
on_fields_changed (BroomeEulerFields *fields, BroomePosePanel *self)
{
  BroomeRotationEdit edit;
  const BClip *clip;
  int bone;

  if (self->document == NULL)
    return;
  bone = broome_document_get_selected_bone (self->document);
  clip = broome_document_get_clip (self->document);
  if (bone < 0 || clip == NULL || !broome_euler_fields_get_euler (fields, &edit.euler))
    return;
  edit.bone = (guint)bone;
  edit.time = b_clip_snap (clip, broome_document_get_current_time (self->document));
  edit.time = CLAMP (edit.time, 0, clip->duration);
  edit.old_time
      = broome_key_find (clip, (guint)bone, B_TRACK_ROTATION, edit.time) >= 0 ? edit.time : NAN;
  edit.order = broome_euler_fields_get_order (fields);
  edit.interp = broome_euler_fields_get_interp (fields);
  if (self->merge_tag == 0 || edit.time != self->tag_time)
    self->merge_tag = b_command_new_merge_tag ();
  self->tag_time = edit.time;

  self->pushing = TRUE;
  broome_document_set_current_time (self->document, edit.time);
  broome_rotation_edit_commit (self->document, &edit, _ ("Pose Bone"), self->merge_tag);
  self->pushing = FALSE;
  /* The fields keep what is typed; only the heading and state follow. */
  gtk_label_set_text (self->state_label, _ ("Key"));
}

static gboolean
on_spin_focus_in (GtkWidget *spin, GdkEventFocus *event, BroomePosePanel *self)
{
  broome_pose_panel_new_step (self);
  return GDK_EVENT_PROPAGATE;
}

static void
on_combo_popup (GObject *combo, GParamSpec *pspec, BroomePosePanel *self)
{
  broome_pose_panel_new_step (self);
}

static void
on_selection_or_clip_changed (BroomePosePanel *self)
{
  broome_pose_panel_new_step (self);
  refresh (self);
}

static void
broome_pose_panel_dispose (GObject *object)
{
  broome_pose_panel_set_document (BROOME_POSE_PANEL (object), NULL);
  G_OBJECT_CLASS (broome_pose_panel_parent_class)->dispose (object);
}

static void
broome_pose_panel_class_init (BroomePosePanelClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = broome_pose_panel_dispose;

  g_type_ensure (BROOME_TYPE_EULER_FIELDS);
  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-pose-panel.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomePosePanel, stack);
  gtk_widget_class_bind_template_child (widget_class, BroomePosePanel, heading_label);
  gtk_widget_class_bind_template_child (widget_class, BroomePosePanel, state_label);
  gtk_widget_class_bind_template_child (widget_class, BroomePosePanel, fields);
  gtk_widget_class_bind_template_callback (widget_class, on_fields_changed);
}

static void
broome_pose_panel_init (BroomePosePanel *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  for (guint k = 0; k < 3; k++)
    g_signal_connect (broome_euler_fields_get_angle_spin (self->fields, k), "focus-in-event",
                      G_CALLBACK (on_spin_focus_in), self);
  g_signal_connect (broome_euler_fields_get_order_combo (self->fields), "notify::popup-shown",
                    G_CALLBACK (on_combo_popup), self);
  g_signal_connect (broome_euler_fields_get_interp_combo (self->fields), "notify::popup-shown",
                    G_CALLBACK (on_combo_popup), self);
  gtk_stack_set_visible_child_name (self->stack, "empty");
}

GtkWidget *
broome_pose_panel_new (void)
{
  return g_object_new (BROOME_TYPE_POSE_PANEL, NULL);
}

void
broome_pose_panel_set_document (BroomePosePanel *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_POSE_PANEL (self));
  g_return_if_fail (document == NULL || BROOME_IS_DOCUMENT (document));

  if (self->document == document)
    return;
  if (self->document != NULL)
    {
      g_clear_signal_handler (&self->pose_id, self->document);
      g_clear_signal_handler (&self->selection_id, self->document);
      g_clear_signal_handler (&self->clip_id, self->document);
      g_clear_object (&self->document);
    }
  if (document != NULL)
    {
      self->document = g_object_ref (document);
      /* Every change of time, clip, keys or preview ends in a new pose. */
      self->pose_id
          = g_signal_connect_swapped (document, "pose-changed", G_CALLBACK (refresh), self);
      self->selection_id = g_signal_connect_swapped (
          document, "notify::selected-bone", G_CALLBACK (on_selection_or_clip_changed), self);
      self->clip_id = g_signal_connect_swapped (document, "notify::current-clip",
                                                G_CALLBACK (on_selection_or_clip_changed), self);
    }
  self->merge_tag = 0;
  refresh (self);
}

BroomeEulerFields *
broome_pose_panel_get_fields (BroomePosePanel *self)
{
  g_return_val_if_fail (BROOME_IS_POSE_PANEL (self), NULL);
  return self->fields;
}

void
broome_pose_panel_new_step (BroomePosePanel *self)
{
  g_return_if_fail (BROOME_IS_POSE_PANEL (self));
  self->merge_tag = 0;
}
