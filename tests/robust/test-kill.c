/* SPDX-License-Identifier: GPL-3.0-or-later */
/* kill -9 of the command-line converter during `broome --export-filename=OUT IN`, 50 times at
 * random moments (fixed seed), OUT cycling through the four formats and always holding an
 * older export beforehand: afterwards OUT must be that old file byte for byte or a complete
 * new one that loads, never a truncated or half-written file. */
#include <errno.h>
#include <glib/gstdio.h>
#include <math.h>
#include <signal.h>
#include <string.h>
#include <sys/wait.h>

#include "robust-util.h"

#define N_TRIALS 50
#define SEED 20240909u
/* The generated capture: big enough that a conversion takes a while even on a fast machine. */
#define N_JOINTS 20
#define N_FRAMES 800

static const char *const outputs[] = { "out.broome", "out.glb", "out.gltf", "out.bvh" };

static void
write_capture (const char *path)
{
  g_autoptr (GString) s = g_string_new ("HIERARCHY\nROOT j0\n{\n  OFFSET 0 0 0\n"
                                        "  CHANNELS 6 Xposition Yposition Zposition "
                                        "Zrotation Xrotation Yrotation\n");
  g_autoptr (GError) error = NULL;

  for (guint j = 1; j < N_JOINTS; j++)
    g_string_append_printf (s,
                            "JOINT j%u\n{\n  OFFSET 0 %u.5 0\n"
                            "  CHANNELS 3 Zrotation Xrotation Yrotation\n",
                            j, j % 3);
  g_string_append (s, "End Site\n{\n  OFFSET 0 1 0\n}\n");
  for (guint j = 0; j < N_JOINTS; j++)
    g_string_append (s, "}\n");
  g_string_append_printf (s, "MOTION\nFrames: %u\nFrame Time: 0.0333333\n", N_FRAMES);
  for (guint f = 0; f < N_FRAMES; f++)
    {
      g_string_append_printf (s, "%.4f 90 %.4f", sin (f * 0.01) * 10, cos (f * 0.013) * 5);
      for (guint j = 0; j < N_JOINTS; j++)
        g_string_append_printf (s, " %.4f %.4f %.4f", 40 * sin (f * 0.05 + j),
                                30 * cos (f * 0.031 + 2 * j), 20 * sin (f * 0.017 * j));
      g_string_append_c (s, '\n');
    }
  g_file_set_contents (path, s->str, s->len, &error);
  g_assert_no_error (error);
}

static GStrv
child_environment (void)
{
  GStrv envp = g_get_environ ();

  envp = g_environ_unsetenv (envp, "DISPLAY");
  envp = g_environ_unsetenv (envp, "WAYLAND_DISPLAY");
  return envp;
}

/* Starts the conversion; with delay >= 0 kills it after delay seconds. Returns the wall time
 * it ran and whether it was killed before it ended. */
static double
convert (const char *input, const char *output, double delay, gboolean *killed)
{
  g_autofree char *program
      = g_test_build_filename (G_TEST_BUILT, "..", "src", "ui", "broome", NULL);
  g_autofree char *out_arg = g_strconcat ("--export-filename=", output, NULL);
  char *argv[] = { program, out_arg, (char *)input, NULL };
  g_auto (GStrv) envp = child_environment ();
  g_autoptr (GError) error = NULL;
  gint64 start = g_get_monotonic_time ();
  GPid pid;
  int status;

  g_spawn_async (NULL, argv, envp, G_SPAWN_DO_NOT_REAP_CHILD | G_SPAWN_STDOUT_TO_DEV_NULL, NULL,
                 NULL, &pid, &error);
  g_assert_no_error (error);
  if (delay >= 0)
    {
      g_usleep ((gulong)(delay * G_USEC_PER_SEC));
      kill (pid, SIGKILL);
    }
  while (waitpid (pid, &status, 0) < 0)
    g_assert_cmpint (errno, ==, EINTR);
  g_spawn_close_pid (pid);
  *killed = WIFSIGNALED (status) && WTERMSIG (status) == SIGKILL;
  if (!*killed && !(WIFEXITED (status) && WEXITSTATUS (status) == 0))
    g_error ("broome %s %s ended with status %d", out_arg, input, status);
  return (g_get_monotonic_time () - start) / (double)G_USEC_PER_SEC;
}

static GBytes *
read_bytes (const char *path)
{
  g_autoptr (GError) error = NULL;
  char *contents = NULL;
  gsize length = 0;

  g_file_get_contents (path, &contents, &length, &error);
  g_assert_no_error (error);
  return g_bytes_new_take (contents, length);
}

