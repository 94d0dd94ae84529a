/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sampling a whole clip: the cursor, which keeps per channel the segment it played last in
 * its derived form (sample-private.h), so that forward playback costs one comparison and the
 * arithmetic of the interpolation per channel. */
#include "sample-private.h"

#include <math.h>
#include <string.h>

/* What every pose reads of a bone, half a cache line: the range where all three records of
 * the bone hold, the start of the rotation record and the record itself, rec: a table entry
 * or the one in the bone's rotation body (SegBody.own), whose kind, end and arc (its start the
 * value at t0) are the record for SEG_ARC and SEG_KEY (for the other kinds heads[0] and
 * bodies[0] hold it), with two flags in its low bits (entries are 8-byte aligned). HOT_STEP:
 * rec is in the table and the vectors are the same at every time, so forward playback moves
 * on to rec + 1 (current when its stamp is rec's) reading nothing else. */
typedef struct
{
  double lo, hi;
  double t0;
  guintptr rec; /* const SegEntry * | HOT_REST_VECTORS | HOT_STEP; 0: nothing yet */
} BoneHot;

#define HOT_REST_VECTORS ((guintptr) 1) /* translation and scale both empty: the rest values */
#define HOT_STEP ((guintptr) 2)
#define HOT_FLAGS (HOT_REST_VECTORS | HOT_STEP)

G_STATIC_ASSERT (sizeof (BoneHot) == 32);
G_STATIC_ASSERT (G_ALIGNOF (SegEntry) > HOT_FLAGS);

static inline const SegEntry *
hot_rec (const BoneHot *hot)
{
  return (const SegEntry *) (hot->rec & ~HOT_FLAGS);
}

/* The rest of the bone's state, read when a record runs out: the serials the records were
 * made from, the vectors' own range, the rotation track's times, whether rec is in the table. */
typedef struct
{
  guint64 serial[B_TRACK_N_KINDS];
  double vector_lo, vector_hi; /* the range of translation and scale alone */
  const double *rot_times;     /* the rotation track's times and count (they change */
  guint32 rot_n;               /* only with its serial) */
  /* Its first and last times and (n - 1) / (last - first), 0 if not finite and positive:
   * where seek_step looks first without loading the times themselves. */
  double rot_first, rot_last, rot_scale;
  guint8 from_table;
  guint8 vectors_fixed; /* translation and scale the same at every time */
  guint8 rest_vectors;
} BoneHead;

typedef struct
{
  BSampleCursor pub; /* first: the public cursor is a pointer to this */
  guint n_bones;
  int interp_override;  /* that the records were made for */
  SegHead *heads;       /* n_bones * B_TRACK_N_KINDS */
  SegBody *bodies;      /* n_bones * B_TRACK_N_KINDS */
  SegTable *tables;     /* n_bones: rotation tracks */
  BoneHot *bone_hot;    /* n_bones, 64-byte aligned */
  BoneHead *bone_heads; /* n_bones */
  gsize budget;         /* bytes the tables may still grow by */
  guint epoch;          /* of the tables' stamps: a reset starts a new one */
  /* What the last pose was sampled from: the clip's track pointers and the latest serial
   * (track.h) then. While both are the same every track is the one seen then, unchanged,
   * so a pose compares one array instead of reading three serials a bone. seen_serial 0:
   * nothing seen. */
  BBoneTracks *seen_tracks; /* n_bones */
  guint seen_n;
  guint64 seen_serial;
} Cursor;

void
b_sample_cursor_prepare (BSampleCursor *cursor, const BClip *clip, guint bone)
{
  Cursor *c = (Cursor *) cursor;

  g_return_if_fail (cursor != NULL);
  g_return_if_fail (clip != NULL);
  if (bone < c->n_bones && bone < clip->bones->len)
    b_seg_table_reserve (&c->tables[bone], &c->budget,
                         b_clip_track (clip, bone, B_TRACK_ROTATION));
}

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
  c->bone_hot = g_aligned_alloc0 (MAX (n_bones, 1), sizeof (BoneHot), 64);
  c->bone_heads = g_new0 (BoneHead, MAX (n_bones, 1));
  c->seen_tracks = g_new0 (BBoneTracks, MAX (n_bones, 1));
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
  g_aligned_free (c->bone_hot);
  g_free (c->bone_heads);
  g_free (c->seen_tracks);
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
  memset (c->bone_hot, 0, MAX (c->n_bones, 1) * sizeof (BoneHot));
  memset (c->bone_heads, 0, MAX (c->n_bones, 1) * sizeof (BoneHead));
  c->seen_serial = 0;
  /* The tables' entries carry the serial they were computed for, and the epoch: a new one
   * makes them all stale without touching them. When the epoch wraps they are cleared, so an
   * entry of the first epoch cannot come back to life. */
  c->epoch = (c->epoch + 1) & SEG_EPOCH_MASK;
  if (c->epoch == 0)
    for (guint b = 0; b < c->n_bones; b++)
      if (c->tables[b].entries)
        memset (c->tables[b].entries, 0, c->tables[b].len * sizeof (SegEntry));
}

