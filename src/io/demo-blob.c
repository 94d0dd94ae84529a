/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The demo scene's binary form: what a document holds, field by field in this build's layout
 * (keys as their struct bytes), read back with the model's own constructors and validated. */
#include "config.h"

#include "demo-blob.h"

#include <string.h>

#define MAGIC "broome-demo-blob-1"

static void
put (GByteArray *out, const void *data, gsize length)
{
  g_byte_array_append (out, data, length);
}

static void
put_u32 (GByteArray *out, guint32 v)
{
  put (out, &v, sizeof v);
}

static void
put_string (GByteArray *out, const char *s)
{
  put_u32 (out, (guint32)strlen (s));
  put (out, s, strlen (s));
}

GBytes *
b_demo_blob_write (const BDocument *doc)
{
  GByteArray *out = g_byte_array_new ();
  const BSkeleton *sk = doc->skeleton;

  put (out, MAGIC, sizeof MAGIC);
  put_u32 (out, sizeof (BBone));
  put_u32 (out, sizeof (BKey));
  put_u32 (out, b_skeleton_n_bones (sk));
  for (guint i = 0; i < b_skeleton_n_bones (sk); i++)
    {
      const BBone *bone = b_skeleton_bone (sk, i);
      put_string (out, bone->name);
      put (out, bone, sizeof *bone); /* the name pointer in it is not read back */
    }
  put_u32 (out, b_document_n_clips (doc));
  for (guint c = 0; c < b_document_n_clips (doc); c++)
    {
      const BClip *clip = b_document_clip (doc, c);
      put_string (out, clip->name);
      put (out, &clip->duration, sizeof clip->duration);
      put (out, &clip->key_rate, sizeof clip->key_rate);
      put_u32 (out, clip->loop ? 1 : 0);
      for (guint b = 0; b < b_skeleton_n_bones (sk); b++)
        for (int k = 0; k < B_TRACK_N_KINDS; k++)
          {
            const BTrack *track = b_clip_track (clip, b, k);
            guint n = b_track_n_keys (track);
            put_u32 (out, n);
            put (out, track->times->data, n * sizeof (double));
            put (out, track->keys->data, n * sizeof (BKey));
          }
    }
  return g_byte_array_free_to_bytes (out);
}

typedef struct
{
  const guint8 *p, *end;
} Reader;

static gboolean
get (Reader *r, void *out, gsize length)
{
  if ((gsize)(r->end - r->p) < length)
    return FALSE;
  if (length > 0) /* an empty track's array has no data: memcpy (NULL, p, 0) is undefined */
    memcpy (out, r->p, length);
  r->p += length;
  return TRUE;
}

static gboolean
get_u32 (Reader *r, guint32 *v)
{
  return get (r, v, sizeof *v);
}

static char *
get_string (Reader *r)
{
  guint32 n;
  if (!get_u32 (r, &n) || (gsize)(r->end - r->p) < n)
    return NULL;
  char *s = g_strndup ((const char *)r->p, n);
  r->p += n;
  return s;
}

static gboolean
read_clips (Reader *r, BDocument *doc)
{
  guint n_bones = b_skeleton_n_bones (doc->skeleton);
  guint32 n_clips;

  if (!get_u32 (r, &n_clips))
    return FALSE;
  for (guint c = 0; c < n_clips; c++)
    {
      g_autofree char *name = get_string (r);
      double duration, key_rate;
      guint32 loop;
      if (name == NULL || !get (r, &duration, sizeof duration)
          || !get (r, &key_rate, sizeof key_rate) || !get_u32 (r, &loop))
        return FALSE;
      BClip *clip = b_clip_new (name, duration, key_rate, n_bones);
      clip->loop = loop != 0;
      b_document_add_clip (doc, clip);
      for (guint b = 0; b < n_bones; b++)
        for (int k = 0; k < B_TRACK_N_KINDS; k++)
          {
            BTrack *track = b_clip_track (clip, b, k);
            guint32 n;
            if (!get_u32 (r, &n) || (gsize)(r->end - r->p) / (sizeof (double) + sizeof (BKey)) < n)
              return FALSE;
            g_array_set_size (track->times, n);
            g_array_set_size (track->keys, n);
            if (!get (r, track->times->data, n * sizeof (double))
                || !get (r, track->keys->data, n * sizeof (BKey)))
              return FALSE;
            b_track_touch (track);
          }
    }
  return TRUE;
}

BDocument *
b_demo_blob_read (const guint8 *data, gsize length)
{
  Reader r = { data, data + length };
  g_autoptr (BDocument) doc = b_document_new ();
  char magic[sizeof MAGIC];
  guint32 bone_size, key_size, n_bones;
  g_autofree char *message = NULL;

  if (!get (&r, magic, sizeof magic) || memcmp (magic, MAGIC, sizeof magic) != 0
      || !get_u32 (&r, &bone_size) || bone_size != sizeof (BBone) || !get_u32 (&r, &key_size)
      || key_size != sizeof (BKey) || !get_u32 (&r, &n_bones) || n_bones > B_IO_MAX_BONES)
    return NULL;
  for (guint i = 0; i < n_bones; i++)
    {
      g_autofree char *name = get_string (&r);
      BBone bone;
      if (name == NULL || !get (&r, &bone, sizeof bone))
        return NULL;
      guint index = b_skeleton_add_bone (doc->skeleton, name, bone.parent, bone.rest_translation,
                                         bone.rest_rotation, bone.order);
      b_skeleton_bone (doc->skeleton, index)->rest_scale = bone.rest_scale;
    }
  b_skeleton_update_order (doc->skeleton);
  if (!read_clips (&r, doc) || r.p != r.end || !b_document_validate (doc, &message))
    return NULL;
  return g_steal_pointer (&doc);
}
