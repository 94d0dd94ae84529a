/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Commands: the only way the document changes once it is open. Each knows how to apply and
 * revert itself (most swap old and new values, so one function serves undo and redo), whether
 * it can absorb the next command (a dragged spin button is one undo step), and its label. */
#pragma once

#include "document.h"

G_BEGIN_DECLS

typedef enum
{
  B_CHANGE_SKELETON = 1 << 0, /* bones added, removed, renamed, reparented; rest pose; order */
  B_CHANGE_CLIPS = 1 << 1,    /* clips added, removed, renamed; duration, key rate, loop */
  B_CHANGE_KEYS = 1 << 2,     /* any track */
} BChange;

typedef struct _BCommand BCommand;

typedef struct
{
  void (*apply) (BCommand *self, BDocument *doc); /* also redo */
  void (*revert) (BCommand *self, BDocument *doc);
  /* Absorb next (already applied) into self so one revert undoes both; FALSE if it cannot.
   * NULL: never merges. */
  gboolean (*merge) (BCommand *self, BCommand *next);
  void (*finalize) (BCommand *self);
  /* Whether the command applies to doc as it is (indices exist, names stay unique, no parent
   * cycle); the undo stack refuses commands that do not. NULL: always. */
  gboolean (*check) (BCommand *self, const BDocument *doc);
} BCommandClass;

struct _BCommand
{
  const BCommandClass *klass;
  char *label;     /* translated, for "Undo <label>" */
  BChange changes; /* what apply/revert touch */
  guint merge_tag; /* 0: never merge; equal non-zero tags of the same class may merge */
};

/* Allocates size bytes (a struct starting with BCommand), zeroed. */
BCommand *b_command_alloc (const BCommandClass *klass, gsize size, const char *label,
                           BChange changes);
void b_command_free (BCommand *cmd);
void b_command_set_merge_tag (BCommand *cmd, guint tag);
/* A fresh non-zero tag, e.g. one per dialog session or per drag. */
guint b_command_new_merge_tag (void);
/* klass->check: FALSE when cmd does not apply to doc (a bad index, a duplicate name, a parent
 * cycle, the last clip removed). Quiet, so the UI can ask before it pushes. */
gboolean b_command_check (BCommand *cmd, const BDocument *doc);
/* Apply and revert directly, without an undo stack (tests, scripted edits). apply must only
 * be called when check passes; revert only right after apply (or redo after revert). */
void b_command_apply (BCommand *cmd, BDocument *doc);
void b_command_revert (BCommand *cmd, BDocument *doc);

/* Tracks: covers inserting, deleting, moving and editing keys, changing interpolation and
 * pasting (several bones: group the commands). Takes ownership of track. label NULL:
 * "Edit Keys". Merges with a later set_track of the same clip, bone and kind. */
BCommand *b_command_set_track (guint clip, guint bone, BTrackKind kind, BTrack *track,
                               const char *label);

/* Bones. add_bone copies bone (its tracks are empty in every clip) and inserts it at index
 * (G_MAXUINT: append); bone->parent counts indices after the insertion. remove_bone gives its
 * children its parent; revert restores the bone at its index, the children's parents and its
 * tracks in every clip. reparent_bone refuses (check) a parent cycle. Names must stay unique
 * and non-empty. set_bone_order also flags B_CHANGE_KEYS: Euler interpolation follows the
 * order. */
BCommand *b_command_add_bone (const BBone *bone, guint index);
BCommand *b_command_remove_bone (guint bone);
BCommand *b_command_rename_bone (guint bone, const char *name);
BCommand *b_command_reparent_bone (guint bone, int parent);
BCommand *b_command_set_rest (guint bone, BVec3 rest_translation, BQuat rest_rotation);
BCommand *b_command_set_bone_order (guint bone, BEulerOrder order);

/* Clips. add_clip takes ownership (index G_MAXUINT: append); the clip must have one
 * BBoneTracks per bone and a unique name. remove_clip refuses to remove the last clip. */
BCommand *b_command_add_clip (BClip *clip, guint index);
BCommand *b_command_remove_clip (guint clip);
BCommand *b_command_rename_clip (guint clip, const char *name);
BCommand *b_command_set_clip_props (guint clip, double duration, double key_rate, gboolean loop);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BCommand, b_command_free)

G_END_DECLS
