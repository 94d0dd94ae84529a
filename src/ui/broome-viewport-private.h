/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What BroomeViewport's two files share: the instance struct, and the drawing area's handlers of
 * the template that broome-viewport-gl.c implements. */
#pragma once

#include "broome-rotate-drag.h"
#include "broome-viewport.h"
#include "renderer.h"

G_BEGIN_DECLS

typedef enum
{
  DRAG_NONE,
  DRAG_CLICK, /* left button down, not yet moved: a pick on release */
  DRAG_ORBIT,
  DRAG_PAN,
  DRAG_ZOOM,
  DRAG_ROTATE, /* the rotate tool: a left drag turns the selected bone */
} DragMode;

struct _BroomeViewport
{
  GtkOverlay parent_instance;

  /* template widgets */
  GtkDrawingArea *area;
  GtkLabel *view_label;
  GtkToggleButton *maximize_button;
  GtkImage *maximize_image;

  /* owned */
  BroomeViewState *state;
  BRenderer *renderer;
  GError *error; /* why the view cannot draw, shown in its place */
  cairo_surface_t *image; /* the last frame rendered, which the area paints */
  guint8 *row;            /* one of its rows, for turning it the right way up */
  gboolean dirty;         /* the image no longer shows what the view would draw */

  BCamera camera;
  gboolean framed; /* the first frame-all waits for a real size */
  gboolean maximized;
  gulong invalidated_id;
  gulong reset_id;

  DragMode drag;
  double press_x, press_y;
  double last_x, last_y;
  BroomeRotateDrag rotate; /* active during a rotate-tool drag or after R until a click */
};

/* The drawing area's size in widget pixels. */
void broome_viewport_widget_size (BroomeViewport *self, int *width, int *height);
/* Bounds to frame: of a bone in the current pose, or (bone -1) of every bone over the whole
 * clip; FALSE without a document or bones. */
gboolean broome_viewport_pose_bounds (BroomeViewport *self, int bone, BVec3 *min, BVec3 *max);

void broome_viewport_gl_realize (GtkWidget *area, BroomeViewport *self);
void broome_viewport_gl_unrealize (GtkWidget *area, BroomeViewport *self);
/* Renders when the view is dirty or resized, then paints the last frame (or the error). */
gboolean broome_viewport_gl_draw (GtkWidget *area, cairo_t *cr, BroomeViewport *self);

G_END_DECLS
