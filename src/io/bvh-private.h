/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The BVH importer's parts (bvh-hierarchy.c, bvh-import.c) and its direct mode for BVH
 * straight to glTF (bvh-gltf.c): each frame written into the glTF writer's binary buffer
 * instead of into tracks, for batch conversion of long captures. */
#pragma once

#include "bvh-scan.h"
#include "io.h"

G_BEGIN_DECLS

typedef struct
{
  double scale;         /* in: multiplies positions, as the export's --scale */
  gboolean mapped;      /* in: the text is a private read-only mapping of a file, whose
                         * pages may be dropped once read (MADV_DONTNEED) */
  const char *released; /* the text before this (page-aligned) has been dropped */
  /* out: */
  GByteArray *bin;  /* room for the float32 times (first, left to the caller), then every
                     * track's values in bone order, rotation before translation */
  gsize *offsets;   /* bone * B_TRACK_N_KINDS + kind: where its values start, or G_MAXSIZE */
  guint capacity;   /* frames laid out */
  guint n_frames;   /* frames read */
  gboolean inexact; /* the glTF writer would write something else: convert through tracks */
} BBvhDirect;

/* The importer's state (bvh-hierarchy.c, bvh-import.c). Channel codes: position axes 0..2,
 * rotation axes 3..5. */
enum
{
  B_BVH_CH_XPOS,
  B_BVH_CH_YPOS,
  B_BVH_CH_ZPOS,
  B_BVH_CH_XROT,
  B_BVH_CH_YROT,
  B_BVH_CH_ZROT,
};

typedef struct
{
  char *name;
  const char *where; /* the ROOT / JOINT / End keyword, for messages */
  int parent;
  gboolean end_site;
  gboolean has_offset;
  gboolean has_channels;
  BVec3 offset;
  guint n_channels;
  guint8 channels[6];
  /* Derived before MOTION: index in the frame of each listed rotation (or -1) and of the X,
   * Y, Z position (or -1), and the axes of the rotations in listed order. */
  int rot_value[3];
  int rot_axis[3];
  int pos_value[3];
  BEulerOrder order;
  BTrack *rotation;    /* borrowed from the clip while filling, or NULL */
  BTrack *translation; /* likewise */
  BQuat previous;      /* last frame's rotation, for sign continuity */
  /* Direct conversion (bvh-private.h): this joint's values in the glTF buffer, or NULL. */
  float *rotation_out;
  float *translation_out;
  BQuat previous_unit; /* last frame's rotation normalized, as the glTF writer compares them */
} BBvhJoint;

typedef struct
{
  BBvhScan s;           /* first: a parser is also its scanner */
  GArray *joints;       /* BBvhJoint */
  GHashTable *names;    /* every joint name given so far (borrowed from joints) */
  GHashTable *suffixes; /* base name -> last suffix used */
  BBvhDirect *direct;   /* frames into a glTF buffer instead of tracks, or NULL */
} BBvhParser;

static inline BBvhJoint *
b_bvh_joint_at (BBvhParser *P, guint i)
{
  return &g_array_index (P->joints, BBvhJoint, i);
}

/* HIERARCHY up to and including the MOTION keyword into P->joints; returns the MOTION token,
 * or NULL with P->s.error set. */
const char *b_bvh_read_hierarchy (BBvhParser *P);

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
