/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeApplication: activation, opening files, application actions and accelerators. */

#include "config.h"

#include <glib/gi18n.h>
#include <string.h>

#include "broome-application.h"
#include "broome-application-preload.h"
#include "broome-frame-log.h"
#include "broome-recovery-dialog.h"
#include "broome-window-files.h"
#include "broome-window.h"
#include "demo.h"
#include "io.h"
#include "renderer.h"

struct _BroomeApplication
{
  GtkApplication parent_instance;
};

G_DEFINE_FINAL_TYPE (BroomeApplication, broome_application, GTK_TYPE_APPLICATION)

static BroomeWindow *
new_window (BroomeApplication *self, BDocument *doc, GFile *file)
{
  g_autoptr (BroomeDocument) document = broome_document_new (doc, file);
  return broome_window_new (GTK_APPLICATION (self), document);
}

/* The demo is built in, so failing to load it is a bug in the build; the window still opens,
 * on an empty document, and says so. */
static BroomeWindow *
new_demo_window (BroomeApplication *self)
{
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_demo_load (&error);
  BroomeWindow *window;

  if (doc == NULL)
    {
      doc = b_document_new ();
      b_document_add_clip (doc, b_clip_new (_ ("Clip"), 1.0, 10.0, 0));
    }
  window = new_window (self, doc, NULL);
  broome_window_set_is_demo (window, TRUE);
  broome_window_set_untitled_name (window, _ ("Demo scene"));
  if (error != NULL)
    broome_window_show_message (window, GTK_MESSAGE_ERROR, error->message);
  return window;
}

static BroomeWindow *
find_pristine_demo (BroomeApplication *self)
{
  for (GList *l = gtk_application_get_windows (GTK_APPLICATION (self)); l; l = l->next)
    if (BROOME_IS_WINDOW (l->data) && broome_window_is_pristine_demo (l->data))
      return l->data;
  return NULL;
}

GtkWindow *
broome_application_open_path (BroomeApplication *self, const char *path)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (GFile) file = NULL;
  BroomeWindow *window;
  BDocument *doc;

  g_return_val_if_fail (BROOME_IS_APPLICATION (self), NULL);
  g_return_val_if_fail (path != NULL, NULL);

  file = g_file_new_for_path (path);
  doc = b_io_load (path, &error);
  window = find_pristine_demo (self);

  if (doc == NULL)
    {
      /* The error goes where the user looks: the active window, or a fresh demo window. */
      GtkWindow *active = gtk_application_get_active_window (GTK_APPLICATION (self));
      if (window == NULL && BROOME_IS_WINDOW (active))
        window = BROOME_WINDOW (active);
      if (window == NULL)
        window = new_demo_window (self);
      broome_window_show_message (window, GTK_MESSAGE_ERROR, error->message);
    }
  else if (window != NULL)
    {
      broome_document_replace (broome_window_get_document (window), doc, file);
      broome_window_set_is_demo (window, FALSE);
      broome_window_hide_message (window);
    }
  else
    window = new_window (self, doc, file);

  gtk_window_present (GTK_WINDOW (window));
  return GTK_WINDOW (window);
}

static void
broome_application_activate (GApplication *app)
{
  BroomeApplication *self = BROOME_APPLICATION (app);
  GtkWindow *window = gtk_application_get_active_window (GTK_APPLICATION (app));

  /* Start-up stages for the benchmark log (main.c logs the first). */
  broome_frame_log ("stage", "activate");
  if (window == NULL)
    window = GTK_WINDOW (new_demo_window (self));
  broome_frame_log ("stage", "window-built");
  gtk_window_present (window);
  broome_frame_log ("stage", "presented");
  /* After a crash: the unsaved work the killed process left (once per process). */
  broome_recovery_dialog_offer (GTK_APPLICATION (app), window);
}

