/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeBoneProperties: edits of the selected bone's name, parent, order and rest pose. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-bone-properties.h"
#include "broome-number-check.h"

#define DEG (G_PI / 180.0)

struct _BroomeBoneProperties
{
  GtkBin parent_instance;

  /* template widgets */
  GtkStack *stack;
  GtkEntry *name_entry;
  GtkComboBoxText *parent_combo;
  GtkComboBoxText *order_combo;
  GtkSpinButton *tx_spin;
  GtkSpinButton *ty_spin;
  GtkSpinButton *tz_spin;
  GtkLabel *rotation_heading;
  GtkLabel *r0_label;
  GtkLabel *r1_label;
  GtkLabel *r2_label;
  GtkSpinButton *r0_spin;
  GtkSpinButton *r1_spin;
  GtkSpinButton *r2_spin;
  GtkLabel *product_label;

  /* owned */
  BroomeDocument *document;

  int bone;          /* the bone shown, -1 for none */
  BEuler shown;      /* the rest rotation as last shown, the hint for the next decomposition */
  guint merge_tag;   /* one undo step per spin-button session */
  gboolean updating; /* set while widgets follow the document */
  gulong changed_id;
  gulong selection_id;
};

G_DEFINE_FINAL_TYPE (BroomeBoneProperties, broome_bone_properties, GTK_TYPE_BIN)

enum
{
  MESSAGE,
  N_SIGNALS
};

static guint signals[N_SIGNALS];

static const char *const axis_names[] = { "X", "Y", "Z" };

static const BBone *
current_bone (BroomeBoneProperties *self)
{
  if (self->document == NULL || self->bone < 0)
    return NULL;
  return b_skeleton_bone (broome_document_get_skeleton (self->document), (guint)self->bone);
}

static void
fill_parent_combo (BroomeBoneProperties *self, const BSkeleton *skeleton, const BBone *bone)
{
  char id[16];

  gtk_combo_box_text_remove_all (self->parent_combo);
  gtk_combo_box_text_append (self->parent_combo, "-1", _ ("None (a root)"));
  /* Only bones that would not make a cycle are offered. */
  for (guint i = 0; i < b_skeleton_n_bones (skeleton); i++)
    {
      if ((int)i == self->bone || b_skeleton_is_ancestor (skeleton, (guint)self->bone, i))
        continue;
      g_snprintf (id, sizeof id, "%u", i);
      gtk_combo_box_text_append (self->parent_combo, id, b_skeleton_bone (skeleton, i)->name);
    }
  g_snprintf (id, sizeof id, "%d", bone->parent);
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->parent_combo), id);
}

static void
show_rotation (BroomeBoneProperties *self, const BBone *bone, gboolean keep_hint)
{
  GtkSpinButton *spins[3] = { self->r0_spin, self->r1_spin, self->r2_spin };
  GtkLabel *labels[3] = { self->r0_label, self->r1_label, self->r2_label };
  g_autofree char *heading = NULL;
  g_autofree char *product = NULL;

  self->shown = keep_hint ? b_euler_from_quat_hint (bone->rest_rotation, bone->order, self->shown)
                          : b_euler_from_quat (bone->rest_rotation, bone->order);

  /* TRANSLATORS: heading; %s is an Euler order name such as XYZ */
  heading = g_strdup_printf (_ ("Rest rotation (degrees, %s)"), b_euler_order_name (bone->order));
  gtk_label_set_text (self->rotation_heading, heading);
  /* TRANSLATORS: %s is the matrix product of the order, e.g. Rz·Ry·Rx */
  product = g_strdup_printf (_ ("R = %s"), b_euler_order_product (bone->order));
  gtk_label_set_text (self->product_label, product);

  for (int k = 0; k < 3; k++)
    {
      const char *axis = axis_names[b_euler_order_axis (bone->order, k)];
      g_autofree char *name = NULL;
      g_autofree char *letter = NULL;

      /* TRANSLATORS: label of the k-th Euler angle: its number in the order and its axis */
      letter = g_strdup_printf (_ ("_%d: %s"), k + 1, axis);
      gtk_label_set_text_with_mnemonic (labels[k], letter);
      /* TRANSLATORS: accessible name of a spin button: the k-th angle of the order and its axis */
      name = g_strdup_printf (_ ("Rest rotation, angle %d about %s"), k + 1, axis);
      atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (spins[k])), name);
      gtk_spin_button_set_value (spins[k], self->shown.v[k] / DEG);
    }
}

