/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The window's editing actions, their shortcuts and the keys the views pass to the timeline. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-clip-chooser.h"
#include "broome-key-edit.h"
#include "broome-playback.h"
#include "broome-pose-panel.h"
#include "broome-window-editing.h"

gboolean
broome_window_editing_insert_keyframe (BroomeWindow *window)
{
  BroomeDocument *document = broome_window_get_document (window);
  const BClip *clip = broome_document_get_clip (document);
  int bone = broome_document_get_selected_bone (document);
  BroomeRotationEdit edit;
  double time;

  if (bone < 0 || clip == NULL)
    return FALSE;
  time = CLAMP (b_clip_snap (clip, broome_document_get_current_time (document)), 0, clip->duration);
  broome_document_clear_preview (document);
  edit = broome_rotation_edit_at (document, (guint)bone, time);
  broome_rotation_edit_commit (document, &edit, _ ("Insert Keyframe"), 0);
  broome_document_set_current_time (document, time);
  broome_timeline_select_key (broome_window_get_timeline (window), (guint)bone, B_TRACK_ROTATION,
                              time, FALSE);
  return TRUE;
}

static BroomeTimeline *
timeline_of (gpointer window)
{
  return broome_window_get_timeline (BROOME_WINDOW (window));
}

static void
insert_keyframe_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  broome_window_editing_insert_keyframe (window);
}

/* The item stays enabled (a selected key is enough, with no bone): say why nothing opens. */
static void
edit_keyframe_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  if (!broome_timeline_edit_key (timeline_of (window)))
    broome_window_show_message (window, GTK_MESSAGE_INFO,
                                _ ("Select a bone or a rotation key to edit its keyframe."));
}

static void
delete_keys_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  broome_timeline_delete_selected (timeline_of (window));
}

static void
copy_keys_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  broome_timeline_copy (timeline_of (window));
}

static void
paste_keys_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  broome_timeline_paste (timeline_of (window));
}

static void
key_interpolation_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  BInterp interp;

  if (b_interp_from_name (g_variant_get_string (param, NULL), &interp))
    broome_timeline_set_selection_interp (timeline_of (window), interp);
}

static void
filter_euler_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  BroomeDocument *document = broome_window_get_document (window);
  gboolean all = g_str_equal (g_variant_get_string (param, NULL), "all");
  int bone = broome_document_get_selected_bone (document);
  guint changed;

  if (!all && bone < 0)
    return;
  changed = broome_keys_filter_euler (document, all ? -1 : bone);
  if (changed == 0)
    broome_window_show_message (window, GTK_MESSAGE_INFO,
                                _ ("The Euler angles are already continuous: nothing to filter."));
  else
    broome_window_hide_message (window);
}

static void
go_start_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  broome_document_set_current_time (broome_window_get_document (window), 0);
}

static void
go_end_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  BroomeDocument *document = broome_window_get_document (window);
  const BClip *clip = broome_document_get_clip (document);

  if (clip != NULL)
    broome_document_set_current_time (document, clip->duration);
}

static void
previous_key_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  broome_timeline_goto_key (timeline_of (window), -1);
}

static void
next_key_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  broome_timeline_goto_key (timeline_of (window), 1);
}

static void
rotate_tool_changed (GSimpleAction *action, GVariant *state, gpointer window)
{
  g_simple_action_set_state (action, state);
}

/* R: a rotation from where the pointer is, in the view under it (click to keep, Escape or the
 * right button to drop). */
static void
rotate_drag_activated (GSimpleAction *action, GVariant *param, gpointer window)
{
  BroomeQuadView *quad = broome_window_get_quad_view (window);
  BroomeViewport *target = NULL;

  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS && target == NULL; i++)
    {
      BroomeViewport *viewport = broome_quad_view_get_viewport (quad, i);
      GtkWidget *area = broome_viewport_get_area (viewport);
      GdkWindow *gdk_window = gtk_widget_get_window (area);
      GtkAllocation alloc;
      int x, y;

      if (!gtk_widget_get_mapped (area) || gdk_window == NULL)
        continue;
      /* The areas draw into the window's own GdkWindow: compare in its coordinates. */
      gdk_window_get_device_position (
          gdk_window,
          gdk_seat_get_pointer (gdk_display_get_default_seat (gtk_widget_get_display (area))), &x,
          &y, NULL);
      gtk_widget_get_allocation (area, &alloc);
      if (gtk_widget_get_has_window (area))
        alloc.x = alloc.y = 0;
      if (x >= alloc.x && y >= alloc.y && x < alloc.x + alloc.width && y < alloc.y + alloc.height)
        target = viewport;
    }
  if (target == NULL)
    target = broome_quad_view_get_active_viewport (quad);
  broome_viewport_begin_rotate (target);
}

static const GActionEntry entries[] = {
  { "insert-keyframe", insert_keyframe_activated },
  { "edit-keyframe", edit_keyframe_activated },
  { "delete-keys", delete_keys_activated },
  { "copy-keys", copy_keys_activated },
  { "paste-keys", paste_keys_activated },
  { "key-interpolation", key_interpolation_activated, "s" },
  { "filter-euler", filter_euler_activated, "s" },
  { "go-start", go_start_activated },
  { "go-end", go_end_activated },
  { "previous-key", previous_key_activated },
  { "next-key", next_key_activated },
  { "rotate-tool", NULL, NULL, "false", rotate_tool_changed },
  { "rotate-drag", rotate_drag_activated },
};