/* 1 while the record still describes the track at t. Integer, not a chain of &&: the three
 * channels of a bone are tested with one branch. */
static inline int
seg_current (const SegHead *head, const BTrack *track, double t)
{
  return (head->serial == track->serial) & (t >= head->t0) & (t < head->t1);
}

/* The end of bone b's rotation record, or -infinity while there is none. */
static inline double
rot_t1 (const BoneHot *hot)
{
  return hot->rec ? hot_rec (hot)->t1 : -INFINITY;
}

/* Bone b's range and flags from its rotation record (hot->t0, rec) and vectors (bh). */
static inline __attribute__ ((always_inline)) void
finish_bone (Cursor *c, guint b)
{
  BoneHot *hot = &c->bone_hot[b];
  const BoneHead *bh = &c->bone_heads[b];
  const SegEntry *rec = hot_rec (hot);

  hot->lo = MAX (hot->t0, bh->vector_lo);
  hot->hi = MIN (rec->t1, bh->vector_hi);
  /* A NaN record (NaN t) makes the bone's range NaN too: it never matches. */
  if (isnan (hot->t0) || isnan (bh->vector_lo))
    hot->lo = hot->hi = NAN;
  hot->rec = (guintptr) rec | (bh->rest_vectors ? HOT_REST_VECTORS : 0)
             | (bh->from_table && bh->vectors_fixed ? HOT_STEP : 0);
}

/* Bone b's rotation record set to segment i from its table entry e (stamped, an arc, a
 * held key or squad); finish_bone follows. */
static inline __attribute__ ((always_inline)) void
take_entry (Cursor *c, guint b, const double *times, guint i, const SegEntry *e)
{
  BoneHot *hot = &c->bone_hot[b];
  BoneHead *bh = &c->bone_heads[b];

  bh->from_table = TRUE;
  hot->t0 = times[i];
  hot->rec = (guintptr) e;
  c->pub.segment[b * B_TRACK_N_KINDS] = i;
  if (b_seg_entry_kind (e) == SEG_SQUAD)
    {
      /* Squad is evaluated from the channel's own record. */
      SegHead *h = &c->heads[b * B_TRACK_N_KINDS];
      SegBody *s = &c->bodies[b * B_TRACK_N_KINDS];
      h->t0 = times[i];
      h->t1 = times[i + 1];
      h->index = i;
      h->kind = SEG_SQUAD;
      s->span = times[i + 1] - times[i];
      s->own.arc.start = e->arc.start;
      s->arc[0] = &e->arc;
      s->arc[1] = &c->tables[b].second[i];
    }
}

/* The rotation record of a bone moved on to the next segment when t is in that segment and
 * the table has it (an arc, a held key or squad), in the general case (vectors that change,
 * squad). The caller has checked that the track still has the serial the record was made
 * from. FALSE when the general fill is needed. */
static inline gboolean
next_segment (Cursor *c, guint b, double t)
{
  BoneHot *hot = &c->bone_hot[b];
  BoneHead *bh = &c->bone_heads[b];

  /* A record from the table is of a segment itself (not a clamp), and the table has an
   * entry for every segment: the next one is the entry after it. */
  if (!bh->from_table || !(t >= rot_t1 (hot)))
    return FALSE;
  guint i = (guint) (hot_rec (hot) - c->tables[b].entries) + 1;
  if (i + 1 >= bh->rot_n)
    return FALSE;

  const SegEntry *e = hot_rec (hot) + 1;
  G_STATIC_ASSERT (SEG_ARC == SEG_KEY + 1 && SEG_SQUAD == SEG_KEY + 2);
  if (!b_seg_entry_valid (e, b_seg_stamp (bh->serial[0], c->epoch))
      || b_seg_entry_kind (e) - SEG_KEY > 2u || !(t < e->t1))
    return FALSE;
  if (i + 2 < bh->rot_n)
    {
      __builtin_prefetch (e + 1);
      __builtin_prefetch ((const char *) (e + 2) - 1);
    }
  take_entry (c, b, bh->rot_times, i, e);
  return TRUE;
}

