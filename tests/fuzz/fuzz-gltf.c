/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the glTF importer on arbitrary bytes, read as GLB when they start with the
 * GLB magic and as .gltf JSON otherwise. The path's folder does not exist, so a buffer URI
 * naming a file cannot read anything. */
#include <string.h>

#include "fuzz-common.h"
#include "gltf.h"

int
LLVMFuzzerTestOneInput (const guint8 *data, size_t size)
{
  g_autoptr (GString) notes = g_string_new (NULL);
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL;
  gboolean glb = size >= 4 && memcmp (data, "glTF", 4) == 0;
  const char *path
      = glb ? "/nonexistent-broome-fuzz/fuzz.glb" : "/nonexistent-broome-fuzz/fuzz.gltf";

  b_fuzz_init ();
  doc = b_gltf_load_data_with_notes (path, (const char *)data, size, notes, &error);
  b_fuzz_check_result (doc, error, "gltf");
  if (doc != NULL)
    b_fuzz_check_document (doc, "gltf");
  return 0;
}
