/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of saving and loading by file name: atomic replacement (the old file survives every
 * failure and no temporary is left), the export options of a .broome export, the dispatch by
 * extension and the limits checked before reading. */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <glib/gstdio.h>
#include <string.h>
#include <unistd.h>

#include "atomic-file.h"
#include "broome-file.h"
#include "demo.h"

static BDocument *
demo (void)
{
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_demo_load (&error);

  g_assert_no_error (error);
  return doc;
}

static char *
make_folder (void)
{
  g_autoptr (GError) error = NULL;
  char *dir = g_dir_make_tmp ("broome-save-XXXXXX", &error);

  g_assert_no_error (error);
  return dir;
}

/* The names in folder, sorted, joined by spaces: shows a temporary left behind. */
static char *
list_folder (const char *folder)
{
  g_autoptr (GDir) dir = g_dir_open (folder, 0, NULL);
  g_autoptr (GPtrArray) names = g_ptr_array_new_with_free_func (g_free);
  const char *name;

  g_assert_nonnull (dir);
  while ((name = g_dir_read_name (dir)) != NULL)
    g_ptr_array_add (names, g_strdup (name));
  g_ptr_array_sort (names, (GCompareFunc) g_strcmp0);
  g_ptr_array_add (names, NULL);
  return g_strjoinv (" ", (char **) names->pdata);
}

static void
write_file (const char *path, const char *text)
{
  g_autoptr (GError) error = NULL;
  g_file_set_contents (path, text, -1, &error);
  g_assert_no_error (error);
}

static void
assert_file_text (const char *path, const char *expected)
{
  g_autofree char *text = NULL;
  g_autoptr (GError) error = NULL;

  g_file_get_contents (path, &text, NULL, &error);
  g_assert_no_error (error);
  g_assert_cmpstr (text, ==, expected);
}

static void
remove_folder (const char *folder)
{
  g_autoptr (GDir) dir = g_dir_open (folder, 0, NULL);
  const char *name;

  while (dir != NULL && (name = g_dir_read_name (dir)) != NULL)
    {
      g_autofree char *path = g_build_filename (folder, name, NULL);
      if (g_remove (path) != 0)
        g_rmdir (path);
    }
  g_rmdir (folder);
}

static void
test_replace (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "walk.broome", NULL);
  g_autoptr (BDocument) doc = demo ();
  g_autofree char *expected = b_broome_to_string (doc);
  g_autoptr (GError) error = NULL;
  GStatBuf st;

  write_file (path, "old");
  g_assert_cmpint (g_chmod (path, 0640), ==, 0);
  g_assert_true (b_broome_save (doc, path, &error));
  g_assert_no_error (error);
  assert_file_text (path, expected);
  g_autofree char *names = list_folder (folder);
  g_assert_cmpstr (names, ==, "walk.broome");
  /* The replacement keeps the permissions of the file it replaced. */
  g_assert_cmpint (g_stat (path, &st), ==, 0);
  g_assert_cmpint (st.st_mode & 0777, ==, 0640);

  /* And what was saved loads back as the same document. */
  g_autoptr (BDocument) back = b_io_load (path, &error);
  g_assert_no_error (error);
  g_assert_true (b_document_equal (doc, back));
  remove_folder (folder);
}

static void
test_target_is_folder (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "scene.broome", NULL);
  g_autoptr (BDocument) doc = demo ();
  g_autoptr (GError) error = NULL;

  g_assert_cmpint (g_mkdir (path, 0755), ==, 0);
  g_assert_false (b_broome_save (doc, path, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_WRITE);
  g_assert_true (g_str_has_prefix (error->message, path));
  g_assert_true (g_file_test (path, G_FILE_TEST_IS_DIR));
  g_autofree char *names = list_folder (folder);
  g_assert_cmpstr (names, ==, "scene.broome");
  remove_folder (folder);
}

static void
test_unwritable_folder (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "walk.broome", NULL);
  g_autoptr (BDocument) doc = demo ();
  g_autoptr (GError) error = NULL;

  if (geteuid () == 0)
    {
      /* Permissions do not stop root; the fault-injection tests cover this case there. */
      g_test_skip ("running as root, who can write into a read-only folder");
      remove_folder (folder);
      return;
    }
  write_file (path, "old");
  g_assert_cmpint (g_chmod (folder, 0555), ==, 0);
  g_assert_false (b_broome_save (doc, path, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_WRITE);
  g_assert_cmpint (g_chmod (folder, 0755), ==, 0);
  assert_file_text (path, "old");
  g_autofree char *names = list_folder (folder);
  g_assert_cmpstr (names, ==, "walk.broome");
  remove_folder (folder);
}

static void
test_missing_folder (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "gone", "walk.broome", NULL);
  g_autoptr (GError) error = NULL;

  g_assert_false (b_atomic_write (path, "x", 1, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_WRITE);
  g_assert_true (g_str_has_prefix (error->message, path));
  g_autofree char *names = list_folder (folder);
  g_assert_cmpstr (names, ==, "");
  remove_folder (folder);
}

/* BROOME_FAIL_AT=N fails step N (write, flush, rename) of a save, as a full disk would. */
static void
test_fault_injection (gconstpointer data)
{
#if BROOME_FAULT_INJECTION
  guint step = GPOINTER_TO_UINT (data);
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "walk.broome", NULL);
  g_autofree char *at = g_strdup_printf ("%u", step);
  g_autoptr (BDocument) doc = demo ();
  g_autoptr (GError) error = NULL;

  write_file (path, "old");
  g_setenv ("BROOME_FAIL_AT", at, TRUE);
  gboolean ok = b_broome_save (doc, path, &error);
  g_unsetenv ("BROOME_FAIL_AT");
  g_assert_false (ok);
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_WRITE);
  g_assert_nonnull (strstr (error->message, g_strerror (EIO)));
  assert_file_text (path, "old");
  g_autofree char *names = list_folder (folder);
  g_assert_cmpstr (names, ==, "walk.broome");
  /* Step 4 does not exist: the save goes through. */
  g_setenv ("BROOME_FAIL_AT", "4", TRUE);
  ok = b_broome_save (doc, path, NULL);
  g_unsetenv ("BROOME_FAIL_AT");
  g_assert_true (ok);
  remove_folder (folder);
