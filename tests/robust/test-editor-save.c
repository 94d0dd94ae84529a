/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The editor's Save under failure: with fault injection (-Dfault_injection=true) the window's
 * Save action fails at every step N = 1, 2, ... until it goes through, and each failure leaves
 * the old file byte-identical, no temporary, the document still modified and the error in the
 * window's info bar; and 50 times (fixed seed) an editor is killed with SIGKILL at a random
 * moment of its Save, after which the file is the old one or the complete new one. Needs a
 * display (skipped without one, as the other window tests). */
#include "config.h"

#include <errno.h>
#include <glib/gstdio.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "broome-application.h"
#include "broome-window-files.h"
#include "broome-window.h"
#include "robust-util.h"

#define CHILD_ENV "BROOME_TEST_EDITOR_SAVE_CHILD"
#define N_TRIALS 50
#define SEED 4242u
/* The document the killed editors save: large enough that writing it takes a while. */
#define BIG_BONES 30
#define BIG_KEYS 1000

static GtkApplication *app;
static BroomeWindow *window;

static int
skip (const char *reason)
{
  g_print ("1..0 # SKIP %s\n", reason);
  return 0;
}

static void
drain (void)
{
  while (gtk_events_pending ())
    gtk_main_iteration_do (FALSE);
}

static BDocument *
big_document (void)
{
  BDocument *doc = b_document_new ();
  BClip *clip;

  for (guint b = 0; b < BIG_BONES; b++)
    {
      g_autofree char *name = g_strdup_printf ("bone%u", b);
      b_document_add_bone (doc, name, (int)b - 1, b_vec3 (0, 1, 0), b_quat_identity (),
                           B_EULER_XYZ);
    }
  clip = b_clip_new ("big", (BIG_KEYS - 1) / 30.0, 30, BIG_BONES);
  b_document_add_clip (doc, clip);
  for (guint b = 0; b < BIG_BONES; b++)
    for (guint k = 0; k < BIG_KEYS; k++)
      {
        BEuler e = b_euler (sin (k * 0.05 + b), cos (k * 0.03) * 0.5, k * 0.001);
        BKey key = b_key_rotation (b_euler_to_quat (e, B_EULER_XYZ));
        key.hint = e;
        key.has_hint = TRUE;
        b_track_set_key (b_clip_track (clip, b, B_TRACK_ROTATION), k / 30.0, &key);
      }
  return doc;
}

static void
make_window (void)
{
  app = GTK_APPLICATION (broome_application_new ());
  /* No session bus needed, and never talk to a Broome the developer has open. */
  g_application_set_flags (G_APPLICATION (app),
                           G_APPLICATION_HANDLES_OPEN | G_APPLICATION_NON_UNIQUE);
  g_assert_true (g_application_register (G_APPLICATION (app), NULL, NULL));
  g_application_activate (G_APPLICATION (app));
  window = BROOME_WINDOW (gtk_application_get_active_window (app));
  g_assert_nonnull (window);
  drain ();
}

#if BROOME_FAULT_INJECTION
static void
open_in_window (BDocument *doc, const char *path)
{
  g_autoptr (GFile) file = g_file_new_for_path (path);

  broome_document_replace (broome_window_get_document (window), doc, file);
  broome_window_set_is_demo (window, FALSE);
  drain ();
}

/* The recovery copy the edit started (autosave writes at the end of each undo step, in a
 * worker thread, through the same atomic write): done, so it neither takes injected failures
 * nor counts as a step. */
static gboolean
autosave_settled (void)
{
  g_autofree char *dir = g_build_filename (g_get_user_cache_dir (), "broome", NULL);
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  gboolean copy = FALSE, temporary = FALSE;
  const char *name;

  while (d != NULL && (name = g_dir_read_name (d)) != NULL)
    {
      copy |= g_str_has_suffix (name, ".broome");
      temporary |= strstr (name, ".broome.") != NULL;
    }
  return copy && !temporary;
}
#endif

