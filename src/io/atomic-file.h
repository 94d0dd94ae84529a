/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Atomic replacement of a file: write a temporary file in the same folder, flush it to disk,
 * rename it over the target. On any failure the old file is untouched and no temporary is
 * left behind. Every writer in Broome goes through here. */
#pragma once

#include <gio/gio.h>

G_BEGIN_DECLS

gboolean b_atomic_write (const char *path, const char *data, gsize length, GError **error);

/* Added with the direct BVH -> glTF conversion: the same, the contents given as n_parts
 * pieces written one after the other (a large buffer need not be copied into one block). */
gboolean b_atomic_write_parts (const char *path, const char *const *parts, const gsize *lengths,
                               guint n_parts, GError **error);

G_END_DECLS
