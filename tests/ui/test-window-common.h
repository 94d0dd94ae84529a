/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the window and viewport tests share: one editor window on the demo at the screen's
 * top-left corner under a real X display (Xvfb, Mesa's OpenGL), real clicks through the X
 * server, and where the demo's joints project in a view. */
#pragma once

#include <gtk/gtk.h>

#include "broome-window.h"
#include "test-ui-common.h"

G_BEGIN_DECLS

extern BroomeWindow *test_window;

/* Initialises GTK and opens the demo window with its four viewports mapped; FALSE (after
 * printing a TAP skip plan) without an X display or an OpenGL 3.3 core context. */
gboolean test_window_init (int *argc, char ***argv);
void test_window_finish (void);

/* A real click at widget coordinates (y down): the pointer moves there, then X events go
 * through the server, as a user's would. */
void test_click (GtkWidget *widget, double x, double y);

/* The window's document's pose and skeleton. */
const BPose *test_demo_pose (void);
const BSkeleton *test_demo_skeleton (void);

/* The size of a viewport's GL area in widget coordinates. */
void test_viewport_size (BroomeViewport *viewport, int *w, int *h);
/* Where bone's joint projects in the viewport; FALSE when it falls outside the view. */
gboolean test_project_joint (BroomeViewport *viewport, guint bone, double *x, double *y);

G_END_DECLS
