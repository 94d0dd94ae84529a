/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The skeleton: bone storage, index bookkeeping when bones come and go, parent cycles and
 * the parents-first evaluation order. */
#include "skeleton.h"

#include <math.h>
#include <string.h>

static void
bone_clear (gpointer data)
{
  BBone *bone = data;
  g_clear_pointer (&bone->name, g_free);
}

BSkeleton *
b_skeleton_new (void)
{
  BSkeleton *s = g_new0 (BSkeleton, 1);
  s->bones = g_array_new (FALSE, FALSE, sizeof (BBone));
  g_array_set_clear_func (s->bones, bone_clear);
  s->eval_order = g_array_new (FALSE, FALSE, sizeof (guint));
  return s;
}

BSkeleton *
b_skeleton_copy (const BSkeleton *skeleton)
{
  g_return_val_if_fail (skeleton != NULL, NULL);

  BSkeleton *copy = b_skeleton_new ();
  guint n = b_skeleton_n_bones (skeleton);
  g_array_set_size (copy->bones, n);
  for (guint i = 0; i < n; i++)
    {
      BBone *bone = b_skeleton_bone (copy, i);
      *bone = *b_skeleton_bone (skeleton, i);
      bone->name = g_strdup (bone->name);
    }
  g_array_append_vals (copy->eval_order, skeleton->eval_order->data, skeleton->eval_order->len);
  return copy;
}

void
b_skeleton_free (BSkeleton *skeleton)
{
  if (skeleton == NULL)
    return;
  g_array_unref (skeleton->bones);
  g_array_unref (skeleton->eval_order);
  g_free (skeleton);
}

gboolean
b_skeleton_equal (const BSkeleton *a, const BSkeleton *b)
{
  g_return_val_if_fail (a != NULL && b != NULL, FALSE);

  guint n = b_skeleton_n_bones (a);
  if (n != b_skeleton_n_bones (b))
    return FALSE;
  for (guint i = 0; i < n; i++)
    {
      const BBone *x = b_skeleton_bone (a, i);
      const BBone *y = b_skeleton_bone (b, i);
      if (g_strcmp0 (x->name, y->name) != 0 || x->parent != y->parent || x->order != y->order
          || memcmp (&x->rest_translation, &y->rest_translation, sizeof (BVec3)) != 0
          || memcmp (&x->rest_rotation, &y->rest_rotation, sizeof (BQuat)) != 0
          || memcmp (&x->rest_scale, &y->rest_scale, sizeof (BVec3)) != 0)
        return FALSE;
    }
  return TRUE;
}

guint
b_skeleton_add_bone (BSkeleton *s, const char *name, int parent, BVec3 rest_translation,
                     BQuat rest_rotation, BEulerOrder order)
{
  g_return_val_if_fail (s != NULL, 0);
  g_return_val_if_fail (name != NULL, 0);

  BBone bone = {
    .name = (char *) name,
    .parent = parent,
    .rest_translation = rest_translation,
    .rest_rotation = rest_rotation,
    .rest_scale = { 1, 1, 1 },
    .order = order,
  };
  guint index = b_skeleton_n_bones (s);
  b_skeleton_insert_bone (s, index, &bone);
  return index;
}

void
b_skeleton_insert_bone (BSkeleton *s, guint index, const BBone *bone)
{
  g_return_if_fail (s != NULL);
  g_return_if_fail (bone != NULL && bone->name != NULL);
  g_return_if_fail (index <= b_skeleton_n_bones (s));
  g_return_if_fail (bone->parent != (int) index);

  guint n = b_skeleton_n_bones (s);
  /* References past the end are left alone: a loader appends bones in file order, and their
   * parents may come later (appending shifts nothing). */
  for (guint i = 0; i < n; i++)
    {
      BBone *other = b_skeleton_bone (s, i);
      if (other->parent >= (int) index && other->parent < (int) n)
        other->parent++;
    }

  BBone copy = *bone;
  copy.name = g_strdup (bone->name);
  g_array_insert_val (s->bones, index, copy);
  b_skeleton_update_order (s);
}

