/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Clip commands: add, remove, rename and change duration, key rate and looping. */
#include "config.h"

#include <math.h>

#include <glib/gi18n-lib.h>

#include "command.h"

static gboolean
clip_exists (const BDocument *doc, guint clip)
{
  return clip < b_document_n_clips (doc);
}

/* Unique among the clips other than except (G_MAXUINT: all of them), and non-empty. */
static gboolean
clip_name_free (const BDocument *doc, const char *name, guint except)
{
  if (name == NULL || *name == '\0' || !g_utf8_validate (name, -1, NULL))
    return FALSE;
  int found = b_document_find_clip (doc, name);
  return found < 0 || (guint) found == except;
}

/* add_clip and remove_clip share one shape: a clip that is either in the document at index
 * or held by the command. */
typedef struct
{
  BCommand parent;
  guint index;         /* as asked: G_MAXUINT appends */
  guint applied_index; /* where the clip is while in the document */
  BClip *clip;         /* owned while not in the document */
} MoveClip;

static void
move_clip_in (MoveClip *cmd, BDocument *doc)
{
  g_return_if_fail (cmd->clip != NULL);
  g_return_if_fail (cmd->applied_index <= b_document_n_clips (doc));
  g_return_if_fail (cmd->clip->bones->len == b_skeleton_n_bones (doc->skeleton));

  g_ptr_array_insert (doc->clips, (int) cmd->applied_index, g_steal_pointer (&cmd->clip));
}

static void
move_clip_out (MoveClip *cmd, BDocument *doc)
{
  g_return_if_fail (cmd->clip == NULL);
  g_return_if_fail (clip_exists (doc, cmd->applied_index));

  cmd->clip = g_ptr_array_steal_index (doc->clips, cmd->applied_index);
}

static void
move_clip_finalize (BCommand *self)
{
  g_clear_pointer (&((MoveClip *) self)->clip, b_clip_free);
}

static void
add_clip_apply (BCommand *self, BDocument *doc)
{
  MoveClip *cmd = (MoveClip *) self;

  cmd->applied_index = cmd->index == G_MAXUINT ? b_document_n_clips (doc) : cmd->index;
  move_clip_in (cmd, doc);
}

static void
add_clip_revert (BCommand *self, BDocument *doc)
{
  move_clip_out ((MoveClip *) self, doc);
}

static gboolean
add_clip_check (BCommand *self, const BDocument *doc)
{
  MoveClip *cmd = (MoveClip *) self;
  guint n = b_document_n_clips (doc);

  return cmd->clip != NULL && (cmd->index == G_MAXUINT || cmd->index <= n)
         && clip_name_free (doc, cmd->clip->name, G_MAXUINT)
         && b_clip_validate_bones (cmd->clip, doc->skeleton, 0, NULL);
}

static const BCommandClass add_clip_class = {
  .apply = add_clip_apply,
  .revert = add_clip_revert,
  .finalize = move_clip_finalize,
  .check = add_clip_check,
};

BCommand *
b_command_add_clip (BClip *clip, guint index)
{
  g_return_val_if_fail (clip != NULL, NULL);

  MoveClip *cmd = (MoveClip *) b_command_alloc (&add_clip_class, sizeof (MoveClip), _ ("Add Clip"),
                                                B_CHANGE_CLIPS | B_CHANGE_KEYS);
  cmd->index = index;
  cmd->clip = clip;
  return &cmd->parent;
}

static void
remove_clip_apply (BCommand *self, BDocument *doc)
{
  move_clip_out ((MoveClip *) self, doc);
}

static void
remove_clip_revert (BCommand *self, BDocument *doc)
{
  move_clip_in ((MoveClip *) self, doc);
}

static gboolean
remove_clip_check (BCommand *self, const BDocument *doc)
{
  /* A document always keeps one clip to show and sample. */
  return clip_exists (doc, ((MoveClip *) self)->index) && b_document_n_clips (doc) > 1;
}

static const BCommandClass remove_clip_class = {
  .apply = remove_clip_apply,
  .revert = remove_clip_revert,
  .finalize = move_clip_finalize,
  .check = remove_clip_check,
};

