/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The editor window under a real X display (Xvfb, Mesa): it starts on the demo, a click on the
 * timeline's ruler scrubs, the outliner renames with undo/redo and reparents by a real drag and
 * keeps the views wide for a deep hierarchy, and a screenshot for people to look at. Skipped
 * without a display or an OpenGL 3.3 context (the screenshot would show no views). */

#include "config.h"

#include <math.h>
#include <string.h>

#include "test-window-common.h"

static void
test_starts_on_demo (void)
{
  g_autoptr (BDocument) demo = test_demo ();
  const char *title;

  g_assert_nonnull (test_window);
  g_assert_true (gtk_widget_get_visible (GTK_WIDGET (test_window)));
  g_assert_cmpuint (b_skeleton_n_bones (test_demo_skeleton ()), ==,
                    b_skeleton_n_bones (demo->skeleton));
  g_assert_cmpuint (b_skeleton_n_bones (test_demo_skeleton ()), >, 5);
  g_assert_true (b_document_equal (
      broome_document_get_model (broome_window_get_document (test_window)), demo));
  title = gtk_header_bar_get_title (broome_window_get_header_bar (test_window));
  g_assert_nonnull (title);
  g_assert_null (broome_window_get_message (test_window));
  g_assert_false (broome_document_get_modified (broome_window_get_document (test_window)));
}

static gboolean
time_is_near_half (gpointer data)
{
  double t = broome_document_get_current_time (broome_window_get_document (test_window));
  return fabs (
             t
             - 0.5 * broome_document_get_clip (broome_window_get_document (test_window))->duration)
         < 0.02;
}

/* A click on the timeline's ruler moves the playhead there, and the pose with it. */
static void
test_timeline_scrub (void)
{
  BroomeTimeline *timeline = broome_window_get_timeline (test_window);
  BroomeDocument *document = broome_window_get_document (test_window);
  const BClip *clip = broome_document_get_clip (document);
  double x = broome_timeline_time_to_x (timeline, clip->duration / 2);

  broome_document_set_current_time (document, 0);
  g_assert_cmpfloat (fabs (broome_timeline_x_to_time (timeline, x) - clip->duration / 2), <, 1e-9);
  test_click (GTK_WIDGET (timeline), x, 8);
  g_assert_true (test_wait_for (time_is_near_half, NULL));
}

static char *
store_name (guint bone)
{
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (test_window));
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
  BroomeDocument *document = broome_window_get_document (test_window);
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (test_window));
  GtkTreeModel *model = gtk_tree_view_get_model (tree);
  g_autoptr (GtkTreePath) path = gtk_tree_path_new_from_indices (0, 0, -1);
  g_autofree char *path_string = gtk_tree_path_to_string (path);
  g_autofree char *old_name = NULL;
  g_autofree char *shown = NULL;
  GtkTreeIter iter;
  int bone, other;

  g_assert_true (gtk_tree_model_get_iter (model, &iter, path));
  gtk_tree_model_get (model, &iter, BROOME_OUTLINER_COLUMN_BONE, &bone, -1);
  old_name = g_strdup (b_skeleton_bone (test_demo_skeleton (), bone)->name);
  g_assert_false (broome_document_can_undo (document));

  g_signal_emit_by_name (name_renderer (tree), "edited", path_string, "Tail bone");
  g_assert_cmpstr (b_skeleton_bone (test_demo_skeleton (), bone)->name, ==, "Tail bone");
  shown = store_name (bone);
  g_assert_cmpstr (shown, ==, "Tail bone");
  g_clear_pointer (&shown, g_free);
  g_assert_true (broome_document_get_modified (document));
  g_assert_true (g_str_has_prefix (
      gtk_header_bar_get_title (broome_window_get_header_bar (test_window)), "•"));

  g_action_group_activate_action (G_ACTION_GROUP (test_window), "undo", NULL);
  g_assert_cmpstr (b_skeleton_bone (test_demo_skeleton (), bone)->name, ==, old_name);
  shown = store_name (bone);
  g_assert_cmpstr (shown, ==, old_name);
  g_clear_pointer (&shown, g_free);
  g_assert_false (broome_document_get_modified (document));
  g_assert_false (g_action_group_get_action_enabled (G_ACTION_GROUP (test_window), "undo"));
  g_assert_true (g_action_group_get_action_enabled (G_ACTION_GROUP (test_window), "redo"));

  g_action_group_activate_action (G_ACTION_GROUP (test_window), "redo", NULL);
  g_assert_cmpstr (b_skeleton_bone (test_demo_skeleton (), bone)->name, ==, "Tail bone");
  shown = store_name (bone);
  g_assert_cmpstr (shown, ==, "Tail bone");
  g_clear_pointer (&shown, g_free);

  /* A duplicate: refused with a message naming it, document untouched. */
  other = bone == 0 ? 1 : 0;
  g_assert_null (broome_window_get_message (test_window));
  {
    g_autofree char *dup = g_strdup (b_skeleton_bone (test_demo_skeleton (), other)->name);
    g_signal_emit_by_name (name_renderer (tree), "edited", path_string, dup);
    g_assert_cmpstr (b_skeleton_bone (test_demo_skeleton (), bone)->name, ==, "Tail bone");
    g_assert_nonnull (broome_window_get_message (test_window));
    g_assert_nonnull (strstr (broome_window_get_message (test_window), dup));
  }
  broome_window_hide_message (test_window);

  /* A cycle: a bone cannot go under its own child. */
  {
    const BSkeleton *s = test_demo_skeleton ();
    guint children[64];
    guint n = b_skeleton_children (s, bone, children, G_N_ELEMENTS (children));
    int parent = b_skeleton_bone (s, bone)->parent;

    if (n > 0)
      {
        g_assert_false (broome_outliner_reparent (broome_window_get_outliner (test_window), bone,
                                                  (int)children[0]));
        g_assert_cmpint (b_skeleton_bone (s, bone)->parent, ==, parent);
        g_assert_nonnull (broome_window_get_message (test_window));
        broome_window_hide_message (test_window);
      }
  }

  g_action_group_activate_action (G_ACTION_GROUP (test_window), "undo", NULL);
  g_assert_cmpstr (b_skeleton_bone (test_demo_skeleton (), bone)->name, ==, old_name);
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
      gtk_widget_translate_coordinates (GTK_WIDGET (tree), GTK_WIDGET (test_window), wx, wy, x, y));
}

