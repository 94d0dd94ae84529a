/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the BVH importer on arbitrary bytes, and the document it returns. */
#include "bvh.h"
#include "fuzz-common.h"

int
LLVMFuzzerTestOneInput (const guint8 *data, size_t size)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL;

  b_fuzz_init ();
  doc = b_bvh_load_data ("fuzz.bvh", (const char *)data, size, &error);
  b_fuzz_check_result (doc, error, "bvh");
  if (doc != NULL)
    b_fuzz_check_document (doc, "bvh");
  return 0;
}
