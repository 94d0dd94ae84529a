/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The editor window under a real X display (Xvfb, Mesa): it starts on the demo, the four
 * viewports read back bone pixels where the demo's joints project and grid elsewhere, a click
 * on a joint picks the bone (and the outliner follows), maximise, rename with undo/redo, and a
 * screenshot for people to look at. Skipped (77) without a display or an OpenGL 3.3 context. */

#include "config.h"

#include <gtk/gtk.h>
#include <math.h>

#include "broome-application.h"
#include "broome-window.h"
#include "demo.h"
#include "renderer.h"

static BroomeApplication *app;

/* Under TAP a skip is said in the plan: meson 1.0 counts exit status 77 of a TAP test as an
 * error, not as a skip. */
static int
skip (const char *reason)
{
  g_print ("1..0 # SKIP %s\n", reason);
  return 0;
}
static BroomeWindow *window;

/* Runs the main loop until cond (data) holds or about five seconds of iterations pass; GTK
 * needs several frames to map, allocate and draw. The bound counts iterations, not time. */
static gboolean
wait_for (gboolean (*cond) (gpointer), gpointer data)
{
  /* Up to about 30 s: llvmpipe on a loaded two-core machine can be that slow; a condition that
   * holds returns at once, so this only lengthens failures. */
  for (int i = 0; i < 30000; i++)
    {
      if (cond (data))
        return TRUE;
      while (gtk_events_pending ())
        gtk_main_iteration_do (FALSE);
      if (cond (data))
        return TRUE;
      g_usleep (1000);
    }
  return cond (data);
}

static void
drain (int rounds)
{
  for (int i = 0; i < rounds; i++)
    {
      while (gtk_events_pending ())
        gtk_main_iteration_do (FALSE);
      g_usleep (2000);
    }
}

static gboolean
viewports_realized (gpointer data)
{
  BroomeQuadView *quad = broome_window_get_quad_view (window);

  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    {
      GtkWidget *area
          = GTK_WIDGET (broome_viewport_get_gl_area (broome_quad_view_get_viewport (quad, i)));
      if (!gtk_widget_get_mapped (area) || gtk_widget_get_allocated_width (area) < 50)
        return FALSE;
    }
  return TRUE;
}

/* A real click at widget coordinates: X events through the server, as a user's would be.
 * GDK sends a click to the window it last saw the pointer enter, so the pointer moves first. */
static void
simulate_click (GtkWidget *widget, double x, double y)
{
  GdkWindow *gdk_window = gtk_widget_get_window (GTK_WIDGET (window));
  GdkDisplay *display = gdk_window_get_display (gdk_window);
  int tx, ty, ox, oy;

  gtk_widget_translate_coordinates (widget, GTK_WIDGET (window), (int)lround (x), (int)lround (y),
                                    &tx, &ty);
  gdk_window_get_origin (gdk_window, &ox, &oy);
  gdk_device_warp (gdk_seat_get_pointer (gdk_display_get_default_seat (display)),
                   gdk_window_get_screen (gdk_window), ox + tx, oy + ty);
  drain (20);
  g_assert_true (gdk_test_simulate_button (gdk_window, tx, ty, 1, 0, GDK_BUTTON_PRESS));
  g_assert_true (gdk_test_simulate_button (gdk_window, tx, ty, 1, 0, GDK_BUTTON_RELEASE));
}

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

static const BPose *
demo_pose (void)
{
  return broome_document_get_pose (broome_window_get_document (window));
}

static const BSkeleton *
demo_skeleton (void)
{
  return broome_document_get_skeleton (broome_window_get_document (window));
}

static void
viewport_size (BroomeViewport *viewport, int *w, int *h)
{
  GtkWidget *area = GTK_WIDGET (broome_viewport_get_gl_area (viewport));
  *w = gtk_widget_get_allocated_width (area);
  *h = gtk_widget_get_allocated_height (area);
}

