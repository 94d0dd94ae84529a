/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The document: a skeleton and its clips kept in step, whole-document validation and
 * bitwise equality. */
#include "document.h"

BDocument *
b_document_new (void)
{
  BDocument *doc = g_new0 (BDocument, 1);
  doc->skeleton = b_skeleton_new ();
  doc->clips = g_ptr_array_new_with_free_func ((GDestroyNotify) b_clip_free);
  return doc;
}

BDocument *
b_document_copy (const BDocument *doc)
{
  g_return_val_if_fail (doc != NULL, NULL);

  BDocument *copy = g_new0 (BDocument, 1);
  copy->skeleton = b_skeleton_copy (doc->skeleton);
  copy->clips = g_ptr_array_new_full (doc->clips->len, (GDestroyNotify) b_clip_free);
  for (guint i = 0; i < doc->clips->len; i++)
    g_ptr_array_add (copy->clips, b_clip_copy (b_document_clip (doc, i)));
  return copy;
}

void
b_document_free (BDocument *doc)
{
  if (doc == NULL)
    return;
  b_skeleton_free (doc->skeleton);
  g_ptr_array_unref (doc->clips);
  g_free (doc);
}

int
b_document_find_clip (const BDocument *doc, const char *name)
{
  g_return_val_if_fail (doc != NULL, -1);
  g_return_val_if_fail (name != NULL, -1);

  for (guint i = 0; i < doc->clips->len; i++)
    if (g_strcmp0 (b_document_clip (doc, i)->name, name) == 0)
      return (int) i;
  return -1;
}

guint
b_document_add_bone (BDocument *doc, const char *name, int parent, BVec3 rest_translation,
                     BQuat rest_rotation, BEulerOrder order)
{
  g_return_val_if_fail (doc != NULL, 0);
  g_return_val_if_fail (name != NULL, 0);

  guint index
      = b_skeleton_add_bone (doc->skeleton, name, parent, rest_translation, rest_rotation, order);
  for (guint i = 0; i < doc->clips->len; i++)
    b_clip_insert_bone (b_document_clip (doc, i), index, NULL);
  return index;
}

void
b_document_insert_bone (BDocument *doc, guint index, const BBone *bone)
{
  g_return_if_fail (doc != NULL);
  g_return_if_fail (bone != NULL);
  g_return_if_fail (index <= b_skeleton_n_bones (doc->skeleton));

  b_skeleton_insert_bone (doc->skeleton, index, bone);
  for (guint i = 0; i < doc->clips->len; i++)
    b_clip_insert_bone (b_document_clip (doc, i), index, NULL);
}

void
b_document_remove_bone (BDocument *doc, guint index)
{
  g_return_if_fail (doc != NULL);
  g_return_if_fail (index < b_skeleton_n_bones (doc->skeleton));

  b_skeleton_remove_bone (doc->skeleton, index);
  for (guint i = 0; i < doc->clips->len; i++)
    b_clip_remove_bone (b_document_clip (doc, i), index);
}

void
b_document_add_clip (BDocument *doc, BClip *clip)
{
  g_return_if_fail (doc != NULL);
  g_return_if_fail (clip != NULL);
  g_return_if_fail (clip->bones->len == b_skeleton_n_bones (doc->skeleton));

  g_ptr_array_add (doc->clips, clip);
}

gboolean
b_document_validate (const BDocument *doc, char **message)
{
  g_return_val_if_fail (doc != NULL, FALSE);

  if (message)
    *message = NULL;
  if (!b_skeleton_validate (doc->skeleton, message))
    return FALSE;
  if (doc->clips->len == 0)
    {
      if (message)
        *message = g_strdup ("the document has no clips");
      return FALSE;
    }
  for (guint i = 0; i < doc->clips->len; i++)
    {
      const BClip *clip = b_document_clip (doc, i);
      if (!b_clip_validate_bones (clip, doc->skeleton, 0, message))
        return FALSE;
      for (guint j = 0; j < i; j++)
        if (g_strcmp0 (b_document_clip (doc, j)->name, clip->name) == 0)
          {
            if (message)
              *message
                  = g_strdup_printf ("clip \"%s\": duplicate name (also clip %u)", clip->name, j);
            return FALSE;
          }
    }
  return TRUE;
}

gboolean
b_document_equal (const BDocument *a, const BDocument *b)
{
  g_return_val_if_fail (a != NULL && b != NULL, FALSE);

  if (!b_skeleton_equal (a->skeleton, b->skeleton) || a->clips->len != b->clips->len)
    return FALSE;
  for (guint i = 0; i < a->clips->len; i++)
    if (!b_clip_equal (b_document_clip (a, i), b_document_clip (b, i)))
      return FALSE;
  return TRUE;
}
