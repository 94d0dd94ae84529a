/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The broome program: command-line work (conversion, --info, --print-pose, --version) runs
 * here without loading GTK at all, which would cost more start-up time than the work itself;
 * anything else executes the editor, broome-editor, with the same arguments. */
#include "config.h"

#include <errno.h>
#include <glib/gi18n.h>
#include <locale.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

/* Options that ask for work without the editor; everything else (--help included, which
 * lists the editor's GTK options too) goes to the editor. */
static gboolean
wants_command_line (int argc, char **argv)
{
  static const char *const actions[] = { "--export-filename", "--info", "--print-pose",
                                         "--version" };
  for (int i = 1; i < argc; i++)
    {
      const char *arg = argv[i];
      if (strcmp (arg, "--") == 0)
        break;
      if (arg[0] == '-' && arg[1] == 'o')
        return TRUE;
      for (guint k = 0; k < G_N_ELEMENTS (actions); k++)
        {
          gsize n = strlen (actions[k]);
          if (strncmp (arg, actions[k], n) == 0 && (arg[n] == '\0' || arg[n] == '='))
            return TRUE;
        }
    }
  return FALSE;
}

/* The editor beside this program (a build tree, or a relocated install), else the
 * configured one. */
static char *
editor_path (void)
{
  g_autofree char *self = g_file_read_link ("/proc/self/exe", NULL);
  if (self != NULL)
    {
      g_autofree char *dir = g_path_get_dirname (self);
      char *beside = g_build_filename (dir, "broome-editor", NULL);
      if (g_file_test (beside, G_FILE_TEST_IS_EXECUTABLE))
        return beside;
      g_free (beside);
    }
  return g_build_filename (LIBEXECDIR, "broome-editor", NULL);
}

/* The editor's first frame writes ~15 MiB of fresh memory (the views' pictures, llvmpipe's
 * framebuffers), each 4 KiB page a fault. Where the kernel grants transparent huge pages on
 * request (THP "madvise"), glibc's malloc asks for them with this tunable, read as the editor
 * starts: start-up to the first frame ~35 ms sooner here (build-aux/bench). A setting of the
 * user's own is kept. */
static void
ask_for_huge_pages (void)
{
#ifdef __GLIBC__
  const char *tunables = g_getenv ("GLIBC_TUNABLES");
  g_autofree char *value = NULL;

  if (tunables != NULL && strstr (tunables, "glibc.malloc.hugetlb") != NULL)
    return;
  value = tunables != NULL && *tunables != '\0'
              ? g_strconcat (tunables, ":glibc.malloc.hugetlb=1", NULL)
              : g_strdup ("glibc.malloc.hugetlb=1");
  g_setenv ("GLIBC_TUNABLES", value, TRUE);
#endif
}

static int
on_handle_local_options (GApplication *app, GVariantDict *options, gpointer user_data)
{
  return broome_cli_handle_local_options (app, options);
}

static void
init_i18n (void)
{
  /* As in the editor (src/ui/main.c): an uninstalled build's translations are in its po/. */
  const char *localedir = g_getenv ("BROOME_LOCALEDIR");

  setlocale (LC_ALL, "");
  bindtextdomain (GETTEXT_PACKAGE, localedir != NULL && *localedir != '\0' ? localedir : LOCALEDIR);
  bind_textdomain_codeset (GETTEXT_PACKAGE, "UTF-8");
  textdomain (GETTEXT_PACKAGE);
}

int
main (int argc, char **argv)
{
  /* The editor sets up its own locale: the exec comes first, and translations are loaded here
   * only for a message or the command-line work. */
  if (!wants_command_line (argc, argv))
    {
      g_autofree char *editor = editor_path ();
      int error;

      ask_for_huge_pages ();
      execv (editor, argv);
      error = errno;
      init_i18n ();
      g_printerr (_("broome: cannot start the editor %s: %s\n"), editor, g_strerror (error));
      return 1;
    }

  init_i18n ();

  /* Same options and handler as the editor, in a plain GApplication: nothing is registered on
   * the bus because every action returns before registration. */
  g_autoptr (GApplication) app = g_application_new (APPLICATION_ID, G_APPLICATION_NON_UNIQUE);
  broome_cli_add_options (app);
  g_signal_connect (app, "handle-local-options", G_CALLBACK (on_handle_local_options), NULL);
  return g_application_run (app, argc, argv);
}
