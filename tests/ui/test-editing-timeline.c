/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The timeline, playback and the arcball under X, driven by pointer and key events: dragging
 * on the ruler scrubs (the pose follows, the rows stay as drawn), dragging keys retimes them on
 * the key grid (Shift: anywhere) in one undo step, rubber band and Shift-click selection,
 * copy/paste onto another bone and time, interpolation changes, the keyboard, the kept drawing;
 * playback keeps real time from the frame clock and holds keys on request; an arcball drag keys
 * the bone in one step and shows in the Pose panel. Skipped without an X display. */

#include "config.h"

#include <math.h>
#include <string.h>

#include "broome-key-edit.h"
#include "broome-rotate-drag.h"
#include "broome-timeline-private.h"
#include "test-editing-common.h"

static BroomeTimeline *
timeline (void)
{
  return broome_window_get_timeline (test_window);
}

static int
bone_named (const char *name)
{
  return b_skeleton_find (broome_document_get_skeleton (test_document ()), name);
}

static const BTrack *
model_track (guint bone, BTrackKind kind)
{
  const BDocument *model = broome_document_get_model (test_document ());
  return b_clip_track (b_document_clip (model, broome_document_get_current_clip (test_document ())),
                       bone, kind);
}

static gboolean
has_key (guint bone, double time)
{
  return b_track_find_key (model_track (bone, B_TRACK_ROTATION), time, 1e-9) >= 0;
}

/* ---- the timeline ---------------------------------------------------------------------- */

/* Counts the pose's changes signalled as a scrub's (broome_document_is_scrubbing). */
static void
count_scrubbed (BroomeDocument *document, guint *n)
{
  if (broome_document_is_scrubbing (document))
    (*n)++;
}

static void
test_ruler_drag_scrubs (void)
{
  GtkWidget *widget = GTK_WIDGET (timeline ());
  g_autoptr (BPose) before = NULL;
  double y = BROOME_TIMELINE_RULER_HEIGHT / 2;
  guint scrubbed = 0;
  gulong counter;

  test_reset_document (0);
  before = test_pose_copy (broome_document_get_pose (test_document ()));
  test_drain (5);
  gtk_widget_queue_draw (widget);
  test_drain (5);
  g_assert_true (timeline ()->layer_valid);
  counter = g_signal_connect (test_document (), "pose-changed", G_CALLBACK (count_scrubbed),
                              &scrubbed);
  test_press (widget, broome_timeline_time_to_x (timeline (), 0.1), y, 1, 0);
  g_assert_cmpfloat (fabs (broome_document_get_current_time (test_document ()) - 0.1), <, 0.005);
  for (int i = 2; i <= 7; i++)
    {
      double t = 0.1 * i;
      test_motion (widget, broome_timeline_time_to_x (timeline (), t), y, GDK_BUTTON1_MASK);
      /* At once: the document's time, and with it the pose every view draws. */
      g_assert_cmpfloat (fabs (broome_document_get_current_time (test_document ()) - t), <, 0.005);
    }
  test_release (widget, broome_timeline_time_to_x (timeline (), 0.7), y, 1, GDK_BUTTON1_MASK);
  g_signal_handler_disconnect (test_document (), counter);
  /* The press and every move, as scrubs (the views' ghosts wait for them to rest), and the
   * flag only while each change is signalled. */
  g_assert_cmpuint (scrubbed, ==, 7);
  g_assert_false (broome_document_is_scrubbing (test_document ()));
  g_assert_false (test_pose_equal (before, broome_document_get_pose (test_document ())));
  /* Only the playhead moved: the rows and keys are painted from the layer kept of them (drawing
   * them again took milliseconds of every click). */
  g_assert_true (timeline ()->layer_valid);
  /* Scrubbing is not an edit. */
  g_assert_false (broome_document_can_undo (test_document ()));
  /* The accessible description tells where the playhead is. */
  g_assert_nonnull (
      strstr (atk_object_get_description (gtk_widget_get_accessible (widget)), "0.70 s"));
  g_assert_cmpstr (atk_object_get_name (gtk_widget_get_accessible (widget)), ==, "Timeline");
}

static void
drag_key (guint bone, double from, double to, guint state)
{
  GtkWidget *widget = GTK_WIDGET (timeline ());
  double y = broome_timeline_bone_y (timeline (), (int)bone);
  double x0 = broome_timeline_time_to_x (timeline (), from);
  double x1 = broome_timeline_time_to_x (timeline (), to);

  g_assert_cmpfloat (y, >, 0);
  test_press (widget, x0, y, 1, state);
  for (int i = 1; i <= 8; i++)
    test_motion (widget, x0 + (x1 - x0) * i / 8, y, state | GDK_BUTTON1_MASK);
  test_release (widget, x1, y, 1, state | GDK_BUTTON1_MASK);
}