static void
broome_application_open (GApplication *app, GFile **files, int n_files, const char *hint)
{
  BroomeApplication *self = BROOME_APPLICATION (app);

  for (int i = 0; i < n_files; i++)
    {
      g_autofree char *path = g_file_get_path (files[i]);
      if (path == NULL)
        {
          g_autofree char *uri = g_file_get_uri (files[i]);
          g_autofree char *text = g_strdup_printf (_ ("%s: only local files can be opened"), uri);
          GtkWindow *window = gtk_application_get_active_window (GTK_APPLICATION (app));
          if (!BROOME_IS_WINDOW (window))
            window = GTK_WINDOW (new_demo_window (self));
          broome_window_show_message (BROOME_WINDOW (window), GTK_MESSAGE_ERROR, text);
          gtk_window_present (window);
          continue;
        }
      broome_application_open_path (self, path);
    }
  broome_recovery_dialog_offer (GTK_APPLICATION (app),
                                gtk_application_get_active_window (GTK_APPLICATION (app)));
}

static void
about_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  GtkApplication *app = user_data;
  static const char *const authors[] = { "The Broome authors", NULL };

  /* GTK_LICENSE_GPL_3_0 is "version 3 or later", the project's GPL-3.0-or-later. */
  gtk_show_about_dialog (gtk_application_get_active_window (app),
                         "program-name", _ ("Broome"),
                         "logo-icon-name", APPLICATION_ID,
                         "version", PACKAGE_VERSION,
                         "comments", _ ("Artists type Euler angles, Broome keeps unit quaternions "
                                        "underneath and slerps the in-betweens: the bridge Jeff "
                                        "Lander drew in 1998 between the dialog and the game."),
                         "website", "https://github.com/broome-editor/broome",
                         "website-label", _ ("Broome’s website"),
                         "copyright", _ ("© 2026 The Broome authors"),
                         "license-type", GTK_LICENSE_GPL_3_0,
                         "authors", authors,
                         "translator-credits", _ ("translator-credits"),
                         NULL);
}

static void
quit_activated (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  /* Every window with unsaved changes is asked first. */
  broome_window_files_quit (GTK_APPLICATION (user_data));
}

/* The classes every interface file under PATH in the resources names (class="..."), looked up
 * as GtkBuilder looks them up. */
static void
resolve_classes_under (GtkBuilder *builder, const char *path)
{
  g_auto (GStrv) children = g_resources_enumerate_children (path, 0, NULL);

  for (guint i = 0; children != NULL && children[i] != NULL; i++)
    {
      g_autofree char *child = g_strconcat (path, children[i], NULL);
      g_autoptr (GBytes) bytes = NULL;
      const char *at;

      if (g_str_has_suffix (child, "/"))
        resolve_classes_under (builder, child);
      if (!g_str_has_suffix (child, ".ui")
          || (bytes = g_resources_lookup_data (child, 0, NULL)) == NULL)
        continue;
      /* resource data always ends in a zero byte */
      at = g_bytes_get_data (bytes, NULL);
      while ((at = strstr (at, "class=\"")) != NULL)
        {
          const char *name = at + strlen ("class=\"");
          const char *end = strchr (name, '"');
          g_autofree char *class_name = NULL;

          if (end == NULL)
            break;
          class_name = g_strndup (name, (gsize) (end - name));
          gtk_builder_get_type_from_name (builder, class_name);
          at = end;
        }
    }
}

/* GtkBuilder finds a class it has not met yet through its get_type function (dlsym), which
 * takes the dynamic loader's lock. The preload thread holds that lock for as long as it loads
 * the driver and LLVM (~90 ms), and the window's template used to wait there (60 ms of
 * start-up). So the classes of Broome's interface files are looked up first (a few ms). */
static void
resolve_ui_classes (void)
{
  g_autoptr (GtkBuilder) builder = gtk_builder_new ();
  resolve_classes_under (builder, "/io/github/broome/Broome/");
}

static const GActionEntry app_entries[] = {
  { "about", about_activated },
  { "quit", quit_activated },
};

