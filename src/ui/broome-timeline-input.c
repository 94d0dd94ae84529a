/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The timeline's pointer and keyboard: scrubbing, selecting, rubber band, retiming drags (a
 * preview while dragging, one undo step on release), the wheel, keys, the context menu and the
 * tooltip. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-frame-log.h"
#include "broome-timeline-private.h"

#define CLICK_SLOP 3.0

static void
scrub_to (BroomeTimeline *self, double x)
{
  if (self->document == NULL)
    return;
  broome_frame_log ("scrub", "%.9g", broome_timeline_x_to_time (self, x));
  broome_document_scrub_to (self->document, broome_timeline_x_to_time (self, x));
}

/* The selection as it was when the rubber band started (Shift adds to it). */
static void
restore_rubber_base (BroomeTimeline *self)
{
  broome_timeline_selection_clear (self);
  for (guint i = 0; i < self->rubber_base->len; i++)
    broome_timeline_selection_add (self, &g_array_index (self->rubber_base, BroomeKeyRef, i));
}

void
broome_timeline_cancel_drag (BroomeTimeline *self)
{
  TlDrag drag = self->drag;

  self->drag = TL_DRAG_NONE;
  if (drag == TL_DRAG_KEYS && self->moved && self->document != NULL)
    broome_document_clear_preview (self->document);
  if (drag == TL_DRAG_RUBBER && self->rubber_base != NULL)
    restore_rubber_base (self);
  g_clear_pointer (&self->rubber_base, g_array_unref);
  self->moved = FALSE;
  broome_timeline_queue_redraw (self);
}

/* The keys a press on a marker means: the one key, or for the summary row every key there. */
static GArray *
pressed_keys (BroomeTimeline *self, const BroomeKeyRef *key, gboolean summary)
{
  GArray *keys = g_array_new (FALSE, FALSE, sizeof (BroomeKeyRef));

  if (summary)
    broome_timeline_keys_at_time (self, key->time, keys);
  else
    g_array_append_val (keys, *key);
  return keys;
}

static gboolean
all_selected (BroomeTimeline *self, GArray *keys)
{
  for (guint i = 0; i < keys->len; i++)
    {
      const BroomeKeyRef *k = &g_array_index (keys, BroomeKeyRef, i);
      if (!broome_timeline_is_selected (self, k->bone, k->kind, k->time))
        return FALSE;
    }
  return TRUE;
}

static void
add_to_selection (BroomeTimeline *self, GArray *keys)
{
  for (guint i = 0; i < keys->len; i++)
    {
      broome_timeline_selection_add (self, &g_array_index (keys, BroomeKeyRef, i));
    }
}

static GtkWidget *
context_menu (BroomeTimeline *self)
{
  static const char *const interps[][2] = {
    { N_ ("_Hold"), "hold" },
    { N_ ("_Euler"), "euler" },
    { N_ ("_Slerp"), "slerp" },
    { N_ ("_Cubic"), "cubic" },
  };
  g_autoptr (GMenu) menu = g_menu_new ();
  g_autoptr (GMenu) edit = g_menu_new ();
  g_autoptr (GMenu) interp = g_menu_new ();
  g_autoptr (GMenu) clipboard = g_menu_new ();
  g_autoptr (GMenu) filter = g_menu_new ();
  GtkWidget *widget;

  g_menu_append (edit, _ ("_Edit Keyframe…"), "win.edit-keyframe");
  for (guint i = 0; i < G_N_ELEMENTS (interps); i++)
    {
      g_autofree char *action = g_strdup_printf ("win.key-interpolation::%s", interps[i][1]);
      g_menu_append (interp, _ (interps[i][0]), action);
    }
  g_menu_append_submenu (edit, _ ("_Interpolation"), G_MENU_MODEL (interp));
  g_menu_append (clipboard, _ ("_Copy Keys"), "win.copy-keys");
  g_menu_append (clipboard, _ ("_Paste Keys"), "win.paste-keys");
  g_menu_append (clipboard, _ ("_Delete Keys"), "win.delete-keys");
  g_menu_append (filter, _ ("_Filter Euler Angles"), "win.filter-euler::selected");
  g_menu_append_section (menu, NULL, G_MENU_MODEL (edit));
  g_menu_append_section (menu, NULL, G_MENU_MODEL (clipboard));
  g_menu_append_section (menu, NULL, G_MENU_MODEL (filter));

  widget = gtk_menu_new_from_model (G_MENU_MODEL (menu));
  /* Attached, so the menu finds the window's actions through the timeline. */
  gtk_menu_attach_to_widget (GTK_MENU (widget), GTK_WIDGET (self), NULL);
  return widget;
}

