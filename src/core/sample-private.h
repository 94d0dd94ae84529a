/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sampling internals shared by sample.c and sample-cursor.c: the segment record a cursor keeps
 * per channel (the derived sampling form of the segment being played) and its evaluation,
 * inline because it is the inner loop of every pose. Not installed, not API. */
#pragma once

#include "sample.h"

#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

G_BEGIN_DECLS

/* One slerp arc: q = cos 2x start + sin 2x perp with x = (t - t0) rate, perp the unit
 * quaternion orthogonal to start towards the end. The arc is at most a quarter turn (4D,
 * after the hemisphere flip), so x stays in [0, pi/4], where sincos_kernel is exact; the
 * double angle takes three operations. Described from its start, the key itself, a table
 * entry needs no copy of the key beside it (96 bytes instead of 128). */
typedef struct
{
  BQuat start, perp;
  double rate; /* half the arc's angle (4D) per second */
} Arc;

typedef enum
{
  SEG_EMPTY,   /* the track has no key: the caller's default (rest value, identity, zero) */
  SEG_KEY,     /* value (clamped ends, hold) */
  SEG_ARC,     /* slerp: arc[0] */
  SEG_SQUAD,   /* squad: slerp of arc[0] (q0 -> q1) and arc[1] (s0 -> s1) at 2u (1 - u) */
  SEG_LERP,    /* vectors: value + d u */
  SEG_HERMITE, /* vectors: Hermite through value, m0, p1, m1 */
  SEG_SLOW,    /* anything else (Euler, explicit rotation tangents, turns, huge spans): the
                * general code on the track itself, with the segment already found */
} SegKind;

/* What a cursor remembers of one channel: the segment [t0, t1) it sampled last and the
 * serial of the track it was made from; valid while the track's serial is unchanged and t
 * stays in [t0, t1). Split in two arrays: this head, which every sample reads (small, so a
 * pose's worth stays in L1), and the body, which only animated channels read. */
typedef struct
{
  guint64 serial; /* 0: nothing (a zeroed head also has t0 = t1, so it never matches) */
  double t0, t1;
  guint32 kind;  /* SegKind */
  guint32 index; /* the segment's first key */
} SegHead;

/* The derived sampling form of a rotation track, built as segments are first played and
 * kept by the cursor: per segment what a fill would compute from the keys (kind, end, first
 * key, arc; squad's second arc in a table of its own), behind a stamp (the track's serial and
 * the cursor's epoch). Forward playback enters a new segment every other frame at 60 Hz over
 * 30 Hz keys: without it each entry would recompute the arc's angle and read the keys again.
 * The segment's end is here so that stepping to the next entry reads nothing else. */
typedef struct SegEntry_
{
  guint64 word; /* the stamp (b_seg_stamp; 0: not computed) | the SegKind << 61 */
  double t1;    /* the segment's end, the track's times[i + 1] */
  Arc arc;      /* arc.start: the key at t0, as stored (SEG_KEY: the value held) */
  /* To 96 bytes: in a table (64-aligned) every entry then starts on a 32-byte boundary, so
   * the 16-byte loads of its quaternions never straddle two cache lines, as a quarter of them
   * did at 88 bytes (held keys played 15% slower than with the former 128). */
  double pad;
} SegEntry;

G_STATIC_ASSERT (sizeof (SegEntry) == 96);

/* Serials stay below 2^48 (one a microsecond for eight years), the epoch below 2^13: the
 * stamp leaves the top three bits to the kind. */
#define SEG_EPOCH_MASK 0x1fffu
#define SEG_STAMP_MASK ((G_GUINT64_CONSTANT (1) << 61) - 1)

static inline guint64
b_seg_stamp (guint64 serial, guint epoch)
{
  return serial | ((guint64) epoch << 48);
}

static inline guint32
b_seg_entry_kind (const SegEntry *e)
{
  return (guint32) (e->word >> 61);
}

static inline gboolean
b_seg_entry_valid (const SegEntry *e, guint64 stamp)
{
  return (e->word & SEG_STAMP_MASK) == stamp;
}

