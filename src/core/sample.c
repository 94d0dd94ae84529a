/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sampling: segment lookup (cursor or binary search), the four interpolations, multi-turn
 * arcs, and world transforms through the hierarchy, without allocating per sample. */
#include "sample.h"

#include <math.h>
#include <string.h>

/* How many keys back the Euler interpolation looks for a key whose hint still matches,
 * unrolling the triples from there. Unbounded, a track without hints would cost O(n) per
 * sample; the window keeps it O(1) and only decides which equivalent triple (2 pi apart)
 * a long hint-less run lerps through. */
#define EULER_WINDOW 8

BPose *
b_pose_new (guint n_bones)
{
  BPose *pose = g_new0 (BPose, 1);
  pose->n_bones = n_bones;
  pose->local = g_new0 (BTransform, MAX (n_bones, 1));
  pose->world = g_new0 (BMat4, MAX (n_bones, 1));
  return pose;
}

void
b_pose_free (BPose *pose)
{
  if (pose == NULL)
    return;
  g_free (pose->local);
  g_free (pose->world);
  g_free (pose);
}

typedef double V2 __attribute__ ((vector_size (16)));

/* world = parent * translate (t) * rotate (q) * scale (s), written out: the hot loop of
 * every pose, so no BMat4 temporaries passed by value, and every input read into locals
 * before the first store (world and parent are rows of the same array, so the compiler would
 * otherwise reload the parent after each store). parent NULL: a root. */
static inline void
compose_world (BMat4 *restrict world, const BMat4 *restrict parent, const BTransform *l)
{
  BQuat q = l->rotation;
  double n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  /* 2 / |q|^2 keeps the matrix a rotation for a slightly non-unit quaternion. Within 1e-8 of
   * 1 that is 2 (2 - n2) to the last bit (the next term, 2 (1 - n2)^2, is below 1e-16), which
   * spares a division for every sampled rotation that is unit only to rounding. */
  double k = fabs (n2 - 1) < 1e-8 ? 2 * (2 - n2) : n2 > 0 ? 2 / n2 : 0;
  double x2 = q.x * k, y2 = q.y * k, z2 = q.z * k;
  double xx = q.x * x2, yy = q.y * y2, zz = q.z * z2;
  double xy = q.x * y2, xz = q.x * z2, yz = q.y * z2;
  double wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
  double m00 = 1 - yy - zz, m01 = xy - wz, m02 = xz + wy;
  double m10 = xy + wz, m11 = 1 - xx - zz, m12 = yz - wx;
  double m20 = xz - wy, m21 = yz + wx, m22 = 1 - xx - yy;
  double sx = l->scale.x, sy = l->scale.y, sz = l->scale.z;
  double tx = l->translation.x, ty = l->translation.y, tz = l->translation.z;
  double (*w)[4] = world->m;

  /* Unit scale, nearly every bone of every rig, skips nine multiplications by 1 (exact). */
  if (sx != 1 || sy != 1 || sz != 1)
    {
      m00 *= sx, m10 *= sx, m20 *= sx;
      m01 *= sy, m11 *= sy, m21 *= sy;
      m02 *= sz, m12 *= sz, m22 *= sz;
    }
  if (parent == NULL)
    {
      w[0][0] = m00, w[0][1] = m01, w[0][2] = m02, w[0][3] = tx;
      w[1][0] = m10, w[1][1] = m11, w[1][2] = m12, w[1][3] = ty;
      w[2][0] = m20, w[2][1] = m21, w[2][2] = m22, w[2][3] = tz;
    }
  else
    {
      /* Two columns at a time (SSE2, every x86-64; other targets split them): half the
       * instructions of the scalar product, and the same sums in the same order, so the same
       * bits (the + 0 of column 2 only turns a -0 into 0). */
      const V2 a0 = { m00, m01 }, b0 = { m02, tx };
      const V2 a1 = { m10, m11 }, b1 = { m12, ty };
      const V2 a2 = { m20, m21 }, b2 = { m22, tz };
      const double (*p)[4] = parent->m;
      V2 lo[3], hi[3];
      for (int r = 0; r < 3; r++)
        {
          V2 s0 = { p[r][0], p[r][0] }, s1 = { p[r][1], p[r][1] }, s2 = { p[r][2], p[r][2] };
          V2 t = { 0, p[r][3] };
          lo[r] = s0 * a0 + s1 * a1 + s2 * a2;
          hi[r] = s0 * b0 + s1 * b1 + s2 * b2 + t;
        }
      for (int r = 0; r < 3; r++)
        {
          memcpy (&w[r][0], &lo[r], sizeof lo[r]);
          memcpy (&w[r][2], &hi[r], sizeof hi[r]);
        }
    }
  w[3][0] = w[3][1] = w[3][2] = 0;
  w[3][3] = 1;
}