/* The same for a seek: the segment of t found (cursor, proportional guess or bisection) and
 * taken from the table when it has it. Clamped ends and everything else go to the general
 * fill. */
static inline gboolean
seek_segment (Cursor *c, guint b, double t)
{
  const SegTable *table = &c->tables[b];
  const BoneHead *bh = &c->bone_heads[b];
  /* The track's, unchanged while its serial is (the caller has checked it). */
  guint n = bh->rot_n;
  const double *times = bh->rot_times;

  if (n < 2 || table->len != n - 1 || !(t > times[0]) || !(t < times[n - 1]))
    return FALSE;

  guint *slot = &c->pub.segment[b * B_TRACK_N_KINDS];
  guint i = b_find_segment (times, n, t, slot);
  SegEntry *e = &table->entries[i];
  if (!b_seg_entry_valid (e, b_seg_stamp (bh->serial[0], c->epoch))
      || b_seg_entry_kind (e) - SEG_KEY > 2u)
    return FALSE;
  take_entry (c, b, times, i, e);
  return TRUE;
}

/* The records of bone b that no longer describe t, made again. */
static G_NO_INLINE void
refill_bone (Cursor *c, guint b, BTrack *const *tr, double t, int interp_override)
{
  SegHead *h = c->heads + b * B_TRACK_N_KINDS;
  SegBody *s = c->bodies + b * B_TRACK_N_KINDS;
  guint *slot = c->pub.segment + b * B_TRACK_N_KINDS;
  BoneHot *hot = &c->bone_hot[b];
  BoneHead *bh = &c->bone_heads[b];
  gboolean vectors = FALSE;

  gboolean rotation_current = bh->serial[0] == tr[0]->serial && hot->rec != 0
                              && t >= hot->t0 && t < rot_t1 (hot);
  if (!rotation_current && !(bh->serial[0] == tr[0]->serial && next_segment (c, b, t)))
    {
      b_seg_fill_rotation (&h[0], &s[0], tr[0], t, interp_override, &slot[0], &c->tables[b],
                           &c->budget, c->epoch);
      hot->t0 = h[0].t0;
      bh->rot_times = (const double *) tr[0]->times->data;
      bh->rot_n = tr[0]->times->len;
      bh->rot_first = bh->rot_n ? bh->rot_times[0] : 0;
      bh->rot_last = bh->rot_n ? bh->rot_times[bh->rot_n - 1] : 0;
      double span = bh->rot_last - bh->rot_first;
      bh->rot_scale = bh->rot_n >= 2 && span > 0 && isfinite (span) ? (bh->rot_n - 1) / span : 0;
      bh->from_table = s[0].entry != NULL;
      if (s[0].entry)
        hot->rec = (guintptr) s[0].entry;
      else
        {
          /* The playing loop reads an arc or a key from one place: the body's own entry,
           * where the fill put them. Stamp 0: never current. */
          SegEntry *own = &s[0].own;
          own->word = (guint64) h[0].kind << 61;
          own->t1 = h[0].t1;
          if (h[0].kind == SEG_ARC && s[0].arc[0] != &own->arc)
            own->arc = *s[0].arc[0];
          hot->rec = (guintptr) own;
        }
    }
  for (guint k = 1; k < B_TRACK_N_KINDS; k++)
    if (!seg_current (&h[k], tr[k], t))
      {
        b_seg_fill_vector (&h[k], &s[k], tr[k], t, interp_override, &slot[k]);
        vectors = TRUE;
      }

  if (vectors || bh->serial[1] != h[1].serial || bh->serial[2] != h[2].serial)
    {
      bh->vector_lo = MAX (h[1].t0, h[2].t0);
      bh->vector_hi = MIN (h[1].t1, h[2].t1);
      /* A NaN record (NaN t) makes the bone's range NaN too: it never matches. */
      if (isnan (h[1].t0) || isnan (h[2].t0))
        bh->vector_lo = bh->vector_hi = NAN;
      bh->rest_vectors = h[1].kind == SEG_EMPTY && h[2].kind == SEG_EMPTY;
      bh->vectors_fixed = bh->vector_lo == -INFINITY && bh->vector_hi == INFINITY;
    }
  for (guint k = 1; k < B_TRACK_N_KINDS; k++)
    bh->serial[k] = h[k].serial;
  bh->serial[0] = tr[0]->serial;
  finish_bone (c, b);
}

/* Bone b's records brought up to t when its range no longer holds, or (check_serials) when
 * one of its tracks may have changed. */