typedef struct
{
  /* The record's value and arc in the form of a table entry, which the cursor plays from
   * when the table has none: own.arc.start is the key at t0, returned as stored at t0
   * (vectors: x, y, z), the rest of own.arc the arc made here; own.word and own.t1 are the
   * cursor's to set. */
  SegEntry own;
  double span; /* t1 - t0, finite: u = (t - t0) / span, as the general code computes it */
  const Arc *arc[2]; /* SEG_ARC: arc[0]; SEG_SQUAD: arc[0] (q0 -> q1), arc[1] (s0 -> s1); in
                      * the cursor's table, in own.arc or in own2 */
  const struct SegEntry_ *entry; /* the table entry this record was taken from, or NULL */
  union
  {
    Arc own2;
    struct
    {
      BVec3 d; /* p1 - p0 */
    } lerp;
    struct
    {
      BVec3 m0, p1, m1;
      double dt;
    } hermite;
  };
} SegBody;

typedef struct
{
  SegEntry *entries; /* len + 1: one per segment and a last one never current, 64-aligned */
  Arc *second;       /* len_second: squad's s0 -> s1 arcs */
  guint len, len_second;
  /* Made only once the track is played over again (a segment entered at or before the last
   * one): a single forward pass, as an export makes, would pay for its memory and never
   * read it. */
  guint last;
  guint8 visited, revisited;
} SegTable;

/* What one cursor's tables may hold in all (the whole clip for playback that loops over it:
 * a 1000-bone clip of 300 keys a bone takes 29 MB of 96-byte entries); tracks beyond it are
 * sampled with the same arithmetic, recomputed per segment entered. */
#define SEG_TABLE_BYTES ((gsize) 64 << 20)

typedef double BV2d __attribute__ ((vector_size (16)));

/* sin x for |x| <= 0.8 (pi / 4 and a little), to within an ulp: its Taylor series to x^15,
 * whose next term is below 7e-17 there, in z^2 steps (Estrin) rather than z steps, which
 * halves the dependency chain of the inner loop of forward playback. For |x| <= 1/8, the
 * arcs of sampled motion (x is a quarter of the rotation angle the segment has swept so far),
 * the series stops at x^9: the terms left out are below 2.4e-17 of sin x, a fifth of an ulp,
 * and half of the work is saved. */
#define B_SIN_SHORT (1.0 / 64) /* x^2 up to which the short series is exact */

static inline double
b_sin_kernel (double x)
{
  double z = x * x, z2 = z * z, p;
  double a01 = -1.0 / 6 + z * (1.0 / 120), a23 = -1.0 / 5040 + z * (1.0 / 362880);
  if (G_LIKELY (z <= B_SIN_SHORT))
    p = a01 + z2 * a23;
  else
    {
      double a45 = -1.0 / 39916800 + z * (1.0 / 6227020800.0), a6 = -1.0 / 1307674368000.0;
      p = a01 + z2 * (a23 + z2 * (a45 + z2 * a6));
    }
  return x + x * z * p;
}

/* sin and cos of |x| <= 0.8, to within an ulp or so: cos as the root of 1 - sin^2, which is
 * at least 0.48 there, so the root is as exact as its input; three instructions instead of a
 * second series, and the same ones for two arcs at once (b_arc_eval2). */
static inline void
b_sincos_kernel (double x, double *s, double *c)
{
  double sx = b_sin_kernel (x);
  *s = sx;
  *c = sqrt (1 - sx * sx);
}

/* The arc at sin 2x, cos 2x. */
static inline BQuat
b_arc_combine (const Arc *arc, double s2, double c2)
{
  BV2d m01, m23, t01, t23;
  BQuat r;
  const BV2d vc = { c2, c2 }, vs = { s2, s2 };

  memcpy (&m01, &arc->start.x, sizeof m01);
  memcpy (&m23, &arc->start.z, sizeof m23);
  memcpy (&t01, &arc->perp.x, sizeof t01);
  memcpy (&t23, &arc->perp.z, sizeof t23);
  m01 = vc * m01 + vs * t01;
  m23 = vc * m23 + vs * t23;
  memcpy (&r.x, &m01, sizeof m01);
  memcpy (&r.z, &m23, sizeof m23);
  return r;
}

static inline BQuat
b_arc_eval (const Arc *arc, double dt)
{
  double s, c;

  b_sincos_kernel (dt * arc->rate, &s, &c);
  /* cos 2x as 1 - 2 s^2: no cancellation for the small arcs of sampled motion, and within
   * an ulp of 1 (absolute) near a quarter turn; sin 2x within two. */
  return b_arc_combine (arc, (s + s) * c, 1 - (s + s) * s);
}