static void
test_retime_drag (void)
{
  g_autoptr (BDocument) before = NULL;
  guint bone;
  guint n;

  test_reset_document (1); /* wave: keys every 0.1 s over 2 s */
  bone = (guint)bone_named ("hand_R");
  broome_document_set_selected_bone (test_document (), (int)bone);
  /* Room to move: the keys at 0.6 and 0.7 go. */
  broome_timeline_select_key (timeline (), bone, B_TRACK_ROTATION, 0.6, FALSE);
  broome_timeline_select_key (timeline (), bone, B_TRACK_ROTATION, 0.7, TRUE);
  broome_timeline_delete_selected (timeline ());
  test_drain (2);
  before = b_document_copy (broome_document_get_model (test_document ()));

  /* Dropped near 0.63: snapped to the key rate's 0.6. */
  drag_key (bone, 0.5, 0.632, 0);
  test_drain (2);
  g_assert_false (has_key (bone, 0.5));
  g_assert_true (has_key (bone, 0.6));
  g_assert_false (broome_document_has_preview (test_document ()));
  const BroomeKeyRef *sel = broome_timeline_get_selection (timeline (), &n);
  g_assert_cmpuint (n, ==, 1);
  g_assert_cmpfloat (sel[0].time, ==, 0.6);
  /* One undo step for the whole drag. */
  g_assert_true (broome_document_undo (test_document ()));
  g_assert_true (b_document_equal (broome_document_get_model (test_document ()), before));

  /* With Shift: off the grid, where the pointer went (to a pixel). */
  drag_key (bone, 0.5, 0.632, GDK_SHIFT_MASK);
  test_drain (2);
  const BTrack *track = model_track (bone, B_TRACK_ROTATION);
  int moved = b_track_find_segment (track, 0.65);
  g_assert_cmpfloat (fabs (b_track_time (track, (guint)moved) - 0.632), <,
                     1.5
                         / (broome_timeline_time_to_x (timeline (), 1)
                            - broome_timeline_time_to_x (timeline (), 0)));
  g_assert_false (has_key (bone, 0.5));
  g_assert_true (broome_document_undo (test_document ()));
  g_assert_true (b_document_equal (broome_document_get_model (test_document ()), before));
}

static void
test_select_rubber_band_and_shift (void)
{
  GtkWidget *widget = GTK_WIDGET (timeline ());
  guint bone, n;
  double y;

  test_reset_document (1);
  bone = (guint)bone_named ("head");
  broome_document_set_selected_bone (test_document (), (int)bone);
  test_drain (2);
  y = broome_timeline_bone_y (timeline (), (int)bone);
  /* A band from 0.25 s to 0.75 s across the head's row: the five keys inside. */
  test_press (widget, broome_timeline_time_to_x (timeline (), 0.25), y - 6, 1, 0);
  test_motion (widget, broome_timeline_time_to_x (timeline (), 0.5), y, GDK_BUTTON1_MASK);
  test_motion (widget, broome_timeline_time_to_x (timeline (), 0.75), y + 6, GDK_BUTTON1_MASK);
  test_release (widget, broome_timeline_time_to_x (timeline (), 0.75), y + 6, 1, GDK_BUTTON1_MASK);
  broome_timeline_get_selection (timeline (), &n);
  g_assert_cmpuint (n, ==, 5);
  /* Shift-click takes one away, and a plain click selects just the one. */
  test_press (widget, broome_timeline_time_to_x (timeline (), 0.5), y, 1, GDK_SHIFT_MASK);
  test_release (widget, broome_timeline_time_to_x (timeline (), 0.5), y, 1,
                GDK_SHIFT_MASK | GDK_BUTTON1_MASK);
  broome_timeline_get_selection (timeline (), &n);
  g_assert_cmpuint (n, ==, 4);
  test_press (widget, broome_timeline_time_to_x (timeline (), 1.2), y, 1, 0);
  test_release (widget, broome_timeline_time_to_x (timeline (), 1.2), y, 1, GDK_BUTTON1_MASK);
  const BroomeKeyRef *sel = broome_timeline_get_selection (timeline (), &n);
  g_assert_cmpuint (n, ==, 1);
  g_assert_cmpfloat (fabs (sel[0].time - 1.2), <, 1e-9);

  /* Interpolation of the selection: one step. */
  broome_timeline_set_selection_interp (timeline (), B_INTERP_CUBIC);
  const BTrack *track = model_track (bone, B_TRACK_ROTATION);
  g_assert_cmpint (b_track_key (track, (guint)b_track_find_key (track, 1.2, 1e-9))->interp, ==,
                   B_INTERP_CUBIC);
  g_assert_true (broome_document_undo (test_document ()));
  track = model_track (bone, B_TRACK_ROTATION);
  g_assert_cmpint (b_track_key (track, (guint)b_track_find_key (track, 1.2, 1e-9))->interp, ==,
                   B_INTERP_SLERP);
}

