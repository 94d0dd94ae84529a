/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The window's ways in for files besides the choosers: the Open button with its menu of recent
 * files (GtkRecentManager), and files dropped on the window. */

#include "config.h"

#include <glib/gi18n.h>

#include "broome-window-files.h"
#include "io.h"

#define N_RECENT 10

/* Recent files */

static int
compare_recent (gconstpointer a, gconstpointer b)
{
  GtkRecentInfo *ia = *(GtkRecentInfo **)a;
  GtkRecentInfo *ib = *(GtkRecentInfo **)b;
  time_t ta = gtk_recent_info_get_modified (ia);
  time_t tb = gtk_recent_info_get_modified (ib);
  return (tb > ta) - (tb < ta);
}

static void
update_recent (GMenu *menu)
{
  GList *items = gtk_recent_manager_get_items (gtk_recent_manager_get_default ());
  g_autoptr (GPtrArray) ours
      = g_ptr_array_new_with_free_func ((GDestroyNotify)gtk_recent_info_unref);
  guint shown = 0;

  for (GList *l = items; l != NULL; l = l->next)
    {
      GtkRecentInfo *info = l->data;
      g_autofree char *path = g_filename_from_uri (gtk_recent_info_get_uri (info), NULL, NULL);

      if (path != NULL && b_format_from_path (path) != B_FORMAT_UNKNOWN
          && gtk_recent_info_exists (info))
        g_ptr_array_add (ours, gtk_recent_info_ref (info));
    }
  g_list_free_full (items, (GDestroyNotify)gtk_recent_info_unref);
  g_ptr_array_sort (ours, compare_recent);

  g_menu_remove_all (menu);
  for (guint i = 0; i < ours->len && shown < N_RECENT; i++, shown++)
    {
      GtkRecentInfo *info = g_ptr_array_index (ours, i);
      g_autoptr (GMenuItem) item = g_menu_item_new (gtk_recent_info_get_display_name (info), NULL);
      g_menu_item_set_action_and_target (item, "win.open-recent", "s",
                                         gtk_recent_info_get_uri (info));
      g_menu_append_item (menu, item);
    }
  if (shown == 0)
    {
      g_autoptr (GMenuItem) item = g_menu_item_new (_ ("No recent files"), "win.no-recent");
      g_menu_append_item (menu, item);
    }
}

void
broome_window_files_add_open_button (BroomeWindow *window)
{
  GtkHeaderBar *bar = broome_window_get_header_bar (window);
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 0);
  GtkWidget *open = gtk_button_new_with_mnemonic (_ ("_Open"));
  GtkWidget *recent = gtk_menu_button_new ();
  g_autoptr (GMenu) menu = g_menu_new ();
  g_autoptr (GSimpleAction) none = g_simple_action_new ("no-recent", NULL);

  gtk_style_context_add_class (gtk_widget_get_style_context (box), "linked");
  gtk_actionable_set_action_name (GTK_ACTIONABLE (open), "win.open");
  gtk_widget_set_tooltip_text (open, _ ("Open a Broome document (Ctrl+O)"));
  /* The menu follows the recent-files list for as long as it lives. */
  update_recent (menu);
  g_signal_connect_object (gtk_recent_manager_get_default (), "changed", G_CALLBACK (update_recent),
                           menu, G_CONNECT_SWAPPED);
  gtk_menu_button_set_menu_model (GTK_MENU_BUTTON (recent), G_MENU_MODEL (menu));
  gtk_widget_set_tooltip_text (recent, _ ("Recent files"));
  atk_object_set_name (gtk_widget_get_accessible (recent), _ ("Recent files"));
  gtk_container_add (GTK_CONTAINER (box), open);
  gtk_container_add (GTK_CONTAINER (box), recent);
  gtk_widget_show_all (box);
  gtk_header_bar_pack_start (bar, box);
  gtk_container_child_set (GTK_CONTAINER (bar), box, "position", 0, NULL);

  /* The placeholder entry is shown greyed out. */
  g_simple_action_set_enabled (none, FALSE);
  g_action_map_add_action (G_ACTION_MAP (window), G_ACTION (none));
}

/* Drag and drop */

static void
on_drag_data_received (GtkWidget *widget, GdkDragContext *context, int x, int y,
                       GtkSelectionData *data, guint info, guint time, gpointer user_data)
{
  g_auto (GStrv) uris = gtk_selection_data_get_uris (data);
  gboolean ok = uris != NULL && uris[0] != NULL;

  /* One document a window: the first file dropped is opened. */
  if (ok)
    {
      g_autoptr (GFile) file = g_file_new_for_uri (uris[0]);
      broome_window_files_open (BROOME_WINDOW (widget), file);
    }
  gtk_drag_finish (context, ok, FALSE, time);
}

void
broome_window_files_accept_drops (BroomeWindow *window)
{
  gtk_drag_dest_set (GTK_WIDGET (window), GTK_DEST_DEFAULT_ALL, NULL, 0, GDK_ACTION_COPY);
  gtk_drag_dest_add_uri_targets (GTK_WIDGET (window));
  g_signal_connect (window, "drag-data-received", G_CALLBACK (on_drag_data_received), NULL);
}
