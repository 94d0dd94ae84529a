/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading the built-in demo scene from the resource compiled from data/demo.broome (which
 * tests/io/make-demo writes). */
#include "demo.h"

#include "broome-file.h"
#include "demo-resources.h"

BDocument *
b_demo_load (GError **error)
{
  g_autoptr (GBytes) bytes = NULL;
  gsize length;

  /* Through the resource object rather than the global registry: a constructor-registered
   * resource in a static library is dropped by the linker when nothing references it. */
  bytes = g_resource_lookup_data (b_demo_get_resource (), B_DEMO_RESOURCE_PATH,
                                  G_RESOURCE_LOOKUP_FLAGS_NONE, error);
  if (bytes == NULL)
    return NULL;
  const char *data = g_bytes_get_data (bytes, &length);
  return b_broome_load_data ("demo.broome", data, length, NULL, error);
}
