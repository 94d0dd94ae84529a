/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeTimeline: ruler, key markers of the selected bone and a draggable playhead. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-timeline.h"

#define RULER_HEIGHT 22.0
#define ROW_HEIGHT 20.0
#define MARGIN 14.0

struct _BroomeTimeline
{
  GtkDrawingArea parent_instance;

  /* owned */
  BroomeDocument *document;
  GtkGesture *drag;

  gulong pose_changed_id;
  gulong changed_id;
  gulong selection_id;
};

G_DEFINE_FINAL_TYPE (BroomeTimeline, broome_timeline, GTK_TYPE_DRAWING_AREA)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  N_PROPS
};

static GParamSpec *properties[N_PROPS];

static double
clip_duration (BroomeTimeline *self)
{
  const BClip *clip = self->document ? broome_document_get_clip (self->document) : NULL;
  return clip != NULL ? clip->duration : 1.0;
}

double
broome_timeline_time_to_x (BroomeTimeline *self, double time)
{
  double width;

  g_return_val_if_fail (BROOME_IS_TIMELINE (self), 0);
  width = MAX (1.0, gtk_widget_get_allocated_width (GTK_WIDGET (self)) - 2 * MARGIN);
  return MARGIN + time / clip_duration (self) * width;
}

double
broome_timeline_x_to_time (BroomeTimeline *self, double x)
{
  double width;

  g_return_val_if_fail (BROOME_IS_TIMELINE (self), 0);
  width = MAX (1.0, gtk_widget_get_allocated_width (GTK_WIDGET (self)) - 2 * MARGIN);
  return CLAMP ((x - MARGIN) / width, 0.0, 1.0) * clip_duration (self);
}

/* A step between labelled ticks that keeps labels at least min_px apart. */
static double
label_step (double px_per_second, double min_px)
{
  static const double steps[] = { 0.1, 0.2, 0.5, 1, 2, 5, 10, 30, 60, 120, 300, 600 };

  for (guint i = 0; i < G_N_ELEMENTS (steps); i++)
    if (steps[i] * px_per_second >= min_px)
      return steps[i];
  return steps[G_N_ELEMENTS (steps) - 1];
}

