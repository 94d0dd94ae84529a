/* SPDX-License-Identifier: GPL-3.0-or-later */
/* With LANGUAGE=fr (set by meson for this test) Broome speaks French: the command line's
 * --help, the launcher and the metainfo as built, and under X the window's Open button, its
 * main menu, the keyboard shortcuts window, the unsaved-changes question, the export dialog
 * and the Preferences window. The translations come from the build's po/ (BROOME_LOCALEDIR). */

#include "config.h"

#include <glib/gi18n.h>
#include <gtk/gtk.h>
#include <locale.h>
#include <string.h>

#include "broome-application.h"
#include "broome-export-dialog.h"
#include "broome-preferences.h"
#include "broome-window-files.h"
#include "test-ui-common.h"

static BroomeApplication *app;
static gboolean have_display;

static char *
read_built (const char *env)
{
  const char *path = g_getenv (env);
  g_autoptr (GError) error = NULL;
  char *text = NULL;

  g_assert_nonnull (path);
  g_file_get_contents (path, &text, NULL, &error);
  g_assert_no_error (error);
  return text;
}

static void
test_cli_help (void)
{
  const char *argv[] = { g_getenv ("BROOME_BINARY"), "--help", NULL };
  g_autofree char *out = NULL;
  g_autoptr (GError) error = NULL;
  int status = 0;

  g_assert_nonnull (argv[0]);
  g_spawn_sync (NULL, (char **)argv, NULL, G_SPAWN_DEFAULT, NULL, NULL, &out, NULL, &status,
                &error);
  g_assert_no_error (error);
  g_assert_true (g_spawn_check_wait_status (status, NULL));
  /* Broome's own option texts, and GLib's around them once Broome is translated. */
  g_assert_nonnull (strstr (out, "[FICHIER…]"));
  g_assert_nonnull (strstr (out, "--export-filename=SORTIE"));
  g_assert_nonnull (strstr (out, "Afficher la version et quitter"));
  g_assert_nonnull (strstr (out, "Exemples"));
  g_assert_null (strstr (out, "Print the version and exit"));
}

static void
test_desktop_and_metainfo (void)
{
  g_autofree char *desktop = read_built ("BROOME_DESKTOP_FILE");
  g_autofree char *metainfo = read_built ("BROOME_METAINFO_FILE");

  g_assert_nonnull (strstr (desktop, "GenericName[fr]=Éditeur d’animation par images clés"));
  g_assert_nonnull (strstr (desktop, "Comment[fr]="));
  g_assert_nonnull (strstr (desktop, "Keywords[fr]="));
  g_assert_nonnull (strstr (metainfo, "<summary xml:lang=\"fr\">"));
  g_assert_nonnull (strstr (metainfo, "xml:lang=\"fr\">Un cycle de marche"));
}

static BroomeWindow *
new_window (void)
{
  g_autoptr (BroomeDocument) document = broome_document_new (test_demo (), NULL);
  BroomeWindow *window = broome_window_new (GTK_APPLICATION (app), document);

  /* Away from the other GUI tests' windows (see test-files.c). */
  gtk_window_move (GTK_WINDOW (window), 1300, 0);
  gtk_widget_show (GTK_WIDGET (window));
  return window;
}

/* The first widget under root (depth first) for which match holds. */
static GtkWidget *
find_widget (GtkWidget *root, gboolean (*match) (GtkWidget *, gconstpointer), gconstpointer data)
{
  g_autoptr (GList) children = NULL;

  if (match (root, data))
    return root;
  if (!GTK_IS_CONTAINER (root))
    return NULL;
  children = gtk_container_get_children (GTK_CONTAINER (root));
  for (GList *l = children; l != NULL; l = l->next)
    {
      GtkWidget *found = find_widget (l->data, match, data);
      if (found != NULL)
        return found;
    }
  return NULL;
}

