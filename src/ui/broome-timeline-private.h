/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The timeline's state and layout, shared by its drawing (broome-timeline-draw.c) and its
 * pointer and keyboard handling (broome-timeline-input.c). */
#pragma once

#include "broome-timeline.h"

G_BEGIN_DECLS

#define TL_HEADER_WIDTH 118.0 /* the bone names column */
#define TL_ROW_HEIGHT 18.0
#define TL_MARGIN 12.0 /* between the header and time 0, and after the clip's end */
#define TL_KEY_RADIUS 5.0
#define TL_MAX_ZOOM 4000.0 /* pixels per second */

typedef enum
{
  TL_DRAG_NONE,
  TL_DRAG_SCRUB,
  TL_DRAG_KEYS,   /* a press on a key: a click, or a retime once it moves */
  TL_DRAG_RUBBER, /* a press on empty rows: a rubber band */
} TlDrag;

struct _BroomeTimeline
{
  GtkDrawingArea parent_instance;

  /* owned */
  BroomeDocument *document;
  GArray *rows;             /* int: bone of each row, -1 the summary row */
  GArray *selection;        /* BroomeKeyRef, in the order keys were selected */
  GHashTable *selected_set; /* the same keys, for lookups (broome-timeline.c) */

  double zoom;        /* pixels per second; 0 fits the clip */
  double scroll_time; /* time at the left edge of the keys area while zoomed */
  double scroll_y;    /* pixels the rows are scrolled up */
  double inbetween_rate;
  double draw_t0, draw_t1; /* the times in view while drawing */

  TlDrag drag;
  double press_x, press_y;
  double pointer_x, pointer_y;
  gboolean moved; /* past the click slop */
  gboolean press_shift;
  gboolean toggle_on_release; /* a Shift-press on a selected key deselects it if not dragged */
  BroomeKeyRef press_key;     /* the key pressed (TL_DRAG_KEYS) */
  double drag_dt;             /* the retime shown in the preview */
  GArray *rubber_base;        /* BroomeKeyRef: the selection before the rubber band */

  /* Everything but the playhead, as last drawn; redrawn after broome_timeline_queue_redraw,
   * a resize, or when the clip shown or any track changed since (a preview): playback and
   * scrubbing move only the playhead. Its colours and fonts are its own, not the theme's, so a
   * restyle (the pointer coming in, the focus) leaves it as it is. */
  cairo_surface_t *layer;
  gboolean layer_valid;
  const BClip *layer_clip;
  guint64 layer_serial; /* b_track_serial_latest () when it was drawn */

  gulong pose_changed_id;
  gulong changed_id;
  gulong selection_id;
  gulong clip_id;
  gulong time_id;
};

/* Redraws the keys, rows and ruler at the next draw (what changes them calls this instead of
 * gtk_widget_queue_draw, which repaints them from the last drawing). */
void broome_timeline_queue_redraw (BroomeTimeline *self);

/* Layout. */
double broome_timeline_pixels_per_second (BroomeTimeline *self);
double broome_timeline_x_to_time_unclamped (BroomeTimeline *self, double x);
double broome_timeline_row_top (BroomeTimeline *self, guint row);
/* The row under y, or -1 (the ruler, below the last row). */
int broome_timeline_row_at (BroomeTimeline *self, double y);
void broome_timeline_rebuild_rows (BroomeTimeline *self);
const BClip *broome_timeline_clip (BroomeTimeline *self);
/* Where a key's marker is drawn (the marker's centre), per kind within a row. */
double broome_timeline_key_y (BroomeTimeline *self, guint row, BTrackKind kind);

/* Selection (broome-timeline-select.c). */
GHashTable *broome_timeline_selection_set_new (void);
void broome_timeline_prune_selection (BroomeTimeline *self);
gboolean broome_timeline_is_selected (BroomeTimeline *self, guint bone, BTrackKind kind,
                                      double time);
/* The key (of a bone row, or every key at that time for the summary row) under (x, y). */
gboolean broome_timeline_key_at (BroomeTimeline *self, double x, double y, BroomeKeyRef *key,
                                 gboolean *summary);
/* Every key whose marker lies in the rectangle. */
void broome_timeline_keys_in_rect (BroomeTimeline *self, double x0, double y0, double x1, double y1,
                                   GArray *out);
/* The first key of track at or after t (b_track_n_keys when none): where drawing and hit
 * tests start, so long captures cost only what shows. */
guint broome_timeline_first_key_from (const BTrack *track, double t);
/* Keys of the summary row's marker at time: every bone's, every kind. */
void broome_timeline_keys_at_time (BroomeTimeline *self, double time, GArray *out);
void broome_timeline_selection_changed (BroomeTimeline *self);
/* The only ways the selection changes, so its array and set stay one. */
void broome_timeline_selection_clear (BroomeTimeline *self);
void broome_timeline_selection_add (BroomeTimeline *self, const BroomeKeyRef *ref);
void broome_timeline_selection_remove (BroomeTimeline *self, const BroomeKeyRef *ref);

/* broome-timeline-draw.c */
gboolean broome_timeline_draw (GtkWidget *widget, cairo_t *cr);
/* The colour of a key marker, shared with the legend. */
void broome_timeline_interp_rgb (BInterp interp, double rgb[3]);

/* broome-timeline-input.c */
gboolean broome_timeline_button_press (GtkWidget *widget, GdkEventButton *event);
gboolean broome_timeline_button_release (GtkWidget *widget, GdkEventButton *event);
gboolean broome_timeline_motion_notify (GtkWidget *widget, GdkEventMotion *event);
gboolean broome_timeline_scroll (GtkWidget *widget, GdkEventScroll *event);
gboolean broome_timeline_key_press (GtkWidget *widget, GdkEventKey *event);
gboolean broome_timeline_query_tooltip (GtkWidget *widget, int x, int y, gboolean keyboard,
                                        GtkTooltip *tooltip);
void broome_timeline_cancel_drag (BroomeTimeline *self);

G_END_DECLS