void
b_skeleton_remove_bone (BSkeleton *s, guint index)
{
  g_return_if_fail (s != NULL);
  g_return_if_fail (index < b_skeleton_n_bones (s));

  int grandparent = b_skeleton_bone (s, index)->parent;
  guint n = b_skeleton_n_bones (s);

  for (guint i = 0; i < n; i++)
    {
      BBone *other = b_skeleton_bone (s, i);
      if (other->parent == (int) index)
        other->parent = grandparent;
      if (other->parent > (int) index)
        other->parent--;
    }
  g_array_remove_index (s->bones, index);
  b_skeleton_update_order (s);
}

void
b_skeleton_set_name (BSkeleton *s, guint index, const char *name)
{
  g_return_if_fail (s != NULL);
  g_return_if_fail (index < b_skeleton_n_bones (s));
  g_return_if_fail (name != NULL);

  BBone *bone = b_skeleton_bone (s, index);
  char *copy = g_strdup (name);
  g_free (bone->name);
  bone->name = copy;
}

gboolean
b_skeleton_set_parent (BSkeleton *s, guint index, int parent)
{
  g_return_val_if_fail (s != NULL, FALSE);
  g_return_val_if_fail (index < b_skeleton_n_bones (s), FALSE);
  g_return_val_if_fail (parent >= -1 && parent < (int) b_skeleton_n_bones (s), FALSE);

  if (parent >= 0 && (parent == (int) index || b_skeleton_is_ancestor (s, index, parent)))
    return FALSE;
  b_skeleton_bone (s, index)->parent = parent;
  b_skeleton_update_order (s);
  return TRUE;
}

int
b_skeleton_find (const BSkeleton *s, const char *name)
{
  g_return_val_if_fail (s != NULL, -1);
  g_return_val_if_fail (name != NULL, -1);

  guint n = b_skeleton_n_bones (s);
  for (guint i = 0; i < n; i++)
    if (g_strcmp0 (b_skeleton_bone (s, i)->name, name) == 0)
      return (int) i;
  return -1;
}

gboolean
b_skeleton_is_ancestor (const BSkeleton *s, guint ancestor, guint bone)
{
  g_return_val_if_fail (s != NULL, FALSE);

  guint n = b_skeleton_n_bones (s);
  g_return_val_if_fail (bone < n, FALSE);

  /* At most n steps, so a cycle (an invalid skeleton being validated) cannot hang us. */
  int p = b_skeleton_bone (s, bone)->parent;
  for (guint steps = 0; p >= 0 && p < (int) n && steps < n; steps++)
    {
      if (p == (int) ancestor)
        return TRUE;
      p = b_skeleton_bone (s, (guint) p)->parent;
    }
  return FALSE;
}

guint
b_skeleton_children (const BSkeleton *s, int bone, guint *out, guint max)
{
  g_return_val_if_fail (s != NULL, 0);

  guint n = b_skeleton_n_bones (s);
  guint count = 0;
  for (guint i = 0; i < n; i++)
    {
      int p = b_skeleton_bone (s, i)->parent;
      /* A parent that does not exist makes a root, as in evaluation. */
      gboolean root = p < 0 || p >= (int) n;
      if (bone < 0 ? root : p == bone)
        {
          if (out && count < max)
            out[count] = i;
          count++;
        }
    }
  return count;
}

void
b_skeleton_update_order (BSkeleton *s)
{
  g_return_if_fail (s != NULL);

  guint n = b_skeleton_n_bones (s);
  /* Children lists in index order by counting sort, then a depth-first walk from each
   * root: every parent comes before its children, siblings stay in index order. */
  g_autofree guint *first = g_new0 (guint, n + 1);
  g_autofree guint *child = g_new (guint, MAX (n, 1));
  g_autofree guint *stack = g_new (guint, MAX (n, 1));
  g_autofree gboolean *placed = g_new0 (gboolean, MAX (n, 1));

  for (guint i = 0; i < n; i++)
    {
      int p = b_skeleton_bone (s, i)->parent;
      if (p >= 0 && p < (int) n)
        first[p + 1]++;
    }
  for (guint i = 0; i < n; i++)
    first[i + 1] += first[i];
  {
    g_autofree guint *fill = g_memdup2 (first, (n + 1) * sizeof (guint));
    for (guint i = 0; i < n; i++)
      {
        int p = b_skeleton_bone (s, i)->parent;
        if (p >= 0 && p < (int) n)
          child[fill[p]++] = i;
      }
  }

  g_array_set_size (s->eval_order, 0);
  for (guint r = 0; r < n; r++)
    {
      int p = b_skeleton_bone (s, r)->parent;
      if (p >= 0 && p < (int) n)
        continue;
      guint depth = 0;
      stack[depth++] = r;
      while (depth > 0)
        {
          guint b = stack[--depth];
          placed[b] = TRUE;
          g_array_append_val (s->eval_order, b);
          /* Pushed in reverse so the first child is visited first. */
          for (guint c = first[b + 1]; c > first[b]; c--)
            stack[depth++] = child[c - 1];
        }
    }
  /* Bones on a parent cycle are unreachable from any root; they still get a place so that
   * evaluating an invalid skeleton touches every bone once instead of reading past the end. */
  for (guint i = 0; i < n; i++)
    if (!placed[i])
      g_array_append_val (s->eval_order, i);
}