static gboolean
drop_is_onto (gpointer data)
{
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (test_window));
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
  return b_skeleton_bone (test_demo_skeleton (), (guint)want[0])->parent == want[1];
}

/* Drag a row onto another with the real pointer (press, move past the drag threshold in
 * steps, release): the bone becomes that row's child through an undoable command. */
static void
test_outliner_drag_reparent (void)
{
  BroomeDocument *document = broome_window_get_document (test_window);
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (test_window));
  GdkWindow *gdk_window = gtk_widget_get_window (GTK_WIDGET (test_window));
  const BSkeleton *s = test_demo_skeleton ();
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
  test_drain (5);
  gtk_tree_view_get_cursor (tree, &target_path, NULL);
  broome_document_set_selected_bone (document, head);
  test_drain (5);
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
      test_drain (5);
      row_point_in_window (tree, head_path, &fx, &fy);
      row_point_in_window (tree, target_path, &tx, &ty);
      test_drain (5);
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
  test_drain (50);
  /* A run that died mid-drag leaves the server's button down, and a second press is lost. */
  g_assert_true (xdotool ("mouseup 1"));
  test_drain (10);
  g_assert_true (xdotool ("mousedown 1"));
  test_drain (10);
  for (int i = 1; i <= 20; i++)
    {
      g_assert_true (
          xdotool ("mousemove %d %d", ox + fx + (tx - fx) * i / 20, oy + fy + (ty - fy) * i / 20));
      test_drain (4);
      /* Hovering is not dropping. */
      g_assert_cmpint (b_skeleton_bone (s, head)->parent, ==, old_parent);
    }
  /* Release only once the tree shows the drop onto the target row. */
  onto = test_wait_for (drop_is_onto, target_path);
  /* Never leave the server's button down for the tests that run after this one. */
  g_assert_true (xdotool ("mouseup 1"));
  g_assert_true (onto);

  want[0] = head;
  want[1] = target;
  g_assert_true (test_wait_for (bone_has_parent, want));
  g_assert_true (broome_document_can_undo (document));
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "undo", NULL);
  g_assert_cmpint (b_skeleton_bone (s, head)->parent, ==, old_parent);
  gtk_widget_set_has_tooltip (GTK_WIDGET (tree), TRUE);
}