static gboolean
destroy_menu (gpointer menu)
{
  gtk_widget_destroy (menu);
  return G_SOURCE_REMOVE;
}

static void
on_menu_deactivate (GtkMenuShell *menu, gpointer data)
{
  /* The activated item's action runs after deactivate: destroy later. */
  g_idle_add_full (G_PRIORITY_LOW, destroy_menu, g_object_ref (menu), g_object_unref);
}

gboolean
broome_timeline_button_press (GtkWidget *widget, GdkEventButton *event)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  const BClip *clip = broome_timeline_clip (self);
  gboolean shift = (event->state & GDK_SHIFT_MASK) != 0;
  BroomeKeyRef key;
  gboolean summary = FALSE;
  gboolean on_key;
  int row;

  gtk_widget_grab_focus (widget);
  if (clip == NULL)
    return GDK_EVENT_STOP;

  on_key = broome_timeline_key_at (self, event->x, event->y, &key, &summary);
  if (event->type == GDK_2BUTTON_PRESS && event->button == GDK_BUTTON_PRIMARY)
    {
      if (on_key)
        {
          broome_timeline_cancel_drag (self);
          if (!summary || key.kind == B_TRACK_ROTATION)
            broome_timeline_select_key (self, key.bone, key.kind, key.time, FALSE);
          broome_timeline_edit_key (self);
        }
      return GDK_EVENT_STOP;
    }
  if (event->type != GDK_BUTTON_PRESS)
    return GDK_EVENT_STOP;

  self->press_x = self->pointer_x = event->x;
  self->press_y = self->pointer_y = event->y;
  self->moved = FALSE;
  self->press_shift = shift;
  self->toggle_on_release = FALSE;
  self->drag_dt = 0;

  if (event->button == GDK_BUTTON_SECONDARY)
    {
      GtkWidget *menu;
      if (on_key)
        {
          g_autoptr (GArray) keys = pressed_keys (self, &key, summary);
          if (!all_selected (self, keys))
            {
              broome_timeline_selection_clear (self);
              add_to_selection (self, keys);
              broome_timeline_selection_changed (self);
            }
        }
      menu = context_menu (self);
      g_signal_connect (menu, "deactivate", G_CALLBACK (on_menu_deactivate), NULL);
      gtk_menu_popup_at_pointer (GTK_MENU (menu), (GdkEvent *)event);
      return GDK_EVENT_STOP;
    }
  if (event->button != GDK_BUTTON_PRIMARY)
    return GDK_EVENT_PROPAGATE;

  if (event->y < BROOME_TIMELINE_RULER_HEIGHT && event->x >= TL_HEADER_WIDTH)
    {
      self->drag = TL_DRAG_SCRUB;
      scrub_to (self, event->x);
      return GDK_EVENT_STOP;
    }
  row = broome_timeline_row_at (self, event->y);
  if (event->x < TL_HEADER_WIDTH)
    {
      /* The names column selects the bone, as the outliner does. */
      if (row >= 0 && g_array_index (self->rows, int, row) >= 0)
        broome_document_set_selected_bone (self->document, g_array_index (self->rows, int, row));
      return GDK_EVENT_STOP;
    }
  if (on_key)
    {
      g_autoptr (GArray) keys = pressed_keys (self, &key, summary);
      self->drag = TL_DRAG_KEYS;
      self->press_key = key;
      if (shift && all_selected (self, keys))
        self->toggle_on_release = TRUE;
      else
        {
          if (!shift && !all_selected (self, keys))
            broome_timeline_selection_clear (self);
          add_to_selection (self, keys);
        }
      broome_timeline_selection_changed (self);
      return GDK_EVENT_STOP;
    }
  self->drag = TL_DRAG_RUBBER;
  self->rubber_base = g_array_new (FALSE, FALSE, sizeof (BroomeKeyRef));
  if (shift)
    g_array_append_vals (self->rubber_base, self->selection->data, self->selection->len);
  return GDK_EVENT_STOP;
}