BCommand *
b_command_remove_clip (guint clip)
{
  MoveClip *cmd = (MoveClip *) b_command_alloc (&remove_clip_class, sizeof (MoveClip),
                                                _ ("Remove Clip"), B_CHANGE_CLIPS | B_CHANGE_KEYS);
  cmd->index = clip;
  cmd->applied_index = clip;
  return &cmd->parent;
}

/* rename_clip */

typedef struct
{
  BCommand parent;
  guint clip;
  char *name; /* new before apply, old after */
} RenameClip;

static void
rename_clip_swap (BCommand *self, BDocument *doc)
{
  RenameClip *cmd = (RenameClip *) self;

  g_return_if_fail (clip_exists (doc, cmd->clip));
  BClip *clip = b_document_clip (doc, cmd->clip);
  char *old = clip->name;
  clip->name = cmd->name;
  cmd->name = old;
}

static gboolean
rename_clip_merge (BCommand *self, BCommand *next)
{
  return ((RenameClip *) self)->clip == ((RenameClip *) next)->clip;
}

static void
rename_clip_finalize (BCommand *self)
{
  g_free (((RenameClip *) self)->name);
}

static gboolean
rename_clip_check (BCommand *self, const BDocument *doc)
{
  RenameClip *cmd = (RenameClip *) self;
  return clip_exists (doc, cmd->clip) && clip_name_free (doc, cmd->name, cmd->clip);
}

static const BCommandClass rename_clip_class = {
  .apply = rename_clip_swap,
  .revert = rename_clip_swap,
  .merge = rename_clip_merge,
  .finalize = rename_clip_finalize,
  .check = rename_clip_check,
};

BCommand *
b_command_rename_clip (guint clip, const char *name)
{
  g_return_val_if_fail (name != NULL, NULL);

  RenameClip *cmd = (RenameClip *) b_command_alloc (&rename_clip_class, sizeof (RenameClip),
                                                    _ ("Rename Clip"), B_CHANGE_CLIPS);
  cmd->clip = clip;
  cmd->name = g_strdup (name);
  return &cmd->parent;
}

/* set_clip_props */

typedef struct
{
  BCommand parent;
  guint clip;
  double duration; /* new before apply, old after */
  double key_rate;
  gboolean loop;
} SetClipProps;

static void
set_clip_props_swap (BCommand *self, BDocument *doc)
{
  SetClipProps *cmd = (SetClipProps *) self;

  g_return_if_fail (clip_exists (doc, cmd->clip));
  BClip *clip = b_document_clip (doc, cmd->clip);
  double duration = clip->duration, key_rate = clip->key_rate;
  gboolean loop = clip->loop;
  clip->duration = cmd->duration;
  clip->key_rate = cmd->key_rate;
  clip->loop = cmd->loop;
  cmd->duration = duration;
  cmd->key_rate = key_rate;
  cmd->loop = loop;
}

static gboolean
set_clip_props_merge (BCommand *self, BCommand *next)
{
  return ((SetClipProps *) self)->clip == ((SetClipProps *) next)->clip;
}

static gboolean
set_clip_props_check (BCommand *self, const BDocument *doc)
{
  return clip_exists (doc, ((SetClipProps *) self)->clip);
}

static const BCommandClass set_clip_props_class = {
  .apply = set_clip_props_swap,
  .revert = set_clip_props_swap,
  .merge = set_clip_props_merge,
  .check = set_clip_props_check,
};

BCommand *
b_command_set_clip_props (guint clip, double duration, double key_rate, gboolean loop)
{
  g_return_val_if_fail (isfinite (duration) && duration > 0, NULL);
  g_return_val_if_fail (isfinite (key_rate) && key_rate > 0, NULL);

  SetClipProps *cmd = (SetClipProps *) b_command_alloc (
      &set_clip_props_class, sizeof (SetClipProps), _ ("Change Clip Settings"), B_CHANGE_CLIPS);
  cmd->clip = clip;
  cmd->duration = duration;
  cmd->key_rate = key_rate;
  cmd->loop = loop;
  return &cmd->parent;
}
