/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sampling one track: segment lookup (cursor or binary search), the four interpolations,
 * multi-turn arcs, and the segment records (sample-private.h) the cursor caches, which every
 * sample goes through so that cached and uncached sampling give the same bits. */
#include "sample-private.h"

#include <string.h>

/* How many keys back the Euler interpolation looks for a key whose hint still matches,
 * unrolling the triples from there. Unbounded, a track without hints would cost O(n) per
 * sample; the window keeps it O(1) and only decides which equivalent triple (2 pi apart)
 * a long hint-less run lerps through. */
#define EULER_WINDOW 8

double
b_clip_map_time (const BClip *clip, double t)
{
  g_return_val_if_fail (clip != NULL, t);

  double d = clip->duration;
  if (!clip->loop || !(d > 0) || !isfinite (d) || !isfinite (t) || (t >= 0 && t < d))
    return t;
  /* + 0.0 turns fmod's -0 (t a negative multiple of d) into 0. */
  double m = fmod (t, d) + 0.0;
  if (m < 0)
    m += d;
  /* -1e-20 + d rounds to d, which is outside [0, d). */
  if (m >= d)
    m = 0;
  return m;
}

/* Where t falls: -1 for "key *index exactly" (clamped ends and key times), else 0 and the
 * segment in *index with u its parameter. n >= 1. */
static inline int
locate (const BTrack *track, double t, guint *cursor, guint *index, double *u)
{
  const double *times = (const double *) track->times->data;
  guint n = track->times->len;

  /* !(t > first) also catches NaN, which plays the first key. */
  if (!(t > times[0]))
    {
      if (cursor)
        *cursor = 0;
      *index = 0;
      return -1;
    }
  if (t >= times[n - 1])
    {
      if (cursor)
        *cursor = n - 1;
      *index = n - 1;
      return -1;
    }
  guint i = b_find_segment (times, n, t, cursor);
  *index = i;
  if (t == times[i])
    return -1;
  double span = times[i + 1] - times[i];
  /* Keys more than DBL_MAX apart (-1e308 and 1e308): halved, the differences stay finite. */
  if (G_UNLIKELY (!isfinite (span)))
    *u = (t * 0.5 - times[i] * 0.5) / (times[i + 1] * 0.5 - times[i] * 0.5);
  else
    *u = (t - times[i]) / span;
  return 0;
}

static inline BQuat
quat_scale_add (BQuat acc, BQuat q, double s)
{
  acc.x += q.x * s;
  acc.y += q.y * s;
  acc.z += q.z * s;
  acc.w += q.w * s;
  return acc;
}

/* The triple key i lerps from: its hint while it matches, else the closest triple to the
 * previous key's, unrolled from the last matching hint (or the window's start). */
static BEuler
key_triple (const BTrack *track, guint i, BEulerOrder order)
{
  guint lo = i > EULER_WINDOW ? i - EULER_WINDOW : 0;
  guint j = i;
  while (j > lo && !b_key_hint_matches (b_track_key (track, j), order))
    j--;

  const BKey *kj = b_track_key (track, j);
  BEuler e = b_key_hint_matches (kj, order) ? kj->hint : b_euler_from_quat (kj->value.q, order);
  for (guint k = j + 1; k <= i; k++)
    e = b_euler_from_quat_hint (b_track_key (track, k)->value.q, order, e);
  return e;
}

static BQuat
sample_euler (const BTrack *track, guint i, BEulerOrder order, double u)
{
  const BKey *k0 = b_track_key (track, i);
  const BKey *k1 = b_track_key (track, i + 1);
  BEuler e0 = key_triple (track, i, order);
  BEuler e1
      = b_key_hint_matches (k1, order) ? k1->hint : b_euler_from_quat_hint (k1->value.q, order, e0);
  BQuat q = b_euler_to_quat (b_euler_lerp (e0, e1, u), order);

  /* The Euler path is continuous in quaternion space; one sign for the whole segment makes it
   * start at the key as stored. */
  if (b_quat_dot (b_euler_to_quat (e0, order), k0->value.q) < 0)
    q = b_quat_negate (q);
  return q;
}