static gboolean
is_button_for (GtkWidget *widget, gconstpointer action)
{
  return GTK_IS_BUTTON (widget) && GTK_IS_ACTIONABLE (widget)
         && g_strcmp0 (gtk_actionable_get_action_name (GTK_ACTIONABLE (widget)), action) == 0;
}

static gboolean
is_menu_button (GtkWidget *widget, gconstpointer data)
{
  GMenuModel *model;

  if (!GTK_IS_MENU_BUTTON (widget))
    return FALSE;
  model = gtk_menu_button_get_menu_model (GTK_MENU_BUTTON (widget));
  return model != NULL && g_menu_model_get_n_items (model) > 5;
}

/* The label of the item with action in model or its sections and submenus, or NULL. */
static char *
menu_label (GMenuModel *model, const char *action)
{
  for (int i = 0; i < g_menu_model_get_n_items (model); i++)
    {
      g_autofree char *item_action = NULL;
      g_autoptr (GMenuLinkIter) links = NULL;
      GMenuModel *link;

      if (g_menu_model_get_item_attribute (model, i, G_MENU_ATTRIBUTE_ACTION, "s", &item_action)
          && g_str_equal (item_action, action))
        {
          char *label = NULL;
          g_menu_model_get_item_attribute (model, i, G_MENU_ATTRIBUTE_LABEL, "s", &label);
          return label;
        }
      links = g_menu_model_iterate_item_links (model, i);
      while (g_menu_link_iter_get_next (links, NULL, &link))
        {
          char *label = menu_label (link, action);
          g_object_unref (link);
          if (label != NULL)
            return label;
        }
    }
  return NULL;
}

static gboolean
is_shortcut_titled (GtkWidget *widget, gconstpointer title)
{
  g_autofree char *text = NULL;

  if (!GTK_IS_SHORTCUTS_SHORTCUT (widget))
    return FALSE;
  g_object_get (widget, "title", &text, NULL);
  return g_strcmp0 (text, title) == 0;
}

static void
test_window_labels (void)
{
  BroomeWindow *window;
  GtkWidget *open;
  GtkWidget *menu;
  GtkShortcutsWindow *overlay;
  g_autofree char *label = NULL;

  if (!have_display)
    {
      g_test_skip ("no X display");
      return;
    }
  window = new_window ();
  open
      = find_widget (GTK_WIDGET (broome_window_get_header_bar (window)), is_button_for, "win.open");
  g_assert_nonnull (open);
  g_assert_cmpstr (gtk_button_get_label (GTK_BUTTON (open)), ==, "_Ouvrir");
  g_assert_cmpstr (gtk_widget_get_tooltip_text (open), ==, "Ouvrir un document Broome (Ctrl+O)");
  g_assert_cmpstr (gtk_header_bar_get_title (broome_window_get_header_bar (window)), ==,
                   "Sans titre");

  menu = find_widget (GTK_WIDGET (broome_window_get_header_bar (window)), is_menu_button, NULL);
  g_assert_nonnull (menu);
  label = menu_label (gtk_menu_button_get_menu_model (GTK_MENU_BUTTON (menu)), "app.new");
  g_assert_cmpstr (label, ==, "_Nouvelle fenêtre");
  g_clear_pointer (&label, g_free);
  label = menu_label (gtk_menu_button_get_menu_model (GTK_MENU_BUTTON (menu)), "win.export");
  g_assert_cmpstr (label, ==, "E_xporter…");
  g_clear_pointer (&label, g_free);
  label = menu_label (gtk_menu_button_get_menu_model (GTK_MENU_BUTTON (menu)), "app.preferences");
  g_assert_cmpstr (label, ==, "_Préférences");

  /* The shortcuts window is the application's gtk/help-overlay.ui. */
  overlay = gtk_application_window_get_help_overlay (GTK_APPLICATION_WINDOW (window));
  g_assert_nonnull (overlay);
  g_assert_nonnull (find_widget (GTK_WIDGET (overlay), is_shortcut_titled, "Ouvrir un document"));
  g_assert_nonnull (
      find_widget (GTK_WIDGET (overlay), is_shortcut_titled, "Lire ou mettre en pause"));

  broome_window_files_confirm_close (window);
  gtk_widget_destroy (GTK_WIDGET (window));
}

