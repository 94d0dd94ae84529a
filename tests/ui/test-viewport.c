/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The editor's four viewports under a real X display (Xvfb, Mesa): they read back bone pixels
 * where the demo's joints project and grid elsewhere, a click on a joint picks the bone (and the
 * outliner follows), they redraw only on a change, paint the frame they render (after a jump of
 * the time, first without the ghosts), the Euler display's status, and maximise.
 * Skipped without a display or an OpenGL 3.3 context. */

#include "config.h"

#include <math.h>
#include <string.h>

#include "renderer.h"
#include "test-window-common.h"

typedef struct
{
  GBytes *pixels;
  int width, height;
} Frame;

static void
frame_clear (Frame *f)
{
  g_clear_pointer (&f->pixels, g_bytes_unref);
}

static void
read_frame (BroomeViewport *viewport, Frame *f)
{
  g_autoptr (GError) error = NULL;

  f->pixels = broome_viewport_read_pixels (viewport, &f->width, &f->height, &error);
  g_assert_no_error (error);
  g_assert_nonnull (f->pixels);
}

/* Pixel at window coordinates (y down) of the widget; the framebuffer is bottom-up. */
static const guint8 *
frame_pixel (const Frame *f, int scale, int x, int y)
{
  const guint8 *data = g_bytes_get_data (f->pixels, NULL);
  int fx = CLAMP (x * scale, 0, f->width - 1);
  int fy = CLAMP (f->height - 1 - y * scale, 0, f->height - 1);
  return data + ((gsize)fy * f->width + fx) * 4;
}

static guint8
to_byte (float c)
{
  return (guint8)lround (CLAMP (c, 0, 1) * 255);
}

static int
colour_distance (const guint8 *p, BColor c)
{
  return abs (p[0] - to_byte (c.r)) + abs (p[1] - to_byte (c.g)) + abs (p[2] - to_byte (c.b));
}

static gboolean
is_background (const guint8 *p)
{
  return colour_distance (p, b_render_background_color ()) <= 6;
}

/* Orange of the selected bone, allowing for shading: red well above green above blue. */
static gboolean
is_selected_colour (const guint8 *p)
{
  return p[0] > 90 && p[0] > p[1] + 30 && p[1] > p[2] + 15;
}

static gboolean
is_neutral (const guint8 *p)
{
  return abs (p[0] - p[1]) < 14 && abs (p[1] - p[2]) < 14;
}

/* A neutral grey a little lighter than the background: the grid's lines. Bones are grey too
 * but much lighter, and callers only look where no bone projects. */
static gboolean
is_grid_colour (const guint8 *p)
{
  return !is_background (p) && is_neutral (p) && p[0] > to_byte (b_render_background_color ().r)
         && p[0] < 140;
}

typedef struct
{
  double x, y;
} BProjected;

static double
segment_distance (double px, double py, double ax, double ay, double bx, double by)
{
  double dx = bx - ax, dy = by - ay;
  double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? CLAMP (((px - ax) * dx + (py - ay) * dy) / len2, 0, 1) : 0;
  return hypot (px - (ax + t * dx), py - (ay + t * dy));
}

/* Every projected joint in every view lies on non-background pixels; the selected bone's
 * joint is orange; pixels far from every joint include grid lines; the four frames differ. */