static BQuat
sample_squad (const BTrack *track, guint i, double u)
{
  guint n = b_track_n_keys (track);
  BQuat q0 = b_track_key (track, i)->value.q;
  BQuat q1 = b_quat_align (b_track_key (track, i + 1)->value.q, q0);
  /* At the ends the key itself stands in for the missing neighbour. */
  BQuat qp = i > 0 ? b_quat_align (b_track_key (track, i - 1)->value.q, q0) : q0;
  BQuat qn = i + 2 < n ? b_quat_align (b_track_key (track, i + 2)->value.q, q1) : q1;
  BQuat s0 = b_quat_squad_control (qp, q0, q1);
  BQuat s1 = b_quat_squad_control (q0, q1, qn);
  return b_quat_squad (q0, q1, s0, s1, u);
}

/* atan (k / 8) for k = 0..8, each as the double nearest and the rest (computed from the
 * series in exact rational arithmetic), so the sum below keeps every bit. */
static const double atan_eighths[9][2] = {
  { 0.0, 0.0 },
  { 0.12435499454676144, -3.1253241424539383e-18 },
  { 0.24497866312686414, 1.0698755618734451e-17 },
  { 0.35877067027057225, -2.4623815582638635e-17 },
  { 0.4636476090008061, 2.2698777452961687e-17 },
  { 0.5585993153435624, -5.4556305485916264e-18 },
  { 0.6435011087932844, 1.5834785051444286e-17 },
  { 0.7188299996216245, -2.1478388444491265e-17 },
  { 0.7853981633974483, 3.061616997868383e-17 },
};

/* atan (z) for z in [0, 1], under two ulps, without libm: with c the nearest eighth,
 * atan z = atan c + atan u, u = (z - c) / (1 + z c), and |u| <= 1/16, where the Taylor series
 * to u^13 leaves less than 2^-56 of u (the next term is u^15 / 15). A table index, not a
 * branch: random angles would make a branch unpredictable. */
static inline double
atan_unit (double z)
{
  int k = (int)(z * 8 + 0.5);
  double c = k * 0.125;
  double u = (z - c) / (1 + z * c), w = u * u, w2 = w * w;
  double q = (-1.0 / 3 + w * (1.0 / 5))
             + w2 * ((-1.0 / 7 + w * (1.0 / 9)) + w2 * (-1.0 / 11 + w * (1.0 / 13)));

  return atan_eighths[k][0] + (u + (u * w * q + atan_eighths[k][1]));
}

double
b_atan2_positive (double y, double x)
{
  if (y <= x)
    return atan_unit (y / x);
  /* pi/2 - atan (x / y), pi/2 as the double nearest and the rest. */
  return (1.5707963267948966 - atan_unit (x / y)) + 6.123233995736766e-17;
}

/* The constants of the slerp segment from key value a to b over [t0, t1]: the arc after the
 * hemisphere flip, from a towards the part of b orthogonal to it. Its angle comes from the
 * inline atan above: no libm call, which made a seek (a new segment for every bone) cost
 * several times a step. */
void
b_arc_make (Arc *arc, double t0, double t1, BQuat a, BQuat b)
{
  double d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
  BQuat f = d < 0 ? b_quat_negate (b) : b;
  double ad = fabs (d);
  BQuat p = { f.x - ad * a.x, f.y - ad * a.y, f.z - ad * a.z, f.w - ad * a.w };
  double s = sqrt (p.x * p.x + p.y * p.y + p.z * p.z + p.w * p.w);

  arc->start = a;
  if (!(s > 0) || !isfinite (s) || !isfinite (ad))
    {
      arc->perp = (BQuat){ 0, 0, 0, 0 };
      arc->rate = 0;
      return;
    }
  double theta = b_atan2_positive (s, ad);
  arc->perp = (BQuat){ p.x / s, p.y / s, p.z / s, p.w / s };
  arc->rate = theta / (2 * (t1 - t0));
}

static BQuat
sample_arc (const BTrack *track, guint i, double t)
{
  Arc arc;

  b_arc_make (&arc, b_track_time (track, i), b_track_time (track, i + 1),
              b_track_key (track, i)->value.q, b_track_key (track, i + 1)->value.q);
  return b_arc_eval (&arc, t - b_track_time (track, i));
}