static void
refresh (BroomeBoneProperties *self, gboolean keep_hint)
{
  const BSkeleton *skeleton;
  const BBone *bone;

  self->updating = TRUE;
  bone = current_bone (self);
  if (bone == NULL)
    gtk_stack_set_visible_child_name (self->stack, "empty");
  else
    {
      skeleton = broome_document_get_skeleton (self->document);
      gtk_stack_set_visible_child_name (self->stack, "bone");
      gtk_entry_set_text (self->name_entry, bone->name);
      fill_parent_combo (self, skeleton, bone);
      gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->order_combo),
                                   b_euler_order_name (bone->order));
      gtk_spin_button_set_value (self->tx_spin, bone->rest_translation.x);
      gtk_spin_button_set_value (self->ty_spin, bone->rest_translation.y);
      gtk_spin_button_set_value (self->tz_spin, bone->rest_translation.z);
      show_rotation (self, bone, keep_hint);
    }
  self->updating = FALSE;
}

static void
on_document_changed (BroomeDocument *document, guint changes, BroomeBoneProperties *self)
{
  if (changes & B_CHANGE_SKELETON)
    refresh (self, TRUE);
}

static void
on_selection_changed (BroomeBoneProperties *self)
{
  self->bone = broome_document_get_selected_bone (self->document);
  self->merge_tag = 0;
  refresh (self, FALSE);
}

static void
refuse (BroomeBoneProperties *self, const GError *error)
{
  g_signal_emit (self, signals[MESSAGE], 0, error->message);
  refresh (self, TRUE);
}

static void
commit_name (BroomeBoneProperties *self)
{
  g_autoptr (GError) error = NULL;

  if (self->updating || current_bone (self) == NULL)
    return;
  if (!broome_document_rename_bone (self->document, (guint)self->bone,
                                    gtk_entry_get_text (self->name_entry), &error))
    refuse (self, error);
}

static void
on_name_entry_activate (GtkEntry *entry, BroomeBoneProperties *self)
{
  commit_name (self);
}

static gboolean
on_name_entry_focus_out_event (GtkWidget *entry, GdkEventFocus *event, BroomeBoneProperties *self)
{
  commit_name (self);
  return GDK_EVENT_PROPAGATE;
}

static void
on_parent_combo_changed (GtkComboBox *combo, BroomeBoneProperties *self)
{
  g_autoptr (GError) error = NULL;
  const char *id = gtk_combo_box_get_active_id (combo);

  if (self->updating || current_bone (self) == NULL || id == NULL)
    return;
  if (!broome_document_reparent_bone (self->document, (guint)self->bone, atoi (id), &error))
    refuse (self, error);
}

static void
on_order_combo_changed (GtkComboBox *combo, BroomeBoneProperties *self)
{
  const char *id = gtk_combo_box_get_active_id (combo);
  const BBone *bone = current_bone (self);
  BEulerOrder order;

  if (self->updating || bone == NULL || id == NULL || !b_euler_order_from_name (id, &order)
      || order == bone->order)
    return;
  /* The same rotation shown in the new order, so no hint from the old numbers. */
  self->updating = TRUE;
  broome_document_push (self->document, b_command_set_bone_order ((guint)self->bone, order));
  self->updating = FALSE;
  refresh (self, FALSE);
}

/* A new undo step each time a field is entered; dragging or typing in it merges. */
static gboolean
on_spin_focus_in_event (GtkWidget *spin, GdkEventFocus *event, BroomeBoneProperties *self)
{
  self->merge_tag = 0;
  return GDK_EVENT_PROPAGATE;
}

static void
push_rest (BroomeBoneProperties *self, BVec3 translation, BQuat rotation)
{
  BCommand *cmd = b_command_set_rest ((guint)self->bone, translation, rotation);

  if (self->merge_tag == 0)
    self->merge_tag = b_command_new_merge_tag ();
  b_command_set_merge_tag (cmd, self->merge_tag);
  broome_document_push (self->document, cmd);
}

