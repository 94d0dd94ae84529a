/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the .broome loader on arbitrary bytes, and the document it returns. */
#include "broome-file.h"
#include "fuzz-common.h"

int
LLVMFuzzerTestOneInput (const guint8 *data, size_t size)
{
  g_autoptr (GString) warnings = g_string_new (NULL);
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL;

  b_fuzz_init ();
  doc = b_broome_load_data ("fuzz.broome", (const char *)data, size, warnings, &error);
  b_fuzz_check_result (doc, error, "broome");
  if (doc != NULL)
    b_fuzz_check_document (doc, "broome");
  return 0;
}