/* Ctrl+C on a head key, then Ctrl+V with the playhead elsewhere and another bone selected. */
static void
test_copy_paste (void)
{
  guint head, neck;
  const BTrack *track;
  BQuat copied;

  test_reset_document (1);
  head = (guint)bone_named ("head");
  neck = (guint)bone_named ("neck");
  track = model_track (head, B_TRACK_ROTATION);
  copied = b_track_key (track, (guint)b_track_find_key (track, 0.4, 1e-9))->value.q;
  broome_timeline_select_key (timeline (), head, B_TRACK_ROTATION, 0.4, FALSE);
  gtk_widget_grab_focus (GTK_WIDGET (timeline ()));
  test_key (GDK_KEY_c, GDK_CONTROL_MASK);
  broome_document_set_selected_bone (test_document (), (int)neck);
  broome_document_set_current_time (test_document (), 1.3);
  test_key (GDK_KEY_v, GDK_CONTROL_MASK);
  test_drain (2);
  g_test_message ("after keys: %u", b_track_n_keys (model_track (neck, B_TRACK_ROTATION)));
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "copy-keys", NULL);
  g_test_message ("sel bone %d", broome_document_get_selected_bone (test_document ()));
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "paste-keys", NULL);
  g_test_message ("focus %s", G_OBJECT_TYPE_NAME (gtk_window_get_focus (GTK_WINDOW (test_window))));
  track = model_track (neck, B_TRACK_ROTATION);
  g_assert_cmpuint (b_track_n_keys (track), ==, 1);
  g_assert_cmpfloat (fabs (b_track_time (track, 0) - 1.3), <, 1e-9);
  g_assert_cmpfloat (b_quat_angle_between (b_track_key (track, 0)->value.q, copied), <, 1e-12);
  /* The pasted key is the new selection; undo takes it away in one step. */
  guint n;
  const BroomeKeyRef *sel = broome_timeline_get_selection (timeline (), &n);
  g_assert_cmpuint (n, ==, 1);
  g_assert_cmpuint (sel[0].bone, ==, neck);
  g_assert_true (broome_document_undo (test_document ()));
  g_assert_cmpuint (b_track_n_keys (model_track (neck, B_TRACK_ROTATION)), ==, 0);
}

static void
test_keyboard (void)
{
  BroomeDocument *document = test_document ();
  guint bone;

  test_reset_document (1);
  bone = (guint)bone_named ("upper_arm_L"); /* one key, at 0 */
  broome_document_set_selected_bone (document, (int)bone);
  gtk_widget_grab_focus (GTK_WIDGET (timeline ()));
  test_key (GDK_KEY_Right, 0);
  g_assert_cmpfloat (broome_document_get_current_time (document), ==, 0.1);
  test_key (GDK_KEY_Right, 0);
  test_key (GDK_KEY_Left, 0);
  g_assert_cmpfloat (broome_document_get_current_time (document), ==, 0.1);
  test_key (GDK_KEY_End, 0);
  g_assert_cmpfloat (broome_document_get_current_time (document), ==, 2);
  test_key (GDK_KEY_Home, 0);
  g_assert_cmpfloat (broome_document_get_current_time (document), ==, 0);

  /* Up and Down: the selected bone's keys. */
  broome_document_set_selected_bone (document, bone_named ("head"));
  broome_document_set_current_time (document, 0.33);
  test_key (GDK_KEY_Down, 0);
  g_assert_cmpfloat (fabs (broome_document_get_current_time (document) - 0.4), <, 1e-12);
  test_key (GDK_KEY_Up, 0);
  test_key (GDK_KEY_Up, 0);
  g_assert_cmpfloat (fabs (broome_document_get_current_time (document) - 0.2), <, 1e-12);

  /* I keys the playhead, Delete takes the selection away, Ctrl+Z and Ctrl+Shift+Z. */
  broome_document_set_selected_bone (document, bone_named ("neck"));
  broome_document_set_current_time (document, 0.6);
  test_key (GDK_KEY_i, 0);
  g_assert_true (has_key ((guint)bone_named ("neck"), 0.6));
  test_key (GDK_KEY_Delete, 0);
  g_assert_false (has_key ((guint)bone_named ("neck"), 0.6));
  test_key (GDK_KEY_z, GDK_CONTROL_MASK);
  g_assert_true (has_key ((guint)bone_named ("neck"), 0.6));
  test_key (GDK_KEY_z, GDK_CONTROL_MASK | GDK_SHIFT_MASK);
  g_assert_false (has_key ((guint)bone_named ("neck"), 0.6));

  /* From the bone list too, where I would otherwise start a type-ahead search. */
  gtk_widget_grab_focus (
      GTK_WIDGET (broome_outliner_get_tree_view (broome_window_get_outliner (test_window))));
  broome_document_set_current_time (document, 0.8);
  test_key (GDK_KEY_i, 0);
  g_assert_true (has_key ((guint)bone_named ("neck"), 0.8));
  gtk_widget_grab_focus (GTK_WIDGET (timeline ()));

  /* Enter edits the selected key; the same keys work while a view has the keyboard. */
  broome_timeline_select_key (timeline (), (guint)bone_named ("head"), B_TRACK_ROTATION, 0.2,
                              FALSE);
  test_key (GDK_KEY_Return, 0);
  test_drain (2);
  g_assert_nonnull (test_find_dialog ());
  gtk_dialog_response (GTK_DIALOG (test_find_dialog ()), GTK_RESPONSE_CANCEL);
  test_drain (2);
  gtk_widget_grab_focus (broome_viewport_get_area (
      broome_quad_view_get_viewport (broome_window_get_quad_view (test_window), 0)));
  broome_document_set_current_time (document, 0.5);
  test_key (GDK_KEY_Right, 0);
  g_assert_cmpfloat (fabs (broome_document_get_current_time (document) - 0.6), <, 1e-12);
  /* Not in a text field: the Pose panel's angle takes the arrow itself. */
  GtkWidget *spin = GTK_WIDGET (broome_euler_fields_get_angle_spin (
      broome_pose_panel_get_fields (broome_window_get_pose_panel (test_window)), 0));
  gtk_widget_grab_focus (spin);
  test_key (GDK_KEY_Right, 0);
  test_key (GDK_KEY_i, 0);
  g_assert_cmpfloat (fabs (broome_document_get_current_time (document) - 0.6), <, 1e-12);
  g_assert_false (has_key ((guint)bone_named ("neck"), 0.6));
}

