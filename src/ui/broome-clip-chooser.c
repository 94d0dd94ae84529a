/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeClipChooser: pick, add, duplicate, rename and delete clips through commands. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-clip-chooser.h"
#include "broome-number-check.h"

#define DEFAULT_KEY_RATE 10.0

struct _BroomeClipChooser
{
  GtkBin parent_instance;

  /* template widgets */
  GtkMenuButton *button;
  GtkLabel *button_label;
  GtkListBox *list;
  GtkWidget *delete_button;
  GtkEntry *name_entry;
  GtkSpinButton *duration_spin;
  GtkSpinButton *rate_spin;
  GtkToggleButton *loop_check;

  /* owned */
  BroomeDocument *document;
  GSettings *settings;

  gboolean updating;
  guint props_tag; /* one undo step while the same field is dragged */
  gulong changed_id;
  gulong clip_id;
};

G_DEFINE_FINAL_TYPE (BroomeClipChooser, broome_clip_chooser, GTK_TYPE_BIN)

static const BClip *
current_clip (BroomeClipChooser *self)
{
  const BDocument *model = broome_document_get_model (self->document);
  guint i = broome_document_get_current_clip (self->document);
  return i < b_document_n_clips (model) ? b_document_clip (model, i) : NULL;
}

static GtkWidget *
clip_row (const BClip *clip, gboolean current)
{
  GtkWidget *row = gtk_list_box_row_new ();
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 8);
  GtkWidget *check = gtk_image_new_from_icon_name ("object-select-symbolic", GTK_ICON_SIZE_MENU);
  GtkWidget *name = gtk_label_new (clip->name);
  g_autofree char *details_text = NULL;
  GtkWidget *details;

  /* TRANSLATORS: a clip in the clip list: duration in seconds, key rate, and whether it loops */
  details_text
      = g_strdup_printf (clip->loop ? _ ("%g s · %g keys/s · loops") : _ ("%g s · %g keys/s"),
                         clip->duration, clip->key_rate);
  details = gtk_label_new (details_text);
  gtk_style_context_add_class (gtk_widget_get_style_context (details), "dim-label");
  gtk_widget_set_opacity (check, current ? 1 : 0);
  gtk_label_set_xalign (GTK_LABEL (name), 0);
  gtk_label_set_ellipsize (GTK_LABEL (name), PANGO_ELLIPSIZE_END);
  gtk_widget_set_hexpand (name, TRUE);
  gtk_container_add (GTK_CONTAINER (box), check);
  gtk_container_add (GTK_CONTAINER (box), name);
  gtk_container_add (GTK_CONTAINER (box), details);
  g_object_set (box, "margin", 6, NULL);
  gtk_container_add (GTK_CONTAINER (row), box);
  atk_object_set_name (gtk_widget_get_accessible (row), clip->name);
  gtk_widget_show_all (row);
  return row;
}

static void
refresh (BroomeClipChooser *self)
{
  const BDocument *model;
  const BClip *clip;
  g_autofree char *tooltip = NULL;
  GList *children;

  children = gtk_container_get_children (GTK_CONTAINER (self->list));
  for (GList *l = children; l != NULL; l = l->next)
    gtk_widget_destroy (l->data);
  g_list_free (children);
  if (self->document == NULL)
    return;

  self->updating = TRUE;
  model = broome_document_get_model (self->document);
  for (guint i = 0; i < b_document_n_clips (model); i++)
    gtk_container_add (GTK_CONTAINER (self->list),
                       clip_row (b_document_clip (model, i),
                                 i == broome_document_get_current_clip (self->document)));
  clip = current_clip (self);
  if (clip != NULL)
    {
      gtk_label_set_text (self->button_label, clip->name);
      /* TRANSLATORS: tooltip of the clip button; %s is the current clip's name */
      tooltip = g_strdup_printf (_ ("Clip “%s”: choose, add, duplicate, rename or delete clips"),
                                 clip->name);
      gtk_widget_set_tooltip_text (GTK_WIDGET (self->button), tooltip);
      atk_object_set_description (gtk_widget_get_accessible (GTK_WIDGET (self->button)),
                                  clip->name);
      if (g_strcmp0 (gtk_entry_get_text (self->name_entry), clip->name) != 0
          && !gtk_widget_has_focus (GTK_WIDGET (self->name_entry)))
        gtk_entry_set_text (self->name_entry, clip->name);
      gtk_spin_button_set_value (self->duration_spin, clip->duration);
      gtk_spin_button_set_value (self->rate_spin, clip->key_rate);
      gtk_toggle_button_set_active (self->loop_check, clip->loop);
    }
  gtk_widget_set_sensitive (self->delete_button, b_document_n_clips (model) > 1);
  self->updating = FALSE;
}

