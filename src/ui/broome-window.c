/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeWindow: the editor window, its actions and its title. */

#include "config.h"

#include <glib/gi18n.h>

#include "broome-window.h"
#include "broome-window-editing.h"
#include "broome-window-files.h"

struct _BroomeWindow
{
  GtkApplicationWindow parent_instance;

  /* template widgets */
  GtkHeaderBar *header_bar;
  GtkInfoBar *info_bar;
  GtkLabel *info_label;
  GtkPaned *main_paned;
  BroomeQuadView *quad_view;
  BroomeTimeline *timeline;
  BroomeOutliner *outliner;
  BroomeBoneProperties *bone_properties;
  BroomePosePanel *pose_panel;
  BroomePlayback *playback;
  BroomeClipChooser *clip_chooser;
  GtkMenuButton *primary_menu_button;

  /* owned */
  BroomeDocument *document;
  char *untitled_name;
  char *message;

  gboolean is_demo;
  gboolean placed; /* the side bar's width is set at the first allocation */
};

G_DEFINE_FINAL_TYPE (BroomeWindow, broome_window, GTK_TYPE_APPLICATION_WINDOW)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  N_PROPS
};

static GParamSpec *properties[N_PROPS];

/* The view-state properties that the window offers as stateful (check-box) actions. */
static const char *const display_toggles[] = {
  "onion-skin", "motion-trail", "compare", "gimbal-rings", "euler-display",
};

/* The subtitle names the clip being edited, then where the document is. */
static void
set_subtitle (BroomeWindow *self, const char *where)
{
  const BClip *clip = broome_document_get_clip (self->document);
  g_autofree char *text = NULL;

  if (clip != NULL && where != NULL)
    /* TRANSLATORS: header bar subtitle: the current clip's name, then the folder or save state */
    text = g_strdup_printf (_ ("%s · %s"), clip->name, where);
  else if (clip != NULL)
    text = g_strdup (clip->name);
  gtk_header_bar_set_subtitle (self->header_bar, text != NULL ? text : where);
}

static void
update_title (BroomeWindow *self)
{
  g_autofree char *name = NULL;
  g_autofree char *title = NULL;
  g_autofree char *window_title = NULL;
  GFile *file = broome_document_get_file (self->document);
  gboolean modified = broome_document_get_modified (self->document);

  if (file == NULL && self->untitled_name != NULL)
    name = g_strdup (self->untitled_name);
  else
    name = broome_document_dup_title (self->document);

  /* TRANSLATORS: the title of a document with unsaved changes */
  title = modified ? g_strdup_printf (_ ("• %s"), name) : g_strdup (name);
  /* TRANSLATORS: the window title for the window list: document name, application name */
  window_title = g_strdup_printf (_ ("%s — Broome"), title);
  /* The window copies its title into the header bar, so the bar's own title comes after. */
  gtk_window_set_title (GTK_WINDOW (self), window_title);
  gtk_header_bar_set_title (self->header_bar, title);

  if (file != NULL)
    {
      g_autoptr (GFile) parent = g_file_get_parent (file);
      g_autofree char *folder = parent ? g_file_get_parse_name (parent) : NULL;
      set_subtitle (self, folder);
    }
  else
    set_subtitle (self, modified ? _ ("Unsaved changes") : _ ("Not saved yet"));
}

static void
update_undo_actions (BroomeWindow *self)
{
  GAction *undo = g_action_map_lookup_action (G_ACTION_MAP (self), "undo");
  GAction *redo = g_action_map_lookup_action (G_ACTION_MAP (self), "redo");

  g_simple_action_set_enabled (G_SIMPLE_ACTION (undo), broome_document_can_undo (self->document));
  g_simple_action_set_enabled (G_SIMPLE_ACTION (redo), broome_document_can_redo (self->document));
}

static void
undo_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  BroomeWindow *self = user_data;
  broome_document_undo (self->document);
}

static void
redo_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  BroomeWindow *self = user_data;
  broome_document_redo (self->document);
}

