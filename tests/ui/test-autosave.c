/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Autosave and recovery without a display: unsaved work is written at the end of each undo
 * step and on the timer, removed once saved or undone, owned files are never taken for
 * orphans, a killed owner's are; and, with a seeded loop of kill -9 delays during continuous
 * autosaves, the saved file stays intact and the recovery file always holds a complete state,
 * the last one reported written or the one being written. */

#include "config.h"

#include <glib/gstdio.h>
#include <signal.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "broome-autosave.h"
#include "io.h"
#include "test-ui-common.h"

#define CHILD_ENV "BROOME_TEST_AUTOSAVE_CHILD"
#define KILL_ROUNDS 16

static char *cache_root; /* XDG_CACHE_HOME of this process */

static char *
recovery_dir (void)
{
  return g_build_filename (g_get_user_cache_dir (), "broome", NULL);
}

static void
rename_bone0 (BroomeDocument *document, const char *name)
{
  broome_document_push (document, b_command_rename_bone (0, name));
}

typedef struct
{
  guint written;
  GError *error;
} Writes;

static void
on_written (BroomeAutosave *autosave, const GError *error, Writes *w)
{
  w->written++;
  if (error != NULL && w->error == NULL)
    w->error = g_error_copy (error);
}

/* Iterates the default context until *count reaches want; the bound counts iterations of a
 * blocking loop (each waits for the next event), so a missing write fails instead of hanging. */
static gboolean
wait_written (Writes *w, guint want)
{
  for (guint i = 0; i < 100000 && w->written < want; i++)
    g_main_context_iteration (NULL, TRUE);
  return w->written >= want;
}

static gboolean
no_events_left (void)
{
  while (g_main_context_iteration (NULL, FALSE))
    ;
  return TRUE;
}

static void
test_write_on_step_end (void)
{
  g_autoptr (BroomeDocument) document = broome_document_new (test_demo (), NULL);
  g_autoptr (BroomeAutosave) autosave = broome_autosave_new (document);
  g_autoptr (BDocument) loaded = NULL;
  g_autoptr (GKeyFile) info = g_key_file_new ();
  g_autoptr (GError) error = NULL;
  g_autofree char *saved = NULL;
  g_autofree char *title = NULL;
  g_autoptr (GDateTime) when = NULL;
  Writes w = { 0 };

  g_signal_connect (autosave, "written", G_CALLBACK (on_written), &w);
  broome_autosave_set_min_gap (autosave, 0);
  broome_autosave_set_untitled_name (autosave, "Demo scene");
  g_assert_true (g_str_has_prefix (broome_autosave_get_path (autosave), cache_root));

  /* Nothing unsaved: nothing written. */
  g_assert_false (broome_autosave_request (autosave));
  no_events_left ();
  g_assert_cmpuint (w.written, ==, 0);
  g_assert_false (g_file_test (broome_autosave_get_path (autosave), G_FILE_TEST_EXISTS));

  rename_bone0 (document, "autosaved");
  g_assert_true (wait_written (&w, 1));
  g_assert_no_error (w.error);
  loaded = b_io_load (broome_autosave_get_path (autosave), &error);
  g_assert_no_error (error);
  g_assert_true (b_document_equal (loaded, broome_document_get_model (document)));

  g_assert_true (g_key_file_load_from_file (info, broome_autosave_get_info_path (autosave),
                                            G_KEY_FILE_NONE, &error));
  g_assert_no_error (error);
  g_assert_false (g_key_file_has_key (info, "Recovery", "File", NULL));
  title = g_key_file_get_string (info, "Recovery", "Title", &error);
  g_assert_no_error (error);
  g_assert_cmpstr (title, ==, "Demo scene");
  saved = g_key_file_get_string (info, "Recovery", "Saved", &error);
  g_assert_no_error (error);
  when = g_date_time_new_from_iso8601 (saved, NULL);
  g_assert_nonnull (when);

  /* A save with nothing unsaved left removes both files. */
  broome_document_mark_saved (document);
  g_assert_false (g_file_test (broome_autosave_get_path (autosave), G_FILE_TEST_EXISTS));
  g_assert_false (g_file_test (broome_autosave_get_info_path (autosave), G_FILE_TEST_EXISTS));
  g_clear_error (&w.error);
}