static void
test_viewports_read_back (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  BroomeDocument *document = broome_window_get_document (test_window);
  const guint n_bones = b_skeleton_n_bones (test_demo_skeleton ());
  Frame frames[BROOME_QUAD_VIEW_N_VIEWPORTS] = { { 0 } };
  BroomeViewState *state = broome_quad_view_get_view_state (quad);
  guint selected = n_bones / 2;

  /* Only the pose: ghosts and the trail would be bone-coloured pixels away from the joints. */
  g_object_set (state, "onion-skin", FALSE, "motion-trail", FALSE, NULL);
  broome_document_set_selected_bone (document, (int)selected);
  test_drain (5);

  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    {
      BroomeViewport *viewport = broome_quad_view_get_viewport (quad, v);
      int scale = gtk_widget_get_scale_factor (GTK_WIDGET (viewport));
      int w, h, grid_pixels = 0, far_pixels = 0, bright_pixels = 0, orange_pixels = 0;
      int on_joint = 0, projected = 0;
      g_autofree BProjected *joints = g_new0 (BProjected, n_bones);
      g_autofree BProjected *tips = g_new0 (BProjected, n_bones);
      gboolean selected_seen = FALSE;
      double sx, sy;

      read_frame (viewport, &frames[v]);
      test_viewport_size (viewport, &w, &h);
      for (guint b = 0; b < n_bones; b++)
        {
          double depth;
          /* Off-screen points still give a segment to keep away from. */
          b_camera_project (broome_viewport_get_camera (viewport), w, h,
                            b_pose_world_position (test_demo_pose (), b), &joints[b].x,
                            &joints[b].y, &depth);
          b_camera_project (broome_viewport_get_camera (viewport), w, h,
                            b_scene_bone_tip (test_demo_skeleton (), test_demo_pose (), b),
                            &tips[b].x, &tips[b].y, &depth);
        }
      g_assert_cmpint (frames[v].width, ==, w * scale);
      g_assert_cmpint (frames[v].height, ==, h * scale);

      for (guint b = 0; b < n_bones; b++)
        {
          double x, y;
          gboolean hit = FALSE;

          if (!test_project_joint (viewport, b, &x, &y))
            continue;
          projected++;
          /* A joint sphere is a few pixels across: look at the 5x5 block around it. */
          for (int dy = -2; dy <= 2 && !hit; dy++)
            for (int dx = -2; dx <= 2 && !hit; dx++)
              hit = !is_background (frame_pixel (&frames[v], scale, (int)x + dx, (int)y + dy));
          on_joint += hit;
          if (!hit)
            g_test_message ("view %u: joint of bone %u at (%.1f, %.1f) is background", v, b, x, y);
        }
      g_assert_cmpint (projected, >=, (int)n_bones * 3 / 4);
      g_assert_cmpint (on_joint, ==, projected);

      g_assert_true (test_project_joint (viewport, selected, &sx, &sy));
      for (int dy = -3; dy <= 3; dy++)
        for (int dx = -3; dx <= 3; dx++)
          selected_seen
              |= is_selected_colour (frame_pixel (&frames[v], scale, (int)sx + dx, (int)sy + dy));
      g_assert_true (selected_seen);

      /* Away from the figure: a lattice of pixels at least 30 px from every bone, outside the
       * orientation gizmo's corner. There the grid shows (and no bone colour does). */
      for (int y = 4; y < h - 4; y += 3)
        for (int x = 4; x < w - 4; x += 3)
          {
            gboolean near = (x < 90 && y > h - 90);
            const guint8 *p;

            for (guint b = 0; b < n_bones && !near; b++)
              near = segment_distance (x, y, joints[b].x, joints[b].y, tips[b].x, tips[b].y) < 30;
            if (near)
              continue;
            far_pixels++;
            p = frame_pixel (&frames[v], scale, x, y);
            grid_pixels += is_grid_colour (p);
            bright_pixels += is_neutral (p) && p[0] >= 140;
            orange_pixels += is_selected_colour (p);
          }
      g_test_message ("view %u: of %d far pixels %d grid, %d bright, %d orange", v, far_pixels,
                      grid_pixels, bright_pixels, orange_pixels);
      g_assert_cmpint (far_pixels, >, 1000);
      g_assert_cmpint (grid_pixels, >, far_pixels / 50);
      g_assert_cmpint (bright_pixels, <, far_pixels / 100);
      g_assert_cmpint (orange_pixels, ==, 0);
    }

  for (guint a = 0; a < BROOME_QUAD_VIEW_N_VIEWPORTS; a++)
    for (guint b = a + 1; b < BROOME_QUAD_VIEW_N_VIEWPORTS; b++)
      {
        gsize size_a, size_b, differ = 0;
        const guint8 *pa = g_bytes_get_data (frames[a].pixels, &size_a);
        const guint8 *pb = g_bytes_get_data (frames[b].pixels, &size_b);

        for (gsize i = 0; i < MIN (size_a, size_b); i += 4)
          differ += abs (pa[i] - pb[i]) + abs (pa[i + 1] - pb[i + 1]) > 24;
        g_test_message ("views %u and %u differ in %" G_GSIZE_FORMAT " pixels", a, b, differ);
        g_assert_cmpuint (differ, >, MIN (size_a, size_b) / 4 / 100);
      }

  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    frame_clear (&frames[v]);
  broome_document_set_selected_bone (document, -1);
  g_object_set (state, "onion-skin", TRUE, "motion-trail", TRUE, NULL);
}

