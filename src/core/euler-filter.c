/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Euler filter over a rotation track, and the set_track command that applies it. */
#include "config.h"

#include <glib/gi18n-lib.h>
#include <math.h>
#include <string.h>

#include "euler-filter.h"

static gboolean
same_bits (const void *a, const void *b, gsize n)
{
  return memcmp (a, b, n) == 0;
}

static double
euler_distance (BEuler a, BEuler b)
{
  return fabs (a.v[0] - b.v[0]) + fabs (a.v[1] - b.v[1]) + fabs (a.v[2] - b.v[2]);
}

gboolean
b_euler_filter_track (BTrack *track, BEulerOrder order)
{
  g_return_val_if_fail (track != NULL, FALSE);
  g_return_val_if_fail (b_euler_order_is_valid (order), FALSE);

  if (track->kind != B_TRACK_ROTATION || b_track_n_keys (track) == 0)
    return FALSE;

  g_autoptr (BTrack) before = b_track_copy (track);
  b_track_make_continuous (track);

  BEuler prev = { { 0, 0, 0 } };
  for (guint i = 0; i < b_track_n_keys (track); i++)
    {
      BKey *key = b_track_key (track, i);
      BEuler e;

      if (i == 0)
        e = b_key_hint_matches (key, order) ? key->hint : b_euler_from_quat (key->value.q, order);
      else
        /* The hint of the previous key leads, not this key's own: a typed 190 deg after a
         * 10 deg key is exactly the jump the filter is for. b_euler_from_quat_hint returns
         * prev itself when it already recomposes, so a held pose keeps its numbers. */
        e = b_euler_from_quat_hint (key->value.q, order, prev);
      /* A typed hint that is already the continuous one keeps its exact bits. */
      if (i > 0 && b_key_hint_matches (key, order) && euler_distance (e, key->hint) < 1e-9)
        e = key->hint;
      key->hint = e;
      key->has_hint = TRUE;
      prev = e;
    }

  for (guint i = 0; i < b_track_n_keys (track); i++)
    {
      const BKey *a = b_track_key (before, i);
      const BKey *b = b_track_key (track, i);
      if (!same_bits (&a->value.q, &b->value.q, sizeof (BQuat)) || a->has_hint != b->has_hint
          || !same_bits (&a->hint, &b->hint, sizeof (BEuler))
          || !same_bits (&a->in_tangent, &b->in_tangent, sizeof (BQuat))
          || !same_bits (&a->out_tangent, &b->out_tangent, sizeof (BQuat)))
        return TRUE;
    }
  return FALSE;
}

BCommand *
b_command_euler_filter (const BDocument *doc, guint clip, guint bone)
{
  g_return_val_if_fail (doc != NULL, NULL);

  if (clip >= b_document_n_clips (doc) || bone >= b_skeleton_n_bones (doc->skeleton))
    return NULL;

  const BClip *c = b_document_clip (doc, clip);
  BTrack *track = b_track_copy (b_clip_track (c, bone, B_TRACK_ROTATION));
  if (!b_euler_filter_track (track, b_skeleton_bone (doc->skeleton, bone)->order))
    {
      b_track_free (track);
      return NULL;
    }
  return b_command_set_track (clip, bone, B_TRACK_ROTATION, track, _ ("Filter Euler Angles"));
}