static void
test_undo_to_saved_removes (void)
{
  g_autoptr (GFile) file = g_file_new_for_path ("/nonexistent/walk.broome");
  g_autoptr (BroomeDocument) document = broome_document_new (test_demo (), file);
  g_autoptr (BroomeAutosave) autosave = broome_autosave_new (document);
  g_autoptr (GKeyFile) info = g_key_file_new ();
  g_autofree char *original = NULL;
  Writes w = { 0 };

  g_signal_connect (autosave, "written", G_CALLBACK (on_written), &w);
  broome_autosave_set_min_gap (autosave, 0);
  rename_bone0 (document, "one");
  g_assert_true (wait_written (&w, 1));
  g_assert_true (g_key_file_load_from_file (info, broome_autosave_get_info_path (autosave),
                                            G_KEY_FILE_NONE, NULL));
  original = g_key_file_get_string (info, "Recovery", "File", NULL);
  g_assert_cmpstr (original, ==, "/nonexistent/walk.broome");

  g_assert_true (broome_document_undo (document));
  g_assert_false (broome_document_get_modified (document));
  g_assert_false (g_file_test (broome_autosave_get_path (autosave), G_FILE_TEST_EXISTS));
  /* Redo is unsaved work again. */
  g_assert_true (broome_document_redo (document));
  g_assert_true (wait_written (&w, 2));
  g_assert_true (g_file_test (broome_autosave_get_path (autosave), G_FILE_TEST_EXISTS));
  broome_autosave_close (autosave);
  g_assert_false (g_file_test (broome_autosave_get_path (autosave), G_FILE_TEST_EXISTS));
  g_assert_no_error (w.error);
}

/* An open group (a drag) changes the document without ending a step: the timer writes it. */
static void
test_timer_writes_open_group (void)
{
  g_autoptr (BroomeDocument) document = broome_document_new (test_demo (), NULL);
  g_autoptr (BroomeAutosave) autosave = broome_autosave_new (document);
  g_autoptr (BDocument) loaded = NULL;
  g_autoptr (GError) error = NULL;
  Writes w = { 0 };

  g_signal_connect (autosave, "written", G_CALLBACK (on_written), &w);
  broome_autosave_set_interval (autosave, 1);
  broome_document_begin_group (document, "drag");
  rename_bone0 (document, "dragging");
  no_events_left ();
  g_assert_cmpuint (w.written, ==, 0);
  g_assert_true (wait_written (&w, 1));
  loaded = b_io_load (broome_autosave_get_path (autosave), &error);
  g_assert_no_error (error);
  g_assert_cmpstr (b_skeleton_bone (loaded->skeleton, 0)->name, ==, "dragging");
  broome_document_end_group (document);
  g_assert_no_error (w.error);
}

static gboolean
on_timeout_done (gpointer data)
{
  *(gboolean *)data = TRUE;
  return G_SOURCE_REMOVE;
}

/* Loading another document is not an edit: nothing is written, even over several ticks. */
static void
test_replace_is_not_unsaved (void)
{
  g_autoptr (BroomeDocument) document = broome_document_new (test_demo (), NULL);
  g_autoptr (BroomeAutosave) autosave = broome_autosave_new (document);
  g_autoptr (GFile) file = g_file_new_for_path ("/nonexistent/other.broome");
  gboolean done = FALSE;
  Writes w = { 0 };

  g_signal_connect (autosave, "written", G_CALLBACK (on_written), &w);
  broome_autosave_set_interval (autosave, 1);
  broome_autosave_set_min_gap (autosave, 0);
  rename_bone0 (document, "unsaved");
  g_assert_true (wait_written (&w, 1));
  g_assert_true (g_file_test (broome_autosave_get_path (autosave), G_FILE_TEST_EXISTS));

  broome_document_replace (document, test_demo (), file);
  g_assert_false (g_file_test (broome_autosave_get_path (autosave), G_FILE_TEST_EXISTS));
  /* Two and a half intervals: at least two ticks find nothing to write. */
  g_timeout_add (2500, on_timeout_done, &done);
  while (!done)
    g_main_context_iteration (NULL, TRUE);
  g_assert_cmpuint (w.written, ==, 1);
  g_assert_false (g_file_test (broome_autosave_get_path (autosave), G_FILE_TEST_EXISTS));
}

/* Steps closer together than the gap are not lost: each write takes the state of its
 * start, and a step inside the gap is written when the gap is over. */
static char *
written_name (BroomeAutosave *autosave)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) loaded = b_io_load (broome_autosave_get_path (autosave), &error);

  g_assert_no_error (error);
  return g_strdup (b_skeleton_bone (loaded->skeleton, 0)->name);
}