static void
frame_all_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  BroomeWindow *self = user_data;
  broome_quad_view_frame_all (self->quad_view);
}

static void
frame_selected_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  BroomeWindow *self = user_data;
  broome_quad_view_frame_selected (self->quad_view);
}

static void
toggle_maximize_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  BroomeWindow *self = user_data;
  broome_quad_view_toggle_maximized (self->quad_view);
}

static void
view_preset_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  static const char *const names[B_VIEW_N_VIEWS] = { "front", "side", "top", "perspective" };
  BroomeWindow *self = user_data;
  const char *name = g_variant_get_string (param, NULL);

  for (int view = 0; view < B_VIEW_N_VIEWS; view++)
    if (g_str_equal (name, names[view]))
      {
        BroomeViewport *viewport = broome_quad_view_get_active_viewport (self->quad_view);
        broome_viewport_set_view (viewport, view);
        broome_viewport_frame_all (viewport);
      }
}

/* F10 (app accelerator): GTK 3 gives F10 only to menu bars, and the header bar's menu is none. */
static void
show_primary_menu_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  BroomeWindow *self = user_data;
  GtkToggleButton *button = GTK_TOGGLE_BUTTON (self->primary_menu_button);

  gtk_toggle_button_set_active (button, !gtk_toggle_button_get_active (button));
}

static const GActionEntry win_entries[] = {
  { "undo", undo_activated },
  { "redo", redo_activated },
  { "frame-all", frame_all_activated },
  { "frame-selected", frame_selected_activated },
  { "toggle-maximize", toggle_maximize_activated },
  { "view-preset", view_preset_activated, "s" },
  { "show-primary-menu", show_primary_menu_activated },
};

static void
on_info_bar_response (GtkInfoBar *info_bar, int response, BroomeWindow *self)
{
  broome_window_hide_message (self);
}

static void
on_outliner_message (BroomeOutliner *outliner, const char *text, BroomeWindow *self)
{
  broome_window_show_message (self, GTK_MESSAGE_WARNING, text);
}

static void
on_bone_properties_message (BroomeBoneProperties *panel, const char *text, BroomeWindow *self)
{
  broome_window_show_message (self, GTK_MESSAGE_WARNING, text);
}

/* The focused widget gets keys before the window's single-key accelerators (F, Home), so typing
 * a bone name never frames the view and the timeline can keep its own keys (Home, arrows):
 * gedit's order for text fields, used here for every widget. */
static gboolean
broome_window_key_press_event (GtkWidget *widget, GdkEventKey *event)
{
  GtkWindow *window = GTK_WINDOW (widget);

  if (gtk_window_propagate_key_event (window, event))
    return GDK_EVENT_STOP;
  if (gtk_window_activate_key (window, event))
    return GDK_EVENT_STOP;
  /* The window's own bindings (focus moves with Tab, F10 for the menu). */
  return GTK_WIDGET_CLASS (broome_window_parent_class)->key_press_event (widget, event);
}

#define SIDEBAR_WIDTH 320

/* The paned's position is in pixels from the left, and the side bar should keep its width
 * whatever the window's; so it is placed once the window knows its size. */
static void
broome_window_size_allocate (GtkWidget *widget, GtkAllocation *allocation)
{
  BroomeWindow *self = BROOME_WINDOW (widget);

  GTK_WIDGET_CLASS (broome_window_parent_class)->size_allocate (widget, allocation);
  if (!self->placed && allocation->width > 2 * SIDEBAR_WIDTH)
    {
      self->placed = TRUE;
      gtk_paned_set_position (self->main_paned,
                              gtk_widget_get_allocated_width (GTK_WIDGET (self->main_paned))
                                  - SIDEBAR_WIDTH);
    }
}