static BQuat
rotation_segment (const BTrack *track, guint i, double t, double u, BEulerOrder order, int mode)
{
  const BKey *k0 = b_track_key (track, i);
  const BKey *k1 = b_track_key (track, i + 1);

  if (mode == B_INTERP_HOLD)
    return k0->value.q;
  if (G_UNLIKELY (k0->turns != 0))
    {
      BVec3 axis;
      double angle;
      if (!b_track_segment_arc (track, i, &axis, &angle))
        return k0->value.q;
      return b_quat_normalize (b_quat_mul (b_quat_from_axis_angle (axis, u * angle), k0->value.q));
    }
  switch (mode)
    {
    case B_INTERP_EULER:
      if (b_euler_order_is_valid (order))
        return sample_euler (track, i, order, u);
      break;
    case B_INTERP_CUBIC:
      if (k0->has_tangents)
        {
          double dt = b_track_time (track, i + 1) - b_track_time (track, i);
          double h00, h10, h01, h11;
          BQuat p = { 0, 0, 0, 0 };
          b_hermite_basis (u, &h00, &h10, &h01, &h11);
          p = quat_scale_add (p, k0->value.q, h00);
          p = quat_scale_add (p, k0->out_tangent, h10 * dt);
          p = quat_scale_add (p, k1->value.q, h01);
          if (k1->has_tangents)
            p = quat_scale_add (p, k1->in_tangent, h11 * dt);
          return b_quat_normalize (p);
        }
      return sample_squad (track, i, u);
    default:
      break;
    }
  return sample_arc (track, i, t);
}

BQuat
b_seg_rotation_slow (const BTrack *track, double t, BEulerOrder order, int interp_override,
                     guint *slot)
{
  guint i;
  double u;

  if (locate (track, t, slot, &i, &u) < 0)
    return b_track_key (track, i)->value.q;
  int mode = interp_override >= 0 ? interp_override : b_track_key (track, i)->interp;
  return rotation_segment (track, i, t, u, order, mode);
}

/* The part of a fill common to both kinds: the clamped ends (SEG_KEY) or the segment of t,
 * with its times and first key. FALSE when the record is complete. */
static gboolean
seg_locate (SegHead *head, SegBody *body, const BTrack *track, double t, guint *slot)
{
  const double *times = (const double *) track->times->data;
  guint n = track->times->len, i;

  head->serial = track->serial;
  head->index = 0;
  body->span = 0;
  body->arc[0] = body->arc[1] = NULL;
  body->entry = NULL;
  if (n == 0)
    {
      head->kind = SEG_EMPTY;
      head->t0 = -INFINITY;
      head->t1 = INFINITY;
      return FALSE;
    }
  if (n == 1 || !(t >= times[0]) || t >= times[n - 1])
    {
      /* One key, or clamped before the first (NaN too: it plays the first key) or after the
       * last. A NaN record never matches again, its comparisons being false. */
      gboolean last = n > 1 && t >= times[n - 1];
      i = last ? n - 1 : 0;
      head->kind = SEG_KEY;
      head->index = i;
      body->own.arc.start = b_track_key (track, i)->value.q;
      head->t0 = last ? times[i] : -INFINITY;
      head->t1 = n == 1 || last ? INFINITY : times[0];
      if (isnan (t))
        head->t0 = head->t1 = NAN;
      if (slot)
        *slot = i;
      return FALSE;
    }
  i = t == times[0] ? 0 : b_find_segment (times, n, t, slot);
  if (slot)
    *slot = i;
  head->index = i;
  head->t0 = times[i];
  head->t1 = times[i + 1];
  body->span = times[i + 1] - times[i];
  return TRUE;
}

/* Makes the table n_segments long (its entries zeroed) unless it is; FALSE when that would go
 * over the budget. */
static gboolean
table_grow (SegTable *table, gsize *budget, guint n_segments)
{
  if (table->len < n_segments)
    {
      /* One more than the segments, never filled: the cursor's forward step reads the entry
       * after the last one, and finds it not current. */
      gsize old = table->len ? (table->len + 1) * sizeof (SegEntry) : 0;
      gsize want = (n_segments + 1) * sizeof (SegEntry);
      if (want - old > *budget)
        return FALSE;
      /* Zeroed entries have stamp 0, which no track has. */
      g_aligned_free (table->entries);
      table->entries = g_aligned_alloc0 (n_segments + 1, sizeof (SegEntry), 64);
      table->len = n_segments;
      *budget -= want - old;
    }
  return TRUE;
}