static void
test_gap_keeps_last_step (void)
{
  g_autoptr (BroomeDocument) document = broome_document_new (test_demo (), NULL);
  g_autoptr (BroomeAutosave) autosave = broome_autosave_new (document);
  g_autofree char *first = NULL;
  g_autofree char *second = NULL;
  Writes w = { 0 };

  g_signal_connect (autosave, "written", G_CALLBACK (on_written), &w);
  broome_autosave_set_min_gap (autosave, 1);
  rename_bone0 (document, "first");
  rename_bone0 (document, "second");
  g_assert_true (wait_written (&w, 1));
  /* Both steps ended before the idle write started. */
  first = written_name (autosave);
  g_assert_cmpstr (first, ==, "second");
  rename_bone0 (document, "third");
  g_assert_true (wait_written (&w, 2));
  second = written_name (autosave);
  g_assert_cmpstr (second, ==, "third");
  g_assert_no_error (w.error);
}

/* Marked unsaved (recovered work): modified until saved, even when the history is undone. */
static void
test_mark_unsaved (void)
{
  g_autoptr (BroomeDocument) document = broome_document_new (test_demo (), NULL);

  g_assert_false (broome_document_get_modified (document));
  broome_document_mark_unsaved (document);
  g_assert_true (broome_document_get_modified (document));
  rename_bone0 (document, "x");
  g_assert_true (broome_document_undo (document));
  g_assert_true (broome_document_get_modified (document));
  broome_document_mark_saved (document);
  g_assert_false (broome_document_get_modified (document));
}

/* Children: one writes continuously (the kill loop), one writes once and waits. */

static void
child_say (const char *line)
{
  gsize n = strlen (line);
  /* write(2) on the pipe, unbuffered: what the parent reads is what was done. */
  if (write (STDOUT_FILENO, line, n) != (ssize_t)n)
    _exit (3);
}

typedef struct
{
  BroomeDocument *document;
  guint k;
} Child;

static void
child_next_edit (Child *c)
{
  g_autofree char *name = g_strdup_printf ("k%u", ++c->k);
  rename_bone0 (c->document, name);
}

static void
on_child_written (BroomeAutosave *autosave, const GError *error, Child *c)
{
  g_autofree char *line = g_strdup_printf ("%u\n", c->k);

  if (error != NULL)
    _exit (4);
  child_say (line);
  child_next_edit (c);
}

static int
run_child (const char *mode, const char *saved_path)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (GMainLoop) loop = g_main_loop_new (NULL, FALSE);
  BDocument *doc = test_demo ();
  g_autoptr (GFile) file = g_file_new_for_path (saved_path);
  Child c = { 0 };
  g_autoptr (BroomeAutosave) autosave = NULL;

  /* Save, as the Save action does. */
  if (!b_io_save (doc, saved_path, NULL, NULL, &error))
    return 2;
  c.document = broome_document_new (doc, file);
  autosave = broome_autosave_new (c.document);
  broome_autosave_set_min_gap (autosave, 0);
  child_say ("saved\n");
  if (g_str_equal (mode, "writer"))
    {
      g_signal_connect (autosave, "written", G_CALLBACK (on_child_written), &c);
      child_next_edit (&c);
    }
  else
    {
      rename_bone0 (c.document, "once");
      if (!broome_autosave_write_now (autosave, &error))
        return 5;
      child_say ("written\n");
    }
  g_main_loop_run (loop);
  return 0;
}

typedef struct
{
  GPid pid;
  int out;
  GString *text;
} Spawned;

static void
spawn_child (const char *mode, const char *saved_path, Spawned *s)
{
  g_autoptr (GError) error = NULL;
  g_auto (GStrv) env = g_get_environ ();
  char *argv[] = { NULL, NULL };
  g_autofree char *self = g_file_read_link ("/proc/self/exe", NULL);

  env = g_environ_setenv (env, CHILD_ENV, mode, TRUE);
  env = g_environ_setenv (env, "BROOME_TEST_SAVED", saved_path, TRUE);
  argv[0] = self;
  memset (s, 0, sizeof *s);
  g_assert_true (g_spawn_async_with_pipes (NULL, argv, env, G_SPAWN_DO_NOT_REAP_CHILD, NULL, NULL,
                                           &s->pid, NULL, &s->out, NULL, &error));
  g_assert_no_error (error);
  s->text = g_string_new (NULL);
}

/* Reads the child's stdout until it holds needle (TRUE) or the pipe ends (FALSE). */
static gboolean
read_until (Spawned *s, const char *needle)
{
  char buffer[256];

  while (strstr (s->text->str, needle) == NULL)
    {
      ssize_t n = read (s->out, buffer, sizeof buffer);
      if (n <= 0)
        return FALSE;
      g_string_append_len (s->text, buffer, n);
    }
  return TRUE;
}