static gboolean
project_joint (BroomeViewport *viewport, guint bone, double *x, double *y)
{
  int w, h;
  double depth;

  viewport_size (viewport, &w, &h);
  return b_camera_project (broome_viewport_get_camera (viewport), w, h,
                           b_pose_world_position (demo_pose (), bone), x, y, &depth)
         && *x >= 0 && *y >= 0 && *x < w && *y < h;
}

static void
test_starts_on_demo (void)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) demo = b_demo_load (&error);
  const char *title;

  g_assert_no_error (error);
  g_assert_nonnull (window);
  g_assert_true (gtk_widget_get_visible (GTK_WIDGET (window)));
  g_assert_cmpuint (b_skeleton_n_bones (demo_skeleton ()), ==, b_skeleton_n_bones (demo->skeleton));
  g_assert_cmpuint (b_skeleton_n_bones (demo_skeleton ()), >, 5);
  g_assert_true (
      b_document_equal (broome_document_get_model (broome_window_get_document (window)), demo));
  title = gtk_header_bar_get_title (broome_window_get_header_bar (window));
  g_assert_nonnull (title);
  g_assert_null (broome_window_get_message (window));
  g_assert_false (broome_document_get_modified (broome_window_get_document (window)));
}

/* Every projected joint in every view lies on non-background pixels; the selected bone's
 * joint is orange; pixels far from every joint include grid lines; the four frames differ. */
static void
test_viewports_read_back (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (window);
  BroomeDocument *document = broome_window_get_document (window);
  const guint n_bones = b_skeleton_n_bones (demo_skeleton ());
  Frame frames[BROOME_QUAD_VIEW_N_VIEWPORTS] = { { 0 } };
  BroomeViewState *state = broome_quad_view_get_view_state (quad);
  guint selected = n_bones / 2;

  /* Only the pose: ghosts and the trail would be bone-coloured pixels away from the joints. */
  g_object_set (state, "onion-skin", FALSE, "motion-trail", FALSE, NULL);
  broome_document_set_selected_bone (document, (int)selected);
  drain (5);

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
      viewport_size (viewport, &w, &h);
      for (guint b = 0; b < n_bones; b++)
        {
          double depth;
          /* Off-screen points still give a segment to keep away from. */
          b_camera_project (broome_viewport_get_camera (viewport), w, h,
                            b_pose_world_position (demo_pose (), b), &joints[b].x, &joints[b].y,
                            &depth);
          b_camera_project (broome_viewport_get_camera (viewport), w, h,
                            b_scene_bone_tip (demo_skeleton (), demo_pose (), b), &tips[b].x,
                            &tips[b].y, &depth);
        }
      g_assert_cmpint (frames[v].width, ==, w * scale);
      g_assert_cmpint (frames[v].height, ==, h * scale);

      for (guint b = 0; b < n_bones; b++)
        {
          double x, y;
          gboolean hit = FALSE;

          if (!project_joint (viewport, b, &x, &y))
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

      g_assert_true (project_joint (viewport, selected, &sx, &sy));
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
  return broome_document_get_selected_bone (broome_window_get_document (window)) == expected_bone;
}

static int
outliner_selected_bone (void)
{
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (window));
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
  BroomeQuadView *quad = broome_window_get_quad_view (window);
  BroomeDocument *document = broome_window_get_document (window);
  const guint n_bones = b_skeleton_n_bones (demo_skeleton ());

  for (guint v = 0; v < BROOME_QUAD_VIEW_N_VIEWPORTS; v++)
    {
      BroomeViewport *viewport = broome_quad_view_get_viewport (quad, v);
      GtkWidget *area = GTK_WIDGET (broome_viewport_get_gl_area (viewport));
      int target = -1;
      double x = 0, y = 0;

      /* The joint this view's picking itself resolves to (joints may overlap in a view). */
      for (guint b = (v * 5) % n_bones, i = 0; i < n_bones; i++, b = (b + 1) % n_bones)
        if (project_joint (viewport, b, &x, &y) && broome_viewport_pick (viewport, x, y) == (int)b)
          {
            target = (int)b;
            break;
          }
      g_assert_cmpint (target, >=, 0);
      /* The picking rule itself: a pixel far off the figure picks nothing. */
      g_assert_cmpint (broome_viewport_pick (viewport, 2, 2), ==, -1);

      broome_document_set_selected_bone (document, -1);
      expected_bone = target;
      simulate_click (area, x, y);
      g_assert_true (wait_for (selection_is_expected, NULL));
      g_assert_cmpint (outliner_selected_bone (), ==, target);
    }

  /* And back: the outliner selects in the document. */
  {
    GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (window));
    g_autoptr (GtkTreePath) path = gtk_tree_path_new_first ();

    gtk_tree_selection_select_path (gtk_tree_view_get_selection (tree), path);
    g_assert_cmpint (broome_document_get_selected_bone (document), ==, outliner_selected_bone ());
    g_assert_cmpint (outliner_selected_bone (), >=, 0);
  }
}

