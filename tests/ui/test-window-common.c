/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The window and viewport tests' demo window, real clicks and joint projection. */

#include "config.h"

#include <math.h>

#include "renderer.h"
#include "test-window-common.h"

static BroomeApplication *test_app;
BroomeWindow *test_window;

static gboolean
viewports_realized (gpointer data)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);

  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    {
      GtkWidget *area
          = broome_viewport_get_area (broome_quad_view_get_viewport (quad, i));
      if (!gtk_widget_get_mapped (area) || gtk_widget_get_allocated_width (area) < 50)
        return FALSE;
    }
  return TRUE;
}

/* GL 3.3 core must be there, else the viewports show an error and the tests are meaningless. */
static gboolean
gl_works (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  const GError *error = broome_viewport_get_error (broome_quad_view_get_viewport (quad, 0));

  if (error != NULL)
    g_printerr ("no usable OpenGL: %s\n", error->message);
  return error == NULL;
}

gboolean
test_window_init (int *argc, char ***argv)
{
  /* GDK's X11 test clicks are core X events sent to the window, which GTK only reads when it
   * selects core events instead of XInput 2. */
  g_setenv ("GDK_CORE_DEVICE_EVENTS", "1", TRUE);
  if (!test_gtk_init (argc, argv))
    return FALSE;
  test_app = test_application_new ();
  test_window = test_activate_window (test_app, 0, 0);

  if (!test_wait_for (viewports_realized, NULL))
    g_error ("the viewports never mapped");
  test_drain (10);
  if (!gl_works ())
    {
      test_skip_all ("no OpenGL 3.3 core context");
      return FALSE;
    }
  return TRUE;
}

void
test_window_finish (void)
{
  gtk_widget_destroy (GTK_WIDGET (test_window));
  test_drain (2);
  g_clear_object (&test_app);
}

/* GDK sends a click to the window it last saw the pointer enter, so the pointer moves first. */
void
test_click (GtkWidget *widget, double x, double y)
{
  GdkWindow *gdk_window = gtk_widget_get_window (GTK_WIDGET (test_window));
  GdkDisplay *display = gdk_window_get_display (gdk_window);
  int tx, ty, ox, oy;

  gtk_widget_translate_coordinates (widget, GTK_WIDGET (test_window), (int)lround (x),
                                    (int)lround (y), &tx, &ty);
  gdk_window_get_origin (gdk_window, &ox, &oy);
  gdk_device_warp (gdk_seat_get_pointer (gdk_display_get_default_seat (display)),
                   gdk_window_get_screen (gdk_window), ox + tx, oy + ty);
  test_drain (20);
  g_assert_true (gdk_test_simulate_button (gdk_window, tx, ty, 1, 0, GDK_BUTTON_PRESS));
  g_assert_true (gdk_test_simulate_button (gdk_window, tx, ty, 1, 0, GDK_BUTTON_RELEASE));
}

const BPose *
test_demo_pose (void)
{
  return broome_document_get_pose (broome_window_get_document (test_window));
}

const BSkeleton *
test_demo_skeleton (void)
{
  return broome_document_get_skeleton (broome_window_get_document (test_window));
}

void
test_viewport_size (BroomeViewport *viewport, int *w, int *h)
{
  GtkWidget *area = broome_viewport_get_area (viewport);
  *w = gtk_widget_get_allocated_width (area);
  *h = gtk_widget_get_allocated_height (area);
}

gboolean
test_project_joint (BroomeViewport *viewport, guint bone, double *x, double *y)
{
  int w, h;
  double depth;

  test_viewport_size (viewport, &w, &h);
  return b_camera_project (broome_viewport_get_camera (viewport), w, h,
                           b_pose_world_position (test_demo_pose (), bone), x, y, &depth)
         && *x >= 0 && *y >= 0 && *x < w && *y < h;
}