/* Temporaries a killed save leaves ("out.glb.XXXXXX"): counted, then removed. */
static guint
remove_temporaries (const char *folder)
{
  g_autoptr (GDir) dir = g_dir_open (folder, 0, NULL);
  const char *name;
  guint n = 0;

  while ((name = g_dir_read_name (dir)) != NULL)
    if (g_str_has_prefix (name, "out.") && strchr (name + 4, '.') != NULL)
      {
        g_autofree char *path = g_build_filename (folder, name, NULL);
        g_remove (path);
        n++;
      }
  return n;
}

static void
test_kill_converter (void)
{
  g_autofree char *folder = robust_make_folder ();
  g_autofree char *input = g_build_filename (folder, "capture.bvh", NULL);
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED);
  guint n_old = 0, n_new = 0, n_temporaries = 0;
  double durations[G_N_ELEMENTS (outputs)];
  g_autoptr (GPtrArray) old = g_ptr_array_new_with_free_func ((GDestroyNotify)g_bytes_unref);

  g_test_message ("seed %u", SEED);
  write_capture (input);
  /* Each OUT starts as a finished export of the demo scene (no input: the demo). The time a
   * whole conversion of the capture takes sets the range of the kill delays. */
  for (guint i = 0; i < G_N_ELEMENTS (outputs); i++)
    {
      g_autofree char *out = g_build_filename (folder, outputs[i], NULL);
      gboolean killed;
      convert (input, out, -1, &killed); /* once to warm the caches */
      durations[i] = convert (input, out, -1, &killed);
      g_autoptr (GError) error = NULL;
      g_autoptr (BDocument) doc = b_io_load (out, &error);
      g_assert_no_error (error);
      g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, N_JOINTS + 1);
      g_test_message ("%s: a whole conversion takes %.3f s", outputs[i], durations[i]);
    }
  for (guint i = 0; i < G_N_ELEMENTS (outputs); i++)
    {
      g_autofree char *out = g_build_filename (folder, outputs[i], NULL);
      g_autofree char *argv0
          = g_test_build_filename (G_TEST_BUILT, "..", "src", "ui", "broome", NULL);
      g_autofree char *out_arg = g_strconcat ("--export-filename=", out, NULL);
      char *argv[] = { argv0, out_arg, NULL };
      g_auto (GStrv) envp = child_environment ();
      g_autoptr (GError) error = NULL;
      int status;
      g_spawn_sync (NULL, argv, envp, G_SPAWN_STDOUT_TO_DEV_NULL, NULL, NULL, NULL, NULL, &status,
                    &error);
      g_assert_no_error (error);
      g_assert_true (g_spawn_check_wait_status (status, NULL));
      g_ptr_array_add (old, read_bytes (out));
    }

  for (guint trial = 0; trial < N_TRIALS; trial++)
    {
      guint k = trial % G_N_ELEMENTS (outputs);
      g_autofree char *out = g_build_filename (folder, outputs[k], NULL);
      double delay = g_rand_double_range (rand, 0, 1.2 * durations[k]);
      gboolean killed;
      g_autoptr (GBytes) now = NULL;

      convert (input, out, delay, &killed);
      n_temporaries += remove_temporaries (folder);
      now = read_bytes (out);
      if (g_bytes_equal (now, g_ptr_array_index (old, k)))
        {
          n_old++;
          continue;
        }
      /* Not the old file: it must be the whole new one. */
      g_autoptr (GError) error = NULL;
      g_autoptr (BDocument) doc = b_io_load (out, &error);
      if (doc == NULL)
        g_error ("trial %u (seed %u, %s killed after %.3f s): the file is neither the old one "
                 "nor loadable: %s",
                 trial, SEED, outputs[k], delay, error->message);
      g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, N_JOINTS + 1);
      g_assert_cmpuint (b_clip_n_keys (b_document_clip (doc, 0)), >=, N_FRAMES);
      n_new++;
      /* Back to the old file for the next trial of this format. */
      g_autoptr (GError) write_error = NULL;
      g_file_set_contents (out, g_bytes_get_data (g_ptr_array_index (old, k), NULL),
                           g_bytes_get_size (g_ptr_array_index (old, k)), &write_error);
      g_assert_no_error (write_error);
    }
  g_test_message ("%u trials: %u left the old file, %u the new one; %u temporaries left by "
                  "killed saves",
                  N_TRIALS, n_old, n_new, n_temporaries);
  g_assert_cmpuint (n_old + n_new, ==, N_TRIALS);
  robust_remove_folder (folder);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/robust/kill/converter", test_kill_converter);
  return g_test_run ();
}