static void
on_document_changed (BroomeDocument *document, guint changes, BroomeClipChooser *self)
{
  if (changes & B_CHANGE_CLIPS)
    refresh (self);
}

static void
on_clip_changed (BroomeClipChooser *self)
{
  self->props_tag = 0;
  refresh (self);
}

/* A name no clip has: base, or "base 2", "base 3", ... */
static char *
unique_name (const BDocument *model, const char *base)
{
  if (b_document_find_clip (model, base) < 0)
    return g_strdup (base);
  for (guint n = 2;; n++)
    {
      g_autofree char *name = g_strdup_printf ("%s %u", base, n);
      if (b_document_find_clip (model, name) < 0)
        return g_steal_pointer (&name);
    }
}

static void
push_new_clip (BroomeClipChooser *self, BClip *clip, const char *label)
{
  const BDocument *model = broome_document_get_model (self->document);
  guint index = b_document_n_clips (model);

  broome_document_begin_group (self->document, label);
  broome_document_push (self->document, b_command_add_clip (clip, G_MAXUINT));
  broome_document_end_group (self->document);
  if (index < b_document_n_clips (model))
    broome_document_set_current_clip (self->document, index);
}

gboolean
broome_clip_chooser_add (BroomeClipChooser *self)
{
  const BDocument *model;
  double rate = DEFAULT_KEY_RATE;
  g_autofree char *name = NULL;

  g_return_val_if_fail (BROOME_IS_CLIP_CHOOSER (self), FALSE);
  if (self->document == NULL)
    return FALSE;
  model = broome_document_get_model (self->document);
  if (self->settings != NULL)
    rate = g_settings_get_double (self->settings, "key-rate");
  /* TRANSLATORS: the name of a new clip (a number follows when it is taken) */
  name = unique_name (model, _ ("Clip"));
  push_new_clip (self,
                 b_clip_new (name, 1.0, rate > 0 ? rate : DEFAULT_KEY_RATE,
                             b_skeleton_n_bones (model->skeleton)),
                 _ ("Add Clip"));
  return TRUE;
}

gboolean
broome_clip_chooser_duplicate (BroomeClipChooser *self)
{
  const BClip *clip;
  BClip *copy;
  g_autofree char *base = NULL;
  g_autofree char *name = NULL;

  g_return_val_if_fail (BROOME_IS_CLIP_CHOOSER (self), FALSE);
  if (self->document == NULL || (clip = current_clip (self)) == NULL)
    return FALSE;
  /* TRANSLATORS: the name of a duplicated clip; %s is the original's name */
  base = g_strdup_printf (_ ("%s copy"), clip->name);
  name = unique_name (broome_document_get_model (self->document), base);
  copy = b_clip_copy (clip);
  b_clip_set_name (copy, name);
  push_new_clip (self, copy, _ ("Duplicate Clip"));
  return TRUE;
}

