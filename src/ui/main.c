/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The broome program: the command line is handled first, in this process and without a
 * display; only when the editor is wanted does GTK start (in GtkApplication's startup). */
#include "config.h"

#include <glib/gi18n.h>
#include <gtk/gtk.h>
#include <locale.h>

#include "broome-application.h"
#include "broome-frame-log.h"
#include "cli.h"

static int
on_handle_local_options (GApplication *app, GVariantDict *options, gpointer user_data)
{
  return broome_cli_handle_local_options (app, options);
}

int
main (int argc, char **argv)
{
  g_autoptr (GtkApplication) app = NULL;
  /* An uninstalled build (build-aux/dev run, the tests) points this at its po/ folder, where
   * meson builds the .mo files; installed, the translations are in LOCALEDIR. */
  const char *localedir = g_getenv ("BROOME_LOCALEDIR");

  /* With BROOME_FRAME_LOG set, "stage" lines mark where start-up time goes (build-aux/bench). */
  broome_frame_log ("stage", "main");
  setlocale (LC_ALL, "");
  bindtextdomain (GETTEXT_PACKAGE, localedir != NULL && *localedir != '\0' ? localedir : LOCALEDIR);
  bind_textdomain_codeset (GETTEXT_PACKAGE, "UTF-8");
  textdomain (GETTEXT_PACKAGE);

  app = GTK_APPLICATION (broome_application_new ());
  broome_cli_add_options (G_APPLICATION (app));
  g_signal_connect (app, "handle-local-options", G_CALLBACK (on_handle_local_options), NULL);
  return g_application_run (G_APPLICATION (app), argc, argv);
}
