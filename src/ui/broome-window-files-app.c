/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The application's part of the file work: New, Preferences, the accelerators of the file
 * actions, and Quit, which asks every window with unsaved changes first. */

#include "config.h"

#include <glib/gi18n.h>

#include "broome-preferences.h"
#include "broome-window-files.h"

BroomeWindow *
broome_window_files_new_window (GtkApplication *app)
{
  BDocument *doc = b_document_new ();
  g_autoptr (BroomeDocument) document = NULL;
  BroomeWindow *window;

  g_return_val_if_fail (GTK_IS_APPLICATION (app), NULL);

  /* TRANSLATORS: the name of the first bone of a new document */
  b_document_add_bone (doc, _ ("root"), -1, b_vec3 (0, 0, 0), b_quat_identity (),
                       broome_preferences_get_default_order ());
  /* TRANSLATORS: the name of the first clip of a new document */
  b_document_add_clip (doc, b_clip_new (_ ("Clip"), 1.0, broome_preferences_get_key_rate (),
                                        b_skeleton_n_bones (doc->skeleton)));
  document = broome_document_new (doc, NULL);
  window = broome_window_new (app, document);
  gtk_window_present (GTK_WINDOW (window));
  return window;
}

static void
new_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  broome_window_files_new_window (user_data);
}

/* One Preferences window for the whole application: asking again brings it back. */
static void
preferences_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  static GtkWidget *dialog;
  GtkWindow *parent = gtk_application_get_active_window (user_data);

  if (dialog == NULL)
    {
      dialog = broome_preferences_new (parent);
      if (dialog != NULL)
        g_object_add_weak_pointer (G_OBJECT (dialog), (gpointer *)&dialog);
    }
  if (dialog != NULL)
    gtk_window_present (GTK_WINDOW (dialog));
  else if (BROOME_IS_WINDOW (parent))
    broome_window_show_message (BROOME_WINDOW (parent), GTK_MESSAGE_WARNING,
                                _ ("Preferences are unavailable: the settings schema "
                                   "io.github.broome.Broome is not installed."));
}

typedef struct
{
  GtkApplication *app;
  GList *windows; /* BroomeWindow, referenced: still to ask */
} Quit;

static void quit_next (Quit *quit);

static void
quit_free (Quit *quit)
{
  g_list_free_full (quit->windows, g_object_unref);
  g_object_unref (quit->app);
  g_free (quit);
}

static void
after_quit_question (BroomeWindow *window, gboolean proceed, gpointer user_data)
{
  Quit *quit = user_data;

  if (!proceed)
    {
      quit_free (quit);
      return;
    }
  broome_window_files_confirm_close (window);
  quit_next (quit);
}

static void
quit_next (Quit *quit)
{
  while (quit->windows != NULL)
    {
      g_autoptr (BroomeWindow) window = quit->windows->data;

      quit->windows = g_list_delete_link (quit->windows, quit->windows);
      if (!gtk_widget_in_destruction (GTK_WIDGET (window))
          && broome_document_get_modified (broome_window_get_document (window)))
        {
          gtk_window_present (GTK_WINDOW (window));
          broome_window_files_ask_unsaved (window, BROOME_ASK_QUIT, after_quit_question, quit);
          return;
        }
    }
  /* Every question answered: the windows go (and with them their recovery files). */
  for (GList *l = gtk_application_get_windows (quit->app); l != NULL;
       l = gtk_application_get_windows (quit->app))
    gtk_widget_destroy (l->data);
  g_application_quit (G_APPLICATION (quit->app));
  quit_free (quit);
}

void
broome_window_files_quit (GtkApplication *app)
{
  Quit *quit;

  g_return_if_fail (GTK_IS_APPLICATION (app));

  quit = g_new0 (Quit, 1);
  quit->app = g_object_ref (app);
  for (GList *l = gtk_application_get_windows (app); l != NULL; l = l->next)
    if (BROOME_IS_WINDOW (l->data))
      quit->windows = g_list_append (quit->windows, g_object_ref (l->data));
  quit_next (quit);
}

void
broome_window_files_install (GtkApplication *app)
{
  static const GActionEntry app_entries[] = {
    { "new", new_activated },
    { "preferences", preferences_activated },
  };
  static const struct
  {
    const char *action;
    const char *accels[3];
  } accels[] = {
    { "app.new", { "<Control>n", NULL } },    { "app.preferences", { "<Control>comma", NULL } },
    { "win.open", { "<Control>o", NULL } },   { "win.import", { "<Control>i", NULL } },
    { "win.save", { "<Control>s", NULL } },   { "win.save-as", { "<Control><Shift>s", NULL } },
    { "win.export", { "<Control>e", NULL } }, { "win.close", { "<Control>w", NULL } },
  };

  g_return_if_fail (GTK_IS_APPLICATION (app));

  g_action_map_add_action_entries (G_ACTION_MAP (app), app_entries, G_N_ELEMENTS (app_entries),
                                   app);
  for (guint i = 0; i < G_N_ELEMENTS (accels); i++)
    gtk_application_set_accels_for_action (app, accels[i].action, accels[i].accels);
}