/* The table entry of segment i, or NULL (no table, or over the budget). */
static SegEntry *
table_entry (SegTable *table, gsize *budget, guint n_segments, guint i)
{
  if (table == NULL)
    return NULL;
  if (table->len < n_segments && !table->revisited)
    {
      gboolean again = table->visited && i <= table->last;
      table->visited = TRUE;
      table->last = i;
      if (!again)
        return NULL;
      table->revisited = TRUE;
    }
  if (table->len < n_segments && !table_grow (table, budget, n_segments))
    return NULL;
  return &table->entries[i];
}

void
b_seg_table_reserve (SegTable *table, gsize *budget, const BTrack *track)
{
  guint n = b_track_n_keys (track);

  if (table->entries == NULL && n >= 2 && table_grow (table, budget, n - 1))
    table->visited = table->revisited = TRUE;
}

/* Squad's second arc for segment i in the table, or NULL. */
static Arc *
table_second (SegTable *table, gsize *budget, guint n_segments, guint i)
{
  if (table->len_second < n_segments)
    {
      gsize old = table->len_second * sizeof (Arc), want = n_segments * sizeof (Arc);
      if (want - old > *budget)
        return NULL;
      table->second = g_renew (Arc, table->second, n_segments);
      table->len_second = n_segments;
      *budget -= want - old;
    }
  return &table->second[i];
}

/* What a fill computes from the keys of segment i (head->t0, t1, span set), into arcs. */
static void
fill_from_keys (SegHead *head, SegBody *body, const BTrack *track, int interp_override,
                Arc *arcs[2])
{
  guint i = head->index, n = b_track_n_keys (track);
  const BKey *k0 = b_track_key (track, i);
  int mode = interp_override >= 0 ? interp_override : k0->interp;

  body->own.arc.start = k0->value.q;
  head->kind = SEG_SLOW;
  if (mode == B_INTERP_HOLD)
    head->kind = SEG_KEY;
  else if (k0->turns != 0 || !isfinite (body->span))
    return;
  else if (mode == B_INTERP_SLERP)
    {
      head->kind = SEG_ARC;
      b_arc_make (arcs[0], head->t0, head->t1, k0->value.q, b_track_key (track, i + 1)->value.q);
    }
  else if (mode == B_INTERP_CUBIC && !k0->has_tangents)
    {
      /* Squad's controls, as sample_squad makes them, once per segment; its two inner
       * slerps become arcs. They must not flip hemispheres (the controls are built for the
       * signs given): arcs flip, so a pair of controls more than a quarter turn apart (4D)
       * stays on the general code. */
      BQuat q0 = k0->value.q, a1 = b_quat_align (b_track_key (track, i + 1)->value.q, q0);
      BQuat qp = i > 0 ? b_quat_align (b_track_key (track, i - 1)->value.q, q0) : q0;
      BQuat qn = i + 2 < n ? b_quat_align (b_track_key (track, i + 2)->value.q, a1) : a1;
      BQuat s0 = b_quat_squad_control (qp, q0, a1), s1 = b_quat_squad_control (q0, a1, qn);
      if (b_quat_dot (s0, s1) >= 0)
        {
          head->kind = SEG_SQUAD;
          b_arc_make (arcs[0], head->t0, head->t1, q0, a1);
          b_arc_make (arcs[1], head->t0, head->t1, s0, s1);
        }
    }
}