static void
test_screenshot (void)
{
  GdkWindow *gdk_window = gtk_widget_get_window (GTK_WIDGET (test_window));
  g_autoptr (GdkPixbuf) pixbuf = NULL;
  g_autoptr (GError) error = NULL;
  g_autofree char *path = NULL;

  /* Something to see: a selected bone, the comparison legend and a mid-clip pose. */
  broome_document_set_selected_bone (
      broome_window_get_document (test_window),
      MAX (0, b_skeleton_find (test_demo_skeleton (), "upper_arm_L")));
  broome_document_set_current_time (broome_window_get_document (test_window), 0.45);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "compare", NULL);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "gimbal-rings", NULL);
  /* The pointer off the window, so no tooltip (another X window) covers the capture. */
  gdk_device_warp (
      gdk_seat_get_pointer (gdk_display_get_default_seat (gdk_window_get_display (gdk_window))),
      gdk_window_get_screen (gdk_window), 1919, 1199);
  /* Long enough for the overlays' relayout and a frame of every view to reach the server. */
  test_drain (150);
  gdk_display_sync (gdk_window_get_display (gdk_window));

  pixbuf = gdk_pixbuf_get_from_window (gdk_window, 0, 0, gdk_window_get_width (gdk_window),
                                       gdk_window_get_height (gdk_window));
  g_assert_nonnull (pixbuf);
  path = g_build_filename (g_getenv ("G_TEST_BUILDDIR") ? g_getenv ("G_TEST_BUILDDIR") : ".",
                           "broome-window.png", NULL);
  g_assert_true (gdk_pixbuf_save (pixbuf, path, "png", &error, NULL));
  g_assert_no_error (error);
  g_test_message ("screenshot: %s", path);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "compare", NULL);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "gimbal-rings", NULL);
}

static gboolean
outliner_has_rows (gpointer data)
{
  GtkTreeView *tree = broome_outliner_get_tree_view (broome_window_get_outliner (test_window));
  return gtk_tree_model_iter_n_children (gtk_tree_view_get_model (tree), NULL) > 0
         && gtk_widget_get_allocated_width (GTK_WIDGET (tree)) > 1;
}

/* A capture whose joints form one long chain (every joint the child of the one before) must
 * not widen the side bar by its indentation: the outliner scrolls sideways, the views keep the
 * window's width. */
static void
test_deep_hierarchy_keeps_views_wide (void)
{
  GtkWidget *outliner = GTK_WIDGET (broome_window_get_outliner (test_window));
  GtkWidget *quad = GTK_WIDGET (broome_window_get_quad_view (test_window));
  BroomeDocument *document = broome_window_get_document (test_window);
  BDocument *doc = b_document_new ();
  BDocument *demo = b_document_copy (broome_document_get_model (document));
  int parent = -1, before = gtk_widget_get_allocated_width (outliner);

  for (int i = 0; i < 120; i++)
    {
      g_autofree char *name = g_strdup_printf ("joint%d", i);
      parent = (int)b_document_add_bone (doc, name, parent, b_vec3 (0, 0.1, 0), b_quat_identity (),
                                         B_EULER_XYZ);
    }
  broome_document_replace (document, doc, NULL);
  /* Every row shown, down to the deepest. */
  broome_document_set_selected_bone (document, parent);
  g_assert_true (test_wait_for (outliner_has_rows, NULL));
  test_drain (50);
  g_assert_cmpint (gtk_widget_get_allocated_width (outliner), <=, before);
  g_assert_cmpint (gtk_widget_get_allocated_width (quad), >=,
                   gtk_widget_get_allocated_width (GTK_WIDGET (test_window)) - 400);
  /* The demo back for the tests after this one. */
  broome_document_replace (document, demo, NULL);
  test_drain (10);
}

int
main (int argc, char **argv)
{
  int status;

  if (!test_window_init (&argc, &argv))
    return 0;
  g_test_add_func ("/ui/window/starts-on-demo", test_starts_on_demo);
  g_test_add_func ("/ui/timeline/scrub", test_timeline_scrub);
  g_test_add_func ("/ui/outliner/rename-undo", test_rename_undo);
  g_test_add_func ("/ui/outliner/drag-reparent", test_outliner_drag_reparent);
  g_test_add_func ("/ui/screenshot/window", test_screenshot);
  g_test_add_func ("/ui/outliner/deep-hierarchy", test_deep_hierarchy_keeps_views_wide);
  status = g_test_run ();
  test_window_finish ();
  return status;
}