static void
test_maximize (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (window);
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
  drain (20);
  g_assert_true (broome_quad_view_get_maximized (quad) == side);
  for (guint i = 0; i < 3; i++)
    g_assert_false (gtk_widget_get_visible (GTK_WIDGET (broome_quad_view_get_viewport (quad, i))));
  g_assert_cmpint (gtk_widget_get_allocated_width (GTK_WIDGET (side)), >, w_before * 3 / 2);
  g_assert_cmpint (gtk_widget_get_allocated_height (GTK_WIDGET (side)), >, h_before * 3 / 2);

  gtk_button_clicked (GTK_BUTTON (button));
  drain (20);
  g_assert_null (broome_quad_view_get_maximized (quad));
  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    g_assert_true (gtk_widget_get_visible (GTK_WIDGET (broome_quad_view_get_viewport (quad, i))));
  g_assert_cmpint (abs (gtk_widget_get_allocated_width (GTK_WIDGET (side)) - w_before), <=, 2);

  /* The window action maximises the active view and back. */
  g_action_group_activate_action (G_ACTION_GROUP (window), "toggle-maximize", NULL);
  drain (5);
  g_assert_nonnull (broome_quad_view_get_maximized (quad));
  g_action_group_activate_action (G_ACTION_GROUP (window), "toggle-maximize", NULL);
  drain (5);
  g_assert_null (broome_quad_view_get_maximized (quad));
}

static char *
store_name (guint bone)
{
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (window));
  GtkTreeModel *model = gtk_tree_view_get_model (tree);
  GtkTreeIter iter;
  gboolean valid;
  char *found = NULL;

  /* Depth-first over the store. */
  GQueue queue = G_QUEUE_INIT;
  if (gtk_tree_model_get_iter_first (model, &iter))
    g_queue_push_tail (&queue, gtk_tree_iter_copy (&iter));
  while (!g_queue_is_empty (&queue))
    {
      GtkTreeIter *it = g_queue_pop_head (&queue);
      GtkTreeIter child, next = *it;
      int b;
      char *name;

      gtk_tree_model_get (model, it, BROOME_OUTLINER_COLUMN_BONE, &b, BROOME_OUTLINER_COLUMN_NAME,
                          &name, -1);
      if (b == (int)bone && found == NULL)
        found = name;
      else
        g_free (name);
      if (gtk_tree_model_iter_children (model, &child, it))
        g_queue_push_tail (&queue, gtk_tree_iter_copy (&child));
      valid = gtk_tree_model_iter_next (model, &next);
      if (valid)
        g_queue_push_tail (&queue, gtk_tree_iter_copy (&next));
      gtk_tree_iter_free (it);
    }
  return found;
}

static GtkCellRenderer *
name_renderer (GtkTreeView *tree)
{
  GtkTreeViewColumn *column = gtk_tree_view_get_column (tree, 0);
  GList *cells = gtk_cell_layout_get_cells (GTK_CELL_LAYOUT (column));
  GtkCellRenderer *renderer = cells->data;

  g_list_free (cells);
  return renderer;
}