void
b_pose_compute_world (BPose *pose, const BSkeleton *skeleton)
{
  g_return_if_fail (pose != NULL);
  g_return_if_fail (skeleton != NULL);

  guint n = MIN (pose->n_bones, b_skeleton_n_bones (skeleton));
  const guint *order = (const guint *) skeleton->eval_order->data;
  guint n_order = skeleton->eval_order->len;
  const BBone *bones = (const BBone *) skeleton->bones->data;

  for (guint k = 0; k < n_order; k++)
    {
      guint b = order[k];
      if (b >= n)
        continue;
      int p = bones[b].parent;
      compose_world (&pose->world[b], p >= 0 && (guint) p < n ? &pose->world[p] : NULL,
                     &pose->local[b]);
    }
}

void
b_pose_set_rest (BPose *pose, const BSkeleton *skeleton)
{
  g_return_if_fail (pose != NULL);
  g_return_if_fail (skeleton != NULL);

  guint n = MIN (pose->n_bones, b_skeleton_n_bones (skeleton));
  for (guint b = 0; b < n; b++)
    {
      const BBone *bone = b_skeleton_bone (skeleton, b);
      pose->local[b].rotation = bone->rest_rotation;
      pose->local[b].translation = bone->rest_translation;
      pose->local[b].scale = bone->rest_scale;
    }
  b_pose_compute_world (pose, skeleton);
}

BVec3
b_pose_world_position (const BPose *pose, guint bone)
{
  BVec3 zero = { 0, 0, 0 };
  g_return_val_if_fail (pose != NULL, zero);
  g_return_val_if_fail (bone < pose->n_bones, zero);

  const BMat4 *w = &pose->world[bone];
  return b_vec3 (w->m[0][3], w->m[1][3], w->m[2][3]);
}

BQuat
b_pose_world_rotation (const BPose *pose, guint bone)
{
  g_return_val_if_fail (pose != NULL, b_quat_identity ());
  g_return_val_if_fail (bone < pose->n_bones, b_quat_identity ());

  /* The rotation part of the world matrix: scale divided out of the columns, and any shear
   * a non-uniform parent scale leaves removed by Gram-Schmidt. Exact to rounding when scales
   * are uniform. */
  const BMat4 *w = &pose->world[bone];
  BVec3 c0 = b_vec3 (w->m[0][0], w->m[1][0], w->m[2][0]);
  BVec3 c1 = b_vec3 (w->m[0][1], w->m[1][1], w->m[2][1]);
  c0 = b_vec3_normalize (c0);
  c1 = b_vec3_normalize (b_vec3_sub (c1, b_vec3_scale (c0, b_vec3_dot (c0, c1))));
  if (b_vec3_length (c0) == 0 || b_vec3_length (c1) == 0)
    return b_quat_identity ();
  BVec3 c2 = b_vec3_cross (c0, c1);

  BMat3 m = { { { c0.x, c1.x, c2.x }, { c0.y, c1.y, c2.y }, { c0.z, c1.z, c2.z } } };
  return b_quat_from_mat3 (m);
}

/* The derived sampling form: per rotation track, the constants of each slerp segment
 * (Arc), computed on first use and kept in the cursor. An entry holds a copy of what it was
 * computed from (the two key times and values) and is used only while those still equal the
 * track's, so the editable track stays the only copy that can change: an edit, a swapped
 * track or a different clip simply makes the entries it touches recompute. */
typedef struct
{
  double t0, t1;
  BQuat q0, q1;       /* the keys as stored when the entry was made */
  BQuat mid, tangent; /* the arc: q = cos x mid + sin x tangent, x = (t - t0) rate - half */
  double rate, half;  /* rate: radians (4D) per second; half: half the arc's angle */
} Arc;

/* What one cursor may hold in arcs (the whole clip for playback that loops over it); tracks
 * beyond it are sampled without the cache, with the same arithmetic. */
#define ARC_CACHE_BYTES ((gsize) 64 << 20)

typedef struct
{
  BSampleCursor pub; /* first: the public cursor is a pointer to this */
  guint n_bones;
  Arc **arcs;      /* n_bones, NULL until a track needs them */
  guint *arc_len;  /* entries allocated per bone */
  gsize arc_bytes; /* total allocated */
} Cursor;