/* Lines the child wrote, counting whole lines only. */
static guint
count_lines (const GString *text)
{
  guint n = 0;
  for (gsize i = 0; i < text->len; i++)
    n += text->str[i] == '\n';
  return n;
}

static void
kill_child (Spawned *s)
{
  int status = 0;

  kill (s->pid, SIGKILL);
  g_assert_cmpint (waitpid (s->pid, &status, 0), ==, s->pid);
  g_assert_true (WIFSIGNALED (status));
  /* The rest of the output, to the end of the pipe. */
  read_until (s, "\x01never");
  close (s->out);
  g_spawn_close_pid (s->pid);
}

/* The last number the writer reported, 0 for none. */
static guint
last_reported (const GString *text)
{
  g_auto (GStrv) lines = g_strsplit (text->str, "\n", -1);
  guint last = 0;
  guint n = g_strv_length (lines);

  /* The final piece has no newline: the child died while writing it, it does not count. */
  for (guint i = 0; i + 1 < n; i++)
    if (g_ascii_isdigit (lines[i][0]))
      last = (guint)g_ascii_strtoull (lines[i], NULL, 10);
  return last;
}

static void
test_orphan_after_kill (void)
{
  g_autofree char *dir = g_dir_make_tmp ("broome-saved-XXXXXX", NULL);
  g_autofree char *saved = g_build_filename (dir, "walk.broome", NULL);
  g_autoptr (BroomeDocument) mine = broome_document_new (test_demo (), NULL);
  g_autoptr (BroomeAutosave) own = broome_autosave_new (mine);
  g_autoptr (GPtrArray) found = NULL;
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) loaded = NULL;
  BroomeRecovery *r;
  Spawned s;

  /* A live owner's files (this process's, and the child's while it runs) are not orphans. */
  rename_bone0 (mine, "mine");
  g_assert_true (broome_autosave_write_now (own, &error));
  spawn_child ("once", saved, &s);
  g_assert_true (read_until (&s, "written\n"));
  found = broome_recovery_find (NULL);
  g_assert_cmpuint (found->len, ==, 0);
  g_clear_pointer (&found, g_ptr_array_unref);

  kill_child (&s);
  found = broome_recovery_find (NULL);
  g_assert_cmpuint (found->len, ==, 1);
  r = g_ptr_array_index (found, 0);
  g_assert_cmpstr (broome_recovery_get_original (r), ==, saved);
  g_assert_cmpstr (broome_recovery_get_title (r), ==, "walk.broome");
  g_assert_nonnull (broome_recovery_get_saved (r));
  loaded = broome_recovery_load (r, &error);
  g_assert_no_error (error);
  g_assert_cmpstr (b_skeleton_bone (loaded->skeleton, 0)->name, ==, "once");

  /* Held by this finder: a second look does not offer it twice. */
  {
    g_autoptr (GPtrArray) again = broome_recovery_find (NULL);
    g_assert_cmpuint (again->len, ==, 0);
  }
  broome_recovery_discard (r);
  g_assert_false (g_file_test (broome_recovery_get_path (r), G_FILE_TEST_EXISTS));
  g_clear_pointer (&found, g_ptr_array_unref);
  found = broome_recovery_find (NULL);
  g_assert_cmpuint (found->len, ==, 0);

  broome_autosave_close (own);
  g_string_free (s.text, TRUE);
  g_unlink (saved);
  g_rmdir (dir);
}

/* Removes every file left in the recovery folder: the killed writer's and its temporaries.
 * Returns how many temporaries there were (a kill in the middle of a write leaves one). */
static guint
empty_recovery_dir (void)
{
  g_autofree char *dir = recovery_dir ();
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  const char *entry;
  guint temporaries = 0;

  while (d != NULL && (entry = g_dir_read_name (d)) != NULL)
    {
      g_autofree char *path = g_build_filename (dir, entry, NULL);
      const char *dot = strrchr (entry, '.');

      temporaries += dot != NULL && strlen (dot) == 7 && !g_str_equal (dot, ".broome");
      g_unlink (path);
    }
  return temporaries;
}

