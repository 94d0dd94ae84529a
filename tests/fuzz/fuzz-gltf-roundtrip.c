/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: a glTF or GLB file that loads is saved (as .glb or .gltf, by the input's
 * length) and loaded again. glTF stores float32 and bakes what it cannot say exactly, so only
 * the structure must survive: bones, parents, names and clips (no clip survives without a
 * bone); the saved file must load and pass the same checks as the original (finite, valid,
 * finite samples). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz-common.h"
#include "gltf.h"

int
LLVMFuzzerTestOneInput (const guint8 *data, size_t size)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL, again = NULL;
  g_autofree char *out = NULL;
  gboolean glb = size >= 4 && memcmp (data, "glTF", 4) == 0;
  const char *path
      = glb ? "/nonexistent-broome-fuzz/fuzz.glb" : "/nonexistent-broome-fuzz/fuzz.gltf";

  b_fuzz_init ();
  doc = b_gltf_load_data (path, (const char *)data, size, &error);
  if (doc == NULL)
    return 0;
  out = g_build_filename (b_fuzz_scratch_folder (), size % 2 ? "out.gltf" : "out.glb", NULL);
  if (!b_io_save (doc, out, NULL, NULL, &error))
    {
      /* Only a limit (too many baked keys) may stop the export of what the importer read. */
      if (!g_error_matches (error, B_IO_ERROR, B_IO_ERROR_LIMIT))
        {
          fprintf (stderr, "fuzz: gltf-roundtrip: the export failed: %s\n", error->message);
          abort ();
        }
      return 0;
    }
  again = b_io_load (out, &error);
  if (again == NULL)
    {
      fprintf (stderr, "fuzz: gltf-roundtrip: the saved file does not load: %s\n", error->message);
      abort ();
    }
  b_fuzz_check_document (again, "gltf-roundtrip");
  /* Without a node for a channel to target, glTF cannot keep a clip (the file has none, and
   * reads back as the empty clip "rest"). */
  if (b_skeleton_n_bones (doc->skeleton) == 0 && b_skeleton_n_bones (again->skeleton) == 0)
    return 0;
  b_fuzz_check_same_structure (doc, again, TRUE, "gltf-roundtrip");
  return 0;
}