static int expected_bone;

static gboolean
selection_is_expected (gpointer data)
{
  return broome_document_get_selected_bone (broome_window_get_document (test_window))
         == expected_bone;
}

static int
outliner_selected_bone (void)
{
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (test_window));
  GtkTreeModel *model;
  GtkTreeIter iter;
  int bone = -1;

  if (gtk_tree_selection_get_selected (gtk_tree_view_get_selection (tree), &model, &iter))
    gtk_tree_model_get (model, &iter, BROOME_OUTLINER_COLUMN_BONE, &bone, -1);
  return bone;
}

/* A real click (XTest through GDK) on a projected joint in each view selects that bone, the
 * outliner's selection follows; selecting in the outliner selects in the document. */
static void
test_pick_by_click (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  BroomeDocument *document = broome_window_get_document (test_window);
  const guint n_bones = b_skeleton_n_bones (test_demo_skeleton ());

  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    {
      BroomeViewport *viewport = broome_quad_view_get_viewport (quad, v);
      GtkWidget *area = broome_viewport_get_area (viewport);
      int target = -1;
      double x = 0, y = 0;

      /* The joint this view's picking itself resolves to (joints may overlap in a view). */
      for (guint b = (v * 5) % n_bones, i = 0; i < n_bones; i++, b = (b + 1) % n_bones)
        if (test_project_joint (viewport, b, &x, &y)
            && broome_viewport_pick (viewport, x, y) == (int)b)
          {
            target = (int)b;
            break;
          }
      g_assert_cmpint (target, >=, 0);
      /* The picking rule itself: a pixel far off the figure picks nothing. */
      g_assert_cmpint (broome_viewport_pick (viewport, 2, 2), ==, -1);

      broome_document_set_selected_bone (document, -1);
      expected_bone = target;
      test_click (area, x, y);
      g_assert_true (test_wait_for (selection_is_expected, NULL));
      g_assert_cmpint (outliner_selected_bone (), ==, target);
    }

  /* And back: the outliner selects in the document. */
  {
    GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (test_window));
    g_autoptr (GtkTreePath) path = gtk_tree_path_new_first ();

    gtk_tree_selection_select_path (gtk_tree_view_get_selection (tree), path);
    g_assert_cmpint (broome_document_get_selected_bone (document), ==, outliner_selected_bone ());
    g_assert_cmpint (outliner_selected_bone (), >=, 0);
  }
}

static guint renders;

static gboolean
count_render (GSignalInvocationHint *hint, guint n_params, const GValue *params, gpointer data)
{
  renders++;
  return TRUE;
}

static gboolean
four_renders (gpointer data)
{
  return renders >= BROOME_QUAD_VIEW_N_VIEWPORTS;
}

