/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internals shared by the glTF writer's files (nodes and containers, animations, skin): the
 * binary buffer with its bufferViews and accessors, and the reader's accessor access. */
#pragma once

#include <cjson/cJSON.h>
#include "io.h"

G_BEGIN_DECLS

/* glTF enums this code writes or reads. */
#define B_GLTF_BYTE 5120
#define B_GLTF_UNSIGNED_BYTE 5121
#define B_GLTF_SHORT 5122
#define B_GLTF_UNSIGNED_SHORT 5123
#define B_GLTF_UNSIGNED_INT 5125
#define B_GLTF_FLOAT 5126
#define B_GLTF_ARRAY_BUFFER 34962
#define B_GLTF_ELEMENT_ARRAY_BUFFER 34963

/* Baked parts (euler segments, squad, anything that cannot be written exactly) are sampled at
 * bake_fps and then refined by halving wherever the chord's midpoint is further than these
 * from what b_sample_clip plays: radians for rotations, and for vectors this fraction of the
 * largest coordinate involved (at least 1 file unit). */
#define B_GLTF_BAKE_ANGLE_TOLERANCE 1e-4
#define B_GLTF_BAKE_VECTOR_TOLERANCE 1e-5

typedef struct
{
  GByteArray *bin;
  cJSON *root; /* the glTF JSON being built */
  cJSON *buffer_views;
  cJSON *accessors;
  const char *what; /* context for messages about non-finite values, e.g. a bone name */
} BGltfWriter;

/* Appends count elements of n_comp doubles (rounded to float32) as a new bufferView (target
 * 0 for none) and accessor; min/max are those of the float32 values. Returns the accessor
 * index, or -1 with an error when a value is not finite as a float32. */
int b_gltf_writer_add_floats (BGltfWriter *w, const double *values, guint count, guint n_comp,
                              int target, GError **error);
/* Integer data: UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT elements of n_comp values. */
int b_gltf_writer_add_uints (BGltfWriter *w, const guint32 *values, guint count, guint n_comp,
                             int component_type, int target, gboolean min_max);
const char *b_gltf_accessor_type_name (guint n_comp);
/* A JSON number that reads back as exactly value (which must be finite). */
cJSON *b_gltf_exact_number (double value);

/* The animations of doc (every clip, or options->clip) into w->root's "animations". Nodes are
 * bone indices. Checks options->cancellable between tracks; progress goes from 0 to 1. */
gboolean b_gltf_export_animations (BGltfWriter *w, const BDocument *doc,
                                   const BExportOptions *options, GError **error);
/* One skin per root (a skin's joints need one common root) and a mesh of octahedral bone
 * shapes on a node of its own; node_base is the index the first new node gets. Appends the
 * new nodes to nodes and their indices to scene_nodes. */
gboolean b_gltf_export_skin (BGltfWriter *w, const BDocument *doc, double scale, cJSON *nodes,
                             cJSON *scene_nodes, GError **error);

/* Rest transform of every bone composed to the root, lengths multiplied by scale. */
void b_gltf_rest_world (const BSkeleton *skeleton, double scale, BMat4 *world);

/* The reader: a parsed glTF and its buffers, loaded on first use. */
typedef struct
{
  const char *path;      /* for messages and external buffers */
  const char *json;      /* the JSON text (inside the GLB for .glb), for line:col */
  gsize json_length;
  cJSON *root;
  const guint8 *glb_bin; /* the GLB's BIN chunk, or NULL */
  gsize glb_bin_length;
  GPtrArray *buffers;    /* GBytes* or NULL, one per buffers[] entry */
  GString *notes;        /* may be NULL */
} BGltfReader;

/* Sets a B_IO_ERROR reading "FILE: POINTER: message" (with the line and column of the
 * pointer's value when they can be found). */
void b_gltf_error (const BGltfReader *r, GError **error, BIoError code, const char *pointer,
                   const char *format, ...) G_GNUC_PRINTF (5, 6);
void b_gltf_note (const BGltfReader *r, const char *format, ...) G_GNUC_PRINTF (2, 3);

/* Component types an accessor may have, as a mask of these bits. */
enum
{
  B_GLTF_ALLOW_FLOAT = 1 << 0,
  B_GLTF_ALLOW_NORMALIZED = 1 << 1, /* normalized BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT */
};

/* Reads accessor index (referenced from ref_pointer) as count * n_comp finite doubles;
 * checks type, component type, bounds in its bufferView and buffer, sparse substitution. */
gboolean b_gltf_read_accessor (BGltfReader *r, int index, const char *ref_pointer, guint n_comp,
                               guint allow, double **values, guint *count, GError **error);
/* An integer member: FALSE with an error when present but not an integer in [min, max], or
 * when absent and required (otherwise *out = fallback). */
gboolean b_gltf_get_int (const BGltfReader *r, const cJSON *obj, const char *pointer,
                         const char *key, gboolean required, gint64 min, gint64 max,
                         gint64 fallback, gint64 *out, GError **error);
/* The document: nodes to bones, animations to clips (gltf-import-anim.c). */
BDocument *b_gltf_build_document (BGltfReader *r, GError **error);

/* Added for the direct BVH -> glTF conversion (bvh-gltf.c). */

/* Like b_gltf_writer_add_floats, for count * n_comp float32 values already in w->bin at
 * offset (a multiple of 4): only the bufferView and accessor are added. */
int b_gltf_writer_add_floats_at (BGltfWriter *w, gsize offset, guint count, guint n_comp,
                                 int target, GError **error);
/* A clip's animation already in the writer's buffer, laid out as b_gltf_export_animations
 * lays out a clip whose tracks are all keyed at the same times and all written LINEAR: the
 * shared times first, then each track's values, bone by bone, rotation before translation. */
typedef struct
{
  guint n_keys;
  gsize times_offset;   /* n_keys float32 times, strictly ascending */
  const gsize *offsets; /* bone * B_TRACK_N_KINDS + kind: the values (float32 x, y, z, w unit
                         * quaternions or x, y, z), or G_MAXSIZE for no track; rotation and
                         * translation only */
} BGltfDirect;
/* The animation of the document's single clip from direct, as b_gltf_export_animations
 * would write it from that clip's tracks. */
gboolean b_gltf_export_direct_animation (BGltfWriter *w, const BDocument *doc,
                                         const BGltfDirect *direct, GError **error);
/* b_gltf_save of doc (one clip, its tracks ignored) with that clip's animation from direct
 * in bin (which the writer appends to, e.g. for the skin). */
gboolean b_gltf_save_direct (const BDocument *doc, GByteArray *bin, const BGltfDirect *direct,
                             const char *path, BFormat format, const BExportOptions *options,
                             GError **error);

G_END_DECLS
