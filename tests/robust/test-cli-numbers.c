/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Hostile numbers on the command line: every numeric option given NaN, infinities, numbers out
 * of range or not numbers at all makes broome exit 1 with one line naming the option, and
 * writes no file; extreme values that are in range give a file without NaN or infinity. */
#include <glib/gstdio.h>
#include <string.h>
#include <sys/wait.h>

#include "robust-util.h"

static const char *const options[] = {
  "--export-fps", "--bake-fps", "--reduce", "--reduce-distance", "--scale", "--print-pose",
};

static const char *const refused[] = {
  "nan", "inf", "-infinity", "1e400", "", "x", "1,5", "1e",
};

typedef struct
{
  int status;
  char *err;
} Run;

static void
run_broome (Run *r, const char *const *args)
{
  g_autofree char *program
      = g_test_build_filename (G_TEST_BUILT, "..", "src", "ui", "broome", NULL);
  g_autoptr (GPtrArray) argv = g_ptr_array_new ();
  g_auto (GStrv) envp = g_get_environ ();
  g_autoptr (GError) error = NULL;
  int status;

  g_ptr_array_add (argv, program);
  for (guint i = 0; args[i] != NULL; i++)
    g_ptr_array_add (argv, (gpointer)args[i]);
  g_ptr_array_add (argv, NULL);
  envp = g_environ_unsetenv (envp, "DISPLAY");
  envp = g_environ_unsetenv (envp, "WAYLAND_DISPLAY");
  g_spawn_sync (NULL, (char **)argv->pdata, envp, G_SPAWN_STDOUT_TO_DEV_NULL, NULL, NULL, NULL,
                &r->err, &status, &error);
  g_assert_no_error (error);
  g_assert_true (WIFEXITED (status)); /* never a crash */
  r->status = WEXITSTATUS (status);
}

static void
test_refused (void)
{
  g_autofree char *folder = robust_make_folder ();
  g_autofree char *out = g_build_filename (folder, "out.glb", NULL);
  g_autofree char *out_arg = g_strconcat ("--export-filename=", out, NULL);

  for (guint o = 0; o < G_N_ELEMENTS (options); o++)
    for (guint v = 0; v < G_N_ELEMENTS (refused); v++)
      {
        g_autofree char *arg = g_strdup_printf ("%s=%s", options[o], refused[v]);
        /* --print-pose prints instead of exporting. */
        gboolean print = strcmp (options[o], "--print-pose") == 0;
        /* A list of times there: "1,5" is two. */
        if (print && strchr (refused[v], ',') != NULL)
          continue;
        const char *args[] = { print ? arg : out_arg, print ? NULL : arg, NULL };
        Run r = { 0 };

        run_broome (&r, args);
        if (r.status != 1 || strstr (r.err, options[o]) == NULL
            || strchr (r.err, '\n') != r.err + strlen (r.err) - 1)
          g_error ("broome %s: expected exit 1 and one line naming %s, got %d: \"%s\"", arg,
                   options[o], r.status, r.err);
        g_assert_false (g_file_test (out, G_FILE_TEST_EXISTS));
        g_free (r.err);
      }
  robust_remove_folder (folder);
}

/* Out of each option's range: negative where only positive values mean something, angles
 * beyond 180 degrees, rates beyond the limit. */
static void
test_out_of_range (void)
{
  static const char *const args[][2] = {
    { "--export-fps", "0" },
    { "--export-fps", "-30" },
    { "--export-fps", "1e300" },
    { "--bake-fps", "0" },
    { "--bake-fps", "1e9" },
    { "--reduce", "-1" },
    { "--reduce", "181" },
    { "--reduce", "1e300" },
    { "--reduce-distance", "-1" },
    { "--scale", "0" },
    { "--scale", "-2" },
    { "--scale", "-0" },
    { "--reduce-distance", "-0.5" },
  };
  g_autofree char *folder = robust_make_folder ();
  g_autofree char *out = g_build_filename (folder, "out.bvh", NULL);
  g_autofree char *out_arg = g_strconcat ("--export-filename=", out, NULL);

  for (guint i = 0; i < G_N_ELEMENTS (args); i++)
    {
      g_autofree char *arg = g_strdup_printf ("%s=%s", args[i][0], args[i][1]);
      const char *argv[] = { out_arg, arg, NULL };
      Run r = { 0 };

      run_broome (&r, argv);
      if (r.status != 1 || strstr (r.err, args[i][0]) == NULL)
        g_error ("broome %s: expected exit 1 naming the option, got %d: \"%s\"", arg, r.status,
                 r.err);
      g_assert_false (g_file_test (out, G_FILE_TEST_EXISTS));
      g_free (r.err);
    }
  robust_remove_folder (folder);
}

/* In range but extreme: the export either refuses (one line, no file) or writes a file that
 * loads, which means no NaN or infinity in it. */
static void
test_extreme_in_range (void)
{
  static const char *const args[][2] = {
    { "--scale", "1e300" },       { "--scale", "1.7e308" }, { "--scale", "4.9e-324" },
    { "--export-fps", "1e-300" }, { "--reduce", "180" },    { "--reduce-distance", "1e300" },
  };
  static const char *const files[] = { "out.broome", "out.bvh", "out.gltf", "out.glb" };
  g_autofree char *folder = robust_make_folder ();

  for (guint i = 0; i < G_N_ELEMENTS (args); i++)
    for (guint f = 0; f < G_N_ELEMENTS (files); f++)
      {
        g_autofree char *out = g_build_filename (folder, files[f], NULL);
        g_autofree char *out_arg = g_strconcat ("--export-filename=", out, NULL);
        g_autofree char *arg = g_strdup_printf ("%s=%s", args[i][0], args[i][1]);
        const char *argv[] = { out_arg, arg, NULL };
        g_autoptr (GError) error = NULL;
        Run r = { 0 };

        run_broome (&r, argv);
        if (r.status != 0)
          {
            if (r.status != 1 || strchr (r.err, '\n') != r.err + strlen (r.err) - 1)
              g_error ("broome %s %s: exit %d: \"%s\"", arg, files[f], r.status, r.err);
            g_assert_false (g_file_test (out, G_FILE_TEST_EXISTS));
            g_test_message ("%s %s: refused: %s", arg, files[f], r.err);
          }
        else
          {
            g_autoptr (BDocument) back = b_io_load (out, &error);
            if (back == NULL)
              g_error ("broome %s %s: wrote a file that does not load: %s", arg, files[f],
                       error->message);
            g_remove (out);
          }
        g_free (r.err);
      }
  robust_remove_folder (folder);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/robust/cli/refused", test_refused);
  g_test_add_func ("/robust/cli/out-of-range", test_out_of_range);
  g_test_add_func ("/robust/cli/extreme-in-range", test_extreme_in_range);
  return g_test_run ();
}
