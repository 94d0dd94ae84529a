/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeViewport: one labelled OpenGL view of the shared scene through its own camera, with
 * mouse navigation, picking and a maximise toggle. Signal "rendered" (no arguments): the view
 * drew a new frame, after its scene, camera or size changed. */
#pragma once

#include <gtk/gtk.h>

#include "broome-view-state.h"
#include "camera.h"

G_BEGIN_DECLS

#define BROOME_TYPE_VIEWPORT (broome_viewport_get_type ())
G_DECLARE_FINAL_TYPE (BroomeViewport, broome_viewport, BROOME, VIEWPORT, GtkOverlay)

GtkWidget *broome_viewport_new (BView view);
BroomeViewState *broome_viewport_get_view_state (BroomeViewport *self);
void broome_viewport_set_view_state (BroomeViewport *self, BroomeViewState *state);

/* The drawing area that shows the view and takes its pointer and keyboard events. */
GtkWidget *broome_viewport_get_area (BroomeViewport *self);
/* Why the view cannot draw (no OpenGL 3.3 context, a shader that does not build), shown in its
 * place; NULL when it draws. Known once the view is realized. */
const GError *broome_viewport_get_error (BroomeViewport *self);
const BCamera *broome_viewport_get_camera (BroomeViewport *self);
BView broome_viewport_get_view (BroomeViewport *self);
/* View preset: Front, Side, Top or Perspective (the label follows). */
void broome_viewport_set_view (BroomeViewport *self, BView view);
void broome_viewport_frame_all (BroomeViewport *self);
/* Frames the selected bone, or everything without a selection. */
void broome_viewport_frame_selected (BroomeViewport *self);

gboolean broome_viewport_get_maximized (BroomeViewport *self);
void broome_viewport_set_maximized (BroomeViewport *self, gboolean maximized);

/* The bone under a widget pixel (y down), or -1; what a click selects. */
int broome_viewport_pick (BroomeViewport *self, double x, double y);

/* Renders the current frame into the view's framebuffer and reads it back: RGBA, rows
 * bottom-up (as glReadPixels gives them), width x height framebuffer pixels, ghosts included
 * (even while the views' own frames leave them out after a jump). NULL with an error when
 * there is no GL context. For tests and screenshots. */
GBytes *broome_viewport_read_pixels (BroomeViewport *self, int *width, int *height, GError **error);

/* Added by the keyframe editing (issue 6): R. Starts turning the selected bone with the arcball
 * from where the pointer is; the pointer turns it until a left click keeps the rotation (keyed
 * at the playhead, one undo step) or Escape or another button drops it. FALSE without a
 * selected bone. */
gboolean broome_viewport_begin_rotate (BroomeViewport *self);


/* Start-up: sets up the views' OpenGL context, compiles their programs and has the driver
 * compile the shader variants a frame uses, on the calling thread, once (the application's
 * start-up thread calls it; the first view to draw waits for it, or does without). */
void broome_viewport_gl_warm_up (void);
/* TRUE once the warm-up compiled the programs that the views then share. */
gboolean broome_viewport_gl_warmed (void);

G_END_DECLS