/* The retime a drag to x means: the pressed key lands on the key-rate grid unless Shift is
 * held, and every selected key moves by as much. */
static double
drag_offset (BroomeTimeline *self, double x, gboolean free)
{
  const BClip *clip = broome_timeline_clip (self);
  double dt = broome_timeline_x_to_time_unclamped (self, x)
              - broome_timeline_x_to_time_unclamped (self, self->press_x);

  if (!free && clip != NULL)
    dt = b_clip_snap (clip, self->press_key.time + dt) - self->press_key.time;
  return dt;
}

gboolean
broome_timeline_motion_notify (GtkWidget *widget, GdkEventMotion *event)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  gboolean shift = (event->state & GDK_SHIFT_MASK) != 0;

  self->pointer_x = event->x;
  self->pointer_y = event->y;
  if (self->drag == TL_DRAG_NONE)
    return GDK_EVENT_PROPAGATE;
  if (!self->moved && hypot (event->x - self->press_x, event->y - self->press_y) > CLICK_SLOP)
    self->moved = TRUE;

  switch (self->drag)
    {
    case TL_DRAG_SCRUB:
      scrub_to (self, event->x);
      break;
    case TL_DRAG_KEYS:
      if (self->moved)
        {
          double dt = drag_offset (self, event->x, shift);
          self->toggle_on_release = FALSE;
          self->drag_dt = broome_keys_preview_move (
              self->document, (BroomeKeyRef *)self->selection->data, self->selection->len, dt);
          broome_timeline_queue_redraw (self);
        }
      break;
    case TL_DRAG_RUBBER:
      if (self->moved)
        {
          g_autoptr (GArray) inside = NULL;
          restore_rubber_base (self);
          inside = g_array_new (FALSE, FALSE, sizeof (BroomeKeyRef));
          broome_timeline_keys_in_rect (self, self->press_x, self->press_y, event->x, event->y,
                                        inside);
          add_to_selection (self, inside);
          broome_timeline_selection_changed (self);
        }
      break;
    case TL_DRAG_NONE:
    default:
      break;
    }
  return GDK_EVENT_STOP;
}

gboolean
broome_timeline_button_release (GtkWidget *widget, GdkEventButton *event)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  TlDrag drag = self->drag;
  gboolean moved = self->moved;

  if (event->button != GDK_BUTTON_PRIMARY || drag == TL_DRAG_NONE)
    return GDK_EVENT_PROPAGATE;
  self->drag = TL_DRAG_NONE;
  self->moved = FALSE;

  if (drag == TL_DRAG_KEYS)
    {
      if (moved)
        {
          guint n = self->selection->len;
          g_autofree BroomeKeyRef *keys = g_memdup2 (self->selection->data, n * sizeof *keys);
          g_autofree BroomeKeyRef *moved_keys = g_new (BroomeKeyRef, MAX (n, 1));
          double dt = self->drag_dt;

          broome_document_clear_preview (self->document);
          if (dt != 0 && broome_keys_move (self->document, keys, n, dt, moved_keys))
            broome_timeline_set_selection (self, moved_keys, n);
        }
      else if (self->toggle_on_release)
        {
          gboolean summary = FALSE;
          BroomeKeyRef key;
          if (broome_timeline_key_at (self, self->press_x, self->press_y, &key, &summary))
            {
              g_autoptr (GArray) keys = pressed_keys (self, &key, summary);
              for (guint i = 0; i < keys->len; i++)
                broome_timeline_selection_remove (self, &g_array_index (keys, BroomeKeyRef, i));
            }
        }
    }
  else if (drag == TL_DRAG_RUBBER)
    {
      if (!moved && !self->press_shift)
        broome_timeline_selection_clear (self);
      g_clear_pointer (&self->rubber_base, g_array_unref);
    }
  self->toggle_on_release = FALSE;
  /* A scrub leaves the selection and the rows as they were: the playhead is drawn over the
   * layer kept of them. */
  if (drag != TL_DRAG_SCRUB)
    broome_timeline_selection_changed (self);
  return GDK_EVENT_STOP;
}

