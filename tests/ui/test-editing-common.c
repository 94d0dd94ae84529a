/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The editing tests' window, synthetic events and comparisons. */

#include "config.h"

#include <string.h>

#include "broome-keyframe-dialog.h"
#include "test-editing-common.h"

BroomeApplication *test_app;
BroomeWindow *test_window;

static guint32 event_time = 1000;

static gboolean
window_mapped (gpointer data)
{
  return gtk_widget_get_mapped (GTK_WIDGET (test_window))
         && gtk_widget_get_allocated_width (GTK_WIDGET (broome_window_get_timeline (test_window)))
                > 300;
}

gboolean
test_editing_init (int *argc, char ***argv)
{
  if (!test_gtk_init (argc, argv))
    return FALSE;
  test_app = test_application_new ();
  /* Away from the corner where the other window tests click for real (tests run side by side
   * on one 1920 x 1200 Xvfb, and events here are GDK's, not the pointer's). */
  test_window = test_activate_window (test_app, 920, 500);
  gtk_window_resize (GTK_WINDOW (test_window), 1000, 700);
  if (!test_wait_for (window_mapped, NULL))
    g_error ("the window never mapped");
  test_drain (10);
  return TRUE;
}

void
test_editing_finish (void)
{
  gtk_widget_destroy (GTK_WIDGET (test_window));
  test_drain (2);
  g_clear_object (&test_app);
}

BroomeDocument *
test_document (void)
{
  return broome_window_get_document (test_window);
}

void
test_reset_document (guint clip)
{
  BDocument *doc = test_demo ();
  GtkWidget *dialog;

  while ((dialog = test_find_dialog ()) != NULL)
    gtk_widget_destroy (dialog);
  broome_document_replace (test_document (), doc, NULL);
  broome_document_set_current_clip (test_document (), clip);
  broome_document_set_current_time (test_document (), 0);
  broome_timeline_clear_selection (broome_window_get_timeline (test_window));
  test_drain (3);
}

/* The GdkWindow that receives a widget's pointer events and the offset of the widget in it: a
 * widget with its own window, an input-only child window, or its parent's. */
static GdkWindow *
event_window (GtkWidget *widget, double *dx, double *dy)
{
  GdkWindow *window = gtk_widget_get_window (widget);
  GtkAllocation a;

  *dx = *dy = 0;
  if (gtk_widget_get_has_window (widget))
    return window;
  for (GList *l = gdk_window_peek_children (window); l != NULL; l = l->next)
    {
      gpointer user_data = NULL;
      gdk_window_get_user_data (l->data, &user_data);
      if (user_data == widget)
        return l->data;
    }
  gtk_widget_get_allocation (widget, &a);
  *dx = a.x;
  *dy = a.y;
  return window;
}

static GdkDevice *
pointer (void)
{
  return gdk_seat_get_pointer (gdk_display_get_default_seat (gdk_display_get_default ()));
}

static void
send_button (GtkWidget *widget, GdkEventType type, double x, double y, guint button, guint state)
{
  double dx, dy;
  GdkWindow *window = event_window (widget, &dx, &dy);
  GdkEvent *event = gdk_event_new (type);

  event->button.window = g_object_ref (window);
  event->button.send_event = TRUE;
  event->button.time = event_time++;
  event->button.x = x + dx;
  event->button.y = y + dy;
  event->button.button = button;
  event->button.state = state;
  gdk_event_set_device (event, pointer ());
  gtk_main_do_event (event);
  gdk_event_free (event);
}

void
test_press (GtkWidget *widget, double x, double y, guint button, guint state)
{
  send_button (widget, GDK_BUTTON_PRESS, x, y, button, state);
}

void
test_double_click (GtkWidget *widget, double x, double y)
{
  send_button (widget, GDK_BUTTON_PRESS, x, y, 1, 0);
  send_button (widget, GDK_BUTTON_RELEASE, x, y, 1, GDK_BUTTON1_MASK);
  send_button (widget, GDK_BUTTON_PRESS, x, y, 1, 0);
  send_button (widget, GDK_2BUTTON_PRESS, x, y, 1, 0);
  send_button (widget, GDK_BUTTON_RELEASE, x, y, 1, GDK_BUTTON1_MASK);
}

void
test_release (GtkWidget *widget, double x, double y, guint button, guint state)
{
  send_button (widget, GDK_BUTTON_RELEASE, x, y, button, state);
}

void
test_motion (GtkWidget *widget, double x, double y, guint state)
{
  double dx, dy;
  GdkWindow *window = event_window (widget, &dx, &dy);
  GdkEvent *event = gdk_event_new (GDK_MOTION_NOTIFY);

  event->motion.window = g_object_ref (window);
  event->motion.send_event = TRUE;
  event->motion.time = event_time++;
  event->motion.x = x + dx;
  event->motion.y = y + dy;
  event->motion.state = state;
  gdk_event_set_device (event, pointer ());
  gtk_main_do_event (event);
  gdk_event_free (event);
}

void
test_key (guint keyval, guint state)
{
  GdkWindow *window = gtk_widget_get_window (GTK_WIDGET (test_window));
  GdkKeymap *keymap = gdk_keymap_get_for_display (gdk_display_get_default ());
  GdkKeymapKey *keys = NULL;
  int n_keys = 0;

  for (int i = 0; i < 2; i++)
    {
      GdkEvent *event = gdk_event_new (i == 0 ? GDK_KEY_PRESS : GDK_KEY_RELEASE);
      event->key.window = g_object_ref (window);
      event->key.send_event = TRUE;
      event->key.time = event_time++;
      event->key.keyval = keyval;
      event->key.state = state;
      if (gdk_keymap_get_entries_for_keyval (keymap, keyval, &keys, &n_keys) && n_keys > 0)
        event->key.hardware_keycode = (guint16)keys[0].keycode;
      g_clear_pointer (&keys, g_free);
      gdk_event_set_device (
          event, gdk_seat_get_keyboard (gdk_display_get_default_seat (gdk_display_get_default ())));
      gtk_main_do_event (event);
      gdk_event_free (event);
    }
}

void
test_type (GtkWidget *entry, const char *text, gboolean commit)
{
  gtk_widget_grab_focus (entry);
  gtk_entry_set_text (GTK_ENTRY (entry), text);
  if (commit)
    {
      if (GTK_IS_SPIN_BUTTON (entry))
        gtk_spin_button_update (GTK_SPIN_BUTTON (entry));
      else
        gtk_widget_activate (entry);
    }
}

BPose *
test_pose_copy (const BPose *pose)
{
  BPose *copy = b_pose_new (pose->n_bones);
  memcpy (copy->local, pose->local, pose->n_bones * sizeof *pose->local);
  memcpy (copy->world, pose->world, pose->n_bones * sizeof *pose->world);
  return copy;
}

gboolean
test_pose_equal (const BPose *a, const BPose *b)
{
  return a->n_bones == b->n_bones && memcmp (a->local, b->local, a->n_bones * sizeof *a->local) == 0
         && memcmp (a->world, b->world, a->n_bones * sizeof *a->world) == 0;
}

GtkWidget *
test_find_dialog (void)
{
  GtkWidget *found = NULL;
  GList *toplevels = gtk_window_list_toplevels ();

  for (GList *l = toplevels; l != NULL && found == NULL; l = l->next)
    if (BROOME_IS_KEYFRAME_DIALOG (l->data))
      found = l->data;
  g_list_free (toplevels);
  return found;
}