/* Nothing changes, nothing is drawn; a new time redraws every view, through the frame clock. */
static void
test_redraw_only_on_change (void)
{
  guint signal_id = g_signal_lookup ("rendered", BROOME_TYPE_VIEWPORT);
  gulong hook = g_signal_add_emission_hook (signal_id, 0, count_render, NULL, NULL);
  BroomeDocument *document = broome_window_get_document (test_window);

  /* Measured without a selection and once the window has settled: selecting a bone (the
   * previous test) relays out the side bar for a while, which resizes and so redraws the
   * views; with a bone selected a new time may do the same (the Pose panel's text changes). */
  broome_document_set_selected_bone (document, -1);
  for (int i = 0; i < 30; i++)
    {
      test_drain (20);
      g_usleep (50000);
    }
  renders = 0;
  test_drain (100);
  g_assert_cmpuint (renders, ==, 0);

  broome_document_set_current_time (document, 0.25);
  g_assert_true (test_wait_for (four_renders, NULL));
  test_drain (20);
  g_assert_cmpuint (renders, ==, BROOME_QUAD_VIEW_N_VIEWPORTS);
  g_signal_remove_emission_hook (signal_id, hook);
}

static gboolean
euler_status_agrees (gpointer data)
{
  GtkLabel *label = data;
  return gtk_widget_get_visible (GTK_WIDGET (label))
         && strstr (gtk_label_get_text (label), "agrees") != NULL;
}

static gboolean
euler_status_quaternions (gpointer data)
{
  return g_str_equal (gtk_label_get_text (data), "Display through quaternions");
}

static void
find_labels (GtkWidget *widget, gpointer data)
{
  if (GTK_IS_LABEL (widget))
    *(GList **)data = g_list_prepend (*(GList **)data, widget);
  else if (GTK_IS_CONTAINER (widget))
    gtk_container_forall (GTK_CONTAINER (widget), find_labels, data);
}

/* Lander's Figure 3 switch: with the pose built through Euler matrices the status says it
 * agrees with the quaternion path. */
static void
test_euler_display_status (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  GList *labels = NULL;
  GtkLabel *status = NULL;

  broome_document_set_current_time (broome_window_get_document (test_window), 0.35);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "euler-display", NULL);
  gtk_container_forall (GTK_CONTAINER (quad), find_labels, &labels);
  for (GList *l = labels; l; l = l->next)
    if (g_str_has_prefix (gtk_label_get_text (l->data), "Display through"))
      status = l->data;
  g_list_free (labels);
  g_assert_nonnull (status);
  g_assert_true (test_wait_for (euler_status_agrees, status));
  g_test_message ("%s", gtk_label_get_text (status));
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "euler-display", NULL);
  g_assert_true (test_wait_for (euler_status_quaternions, status));
}

static void
test_maximize (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  BroomeViewport *side = broome_quad_view_get_viewport (quad, 3);
  int w_before = gtk_widget_get_allocated_width (GTK_WIDGET (side));
  int h_before = gtk_widget_get_allocated_height (GTK_WIDGET (side));
  GList *children = gtk_container_get_children (GTK_CONTAINER (side));
  GtkWidget *button = NULL;

  /* The toggle is the viewport's only GtkToggleButton overlay child. */
  for (GList *c = children; c; c = c->next)
    if (GTK_IS_TOGGLE_BUTTON (c->data))
      button = c->data;
  g_list_free (children);
  g_assert_nonnull (button);

  gtk_button_clicked (GTK_BUTTON (button));
  test_drain (20);
  g_assert_true (broome_quad_view_get_maximized (quad) == side);
  for (guint i = 0; i < 3; i++)
    g_assert_false (gtk_widget_get_visible (GTK_WIDGET (broome_quad_view_get_viewport (quad, i))));
  g_assert_cmpint (gtk_widget_get_allocated_width (GTK_WIDGET (side)), >, w_before * 3 / 2);
  g_assert_cmpint (gtk_widget_get_allocated_height (GTK_WIDGET (side)), >, h_before * 3 / 2);

  gtk_button_clicked (GTK_BUTTON (button));
  test_drain (20);
  g_assert_null (broome_quad_view_get_maximized (quad));
  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    g_assert_true (gtk_widget_get_visible (GTK_WIDGET (broome_quad_view_get_viewport (quad, i))));
  g_assert_cmpint (abs (gtk_widget_get_allocated_width (GTK_WIDGET (side)) - w_before), <=, 2);

  /* The window action maximises the active view and back. */
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "toggle-maximize", NULL);
  test_drain (5);
  g_assert_nonnull (broome_quad_view_get_maximized (quad));
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "toggle-maximize", NULL);
  test_drain (5);
  g_assert_null (broome_quad_view_get_maximized (quad));
}

