/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH straight to glTF (bvh-gltf.c): the importer writing each frame into the glTF writer's
 * binary buffer instead of into tracks, for batch conversion of long captures. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

typedef struct
{
  double scale; /* in: multiplies positions, as the export's --scale */
  /* out: */
  GByteArray *bin;  /* room for the float32 times (first, left to the caller), then every
                     * track's values in bone order, rotation before translation */
  gsize *offsets;   /* bone * B_TRACK_N_KINDS + kind: where its values start, or G_MAXSIZE */
  guint capacity;   /* frames laid out */
  guint n_frames;   /* frames read */
  gboolean inexact; /* the glTF writer would write something else: convert through tracks */
} BBvhDirect;

/* As b_bvh_load_data, but the clip's tracks stay empty and the frames go to direct (whose
 * bin must be NULL; the caller frees bin and offsets, also after a failure). */
BDocument *b_bvh_load_direct (const char *path, const char *data, gsize length, BBvhDirect *direct,
                              GError **error);

/* b_bvh_convert_to_gltf on a BVH text in memory, without its fallback: *used is FALSE (and
 * nothing written, no error set) when the document path must do the conversion instead. */
gboolean b_bvh_convert_direct (const char *path, const char *data, gsize length,
                               const char *out_path, const BExportOptions *options, gboolean *used,
                               GError **error);

G_END_DECLS