/* b_arc_eval of two arcs, *ra = arc a at dta and *rb = arc b at dtb: for the short series,
 * the same operations lane by lane in one vector (SSE2), which gives the same bits. Where
 * the compiler may fuse multiplies and adds (FMA), it could fuse the lanes and the scalar
 * code differently, and where scalar doubles are computed wider (x87), they differ too:
 * there, and on other targets, one arc after the other. */
static inline void
b_arc_eval2 (const Arc *a, double dta, const Arc *b, double dtb, BQuat *ra, BQuat *rb)
{
#if defined(__SSE2__) && !defined(__FMA__) && !defined(__FP_FAST_FMA)                          \
    && defined(__FLT_EVAL_METHOD__) && __FLT_EVAL_METHOD__ == 0
  const BV2d x = { dta * a->rate, dtb * b->rate };
  const BV2d z = x * x;
  if (G_LIKELY ((z[0] <= B_SIN_SHORT) & (z[1] <= B_SIN_SHORT)))
    {
      const BV2d z2 = z * z;
      const BV2d a01 = -1.0 / 6 + z * (1.0 / 120), a23 = -1.0 / 5040 + z * (1.0 / 362880);
      const BV2d p = a01 + z2 * a23;
      const BV2d s = x + x * z * p;
      const BV2d c = _mm_sqrt_pd (1 - s * s);
      const BV2d s2 = (s + s) * c, c2 = 1 - (s + s) * s;
      *ra = b_arc_combine (a, s2[0], c2[0]);
      *rb = b_arc_combine (b, s2[1], c2[1]);
      return;
    }
#endif
  *ra = b_arc_eval (a, dta);
  *rb = b_arc_eval (b, dtb);
}

/* The segment i (times[i] <= t < times[i + 1]) for times[0] < t < times[n - 1], n >= 2:
 * the cursor's segment or the next one in O(1), else a binary search. */
static inline guint
b_find_segment (const double *times, guint n, double t, guint *cursor)
{
  if (cursor)
    {
      guint c = *cursor;
      if (c + 1 < n && times[c] <= t)
        {
          if (t < times[c + 1])
            return c;
          if (c + 2 < n && t < times[c + 2])
            {
              *cursor = c + 1;
              return c + 1;
            }
        }
    }

  guint lo = 0, hi = n - 1; /* invariant: times[lo] <= t < times[hi] */
  /* Keys are mostly evenly spaced (mocap, baked clips): the proportional guess is then the
   * segment or next to it, found with one or two loads instead of the log2 (n) dependent
   * ones of the bisection (each a likely cache miss on a seek). A wrong guess only narrows
   * the interval. */
  if (n > 4)
    {
      double span = times[n - 1] - times[0];
      double g = (t - times[0]) / span * (double) (n - 1);
      if (g >= 0 && g < (double) (n - 1))
        {
          guint i = (guint) g;
          if (times[i] <= t)
            {
              lo = i;
              if (t < times[i + 1])
                hi = i + 1;
              else if (i + 2 < n && t < times[i + 2])
                lo = i + 1, hi = i + 2;
              else
                lo = i + 1;
            }
          else
            {
              hi = i;
              if (i > 0 && times[i - 1] <= t)
                lo = i - 1;
            }
        }
    }
  while (hi - lo > 1)
    {
      guint mid = lo + (hi - lo) / 2;
      if (times[mid] <= t)
        lo = mid;
      else
        hi = mid;
    }
  if (cursor)
    *cursor = lo;
  return lo;
}

/* atan (y / x) for y, x >= 0, not both 0, to within an ulp, without libm (sample.c). */
double b_atan2_positive (double y, double x);
/* The arc from a to b (after the hemisphere flip) over [t0, t1]; equal keys give a constant. */
void b_arc_make (Arc *arc, double t0, double t1, BQuat a, BQuat b);

/* Fill the record for t from track (any t, any key count; slot: the cursor's segment index
 * or NULL; table: NULL, or the channel's table, which may grow by up to *budget bytes, with
 * entries stamped epoch). */
