/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The undo stack: applies commands to a document, undoes and redoes them, groups several into
 * one step, merges where commands allow, and remembers which state was saved. It knows nothing
 * of GTK; it reports through a small table of callbacks. */
#pragma once

#include "command.h"

G_BEGIN_DECLS

typedef struct
{
  /* After any apply, undo or redo: what in the document changed. */
  void (*changed) (gpointer user_data, BChange changes);
  /* can_undo, can_redo, labels or the modified state may have changed. */
  void (*state_changed) (gpointer user_data);
} BUndoCallbacks;

typedef struct _BUndoStack BUndoStack;

/* doc is borrowed; callbacks may be NULL. */
BUndoStack *b_undo_stack_new (BDocument *doc, const BUndoCallbacks *callbacks, gpointer user_data);
void b_undo_stack_free (BUndoStack *stack);
BDocument *b_undo_stack_get_document (BUndoStack *stack);
/* Points the stack at another document and forgets all history, an open group too (a file
 * was opened); the new state counts as saved. Reports changed (everything) and
 * state_changed. */
void b_undo_stack_reset (BUndoStack *stack, BDocument *doc);

/* Applies cmd (takes ownership) and records it; merges it into the previous step when both
 * have the same non-zero merge tag and class, the class's merge accepts, and nothing was
 * undone, redone or saved in between. Pushing drops the redo history. A command whose check
 * fails (b_command_check) is freed, not applied, with a critical: ask first when the user
 * can cause it. */
void b_undo_stack_push (BUndoStack *stack, BCommand *cmd);
/* Groups nest; the outermost begin/end pair becomes one undo step with its label (NULL: its
 * first command's). Commands apply (and report changed) as they are pushed. An empty group
 * records nothing. A group merges into the previous step when that step has as many commands,
 * pairwise of one class, all with one non-zero tag (a multi-key drag), under the same
 * conditions as push. Undo and redo are refused while a group is open; is_modified is TRUE
 * as soon as an open group has changed the document. */
void b_undo_stack_begin_group (BUndoStack *stack, const char *label);
void b_undo_stack_end_group (BUndoStack *stack);

gboolean b_undo_stack_can_undo (BUndoStack *stack);
gboolean b_undo_stack_can_redo (BUndoStack *stack);
gboolean b_undo_stack_undo (BUndoStack *stack);
gboolean b_undo_stack_redo (BUndoStack *stack);
/* Label of the step undo/redo would take, or NULL. */
const char *b_undo_stack_undo_label (BUndoStack *stack);
const char *b_undo_stack_redo_label (BUndoStack *stack);

void b_undo_stack_mark_saved (BUndoStack *stack);
/* TRUE when the document differs from the last saved (or reset) state. */
gboolean b_undo_stack_is_modified (BUndoStack *stack);

/* Added with autosave: no state counts as saved any more, so the document reads as modified
 * until the next mark_saved (a recovered document holds work that was never saved). */
void b_undo_stack_mark_unsaved (BUndoStack *stack);

G_END_DECLS
