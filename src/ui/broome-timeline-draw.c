/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing the timeline with cairo: ruler, rows, in-between ticks, key markers, rubber band and
 * playhead. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-frame-log.h"
#include "broome-timeline-private.h"
#include "scene.h"

void
broome_timeline_interp_rgb (BInterp interp, double rgb[3])
{
  /* The comparison legend's colours, so a key and its curve in the views match. */
  BColor c = b_scene_interp_color (interp);
  rgb[0] = c.r;
  rgb[1] = c.g;
  rgb[2] = c.b;
}

/* A step between labelled ticks that keeps labels at least min_px apart. */
static double
label_step (double px_per_second, double min_px)
{
  static const double steps[]
      = { 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 30, 60, 120, 300, 600 };

  for (guint i = 0; i < G_N_ELEMENTS (steps); i++)
    if (steps[i] * px_per_second >= min_px)
      return steps[i];
  return steps[G_N_ELEMENTS (steps) - 1];
}

static void
draw_ruler (BroomeTimeline *self, cairo_t *cr, double width, const BClip *clip)
{
  double pps = broome_timeline_pixels_per_second (self);
  double step = label_step (pps, 64);
  double t0 = MAX (0, broome_timeline_x_to_time_unclamped (self, TL_HEADER_WIDTH));
  double t1 = MIN (clip->duration, broome_timeline_x_to_time_unclamped (self, width));

  cairo_set_source_rgb (cr, 0.16, 0.16, 0.17);
  cairo_rectangle (cr, TL_HEADER_WIDTH, 0, width - TL_HEADER_WIDTH, BROOME_TIMELINE_RULER_HEIGHT);
  cairo_fill (cr);

  /* Frame ticks at the key rate, when they are far enough apart to read. */
  if (clip->key_rate > 0 && pps / clip->key_rate >= 4)
    {
      double f0 = ceil (t0 * clip->key_rate - 1e-9), f1 = floor (t1 * clip->key_rate + 1e-9);
      cairo_set_source_rgb (cr, 0.38, 0.38, 0.40);
      cairo_set_line_width (cr, 1);
      for (double f = f0; f <= f1; f++)
        {
          double x = round (broome_timeline_time_to_x (self, f / clip->key_rate)) + 0.5;
          cairo_move_to (cr, x, BROOME_TIMELINE_RULER_HEIGHT - 5);
          cairo_line_to (cr, x, BROOME_TIMELINE_RULER_HEIGHT);
        }
      cairo_stroke (cr);
    }

  cairo_select_font_face (cr, "Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size (cr, 10);
  double last_end = -G_MAXDOUBLE, label_x;

  for (double i = ceil (t0 / step - 1e-9); i * step <= t1 + 1e-9; i++)
    {
      double t = i * step + 0.0; /* + 0.0: no "-0" */
      double x = round (broome_timeline_time_to_x (self, t)) + 0.5;
      g_autofree char *text = NULL;
      cairo_text_extents_t ext;

      if (clip->key_rate > 0)
        /* TRANSLATORS: a ruler label: seconds, then the frame at the clip's key rate */
        text = g_strdup_printf (_ ("%gs · %g"), t, round (t * clip->key_rate * 100) / 100);
      else
        text = g_strdup_printf (_ ("%gs"), t);

      cairo_set_source_rgb (cr, 0.55, 0.55, 0.58);
      cairo_move_to (cr, x, BROOME_TIMELINE_RULER_HEIGHT - 11);
      cairo_line_to (cr, x, BROOME_TIMELINE_RULER_HEIGHT);
      cairo_stroke (cr);
      cairo_set_source_rgb (cr, 0.80, 0.80, 0.82);
      cairo_text_extents (cr, text, &ext);
      /* The last label sits left of its tick rather than off the edge, unless that would
       * cover the one before. */
      label_x = x + 3 + ext.x_advance > width ? x - 3 - ext.x_advance : x + 3;
      if (label_x < last_end + 6)
        continue;
      cairo_move_to (cr, label_x, 12);
      cairo_show_text (cr, text);
      last_end = label_x + ext.x_advance;
    }
}

static void
draw_marker (cairo_t *cr, double x, double y, double r, BInterp interp, gboolean selected,
             gboolean secondary)
{
  double rgb[3] = { 0.70, 0.70, 0.72 }; /* the summary row's markers stand for any key */

  if ((guint)interp < B_INTERP_N_MODES)
    broome_timeline_interp_rgb (interp, rgb);
  switch (interp)
    {
    case B_INTERP_HOLD: /* a square: the value stays */
      cairo_rectangle (cr, x - r * 0.8, y - r * 0.8, r * 1.6, r * 1.6);
      break;
    case B_INTERP_EULER: /* a triangle: the flawed path */
      cairo_move_to (cr, x, y - r);
      cairo_line_to (cr, x + r, y + r * 0.8);
      cairo_line_to (cr, x - r, y + r * 0.8);
      cairo_close_path (cr);
      break;
    case B_INTERP_CUBIC: /* a circle: smooth */
      cairo_arc (cr, x, y, r * 0.9, 0, 2 * G_PI);
      break;
    case B_INTERP_SLERP: /* a diamond, the default */
    case B_INTERP_N_MODES:
    default:
      cairo_move_to (cr, x, y - r);
      cairo_line_to (cr, x + r, y);
      cairo_line_to (cr, x, y + r);
      cairo_line_to (cr, x - r, y);
      cairo_close_path (cr);
      break;
    }
  if (secondary && !selected)
    cairo_set_source_rgba (cr, rgb[0], rgb[1], rgb[2], 0.55);
  else if (selected)
    cairo_set_source_rgb (cr, MIN (1, rgb[0] * 0.5 + 0.55), MIN (1, rgb[1] * 0.5 + 0.55),
                          MIN (1, rgb[2] * 0.5 + 0.55));
  else
    cairo_set_source_rgb (cr, rgb[0], rgb[1], rgb[2]);
  cairo_fill_preserve (cr);
  if (selected)
    {
      cairo_set_source_rgb (cr, 1, 1, 1);
      cairo_set_line_width (cr, 2);
    }
  else
    {
      cairo_set_source_rgb (cr, 0.06, 0.06, 0.06);
      cairo_set_line_width (cr, 1);
    }
  cairo_stroke (cr);
}

/* A key among many: a short line in its interpolation's colour, white when selected. */
static void
draw_tick (cairo_t *cr, double x, double y, double r, BInterp interp, gboolean selected)
{
  double rgb[3];

  broome_timeline_interp_rgb (interp, rgb);
  if (selected)
    cairo_set_source_rgb (cr, 1, 1, 1);
  else
    cairo_set_source_rgba (cr, rgb[0], rgb[1], rgb[2], 0.8);
  cairo_rectangle (cr, floor (x), y - r, 1, 2 * r);
  cairo_fill (cr);
}

/* The key before the first visible one (its segment may reach into view). */
static guint
visible_from (BroomeTimeline *self, const BTrack *track)
{
  guint i = broome_timeline_first_key_from (track, self->draw_t0);
  return i > 0 ? i - 1 : 0;
}

/* Where playback samples between keys: a tick at every frame of the playback rate strictly
 * between two keys, so the artist sees what the game will show. */
static void
draw_inbetweens (BroomeTimeline *self, cairo_t *cr, const BTrack *track, double y)
{
  double rate = self->inbetween_rate > 0 ? self->inbetween_rate : 60;
  double pps = broome_timeline_pixels_per_second (self);

  if (pps / rate < 3)
    return;
  cairo_set_line_width (cr, 1);
  cairo_set_source_rgba (cr, 0.75, 0.75, 0.80, 0.35);
  for (guint i = visible_from (self, track); i + 1 < b_track_n_keys (track); i++)
    {
      if (b_track_time (track, i) > self->draw_t1)
        break;
      double a = b_track_time (track, i), b = b_track_time (track, i + 1);
      if (b_track_key (track, i)->interp == B_INTERP_HOLD)
        continue;
      for (double f = floor (a * rate + 1e-9) + 1; f / rate < b - 1e-9; f++)
        {
          double x = round (broome_timeline_time_to_x (self, f / rate)) + 0.5;
          cairo_move_to (cr, x, y - 3);
          cairo_line_to (cr, x, y + 3);
        }
    }
  cairo_stroke (cr);
}

/* While keys are dragged, the preview shows them moved: the selection is where they were. */
static gboolean
marker_selected (BroomeTimeline *self, guint bone, BTrackKind kind, double t)
{
  if (self->drag == TL_DRAG_KEYS && self->moved)
    t -= self->drag_dt;
  return broome_timeline_is_selected (self, bone, kind, t);
}

/* Summary: a marker wherever any key is, selected when any key there is. Keys are binned by
 * pixel column, so a row of long captures costs the keys in view, not their square. */
static void
draw_summary (BroomeTimeline *self, cairo_t *cr, const BClip *clip, guint row, double width)
{
  double y = broome_timeline_key_y (self, row, B_TRACK_ROTATION);
  guint columns = (guint)MAX (1, ceil (width));
  g_autofree guint8 *seen = g_new0 (guint8, columns); /* 1: a key, 2: a selected key */
  double last = -G_MAXDOUBLE;

  for (guint b = 0; b < clip->bones->len; b++)
    for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
      {
        const BTrack *track = b_clip_track (clip, b, kind);
        for (guint i = broome_timeline_first_key_from (track, self->draw_t0);
             i < b_track_n_keys (track) && b_track_time (track, i) <= self->draw_t1; i++)
          {
            double t = b_track_time (track, i);
            int x = (int)floor (broome_timeline_time_to_x (self, t));
            if (x < 0 || (guint)x >= columns)
              continue;
            seen[x] = MAX (seen[x], marker_selected (self, b, kind, t) ? 2 : 1);
          }
      }
  for (guint x = 0; x < columns; x++)
    {
      gboolean crowded = FALSE;
      if (seen[x] == 0)
        continue;
      /* With neighbours a few pixels away, a tick; alone, a marker. */
      for (guint d = 1; d <= 4 && !crowded; d++)
        crowded = (x >= d && seen[x - d]) || (x + d < columns && seen[x + d]);
      if (crowded)
        {
          cairo_set_source_rgba (cr, seen[x] == 2 ? 1 : 0.70, seen[x] == 2 ? 1 : 0.70,
                                 seen[x] == 2 ? 1 : 0.72, seen[x] == 2 ? 1 : 0.8);
          cairo_rectangle (cr, x, y - TL_KEY_RADIUS + 1, 1, 2 * TL_KEY_RADIUS - 2);
          cairo_fill (cr);
          continue;
        }
      if (x < last + 3 && seen[x] != 2)
        continue;
      draw_marker (cr, x + 0.5, y, TL_KEY_RADIUS - 1, B_INTERP_N_MODES, seen[x] == 2, TRUE);
      last = x;
    }
}

static void
draw_row_keys (BroomeTimeline *self, cairo_t *cr, const BClip *clip, guint row, int bone,
               double width)
{
  if (bone < 0)
    {
      draw_summary (self, cr, clip, row, width);
      return;
    }

  /* The rotation's segments, or those of the first channel with keys. */
  for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
    if (b_track_n_keys (b_clip_track (clip, (guint)bone, kind)) > 1)
      {
        draw_inbetweens (self, cr, b_clip_track (clip, (guint)bone, kind),
                         broome_timeline_key_y (self, row, B_TRACK_ROTATION));
        break;
      }
  for (int kind = B_TRACK_N_KINDS - 1; kind >= 0; kind--)
    {
      const BTrack *track = b_clip_track (clip, (guint)bone, kind);
      double y = broome_timeline_key_y (self, row, kind);
      double r = kind == B_TRACK_ROTATION ? TL_KEY_RADIUS : TL_KEY_RADIUS - 2;
      double last_x = -G_MAXDOUBLE;

      guint first = broome_timeline_first_key_from (track, self->draw_t0);
      /* Keys closer than a marker's width (a capture: a key a frame) draw as ticks, one a
       * pixel, or the markers would merge into a smear. */
      gboolean dense
          = b_track_n_keys (track) > 1
            && broome_timeline_pixels_per_second (self) * b_track_time (track, 1)
                       - broome_timeline_pixels_per_second (self) * b_track_time (track, 0)
                   < 2 * r;

      for (guint i = first; i < b_track_n_keys (track) && b_track_time (track, i) <= self->draw_t1;
           i++)
        {
          double t = b_track_time (track, i);
          double x = broome_timeline_time_to_x (self, t);
          gboolean selected = marker_selected (self, (guint)bone, kind, t);
          BInterp interp = (BInterp)b_track_key (track, i)->interp;
          /* Keys closer than a pixel draw as one, unless selected. */
          if (x - last_x < 1 && !selected)
            continue;
          if (dense)
            draw_tick (cr, x, y, r, interp, selected);
          else
            draw_marker (cr, x, y, r, interp, selected, kind != B_TRACK_ROTATION);
          last_x = x;
        }
    }
}

static void
draw_rows (BroomeTimeline *self, cairo_t *cr, double width, double height, const BClip *clip)
{
  const BSkeleton *skeleton = broome_document_get_skeleton (self->document);
  int selected = broome_document_get_selected_bone (self->document);
  double end_x = broome_timeline_time_to_x (self, clip->duration);
  double start_x = broome_timeline_time_to_x (self, 0);

  cairo_save (cr);
  cairo_rectangle (cr, 0, BROOME_TIMELINE_RULER_HEIGHT, width, height);
  cairo_clip (cr);

  /* Outside the clip: darker. */
  cairo_set_source_rgba (cr, 0, 0, 0, 0.25);
  if (end_x < width)
    cairo_rectangle (cr, end_x, BROOME_TIMELINE_RULER_HEIGHT, width - end_x, height);
  if (start_x > TL_HEADER_WIDTH)
    cairo_rectangle (cr, TL_HEADER_WIDTH, BROOME_TIMELINE_RULER_HEIGHT, start_x - TL_HEADER_WIDTH,
                     height);
  cairo_fill (cr);

  cairo_set_font_size (cr, 11);
  for (guint row = 0; row < self->rows->len; row++)
    {
      int bone = g_array_index (self->rows, int, row);
      double top = broome_timeline_row_top (self, row);
      g_autofree char *name = NULL;

      if (top + TL_ROW_HEIGHT < BROOME_TIMELINE_RULER_HEIGHT || top > height)
        continue;
      if (bone >= 0 && bone == selected)
        cairo_set_source_rgba (cr, 0.29, 0.56, 0.89, 0.16);
      else
        cairo_set_source_rgba (cr, 1, 1, 1, row % 2 ? 0.025 : 0.0);
      cairo_rectangle (cr, 0, top, width, TL_ROW_HEIGHT);
      cairo_fill (cr);
      cairo_set_source_rgba (cr, 0, 0, 0, 0.35);
      cairo_set_line_width (cr, 1);
      cairo_move_to (cr, 0, top + TL_ROW_HEIGHT - 0.5);
      cairo_line_to (cr, width, top + TL_ROW_HEIGHT - 0.5);
      cairo_stroke (cr);

      draw_row_keys (self, cr, clip, row, bone, width);

      /* The header column last, over anything scrolled under it. */
      cairo_set_source_rgb (cr, 0.13, 0.13, 0.14);
      cairo_rectangle (cr, 0, top, TL_HEADER_WIDTH, TL_ROW_HEIGHT);
      cairo_fill (cr);
      if (bone >= 0 && bone == selected)
        {
          cairo_set_source_rgb (cr, 0.29, 0.56, 0.89);
          cairo_rectangle (cr, 0, top, 3, TL_ROW_HEIGHT);
          cairo_fill (cr);
        }
      name = bone < 0 ? g_strdup (_ ("All keys"))
                      : g_strdup (b_skeleton_bone (skeleton, (guint)bone)->name);
      if (bone < 0)
        cairo_set_source_rgb (cr, 0.62, 0.62, 0.65);
      else if (bone == selected)
        cairo_set_source_rgb (cr, 1, 1, 1);
      else
        cairo_set_source_rgb (cr, 0.82, 0.82, 0.84);
      cairo_move_to (cr, 10, top + TL_ROW_HEIGHT / 2 + 4);
      cairo_show_text (cr, name);
    }
  cairo_restore (cr);

  /* The header's edge. */
  cairo_set_source_rgb (cr, 0.05, 0.05, 0.05);
  cairo_rectangle (cr, TL_HEADER_WIDTH - 1, 0, 1, height);
  cairo_fill (cr);
}

static void
draw_playhead (BroomeTimeline *self, cairo_t *cr, double width, double height, const BClip *clip)
{
  double box_x;
  double t = broome_document_get_current_time (self->document);
  double x = round (broome_timeline_time_to_x (self, t)) + 0.5;
  g_autofree char *text = NULL;
  cairo_text_extents_t ext;

  if (x < TL_HEADER_WIDTH || x > width)
    return;
  cairo_set_source_rgb (cr, 0.29, 0.56, 0.89);
  cairo_set_line_width (cr, 1.5);
  cairo_move_to (cr, x, BROOME_TIMELINE_RULER_HEIGHT);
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
  box_x = CLAMP (x - ext.width / 2 - 5, TL_HEADER_WIDTH + 1, width - ext.width - 11);
  cairo_rectangle (cr, box_x, 3, ext.width + 10, BROOME_TIMELINE_RULER_HEIGHT - 6);
  cairo_fill (cr);
  cairo_set_source_rgb (cr, 1, 1, 1);
  cairo_move_to (cr, box_x + 5 - ext.x_bearing,
                 3 + (BROOME_TIMELINE_RULER_HEIGHT - 6) / 2 + ext.height / 2);
  cairo_show_text (cr, text);
}

static void
draw_corner (BroomeTimeline *self, cairo_t *cr, const BClip *clip)
{
  g_autofree char *text = NULL;

  cairo_set_source_rgb (cr, 0.13, 0.13, 0.14);
  cairo_rectangle (cr, 0, 0, TL_HEADER_WIDTH, BROOME_TIMELINE_RULER_HEIGHT);
  cairo_fill (cr);
  cairo_set_source_rgb (cr, 0.62, 0.62, 0.65);
  cairo_set_font_size (cr, 10);
  /* TRANSLATORS: the timeline's corner: the clip's key rate in keys per second */
  text = g_strdup_printf (_ ("%g keys/s"), clip->key_rate);
  cairo_move_to (cr, 10, 15);
  cairo_show_text (cr, text);
}

/* Thin bars, as overlay scrollbars are, where rows or time run past the edges: the wheel
 * scrolls them. */
static void
draw_scroll_indicators (BroomeTimeline *self, cairo_t *cr, double width, double height,
                        const BClip *clip)
{
  double rows_height = self->rows->len * TL_ROW_HEIGHT + 4;
  double visible = height - BROOME_TIMELINE_RULER_HEIGHT;

  cairo_set_source_rgba (cr, 1, 1, 1, 0.28);
  if (rows_height > visible && visible > 0)
    {
      double length = MAX (12, visible * visible / rows_height);
      double top = BROOME_TIMELINE_RULER_HEIGHT
                   + (visible - length) * self->scroll_y / (rows_height - visible);
      cairo_rectangle (cr, width - 5, top, 3, length);
      cairo_fill (cr);
    }
  if (self->zoom > 0)
    {
      double span = (width - TL_HEADER_WIDTH - 2 * TL_MARGIN) / self->zoom;
      double track = width - TL_HEADER_WIDTH - 10;
      double length = MAX (12, track * MIN (1, span / clip->duration));
      double left
          = TL_HEADER_WIDTH + 5
            + (track - length)
                  * (clip->duration > span ? self->scroll_time / (clip->duration - span) : 0);
      cairo_rectangle (cr, left, height - 5, length, 3);
      cairo_fill (cr);
    }
}

static void
paint_background (cairo_t *cr)
{
  cairo_set_source_rgb (cr, 0.11, 0.11, 0.12);
  cairo_paint (cr);
}

/* The rows, their keys, the ruler and the corner over the background, covering the widget:
 * from the last drawing unless something they show changed (a long capture's keys cost
 * milliseconds a frame to draw again). */
static void
draw_layer (BroomeTimeline *self, cairo_t *cr, double width, double height, const BClip *clip)
{
  int scale = gtk_widget_get_scale_factor (GTK_WIDGET (self));
  int w = (int)width * scale, h = (int)height * scale;
  cairo_t *layer_cr;

  if (self->layer != NULL
      && (cairo_image_surface_get_width (self->layer) != w
          || cairo_image_surface_get_height (self->layer) != h))
    g_clear_pointer (&self->layer, cairo_surface_destroy);
  if (self->layer == NULL)
    {
      self->layer = cairo_surface_create_similar_image (cairo_get_target (cr), CAIRO_FORMAT_RGB24,
                                                        w, h);
      cairo_surface_set_device_scale (self->layer, scale, scale);
      self->layer_valid = FALSE;
    }
  if (!self->layer_valid || self->layer_clip != clip
      || self->layer_serial != b_track_serial_latest ())
    {
      self->layer_clip = clip;
      self->layer_serial = b_track_serial_latest ();
      layer_cr = cairo_create (self->layer);
      paint_background (layer_cr);
      draw_rows (self, layer_cr, width, height, clip);
      draw_ruler (self, layer_cr, width, clip);
      draw_corner (self, layer_cr, clip);
      cairo_destroy (layer_cr);
      self->layer_valid = TRUE;
    }
  cairo_set_source_surface (cr, self->layer, 0, 0);
  cairo_paint (cr);
}

gboolean
broome_timeline_draw (GtkWidget *widget, cairo_t *cr)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  double width = gtk_widget_get_allocated_width (widget);
  double height = gtk_widget_get_allocated_height (widget);
  const BClip *clip;

  clip = broome_timeline_clip (self);
  if (clip == NULL)
    {
      paint_background (cr);
      return FALSE;
    }

  if (G_UNLIKELY (broome_frame_log_enabled ()))
    {
      /* Benchmarks click the timeline: where it is on the screen, in root coordinates. Asking
       * the X server waits for it to take the frame's pictures, so only when the allocation
       * changed (the benchmarks' windows are not moved). */
      static GtkAllocation logged = { -1, -1, -1, -1 };
      int x = 0, y = 0;
      GtkAllocation a;
      gtk_widget_get_allocation (widget, &a);
      if (a.x != logged.x || a.y != logged.y || a.width != logged.width
          || a.height != logged.height)
        {
          gdk_window_get_origin (gtk_widget_get_window (widget), &x, &y);
          broome_frame_log ("timeline", "%d %d %d %d",
                            x + (gtk_widget_get_has_window (widget) ? 0 : a.x),
                            y + (gtk_widget_get_has_window (widget) ? 0 : a.y), a.width, a.height);
          logged = a;
        }
    }

  /* What is in view, with a marker's width to spare on either side. */
  self->draw_t0 = broome_timeline_x_to_time_unclamped (self, TL_HEADER_WIDTH - TL_KEY_RADIUS - 2);
  self->draw_t1 = broome_timeline_x_to_time_unclamped (self, width + TL_KEY_RADIUS + 2);
  draw_layer (self, cr, width, height, clip);

  if (self->drag == TL_DRAG_RUBBER && self->moved)
    {
      cairo_rectangle (cr, MIN (self->press_x, self->pointer_x) + 0.5,
                       MIN (self->press_y, self->pointer_y) + 0.5,
                       fabs (self->pointer_x - self->press_x),
                       fabs (self->pointer_y - self->press_y));
      cairo_set_source_rgba (cr, 0.29, 0.56, 0.89, 0.18);
      cairo_fill_preserve (cr);
      cairo_set_source_rgba (cr, 0.29, 0.56, 0.89, 0.8);
      cairo_set_line_width (cr, 1);
      cairo_stroke (cr);
    }

  draw_playhead (self, cr, width, height, clip);
  draw_scroll_indicators (self, cr, width, height, clip);

  if (gtk_widget_has_visible_focus (widget))
    gtk_render_focus (gtk_widget_get_style_context (widget), cr, 1, 1, width - 2, height - 2);
  return FALSE;
}