static gboolean bone_fail (char **message, const BSkeleton *s, guint i, const char *format, ...)
    G_GNUC_PRINTF (4, 5);

static gboolean
bone_fail (char **message, const BSkeleton *s, guint i, const char *format, ...)
{
  if (message)
    {
      va_list args;
      va_start (args, format);
      g_autofree char *what = g_strdup_vprintf (format, args);
      va_end (args);
      const char *name = b_skeleton_bone (s, i)->name;
      if (name && *name)
        *message = g_strdup_printf ("bone %u (\"%s\"): %s", i, name, what);
      else
        *message = g_strdup_printf ("bone %u: %s", i, what);
    }
  return FALSE;
}

static gboolean
finite3 (BVec3 v)
{
  return isfinite (v.x) && isfinite (v.y) && isfinite (v.z);
}

gboolean
b_skeleton_validate (const BSkeleton *s, char **message)
{
  g_return_val_if_fail (s != NULL, FALSE);

  if (message)
    *message = NULL;

  guint n = b_skeleton_n_bones (s);
  g_autoptr (GHashTable) names = g_hash_table_new (g_str_hash, g_str_equal);

  for (guint i = 0; i < n; i++)
    {
      const BBone *bone = b_skeleton_bone (s, i);
      const BQuat *r = &bone->rest_rotation;

      if (bone->name == NULL || *bone->name == '\0')
        return bone_fail (message, s, i, "empty name");
      if (!g_utf8_validate (bone->name, -1, NULL))
        return bone_fail (message, s, i, "name is not UTF-8");
      gpointer other;
      if (g_hash_table_lookup_extended (names, bone->name, NULL, &other))
        return bone_fail (message, s, i, "duplicate name (also bone %u)", GPOINTER_TO_UINT (other));
      g_hash_table_insert (names, bone->name, GUINT_TO_POINTER (i));
      if (bone->parent < -1 || bone->parent >= (int) n)
        return bone_fail (message, s, i, "parent %d does not exist", bone->parent);
      if (bone->parent == (int) i)
        return bone_fail (message, s, i, "is its own parent");
      if (!finite3 (bone->rest_translation))
        return bone_fail (message, s, i, "rest translation is not finite");
      if (!isfinite (r->x) || !isfinite (r->y) || !isfinite (r->z) || !isfinite (r->w))
        return bone_fail (message, s, i, "rest rotation is not finite");
      if (b_quat_dot (*r, *r) == 0)
        return bone_fail (message, s, i, "rest rotation has zero length");
      if (!finite3 (bone->rest_scale))
        return bone_fail (message, s, i, "rest scale is not finite");
      if (!b_euler_order_is_valid (bone->order))
        return bone_fail (message, s, i, "Euler order %d does not exist", (int) bone->order);
    }

  /* Parents all exist now; a bone is on a cycle when walking up n steps never ends. */
  for (guint i = 0; i < n; i++)
    {
      int p = b_skeleton_bone (s, i)->parent;
      guint steps = 0;
      while (p >= 0 && steps <= n)
        {
          p = b_skeleton_bone (s, (guint) p)->parent;
          steps++;
        }
      if (p >= 0)
        {
          int first = b_skeleton_bone (s, i)->parent;
          return bone_fail (message, s, i, "parent %d (\"%s\") makes a cycle", first,
                            b_skeleton_bone (s, (guint) first)->name);
        }
    }
  return TRUE;
}