/* The outliner's editable cell renames through a command; undo and redo through the window's
 * actions; a duplicate name is refused with a message and changes nothing. */
static void
test_rename_undo (void)
{
  BroomeDocument *document = broome_window_get_document (window);
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (window));
  GtkTreeModel *model = gtk_tree_view_get_model (tree);
  g_autoptr (GtkTreePath) path = gtk_tree_path_new_from_indices (0, 0, -1);
  g_autofree char *path_string = gtk_tree_path_to_string (path);
  g_autofree char *old_name = NULL;
  g_autofree char *shown = NULL;
  GtkTreeIter iter;
  int bone, other;

  g_assert_true (gtk_tree_model_get_iter (model, &iter, path));
  gtk_tree_model_get (model, &iter, BROOME_OUTLINER_COLUMN_BONE, &bone, -1);
  old_name = g_strdup (b_skeleton_bone (demo_skeleton (), bone)->name);
  g_assert_false (broome_document_can_undo (document));

  g_signal_emit_by_name (name_renderer (tree), "edited", path_string, "Tail bone");
  g_assert_cmpstr (b_skeleton_bone (demo_skeleton (), bone)->name, ==, "Tail bone");
  shown = store_name (bone);
  g_assert_cmpstr (shown, ==, "Tail bone");
  g_clear_pointer (&shown, g_free);
  g_assert_true (broome_document_get_modified (document));
  g_assert_true (
      g_str_has_prefix (gtk_header_bar_get_title (broome_window_get_header_bar (window)), "•"));

  g_action_group_activate_action (G_ACTION_GROUP (window), "undo", NULL);
  g_assert_cmpstr (b_skeleton_bone (demo_skeleton (), bone)->name, ==, old_name);
  shown = store_name (bone);
  g_assert_cmpstr (shown, ==, old_name);
  g_clear_pointer (&shown, g_free);
  g_assert_false (broome_document_get_modified (document));
  g_assert_false (g_action_group_get_action_enabled (G_ACTION_GROUP (window), "undo"));
  g_assert_true (g_action_group_get_action_enabled (G_ACTION_GROUP (window), "redo"));

  g_action_group_activate_action (G_ACTION_GROUP (window), "redo", NULL);
  g_assert_cmpstr (b_skeleton_bone (demo_skeleton (), bone)->name, ==, "Tail bone");
  shown = store_name (bone);
  g_assert_cmpstr (shown, ==, "Tail bone");
  g_clear_pointer (&shown, g_free);

  /* A duplicate: refused with a message naming it, document untouched. */
  other = bone == 0 ? 1 : 0;
  g_assert_null (broome_window_get_message (window));
  {
    g_autofree char *dup = g_strdup (b_skeleton_bone (demo_skeleton (), other)->name);
    g_signal_emit_by_name (name_renderer (tree), "edited", path_string, dup);
    g_assert_cmpstr (b_skeleton_bone (demo_skeleton (), bone)->name, ==, "Tail bone");
    g_assert_nonnull (broome_window_get_message (window));
    g_assert_nonnull (strstr (broome_window_get_message (window), dup));
  }
  broome_window_hide_message (window);

  /* A cycle: a bone cannot go under its own child. */
  {
    const BSkeleton *s = demo_skeleton ();
    guint children[64];
    guint n = b_skeleton_children (s, bone, children, G_N_ELEMENTS (children));
    int parent = b_skeleton_bone (s, bone)->parent;

    if (n > 0)
      {
        g_assert_false (
            broome_outliner_reparent (broome_window_get_outliner (window), bone, (int)children[0]));
        g_assert_cmpint (b_skeleton_bone (s, bone)->parent, ==, parent);
        g_assert_nonnull (broome_window_get_message (window));
        broome_window_hide_message (window);
      }
  }

  g_action_group_activate_action (G_ACTION_GROUP (window), "undo", NULL);
  g_assert_cmpstr (b_skeleton_bone (demo_skeleton (), bone)->name, ==, old_name);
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
  guint signal_id = g_signal_lookup ("render", GTK_TYPE_GL_AREA);
  gulong hook = g_signal_add_emission_hook (signal_id, 0, count_render, NULL, NULL);
  BroomeDocument *document = broome_window_get_document (window);

  /* Measured without a selection and once the window has settled: selecting a bone (the
   * previous test) relays out the side bar for a while, which resizes and so redraws the
   * views; with a bone selected a new time may do the same (the Pose panel's text changes). */
  broome_document_set_selected_bone (document, -1);
  for (int i = 0; i < 30; i++)
    {
      drain (20);
      g_usleep (50000);
    }
  renders = 0;
  drain (100);
  g_assert_cmpuint (renders, ==, 0);

  broome_document_set_current_time (document, 0.25);
  g_assert_true (wait_for (four_renders, NULL));
  drain (20);
  g_assert_cmpuint (renders, ==, BROOME_QUAD_VIEW_N_VIEWPORTS);
  g_signal_remove_emission_hook (signal_id, hook);
}

