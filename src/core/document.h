/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The animation document: one skeleton and its clips. It is changed only through commands
 * (command.h) once it is shown in the editor; loaders build a new one and swap it in. */
#pragma once

#include "clip.h"
#include "skeleton.h"

G_BEGIN_DECLS

typedef struct
{
  BSkeleton *skeleton;
  GPtrArray *clips; /* BClip*, owned; at least one in a valid document */
} BDocument;

BDocument *b_document_new (void); /* empty skeleton, no clips */
BDocument *b_document_copy (const BDocument *doc);
void b_document_free (BDocument *doc);
static inline guint
b_document_n_clips (const BDocument *doc)
{
  return doc->clips->len;
}
static inline BClip *
b_document_clip (const BDocument *doc, guint i)
{
  return g_ptr_array_index (doc->clips, i);
}
int b_document_find_clip (const BDocument *doc, const char *name);
/* Adds a bone to the skeleton and empty tracks to every clip; returns its index. */
guint b_document_add_bone (BDocument *doc, const char *name, int parent, BVec3 rest_translation,
                           BQuat rest_rotation, BEulerOrder order);
/* b_skeleton_insert_bone (bone->parent counted after the insertion) and empty tracks at
 * index in every clip. */
void b_document_insert_bone (BDocument *doc, guint index, const BBone *bone);
/* Removes a bone from the skeleton (its children take its parent) and its tracks from every
 * clip. */
void b_document_remove_bone (BDocument *doc, guint index);
/* Takes ownership of clip (which must have one BBoneTracks per bone). */
void b_document_add_clip (BDocument *doc, BClip *clip);
/* Skeleton and every clip valid, clip names unique and non-empty, at least one clip. The
 * message (allocated) says what and where (b_skeleton_validate, b_clip_validate_bones). */
gboolean b_document_validate (const BDocument *doc, char **message);
/* Structural equality, bitwise on doubles (for round-trip tests and fuzzers): skeletons
 * (b_skeleton_equal) and clips in order (b_clip_equal, b_track_equal). */
gboolean b_document_equal (const BDocument *a, const BDocument *b);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BDocument, b_document_free)

G_END_DECLS
