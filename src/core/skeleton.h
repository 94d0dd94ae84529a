/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The skeleton: bones with unique names, parents (several roots allowed), a rest pose and the
 * Euler order each bone's dialog shows. Bones are addressed by index; parents need not come
 * before their children, the skeleton keeps a parents-first evaluation order. */
#pragma once

#include "euler.h"

G_BEGIN_DECLS

typedef struct
{
  char *name;
  int parent;             /* index of the parent bone, -1 for a root */
  BVec3 rest_translation; /* offset from the parent's joint, in the parent's frame */
  BQuat rest_rotation;
  BVec3 rest_scale;
  BEulerOrder order; /* display order for this bone's Euler fields */
} BBone;

typedef struct
{
  GArray *bones;      /* BBone */
  GArray *eval_order; /* guint: bone indices, every parent before its children */
} BSkeleton;

BSkeleton *b_skeleton_new (void);
BSkeleton *b_skeleton_copy (const BSkeleton *skeleton);
void b_skeleton_free (BSkeleton *skeleton);
static inline guint
b_skeleton_n_bones (const BSkeleton *s)
{
  return s->bones->len;
}
static inline BBone *
b_skeleton_bone (const BSkeleton *s, guint i)
{
  return &g_array_index (s->bones, BBone, i);
}
/* A bone with identity rest rotation, unit scale; the name is copied. Returns its index.
 * The caller checks the name is unique and the parent exists (b_skeleton_validate). */
guint b_skeleton_add_bone (BSkeleton *s, const char *name, int parent, BVec3 rest_translation,
                           BQuat rest_rotation, BEulerOrder order);
/* Inserts a copy of bone at index (shifting later indices and parent references). bone->parent
 * is an index after the insertion, so the bone removed from index comes back as it was. */
void b_skeleton_insert_bone (BSkeleton *s, guint index, const BBone *bone);
/* Removes the bone; its children take its parent. Later indices shift down by one. */
void b_skeleton_remove_bone (BSkeleton *s, guint index);
void b_skeleton_set_name (BSkeleton *s, guint index, const char *name);
/* FALSE if that would make a cycle (parent is index or one of its descendants). */
gboolean b_skeleton_set_parent (BSkeleton *s, guint index, int parent);
int b_skeleton_find (const BSkeleton *s, const char *name);
gboolean b_skeleton_is_ancestor (const BSkeleton *s, guint ancestor, guint bone);
/* Children of a bone in index order (-1: the roots); returns the count, fills up to max. */
guint b_skeleton_children (const BSkeleton *s, int bone, guint *out, guint max);
/* Recomputes eval_order; call after changing parents directly. */
void b_skeleton_update_order (BSkeleton *s);
/* Duplicate or empty names, missing parents, cycles, non-finite rest values, bad orders. The
 * message (allocated) names the bone, e.g. "bone 3 (\"hand.L\"): parent 12 does not exist". */
gboolean b_skeleton_validate (const BSkeleton *s, char **message);
/* Bones equal field by field, bitwise on doubles (eval_order follows from the parents). */
gboolean b_skeleton_equal (const BSkeleton *a, const BSkeleton *b);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BSkeleton, b_skeleton_free)

G_END_DECLS