static void
test_zoom_scroll (void)
{
  GtkWidget *widget = GTK_WIDGET (timeline ());
  GdkEvent *event;
  double x, t;

  test_reset_document (1);
  x = broome_timeline_time_to_x (timeline (), 1.0);
  event = gdk_event_new (GDK_SCROLL);
  event->scroll.window = g_object_ref (gtk_widget_get_window (widget));
  event->scroll.send_event = TRUE;
  event->scroll.direction = GDK_SCROLL_UP;
  event->scroll.state = GDK_CONTROL_MASK;
  event->scroll.x = x;
  event->scroll.y = 40;
  gdk_event_set_device (
      event, gdk_seat_get_pointer (gdk_display_get_default_seat (gdk_display_get_default ())));
  for (int i = 0; i < 3; i++)
    gtk_main_do_event (event);
  g_assert_cmpfloat (broome_timeline_get_zoom (timeline ()), >, 0);
  /* Zoomed about the pointer: 1 s stays under it. */
  g_assert_cmpfloat (fabs (broome_timeline_time_to_x (timeline (), 1.0) - x), <, 1e-6);
  t = broome_timeline_get_scroll (timeline ());
  event->scroll.state = GDK_SHIFT_MASK;
  event->scroll.direction = GDK_SCROLL_DOWN;
  gtk_main_do_event (event);
  g_assert_cmpfloat (broome_timeline_get_scroll (timeline ()), >, t);
  gdk_event_free (event);
  broome_timeline_set_zoom (timeline (), 0);
}

/* ---- playback -------------------------------------------------------------------------- */

static gboolean
two_seconds_passed (gpointer data)
{
  return g_get_monotonic_time () - *(gint64 *)data >= 2 * G_USEC_PER_SEC;
}

typedef struct
{
  gint64 last;
  gint64 longest; /* the longest gap between two frames seen */
} FrameGaps;

static void
on_frame_update (GdkFrameClock *clock, FrameGaps *gaps)
{
  gint64 now = gdk_frame_clock_get_frame_time (clock);
  if (gaps->last != 0)
    gaps->longest = MAX (gaps->longest, now - gaps->last);
  gaps->last = now;
}

/* Two seconds of wall time play two seconds of the clip. The time comes from the frame clock,
 * t0 + (frame time - first frame time), so it is exact against the clock (no accumulated
 * drift), and off the wall only by the playback frame it is quantised to and the display frames
 * it starts and stops in (measured here: Mesa's software GL draws slowly). */
