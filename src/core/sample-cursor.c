/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sampling a whole clip: the cursor, which keeps per channel the segment it played last in
 * its derived form (sample-private.h), so that forward playback costs one comparison and the
 * arithmetic of the interpolation per channel. */
#include "sample-private.h"

#include <string.h>

typedef struct
{
  BSampleCursor pub; /* first: the public cursor is a pointer to this */
  guint n_bones;
  int interp_override; /* that the records were made for */
  SegHead *heads;      /* n_bones * B_TRACK_N_KINDS */
  SegBody *bodies;     /* n_bones * B_TRACK_N_KINDS */
  SegTable *tables;    /* n_bones: rotation tracks */
  gsize budget;        /* bytes the tables may still grow by */
  guint epoch;         /* of the tables' stamps: a reset starts a new one */
} Cursor;

BSampleCursor *
b_sample_cursor_new (guint n_bones)
{
  Cursor *c = g_new0 (Cursor, 1);
  c->pub.n_slots = n_bones * B_TRACK_N_KINDS;
  c->pub.segment = g_new0 (guint, MAX (c->pub.n_slots, 1));
  c->n_bones = n_bones;
  c->interp_override = -1;
  c->heads = g_new0 (SegHead, MAX (c->pub.n_slots, 1));
  c->bodies = g_new0 (SegBody, MAX (c->pub.n_slots, 1));
  c->tables = g_new0 (SegTable, MAX (n_bones, 1));
  c->budget = SEG_TABLE_BYTES;
  return &c->pub;
}

void
b_sample_cursor_free (BSampleCursor *cursor)
{
  Cursor *c = (Cursor *) cursor;

  if (cursor == NULL)
    return;
  for (guint b = 0; b < c->n_bones; b++)
    {
      g_aligned_free (c->tables[b].entries);
      g_free (c->tables[b].second);
    }
  g_free (c->tables);
  g_free (c->heads);
  g_free (c->bodies);
  g_free (cursor->segment);
  g_free (c);
}

void
b_sample_cursor_reset (BSampleCursor *cursor)
{
  g_return_if_fail (cursor != NULL);

  Cursor *c = (Cursor *) cursor;
  memset (cursor->segment, 0, MAX (cursor->n_slots, 1) * sizeof (guint));
  /* Zeroed records never match (serial 0, t0 = t1). Tracks announce their own changes
   * through their serial; this also covers code that wrote keys in place without
   * b_track_touch. */
  memset (c->heads, 0, MAX (cursor->n_slots, 1) * sizeof (SegHead));
  /* The tables' entries carry the serial they were computed for, and the epoch: a new one
   * makes them all stale without touching them (16 bits of it, and serials stay below 2^48,
   * so an entry could only come back to life 65536 resets later with its track untouched). */
  c->epoch = (c->epoch + 1) & 0xffff;
}

static inline gboolean
seg_current (const SegHead *head, const BTrack *track, double t)
{
  return head->serial == track->serial && t >= head->t0 && t < head->t1;
}

void
b_sample_clip_local (const BSkeleton *skeleton, const BClip *clip, double t, int interp_override,
                     BSampleCursor *cursor, BPose *pose)
{
  g_return_if_fail (skeleton != NULL);
  g_return_if_fail (clip != NULL);
  g_return_if_fail (pose != NULL);
  g_return_if_fail (interp_override < B_INTERP_N_MODES);

  guint n = b_skeleton_n_bones (skeleton);
  g_return_if_fail (clip->bones->len == n);
  g_return_if_fail (pose->n_bones >= n);

  /* A cursor made for fewer bones (the skeleton grew) is ignored rather than overrun. */
  Cursor *c = cursor && cursor->n_slots >= n * B_TRACK_N_KINDS ? (Cursor *) cursor : NULL;
  const BBoneTracks *tracks = (const BBoneTracks *) clip->bones->data;
  const BBone *bones = (const BBone *) skeleton->bones->data;

  t = b_clip_map_time (clip, t);
  if (c == NULL)
    {
      for (guint b = 0; b < n; b++)
        {
          BTrack *const *tr = tracks[b].tracks;
          BTransform *l = &pose->local[b];
          SegHead h;
          SegBody s;

          b_seg_fill_rotation (&h, &s, tr[B_TRACK_ROTATION], t, interp_override, NULL, NULL,
                               NULL, 0);
          l->rotation = b_seg_rotation (&h, &s, tr[B_TRACK_ROTATION], t, bones[b].rest_rotation,
                                        bones[b].order, interp_override, NULL);
          b_seg_fill_vector (&h, &s, tr[B_TRACK_TRANSLATION], t, interp_override, NULL);
          l->translation = b_seg_vector (&h, &s, tr[B_TRACK_TRANSLATION], t,
                                         bones[b].rest_translation, interp_override, NULL);
          b_seg_fill_vector (&h, &s, tr[B_TRACK_SCALE], t, interp_override, NULL);
          l->scale = b_seg_vector (&h, &s, tr[B_TRACK_SCALE], t, bones[b].rest_scale,
                                   interp_override, NULL);
        }
      return;
    }

  if (c->interp_override != interp_override)
    {
      b_sample_cursor_reset (cursor);
      c->interp_override = interp_override;
    }
  for (guint b = 0; b < n; b++)
    {
      BTrack *const *tr = tracks[b].tracks;
      SegHead *h = c->heads + b * B_TRACK_N_KINDS;
      SegBody *s = c->bodies + b * B_TRACK_N_KINDS;
      guint *slot = cursor->segment + b * B_TRACK_N_KINDS;
      BTransform *l = &pose->local[b];
      const BTrack *r = tr[B_TRACK_ROTATION], *p = tr[B_TRACK_TRANSLATION],
                   *sc = tr[B_TRACK_SCALE];

      if (G_UNLIKELY (!seg_current (&h[0], r, t)))
        b_seg_fill_rotation (&h[0], &s[0], r, t, interp_override, &slot[0], &c->tables[b],
                             &c->budget, c->epoch);
      l->rotation = b_seg_rotation (&h[0], &s[0], r, t, bones[b].rest_rotation, bones[b].order,
                                    interp_override, &slot[0]);
      if (G_UNLIKELY (!seg_current (&h[1], p, t)))
        b_seg_fill_vector (&h[1], &s[1], p, t, interp_override, &slot[1]);
      l->translation = b_seg_vector (&h[1], &s[1], p, t, bones[b].rest_translation,
                                     interp_override, &slot[1]);
      if (G_UNLIKELY (!seg_current (&h[2], sc, t)))
        b_seg_fill_vector (&h[2], &s[2], sc, t, interp_override, &slot[2]);
      l->scale = b_seg_vector (&h[2], &s[2], sc, t, bones[b].rest_scale, interp_override,
                               &slot[2]);
    }
}

void
b_sample_clip (const BSkeleton *skeleton, const BClip *clip, double t, int interp_override,
               BSampleCursor *cursor, BPose *pose)
{
  g_return_if_fail (skeleton != NULL);
  g_return_if_fail (pose != NULL);

  b_sample_clip_local (skeleton, clip, t, interp_override, cursor, pose);
  b_pose_compute_world (pose, skeleton);
}