BSampleCursor *
b_sample_cursor_new (guint n_bones)
{
  Cursor *c = g_new0 (Cursor, 1);
  c->pub.n_slots = n_bones * B_TRACK_N_KINDS;
  c->pub.segment = g_new0 (guint, MAX (c->pub.n_slots, 1));
  c->n_bones = n_bones;
  c->arcs = g_new0 (Arc *, MAX (n_bones, 1));
  c->arc_len = g_new0 (guint, MAX (n_bones, 1));
  return &c->pub;
}

void
b_sample_cursor_free (BSampleCursor *cursor)
{
  Cursor *c = (Cursor *) cursor;

  if (cursor == NULL)
    return;
  for (guint b = 0; b < c->n_bones; b++)
    g_free (c->arcs[b]);
  g_free (c->arcs);
  g_free (c->arc_len);
  g_free (cursor->segment);
  g_free (c);
}

void
b_sample_cursor_reset (BSampleCursor *cursor)
{
  g_return_if_fail (cursor != NULL);
  memset (cursor->segment, 0, MAX (cursor->n_slots, 1) * sizeof (guint));
}

/* The arc cache of bone b for a track of n keys, or NULL (no cursor, or over the budget). */
static Arc *
cursor_arcs (Cursor *c, guint b, guint n)
{
  if (c == NULL || b >= c->n_bones || n < 2)
    return NULL;
  if (c->arc_len[b] >= n - 1)
    return c->arcs[b];
  gsize bytes = (gsize) (n - 1) * sizeof (Arc);
  if (c->arc_bytes - c->arc_len[b] * sizeof (Arc) + bytes > ARC_CACHE_BYTES)
    return NULL;
  /* Zeroed entries never match: a segment's two times differ. */
  g_free (c->arcs[b]);
  c->arc_bytes -= c->arc_len[b] * sizeof (Arc);
  c->arcs[b] = g_new0 (Arc, n - 1);
  c->arc_len[b] = n - 1;
  c->arc_bytes += bytes;
  return c->arcs[b];
}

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

/* The segment i (times[i] <= t < times[i + 1]) for times[0] < t < times[n - 1], n >= 2:
 * the cursor's segment or the next one in O(1), else a binary search. */
static inline guint
find_segment (const double *times, guint n, double t, guint *cursor)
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
  guint i = find_segment (times, n, t, cursor);
  *index = i;
  if (t == times[i])
    return -1;
  /* Slerp through the arc cache needs no u: its division is left to the other modes. */
  if (u == NULL)
    return 0;
  double span = times[i + 1] - times[i];
  /* Keys more than DBL_MAX apart (-1e308 and 1e308): halved, the differences stay finite. */
  if (G_UNLIKELY (!isfinite (span)))
    *u = (t * 0.5 - times[i] * 0.5) / (times[i + 1] * 0.5 - times[i] * 0.5);
  else
    *u = (t - times[i]) / span;
  return 0;
}

/* sin and cos of |x| <= pi/4 + a little, to within an ulp or two: the fdlibm kernels
 * (__kernel_sin, __kernel_cos), without their tail corrections, which matter below 1e-16. */
static inline void
sincos_kernel (double x, double *s, double *c)
{
  double z = x * x;
  double ps = -1.66666666666666324348e-01
              + z * (8.33333333332248946124e-03
                     + z * (-1.98412698298579493134e-04
                            + z * (2.75573137070700676789e-06
                                   + z * (-2.50507602534068634195e-08
                                          + z * 1.58969099521155010221e-10))));
  double pc = 4.16666666666666019037e-02
              + z * (-1.38888888888741095749e-03
                     + z * (2.48015872894767294178e-05
                            + z * (-2.75573143513906633035e-07
                                   + z * (2.08757232129817482790e-09
                                          + z * -1.13596475577881948265e-11))));
  *s = x + x * z * ps;
  *c = 1 - 0.5 * z + z * z * pc;
}

/* The constants of the slerp segment from key value a to b over [t0, t1]: the arc after the
 * hemisphere flip, described from its midpoint so that the angle left to evaluate is at most
 * a quarter turn either way (where sincos_kernel is exact). Equal keys give a constant. */