static void
test_fault_save (void)
{
#if BROOME_FAULT_INJECTION
  g_autofree char *folder = robust_make_folder ();
  g_autofree char *path = g_build_filename (folder, "walk.broome", NULL);
  g_autoptr (BDocument) old_doc = robust_demo ();
  g_autoptr (GError) error = NULL;
  BroomeDocument *document;
  guint step;

  g_assert_true (b_io_save (old_doc, path, NULL, NULL, &error));
  g_autoptr (GHashTable) before = robust_snapshot (folder);
  open_in_window (robust_demo (), path);
  document = broome_window_get_document (window);
  g_assert_true (broome_document_rename_bone (document, 0, "renamed-in-editor", &error));
  g_assert_no_error (error);
  g_assert_true (broome_document_get_modified (document));
  for (guint i = 0; i < 10000 && !autosave_settled (); i++)
    {
      drain ();
      g_usleep (1000);
    }
  g_assert_true (autosave_settled ());
  drain ();

  for (step = 1; step < 100; step++)
    {
      g_autofree char *at = g_strdup_printf ("%u", step);
      const char *message;

      g_setenv ("BROOME_FAIL_AT", at, TRUE);
      g_action_group_activate_action (G_ACTION_GROUP (window), "save", NULL);
      drain ();
      g_unsetenv ("BROOME_FAIL_AT");
      if (!broome_document_get_modified (document))
        break;
      /* Failed: said in the window, nothing changed on disk, the work still unsaved. */
      message = broome_window_get_message (window);
      g_test_message ("step %u: %s", step, message);
      g_assert_nonnull (message);
      g_assert_nonnull (strstr (message, path));
      g_assert_nonnull (strstr (message, g_strerror (EIO)));
      robust_assert_unchanged (folder, before);
    }
  g_assert_cmpuint (step, ==, 4); /* write, flush, rename: each failed once */
  g_assert_null (broome_window_get_message (window));
  g_autoptr (BDocument) back = b_io_load (path, &error);
  g_assert_no_error (error);
  g_assert_true (b_document_equal (back, broome_document_get_model (document)));
  robust_remove_folder (folder);
#else
  g_test_skip ("built without -Dfault_injection=true");
#endif
}

/* The child: an editor window on the big document, told to save it to path; it reports when
 * it starts the save and how long the save took. */
static int
child_main (int argc, char **argv, const char *path)
{
  double seconds;
  gint64 start;

  g_autoptr (GFile) file = g_file_new_for_path (path);
  g_autoptr (BroomeDocument) document = NULL;

  if (!gtk_init_check (&argc, &argv))
    return 77;
  /* A window as the application makes one, not shown: the Save action is the same, and a
   * window that never maps starts in a fraction of the time. */
  app = GTK_APPLICATION (broome_application_new ());
  g_application_set_flags (G_APPLICATION (app),
                           G_APPLICATION_HANDLES_OPEN | G_APPLICATION_NON_UNIQUE);
  g_assert_true (g_application_register (G_APPLICATION (app), NULL, NULL));
  document = broome_document_new (big_document (), file);
  window = broome_window_new (app, document);
  drain ();
  printf ("ready\n");
  fflush (stdout);
  start = g_get_monotonic_time ();
  g_action_group_activate_action (G_ACTION_GROUP (window), "save", NULL);
  seconds = (g_get_monotonic_time () - start) / (double)G_USEC_PER_SEC;
  printf ("saved %.6f\n", seconds);
  fflush (stdout);
  /* Killed or not, nothing of the window matters after the save. */
  _exit (0);
}

typedef struct
{
  GPid pid;
  GIOChannel *out;
} Child;

static void
spawn_child (const char *path, Child *c)
{
  g_autoptr (GError) error = NULL;
  g_auto (GStrv) env = g_environ_setenv (g_get_environ (), CHILD_ENV, path, TRUE);
  g_autofree char *self = g_file_read_link ("/proc/self/exe", NULL);
  char *argv[] = { self, NULL };
  int out_fd;

  g_spawn_async_with_pipes (NULL, argv, env, G_SPAWN_DO_NOT_REAP_CHILD, NULL, NULL, &c->pid, NULL,
                            &out_fd, NULL, &error);
  g_assert_no_error (error);
  c->out = g_io_channel_unix_new (out_fd);
  g_io_channel_set_close_on_unref (c->out, TRUE);
}

static char *
read_line (Child *c)
{
  char *line = NULL;

  g_io_channel_read_line (c->out, &line, NULL, NULL, NULL);
  return line;
}

static int
reap (Child *c)
{
  int status;

  while (waitpid (c->pid, &status, 0) < 0)
    g_assert_cmpint (errno, ==, EINTR);
  g_spawn_close_pid (c->pid);
  g_clear_pointer (&c->out, g_io_channel_unref);
  return status;
}

