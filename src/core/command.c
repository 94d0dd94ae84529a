/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The command base: allocation, labels, merge tags, and the checked apply/revert entry
 * points; the concrete commands live in command-track.c, command-bone.c and command-clip.c. */
#include "config.h"

#include "command.h"

BCommand *
b_command_alloc (const BCommandClass *klass, gsize size, const char *label, BChange changes)
{
  g_return_val_if_fail (klass != NULL, NULL);
  g_return_val_if_fail (klass->apply != NULL && klass->revert != NULL, NULL);
  g_return_val_if_fail (size >= sizeof (BCommand), NULL);

  BCommand *cmd = g_malloc0 (size);
  cmd->klass = klass;
  cmd->label = g_strdup (label ? label : "");
  cmd->changes = changes;
  return cmd;
}

void
b_command_free (BCommand *cmd)
{
  if (cmd == NULL)
    return;
  if (cmd->klass->finalize)
    cmd->klass->finalize (cmd);
  g_free (cmd->label);
  g_free (cmd);
}

void
b_command_set_merge_tag (BCommand *cmd, guint tag)
{
  g_return_if_fail (cmd != NULL);
  cmd->merge_tag = tag;
}

guint
b_command_new_merge_tag (void)
{
  static guint last = 0;
  guint tag;

  /* Atomic: tags may be made on any thread; skip 0, which means "never merge". */
  do
    tag = (guint) g_atomic_int_add ((gint *) &last, 1) + 1;
  while (tag == 0);
  return tag;
}

gboolean
b_command_check (BCommand *cmd, const BDocument *doc)
{
  g_return_val_if_fail (cmd != NULL, FALSE);
  g_return_val_if_fail (doc != NULL, FALSE);

  return cmd->klass->check == NULL || cmd->klass->check (cmd, doc);
}

void
b_command_apply (BCommand *cmd, BDocument *doc)
{
  g_return_if_fail (cmd != NULL);
  g_return_if_fail (doc != NULL);
  cmd->klass->apply (cmd, doc);
}

void
b_command_revert (BCommand *cmd, BDocument *doc)
{
  g_return_if_fail (cmd != NULL);
  g_return_if_fail (doc != NULL);
  cmd->klass->revert (cmd, doc);
}