static void
on_translation_spin_value_changed (GtkSpinButton *spin, BroomeBoneProperties *self)
{
  const BBone *bone = current_bone (self);
  BVec3 t;

  if (self->updating || bone == NULL)
    return;
  /* Only the edited axis changes: the others keep every digit, and one beyond the fields'
   * range (a file's) is not clamped into the bone. */
  t = bone->rest_translation;
  *(spin == self->tx_spin ? &t.x : spin == self->ty_spin ? &t.y : &t.z)
      = gtk_spin_button_get_value (spin);
  push_rest (self, t, bone->rest_rotation);
}

static void
on_rotation_spin_value_changed (GtkSpinButton *spin, BroomeBoneProperties *self)
{
  const BBone *bone = current_bone (self);

  if (self->updating || bone == NULL)
    return;
  /* Remember the typed triple so the fields show it back, not a re-decomposition. */
  self->shown = b_euler (gtk_spin_button_get_value (self->r0_spin) * DEG,
                         gtk_spin_button_get_value (self->r1_spin) * DEG,
                         gtk_spin_button_get_value (self->r2_spin) * DEG);
  push_rest (self, bone->rest_translation, b_euler_to_quat (self->shown, bone->order));
}

static void
broome_bone_properties_dispose (GObject *object)
{
  BroomeBoneProperties *self = BROOME_BONE_PROPERTIES (object);

  broome_bone_properties_set_document (self, NULL);
  G_OBJECT_CLASS (broome_bone_properties_parent_class)->dispose (object);
}

static void
broome_bone_properties_class_init (BroomeBonePropertiesClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = broome_bone_properties_dispose;

  /* message (string): an edit was refused; the window shows why. */
  signals[MESSAGE] = g_signal_new ("message", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL,
                                   NULL, NULL, G_TYPE_NONE, 1, G_TYPE_STRING);

  gtk_widget_class_set_template_from_resource (
      widget_class, "/io/github/broome/Broome/broome-bone-properties.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, stack);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, name_entry);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, parent_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, order_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, tx_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, ty_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, tz_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, rotation_heading);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, r0_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, r1_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, r2_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, r0_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, r1_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, r2_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeBoneProperties, product_label);
  gtk_widget_class_bind_template_callback (widget_class, on_name_entry_activate);
  gtk_widget_class_bind_template_callback (widget_class, on_name_entry_focus_out_event);
  gtk_widget_class_bind_template_callback (widget_class, on_parent_combo_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_order_combo_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_spin_focus_in_event);
  gtk_widget_class_bind_template_callback (widget_class, on_translation_spin_value_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_rotation_spin_value_changed);
}

static void
broome_bone_properties_init (BroomeBoneProperties *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  /* Typed "inf" or an out-of-range number is refused or clamped with a message. */
  broome_number_check_all (GTK_WIDGET (self));
  self->bone = -1;

  /* Tait-Bryan orders first: they are what artists use; proper and rotating-frame after. */
  for (int pass = 0; pass < 2; pass++)
    for (int order = 0; order < B_EULER_N_ORDERS; order++)
      {
        gboolean common = !b_euler_order_is_proper (order) && !b_euler_order_is_rotating (order);
        g_autofree char *text = NULL;

        if (common != (pass == 0))
          continue;
        text = g_strdup_printf ("%s   %s", b_euler_order_name (order),
                                b_euler_order_product (order));
        gtk_combo_box_text_append (self->order_combo, b_euler_order_name (order), text);
      }
  gtk_stack_set_visible_child_name (self->stack, "empty");
}

GtkWidget *
broome_bone_properties_new (void)
{
  return g_object_new (BROOME_TYPE_BONE_PROPERTIES, NULL);
}

void
broome_bone_properties_set_document (BroomeBoneProperties *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_BONE_PROPERTIES (self));
  g_return_if_fail (document == NULL || BROOME_IS_DOCUMENT (document));

  if (self->document == document)
    return;
  if (self->document != NULL)
    {
      g_clear_signal_handler (&self->changed_id, self->document);
      g_clear_signal_handler (&self->selection_id, self->document);
      g_clear_object (&self->document);
    }
  self->bone = -1;
  if (document != NULL)
    {
      self->document = g_object_ref (document);
      self->changed_id
          = g_signal_connect (document, "changed", G_CALLBACK (on_document_changed), self);
      self->selection_id = g_signal_connect_swapped (document, "notify::selected-bone",
                                                     G_CALLBACK (on_selection_changed), self);
      self->bone = broome_document_get_selected_bone (document);
    }
  refresh (self, FALSE);
}