static inline __attribute__ ((always_inline)) void
update_bone (Cursor *c, guint b, BTrack *const *tr, double t, int interp_override,
             gboolean check_serials)
{
  BoneHot *hot = &c->bone_hot[b];
  BoneHead *bh = &c->bone_heads[b];
  gboolean same = TRUE;

  if (check_serials)
    same = (bh->serial[0] == tr[0]->serial) & (bh->serial[1] == tr[1]->serial)
           & (bh->serial[2] == tr[2]->serial);
  if (same && (t >= hot->lo) & (t < hot->hi))
    return;
  if (same && hot->rec != 0 && ((t >= bh->vector_lo) & (t < bh->vector_hi))
      && (next_segment (c, b, t) || seek_segment (c, b, t)))
    finish_bone (c, b);
  else
    refill_bone (c, b, tr, t, interp_override);
}

/* A seek of a bone whose record is in its table and whose vectors are the same at every
 * time (HOT_STEP): the segment of t found as seek_segment finds it, and taken when its entry
 * is an arc or a held key, without the general path's checks of the other channels (their
 * records hold at every time) and of the serials (the caller's pose has none to check).
 * FALSE for the clamped ends and everything else, which the general path takes. */
static G_NO_INLINE gboolean
seek_step (Cursor *c, BoneHot *hot, double t)
{
  guint b = (guint) (hot - c->bone_hot);
  const BoneHead *bh = &c->bone_heads[b];
  const SegTable *table = &c->tables[b];
  guint n = bh->rot_n;
  const double *times = bh->rot_times;

  if (n < 2 || table->len != n - 1 || !(t > bh->rot_first) || !(t < bh->rot_last))
    return FALSE;
  /* Evenly spaced keys (mocap, baked clips) put t in segment (t - first) scale: its time and
   * its entry are then the only loads, and the first can start at once (b_find_segment's
   * guess waits for the first and last times and a division). Else, and for uneven keys,
   * b_find_segment (not from the cursor's segment: the step above has tried its successor,
   * and a seek rarely lands next to it). Either way the one segment with
   * times[i] <= t < times[i + 1]. */
  double g = (t - bh->rot_first) * bh->rot_scale;
  guint i = g >= 0 && g < (double) (n - 1) ? (guint) g : 0;
  if (!(times[i] <= t && t < times[i + 1]))
    i = b_find_segment (times, n, t, NULL);
  c->pub.segment[b * B_TRACK_N_KINDS] = i;
  const SegEntry *cur = hot_rec (hot), *e = &table->entries[i];
  if (((e->word ^ cur->word) & SEG_STAMP_MASK) != 0 || b_seg_entry_kind (e) - SEG_KEY > 1u)
    return FALSE;
  hot->lo = hot->t0 = times[i];
  hot->hi = e->t1;
  hot->rec = (guintptr) e | (hot->rec & HOT_FLAGS);
  return TRUE;
}

/* Bone b's rotation when its record is neither an arc, a held key nor squad (the general
 * code, an empty track), and its translation and scale when they are not the rest values:
 * out of the loop below, which they would otherwise crowd. */
static G_NO_INLINE BQuat
rotation_other (Cursor *c, const BBoneTracks *tracks, const BBone *bone, guint b, double t,
                int interp_override)
{
  return b_seg_rotation (&c->heads[b * B_TRACK_N_KINDS], &c->bodies[b * B_TRACK_N_KINDS],
                         tracks[b].tracks[0], t, bone->rest_rotation, bone->order,
                         interp_override, &c->pub.segment[b * B_TRACK_N_KINDS]);
}

static G_NO_INLINE void
vectors_other (Cursor *c, const BBoneTracks *tracks, const BBone *bone, guint b, double t,
               int interp_override, BTransform *l)
{
  BTrack *const *tr = tracks[b].tracks;
  const SegHead *h = c->heads + b * B_TRACK_N_KINDS;
  const SegBody *s = c->bodies + b * B_TRACK_N_KINDS;
  guint *slot = c->pub.segment + b * B_TRACK_N_KINDS;

  l->translation = b_seg_vector (&h[1], &s[1], tr[1], t, bone->rest_translation,
                                 interp_override, &slot[1]);
  l->scale = b_seg_vector (&h[2], &s[2], tr[2], t, bone->rest_scale, interp_override,
                           &slot[2]);
}

/* One pose through the cursor. check_serials FALSE when every track is known to be the one
 * the records were made from (Cursor.seen_tracks): then only the time ranges are compared. */