static void
draw_ruler (BroomeTimeline *self, cairo_t *cr, double width, const BClip *clip)
{
  double duration = clip->duration;
  double px_per_second = (width - 2 * MARGIN) / duration;
  double step = label_step (px_per_second, 56);

  cairo_set_source_rgb (cr, 0.16, 0.16, 0.17);
  cairo_rectangle (cr, 0, 0, width, RULER_HEIGHT);
  cairo_fill (cr);

  /* Frame ticks at the key rate, when they are far enough apart to read. */
  if (clip->key_rate > 0 && px_per_second / clip->key_rate >= 4)
    {
      guint n_frames = (guint)floor (duration * clip->key_rate + 1e-9);
      cairo_set_source_rgb (cr, 0.36, 0.36, 0.38);
      cairo_set_line_width (cr, 1);
      for (guint f = 0; f <= n_frames; f++)
        {
          double x = round (broome_timeline_time_to_x (self, f / clip->key_rate)) + 0.5;
          cairo_move_to (cr, x, RULER_HEIGHT - 5);
          cairo_line_to (cr, x, RULER_HEIGHT);
        }
      cairo_stroke (cr);
    }

  cairo_select_font_face (cr, "Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size (cr, 10);
  for (guint i = 0; i * step <= duration + 1e-9; i++)
    {
      double t = i * step;
      double x = round (broome_timeline_time_to_x (self, t)) + 0.5;
      g_autofree char *text = NULL;

      if (clip->key_rate > 0)
        /* TRANSLATORS: a ruler label: seconds, then the frame at the clip's key rate */
        text = g_strdup_printf (_ ("%gs · %g"), t, round (t * clip->key_rate));
      else
        text = g_strdup_printf (_ ("%gs"), t);

      cairo_set_source_rgb (cr, 0.55, 0.55, 0.58);
      cairo_move_to (cr, x, RULER_HEIGHT - 10);
      cairo_line_to (cr, x, RULER_HEIGHT);
      cairo_stroke (cr);
      cairo_set_source_rgb (cr, 0.78, 0.78, 0.80);
      cairo_move_to (cr, x + 3, 11);
      cairo_show_text (cr, text);
    }
}

static void
set_interp_colour (cairo_t *cr, BInterp interp)
{
  switch (interp)
    {
    case B_INTERP_HOLD:
      cairo_set_source_rgb (cr, 0.62, 0.62, 0.64);
      break;
    case B_INTERP_EULER:
      cairo_set_source_rgb (cr, 0.93, 0.45, 0.36);
      break;
    case B_INTERP_CUBIC:
      cairo_set_source_rgb (cr, 0.55, 0.78, 0.42);
      break;
    case B_INTERP_SLERP:
    case B_INTERP_N_MODES:
    default:
      cairo_set_source_rgb (cr, 0.95, 0.78, 0.30);
      break;
    }
}

static void
draw_keys (BroomeTimeline *self, cairo_t *cr, double width, const BClip *clip, int bone)
{
  const BSkeleton *skeleton = broome_document_get_skeleton (self->document);
  double y = RULER_HEIGHT + ROW_HEIGHT / 2 + 2;
  g_autofree char *label = NULL;

  cairo_set_font_size (cr, 10);
  if (bone < 0)
    {
      cairo_set_source_rgb (cr, 0.50, 0.50, 0.52);
      cairo_move_to (cr, MARGIN, y + 4);
      cairo_show_text (cr, _ ("Select a bone to see its keys"));
      return;
    }

  cairo_set_source_rgba (cr, 1, 1, 1, 0.04);
  cairo_rectangle (cr, 0, RULER_HEIGHT + 2, width, ROW_HEIGHT);
  cairo_fill (cr);

  for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
    {
      const BTrack *track = b_clip_track (clip, bone, kind);
      for (guint i = 0; i < b_track_n_keys (track); i++)
        {
          double x = broome_timeline_time_to_x (self, b_track_time (track, i));
          double r = kind == B_TRACK_ROTATION ? 5 : 3.5;

          set_interp_colour (cr, b_track_key (track, i)->interp);
          cairo_move_to (cr, x, y - r);
          cairo_line_to (cr, x + r, y);
          cairo_line_to (cr, x, y + r);
          cairo_line_to (cr, x - r, y);
          cairo_close_path (cr);
          cairo_fill_preserve (cr);
          cairo_set_source_rgb (cr, 0.08, 0.08, 0.08);
          cairo_set_line_width (cr, 1);
          cairo_stroke (cr);
        }
    }

  label = g_strdup (b_skeleton_bone (skeleton, bone)->name);
  cairo_set_source_rgba (cr, 0.85, 0.85, 0.87, 0.55);
  cairo_move_to (cr, MARGIN + 2, RULER_HEIGHT + ROW_HEIGHT + 14);
  cairo_show_text (cr, label);
}

static void
draw_playhead (BroomeTimeline *self, cairo_t *cr, double width, double height, const BClip *clip)
{
  double box_x;
  double t = broome_document_get_current_time (self->document);
  double x = round (broome_timeline_time_to_x (self, t)) + 0.5;
  g_autofree char *text = NULL;
  cairo_text_extents_t ext;

  cairo_set_source_rgb (cr, 0.29, 0.56, 0.89);
  cairo_set_line_width (cr, 1.5);
  cairo_move_to (cr, x, RULER_HEIGHT);
  cairo_line_to (cr, x, height);
  cairo_stroke (cr);

  if (clip->key_rate > 0)
    /* TRANSLATORS: the playhead label: time in seconds, then the frame at the key rate */
    text = g_strdup_printf (_ ("%.2f s · %.1f"), t, t * clip->key_rate);
  else
    text = g_strdup_printf (_ ("%.2f s"), t);
  cairo_set_font_size (cr, 10);
  cairo_text_extents (cr, text, &ext);
  /* The label stays whole at both ends of the clip. */
  box_x = CLAMP (x - ext.width / 2 - 5, 1, width - ext.width - 11);
  cairo_rectangle (cr, box_x, 2, ext.width + 10, RULER_HEIGHT - 5);
  cairo_fill (cr);
  cairo_set_source_rgb (cr, 1, 1, 1);
  cairo_move_to (cr, box_x + 5 - ext.x_bearing, 2 + (RULER_HEIGHT - 5) / 2 + ext.height / 2);
  cairo_show_text (cr, text);
}

static gboolean
broome_timeline_draw (GtkWidget *widget, cairo_t *cr)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  double width = gtk_widget_get_allocated_width (widget);
  double height = gtk_widget_get_allocated_height (widget);
  const BClip *clip;

  cairo_set_source_rgb (cr, 0.11, 0.11, 0.12);
  cairo_paint (cr);

  clip = self->document != NULL ? broome_document_get_clip (self->document) : NULL;
  if (clip == NULL)
    return FALSE;

  draw_ruler (self, cr, width, clip);
  draw_keys (self, cr, width, clip, broome_document_get_selected_bone (self->document));
  draw_playhead (self, cr, width, height, clip);

  if (gtk_widget_has_visible_focus (widget))
    gtk_render_focus (gtk_widget_get_style_context (widget), cr, 1, 1, width - 2, height - 2);
  return FALSE;
}

static void
scrub_to (BroomeTimeline *self, double x)
{
  if (self->document != NULL)
    broome_document_set_current_time (self->document, broome_timeline_x_to_time (self, x));
}

static void
on_drag_begin (GtkGestureDrag *gesture, double x, double y, BroomeTimeline *self)
{
  gtk_widget_grab_focus (GTK_WIDGET (self));
  scrub_to (self, x);
}

static void
on_drag_update (GtkGestureDrag *gesture, double dx, double dy, BroomeTimeline *self)
{
  double x, y;

  if (gtk_gesture_drag_get_start_point (gesture, &x, &y))
    scrub_to (self, x + dx);
}

