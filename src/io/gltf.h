/* SPDX-License-Identifier: GPL-3.0-or-later */
/* glTF 2.0: import of node hierarchies and animations from .gltf (data URIs or external
 * buffers) and .glb; export as .gltf (embedded or with a .bin) and .glb. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

BDocument *b_gltf_load_data (const char *path, const char *data, gsize length, GError **error);
/* Writes path (and path's .bin when options->gltf_separate_bin) atomically. */
gboolean b_gltf_save (const BDocument *doc, const char *path, BFormat format,
                      const BExportOptions *options, GError **error);

/* Added for the importer's notes (ignored morph-target channels, dropped mesh-only nodes, ...):
 * like b_gltf_load_data, and when notes is not NULL appends one "FILE: note" line per note. */
BDocument *b_gltf_load_data_with_notes (const char *path, const char *data, gsize length,
                                        GString *notes, GError **error);

G_END_DECLS