static void
zoom_at (BroomeTimeline *self, double x, double factor)
{
  double t = broome_timeline_x_to_time_unclamped (self, x);
  double pps = broome_timeline_pixels_per_second (self) * factor;

  broome_timeline_set_zoom (self, pps);
  /* The time under the pointer stays under it. */
  if (self->zoom > 0)
    broome_timeline_set_scroll (self, t - (x - TL_HEADER_WIDTH - TL_MARGIN) / self->zoom);
}

static void
scroll_time (BroomeTimeline *self, double pixels)
{
  if (self->zoom > 0)
    broome_timeline_set_scroll (self, self->scroll_time + pixels / self->zoom);
}

static gboolean
rows_overflow (BroomeTimeline *self)
{
  return self->rows->len * TL_ROW_HEIGHT + 4
         > gtk_widget_get_allocated_height (GTK_WIDGET (self)) - BROOME_TIMELINE_RULER_HEIGHT;
}

gboolean
broome_timeline_scroll (GtkWidget *widget, GdkEventScroll *event)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  gboolean ctrl = (event->state & GDK_CONTROL_MASK) != 0;
  gboolean shift = (event->state & GDK_SHIFT_MASK) != 0;
  double dx = 0, dy = 0;

  switch (event->direction)
    {
    case GDK_SCROLL_UP:
      dy = -1;
      break;
    case GDK_SCROLL_DOWN:
      dy = 1;
      break;
    case GDK_SCROLL_LEFT:
      dx = -1;
      break;
    case GDK_SCROLL_RIGHT:
      dx = 1;
      break;
    case GDK_SCROLL_SMOOTH:
    default:
      if (!gdk_event_get_scroll_deltas ((GdkEvent *)event, &dx, &dy))
        return GDK_EVENT_PROPAGATE;
      break;
    }

  if (ctrl)
    zoom_at (self, event->x, pow (1.2, -(dy != 0 ? dy : dx)));
  else if (shift || dx != 0 || !rows_overflow (self))
    scroll_time (self, 40 * (dx != 0 ? dx : dy));
  else
    {
      self->scroll_y += dy * TL_ROW_HEIGHT;
      broome_timeline_set_scroll (self, self->scroll_time);
    }
  return GDK_EVENT_STOP;
}

static void
select_all (BroomeTimeline *self)
{
  g_autoptr (GArray) all = g_array_new (FALSE, FALSE, sizeof (BroomeKeyRef));
  const BClip *clip = broome_timeline_clip (self);

  if (clip == NULL)
    return;
  for (guint row = 0; row < self->rows->len; row++)
    {
      int bone = g_array_index (self->rows, int, row);
      if (bone < 0)
        continue;
      for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
        {
          const BTrack *track = b_clip_track (clip, (guint)bone, kind);
          for (guint i = 0; i < b_track_n_keys (track); i++)
            {
              BroomeKeyRef ref = { (guint)bone, kind, b_track_time (track, i) };
              g_array_append_val (all, ref);
            }
        }
    }
  broome_timeline_set_selection (self, (BroomeKeyRef *)all->data, all->len);
}

