/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Runs a fuzz target's corpus through it without libFuzzer (any compiler), one GTest case per
 * file, so every regression input in tests/fuzz/corpus is checked by the normal suite. Usage:
 * replay-TARGET [GTEST OPTIONS] FOLDER-OR-FILE... */
#include <stdio.h>

#include "fuzz-common.h"

static void
replay (gconstpointer data)
{
  const char *path = data;
  g_autoptr (GError) error = NULL;
  g_autofree char *contents = NULL;
  gsize length;

  g_file_get_contents (path, &contents, &length, &error);
  g_assert_no_error (error);
  /* Named before it runs: a crash aborts the program, and this is the last line it leaves. */
  fprintf (stderr, "replaying %s\n", path);
  LLVMFuzzerTestOneInput ((const guint8 *)contents, length);
}

static int
compare_names (gconstpointer a, gconstpointer b)
{
  return g_strcmp0 (*(char *const *)a, *(char *const *)b);
}

static void
add_inputs (const char *arg, GPtrArray *paths)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (GDir) dir = NULL;
  const char *name;

  if (!g_file_test (arg, G_FILE_TEST_IS_DIR))
    {
      g_ptr_array_add (paths, g_strdup (arg));
      return;
    }
  dir = g_dir_open (arg, 0, &error);
  g_assert_no_error (error);
  while ((name = g_dir_read_name (dir)) != NULL)
    if (name[0] != '.')
      g_ptr_array_add (paths, g_build_filename (arg, name, NULL));
}

int
main (int argc, char **argv)
{
  g_autoptr (GPtrArray) paths = g_ptr_array_new_with_free_func (g_free);

  g_test_init (&argc, &argv, NULL);
  b_fuzz_init ();
  for (int i = 1; i < argc; i++)
    add_inputs (argv[i], paths);
  if (paths->len == 0)
    {
      fprintf (stderr, "%s: no corpus given\n", argv[0]);
      return 2;
    }
  g_ptr_array_sort (paths, compare_names);
  for (guint i = 0; i < paths->len; i++)
    {
      const char *path = g_ptr_array_index (paths, i);
      g_autofree char *base = g_path_get_basename (path);
      g_autofree char *test = g_strdup_printf ("/fuzz/%s/%s", FUZZ_TARGET, base);
      g_test_add_data_func (test, path, replay);
    }
  return g_test_run ();
}
