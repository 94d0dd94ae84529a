/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bone commands: add, remove, rename, reparent, rest pose and display order, each restoring
 * exactly what it changed. */
#include "config.h"

#include <math.h>
#include <string.h>

#include <glib/gi18n-lib.h>

#include "command.h"

static gboolean
bone_exists (const BDocument *doc, guint bone)
{
  return bone < b_skeleton_n_bones (doc->skeleton);
}

/* Unique among the bones other than except (G_MAXUINT: all of them), and non-empty. */
static gboolean
bone_name_free (const BDocument *doc, const char *name, guint except)
{
  if (name == NULL || *name == '\0' || !g_utf8_validate (name, -1, NULL))
    return FALSE;
  int found = b_skeleton_find (doc->skeleton, name);
  return found < 0 || (guint) found == except;
}

static gboolean
finite_vec3 (BVec3 v)
{
  return isfinite (v.x) && isfinite (v.y) && isfinite (v.z);
}

static gboolean
finite_quat (BQuat q)
{
  return isfinite (q.x) && isfinite (q.y) && isfinite (q.z) && isfinite (q.w);
}

/* Merging the swap commands below: self already holds the oldest value and the document the
 * newest, so absorbing next only needs the same target. */
#define SAME_BONE_MERGE(Type)                                                                      \
  static gboolean Type##_merge (BCommand *self, BCommand *next)                                    \
  {                                                                                                \
    return ((Type *) self)->bone == ((Type *) next)->bone;                                         \
  }

/* add_bone */

typedef struct
{
  BCommand parent;
  BBone bone; /* name owned */
  guint index;
  guint applied_index;
} AddBone;

static void
add_bone_apply (BCommand *self, BDocument *doc)
{
  AddBone *cmd = (AddBone *) self;

  cmd->applied_index = cmd->index == G_MAXUINT ? b_skeleton_n_bones (doc->skeleton) : cmd->index;
  b_document_insert_bone (doc, cmd->applied_index, &cmd->bone);
}

static void
add_bone_revert (BCommand *self, BDocument *doc)
{
  AddBone *cmd = (AddBone *) self;

  /* The new bone has no children yet (nothing can point at it), so removing it shifts every
   * index and parent back to where it was. */
  g_return_if_fail (bone_exists (doc, cmd->applied_index));
  b_document_remove_bone (doc, cmd->applied_index);
}

static void
add_bone_finalize (BCommand *self)
{
  g_free (((AddBone *) self)->bone.name);
}

static gboolean
add_bone_check (BCommand *self, const BDocument *doc)
{
  AddBone *cmd = (AddBone *) self;
  guint n = b_skeleton_n_bones (doc->skeleton);
  guint index = cmd->index == G_MAXUINT ? n : cmd->index;

  return index <= n && cmd->bone.parent >= -1 && cmd->bone.parent <= (int) n
         && cmd->bone.parent != (int) index && bone_name_free (doc, cmd->bone.name, G_MAXUINT);
}

static const BCommandClass add_bone_class = {
  .apply = add_bone_apply,
  .revert = add_bone_revert,
  .finalize = add_bone_finalize,
  .check = add_bone_check,
};

BCommand *
b_command_add_bone (const BBone *bone, guint index)
{
  g_return_val_if_fail (bone != NULL, NULL);
  g_return_val_if_fail (bone->name != NULL, NULL);
  g_return_val_if_fail (b_euler_order_is_valid (bone->order), NULL);
  g_return_val_if_fail (finite_vec3 (bone->rest_translation), NULL);
  g_return_val_if_fail (finite_quat (bone->rest_rotation), NULL);
  g_return_val_if_fail (finite_vec3 (bone->rest_scale), NULL);

  AddBone *cmd = (AddBone *) b_command_alloc (&add_bone_class, sizeof (AddBone), _ ("Add Bone"),
                                              B_CHANGE_SKELETON | B_CHANGE_KEYS);
  cmd->bone = *bone;
  cmd->bone.name = g_strdup (bone->name);
  cmd->index = index;
  return &cmd->parent;
}

/* remove_bone */

typedef struct
{
  BCommand parent;
  guint index;
  /* While applied: everything revert puts back. */
  gboolean applied;
  BBone bone;       /* name owned */
  GArray *children; /* guint: indices of the bone's children before removal */
  GArray *tracks;   /* BBoneTracks, one per clip, owned */
} RemoveBone;

static void
remove_bone_clear (RemoveBone *cmd)
{
  g_clear_pointer (&cmd->bone.name, g_free);
  if (cmd->children)
    g_array_set_size (cmd->children, 0);
  if (cmd->tracks)
    {
      for (guint c = 0; c < cmd->tracks->len; c++)
        for (guint k = 0; k < B_TRACK_N_KINDS; k++)
          g_clear_pointer (&g_array_index (cmd->tracks, BBoneTracks, c).tracks[k], b_track_free);
      g_array_set_size (cmd->tracks, 0);
    }
  cmd->applied = FALSE;
}