static inline __attribute__ ((always_inline)) void
sample_bones (Cursor *c, const BBoneTracks *tracks, const BBone *bones, guint n, double t,
              int interp_override, BPose *pose, gboolean check_serials)
{
  /* Pointers stepped along rather than indexed: the index's multiplications (by 80, 104)
   * were a tenth of the loop's instructions; the bone's index only on the rare paths. */
  BoneHot *hot = c->bone_hot, *end = c->bone_hot + n;
  BTransform *l = pose->local;
  const BBone *bone = bones;
  /* An arc to evaluate waits here for the next one, and the two go together (b_arc_eval2). */
  const Arc *pending = NULL;
  double pending_dt = 0;
  BQuat *pending_out = NULL;
  for (; hot < end; hot++, l++, bone++)
    {
      if (check_serials)
        {
          guint b = (guint) (hot - c->bone_hot);
          update_bone (c, b, tracks[b].tracks, t, interp_override, TRUE);
        }
      else if (G_UNLIKELY (!((t >= hot->lo) & (t < hot->hi))))
        {
          /* Forward playback into the next segment, an arc or a key from the table, the
           * vectors constant: the step every other frame at 60 Hz over 30 Hz keys, so it
           * reads only this record and the two entries. hi is rec's end here. */
          const SegEntry *cur = hot_rec (hot), *e = cur + 1;
          gboolean next = (t >= hot->hi) & (t < e->t1);
          if ((hot->rec & HOT_STEP) && next && ((e->word ^ cur->word) & SEG_STAMP_MASK) == 0
              && b_seg_entry_kind (e) - SEG_KEY <= 1u)
            {
              hot->lo = hot->t0 = hot->hi;
              hot->hi = e->t1;
              hot->rec = (guintptr) e | (hot->rec & HOT_FLAGS);
              /* The entry after the last is the table's spare: prefetching it is harmless. */
              __builtin_prefetch (e + 1);
              __builtin_prefetch ((const char *) (e + 2) - 1);
            }
          /* The next segment of another kind (squad) is the general path's, as is a seek
           * of any other bone. */
          else if (!(hot->rec & HOT_STEP) || next || !seek_step (c, hot, t))
            {
              guint b = (guint) (hot - c->bone_hot);
              update_bone (c, b, tracks[b].tracks, t, interp_override, FALSE);
            }
        }

      guintptr word = hot->rec;
      const SegEntry *rec = (const SegEntry *) (word & ~HOT_FLAGS);
      guint32 kind = b_seg_entry_kind (rec);
      if (G_LIKELY (kind == SEG_ARC))
        {
          if (G_UNLIKELY (t == hot->t0))
            l->rotation = rec->arc.start;
          else if (pending)
            {
              b_arc_eval2 (pending, pending_dt, &rec->arc, t - hot->t0, pending_out,
                           &l->rotation);
              pending = NULL;
            }
          else
            pending = &rec->arc, pending_dt = t - hot->t0, pending_out = &l->rotation;
        }
      else if (kind == SEG_KEY)
        l->rotation = rec->arc.start;
      else if (kind == SEG_SQUAD)
        {
          guint b = (guint) (hot - c->bone_hot);
          l->rotation = b_seg_squad (&c->heads[b * B_TRACK_N_KINDS],
                                     &c->bodies[b * B_TRACK_N_KINDS], t);
        }
      else
        l->rotation = rotation_other (c, tracks, bone, (guint) (hot - c->bone_hot), t,
                                      interp_override);
      if (G_LIKELY (word & HOT_REST_VECTORS))
        {
          l->translation = bone->rest_translation;
          l->scale = bone->rest_scale;
        }
      else
        vectors_other (c, tracks, bone, (guint) (hot - c->bone_hot), t, interp_override, l);
    }
  if (pending)
    *pending_out = b_arc_eval (pending, pending_dt);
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
  /* Nothing to sample; and an empty clip's track array may be NULL, which memcmp, memcpy and
   * pointer steps below must not see. */
  if (n == 0)
    return;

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
  /* Read before the tracks: a change made after this read gives a later serial. */
  guint64 latest = b_track_serial_latest ();
  if (latest != 0 && c->seen_serial == latest && c->seen_n == n
      && memcmp (c->seen_tracks, tracks, n * sizeof (BBoneTracks)) == 0)
    sample_bones (c, tracks, bones, n, t, interp_override, pose, FALSE);
  else
    {
      sample_bones (c, tracks, bones, n, t, interp_override, pose, TRUE);
      memcpy (c->seen_tracks, tracks, n * sizeof (BBoneTracks));
      c->seen_n = n;
      c->seen_serial = latest;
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