void
b_seg_fill_rotation (SegHead *head, SegBody *body, const BTrack *track, double t,
                     int interp_override, guint *slot, SegTable *table, gsize *budget,
                     guint epoch)
{
  if (!seg_locate (head, body, track, t, slot))
    return;

  guint i = head->index, n = b_track_n_keys (track);
  guint64 stamp = b_seg_stamp (track->serial, epoch);
  SegEntry *e = table_entry (table, budget, n - 1, i);

  /* Playback enters the next segment soon: its entry (or its key, the first time round) is
   * fetched while this one plays. Without this every entry is a cache miss once the clip
   * outgrows the cache (a 10 s clip of 100 bones is megabytes of keys). */
  if (e && i + 2 < n)
    {
      __builtin_prefetch (e + 1);
      __builtin_prefetch ((const char *) (e + 2) - 1);
    }
  if (e && b_seg_entry_valid (e, stamp))
    {
      head->kind = b_seg_entry_kind (e);
      body->own.arc.start = e->arc.start;
      body->arc[0] = &e->arc;
      body->arc[1] = head->kind == SEG_SQUAD ? &table->second[i] : NULL;
      body->entry = e;
      return;
    }
  if (i + 2 < n)
    {
      const char *next = (const char *) b_track_key (track, i + 1);
      __builtin_prefetch (next);
      __builtin_prefetch (next + sizeof (BKey) - 1);
    }

  Arc *arcs[2] = { e ? &e->arc : &body->own.arc, &body->own2 };
  fill_from_keys (head, body, track, interp_override, arcs);
  if (head->kind == SEG_SQUAD && e)
    {
      Arc *second = table_second (table, budget, n - 1, i);
      if (second == NULL)
        {
          /* No room for the second arc: this segment is not kept. */
          body->own.arc = e->arc;
          arcs[0] = &body->own.arc;
          e = NULL;
        }
      else
        *second = body->own2, arcs[1] = second;
    }
  body->arc[0] = arcs[0];
  body->arc[1] = arcs[1];
  body->entry = e;
  if (e)
    {
      e->t1 = head->t1;
      e->arc.start = body->own.arc.start;
      e->word = stamp | (guint64) head->kind << 61;
    }
}

BQuat
b_seg_squad (const SegHead *head, const SegBody *body, double t)
{
  if (t == head->t0)
    return body->own.arc.start;

  double dt = t - head->t0, u = dt / body->span, h = 2 * u * (1 - u);
  BQuat p = b_arc_eval (body->arc[0], dt), r = b_arc_eval (body->arc[1], dt);
  /* The outer slerp of squad never flips either; within a hemisphere the series slerp is the
   * same path, without libm. */
  return b_quat_dot (p, r) >= 0 ? b_quat_slerp (p, r, h) : b_quat_slerp_long (p, r, h);
}

BQuat
b_sample_rotation (const BTrack *track, double t, BEulerOrder order, int interp_override,
                   guint *cursor)
{
  g_return_val_if_fail (track != NULL, b_quat_identity ());
  g_return_val_if_fail (interp_override < B_INTERP_N_MODES, b_quat_identity ());

  /* Through a segment record as b_sample_clip's cursor does, so both give the same bits. */
  SegHead head;
  SegBody body;
  b_seg_fill_rotation (&head, &body, track, t, interp_override, cursor, NULL, NULL, 0);
  return b_seg_rotation (&head, &body, track, t, b_quat_identity (), order, interp_override,
                         cursor);
}

/* Finite-difference slope (b - a) / dt, units per second. */
static inline BVec3
slope (BVec3 a, BVec3 b, double dt)
{
  BVec3 r = { (b.x - a.x) / dt, (b.y - a.y) / dt, (b.z - a.z) / dt };
  return r;
}

/* (1 - u) a + u b: never overflows for finite a and b (a convex combination), unlike the
 * a + (b - a) u that playback uses (exact at u = 0, but b - a overflows for huge keys). */
static double
safe_lerp (double a, double b, double u)
{
  return CLAMP ((1 - u) * a + u * b, -G_MAXDOUBLE, G_MAXDOUBLE);
}

static BVec3 vector_segment_raw (const BTrack *track, guint i, double u, int mode);

/* Keys near the double range (1e308) overflow the formulas (differences, tangents times dt):
 * such a segment plays as a straight line computed so that it cannot overflow, so sampling
 * never returns an infinity or a NaN. */
static BVec3
vector_segment (const BTrack *track, guint i, double u, int mode)
{
  BVec3 r = vector_segment_raw (track, i, u, mode);

  if (G_LIKELY (b_vec3_finite (r)))
    return r;
  BVec3 p0 = b_track_key (track, i)->value.v, p1 = b_track_key (track, i + 1)->value.v;
  return b_vec3 (safe_lerp (p0.x, p1.x, u), safe_lerp (p0.y, p1.y, u), safe_lerp (p0.z, p1.z, u));
}

/* The Hermite tangents of vector segment i (dt long): the keys' own, or non-uniform
 * Catmull-Rom, the slope between the neighbours, where at the ends the key itself is the
 * missing neighbour. */