static void
test_playback_real_time (void)
{
  BroomePlayback *playback = broome_window_get_playback (test_window);
  BroomeDocument *document = test_document ();
  GdkFrameClock *clock = gtk_widget_get_frame_clock (GTK_WIDGET (playback));
  FrameGaps gaps = { 0, 0 };
  gint64 wall_start, wall_end, first_frame, last_frame;
  double rate = 30;
  gulong id;

  test_reset_document (1);
  broome_document_push (document, b_command_set_clip_props (1, 5.0, 10, FALSE));
  broome_document_set_current_time (document, 0.5);
  broome_playback_set_rate (playback, rate);
  broome_playback_set_loop (playback, FALSE);
  id = g_signal_connect (clock, "update", G_CALLBACK (on_frame_update), &gaps);
  wall_start = g_get_monotonic_time ();
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "play", NULL);
  g_assert_true (broome_playback_get_playing (playback));
  /* One event at a time: while playing, frames keep the queue from ever running dry. */
  while (!two_seconds_passed (&wall_start))
    g_main_context_iteration (NULL, TRUE);
  wall_end = g_get_monotonic_time ();
  /* The clock reports a predicted time between frames; the last frame is what was shown. */
  last_frame = gaps.last;
  broome_playback_pause (playback);
  g_signal_handler_disconnect (clock, id);

  double shown = broome_document_get_current_time (document) - 0.5;
  double played = broome_playback_get_played_time (playback) - 0.5;
  double wall = (double)(wall_end - wall_start) / G_USEC_PER_SEC;
  double frame = (double)gaps.longest / G_USEC_PER_SEC;
  first_frame = broome_playback_get_start_frame_time (playback);
  g_test_message ("wall %.4f s, played %.4f s, shown %.4f s, longest frame %.4f s", wall, played,
                  shown, frame);
  /* Exactly the clock's time since the first frame: nothing summed frame by frame. */
  g_assert_cmpfloat (fabs (played - (double)(last_frame - first_frame) / G_USEC_PER_SEC), <, 1e-9);
  /* Shown: the played time quantised down to the playback rate. */
  g_assert_cmpfloat (played - shown, >=, 0);
  g_assert_cmpfloat (played - shown, <, 1 / rate + 1e-9);
  g_assert_cmpfloat (fabs (shown * rate - round (shown * rate)), <, 1e-6);
  /* Against the monotonic clock at the frame shown last: the clip advanced as much, less the
   * playback frame it is quantised to and the wait for the first display frame after Play
   * (at most one frame). GDK smooths its frame times onto the display's cadence, so the first
   * frame's time may lie a little before Play (less than a frame). */
  double wall_shown = (double)(last_frame - wall_start) / G_USEC_PER_SEC;
  double latency = (double)(first_frame - wall_start) / G_USEC_PER_SEC;
  g_test_message ("wall at the last frame %.4f s, first frame after %.4f s", wall_shown, latency);
  g_assert_cmpfloat (latency, >, -frame);
  g_assert_cmpfloat (latency, <=, frame + 0.02);
  /* (from a first frame before Play, the clip may be ahead of the wall by that much) */
  g_assert_cmpfloat (shown, <=, wall_shown - MIN (latency, 0) + 1e-9);
  g_assert_cmpfloat (wall_shown - shown, <, 1 / rate + frame + 0.02);
  g_assert_cmpfloat (wall, >=, 2);
}

/* The timeline as it paints now, RGB24. */
static cairo_surface_t *
paint_timeline (void)
{
  GtkWidget *widget = GTK_WIDGET (timeline ());
  cairo_surface_t *image = cairo_image_surface_create (CAIRO_FORMAT_RGB24,
                                                       gtk_widget_get_allocated_width (widget),
                                                       gtk_widget_get_allocated_height (widget));
  cairo_t *cr = cairo_create (image);

  gtk_widget_draw (widget, cr);
  cairo_destroy (cr);
  cairo_surface_flush (image);
  return image;
}

static gboolean
same_image (cairo_surface_t *a, cairo_surface_t *b)
{
  int h = cairo_image_surface_get_height (a), stride = cairo_image_surface_get_stride (a);

  return h == cairo_image_surface_get_height (b) && stride == cairo_image_surface_get_stride (b)
         && memcmp (cairo_image_surface_get_data (a), cairo_image_surface_get_data (b),
                    (gsize)h * stride)
                == 0;
}

/* Painted from its kept layer, the timeline shows what a full redraw shows, after a new time
 * (only the playhead moves), a new key, a selection, a key's preview, a zoom and a scroll. */
typedef struct
{
  int restyled, dropped;
} Restyles;

static void
note_restyle (BroomeTimeline *tl, Restyles *r)
{
  r->restyled++;
  if (!tl->layer_valid)
    r->dropped++;
}

static gboolean
restyled_once (gpointer data)
{
  return ((Restyles *) data)->restyled >= 1;
}

static gboolean
restyled_twice (gpointer data)
{
  return ((Restyles *) data)->restyled >= 2;
}