static void
broome_application_startup (GApplication *app)
{
  static const struct
  {
    const char *action;
    const char *accels[3];
  } accels[] = {
    { "app.quit", { "<Control>q", NULL } },
    { "win.undo", { "<Control>z", NULL } },
    { "win.redo", { "<Control><Shift>z", "<Control>y", NULL } },
    { "win.frame-all", { "Home", NULL } },
    { "win.frame-selected", { "KP_Decimal", "f", NULL } },
    { "win.toggle-maximize", { "<Control>space", NULL } },
    { "win.show-primary-menu", { "F10", NULL } },
  };
  g_autoptr (GtkCssProvider) css = gtk_css_provider_new ();
  g_autoptr (GTypeClass) settings_class = g_type_class_ref (GTK_TYPE_SETTINGS);
  GParamSpec *dark = g_object_class_find_property (G_OBJECT_CLASS (settings_class),
                                                   "gtk-application-prefer-dark-theme");
  gboolean is_dark = FALSE;

  broome_frame_log ("stage", "startup");
  /* the views draw with llvmpipe where there is no GPU (b_renderer_keep_freed_memory) */
  b_renderer_keep_freed_memory ();
  /* GtkSettings loads the theme as it is made, and again when the dark variant is asked for
   * after (~10 ms each): with the dark variant as the default before it is made, it loads once.
   * The user's own settings.ini still comes over a default, so the variant is also set below. */
  if (G_IS_PARAM_SPEC_BOOLEAN (dark))
    G_PARAM_SPEC_BOOLEAN (dark)->default_value = TRUE;
  /* GIO opens its modules at the first GFile (GTK's theme is one); the thread below holds the
   * dynamic loader's lock for as long as it loads the driver and LLVM (~50 ms), so they are
   * opened first, here, instead of waiting for that lock inside GTK's start-up. */
  g_vfs_get_default ();
  /* On another core while GTK starts and the window is built (the primary instance only: a
   * second one hands its files over and exits). GTK ends the process when it cannot open the
   * display, which must not happen while the thread is inside the driver (it crashed in exit
   * handlers): the display is opened first, the rest of GTK's start-up after. */
  if (gtk_init_check (NULL, NULL))
    {
      resolve_ui_classes ();
      broome_application_preload_gl ();
    }
  G_APPLICATION_CLASS (broome_application_parent_class)->startup (app);
  broome_frame_log ("stage", "gtk-started");

  /* Blender's dark look: the viewports are dark, so the chrome around them is too. */
  g_object_get (gtk_settings_get_default (), "gtk-application-prefer-dark-theme", &is_dark, NULL);
  if (!is_dark)
    g_object_set (gtk_settings_get_default (), "gtk-application-prefer-dark-theme", TRUE, NULL);
  gtk_css_provider_load_from_resource (css, "/io/github/broome/Broome/style.css");
  gtk_style_context_add_provider_for_screen (gdk_screen_get_default (), GTK_STYLE_PROVIDER (css),
                                             GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);

  g_action_map_add_action_entries (G_ACTION_MAP (app), app_entries, G_N_ELEMENTS (app_entries),
                                   app);
  for (guint i = 0; i < G_N_ELEMENTS (accels); i++)
    gtk_application_set_accels_for_action (GTK_APPLICATION (app), accels[i].action,
                                           accels[i].accels);
  /* New, Preferences and the file actions' accelerators. */
  broome_window_files_install (GTK_APPLICATION (app));
  broome_frame_log ("stage", "startup-done");
}

static void
broome_application_shutdown (GApplication *app)
{
  /* Long finished by now; joined so that no thread is left in the loader at exit. */
  broome_application_preload_gl_wait ();
  G_APPLICATION_CLASS (broome_application_parent_class)->shutdown (app);
}

static void
broome_application_class_init (BroomeApplicationClass *klass)
{
  GApplicationClass *app_class = G_APPLICATION_CLASS (klass);

  app_class->startup = broome_application_startup;
  app_class->activate = broome_application_activate;
  app_class->open = broome_application_open;
  app_class->shutdown = broome_application_shutdown;
}

/* The command line (broome_cli_add_options, broome_cli_handle_local_options) is wired by
 * main.c on this object, before g_application_run(); adding the options here as well would list
 * each twice and break their parsing. */
static void
broome_application_init (BroomeApplication *self)
{
}

BroomeApplication *
broome_application_new (void)
{
  return g_object_new (BROOME_TYPE_APPLICATION, "application-id", APPLICATION_ID, "flags",
                       G_APPLICATION_HANDLES_OPEN, NULL);
}
