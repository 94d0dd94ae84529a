/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A second, independent reading of glTF animation data for the tests: its own GLB and
 * accessor decoding and the spec's interpolation (glTF 2.0, Appendix C), sharing no code with
 * src/io or the sampler in src/core. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

typedef struct _RefGltf RefGltf;

/* A .glb or .gltf (data URIs or files beside it); NULL with a message on anything unusual. */
RefGltf *ref_gltf_load (const char *path, char **message);
void ref_gltf_free (RefGltf *g);

int ref_gltf_n_nodes (const RefGltf *g);
const char *ref_gltf_node_name (const RefGltf *g, int node); /* NULL when unnamed */
int ref_gltf_n_animations (const RefGltf *g);
/* Every input time of the animation's samplers, sorted, duplicates removed. */
GArray *ref_gltf_times (const RefGltf *g, int anim);
/* TRUE when the animation has a channel for this node and path ("translation", ...). */
gboolean ref_gltf_animates (const RefGltf *g, int anim, int node, const char *path);
/* The node's local transform at time t of the animation (its own TRS where not animated):
 * translation t[3], rotation q[4] (x, y, z, w), scale s[3]. */
void ref_gltf_evaluate (const RefGltf *g, int anim, int node, double time, double *t, double *q,
                        double *s);
/* Sampler interpolations of the animation's channels, e.g. "LINEAR", for the export tests:
 * the interpolation of the channel for node and path, or NULL. */
const char *ref_gltf_interpolation (const RefGltf *g, int anim, int node, const char *path);
/* Number of keys of that channel's sampler (0 when none). */
guint ref_gltf_n_keys (const RefGltf *g, int anim, int node, const char *path);
/* Skins: their joint nodes and inverse bind matrices (column-major, 16 per joint). */
int ref_gltf_n_skins (const RefGltf *g);
GArray *ref_gltf_skin_joints (const RefGltf *g, int skin); /* int */
const double *ref_gltf_skin_ibm (const RefGltf *g, int skin);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (RefGltf, ref_gltf_free)

G_END_DECLS