static G_NO_INLINE void
arc_make (Arc *arc, double t0, double t1, BQuat a, BQuat b)
{
  double d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
  BQuat f = d < 0 ? b_quat_negate (b) : b;
  double ad = fabs (d);
  BQuat p = { f.x - ad * a.x, f.y - ad * a.y, f.z - ad * a.z, f.w - ad * a.w };
  double s = sqrt (p.x * p.x + p.y * p.y + p.z * p.z + p.w * p.w);

  arc->t0 = t0;
  arc->t1 = t1;
  arc->q0 = a;
  arc->q1 = b;
  if (!(s > 0) || !isfinite (s))
    {
      arc->mid = a;
      arc->tangent = (BQuat){ 0, 0, 0, 0 };
      arc->rate = arc->half = 0;
      return;
    }
  double theta = atan2 (s, ad), ch = cos (theta / 2), sh = sin (theta / 2);
  p = (BQuat){ p.x / s, p.y / s, p.z / s, p.w / s };
  arc->mid = (BQuat){ ch * a.x + sh * p.x, ch * a.y + sh * p.y, ch * a.z + sh * p.z,
                      ch * a.w + sh * p.w };
  arc->tangent = (BQuat){ ch * p.x - sh * a.x, ch * p.y - sh * a.y, ch * p.z - sh * a.z,
                          ch * p.w - sh * a.w };
  arc->rate = theta / (t1 - t0);
  arc->half = theta / 2;
}

static inline BQuat
arc_eval (const Arc *arc, double t)
{
  double x = (t - arc->t0) * arc->rate - arc->half, s, c;

  sincos_kernel (x, &s, &c);
  return (BQuat){ c * arc->mid.x + s * arc->tangent.x, c * arc->mid.y + s * arc->tangent.y,
                  c * arc->mid.z + s * arc->tangent.z, c * arc->mid.w + s * arc->tangent.w };
}

static inline gboolean
arc_matches (const Arc *arc, double t0, double t1, const BQuat *a, const BQuat *b)
{
  return arc->t0 == t0 && arc->t1 == t1 && memcmp (&arc->q0, a, sizeof *a) == 0
         && memcmp (&arc->q1, b, sizeof *b) == 0;
}

/* Slerp of segment i at t, through the cache entry when there is one. */
static inline BQuat
sample_arc (const BTrack *track, guint i, double t, Arc *cache)
{
  const double *times = (const double *) track->times->data;
  const BQuat *a = &b_track_key (track, i)->value.q, *b = &b_track_key (track, i + 1)->value.q;
  Arc local;

  if (cache == NULL)
    {
      arc_make (&local, times[i], times[i + 1], *a, *b);
      return arc_eval (&local, t);
    }
  Arc *arc = &cache[i];
  if (G_UNLIKELY (!arc_matches (arc, times[i], times[i + 1], a, b)))
    arc_make (arc, times[i], times[i + 1], *a, *b);
  return arc_eval (arc, t);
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

static inline void
hermite (double u, double *h00, double *h10, double *h01, double *h11)
{
  double u2 = u * u, u3 = u2 * u;
  *h00 = 2 * u3 - 3 * u2 + 1;
  *h10 = u3 - 2 * u2 + u;
  *h01 = -2 * u3 + 3 * u2;
  *h11 = u3 - u2;
}

static BQuat
rotation_segment (const BTrack *track, guint i, double t, double u, BEulerOrder order, int mode,
                  Arc *cache)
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
          hermite (u, &h00, &h10, &h01, &h11);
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
  return sample_arc (track, i, t, cache);
}

static inline BQuat
sample_rotation (const BTrack *track, double t, BEulerOrder order, int interp_override,
                 guint *cursor, Arc *cache)
{
  guint i;
  double u = 0; /* set by the second locate, which finds the same segment */

  if (locate (track, t, cursor, &i, NULL) < 0)
    return b_track_key (track, i)->value.q;
  const BKey *k0 = b_track_key (track, i);
  int mode = interp_override >= 0 ? interp_override : k0->interp;
  if (mode == B_INTERP_SLERP && k0->turns == 0)
    return sample_arc (track, i, t, cache);
  locate (track, t, cursor, &i, &u);
  return rotation_segment (track, i, t, u, order, mode, cache);
}

BQuat
b_sample_rotation (const BTrack *track, double t, BEulerOrder order, int interp_override,
                   guint *cursor)
{
  g_return_val_if_fail (track != NULL, b_quat_identity ());
  g_return_val_if_fail (interp_override < B_INTERP_N_MODES, b_quat_identity ());

  if (b_track_n_keys (track) == 0)
    return b_quat_identity ();
  return sample_rotation (track, t, order, interp_override, cursor, NULL);
}

static inline BVec3
vec_hermite (BVec3 p0, BVec3 m0, BVec3 p1, BVec3 m1, double u, double dt)
{
  double h00, h10, h01, h11;
  hermite (u, &h00, &h10, &h01, &h11);
  h10 *= dt;
  h11 *= dt;
  BVec3 r = {
    h00 * p0.x + h10 * m0.x + h01 * p1.x + h11 * m1.x,
    h00 * p0.y + h10 * m0.y + h01 * p1.y + h11 * m1.y,
    h00 * p0.z + h10 * m0.z + h01 * p1.z + h11 * m1.z,
  };
  return r;
}

