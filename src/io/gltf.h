/* SPDX-License-Identifier: GPL-3.0-or-later */
/* glTF 2.0: import of node hierarchies and animations from .gltf (data URIs or external
 * buffers) and .glb; export as .gltf (embedded or with a .bin) and .glb. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* Nodes become bones (mesh, camera and light nodes that nothing animated or skinned needs are
 * dropped), animations clips with keys at the sampler times: LINEAR -> slerp, STEP -> hold,
 * CUBICSPLINE -> cubic with the file's tangents (per second). A file without animations gets
 * one empty clip "rest". Errors read FILE:LINE:COL: JSON-POINTER: message (FILE: GLB ...: for
 * the binary container). */
BDocument *b_gltf_load_data (const char *path, const char *data, gsize length, GError **error);
/* Writes path (and path's .bin when options->gltf_separate_bin) atomically. Each track is one
 * sampler: STEP for holds, LINEAR for slerp (multi-turn segments cut into pieces of at most
 * 90 deg), CUBICSPLINE for cubic segments glTF represents exactly (explicit tangents, vector
 * Catmull-Rom); anything else is baked at options->bake_fps and refined by halving until the
 * chord's midpoint is within B_GLTF_BAKE_ANGLE_TOLERANCE (1e-4 rad) of b_sample_clip, or
 * B_GLTF_BAKE_VECTOR_TOLERANCE relative for vectors (gltf-private.h). Values that are not
 * finite float32 are refused; cancelling (options->cancellable) leaves no file. */
gboolean b_gltf_save (const BDocument *doc, const char *path, BFormat format,
                      const BExportOptions *options, GError **error);

/* Added for the importer's notes (ignored morph-target channels, dropped mesh-only nodes, ...):
 * like b_gltf_load_data, and when notes is not NULL appends one "FILE: note" line per note. */
BDocument *b_gltf_load_data_with_notes (const char *path, const char *data, gsize length,
                                        GString *notes, GError **error);

G_END_DECLS