static void
test_kill_during_save (void)
{
  g_autofree char *folder = robust_make_folder ();
  g_autofree char *path = g_build_filename (folder, "big.broome", NULL);
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED);
  g_autoptr (BDocument) old_doc = robust_demo ();
  g_autoptr (GError) error = NULL;
  guint n_old = 0, n_new = 0, n_temporaries = 0;
  double save_seconds = 0;
  Child c;

  g_test_message ("seed %u", SEED);
  g_assert_true (b_io_save (old_doc, path, NULL, NULL, &error));
  g_autoptr (GHashTable) before = robust_snapshot (folder);
  GBytes *old_bytes = g_hash_table_lookup (before, "big.broome");

  /* One save that runs to the end: how long a save takes sets the range of the delays. */
  spawn_child (path, &c);
  g_autofree char *ready = read_line (&c);
  if (ready == NULL)
    {
      int status = reap (&c);
      if (WIFEXITED (status) && WEXITSTATUS (status) == 77)
        {
          g_test_skip ("the child editor found no display");
          return;
        }
      g_error ("the child editor ended (status %d) before saving", status);
    }
  g_autofree char *saved = read_line (&c);
  g_assert_nonnull (saved);
  g_assert_true (sscanf (saved, "saved %lf", &save_seconds) == 1);
  g_assert_true (g_spawn_check_wait_status (reap (&c), NULL));
  g_test_message ("a whole save takes %.3f s", save_seconds);
  g_autoptr (BDocument) expected = big_document ();
  {
    g_autoptr (BDocument) back = b_io_load (path, &error);
    g_assert_no_error (error);
    g_assert_true (b_document_equal (back, expected));
  }

  for (guint trial = 0; trial < N_TRIALS; trial++)
    {
      double delay = g_rand_double_range (rand, 0, 2 * save_seconds);
      g_autoptr (GBytes) now = NULL;
      g_autoptr (GHashTable) after = NULL;
      GHashTableIter iter;
      gpointer name;

      /* Each trial starts from the old file. */
      g_file_set_contents (path, g_bytes_get_data (old_bytes, NULL), g_bytes_get_size (old_bytes),
                           &error);
      g_assert_no_error (error);
      spawn_child (path, &c);
      g_autofree char *line = read_line (&c);
      g_assert_cmpstr (line, ==, "ready\n");
      g_usleep ((gulong)(delay * G_USEC_PER_SEC));
      kill (c.pid, SIGKILL);
      reap (&c);

      after = robust_snapshot (folder);
      now = g_bytes_ref (g_hash_table_lookup (after, "big.broome"));
      g_hash_table_iter_init (&iter, after);
      while (g_hash_table_iter_next (&iter, &name, NULL))
        if (strcmp (name, "big.broome") != 0)
          {
            g_autofree char *tmp = g_build_filename (folder, name, NULL);
            g_remove (tmp);
            n_temporaries++;
          }
      if (g_bytes_equal (now, old_bytes))
        {
          n_old++;
          continue;
        }
      g_autoptr (BDocument) back = b_io_load (path, &error);
      if (back == NULL)
        g_error ("trial %u (seed %u, killed %.3f s into the save): neither the old file nor a "
                 "loadable one: %s",
                 trial, SEED, delay, error->message);
      g_assert_true (b_document_equal (back, expected));
      n_new++;
    }
  g_test_message ("%u trials: %u left the old file, %u the new one; %u temporaries left", N_TRIALS,
                  n_old, n_new, n_temporaries);
  robust_remove_folder (folder);
}

int
main (int argc, char **argv)
{
  const char *child = g_getenv (CHILD_ENV);
  g_autofree char *cache = NULL;
  int status;

  /* Autosave and recent files go to a scratch folder, never the user's. */
  if (child == NULL)
    {
      cache = robust_make_folder ();
      g_setenv ("XDG_CACHE_HOME", cache, TRUE);
      g_setenv ("XDG_DATA_HOME", cache, TRUE);
    }
  g_setenv ("NO_AT_BRIDGE", "1", TRUE);
  if (child != NULL)
    return child_main (argc, argv, child);

  g_test_init (&argc, &argv, NULL);
  if (!gtk_init_check (&argc, &argv))
    return skip ("no X display");
  /* No periodic autosave during the test (the memory settings backend of test_env). */
  {
    g_autoptr (GSettings) settings = g_settings_new (APPLICATION_ID);
    g_settings_set_int (settings, "autosave-interval", 3600);
  }
  make_window ();
  g_test_add_func ("/robust/editor/fault-save", test_fault_save);
  g_test_add_func ("/robust/editor/kill-during-save", test_kill_during_save);
  status = g_test_run ();
  gtk_widget_destroy (GTK_WIDGET (window));
  drain ();
  g_clear_object (&app);
  robust_remove_folder (cache);
  return status;
}
