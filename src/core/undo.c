/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The undo stack: a list of steps (one command or one group) with a position, a saved
 * marker, grouping and the merge rule. */
#include "undo.h"

#define ALL_CHANGES (B_CHANGE_SKELETON | B_CHANGE_CLIPS | B_CHANGE_KEYS)

typedef struct
{
  char *label;         /* the group's label; NULL: the first command's */
  GPtrArray *commands; /* BCommand*, in the order they were applied */
  BChange changes;
} Step;

struct _BUndoStack
{
  BDocument *doc; /* borrowed */
  BUndoCallbacks callbacks;
  gpointer user_data;

  GPtrArray *steps; /* Step*: [0, position) applied, [position, len) can be redone */
  guint position;
  /* The position whose state was saved; -1 once that state is gone (it was in the redo
   * history when a new command cut it off). */
  gint64 saved;

  guint depth; /* of nested groups */
  Step *group; /* open while depth > 0 */

  /* Merging is only allowed onto the step pushed last; undo, redo, save and reset stop it. */
  gboolean can_merge;
};

static Step *
step_new (const char *label)
{
  Step *step = g_new0 (Step, 1);
  step->label = g_strdup (label);
  step->commands = g_ptr_array_new_with_free_func ((GDestroyNotify) b_command_free);
  return step;
}

static void
step_free (Step *step)
{
  if (step == NULL)
    return;
  g_free (step->label);
  g_ptr_array_unref (step->commands);
  g_free (step);
}

static void
emit_changed (BUndoStack *stack, BChange changes)
{
  if (stack->callbacks.changed && changes)
    stack->callbacks.changed (stack->user_data, changes);
}

static void
emit_state_changed (BUndoStack *stack)
{
  if (stack->callbacks.state_changed)
    stack->callbacks.state_changed (stack->user_data);
}

BUndoStack *
b_undo_stack_new (BDocument *doc, const BUndoCallbacks *callbacks, gpointer user_data)
{
  g_return_val_if_fail (doc != NULL, NULL);

  BUndoStack *stack = g_new0 (BUndoStack, 1);
  stack->doc = doc;
  if (callbacks)
    stack->callbacks = *callbacks;
  stack->user_data = user_data;
  stack->steps = g_ptr_array_new_with_free_func ((GDestroyNotify) step_free);
  return stack;
}

void
b_undo_stack_free (BUndoStack *stack)
{
  if (stack == NULL)
    return;
  g_ptr_array_unref (stack->steps);
  step_free (stack->group);
  g_free (stack);
}

BDocument *
b_undo_stack_get_document (BUndoStack *stack)
{
  g_return_val_if_fail (stack != NULL, NULL);
  return stack->doc;
}

void
b_undo_stack_reset (BUndoStack *stack, BDocument *doc)
{
  g_return_if_fail (stack != NULL);
  g_return_if_fail (doc != NULL);

  g_ptr_array_set_size (stack->steps, 0);
  g_clear_pointer (&stack->group, step_free);
  stack->depth = 0;
  stack->doc = doc;
  stack->position = 0;
  stack->saved = 0;
  stack->can_merge = FALSE;
  emit_changed (stack, ALL_CHANGES);
  emit_state_changed (stack);
}

static gboolean
try_merge (BCommand *self, BCommand *next)
{
  return self->klass == next->klass && self->merge_tag != 0 && self->merge_tag == next->merge_tag
         && self->klass->merge && self->klass->merge (self, next);
}

/* Drops the redo history and appends step as the newest applied one. */
static void
record_step (BUndoStack *stack, Step *step)
{
  if (stack->steps->len > stack->position)
    g_ptr_array_set_size (stack->steps, stack->position);
  if (stack->saved > (gint64) stack->position)
    stack->saved = -1;
  g_ptr_array_add (stack->steps, step);
  stack->position++;
}

/* The step new commands may merge into, or NULL. Never the saved state: merging into it
 * would change what "saved" means. */
static Step *
merge_target (BUndoStack *stack)
{
  if (!stack->can_merge || stack->position == 0 || stack->saved == (gint64) stack->position)
    return NULL;
  return g_ptr_array_index (stack->steps, stack->position - 1);
}

void
b_undo_stack_push (BUndoStack *stack, BCommand *cmd)
{
  g_return_if_fail (stack != NULL);
  g_return_if_fail (cmd != NULL);

  gboolean command_applies = b_command_check (cmd, stack->doc);
  if (!command_applies)
    b_command_free (cmd);
  g_return_if_fail (command_applies);

  BChange changes = cmd->changes;
  cmd->klass->apply (cmd, stack->doc);

  if (stack->depth > 0)
    {
      stack->group->changes |= changes;
      g_ptr_array_add (stack->group->commands, cmd);
      emit_changed (stack, changes);
      return;
    }

  Step *prev = merge_target (stack);
  if (prev && prev->commands->len == 1 && try_merge (g_ptr_array_index (prev->commands, 0), cmd))
    {
      prev->changes |= changes;
      b_command_free (cmd);
    }
  else
    {
      Step *step = step_new (NULL);
      step->changes = changes;
      g_ptr_array_add (step->commands, cmd);
      record_step (stack, step);
    }
  stack->can_merge = TRUE;
  emit_changed (stack, changes);
  emit_state_changed (stack);
}