/* One frame of the key rate per arrow press, so the playhead can be moved without a mouse. */
static gboolean
broome_timeline_key_press_event (GtkWidget *widget, GdkEventKey *event)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  const BClip *clip = self->document ? broome_document_get_clip (self->document) : NULL;
  double t, frame;

  if (clip == NULL)
    return GDK_EVENT_PROPAGATE;
  t = broome_document_get_current_time (self->document);
  frame = clip->key_rate > 0 ? 1.0 / clip->key_rate : clip->duration / 10;

  switch (event->keyval)
    {
    case GDK_KEY_Left:
    case GDK_KEY_KP_Left:
      broome_document_set_current_time (self->document, b_clip_snap (clip, t - frame));
      return GDK_EVENT_STOP;
    case GDK_KEY_Right:
    case GDK_KEY_KP_Right:
      broome_document_set_current_time (self->document, b_clip_snap (clip, t + frame));
      return GDK_EVENT_STOP;
    default:
      return GTK_WIDGET_CLASS (broome_timeline_parent_class)->key_press_event (widget, event);
    }
}

static void
broome_timeline_get_preferred_height (GtkWidget *widget, int *minimum, int *natural)
{
  *minimum = (int)(RULER_HEIGHT + 2 * ROW_HEIGHT + 4);
  *natural = *minimum + 16;
}

static void
on_document_redraw (BroomeTimeline *self)
{
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
broome_timeline_dispose (GObject *object)
{
  BroomeTimeline *self = BROOME_TIMELINE (object);

  broome_timeline_set_document (self, NULL);
  g_clear_object (&self->drag);
  G_OBJECT_CLASS (broome_timeline_parent_class)->dispose (object);
}

static void
broome_timeline_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  BroomeTimeline *self = BROOME_TIMELINE (object);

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
broome_timeline_set_property (GObject *object, guint prop_id, const GValue *value,
                              GParamSpec *pspec)
{
  BroomeTimeline *self = BROOME_TIMELINE (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT:
      broome_timeline_set_document (self, g_value_get_object (value));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_timeline_class_init (BroomeTimelineClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = broome_timeline_dispose;
  object_class->get_property = broome_timeline_get_property;
  object_class->set_property = broome_timeline_set_property;
  widget_class->draw = broome_timeline_draw;
  widget_class->key_press_event = broome_timeline_key_press_event;
  widget_class->get_preferred_height = broome_timeline_get_preferred_height;

  properties[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, BROOME_TYPE_DOCUMENT,
                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, properties);

  gtk_widget_class_set_css_name (widget_class, "timeline");
}

static void
broome_timeline_init (BroomeTimeline *self)
{
  GtkWidget *widget = GTK_WIDGET (self);
  AtkObject *accessible;

  gtk_widget_set_can_focus (widget, TRUE);
  gtk_widget_add_events (widget, GDK_BUTTON_PRESS_MASK | GDK_BUTTON_RELEASE_MASK
                                     | GDK_POINTER_MOTION_MASK | GDK_KEY_PRESS_MASK);
  gtk_widget_set_tooltip_text (widget, _ ("Drag to scrub; Left and Right step one frame"));

  accessible = gtk_widget_get_accessible (widget);
  atk_object_set_name (accessible, _ ("Timeline"));
  atk_object_set_role (accessible, ATK_ROLE_SLIDER);

  self->drag = gtk_gesture_drag_new (widget);
  gtk_gesture_single_set_button (GTK_GESTURE_SINGLE (self->drag), GDK_BUTTON_PRIMARY);
  g_signal_connect (self->drag, "drag-begin", G_CALLBACK (on_drag_begin), self);
  g_signal_connect (self->drag, "drag-update", G_CALLBACK (on_drag_update), self);
}

GtkWidget *
broome_timeline_new (void)
{
  return g_object_new (BROOME_TYPE_TIMELINE, NULL);
}

BroomeDocument *
broome_timeline_get_document (BroomeTimeline *self)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), NULL);
  return self->document;
}

void
broome_timeline_set_document (BroomeTimeline *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_TIMELINE (self));
  g_return_if_fail (document == NULL || BROOME_IS_DOCUMENT (document));

  if (self->document == document)
    return;

  if (self->document != NULL)
    {
      g_clear_signal_handler (&self->pose_changed_id, self->document);
      g_clear_signal_handler (&self->changed_id, self->document);
      g_clear_signal_handler (&self->selection_id, self->document);
      g_clear_object (&self->document);
    }
  if (document != NULL)
    {
      self->document = g_object_ref (document);
      self->pose_changed_id = g_signal_connect_swapped (document, "pose-changed",
                                                        G_CALLBACK (on_document_redraw), self);
      self->changed_id
          = g_signal_connect_swapped (document, "changed", G_CALLBACK (on_document_redraw), self);
      self->selection_id = g_signal_connect_swapped (document, "notify::selected-bone",
                                                     G_CALLBACK (on_document_redraw), self);
    }
  gtk_widget_queue_draw (GTK_WIDGET (self));
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_DOCUMENT]);
}