/* Pixels of the area's painted picture that differ from the read-back frame (y flipped, xRGB
 * against RGBA), or -1 when the sizes differ. */
static int
painted_mismatches (BroomeViewport *viewport)
{
  GtkWidget *area = broome_viewport_get_area (viewport);
  int w = gtk_widget_get_allocated_width (area), h = gtk_widget_get_allocated_height (area);
  cairo_surface_t *image = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, w, h);
  cairo_t *cr = cairo_create (image);
  Frame f = { 0 };
  int wrong = 0;

  gtk_widget_draw (area, cr);
  cairo_destroy (cr);
  cairo_surface_flush (image);
  read_frame (viewport, &f);
  if (f.width != w || f.height != h)
    wrong = -1;
  for (int y = 0; wrong >= 0 && y < h; y++)
    for (int x = 0; x < w; x++)
      {
        guint32 painted = ((const guint32 *)(cairo_image_surface_get_data (image)
                                              + y * cairo_image_surface_get_stride (image)))[x];
        const guint8 *read = frame_pixel (&f, 1, x, y);

        if (((painted >> 16) & 0xff) != read[0] || ((painted >> 8) & 0xff) != read[1]
            || (painted & 0xff) != read[2])
          wrong++;
      }
  frame_clear (&f);
  cairo_surface_destroy (image);
  return wrong;
}

/* What the area paints is the view's frame the right way up, and a new time paints the new
 * frame, not the last one again. */
static void
test_painted_frame (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  BroomeDocument *document = broome_window_get_document (test_window);

  if (gtk_widget_get_scale_factor (GTK_WIDGET (test_window)) != 1)
    {
      g_test_skip ("the comparison is pixel for pixel at scale 1");
      return;
    }
  broome_document_set_current_time (document, 0.1);
  test_drain (5);
  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    g_assert_cmpint (painted_mismatches (broome_quad_view_get_viewport (quad, v)), ==, 0);
  broome_document_set_current_time (document, 0.45);
  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    g_assert_cmpint (painted_mismatches (broome_quad_view_get_viewport (quad, v)), ==, 0);
}

static gboolean
ghosts_back (gpointer data)
{
  return !broome_view_state_get_ghosts_wait (data);
}

/* A jump of the time paints the new pose at once, without the onion skin's ghosts (the painted
 * picture differs from the frame read back, which has them), and the ghosts once the time has
 * settled (not at the next step of a drag); a step among the ghosts, and playback's frames, draw
 * them at once. */