#else
  g_test_skip ("built without -Dfault_injection=true");
#endif
}

/* A document that could not be loaded back is not saved over a good file. */
static void
test_invalid_document (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "empty.broome", NULL);
  g_autoptr (BDocument) doc = b_document_new ();
  g_autoptr (GError) error = NULL;

  write_file (path, "old");
  g_assert_false (b_broome_save (doc, path, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_INVALID);
  assert_file_text (path, "old");
  remove_folder (folder);
}

/* .broome export: --clip keeps one clip, --scale multiplies lengths, --export-fps resamples. */
static void
test_export_options (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "wave.broome", NULL);
  g_autoptr (BDocument) doc = demo ();
  g_autoptr (GError) error = NULL;
  BExportOptions options;
  BExportReport report;

  b_export_options_init (&options);
  options.clip = "wave";
  options.scale = 2;
  options.fps = 30;
  g_assert_true (b_io_save (doc, path, &options, &report, &error));
  g_assert_no_error (error);
  g_autoptr (BDocument) back = b_io_load (path, &error);
  g_assert_no_error (error);
  g_assert_cmpuint (b_document_n_clips (back), ==, 1);
  const BClip *wave = b_document_clip (back, 0);
  g_assert_cmpstr (wave->name, ==, "wave");
  g_assert_cmpfloat (wave->key_rate, ==, 30);
  int hips = b_skeleton_find (back->skeleton, "hips");
  g_assert_cmpfloat (b_skeleton_bone (back->skeleton, (guint) hips)->rest_translation.y,
                     ==, 2 * b_skeleton_bone (doc->skeleton, (guint) hips)->rest_translation.y);
  const BTrack *t = b_clip_track (wave, (guint) hips, B_TRACK_TRANSLATION);
  g_assert_cmpfloat_with_epsilon (b_track_key (t, 0)->value.v.y, 2 * 0.95, 1e-12);
  g_assert_cmpuint (b_clip_n_keys (wave), >, b_clip_n_keys (b_document_clip (doc, 1)));
  g_assert_cmpuint (report.keys_after, >, report.keys_before);

  options.clip = "run";
  g_assert_false (b_io_save (doc, path, &options, NULL, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_INVALID);
  remove_folder (folder);
}

static void
test_missing_file (void)
{
  g_autoptr (GError) error = NULL;

  g_assert_null (b_io_load ("/nonexistent/walk.broome", &error));
  g_assert_error (error, G_FILE_ERROR, G_FILE_ERROR_NOENT);
  g_assert_true (g_str_has_prefix (error->message, "/nonexistent/walk.broome: "));
  g_clear_error (&error);
  g_assert_null (b_io_load ("walk.txt", &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_FORMAT);
}

/* A file larger than the limit is refused from its size, without being read. */
static void
test_file_size_limit (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "huge.broome", NULL);
  g_autoptr (GError) error = NULL;
  int fd = g_open (path, O_WRONLY | O_CREAT, 0644);

  g_assert_cmpint (fd, >=, 0);
  /* Sparse: no disk space is used. */
  g_assert_cmpint (ftruncate (fd, (off_t) B_IO_MAX_FILE_SIZE + 1), ==, 0);
  close (fd);
  g_assert_null (b_io_load (path, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT);
  remove_folder (folder);
}

static void
test_format_from_path (void)
{
  static const struct
  {
    const char *path;
    BFormat format;
  } cases[] = {
    { "walk.broome", B_FORMAT_BROOME }, { "WALK.BROOME", B_FORMAT_BROOME },
    { "a/b.c/walk.bvh", B_FORMAT_BVH }, { "walk.Gltf", B_FORMAT_GLTF },
    { "walk.glb", B_FORMAT_GLB },       { "walk.gltf.bin", B_FORMAT_UNKNOWN },
    { "walk", B_FORMAT_UNKNOWN },       { "dir.bvh/walk", B_FORMAT_UNKNOWN },
    { ".broome", B_FORMAT_BROOME },     { "walk.broome~", B_FORMAT_UNKNOWN },
  };

  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    g_assert_cmpint (b_format_from_path (cases[i].path), ==, cases[i].format);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/io/save/replace", test_replace);
  g_test_add_func ("/io/save/target-is-folder", test_target_is_folder);
  g_test_add_func ("/io/save/unwritable-folder", test_unwritable_folder);
  g_test_add_func ("/io/save/missing-folder", test_missing_folder);
  g_test_add_data_func ("/io/save/fault-injection/write", GUINT_TO_POINTER (1),
                        test_fault_injection);
  g_test_add_data_func ("/io/save/fault-injection/flush", GUINT_TO_POINTER (2),
                        test_fault_injection);
  g_test_add_data_func ("/io/save/fault-injection/rename", GUINT_TO_POINTER (3),
                        test_fault_injection);
  g_test_add_func ("/io/save/invalid-document", test_invalid_document);
  g_test_add_func ("/io/save/broome-export-options", test_export_options);
  g_test_add_func ("/io/load/missing-file", test_missing_file);
  g_test_add_func ("/io/load/file-size-limit", test_file_size_limit);
  g_test_add_func ("/io/format-from-path", test_format_from_path);
  return g_test_run ();
}