/* The views take the keyboard first (not the outliner, whose cursor would select a bone). */
static void
broome_window_map (GtkWidget *widget)
{
  BroomeWindow *self = BROOME_WINDOW (widget);
  BroomeViewport *viewport = broome_quad_view_get_active_viewport (self->quad_view);

  GTK_WIDGET_CLASS (broome_window_parent_class)->map (widget);
  if (gtk_window_get_focus (GTK_WINDOW (self)) == NULL
      || GTK_IS_TREE_VIEW (gtk_window_get_focus (GTK_WINDOW (self))))
    gtk_widget_grab_focus (broome_viewport_get_area (viewport));
}

static void
broome_window_set_document (BroomeWindow *self, BroomeDocument *document)
{
  g_assert (self->document == NULL);

  self->document = g_object_ref (document);
  g_signal_connect_object (document, "notify::modified", G_CALLBACK (update_title), self,
                           G_CONNECT_SWAPPED);
  g_signal_connect_object (document, "notify::file", G_CALLBACK (update_title), self,
                           G_CONNECT_SWAPPED);
  /* The subtitle shows the clip: another one, or this one renamed. */
  g_signal_connect_object (document, "notify::current-clip", G_CALLBACK (update_title), self,
                           G_CONNECT_SWAPPED);
  g_signal_connect_object (document, "changed", G_CALLBACK (update_title), self,
                           G_CONNECT_SWAPPED);
  g_signal_connect_object (document, "notify::can-undo", G_CALLBACK (update_undo_actions), self,
                           G_CONNECT_SWAPPED);
  g_signal_connect_object (document, "notify::can-redo", G_CALLBACK (update_undo_actions), self,
                           G_CONNECT_SWAPPED);

  broome_quad_view_set_document (self->quad_view, document);
  broome_timeline_set_document (self->timeline, document);
  broome_outliner_set_document (self->outliner, document);
  broome_bone_properties_set_document (self->bone_properties, document);
  update_title (self);
  update_undo_actions (self);
}

static void
broome_window_constructed (GObject *object)
{
  BroomeWindow *self = BROOME_WINDOW (object);
  BroomeViewState *state = broome_quad_view_get_view_state (self->quad_view);

  G_OBJECT_CLASS (broome_window_parent_class)->constructed (object);

  for (guint i = 0; i < G_N_ELEMENTS (display_toggles); i++)
    {
      g_autoptr (GPropertyAction) action
          = g_property_action_new (display_toggles[i], state, display_toggles[i]);
      g_action_map_add_action (G_ACTION_MAP (self), G_ACTION (action));
    }
  /* Open, Save, Export..., drag and drop, the close question and autosave. */
  broome_window_files_init (self);
  /* Keys, the timeline, playback, the Pose panel and clips. */
  broome_window_editing_init (self);
}

static void
broome_window_dispose (GObject *object)
{
  BroomeWindow *self = BROOME_WINDOW (object);

  g_clear_object (&self->document);
  G_OBJECT_CLASS (broome_window_parent_class)->dispose (object);
}

static void
broome_window_finalize (GObject *object)
{
  BroomeWindow *self = BROOME_WINDOW (object);

  g_free (self->untitled_name);
  g_free (self->message);
  G_OBJECT_CLASS (broome_window_parent_class)->finalize (object);
}