static gboolean
time_is_near_half (gpointer data)
{
  double t = broome_document_get_current_time (broome_window_get_document (window));
  return fabs (t - 0.5 * broome_document_get_clip (broome_window_get_document (window))->duration)
         < 0.02;
}

/* A click on the timeline's ruler moves the playhead there, and the pose with it. */
static void
test_timeline_scrub (void)
{
  BroomeTimeline *timeline = broome_window_get_timeline (window);
  BroomeDocument *document = broome_window_get_document (window);
  const BClip *clip = broome_document_get_clip (document);
  double x = broome_timeline_time_to_x (timeline, clip->duration / 2);

  broome_document_set_current_time (document, 0);
  g_assert_cmpfloat (fabs (broome_timeline_x_to_time (timeline, x) - clip->duration / 2), <, 1e-9);
  simulate_click (GTK_WIDGET (timeline), x, 8);
  g_assert_true (wait_for (time_is_near_half, NULL));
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
  BroomeQuadView *quad = broome_window_get_quad_view (window);
  GList *labels = NULL;
  GtkLabel *status = NULL;

  broome_document_set_current_time (broome_window_get_document (window), 0.35);
  g_action_group_activate_action (G_ACTION_GROUP (window), "euler-display", NULL);
  gtk_container_forall (GTK_CONTAINER (quad), find_labels, &labels);
  for (GList *l = labels; l; l = l->next)
    if (g_str_has_prefix (gtk_label_get_text (l->data), "Display through"))
      status = l->data;
  g_list_free (labels);
  g_assert_nonnull (status);
  g_assert_true (wait_for (euler_status_agrees, status));
  g_test_message ("%s", gtk_label_get_text (status));
  g_action_group_activate_action (G_ACTION_GROUP (window), "euler-display", NULL);
  g_assert_true (wait_for (euler_status_quaternions, status));
}

/* Runs xdotool with the arguments (printf-style); FALSE when it is missing or fails. */
G_GNUC_PRINTF (1, 2)
static gboolean
xdotool (const char *format, ...)
{
  g_autofree char *args = NULL;
  g_autofree char *command = NULL;
  g_autofree char *program = g_find_program_in_path ("xdotool");
  int status = -1;
  va_list ap;

  if (program == NULL)
    return FALSE;
  va_start (ap, format);
  args = g_strdup_vprintf (format, ap);
  va_end (ap);
  command = g_strdup_printf ("%s %s", program, args);
  return g_spawn_command_line_sync (command, NULL, NULL, &status, NULL)
         && g_spawn_check_wait_status (status, NULL);
}

/* Where the pointer goes for a row of the outliner: on its name, in the window's coordinates. */
static void
row_point_in_window (GtkTreeView *tree, GtkTreePath *path, int *x, int *y)
{
  GdkRectangle area;
  int wx, wy;

  gtk_tree_view_get_cell_area (tree, path, NULL, &area);
  gtk_tree_view_convert_bin_window_to_widget_coords (tree, area.x + 40, area.y + area.height / 2,
                                                     &wx, &wy);
  g_assert_true (
      gtk_widget_translate_coordinates (GTK_WIDGET (tree), GTK_WIDGET (window), wx, wy, x, y));
}