void
b_undo_stack_begin_group (BUndoStack *stack, const char *label)
{
  g_return_if_fail (stack != NULL);

  if (stack->depth++ == 0)
    stack->group = step_new (label);
}

/* Whether group can merge into prev: the same number of commands, all with one non-zero tag,
 * pairwise of one class, every class able to merge. Commands that cannot merge (add/remove
 * bone) shift indices, which would make a later merge by index match the wrong target. */
static gboolean
groups_match (const Step *prev, const Step *group)
{
  guint n = group->commands->len;
  if (prev->commands->len != n)
    return FALSE;

  guint tag = ((BCommand *) g_ptr_array_index (group->commands, 0))->merge_tag;
  for (guint i = 0; i < n; i++)
    {
      BCommand *a = g_ptr_array_index (prev->commands, i);
      BCommand *b = g_ptr_array_index (group->commands, i);
      if (tag == 0 || a->merge_tag != tag || b->merge_tag != tag || a->klass != b->klass
          || a->klass->merge == NULL)
        return FALSE;
    }
  return TRUE;
}

void
b_undo_stack_end_group (BUndoStack *stack)
{
  g_return_if_fail (stack != NULL);
  g_return_if_fail (stack->depth > 0);

  if (--stack->depth > 0)
    return;

  Step *group = g_steal_pointer (&stack->group);
  if (group->commands->len == 0)
    {
      step_free (group);
      return;
    }

  Step *prev = merge_target (stack);
  if (prev && groups_match (prev, group))
    {
      guint n = group->commands->len;
      /* Each pair merges where its targets agree; a command that cannot merge is appended to
       * the step, which still undoes in one go. */
      for (guint i = 0; i < n; i++)
        {
          BCommand *next = g_ptr_array_index (group->commands, i);
          if (try_merge (g_ptr_array_index (prev->commands, i), next))
            continue;
          g_ptr_array_index (group->commands, i) = NULL;
          g_ptr_array_add (prev->commands, next);
        }
      prev->changes |= group->changes;
      step_free (group);
    }
  else
    record_step (stack, group);
  stack->can_merge = TRUE;
  emit_state_changed (stack);
}

gboolean
b_undo_stack_can_undo (BUndoStack *stack)
{
  g_return_val_if_fail (stack != NULL, FALSE);
  return stack->depth == 0 && stack->position > 0;
}

gboolean
b_undo_stack_can_redo (BUndoStack *stack)
{
  g_return_val_if_fail (stack != NULL, FALSE);
  return stack->depth == 0 && stack->position < stack->steps->len;
}

gboolean
b_undo_stack_undo (BUndoStack *stack)
{
  g_return_val_if_fail (stack != NULL, FALSE);
  g_return_val_if_fail (stack->depth == 0, FALSE);

  if (stack->position == 0)
    return FALSE;
  Step *step = g_ptr_array_index (stack->steps, --stack->position);
  for (guint i = step->commands->len; i > 0; i--)
    {
      BCommand *cmd = g_ptr_array_index (step->commands, i - 1);
      cmd->klass->revert (cmd, stack->doc);
    }
  stack->can_merge = FALSE;
  emit_changed (stack, step->changes);
  emit_state_changed (stack);
  return TRUE;
}

gboolean
b_undo_stack_redo (BUndoStack *stack)
{
  g_return_val_if_fail (stack != NULL, FALSE);
  g_return_val_if_fail (stack->depth == 0, FALSE);

  if (stack->position >= stack->steps->len)
    return FALSE;
  Step *step = g_ptr_array_index (stack->steps, stack->position++);
  for (guint i = 0; i < step->commands->len; i++)
    {
      BCommand *cmd = g_ptr_array_index (step->commands, i);
      cmd->klass->apply (cmd, stack->doc);
    }
  stack->can_merge = FALSE;
  emit_changed (stack, step->changes);
  emit_state_changed (stack);
  return TRUE;
}

static const char *
step_label (const Step *step)
{
  if (step->label)
    return step->label;
  return ((BCommand *) g_ptr_array_index (step->commands, 0))->label;
}

const char *
b_undo_stack_undo_label (BUndoStack *stack)
{
  g_return_val_if_fail (stack != NULL, NULL);
  if (!b_undo_stack_can_undo (stack))
    return NULL;
  return step_label (g_ptr_array_index (stack->steps, stack->position - 1));
}

const char *
b_undo_stack_redo_label (BUndoStack *stack)
{
  g_return_val_if_fail (stack != NULL, NULL);
  if (!b_undo_stack_can_redo (stack))
    return NULL;
  return step_label (g_ptr_array_index (stack->steps, stack->position));
}

void
b_undo_stack_mark_saved (BUndoStack *stack)
{
  g_return_if_fail (stack != NULL);

  stack->saved = stack->position;
  stack->can_merge = FALSE;
  emit_state_changed (stack);
}

gboolean
b_undo_stack_is_modified (BUndoStack *stack)
{
  g_return_val_if_fail (stack != NULL, FALSE);
  /* An open group has already changed the document. */
  return stack->saved != (gint64) stack->position
         || (stack->group != NULL && stack->group->commands->len > 0);
}

void
b_undo_stack_mark_unsaved (BUndoStack *stack)
{
  g_return_if_fail (stack != NULL);

  stack->saved = -1;
  stack->can_merge = FALSE;
  emit_state_changed (stack);
}