static void
test_layer_cache (void)
{
  BroomeDocument *document = test_document ();
  BroomeTimeline *tl = timeline ();
  Restyles kept = { 0 };
  gulong restyles;
  const BroomeKeyRef head_key = { (guint)bone_named ("head"), B_TRACK_ROTATION, 0.2 };
  cairo_surface_t *before, *after, *fresh;

  test_reset_document (1);
  broome_document_set_selected_bone (document, bone_named ("neck"));
  broome_document_set_current_time (document, 0.2);
  test_drain (5);
  before = paint_timeline ();
  for (int step = 0; step < 6; step++)
    {
      switch (step)
        {
        case 0:
          broome_document_set_current_time (document, 0.7);
          break;
        case 1:
          gtk_widget_grab_focus (GTK_WIDGET (tl));
          test_key (GDK_KEY_i, 0);
          g_assert_true (has_key ((guint)bone_named ("neck"), 0.7));
          break;
        case 2:
          /* the new key is the selection: another one instead */
          g_assert_true (broome_timeline_select_key (tl, (guint)bone_named ("head"),
                                                     B_TRACK_ROTATION, 0.2, FALSE));
          break;
        case 3:
          /* a preview (as a dialog or another drag makes one): only the pose signals it */
          broome_keys_preview_move (document, &head_key, 1, 0.05);
          break;
        case 4:
          broome_timeline_set_zoom (tl, 4 * broome_timeline_pixels_per_second (tl));
          break;
        default:
          broome_timeline_set_scroll (tl, 0.3);
          break;
        }
      test_drain (5);
      after = paint_timeline ();
      broome_timeline_queue_redraw (tl);
      fresh = paint_timeline ();
      if (same_image (before, after))
        g_error ("step %d changed nothing drawn", step);
      g_assert_true (same_image (after, fresh));
      cairo_surface_destroy (before);
      cairo_surface_destroy (fresh);
      before = after;
    }
  cairo_surface_destroy (before);
  broome_document_clear_preview (document);
  /* The pointer coming in and the focus (as a click on the ruler gives them) restyle the
   * widget, not what the layer holds: the layer stays. */
  test_drain (5);
  cairo_surface_destroy (paint_timeline ());
  g_assert_true (tl->layer_valid);
  restyles = g_signal_connect_after (tl, "style-updated", G_CALLBACK (note_restyle), &kept);
  gtk_widget_set_state_flags (GTK_WIDGET (tl), GTK_STATE_FLAG_PRELIGHT | GTK_STATE_FLAG_FOCUSED,
                              FALSE);
  /* each restyle comes at a frame of its own, however late a loaded machine draws it */
  g_assert_true (test_wait_for (restyled_once, &kept));
  gtk_widget_unset_state_flags (GTK_WIDGET (tl), GTK_STATE_FLAG_PRELIGHT | GTK_STATE_FLAG_FOCUSED);
  g_assert_true (test_wait_for (restyled_twice, &kept));
  test_drain (5);
  g_signal_handler_disconnect (tl, restyles);
  g_assert_cmpint (kept.dropped, ==, 0);
}

/* Hold: between keys the pose is the last key's; in-betweens: it is not. */
static void
test_playback_hold (void)
{
  BroomePlayback *playback = broome_window_get_playback (test_window);
  BroomeDocument *document = test_document ();
  guint head;
  BQuat at_key, held;

  test_reset_document (1);
  head = (guint)bone_named ("head");
  broome_document_set_current_time (document, 0.3);
  at_key = broome_document_get_pose (document)->local[head].rotation;
  broome_document_set_current_time (document, 0.36);
  g_assert_cmpfloat (
      b_quat_angle_between (broome_document_get_pose (document)->local[head].rotation, at_key), >,
      1e-6);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "playback-sampling",
                                  g_variant_new_string ("hold"));
  g_assert_true (broome_playback_get_hold (playback));
  held = broome_document_get_pose (document)->local[head].rotation;
  g_assert_cmpfloat (b_quat_angle_between (held, at_key), <, 1e-15);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "playback-sampling",
                                  g_variant_new_string ("inbetween"));
  g_assert_cmpfloat (
      b_quat_angle_between (broome_document_get_pose (document)->local[head].rotation, at_key), >,
      1e-6);
}

/* ---- the arcball ----------------------------------------------------------------------- */

static BroomeViewport *
front_view (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    if (broome_viewport_get_view (broome_quad_view_get_viewport (quad, i)) == B_VIEW_FRONT)
      return broome_quad_view_get_viewport (quad, i);
  g_error ("no front view");
}

static void
joint_pixel (BroomeViewport *viewport, guint bone, double *x, double *y)
{
  GtkWidget *area = broome_viewport_get_area (viewport);
  double depth;

  g_assert_true (b_camera_project (
      broome_viewport_get_camera (viewport), gtk_widget_get_allocated_width (area),
      gtk_widget_get_allocated_height (area),
      b_pose_world_position (broome_document_get_pose (test_document ()), bone), x, y, &depth));
}

/* The rotate tool: a drag in the front view turns the bone about the view axis it implies,
 * keys it at the playhead in one step, and the Pose panel shows the keyed numbers. */
