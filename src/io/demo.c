/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading the built-in demo scene: the blob the build makes of data/demo.broome (which
 * tests/io/make-demo writes), or the resource compiled from that text. */
#include "demo.h"

#include "broome-file.h"
#include "demo-blob.h"
#include "demo-resources.h"

BDocument *
b_demo_load (GError **error)
{
  g_autoptr (GBytes) bytes = NULL;
  gsize length;
  /* The build's blob of the loaded scene: a tenth of the instructions of parsing and
   * checking the text, most of a command-line start-up. */
  BDocument *doc = b_demo_blob_read (b_demo_blob_data, b_demo_blob_length);

  if (doc != NULL)
    return doc;
  g_warning ("the built-in demo blob does not read back; loading demo.broome instead");

  /* Through the resource object rather than the global registry: a constructor-registered
   * resource in a static library is dropped by the linker when nothing references it. */
  bytes = g_resource_lookup_data (b_demo_get_resource (), B_DEMO_RESOURCE_PATH,
                                  G_RESOURCE_LOOKUP_FLAGS_NONE, error);
  if (bytes == NULL)
    return NULL;
  const char *data = g_bytes_get_data (bytes, &length);
  return b_broome_load_data ("demo.broome", data, length, NULL, error);
}