static gboolean
drop_is_onto (gpointer data)
{
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (window));
  g_autoptr (GtkTreePath) path = NULL;
  GtkTreeViewDropPosition pos;

  gtk_tree_view_get_drag_dest_row (tree, &path, &pos);
  return path != NULL && gtk_tree_path_compare (path, data) == 0
         && (pos == GTK_TREE_VIEW_DROP_INTO_OR_BEFORE || pos == GTK_TREE_VIEW_DROP_INTO_OR_AFTER);
}

static gboolean
bone_has_parent (gpointer data)
{
  const int *want = data;
  return b_skeleton_bone (demo_skeleton (), (guint)want[0])->parent == want[1];
}

/* Drag a row onto another with the real pointer (press, move past the drag threshold in
 * steps, release): the bone becomes that row's child through an undoable command. */
static void
test_outliner_drag_reparent (void)
{
  BroomeDocument *document = broome_window_get_document (window);
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (window));
  GdkWindow *gdk_window = gtk_widget_get_window (GTK_WIDGET (window));
  const BSkeleton *s = demo_skeleton ();
  /* Rows near the top, clear of the edges where a drag scrolls the list. */
  int head = b_skeleton_find (s, "head"), target = b_skeleton_find (s, "upper_arm_L");
  int old_parent, want[2];
  int fx, fy, tx, ty, ox, oy;
  gboolean onto;
  g_autoptr (GtkTreePath) head_path = NULL;
  g_autoptr (GtkTreePath) target_path = NULL;

  g_assert_cmpint (head, >=, 0);
  g_assert_cmpint (target, >=, 0);
  old_parent = b_skeleton_bone (s, head)->parent;
  g_assert_cmpint (old_parent, !=, target);
  broome_document_set_selected_bone (document, target);
  drain (5);
  gtk_tree_view_get_cursor (tree, &target_path, NULL);
  broome_document_set_selected_bone (document, head);
  drain (5);
  gtk_tree_view_get_cursor (tree, &head_path, NULL);
  g_assert_nonnull (head_path);
  g_assert_nonnull (target_path);
  /* The list at its top, and the rows where they will be when the pointer gets there: a
   * selection change queues a scroll of its own that lands after this one when the list was
   * rebuilt (the rename test before), so wait until the positions no longer move. */
  for (int i = 0;; i++)
    {
      int px, py, qx, qy;

      g_assert_cmpint (i, <, 200);
      gtk_tree_view_scroll_to_point (tree, 0, 0);
      drain (5);
      row_point_in_window (tree, head_path, &fx, &fy);
      row_point_in_window (tree, target_path, &tx, &ty);
      drain (5);
      row_point_in_window (tree, head_path, &px, &py);
      row_point_in_window (tree, target_path, &qx, &qy);
      if (gtk_adjustment_get_value (gtk_scrollable_get_vadjustment (GTK_SCROLLABLE (tree))) == 0
          && px == fx && py == fy && qx == tx && qy == ty)
        break;
    }
  gdk_window_get_origin (gdk_window, &ox, &oy);

  /* GTK grabs the pointer for the drag, and the release must reach that grab: GDK's test
   * clicks are sent to the toplevel, so this one uses XTest through xdotool. */
  /* No tooltip popping up under the pointer while it rests on the row. */
  gtk_widget_set_has_tooltip (GTK_WIDGET (tree), FALSE);
  if (!xdotool ("mousemove %d %d", ox + fx, oy + fy))
    {
      g_test_skip ("xdotool is not installed");
      return;
    }
  drain (50);
  /* A run that died mid-drag leaves the server's button down, and a second press is lost. */
  g_assert_true (xdotool ("mouseup 1"));
  drain (10);
  g_assert_true (xdotool ("mousedown 1"));
  drain (10);
  for (int i = 1; i <= 20; i++)
    {
      g_assert_true (
          xdotool ("mousemove %d %d", ox + fx + (tx - fx) * i / 20, oy + fy + (ty - fy) * i / 20));
      drain (4);
      /* Hovering is not dropping. */
      g_assert_cmpint (b_skeleton_bone (s, head)->parent, ==, old_parent);
    }
  /* Release only once the tree shows the drop onto the target row. */
  onto = wait_for (drop_is_onto, target_path);
  /* Never leave the server's button down for the tests that run after this one. */
  g_assert_true (xdotool ("mouseup 1"));
  g_assert_true (onto);

  want[0] = head;
  want[1] = target;
  g_assert_true (wait_for (bone_has_parent, want));
  g_assert_true (broome_document_can_undo (document));
  g_action_group_activate_action (G_ACTION_GROUP (window), "undo", NULL);
  g_assert_cmpint (b_skeleton_bone (s, head)->parent, ==, old_parent);
  gtk_widget_set_has_tooltip (GTK_WIDGET (tree), TRUE);
}