static void
test_kill_during_autosave (void)
{
  guint32 seed = g_test_rand_int ();
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);
  g_autofree char *dir = g_dir_make_tmp ("broome-saved-XXXXXX", NULL);
  g_autofree char *saved = g_build_filename (dir, "walk.broome", NULL);
  g_autoptr (BDocument) original = test_demo ();
  guint with_recovery = 0;
  guint mid_write = 0;

  g_test_message ("seed %" G_GUINT32_FORMAT " (rerun with --seed to repeat)", seed);
  empty_recovery_dir ();
  for (guint round = 0; round < KILL_ROUNDS; round++)
    {
      g_autoptr (GPtrArray) found = NULL;
      g_autoptr (BDocument) saved_doc = NULL;
      g_autoptr (GError) error = NULL;
      guint wait_lines = (guint)g_rand_int_range (rand, 0, 12);
      gulong delay = (gulong)g_rand_int_range (rand, 0, 4000);
      guint last;
      Spawned s;

      spawn_child ("writer", saved, &s);
      g_assert_true (read_until (&s, "saved\n"));
      /* Some writes done, then a little more: the kill lands anywhere in a write. */
      while (count_lines (s.text) < wait_lines + 1)
        {
          char buffer[64];
          ssize_t n = read (s.out, buffer, sizeof buffer);
          g_assert_cmpint (n, >, 0);
          g_string_append_len (s.text, buffer, n);
        }
      g_usleep (delay);
      kill_child (&s);
      last = last_reported (s.text);

      /* The saved file is what Save wrote, whatever happened after. */
      saved_doc = b_io_load (saved, &error);
      g_assert_no_error (error);
      g_assert_true (b_document_equal (saved_doc, original));

      found = broome_recovery_find (NULL);
      g_assert_cmpuint (found->len, <=, 1);
      if (found->len == 1)
        {
          BroomeRecovery *r = g_ptr_array_index (found, 0);
          g_autoptr (BDocument) recovered = broome_recovery_load (r, &error);
          const char *name;
          guint k;

          if (error != NULL)
            g_printerr ("seed %" G_GUINT32_FORMAT ", round %u: %s\n", seed, round, error->message);
          g_assert_no_error (error);
          name = b_skeleton_bone (recovered->skeleton, 0)->name;
          g_assert_true (name[0] == 'k');
          k = (guint)g_ascii_strtoull (name + 1, NULL, 10);
          /* The old complete state or the new complete one, never anything else. */
          if (k != last && k != last + 1)
            g_printerr ("seed %" G_GUINT32_FORMAT ", round %u: recovery holds k%u, last "
                        "reported %u\n",
                        seed, round, k, last);
          g_assert_true (k == last || k == last + 1);
          g_assert_cmpstr (broome_recovery_get_original (r), ==, saved);
          with_recovery++;
          /* Before the discard, which also removes the temporaries. */
          mid_write += empty_recovery_dir () > 0;
        }
      else
        /* Nothing written yet is only possible when nothing was reported. */
        g_assert_cmpuint (last, ==, 0);
      g_string_free (s.text, TRUE);
      empty_recovery_dir ();
    }
  g_test_message ("%u of %u rounds left a recovery file, %u killed in the middle of a write",
                  with_recovery, KILL_ROUNDS, mid_write);
  /* The loop must have tested something: most rounds wait for writes before killing. */
  g_assert_cmpuint (with_recovery, >, 0);
  g_unlink (saved);
  g_rmdir (dir);
}

int
main (int argc, char **argv)
{
  const char *child = g_getenv (CHILD_ENV);
  g_autofree char *tmp = NULL;
  int status;

  if (child != NULL)
    return run_child (child, g_getenv ("BROOME_TEST_SAVED"));

  /* A cache folder of its own, set before GLib reads it, shared with the children. */
  tmp = g_dir_make_tmp ("broome-autosave-XXXXXX", NULL);
  g_setenv ("XDG_CACHE_HOME", tmp, TRUE);
  cache_root = tmp;
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/ui/autosave/write-on-step-end", test_write_on_step_end);
  g_test_add_func ("/ui/autosave/undo-to-saved-removes", test_undo_to_saved_removes);
  g_test_add_func ("/ui/autosave/timer-writes-open-group", test_timer_writes_open_group);
  g_test_add_func ("/ui/autosave/gap-keeps-last-step", test_gap_keeps_last_step);
  g_test_add_func ("/ui/autosave/mark-unsaved", test_mark_unsaved);
  g_test_add_func ("/ui/autosave/replace-is-not-unsaved", test_replace_is_not_unsaved);
  g_test_add_func ("/ui/recovery/orphan-after-kill", test_orphan_after_kill);
  g_test_add_func ("/ui/recovery/kill-during-autosave", test_kill_during_autosave);
  status = g_test_run ();

  empty_recovery_dir ();
  {
    g_autofree char *dir = recovery_dir ();
    g_rmdir (dir);
  }
  g_rmdir (tmp);
  return status;
}