static gboolean
is_label_text (GtkWidget *widget, gconstpointer text)
{
  return GTK_IS_LABEL (widget) && g_strcmp0 (gtk_label_get_label (GTK_LABEL (widget)), text) == 0;
}

static void
test_dialogs (void)
{
  BroomeWindow *window;
  BroomeDocument *document;
  GtkWidget *export;
  GtkWidget *prefs;
  GtkDialog *question;
  g_autofree char *primary = NULL;

  if (!have_display)
    {
      g_test_skip ("no X display");
      return;
    }
  window = new_window ();
  document = broome_window_get_document (window);

  export = broome_export_dialog_new (GTK_WINDOW (window), document);
  g_assert_cmpstr (gtk_window_get_title (GTK_WINDOW (export)), ==, "Exporter l’animation");
  g_assert_nonnull (find_widget (export, is_label_text, "_Angle de réduction"));
  g_assert_nonnull (find_widget (export, is_label_text, "_Ordre de rotation BVH"));
  gtk_widget_destroy (export);

  prefs = broome_preferences_new (GTK_WINDOW (window));
  g_assert_nonnull (prefs);
  g_assert_cmpstr (gtk_window_get_title (GTK_WINDOW (prefs)), ==, "Préférences");
  g_assert_nonnull (find_widget (prefs, is_label_text, "Fréquence des _clés des nouveaux clips"));
  g_assert_nonnull (find_widget (prefs, is_label_text, "Pelure d’oignon"));
  gtk_widget_destroy (prefs);

  /* The question before closing a window with unsaved changes, in French typography. */
  broome_document_push (document, b_command_rename_bone (0, "modifié"));
  gtk_window_close (GTK_WINDOW (window));
  for (int i = 0; i < 2000 && broome_window_files_get_dialog (window) == NULL; i++)
    {
      while (gtk_events_pending ())
        gtk_main_iteration_do (FALSE);
      g_usleep (1000);
    }
  question = broome_window_files_get_dialog (window);
  g_assert_true (GTK_IS_MESSAGE_DIALOG (question));
  g_object_get (question, "text", &primary, NULL);
  g_assert_cmpstr (
      primary, ==,
      "Enregistrer les modifications de «\u00a0Sans titre\u00a0» avant de fermer\u00a0?");
  g_assert_nonnull (find_widget (GTK_WIDGET (question), is_label_text, "A_bandonner"));
  gtk_dialog_response (question, GTK_RESPONSE_REJECT);
}

int
main (int argc, char **argv)
{
  const char *localedir = g_getenv ("BROOME_LOCALEDIR");
  int status;

  /* What main.c does, with the locale the test environment sets (C.UTF-8, LANGUAGE=fr). */
  setlocale (LC_ALL, "");
  bindtextdomain (GETTEXT_PACKAGE, localedir != NULL ? localedir : LOCALEDIR);
  bind_textdomain_codeset (GETTEXT_PACKAGE, "UTF-8");
  textdomain (GETTEXT_PACKAGE);
  g_setenv ("NO_AT_BRIDGE", "1", TRUE);
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/ui/i18n/cli-help", test_cli_help);
  g_test_add_func ("/ui/i18n/desktop-and-metainfo", test_desktop_and_metainfo);
  g_test_add_func ("/ui/i18n/window-labels", test_window_labels);
  g_test_add_func ("/ui/i18n/dialogs", test_dialogs);

  have_display = gtk_init_check (&argc, &argv);
  if (have_display)
    {
      app = test_application_new ();
    }
  status = g_test_run ();
  g_clear_object (&app);
  return status;
}