/* Finite-difference slope (b - a) / dt, units per second. */
static inline BVec3
slope (BVec3 a, BVec3 b, double dt)
{
  BVec3 r = { (b.x - a.x) / dt, (b.y - a.y) / dt, (b.z - a.z) / dt };
  return r;
}

static inline gboolean
vec_finite (BVec3 v)
{
  return isfinite (v.x) && isfinite (v.y) && isfinite (v.z);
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

  if (G_LIKELY (vec_finite (r)))
    return r;
  BVec3 p0 = b_track_key (track, i)->value.v, p1 = b_track_key (track, i + 1)->value.v;
  return b_vec3 (safe_lerp (p0.x, p1.x, u), safe_lerp (p0.y, p1.y, u), safe_lerp (p0.z, p1.z, u));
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
      guint n = b_track_n_keys (track);
      double dt = times[i + 1] - times[i];
      BVec3 m0, m1;

      if (k0->has_tangents)
        {
          BVec3 zero = { 0, 0, 0 };
          m0 = b_vec3 (k0->out_tangent.x, k0->out_tangent.y, k0->out_tangent.z);
          m1 = k1->has_tangents ? b_vec3 (k1->in_tangent.x, k1->in_tangent.y, k1->in_tangent.z)
                                : zero;
        }
      else
        {
          /* Non-uniform Catmull-Rom: the slope between the neighbours; at the ends the key
           * itself is the missing neighbour. */
          m0 = i > 0 ? slope (b_track_key (track, i - 1)->value.v, p1, times[i + 1] - times[i - 1])
                     : slope (p0, p1, dt);
          m1 = i + 2 < n ? slope (p0, b_track_key (track, i + 2)->value.v, times[i + 2] - times[i])
                         : slope (p0, p1, dt);
        }
      return vec_hermite (p0, m0, p1, m1, u, dt);
    }
  /* euler and slerp both mean a straight line for a vector */
  BVec3 r = { p0.x + (p1.x - p0.x) * u, p0.y + (p1.y - p0.y) * u, p0.z + (p1.z - p0.z) * u };
  return r;
}

static inline BVec3
sample_vector (const BTrack *track, double t, int interp_override, guint *cursor)
{
  guint i;
  double u;

  if (locate (track, t, cursor, &i, &u) < 0)
    return b_track_key (track, i)->value.v;
  int mode = interp_override >= 0 ? interp_override : b_track_key (track, i)->interp;
  return vector_segment (track, i, u, mode);
}

BVec3
b_sample_vector (const BTrack *track, double t, int interp_override, guint *cursor)
{
  BVec3 zero = { 0, 0, 0 };
  g_return_val_if_fail (track != NULL, zero);
  g_return_val_if_fail (interp_override < B_INTERP_N_MODES, zero);

  if (b_track_n_keys (track) == 0)
    return zero;
  return sample_vector (track, t, interp_override, cursor);
}

void
b_sample_clip (const BSkeleton *skeleton, const BClip *clip, double t, int interp_override,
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
  guint *slots = cursor && cursor->n_slots >= n * B_TRACK_N_KINDS ? cursor->segment : NULL;
  Cursor *c = slots ? (Cursor *) cursor : NULL;
  const BBoneTracks *tracks = (const BBoneTracks *) clip->bones->data;
  const BBone *bones = (const BBone *) skeleton->bones->data;

  t = b_clip_map_time (clip, t);
  for (guint b = 0; b < n; b++)
    {
      const BTrack *r = tracks[b].tracks[B_TRACK_ROTATION];
      const BTrack *tr = tracks[b].tracks[B_TRACK_TRANSLATION];
      const BTrack *s = tracks[b].tracks[B_TRACK_SCALE];
      guint *slot = slots ? slots + b * B_TRACK_N_KINDS : NULL;
      BTransform *l = &pose->local[b];

      l->rotation = r->times->len == 0
                        ? bones[b].rest_rotation
                        : sample_rotation (r, t, bones[b].order, interp_override,
                                           slot ? slot + B_TRACK_ROTATION : NULL,
                                           cursor_arcs (c, b, r->times->len));
      l->translation
          = tr->times->len == 0
                ? bones[b].rest_translation
                : sample_vector (tr, t, interp_override, slot ? slot + B_TRACK_TRANSLATION : NULL);
      l->scale = s->times->len == 0
                     ? bones[b].rest_scale
                     : sample_vector (s, t, interp_override, slot ? slot + B_TRACK_SCALE : NULL);
    }
  b_pose_compute_world (pose, skeleton);
}