static void
update_enabled (BroomeWindow *window)
{
  BroomeDocument *document = broome_window_get_document (window);
  gboolean bone = broome_document_get_selected_bone (document) >= 0;
  static const char *const need_bone[] = { "insert-keyframe", "rotate-drag" };

  for (guint i = 0; i < G_N_ELEMENTS (need_bone); i++)
    g_simple_action_set_enabled (
        G_SIMPLE_ACTION (g_action_map_lookup_action (G_ACTION_MAP (window), need_bone[i])), bone);
}

/* Keys the timeline answers to that also work while a view has the keyboard (not in text fields,
 * lists or buttons, which have their own use for them). Runs before the window's own handling. */
static gboolean
on_key_press_event (GtkWidget *widget, GdkEventKey *event, gpointer data)
{
  BroomeWindow *window = BROOME_WINDOW (widget);
  GtkWidget *focus = gtk_window_get_focus (GTK_WINDOW (window));
  GdkModifierType mods = event->state & gtk_accelerator_get_default_mod_mask ();

  /* The bone list would take these for its type-ahead search and row toggling, but picking a
   * bone there and pressing I (or Space, R) is the common way to key it: they stay the
   * window's. Its arrows stay its own. */
  if (GTK_IS_TREE_VIEW (focus) && mods == 0)
    {
      const char *action = event->keyval == GDK_KEY_i        ? "insert-keyframe"
                           : event->keyval == GDK_KEY_r      ? "rotate-drag"
                           : event->keyval == GDK_KEY_space  ? "play"
                           : event->keyval == GDK_KEY_Delete ? "delete-keys"
                                                             : NULL;
      if (action == NULL)
        return GDK_EVENT_PROPAGATE;
      g_action_group_activate_action (G_ACTION_GROUP (window), action, NULL);
      return GDK_EVENT_STOP;
    }
  /* A view's area has the keyboard: the timeline's keys work there too. */
  if (focus != NULL
      && !(GTK_IS_DRAWING_AREA (focus) && gtk_widget_get_ancestor (focus, BROOME_TYPE_VIEWPORT)))
    return GDK_EVENT_PROPAGATE;
  if (mods != 0 && mods != GDK_SHIFT_MASK)
    return GDK_EVENT_PROPAGATE;
  switch (event->keyval)
    {
    case GDK_KEY_Left:
    case GDK_KEY_Right:
    case GDK_KEY_Up:
    case GDK_KEY_Down:
    case GDK_KEY_Return:
    case GDK_KEY_KP_Enter:
      return broome_timeline_handle_key (broome_window_get_timeline (window), event, FALSE);
    default:
      return GDK_EVENT_PROPAGATE;
    }
}

static void
on_playback_rate (BroomePlayback *playback, GParamSpec *pspec, BroomeWindow *window)
{
  broome_timeline_set_inbetween_rate (broome_window_get_timeline (window),
                                      broome_playback_get_rate (playback));
}

/* The shortcuts are the application's; a window gets its application only after it is
 * constructed, so they are set when it arrives. */
static void
set_accels (BroomeWindow *window)
{
  static const struct
  {
    const char *action;
    const char *accels[3];
  } accels[] = {
    { "win.insert-keyframe", { "i", NULL } },    { "win.play", { "space", NULL } },
    { "win.copy-keys", { "<Control>c", NULL } }, { "win.paste-keys", { "<Control>v", NULL } },
    { "win.delete-keys", { "Delete", NULL } },   { "win.rotate-drag", { "r", NULL } },
  };
  GtkApplication *app = gtk_window_get_application (GTK_WINDOW (window));

  if (app != NULL)
    for (guint i = 0; i < G_N_ELEMENTS (accels); i++)
      gtk_application_set_accels_for_action (app, accels[i].action, accels[i].accels);
}

void
broome_window_editing_init (BroomeWindow *window)
{
  static const char *const playback_props[][2] = {
    { "play", "playing" },
    { "loop", "loop" },
    { "playback-sampling", "sampling" },
  };
  BroomeDocument *document = broome_window_get_document (window);
  BroomePlayback *playback = broome_window_get_playback (window);
  GSettings *settings = broome_view_state_get_gsettings (
      broome_quad_view_get_view_state (broome_window_get_quad_view (window)));

  g_action_map_add_action_entries (G_ACTION_MAP (window), entries, G_N_ELEMENTS (entries), window);
  for (guint i = 0; i < G_N_ELEMENTS (playback_props); i++)
    {
      g_autoptr (GPropertyAction) action
          = g_property_action_new (playback_props[i][0], playback, playback_props[i][1]);
      g_action_map_add_action (G_ACTION_MAP (window), G_ACTION (action));
    }
  set_accels (window);
  g_signal_connect (window, "notify::application", G_CALLBACK (set_accels), NULL);

  broome_playback_set_settings (playback, settings);
  g_object_bind_property (playback, "playing",
                          broome_quad_view_get_view_state (broome_window_get_quad_view (window)),
                          "playing", G_BINDING_SYNC_CREATE);
  broome_playback_set_document (playback, document);
  broome_pose_panel_set_document (broome_window_get_pose_panel (window), document);
  broome_clip_chooser_set_settings (broome_window_get_clip_chooser (window), settings);
  broome_clip_chooser_set_document (broome_window_get_clip_chooser (window), document);
  g_signal_connect_object (playback, "notify::rate", G_CALLBACK (on_playback_rate), window, 0);
  on_playback_rate (playback, NULL, window);

  g_signal_connect_object (document, "notify::selected-bone", G_CALLBACK (update_enabled), window,
                           G_CONNECT_SWAPPED);
  update_enabled (window);
  g_signal_connect (window, "key-press-event", G_CALLBACK (on_key_press_event), NULL);
}