static void
vector_tangents (const BTrack *track, guint i, double dt, BVec3 *m0, BVec3 *m1)
{
  const double *times = (const double *) track->times->data;
  guint n = b_track_n_keys (track);
  const BKey *k0 = b_track_key (track, i), *k1 = b_track_key (track, i + 1);
  BVec3 p0 = k0->value.v, p1 = k1->value.v;

  if (k0->has_tangents)
    {
      *m0 = b_vec3 (k0->out_tangent.x, k0->out_tangent.y, k0->out_tangent.z);
      *m1 = k1->has_tangents ? b_vec3 (k1->in_tangent.x, k1->in_tangent.y, k1->in_tangent.z)
                             : b_vec3 (0, 0, 0);
      return;
    }
  *m0 = i > 0 ? slope (b_track_key (track, i - 1)->value.v, p1, times[i + 1] - times[i - 1])
              : slope (p0, p1, dt);
  *m1 = i + 2 < n ? slope (p0, b_track_key (track, i + 2)->value.v, times[i + 2] - times[i])
                  : slope (p0, p1, dt);
}

static BVec3
vector_segment_raw (const BTrack *track, guint i, double u, int mode)
{
  const BKey *k0 = b_track_key (track, i);
  const BKey *k1 = b_track_key (track, i + 1);
  BVec3 p0 = k0->value.v, p1 = k1->value.v;

  if (mode == B_INTERP_HOLD)
    return p0;
  if (mode == B_INTERP_CUBIC)
    {
      const double *times = (const double *) track->times->data;
      double dt = times[i + 1] - times[i];
      BVec3 m0, m1;

      vector_tangents (track, i, dt, &m0, &m1);
      return b_vec_hermite (p0, m0, p1, m1, u, dt);
    }
  /* euler and slerp both mean a straight line for a vector */
  BVec3 r = { p0.x + (p1.x - p0.x) * u, p0.y + (p1.y - p0.y) * u, p0.z + (p1.z - p0.z) * u };
  return r;
}

BVec3
b_seg_vector_slow (const BTrack *track, double t, int interp_override, guint *slot)
{
  guint i;
  double u;

  if (locate (track, t, slot, &i, &u) < 0)
    return b_track_key (track, i)->value.v;
  int mode = interp_override >= 0 ? interp_override : b_track_key (track, i)->interp;
  return vector_segment (track, i, u, mode);
}

void
b_seg_fill_vector (SegHead *head, SegBody *body, const BTrack *track, double t,
                   int interp_override, guint *slot)
{
  if (!seg_locate (head, body, track, t, slot))
    return;

  guint i = head->index;
  const BKey *k0 = b_track_key (track, i), *k1 = b_track_key (track, i + 1);
  BVec3 p0 = k0->value.v, p1 = k1->value.v;
  int mode = interp_override >= 0 ? interp_override : k0->interp;

  body->own.arc.start = k0->value.q;
  head->kind = SEG_SLOW;
  if (mode == B_INTERP_HOLD)
    head->kind = SEG_KEY;
  else if (!isfinite (body->span))
    return;
  else if (mode == B_INTERP_CUBIC)
    {
      double dt = body->span;
      BVec3 m0, m1;

      vector_tangents (track, i, dt, &m0, &m1);
      head->kind = SEG_HERMITE;
      body->hermite.m0 = m0;
      body->hermite.p1 = p1;
      body->hermite.m1 = m1;
      body->hermite.dt = dt;
    }
  else
    {
      body->lerp.d = b_vec3 (p1.x - p0.x, p1.y - p0.y, p1.z - p0.z);
      head->kind = b_vec3_finite (body->lerp.d) ? SEG_LERP : SEG_SLOW;
    }
}

BVec3
b_sample_vector (const BTrack *track, double t, int interp_override, guint *cursor)
{
  BVec3 zero = { 0, 0, 0 };
  g_return_val_if_fail (track != NULL, zero);
  g_return_val_if_fail (interp_override < B_INTERP_N_MODES, zero);

  SegHead head;
  SegBody body;
  b_seg_fill_vector (&head, &body, track, t, interp_override, cursor);
  return b_seg_vector (&head, &body, track, t, zero, interp_override, cursor);
}