static void
test_screenshot (void)
{
  GdkWindow *gdk_window = gtk_widget_get_window (GTK_WIDGET (window));
  g_autoptr (GdkPixbuf) pixbuf = NULL;
  g_autoptr (GError) error = NULL;
  g_autofree char *path = NULL;

  /* Something to see: a selected bone, the comparison legend and a mid-clip pose. */
  broome_document_set_selected_bone (broome_window_get_document (window),
                                     MAX (0, b_skeleton_find (demo_skeleton (), "upper_arm_L")));
  broome_document_set_current_time (broome_window_get_document (window), 0.45);
  g_action_group_activate_action (G_ACTION_GROUP (window), "compare", NULL);
  g_action_group_activate_action (G_ACTION_GROUP (window), "gimbal-rings", NULL);
  /* The pointer off the window, so no tooltip (another X window) covers the capture. */
  gdk_device_warp (
      gdk_seat_get_pointer (gdk_display_get_default_seat (gdk_window_get_display (gdk_window))),
      gdk_window_get_screen (gdk_window), 1919, 1199);
  /* Long enough for the overlays' relayout and a frame of every view to reach the server. */
  drain (150);
  gdk_display_sync (gdk_window_get_display (gdk_window));

  pixbuf = gdk_pixbuf_get_from_window (gdk_window, 0, 0, gdk_window_get_width (gdk_window),
                                       gdk_window_get_height (gdk_window));
  g_assert_nonnull (pixbuf);
  path = g_build_filename (g_getenv ("G_TEST_BUILDDIR") ? g_getenv ("G_TEST_BUILDDIR") : ".",
                           "broome-window.png", NULL);
  g_assert_true (gdk_pixbuf_save (pixbuf, path, "png", &error, NULL));
  g_assert_no_error (error);
  g_test_message ("screenshot: %s", path);
  g_action_group_activate_action (G_ACTION_GROUP (window), "compare", NULL);
  g_action_group_activate_action (G_ACTION_GROUP (window), "gimbal-rings", NULL);
}

/* GL 3.3 core must be there, else the viewports show an error and the test is meaningless. */
static gboolean
outliner_has_rows (gpointer data)
{
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (window));
  return gtk_tree_model_iter_n_children (gtk_tree_view_get_model (tree), NULL) > 0
         && gtk_widget_get_allocated_width (GTK_WIDGET (tree)) > 1;
}

/* A capture whose joints form one long chain (every joint the child of the one before) must
 * not widen the side bar by its indentation: the outliner scrolls sideways, the views keep the
 * window's width. */
