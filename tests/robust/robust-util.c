/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Scratch folders, byte-exact snapshots and two distinguishable documents for the robustness
 * tests (robust-util.h). */
#include "robust-util.h"

#include <glib/gstdio.h>

#include "demo.h"

char *
robust_make_folder (void)
{
  g_autoptr (GError) error = NULL;
  char *dir = g_dir_make_tmp ("broome-robust-XXXXXX", &error);

  g_assert_no_error (error);
  return dir;
}

void
robust_remove_folder (const char *folder)
{
  g_autoptr (GDir) dir = g_dir_open (folder, 0, NULL);
  const char *name;

  while (dir != NULL && (name = g_dir_read_name (dir)) != NULL)
    {
      g_autofree char *path = g_build_filename (folder, name, NULL);
      if (g_file_test (path, G_FILE_TEST_IS_DIR) && !g_file_test (path, G_FILE_TEST_IS_SYMLINK))
        robust_remove_folder (path);
      else
        g_remove (path);
    }
  g_rmdir (folder);
}

GHashTable *
robust_snapshot (const char *folder)
{
  GHashTable *files
      = g_hash_table_new_full (g_str_hash, g_str_equal, g_free, (GDestroyNotify)g_bytes_unref);
  g_autoptr (GError) error = NULL;
  g_autoptr (GDir) dir = g_dir_open (folder, 0, &error);
  const char *name;

  g_assert_no_error (error);
  while ((name = g_dir_read_name (dir)) != NULL)
    {
      g_autofree char *path = g_build_filename (folder, name, NULL);
      char *contents = NULL;
      gsize length = 0;
      g_file_get_contents (path, &contents, &length, &error);
      g_assert_no_error (error);
      g_hash_table_insert (files, g_strdup (name), g_bytes_new_take (contents, length));
    }
  return files;
}

void
robust_assert_unchanged (const char *folder, GHashTable *snapshot)
{
  g_autoptr (GHashTable) now = robust_snapshot (folder);
  GHashTableIter iter;
  gpointer name, bytes;

  g_hash_table_iter_init (&iter, snapshot);
  while (g_hash_table_iter_next (&iter, &name, &bytes))
    {
      GBytes *current = g_hash_table_lookup (now, name);
      if (current == NULL)
        g_error ("%s/%s is gone", folder, (char *)name);
      if (!g_bytes_equal (current, bytes))
        g_error ("%s/%s changed (%zu bytes, was %zu)", folder, (char *)name,
                 g_bytes_get_size (current), g_bytes_get_size (bytes));
    }
  g_hash_table_iter_init (&iter, now);
  while (g_hash_table_iter_next (&iter, &name, NULL))
    if (!g_hash_table_contains (snapshot, name))
      g_error ("%s/%s was left behind", folder, (char *)name);
}

/* g_ptr_array_sort hands over pointers to the elements. */
static int
compare_names (gconstpointer a, gconstpointer b)
{
  return g_strcmp0 (*(char *const *)a, *(char *const *)b);
}

char *
robust_list_folder (const char *folder)
{
  g_autoptr (GDir) dir = g_dir_open (folder, 0, NULL);
  g_autoptr (GPtrArray) names = g_ptr_array_new_with_free_func (g_free);
  const char *name;

  g_assert_nonnull (dir);
  while ((name = g_dir_read_name (dir)) != NULL)
    g_ptr_array_add (names, g_strdup (name));
  g_ptr_array_sort (names, compare_names);
  g_ptr_array_add (names, NULL);
  return g_strjoinv (" ", (char **)names->pdata);
}

BDocument *
robust_demo (void)
{
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_demo_load (&error);

  g_assert_no_error (error);
  g_assert_nonnull (doc);
  return doc;
}

BDocument *
robust_demo_changed (void)
{
  BDocument *doc = robust_demo ();
  gboolean changed = FALSE;

  b_skeleton_set_name (doc->skeleton, 0, "changed-root");
  for (guint c = 0; c < b_document_n_clips (doc) && !changed; c++)
    for (guint b = 0; b < b_skeleton_n_bones (doc->skeleton) && !changed; b++)
      {
        BTrack *track = b_clip_track (b_document_clip (doc, c), b, B_TRACK_ROTATION);
        if (b_track_n_keys (track) > 0)
          {
            BKey *key = b_track_key (track, 0);
            key->value.q = b_quat_from_axis_angle (b_vec3 (0, 1, 0), 0.7);
            key->has_hint = FALSE;
            b_track_make_continuous (track);
            changed = TRUE;
          }
      }
  g_assert_true (changed);
  return doc;
}