static void
test_arcball_tool_drag (void)
{
  BroomeViewport *viewport = front_view ();
  GtkWidget *area = broome_viewport_get_area (viewport);
  BroomeDocument *document = test_document ();
  g_autoptr (BDocument) before = NULL;
  guint bone;
  double x, y;
  BEuler shown;

  test_reset_document (1);
  bone = (guint)bone_named ("spine");
  broome_document_set_selected_bone (document, (int)bone);
  broome_document_set_current_time (document, 0.42);
  test_drain (3);
  before = b_document_copy (broome_document_get_model (document));
  g_action_group_change_action_state (G_ACTION_GROUP (test_window), "rotate-tool",
                                      g_variant_new_boolean (TRUE));
  joint_pixel (viewport, bone, &x, &y);
  test_press (area, x, y, 1, 0);
  for (int i = 1; i <= 10; i++)
    test_motion (area, x + 4 * i, y, GDK_BUTTON1_MASK);
  /* A preview while dragging: the document waits for the end. */
  g_assert_true (broome_document_has_preview (document));
  g_assert_true (b_document_equal (broome_document_get_model (document), before));
  test_release (area, x + 40, y, 1, GDK_BUTTON1_MASK);
  test_drain (2);
  g_assert_false (broome_document_has_preview (document));
  g_assert_true (has_key (bone, 0.4));
  const BTrack *track = model_track (bone, B_TRACK_ROTATION);
  BQuat q = b_track_key (track, (guint)b_track_find_key (track, 0.4, 1e-9))->value.q;
  /* A drag to the right in the front view turns about world +Y (the spine's parent, the hips,
   * has no rotation keyed in this clip). */
  BVec3 axis;
  double angle;
  b_quat_to_axis_angle (q, &axis, &angle);
  g_assert_cmpfloat (angle, >, 1 * DEG);
  g_assert_cmpfloat (fabs (axis.y), >, 0.999);
  g_assert_true (broome_euler_fields_get_euler (
      broome_pose_panel_get_fields (broome_window_get_pose_panel (test_window)), &shown));
  g_assert_cmpfloat (b_quat_angle_between (b_euler_to_quat (shown, B_EULER_XYZ), q), <, 1e-9);
  g_assert_true (broome_document_undo (document));
  g_assert_true (b_document_equal (broome_document_get_model (document), before));
  g_action_group_change_action_state (G_ACTION_GROUP (test_window), "rotate-tool",
                                      g_variant_new_boolean (FALSE));
}

/* Ctrl snaps the turn to 5 deg; R's rotation drops with Escape, exactly. */
static void
test_arcball_snap_and_cancel (void)
{
  BroomeViewport *viewport = front_view ();
  GtkWidget *area = broome_viewport_get_area (viewport);
  BroomeDocument *document = test_document ();
  BroomeRotateDrag drag = { 0 };
  g_autoptr (BPose) before = NULL;
  g_autoptr (BDocument) model = NULL;
  guint bone;
  double x, y;

  test_reset_document (1);
  bone = (guint)bone_named ("neck");
  broome_document_set_selected_bone (document, (int)bone);
  broome_document_set_current_time (document, 1.0);
  test_drain (2);
  joint_pixel (viewport, bone, &x, &y);
  g_assert_true (broome_rotate_drag_begin (&drag, document, broome_viewport_get_camera (viewport),
                                           gtk_widget_get_allocated_width (area),
                                           gtk_widget_get_allocated_height (area), x, y));
  broome_rotate_drag_update (&drag, x + 23, y - 7, TRUE);
  BQuat q = b_euler_to_quat (drag.edit.euler, drag.edit.order);
  BVec3 axis;
  double angle;
  b_quat_to_axis_angle (q, &axis, &angle);
  g_assert_cmpfloat (fabs (angle / (5 * DEG) - round (angle / (5 * DEG))), <, 1e-9);
  g_assert_cmpfloat (angle, >, 4 * DEG);
  broome_rotate_drag_end (&drag, TRUE);
  g_assert_true (has_key (bone, 1.0));

  /* R, move, Escape: nothing changes, to the bit. */
  model = b_document_copy (broome_document_get_model (document));
  before = test_pose_copy (broome_document_get_pose (document));
  gtk_widget_grab_focus (area);
  g_assert_true (broome_viewport_begin_rotate (viewport));
  test_motion (area, x + 30, y + 30, 0);
  g_assert_false (test_pose_equal (before, broome_document_get_pose (document)));
  test_key (GDK_KEY_Escape, 0);
  g_assert_true (test_pose_equal (before, broome_document_get_pose (document)));
  g_assert_true (b_document_equal (broome_document_get_model (document), model));

  /* R, then the pointer wanders into another view and clicks there: that keeps the rotation
   * (and picks nothing). */
  broome_document_set_current_time (document, 1.5);
  g_assert_true (broome_viewport_begin_rotate (viewport));
  test_motion (area, x + 30, y - 20, 0);
  GtkWidget *other = broome_viewport_get_area (
      broome_quad_view_get_viewport (broome_window_get_quad_view (test_window), 0));
  g_assert_true (other != area);
  test_press (other, 10, 10, 1, 0);
  test_release (other, 10, 10, 1, GDK_BUTTON1_MASK);
  g_assert_true (has_key (bone, 1.5));
  g_assert_cmpint (broome_document_get_selected_bone (document), ==, (int)bone);
  g_assert_false (broome_document_has_preview (document));
}