static void
test_deep_hierarchy_keeps_views_wide (void)
{
  GtkWidget *outliner = GTK_WIDGET (broome_window_get_outliner (window));
  GtkWidget *quad = GTK_WIDGET (broome_window_get_quad_view (window));
  BroomeDocument *document = broome_window_get_document (window);
  BDocument *doc = b_document_new ();
  BDocument *demo = b_document_copy (broome_document_get_model (document));
  int parent = -1, before = gtk_widget_get_allocated_width (outliner);

  for (int i = 0; i < 120; i++)
    {
      g_autofree char *name = g_strdup_printf ("joint%d", i);
      parent = (int)b_document_add_bone (doc, name, parent, b_vec3 (0, 0.1, 0),
                                         b_quat_identity (), B_EULER_XYZ);
    }
  broome_document_replace (document, doc, NULL);
  /* Every row shown, down to the deepest. */
  broome_document_set_selected_bone (document, parent);
  g_assert_true (wait_for (outliner_has_rows, NULL));
  drain (50);
  g_assert_cmpint (gtk_widget_get_allocated_width (outliner), <=, before);
  g_assert_cmpint (gtk_widget_get_allocated_width (quad), >=,
                   gtk_widget_get_allocated_width (GTK_WIDGET (window)) - 400);
  /* The demo back for the tests after this one. */
  broome_document_replace (document, demo, NULL);
  drain (10);
}

static gboolean
gl_works (void)
{
  BroomeQuadView *quad = broome_window_get_quad_view (window);
  GtkGLArea *area = broome_viewport_get_gl_area (broome_quad_view_get_viewport (quad, 0));
  GError *error;

  gtk_gl_area_make_current (area);
  error = gtk_gl_area_get_error (area);
  if (error != NULL)
    g_printerr ("no usable OpenGL: %s\n", error->message);
  return error == NULL;
}

int
main (int argc, char **argv)
{
  int status;

  g_test_init (&argc, &argv, NULL);
  /* GDK's X11 test clicks are core X events sent to the window, which GTK only reads when it
   * selects core events instead of XInput 2. */
  g_setenv ("GDK_CORE_DEVICE_EVENTS", "1", TRUE);
  /* A display left with a stale accessibility bus address would make GTK warn (fatal here). */
  g_setenv ("NO_AT_BRIDGE", "1", TRUE);
  if (!gtk_init_check (&argc, &argv))
    return skip ("no X display");

  app = broome_application_new ();
  /* No session bus needed, and never talk to a Broome the developer has open. */
  g_application_set_flags (G_APPLICATION (app),
                           G_APPLICATION_HANDLES_OPEN | G_APPLICATION_NON_UNIQUE);
  g_assert_true (g_application_register (G_APPLICATION (app), NULL, NULL));
  g_application_activate (G_APPLICATION (app));
  window = BROOME_WINDOW (gtk_application_get_active_window (GTK_APPLICATION (app)));
  g_assert_nonnull (window);
  gtk_window_move (GTK_WINDOW (window), 0, 0);

  if (!wait_for (viewports_realized, NULL))
    g_error ("the viewports never mapped");
  drain (10);
  if (!gl_works ())
    return skip ("no OpenGL 3.3 core context");

  g_test_add_func ("/ui/window/starts-on-demo", test_starts_on_demo);
  g_test_add_func ("/ui/viewport/read-back", test_viewports_read_back);
  g_test_add_func ("/ui/viewport/pick-by-click", test_pick_by_click);
  g_test_add_func ("/ui/viewport/redraw-only-on-change", test_redraw_only_on_change);
  g_test_add_func ("/ui/viewport/euler-display-status", test_euler_display_status);
  g_test_add_func ("/ui/quad-view/maximize", test_maximize);
  g_test_add_func ("/ui/timeline/scrub", test_timeline_scrub);
  g_test_add_func ("/ui/outliner/rename-undo", test_rename_undo);
  g_test_add_func ("/ui/outliner/drag-reparent", test_outliner_drag_reparent);
  g_test_add_func ("/ui/screenshot/window", test_screenshot);
  g_test_add_func ("/ui/outliner/deep-hierarchy", test_deep_hierarchy_keeps_views_wide);
  status = g_test_run ();

  gtk_widget_destroy (GTK_WIDGET (window));
  drain (2);
  g_clear_object (&app);
  return status;
}