gboolean
broome_timeline_handle_key (BroomeTimeline *self, GdkEventKey *event, gboolean home_end)
{
  const BClip *clip;
  GdkModifierType mods = event->state & gtk_accelerator_get_default_mod_mask ();

  g_return_val_if_fail (BROOME_IS_TIMELINE (self), FALSE);
  clip = broome_timeline_clip (self);
  if (clip == NULL)
    return FALSE;

  if (mods == GDK_CONTROL_MASK && (event->keyval == GDK_KEY_a || event->keyval == GDK_KEY_A))
    {
      select_all (self);
      return TRUE;
    }
  if (mods != 0 && mods != GDK_SHIFT_MASK)
    return FALSE;

  switch (event->keyval)
    {
    case GDK_KEY_Left:
    case GDK_KEY_KP_Left:
      broome_timeline_step (self, mods == GDK_SHIFT_MASK ? -10 : -1);
      return TRUE;
    case GDK_KEY_Right:
    case GDK_KEY_KP_Right:
      broome_timeline_step (self, mods == GDK_SHIFT_MASK ? 10 : 1);
      return TRUE;
    case GDK_KEY_Up:
    case GDK_KEY_KP_Up:
      broome_timeline_goto_key (self, -1);
      return TRUE;
    case GDK_KEY_Down:
    case GDK_KEY_KP_Down:
      broome_timeline_goto_key (self, 1);
      return TRUE;
    case GDK_KEY_Home:
    case GDK_KEY_KP_Home:
      if (!home_end)
        return FALSE;
      broome_document_set_current_time (self->document, 0);
      return TRUE;
    case GDK_KEY_End:
    case GDK_KEY_KP_End:
      if (!home_end)
        return FALSE;
      broome_document_set_current_time (self->document, clip->duration);
      return TRUE;
    case GDK_KEY_Return:
    case GDK_KEY_KP_Enter:
    case GDK_KEY_ISO_Enter:
      return broome_timeline_edit_key (self);
    case GDK_KEY_Delete:
    case GDK_KEY_KP_Delete:
    case GDK_KEY_BackSpace:
      broome_timeline_delete_selected (self);
      return TRUE;
    case GDK_KEY_Escape:
      if (self->drag != TL_DRAG_NONE)
        broome_timeline_cancel_drag (self);
      else
        broome_timeline_clear_selection (self);
      return TRUE;
    default:
      return FALSE;
    }
}

gboolean
broome_timeline_key_press (GtkWidget *widget, GdkEventKey *event)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);

  if (broome_timeline_handle_key (self, event, TRUE))
    return GDK_EVENT_STOP;
  return GTK_WIDGET_CLASS (g_type_class_peek (GTK_TYPE_DRAWING_AREA))
      ->key_press_event (widget, event);
}

gboolean
broome_timeline_query_tooltip (GtkWidget *widget, int x, int y, gboolean keyboard,
                               GtkTooltip *tooltip)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  const BClip *clip = broome_timeline_clip (self);
  BroomeKeyRef key;
  gboolean summary = FALSE;
  g_autofree char *text = NULL;

  if (clip == NULL || self->drag != TL_DRAG_NONE)
    return FALSE;
  if (!keyboard && broome_timeline_key_at (self, x, y, &key, &summary))
    {
      const BBone *bone = b_skeleton_bone (broome_document_get_skeleton (self->document), key.bone);
      const BTrack *track = b_clip_track (clip, key.bone, key.kind);
      int i = b_track_find_key (track, key.time, 1e-9);
      static const char *const kinds[] = { N_ ("rotation"), N_ ("translation"), N_ ("scale") };
      static const char *const interps[]
          = { N_ ("hold"), N_ ("Euler lerp"), N_ ("slerp"), N_ ("cubic") };
      if (summary)
        /* TRANSLATORS: tooltip of a summary-row key: the time in seconds and the frame */
        text = g_strdup_printf (_ ("Keys at %.3f s (frame %g)\nDrag to retime every key here"),
                                key.time, round (key.time * clip->key_rate * 100) / 100);
      else
        /* TRANSLATORS: tooltip of a key: bone, channel, time, frame, interpolation */
        text = g_strdup_printf (_ ("%s, %s key at %.3f s (frame %g), %s\nDouble-click to edit; "
                                   "drag to retime (Shift: off the key grid)"),
                                bone->name, _ (kinds[key.kind]), key.time,
                                round (key.time * clip->key_rate * 100) / 100,
                                i >= 0 ? _ (interps[b_track_key (track, (guint)i)->interp]) : "");
    }
  else if (y < BROOME_TIMELINE_RULER_HEIGHT && x >= TL_HEADER_WIDTH)
    text = g_strdup (_ ("Drag to scrub. Left and Right step one frame, Up and Down jump between "
                        "keys, Home and End go to the ends"));
  else
    text = g_strdup (_ ("Keys: ◆ slerp, ■ hold, ▲ Euler lerp, ● cubic; smaller marks are "
                        "translation and scale. Ticks between keys are the frames playback "
                        "samples. Ctrl+wheel zooms, Shift+wheel scrolls."));
  gtk_tooltip_set_text (tooltip, text);
  return TRUE;
}
