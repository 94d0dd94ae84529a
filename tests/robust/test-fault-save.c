/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fault injection on save (-Dfault_injection=true): b_io_save in every format with a failure
 * at step N = 1, 2, ... until it goes through. Each failed save must report a B_IO_ERROR that
 * names the file and the cause and leave the folder byte-identical (old files intact, no
 * temporary left); the save that succeeds must write a file that loads as the new document. */
#include "config.h"

#include <errno.h>
#include <string.h>

#include "robust-util.h"

typedef struct
{
  const char *file;
  gboolean separate_bin; /* .gltf: writes FILE.bin as well */
  guint n_files;         /* files the save writes, three steps each (atomic-file.c) */
} Case;

static const Case cases[] = {
  { "walk.broome", FALSE, 1 }, { "walk.bvh", FALSE, 1 }, { "walk.glb", FALSE, 1 },
  { "walk.gltf", FALSE, 1 },   { "walk.gltf", TRUE, 2 },
};

#if BROOME_FAULT_INJECTION
static void
save (const BDocument *doc, const char *path, const Case *c, GError **error)
{
  BExportOptions options;

  b_export_options_init (&options);
  options.gltf_separate_bin = c->separate_bin;
  b_io_save (doc, path, &options, NULL, error);
}
#endif

static void
test_fail_every_step (gconstpointer data)
{
#if BROOME_FAULT_INJECTION
  const Case *c = data;
  g_autofree char *folder = robust_make_folder ();
  g_autofree char *path = g_build_filename (folder, c->file, NULL);
  g_autoptr (BDocument) old_doc = robust_demo ();
  g_autoptr (BDocument) new_doc = robust_demo_changed ();
  g_autoptr (GError) error = NULL;
  guint step;

  save (old_doc, path, c, &error);
  g_assert_no_error (error);
  g_autoptr (GHashTable) before = robust_snapshot (folder);
  g_assert_cmpuint (g_hash_table_size (before), ==, c->n_files);

  for (step = 1;; step++)
    {
      g_autofree char *at = g_strdup_printf ("%u", step);
      g_autoptr (GError) failed = NULL;

      g_test_message ("%s%s: failing step %u", c->file, c->separate_bin ? " + .bin" : "", step);
      g_setenv ("BROOME_FAIL_AT", at, TRUE);
      save (new_doc, path, c, &failed);
      g_unsetenv ("BROOME_FAIL_AT");
      if (failed == NULL)
        break;
      g_assert_cmpuint (step, <=, 3 * c->n_files);
      g_assert_error (failed, B_IO_ERROR, B_IO_ERROR_WRITE);
      g_assert_nonnull (strstr (failed->message, g_strerror (EIO)));
      g_assert_nonnull (strstr (failed->message, folder));
      robust_assert_unchanged (folder, before);
      /* Still the old document, readable. */
      g_autoptr (BDocument) back = b_io_load (path, &error);
      g_assert_no_error (error);
      g_assert_cmpstr (b_skeleton_bone (back->skeleton, 0)->name, ==,
                       b_skeleton_bone (old_doc->skeleton, 0)->name);
    }
  /* Every step of every file was failed once before the save went through. */
  g_assert_cmpuint (step, ==, 3 * c->n_files + 1);

  g_autoptr (BDocument) back = b_io_load (path, &error);
  g_assert_no_error (error);
  g_assert_cmpstr (b_skeleton_bone (back->skeleton, 0)->name, ==, "changed-root");
  if (g_str_has_suffix (c->file, ".broome"))
    g_assert_true (b_document_equal (back, new_doc));
  g_autofree char *names = robust_list_folder (folder);
  g_assert_cmpstr (names, ==, c->separate_bin ? "walk.bin walk.gltf" : c->file);
  robust_remove_folder (folder);
#else
  g_test_skip ("built without -Dfault_injection=true");
#endif
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_autofree char *name = g_strdup_printf ("/robust/fault-save/%s%s", cases[i].file,
                                               cases[i].separate_bin ? "+bin" : "");
      g_test_add_data_func (name, &cases[i], test_fail_every_step);
    }
  return g_test_run ();
}
