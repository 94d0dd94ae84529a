/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The track command: one swap of a whole track serves every key edit, undo and redo. */
#include "config.h"

#include <glib/gi18n-lib.h>

#include "command.h"

typedef struct
{
  BCommand parent;
  guint clip;
  guint bone;
  BTrackKind kind;
  BTrack *track; /* the new track before apply, the old one after */
} SetTrack;

static void
set_track_swap (BCommand *self, BDocument *doc)
{
  SetTrack *cmd = (SetTrack *) self;

  g_return_if_fail (cmd->clip < b_document_n_clips (doc));
  cmd->track
      = b_clip_swap_track (b_document_clip (doc, cmd->clip), cmd->bone, cmd->kind, cmd->track);
}

static gboolean
set_track_merge (BCommand *self, BCommand *next)
{
  SetTrack *a = (SetTrack *) self;
  SetTrack *b = (SetTrack *) next;

  if (a->clip != b->clip || a->bone != b->bone || a->kind != b->kind)
    return FALSE;
  /* self holds the oldest track, the document the newest; next's is the one in between. */
  g_clear_pointer (&b->track, b_track_free);
  return TRUE;
}

static void
set_track_finalize (BCommand *self)
{
  g_clear_pointer (&((SetTrack *) self)->track, b_track_free);
}

static gboolean
set_track_check (BCommand *self, const BDocument *doc)
{
  SetTrack *cmd = (SetTrack *) self;

  return cmd->clip < b_document_n_clips (doc)
         && cmd->bone < b_document_clip (doc, cmd->clip)->bones->len;
}

static const BCommandClass set_track_class = {
  .apply = set_track_swap,
  .revert = set_track_swap,
  .merge = set_track_merge,
  .finalize = set_track_finalize,
  .check = set_track_check,
};

BCommand *
b_command_set_track (guint clip, guint bone, BTrackKind kind, BTrack *track, const char *label)
{
  g_return_val_if_fail ((guint) kind < B_TRACK_N_KINDS, NULL);
  g_return_val_if_fail (track != NULL, NULL);
  g_return_val_if_fail (track->kind == kind, NULL);

  SetTrack *cmd = (SetTrack *) b_command_alloc (&set_track_class, sizeof (SetTrack),
                                                label ? label : _ ("Edit Keys"), B_CHANGE_KEYS);
  cmd->clip = clip;
  cmd->bone = bone;
  cmd->kind = kind;
  cmd->track = track;
  return &cmd->parent;
}