static void
test_ghosts_wait (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  BroomeDocument *document = broome_window_get_document (test_window);
  BroomeViewState *state = broome_quad_view_get_view_state (quad);
  BroomePlayback *playback = broome_window_get_playback (test_window);
  GSettings *settings = broome_view_state_get_gsettings (state);
  int differ = 0;

  if (gtk_widget_get_scale_factor (GTK_WIDGET (test_window)) != 1)
    {
      g_test_skip ("the comparison is pixel for pixel at scale 1");
      return;
    }
  if (settings == NULL)
    {
      g_test_skip ("needs the settings schema");
      return;
    }
  /* the whole skeleton ghosted at two keys each side (0.1 s apart in the demo) */
  g_settings_set_boolean (settings, "onion-whole-skeleton", TRUE);
  g_object_set (state, "onion-skin", TRUE, NULL);
  broome_document_set_current_time (document, 0.1);
  test_drain (20);
  g_assert_false (broome_view_state_get_ghosts_wait (state));

  /* drawn here, before the main loop runs the idle that asks for the ghosts */
  broome_document_set_current_time (document, 0.7);
  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    {
      int wrong = painted_mismatches (broome_quad_view_get_viewport (quad, v));

      g_assert_cmpint (wrong, >=, 0);
      differ += wrong;
    }
  g_test_message ("pixels painted without the ghosts: %d", differ);
  g_assert_cmpint (differ, >, 50);
  g_assert_true (broome_view_state_get_ghosts_wait (state));
  /* a step right after the jump (a drag goes on) keeps them waiting: they do not come and go */
  broome_document_set_current_time (document, 0.72);
  broome_view_state_get_scene (state);
  g_assert_true (broome_view_state_get_ghosts_wait (state));
  g_assert_true (test_wait_for (ghosts_back, state));
  test_drain (20);
  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    g_assert_cmpint (painted_mismatches (broome_quad_view_get_viewport (quad, v)), ==, 0);

  broome_document_set_current_time (document, 0.8);
  broome_view_state_get_scene (state);
  g_assert_false (broome_view_state_get_ghosts_wait (state));
  /* A scrub (the pointer on the timeline's ruler) within their span waits for them when it
   * changes them, and not when it keeps them (with no in-between ghosts, which fade with the
   * time): keys 0.6 and 0.7 before 0.8, 0.7 and 0.8 before 0.85 and 0.87. */
  g_settings_set_boolean (settings, "onion-inbetweens", FALSE);
  broome_view_state_get_scene (state);
  g_assert_false (broome_view_state_get_ghosts_wait (state));
  broome_document_scrub_to (document, 0.85);
  broome_view_state_get_scene (state);
  g_assert_true (broome_view_state_get_ghosts_wait (state));
  g_assert_true (test_wait_for (ghosts_back, state));
  broome_document_scrub_to (document, 0.87);
  broome_view_state_get_scene (state);
  g_assert_false (broome_view_state_get_ghosts_wait (state));
  g_settings_reset (settings, "onion-inbetweens");
  broome_document_scrub_to (document, 0.89);
  broome_view_state_get_scene (state);
  g_assert_true (broome_view_state_get_ghosts_wait (state));
  g_assert_true (test_wait_for (ghosts_back, state));
  g_object_set (playback, "playing", TRUE, NULL);
  broome_document_set_current_time (document, 0.1);
  broome_view_state_get_scene (state);
  g_assert_false (broome_view_state_get_ghosts_wait (state));
  g_object_set (playback, "playing", FALSE, NULL);
  g_settings_reset (settings, "onion-whole-skeleton");
  test_drain (20);
}

/* The views' context and programs came from the start-up thread's warm-up (which also drew a
 * frame of each kind), and the views draw with them. */
static void
test_warm_up (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (test_window);
  Frame f = { 0 };

  g_assert_true (broome_viewport_gl_warmed ());
  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    {
      read_frame (broome_quad_view_get_viewport (quad, v), &f);
      g_assert_cmpint (f.width, >, 0);
      frame_clear (&f);
    }
}

int
main (int argc, char **argv)
{
  int status;

  if (!test_window_init (&argc, &argv))
    return 0;
  g_test_add_func ("/ui/viewport/warm-up", test_warm_up);
  g_test_add_func ("/ui/viewport/read-back", test_viewports_read_back);
  g_test_add_func ("/ui/viewport/pick-by-click", test_pick_by_click);
  g_test_add_func ("/ui/viewport/redraw-only-on-change", test_redraw_only_on_change);
  g_test_add_func ("/ui/viewport/painted-frame", test_painted_frame);
  g_test_add_func ("/ui/viewport/ghosts-wait", test_ghosts_wait);
  g_test_add_func ("/ui/viewport/euler-display-status", test_euler_display_status);
  g_test_add_func ("/ui/quad-view/maximize", test_maximize);
  status = g_test_run ();
  test_window_finish ();
  return status;
}