static void
broome_window_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  BroomeWindow *self = BROOME_WINDOW (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT:
      g_value_set_object (value, self->document);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_window_set_property (GObject *object, guint prop_id, const GValue *value, GParamSpec *pspec)
{
  BroomeWindow *self = BROOME_WINDOW (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT:
      broome_window_set_document (self, g_value_get_object (value));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_window_class_init (BroomeWindowClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->constructed = broome_window_constructed;
  object_class->dispose = broome_window_dispose;
  object_class->finalize = broome_window_finalize;
  object_class->get_property = broome_window_get_property;
  object_class->set_property = broome_window_set_property;
  widget_class->key_press_event = broome_window_key_press_event;
  widget_class->size_allocate = broome_window_size_allocate;
  widget_class->map = broome_window_map;

  properties[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, BROOME_TYPE_DOCUMENT,
                             G_PARAM_READWRITE | G_PARAM_CONSTRUCT_ONLY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, properties);

  g_type_ensure (BROOME_TYPE_QUAD_VIEW);
  g_type_ensure (BROOME_TYPE_TIMELINE);
  g_type_ensure (BROOME_TYPE_OUTLINER);
  g_type_ensure (BROOME_TYPE_BONE_PROPERTIES);
  g_type_ensure (BROOME_TYPE_POSE_PANEL);
  g_type_ensure (BROOME_TYPE_PLAYBACK);
  g_type_ensure (BROOME_TYPE_CLIP_CHOOSER);

  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-window.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, header_bar);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, info_bar);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, info_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, main_paned);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, quad_view);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, timeline);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, outliner);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, bone_properties);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, pose_panel);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, playback);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, clip_chooser);
  gtk_widget_class_bind_template_child (widget_class, BroomeWindow, primary_menu_button);
  gtk_widget_class_bind_template_callback (widget_class, on_info_bar_response);
  gtk_widget_class_bind_template_callback (widget_class, on_outliner_message);
  gtk_widget_class_bind_template_callback (widget_class, on_bone_properties_message);
}

static void
broome_window_init (BroomeWindow *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  g_action_map_add_action_entries (G_ACTION_MAP (self), win_entries, G_N_ELEMENTS (win_entries),
                                   self);
}

BroomeWindow *
broome_window_new (GtkApplication *application, BroomeDocument *document)
{
  g_return_val_if_fail (GTK_IS_APPLICATION (application), NULL);
  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), NULL);

  return g_object_new (BROOME_TYPE_WINDOW, "application", application, "document", document, NULL);
}

BroomeDocument *
broome_window_get_document (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->document;
}

void
broome_window_set_untitled_name (BroomeWindow *self, const char *name)
{
  g_return_if_fail (BROOME_IS_WINDOW (self));
  g_free (self->untitled_name);
  self->untitled_name = g_strdup (name);
  update_title (self);
}

gboolean
broome_window_is_pristine_demo (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), FALSE);
  return self->is_demo && !broome_document_get_modified (self->document)
         && broome_document_get_file (self->document) == NULL;
}

void
broome_window_set_is_demo (BroomeWindow *self, gboolean is_demo)
{
  g_return_if_fail (BROOME_IS_WINDOW (self));
  self->is_demo = is_demo;
}

void
broome_window_show_message (BroomeWindow *self, GtkMessageType type, const char *text)
{
  g_return_if_fail (BROOME_IS_WINDOW (self));
  g_return_if_fail (text != NULL);

  g_free (self->message);
  self->message = g_strdup (text);
  gtk_label_set_text (self->info_label, text);
  gtk_info_bar_set_message_type (self->info_bar, type);
  gtk_info_bar_set_revealed (self->info_bar, TRUE);
}

void
broome_window_hide_message (BroomeWindow *self)
{
  g_return_if_fail (BROOME_IS_WINDOW (self));
  g_clear_pointer (&self->message, g_free);
  gtk_info_bar_set_revealed (self->info_bar, FALSE);
}

const char *
broome_window_get_message (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->message;
}

GtkHeaderBar *
broome_window_get_header_bar (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->header_bar;
}

BroomeQuadView *
broome_window_get_quad_view (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->quad_view;
}

BroomeOutliner *
broome_window_get_outliner (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->outliner;
}

BroomeBoneProperties *
broome_window_get_bone_properties (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->bone_properties;
}

BroomeTimeline *
broome_window_get_timeline (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->timeline;
}

BroomePlayback *
broome_window_get_playback (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->playback;
}

BroomePosePanel *
broome_window_get_pose_panel (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->pose_panel;
}

BroomeClipChooser *
broome_window_get_clip_chooser (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->clip_chooser;
}

const char *
broome_window_get_untitled_name (BroomeWindow *self)
{
  g_return_val_if_fail (BROOME_IS_WINDOW (self), NULL);
  return self->untitled_name;
}