/* ---- layout ---------------------------------------------------------------------------- */

static void
count_allocation (GtkWidget *widget, GdkRectangle *allocation, guint *count)
{
  (*count)++;
}

/* Scrubbing and playing with a bone selected change the Pose panel's and the transport's texts
 * every frame; none of that may move or resize the views (each would redraw all four). */
static void
test_layout_stable (void)
{
  BroomeDocument *document = test_document ();
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  guint allocations = 0;
  gulong ids[BROOME_QUAD_VIEW_N_VIEWPORTS];

  test_reset_document (1);
  broome_document_set_selected_bone (document, bone_named ("head"));
  for (int i = 0; i < 20; i++)
    {
      test_drain (5);
      g_usleep (20000);
    }
  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    ids[v]
        = g_signal_connect (broome_viewport_get_area (broome_quad_view_get_viewport (quad, v)),
                            "size-allocate", G_CALLBACK (count_allocation), &allocations);
  for (int i = 1; i <= 12; i++)
    {
      /* On keys and between them, near the start and the end: texts of every length. */
      broome_document_set_current_time (document, i * 0.1537);
      test_drain (5);
    }
  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    g_signal_handler_disconnect (
        broome_viewport_get_area (broome_quad_view_get_viewport (quad, v)), ids[v]);
  g_assert_cmpuint (allocations, ==, 0);
}

static void
find_main_menu_button (GtkWidget *widget, gpointer data)
{
  GtkMenuButton **found = data;
  const char *id = gtk_buildable_get_name (GTK_BUILDABLE (widget));

  if (GTK_IS_MENU_BUTTON (widget) && g_strcmp0 (id, "primary_menu_button") == 0)
    *found = GTK_MENU_BUTTON (widget);
}

/* F10 opens the main menu and closes it again, as its tooltip and the shortcuts window say
 * (GTK 3 gives F10 only to menu bars, and the window has none). */
static void
test_f10_main_menu (void)
{
  GtkMenuButton *button = NULL;

  gtk_container_foreach (GTK_CONTAINER (broome_window_get_header_bar (test_window)),
                         find_main_menu_button, &button);
  g_assert_nonnull (button);
  g_assert_false (gtk_toggle_button_get_active (GTK_TOGGLE_BUTTON (button)));
  gtk_widget_grab_focus (GTK_WIDGET (timeline ()));
  test_key (GDK_KEY_F10, 0);
  test_drain (5);
  g_assert_true (gtk_toggle_button_get_active (GTK_TOGGLE_BUTTON (button)));
  test_key (GDK_KEY_F10, 0);
  test_drain (5);
  g_assert_false (gtk_toggle_button_get_active (GTK_TOGGLE_BUTTON (button)));
}

/* Edit Keyframe with no bone and no key selected opens nothing and says why (it was silent). */
static void
test_edit_keyframe_needs_selection (void)
{
  BroomeDocument *document = test_document ();

  test_reset_document (0);
  broome_document_set_selected_bone (document, -1);
  broome_timeline_clear_selection (timeline ());
  broome_window_hide_message (test_window);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "edit-keyframe", NULL);
  test_drain (5);
  g_assert_nonnull (broome_window_get_message (test_window));
  g_assert_nonnull (strstr (broome_window_get_message (test_window), "Select a bone"));
  broome_window_hide_message (test_window);
}

int
main (int argc, char **argv)
{
  int status;

  if (!test_editing_init (&argc, &argv))
    return 0;
  g_test_add_func ("/ui/editing/timeline/ruler-drag-scrubs", test_ruler_drag_scrubs);
  g_test_add_func ("/ui/editing/timeline/retime-drag", test_retime_drag);
  g_test_add_func ("/ui/editing/timeline/select", test_select_rubber_band_and_shift);
  g_test_add_func ("/ui/editing/timeline/copy-paste", test_copy_paste);
  g_test_add_func ("/ui/editing/timeline/keyboard", test_keyboard);
  g_test_add_func ("/ui/editing/keyboard/f10-main-menu", test_f10_main_menu);
  g_test_add_func ("/ui/editing/edit-keyframe/needs-selection", test_edit_keyframe_needs_selection);
  g_test_add_func ("/ui/editing/timeline/zoom-scroll", test_zoom_scroll);
  g_test_add_func ("/ui/editing/timeline/layer-cache", test_layer_cache);
  g_test_add_func ("/ui/editing/playback/real-time", test_playback_real_time);
  g_test_add_func ("/ui/editing/playback/hold", test_playback_hold);
  g_test_add_func ("/ui/editing/arcball/tool-drag", test_arcball_tool_drag);
  g_test_add_func ("/ui/editing/arcball/snap-and-cancel", test_arcball_snap_and_cancel);
  g_test_add_func ("/ui/editing/layout-stable", test_layout_stable);
  status = g_test_run ();
  test_editing_finish ();
  return status;
}