static void
remove_bone_apply (BCommand *self, BDocument *doc)
{
  RemoveBone *cmd = (RemoveBone *) self;
  BSkeleton *s = doc->skeleton;
  guint n = b_skeleton_n_bones (s);

  g_return_if_fail (!cmd->applied);
  g_return_if_fail (cmd->index < n);

  cmd->bone = *b_skeleton_bone (s, cmd->index);
  cmd->bone.name = g_strdup (cmd->bone.name);
  for (guint i = 0; i < n; i++)
    if (b_skeleton_bone (s, i)->parent == (int) cmd->index)
      g_array_append_val (cmd->children, i);
  g_array_set_size (cmd->tracks, doc->clips->len);
  for (guint c = 0; c < doc->clips->len; c++)
    b_clip_steal_bone (b_document_clip (doc, c), cmd->index,
                       &g_array_index (cmd->tracks, BBoneTracks, c));
  b_skeleton_remove_bone (s, cmd->index);
  cmd->applied = TRUE;
}

static void
remove_bone_revert (BCommand *self, BDocument *doc)
{
  RemoveBone *cmd = (RemoveBone *) self;
  BSkeleton *s = doc->skeleton;

  g_return_if_fail (cmd->applied);
  g_return_if_fail (cmd->tracks->len == doc->clips->len);
  g_return_if_fail (cmd->index <= b_skeleton_n_bones (s));

  /* bone.parent was counted before the removal, which is after this insertion. */
  b_skeleton_insert_bone (s, cmd->index, &cmd->bone);
  for (guint c = 0; c < doc->clips->len; c++)
    {
      BBoneTracks *bt = &g_array_index (cmd->tracks, BBoneTracks, c);
      b_clip_insert_bone (b_document_clip (doc, c), cmd->index, bt);
      memset (bt, 0, sizeof *bt);
    }
  /* The children had taken the bone's parent; the insertion put every other index back. */
  for (guint i = 0; i < cmd->children->len; i++)
    b_skeleton_bone (s, g_array_index (cmd->children, guint, i))->parent = (int) cmd->index;
  b_skeleton_update_order (s);
  remove_bone_clear (cmd);
}

static void
remove_bone_finalize (BCommand *self)
{
  RemoveBone *cmd = (RemoveBone *) self;

  remove_bone_clear (cmd);
  g_array_unref (cmd->children);
  g_array_unref (cmd->tracks);
}

static gboolean
remove_bone_check (BCommand *self, const BDocument *doc)
{
  return bone_exists (doc, ((RemoveBone *) self)->index);
}

static const BCommandClass remove_bone_class = {
  .apply = remove_bone_apply,
  .revert = remove_bone_revert,
  .finalize = remove_bone_finalize,
  .check = remove_bone_check,
};

BCommand *
b_command_remove_bone (guint bone)
{
  RemoveBone *cmd
      = (RemoveBone *) b_command_alloc (&remove_bone_class, sizeof (RemoveBone), _ ("Remove Bone"),
                                        B_CHANGE_SKELETON | B_CHANGE_KEYS);
  cmd->index = bone;
  cmd->children = g_array_new (FALSE, FALSE, sizeof (guint));
  cmd->tracks = g_array_new (FALSE, TRUE, sizeof (BBoneTracks));
  return &cmd->parent;
}

/* rename_bone */

typedef struct
{
  BCommand parent;
  guint bone;
  char *name; /* the new name before apply, the old one after */
} RenameBone;

static void
rename_bone_swap (BCommand *self, BDocument *doc)
{
  RenameBone *cmd = (RenameBone *) self;

  g_return_if_fail (bone_exists (doc, cmd->bone));
  BBone *bone = b_skeleton_bone (doc->skeleton, cmd->bone);
  char *old = bone->name;
  bone->name = cmd->name;
  cmd->name = old;
}

SAME_BONE_MERGE (RenameBone)

static void
rename_bone_finalize (BCommand *self)
{
  g_free (((RenameBone *) self)->name);
}

static gboolean
rename_bone_check (BCommand *self, const BDocument *doc)
{
  RenameBone *cmd = (RenameBone *) self;
  return bone_exists (doc, cmd->bone) && bone_name_free (doc, cmd->name, cmd->bone);
}

static const BCommandClass rename_bone_class = {
  .apply = rename_bone_swap,
  .revert = rename_bone_swap,
  .merge = RenameBone_merge,
  .finalize = rename_bone_finalize,
  .check = rename_bone_check,
};

BCommand *
b_command_rename_bone (guint bone, const char *name)
{
  g_return_val_if_fail (name != NULL, NULL);

  RenameBone *cmd = (RenameBone *) b_command_alloc (&rename_bone_class, sizeof (RenameBone),
                                                    _ ("Rename Bone"), B_CHANGE_SKELETON);
  cmd->bone = bone;
  cmd->name = g_strdup (name);
  return &cmd->parent;
}

/* reparent_bone */

typedef struct
{
  BCommand parent;
  guint bone;
  int new_parent; /* the new parent before apply, the old one after */
} ReparentBone;