void b_seg_fill_rotation (SegHead *head, SegBody *body, const BTrack *track, double t,
                          int interp_override, guint *slot, SegTable *table, gsize *budget,
                          guint epoch);
/* Makes a table that has none yet for track's segments (within *budget), as the first seek
 * back into the track would (b_sample_cursor_prepare); one with entries stays as it is (the
 * cursor's records may point into them). */
void b_seg_table_reserve (SegTable *table, gsize *budget, const BTrack *track);
void b_seg_fill_vector (SegHead *head, SegBody *body, const BTrack *track, double t,
                        int interp_override, guint *slot);
/* The general code (SEG_SLOW, and the rare values the fast forms cannot give). */
BQuat b_seg_rotation_slow (const BTrack *track, double t, BEulerOrder order, int interp_override,
                           guint *slot);
BVec3 b_seg_vector_slow (const BTrack *track, double t, int interp_override, guint *slot);
BQuat b_seg_squad (const SegHead *head, const SegBody *body, double t);

static inline BQuat
b_seg_rotation (const SegHead *head, const SegBody *body, const BTrack *track, double t,
                BQuat empty, BEulerOrder order, int interp_override, guint *slot)
{
  /* Tests in order of likelihood rather than a switch: a jump table costs an indirect
   * branch per channel. */
  guint32 kind = head->kind;
  if (G_LIKELY (kind == SEG_ARC))
    {
      /* At the key itself its value as stored, not the arc's rounding of it. */
      if (G_UNLIKELY (t == head->t0))
        return body->own.arc.start;
      return b_arc_eval (body->arc[0], t - head->t0);
    }
  if (kind == SEG_KEY)
    return body->own.arc.start;
  if (kind == SEG_EMPTY)
    return empty;
  if (kind == SEG_SQUAD)
    return b_seg_squad (head, body, t);
  return b_seg_rotation_slow (track, t, order, interp_override, slot);
}

static inline gboolean
b_vec3_finite (BVec3 v)
{
  return isfinite (v.x) && isfinite (v.y) && isfinite (v.z);
}

static inline void
b_hermite_basis (double u, double *h00, double *h10, double *h01, double *h11)
{
  double u2 = u * u, u3 = u2 * u;
  *h00 = 2 * u3 - 3 * u2 + 1;
  *h10 = u3 - 2 * u2 + u;
  *h01 = -2 * u3 + 3 * u2;
  *h11 = u3 - u2;
}

static inline BVec3
b_vec_hermite (BVec3 p0, BVec3 m0, BVec3 p1, BVec3 m1, double u, double dt)
{
  double h00, h10, h01, h11;
  b_hermite_basis (u, &h00, &h10, &h01, &h11);
  h10 *= dt;
  h11 *= dt;
  BVec3 r = {
    h00 * p0.x + h10 * m0.x + h01 * p1.x + h11 * m1.x,
    h00 * p0.y + h10 * m0.y + h01 * p1.y + h11 * m1.y,
    h00 * p0.z + h10 * m0.z + h01 * p1.z + h11 * m1.z,
  };
  return r;
}

static inline BVec3
b_seg_vector (const SegHead *head, const SegBody *body, const BTrack *track, double t,
              BVec3 empty, int interp_override, guint *slot)
{
  guint32 kind = head->kind;
  if (G_LIKELY (kind == SEG_EMPTY))
    return empty;

  BVec3 p0 = { body->own.arc.start.x, body->own.arc.start.y, body->own.arc.start.z }, r;
  if (kind == SEG_KEY || t == head->t0)
    return p0;
  if (kind == SEG_LERP)
    {
      double u = (t - head->t0) / body->span;
      r = (BVec3){ p0.x + body->lerp.d.x * u, p0.y + body->lerp.d.y * u,
                   p0.z + body->lerp.d.z * u };
    }
  else if (kind == SEG_HERMITE)
    r = b_vec_hermite (p0, body->hermite.m0, body->hermite.p1, body->hermite.m1,
                       (t - head->t0) / body->span, body->hermite.dt);
  else
    return b_seg_vector_slow (track, t, interp_override, slot);
  /* Keys near the double range overflow these formulas: the general code has the safe
   * straight line for them. */
  if (G_UNLIKELY (!b_vec3_finite (r)))
    return b_seg_vector_slow (track, t, interp_override, slot);
  return r;
}

G_END_DECLS