gboolean
broome_clip_chooser_delete (BroomeClipChooser *self)
{
  g_autoptr (BCommand) cmd = NULL;

  g_return_val_if_fail (BROOME_IS_CLIP_CHOOSER (self), FALSE);
  if (self->document == NULL)
    return FALSE;
  cmd = b_command_remove_clip (broome_document_get_current_clip (self->document));
  if (!b_command_check (cmd, broome_document_get_model (self->document)))
    return FALSE;
  broome_document_push (self->document, g_steal_pointer (&cmd));
  return TRUE;
}

gboolean
broome_clip_chooser_rename (BroomeClipChooser *self, const char *name, GError **error)
{
  const BDocument *model;
  const BClip *clip;
  g_autofree char *stripped = NULL;
  int existing;

  g_return_val_if_fail (BROOME_IS_CLIP_CHOOSER (self), FALSE);
  g_return_val_if_fail (name != NULL, FALSE);
  if (self->document == NULL || (clip = current_clip (self)) == NULL)
    return FALSE;
  model = broome_document_get_model (self->document);
  stripped = g_strstrip (g_strdup (name));
  if (g_strcmp0 (stripped, clip->name) == 0)
    return TRUE;
  if (*stripped == '\0')
    {
      g_set_error_literal (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA, _ ("A clip needs a name."));
      return FALSE;
    }
  existing = b_document_find_clip (model, stripped);
  if (existing >= 0)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                   _ ("There is already a clip called “%s”."), stripped);
      return FALSE;
    }
  broome_document_push (
      self->document,
      b_command_rename_clip (broome_document_get_current_clip (self->document), stripped));
  return TRUE;
}

static void
on_list_row_activated (GtkListBox *list, GtkListBoxRow *row, BroomeClipChooser *self)
{
  int index = gtk_list_box_row_get_index (row);
  if (self->document != NULL && index >= 0)
    broome_document_set_current_clip (self->document, (guint)index);
}

static void
on_add_button_clicked (GtkButton *button, BroomeClipChooser *self)
{
  broome_clip_chooser_add (self);
}

static void
on_duplicate_button_clicked (GtkButton *button, BroomeClipChooser *self)
{
  broome_clip_chooser_duplicate (self);
}

static void
on_delete_button_clicked (GtkButton *button, BroomeClipChooser *self)
{
  broome_clip_chooser_delete (self);
}

static void
on_name_entry_activate (GtkEntry *entry, BroomeClipChooser *self)
{
  g_autoptr (GError) error = NULL;

  if (!broome_clip_chooser_rename (self, gtk_entry_get_text (entry), &error) && error != NULL)
    {
      gtk_style_context_add_class (gtk_widget_get_style_context (GTK_WIDGET (entry)),
                                   GTK_STYLE_CLASS_ERROR);
      gtk_widget_set_tooltip_text (GTK_WIDGET (entry), error->message);
    }
}

static void
on_name_entry_changed (GtkEditable *entry, BroomeClipChooser *self)
{
  gtk_style_context_remove_class (gtk_widget_get_style_context (GTK_WIDGET (entry)),
                                  GTK_STYLE_CLASS_ERROR);
  gtk_widget_set_tooltip_text (GTK_WIDGET (entry), _ ("Rename the clip: type and press Enter"));
}

static void
on_props_changed (GtkWidget *widget, BroomeClipChooser *self)
{
  const BClip *clip;
  BCommand *cmd;
  double duration, rate;
  gboolean loop;

  if (self->updating || self->document == NULL || (clip = current_clip (self)) == NULL)
    return;
  duration = gtk_spin_button_get_value (self->duration_spin);
  rate = gtk_spin_button_get_value (self->rate_spin);
  loop = gtk_toggle_button_get_active (self->loop_check);
  if (duration == clip->duration && rate == clip->key_rate && loop == clip->loop)
    return;
  cmd = b_command_set_clip_props (broome_document_get_current_clip (self->document), duration, rate,
                                  loop);
  /* Dragging a spin button is one undo step; the loop check box is its own. */
  if (GTK_IS_SPIN_BUTTON (widget))
    {
      if (self->props_tag == 0)
        self->props_tag = b_command_new_merge_tag ();
      b_command_set_merge_tag (cmd, self->props_tag);
    }
  else
    self->props_tag = 0;
  if (!b_command_check (cmd, broome_document_get_model (self->document)))
    {
      b_command_free (cmd);
      refresh (self);
      return;
    }
  broome_document_push (self->document, cmd);
}