static void
reparent_bone_swap (BCommand *self, BDocument *doc)
{
  ReparentBone *cmd = (ReparentBone *) self;

  g_return_if_fail (bone_exists (doc, cmd->bone));
  int old = b_skeleton_bone (doc->skeleton, cmd->bone)->parent;
  if (b_skeleton_set_parent (doc->skeleton, cmd->bone, cmd->new_parent))
    cmd->new_parent = old;
}

SAME_BONE_MERGE (ReparentBone)

static gboolean
reparent_bone_check (BCommand *self, const BDocument *doc)
{
  ReparentBone *cmd = (ReparentBone *) self;
  const BSkeleton *s = doc->skeleton;
  int p = cmd->new_parent;

  if (!bone_exists (doc, cmd->bone) || p < -1 || p >= (int) b_skeleton_n_bones (s))
    return FALSE;
  return p < 0 || (p != (int) cmd->bone && !b_skeleton_is_ancestor (s, cmd->bone, (guint) p));
}

static const BCommandClass reparent_bone_class = {
  .apply = reparent_bone_swap,
  .revert = reparent_bone_swap,
  .merge = ReparentBone_merge,
  .check = reparent_bone_check,
};

BCommand *
b_command_reparent_bone (guint bone, int parent)
{
  g_return_val_if_fail (parent >= -1, NULL);

  ReparentBone *cmd = (ReparentBone *) b_command_alloc (&reparent_bone_class, sizeof (ReparentBone),
                                                        _ ("Reparent Bone"), B_CHANGE_SKELETON);
  cmd->bone = bone;
  cmd->new_parent = parent;
  return &cmd->parent;
}

/* set_rest */

typedef struct
{
  BCommand parent;
  guint bone;
  BVec3 translation; /* new before apply, old after */
  BQuat rotation;
} SetRest;

static void
set_rest_swap (BCommand *self, BDocument *doc)
{
  SetRest *cmd = (SetRest *) self;

  g_return_if_fail (bone_exists (doc, cmd->bone));
  BBone *bone = b_skeleton_bone (doc->skeleton, cmd->bone);
  BVec3 t = bone->rest_translation;
  BQuat r = bone->rest_rotation;
  bone->rest_translation = cmd->translation;
  bone->rest_rotation = cmd->rotation;
  cmd->translation = t;
  cmd->rotation = r;
}

SAME_BONE_MERGE (SetRest)

static gboolean
set_rest_check (BCommand *self, const BDocument *doc)
{
  return bone_exists (doc, ((SetRest *) self)->bone);
}

static const BCommandClass set_rest_class = {
  .apply = set_rest_swap,
  .revert = set_rest_swap,
  .merge = SetRest_merge,
  .check = set_rest_check,
};

BCommand *
b_command_set_rest (guint bone, BVec3 rest_translation, BQuat rest_rotation)
{
  g_return_val_if_fail (finite_vec3 (rest_translation), NULL);
  g_return_val_if_fail (finite_quat (rest_rotation), NULL);
  g_return_val_if_fail (b_quat_dot (rest_rotation, rest_rotation) > 0, NULL);

  SetRest *cmd = (SetRest *) b_command_alloc (&set_rest_class, sizeof (SetRest),
                                              _ ("Set Rest Pose"), B_CHANGE_SKELETON);
  cmd->bone = bone;
  cmd->translation = rest_translation;
  cmd->rotation = b_quat_normalize (rest_rotation);
  return &cmd->parent;
}

/* set_bone_order */

typedef struct
{
  BCommand parent;
  guint bone;
  BEulerOrder order; /* new before apply, old after */
} SetBoneOrder;

static void
set_bone_order_swap (BCommand *self, BDocument *doc)
{
  SetBoneOrder *cmd = (SetBoneOrder *) self;

  g_return_if_fail (bone_exists (doc, cmd->bone));
  BBone *bone = b_skeleton_bone (doc->skeleton, cmd->bone);
  BEulerOrder old = bone->order;
  bone->order = cmd->order;
  cmd->order = old;
}

SAME_BONE_MERGE (SetBoneOrder)

static gboolean
set_bone_order_check (BCommand *self, const BDocument *doc)
{
  return bone_exists (doc, ((SetBoneOrder *) self)->bone);
}

static const BCommandClass set_bone_order_class = {
  .apply = set_bone_order_swap,
  .revert = set_bone_order_swap,
  .merge = SetBoneOrder_merge,
  .check = set_bone_order_check,
};

BCommand *
b_command_set_bone_order (guint bone, BEulerOrder order)
{
  g_return_val_if_fail (b_euler_order_is_valid (order), NULL);

  SetBoneOrder *cmd = (SetBoneOrder *) b_command_alloc (
      &set_bone_order_class, sizeof (SetBoneOrder), _ ("Change Rotation Order"),
      B_CHANGE_SKELETON | B_CHANGE_KEYS);
  cmd->bone = bone;
  cmd->order = order;
  return &cmd->parent;
}
