/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: a .broome file that loads is written and read back to an equal document
 * (the format is lossless, doubles bit-exact), and writing that again gives the same text. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "broome-file.h"
#include "fuzz-common.h"

int
LLVMFuzzerTestOneInput (const guint8 *data, size_t size)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL, again = NULL;
  g_autofree char *text = NULL, *text2 = NULL;

  b_fuzz_init ();
  doc = b_broome_load_data ("fuzz.broome", (const char *)data, size, NULL, &error);
  if (doc == NULL)
    return 0;
  text = b_broome_to_string (doc);
  again = b_broome_load_data ("saved.broome", text, strlen (text), NULL, &error);
  if (again == NULL)
    {
      fprintf (stderr, "fuzz: broome-roundtrip: the saved text does not load: %s\n%s\n",
               error->message, text);
      abort ();
    }
  if (!b_document_equal (doc, again))
    {
      fprintf (stderr, "fuzz: broome-roundtrip: the document read back differs\n%s\n", text);
      abort ();
    }
  text2 = b_broome_to_string (again);
  if (strcmp (text, text2) != 0)
    {
      fprintf (stderr, "fuzz: broome-roundtrip: saving twice gives different text\n");
      abort ();
    }
  return 0;
}