static void
on_popover_closed (GtkPopover *popover, BroomeClipChooser *self)
{
  self->props_tag = 0;
}

static void
broome_clip_chooser_dispose (GObject *object)
{
  BroomeClipChooser *self = BROOME_CLIP_CHOOSER (object);

  broome_clip_chooser_set_document (self, NULL);
  g_clear_object (&self->settings);
  G_OBJECT_CLASS (broome_clip_chooser_parent_class)->dispose (object);
}

static void
broome_clip_chooser_class_init (BroomeClipChooserClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = broome_clip_chooser_dispose;

  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-clip-chooser.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeClipChooser, button);
  gtk_widget_class_bind_template_child (widget_class, BroomeClipChooser, button_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeClipChooser, list);
  gtk_widget_class_bind_template_child (widget_class, BroomeClipChooser, delete_button);
  gtk_widget_class_bind_template_child (widget_class, BroomeClipChooser, name_entry);
  gtk_widget_class_bind_template_child (widget_class, BroomeClipChooser, duration_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeClipChooser, rate_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomeClipChooser, loop_check);
  gtk_widget_class_bind_template_callback (widget_class, on_list_row_activated);
  gtk_widget_class_bind_template_callback (widget_class, on_add_button_clicked);
  gtk_widget_class_bind_template_callback (widget_class, on_duplicate_button_clicked);
  gtk_widget_class_bind_template_callback (widget_class, on_delete_button_clicked);
  gtk_widget_class_bind_template_callback (widget_class, on_name_entry_activate);
  gtk_widget_class_bind_template_callback (widget_class, on_name_entry_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_props_changed);
}

static void
broome_clip_chooser_init (BroomeClipChooser *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  /* Typed "inf" or an out-of-range number is refused or clamped with a message. */
  broome_number_check_all (GTK_WIDGET (gtk_menu_button_get_popover (self->button)));
  g_signal_connect (gtk_menu_button_get_popover (self->button), "closed",
                    G_CALLBACK (on_popover_closed), self);
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->name_entry)), _ ("Name"));
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->duration_spin)),
                       _ ("Duration"));
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->rate_spin)), _ ("Key rate"));
}

GtkWidget *
broome_clip_chooser_new (void)
{
  return g_object_new (BROOME_TYPE_CLIP_CHOOSER, NULL);
}

void
broome_clip_chooser_set_document (BroomeClipChooser *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_CLIP_CHOOSER (self));
  g_return_if_fail (document == NULL || BROOME_IS_DOCUMENT (document));

  if (self->document == document)
    return;
  if (self->document != NULL)
    {
      g_clear_signal_handler (&self->changed_id, self->document);
      g_clear_signal_handler (&self->clip_id, self->document);
      g_clear_object (&self->document);
    }
  if (document != NULL)
    {
      self->document = g_object_ref (document);
      self->changed_id
          = g_signal_connect (document, "changed", G_CALLBACK (on_document_changed), self);
      self->clip_id = g_signal_connect_swapped (document, "notify::current-clip",
                                                G_CALLBACK (on_clip_changed), self);
    }
  refresh (self);
}

void
broome_clip_chooser_set_settings (BroomeClipChooser *self, GSettings *settings)
{
  g_return_if_fail (BROOME_IS_CLIP_CHOOSER (self));
  g_set_object (&self->settings, settings);
}

GtkMenuButton *
broome_clip_chooser_get_button (BroomeClipChooser *self)
{
  g_return_val_if_fail (BROOME_IS_CLIP_CHOOSER (self), NULL);
  return self->button;
}
