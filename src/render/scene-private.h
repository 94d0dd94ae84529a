/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internals the scene's files share: the per-frame hierarchy lists and shape helpers. */
#pragma once

#include "scene.h"

G_BEGIN_DECLS

/* Children lists as arrays, built once per frame from the parents, so every bone finds its
 * children in O(children) instead of scanning the skeleton. */
typedef struct
{
  guint n;
  int *first_child;  /* n */
  int *next_sibling; /* n */
} BSceneTopo;

void b_scene_topo_init (BSceneTopo *topo, const BSkeleton *skeleton);
void b_scene_topo_clear (BSceneTopo *topo);

/* Joint of a bone from a world-matrix array. */
BVec3 b_scene_joint (const BMat4 *world, guint bone);
/* The tails of a bone's shapes (one per child away from the joint, else the leaf tail);
 * calls emit for each and returns how many. */
typedef void (*BSceneTailFunc) (BVec3 head, BVec3 tail, gpointer data);
guint b_scene_tails (const BSkeleton *skeleton, const BSceneTopo *topo, const BMat4 *world,
                     guint bone, BSceneTailFunc emit, gpointer data);
/* Length of a bone's main shape (joint to first tail). */
double b_scene_bone_length (const BSkeleton *skeleton, const BSceneTopo *topo,
                            const BMat4 *world, guint bone);

/* Adds the octahedra of every bone with mask[bone] (all when mask is NULL). */
void b_scene_add_bones (BScene *scene, const BSkeleton *skeleton, const BSceneTopo *topo,
                        const BMat4 *world, const guint8 *mask, BSceneLayer layer, BColor color);
void b_scene_add_line (BScene *scene, BVec3 a, BVec3 b, BColor color, float width,
                       BSceneLayer layer, gboolean on_top);

/* scene-onion.c */
/* Sorted, de-duplicated key times of the selected bone's tracks, or of the whole clip when
 * there is no selection or the bone has no keys. */
GArray *b_scene_key_times (const BClip *clip, int bone);
/* The same, kept in the scene while the tracks it reads are the same objects with the same
 * serials; a new reference. */
GArray *b_scene_key_times_cached (BScene *scene, const BClip *clip, int bone);
void b_scene_build_onion (BScene *scene, const BSceneInput *input, const BSceneTopo *topo,
                          const guint8 *mask, const GArray *key_times);
void b_scene_build_trail (BScene *scene, const BSceneInput *input, const BSceneTopo *topo,
                          const GArray *key_times);

/* scene-compare.c */
void b_scene_build_compare (BScene *scene, const BSceneInput *input, const BSceneTopo *topo);
void b_scene_build_gimbal (BScene *scene, const BSceneInput *input, const BSceneTopo *topo);

/* Makes sure the scratch pose and cursor fit n bones. */
void b_scene_ensure_scratch (BScene *scene, guint n_bones);

G_END_DECLS
