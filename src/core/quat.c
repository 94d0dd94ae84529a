/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Vectors, matrices and unit quaternions in double precision, and the interpolations between
 * rotations (slerp, nlerp, squad), written to be exact at the edges and cheap per bone. */
#define _GNU_SOURCE /* sincos () */
#include "quat.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* ---- vectors ------------------------------------------------------------------------------ */

BVec3
b_vec3 (double x, double y, double z)
{
  return (BVec3){ x, y, z };
}

BVec3
b_vec3_add (BVec3 a, BVec3 b)
{
  return (BVec3){ a.x + b.x, a.y + b.y, a.z + b.z };
}

BVec3
b_vec3_sub (BVec3 a, BVec3 b)
{
  return (BVec3){ a.x - b.x, a.y - b.y, a.z - b.z };
}

BVec3
b_vec3_scale (BVec3 a, double s)
{
  return (BVec3){ a.x * s, a.y * s, a.z * s };
}

double
b_vec3_dot (BVec3 a, BVec3 b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

BVec3
b_vec3_cross (BVec3 a, BVec3 b)
{
  return (BVec3){ a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}

double
b_vec3_length (BVec3 a)
{
  return sqrt (a.x * a.x + a.y * a.y + a.z * a.z);
}

BVec3
b_vec3_normalize (BVec3 a)
{
  double n = b_vec3_length (a);

  if (!(n > 0.0))
    return a;
  return b_vec3_scale (a, 1.0 / n);
}

BVec3
b_vec3_lerp (BVec3 a, BVec3 b, double t)
{
  /* a + t (b - a) would miss b at t = 1 by rounding; this form hits both ends exactly. */
  return (BVec3){ (1.0 - t) * a.x + t * b.x, (1.0 - t) * a.y + t * b.y, (1.0 - t) * a.z + t * b.z };
}

/* ---- matrices ----------------------------------------------------------------------------- */

BMat3
b_mat3_identity (void)
{
  return (BMat3){ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
}

BMat3
b_mat3_mul (BMat3 a, BMat3 b)
{
  BMat3 r;

  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return r;
}

BVec3
b_mat3_mul_vec3 (BMat3 a, BVec3 v)
{
  return (BVec3){ a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
                  a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
                  a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z };
}

BMat3
b_mat3_transpose (BMat3 a)
{
  BMat3 r;

  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      r.m[i][j] = a.m[j][i];
  return r;
}

BMat4
b_mat4_identity (void)
{
  return (BMat4){ { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } } };
}

BMat4
b_mat4_mul (BMat4 a, BMat4 b)
{
  BMat4 r;

  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++)
      r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j]
                  + a.m[i][3] * b.m[3][j];
  return r;
}

BMat4
b_mat4_from_trs (BVec3 t, BQuat q, BVec3 s)
{
  BMat3 rot = b_quat_to_mat3 (q);
  double sc[3] = { s.x, s.y, s.z };
  BMat4 r;

  for (int i = 0; i < 3; i++)
    {
      for (int j = 0; j < 3; j++)
        r.m[i][j] = rot.m[i][j] * sc[j];
      r.m[3][i] = 0.0;
    }
  r.m[0][3] = t.x;
  r.m[1][3] = t.y;
  r.m[2][3] = t.z;
  r.m[3][3] = 1.0;
  return r;
}

BVec3
b_mat4_mul_point (BMat4 a, BVec3 p)
{
  BVec3 r = { a.m[0][0] * p.x + a.m[0][1] * p.y + a.m[0][2] * p.z + a.m[0][3],
              a.m[1][0] * p.x + a.m[1][1] * p.y + a.m[1][2] * p.z + a.m[1][3],
              a.m[2][0] * p.x + a.m[2][1] * p.y + a.m[2][2] * p.z + a.m[2][3] };
  double w = a.m[3][0] * p.x + a.m[3][1] * p.y + a.m[3][2] * p.z + a.m[3][3];

  /* Affine matrices (the usual case) give w = 1 exactly; only projective ones divide. */
  if (w != 1.0 && w != 0.0)
    r = b_vec3_scale (r, 1.0 / w);
  return r;
}

BVec3
b_mat4_get_translation (BMat4 a)
{
  return (BVec3){ a.m[0][3], a.m[1][3], a.m[2][3] };
}

BMat3
b_mat4_get_mat3 (BMat4 a)
{
  BMat3 r;

  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      r.m[i][j] = a.m[i][j];
  return r;
}

/* ---- quaternions -------------------------------------------------------------------------- */

/* The public functions pass 32-byte structs by value, which the ABI does through memory;
 * inside this file the hot paths use these inline forms instead of calling them. */
static inline double
qdot (BQuat a, BQuat b)
{
  /* Summed as a tree: one addition less on the dependency chain. */
  return (a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w);
}

static inline BQuat
qneg (BQuat q)
{
  return (BQuat){ -q.x, -q.y, -q.z, -q.w };
}

static inline BQuat
quat_scale (BQuat q, double s)
{
  return (BQuat){ q.x * s, q.y * s, q.z * s, q.w * s };
}

static inline BQuat
qmul (BQuat a, BQuat b)
{
  return (BQuat){ a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                  a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                  a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
                  a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z };
}

static BQuat
qnormalize (BQuat q)
{
  double n = qdot (q, q);

  if (G_UNLIKELY (!(n > 1e-280 && n < 1e280)))
    {
      /* |q|^2 under- or overflowed (or q is zero, NaN, infinite): rescale by the largest
       * component first, so that only a true zero or a non-finite q becomes the identity. */
      double m = MAX (MAX (fabs (q.x), fabs (q.y)), MAX (fabs (q.z), fabs (q.w)));

      if (!(m > 0.0) || !isfinite (m) || isnan (q.x + q.y + q.z + q.w))
        return (BQuat){ 0.0, 0.0, 0.0, 1.0 };
      q = quat_scale (q, 1.0 / m);
      n = qdot (q, q);
    }
  return quat_scale (q, 1.0 / sqrt (n));
}

BQuat
b_quat (double x, double y, double z, double w)
{
  return (BQuat){ x, y, z, w };
}

BQuat
b_quat_identity (void)
{
  return (BQuat){ 0.0, 0.0, 0.0, 1.0 };
}

BQuat
b_quat_mul (BQuat a, BQuat b)
{
  return qmul (a, b);
}

BQuat
b_quat_conjugate (BQuat q)
{
  return (BQuat){ -q.x, -q.y, -q.z, q.w };
}

BQuat
b_quat_inverse (BQuat q)
{
  double n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;

  if (!(n > 0.0) || !isfinite (n))
    return b_quat_identity ();
  n = 1.0 / n;
  return (BQuat){ -q.x * n, -q.y * n, -q.z * n, q.w * n };
}

double
b_quat_dot (BQuat a, BQuat b)
{
  return qdot (a, b);
}

double
b_quat_length (BQuat q)
{
  return sqrt (qdot (q, q));
}

BQuat
b_quat_normalize (BQuat q)
{
  return qnormalize (q);
}

BQuat
b_quat_negate (BQuat q)
{
  return qneg (q);
}

BVec3
b_quat_rotate (BQuat q, BVec3 v)
{
  /* v + 2 w (u x v) + 2 u x (u x v): two cross products instead of two quaternion products. */
  BVec3 u = { q.x, q.y, q.z };
  BVec3 c = b_vec3_cross (u, v);
  BVec3 cc = b_vec3_cross (u, c);

  return (BVec3){ v.x + 2.0 * (q.w * c.x + cc.x), v.y + 2.0 * (q.w * c.y + cc.y),
                  v.z + 2.0 * (q.w * c.z + cc.z) };
}

BMat3
b_quat_to_mat3 (BQuat q)
{
  /* Scaling by 2/|q|^2 instead of 2 keeps the matrix orthonormal for a q that drifted a
   * little off unit length; it costs one division. */
  double n = qdot (q, q);
  double s = n > 0.0 ? 2.0 / n : 0.0;
  double xs = q.x * s, ys = q.y * s, zs = q.z * s;
  double wx = q.w * xs, wy = q.w * ys, wz = q.w * zs;
  double xx = q.x * xs, xy = q.x * ys, xz = q.x * zs;
  double yy = q.y * ys, yz = q.y * zs, zz = q.z * zs;

  return (BMat3){ { { 1.0 - (yy + zz), xy - wz, xz + wy },
                    { xy + wz, 1.0 - (xx + zz), yz - wx },
                    { xz - wy, yz + wx, 1.0 - (xx + yy) } } };
}

BQuat
b_quat_from_mat3 (BMat3 m)
{
  const double (*r)[3] = m.m;
  double tr = r[0][0] + r[1][1] + r[2][2];
  BQuat q;

  /* Shepperd: 4w^2 = 1 + tr, 4x^2 = 1 + 2 m00 - tr, ...; the largest of the four is at least
   * 1/4, so its square root is far from zero and the other three divide by it safely. Which
   * one is largest follows from comparing tr, m00, m11, m22. */
  if (tr >= r[0][0] && tr >= r[1][1] && tr >= r[2][2])
    {
      double s = 2.0 * sqrt (1.0 + tr); /* 4w */
      q.w = 0.25 * s;
      q.x = (r[2][1] - r[1][2]) / s;
      q.y = (r[0][2] - r[2][0]) / s;
      q.z = (r[1][0] - r[0][1]) / s;
    }
  else if (r[0][0] >= r[1][1] && r[0][0] >= r[2][2])
    {
      double s = 2.0 * sqrt (1.0 + r[0][0] - r[1][1] - r[2][2]); /* 4x */
      q.x = 0.25 * s;
      q.w = (r[2][1] - r[1][2]) / s;
      q.y = (r[0][1] + r[1][0]) / s;
      q.z = (r[0][2] + r[2][0]) / s;
    }
  else if (r[1][1] >= r[2][2])
    {
      double s = 2.0 * sqrt (1.0 - r[0][0] + r[1][1] - r[2][2]); /* 4y */
      q.y = 0.25 * s;
      q.w = (r[0][2] - r[2][0]) / s;
      q.x = (r[0][1] + r[1][0]) / s;
      q.z = (r[1][2] + r[2][1]) / s;
    }
  else
    {
      double s = 2.0 * sqrt (1.0 - r[0][0] - r[1][1] + r[2][2]); /* 4z */
      q.z = 0.25 * s;
      q.w = (r[1][0] - r[0][1]) / s;
      q.x = (r[0][2] + r[2][0]) / s;
      q.y = (r[1][2] + r[2][1]) / s;
    }
  /* A matrix slightly off orthonormal gives a slightly non-unit q. */
  return qnormalize (q);
}

BQuat
b_quat_log (BQuat q)
{
  double s = sqrt (q.x * q.x + q.y * q.y + q.z * q.z);
  double f;

  if (s == 0.0)
    {
      /* -1 is a turn of 2 pi about any axis: pick x so that exp (log (q)) = q still holds. */
      if (q.w < 0.0)
        return (BQuat){ G_PI, 0.0, 0.0, 0.0 };
      return (BQuat){ 0.0, 0.0, 0.0, 0.0 };
    }
  /* atan2 rather than acos (w): exact for tiny s, and indifferent to |w| > 1 from rounding. */
  f = atan2 (s, q.w) / s;
  return (BQuat){ q.x * f, q.y * f, q.z * f, 0.0 };
}

BQuat
b_quat_exp (BQuat q)
{
  double s = sqrt (q.x * q.x + q.y * q.y + q.z * q.z);
  double e = q.w == 0.0 ? 1.0 : exp (q.w);
  double sn, cs, f;

  sincos (s, &sn, &cs);
  /* sin (s)/s loses nothing in floating point for small s; only s = 0 must not divide. */
  f = s > 1e-8 ? sn / s : 1.0 - s * s / 6.0;
  return (BQuat){ q.x * f * e, q.y * f * e, q.z * f * e, cs * e };
}

double
b_quat_angle_between (BQuat a, BQuat b)
{
  /* The rotation taking a to b is b * conj (a). Its angle from atan2 of the vector and scalar
   * parts is accurate at 0 and at pi, where 2 acos (|dot|) loses half the digits. */
  BQuat r = qmul (b, b_quat_conjugate (a));
  double s = sqrt (r.x * r.x + r.y * r.y + r.z * r.z);

  return 2.0 * atan2 (s, fabs (r.w));
}

BQuat
b_quat_canonical (BQuat q)
{
  double lead = q.w != 0.0 ? q.w : q.x != 0.0 ? q.x : q.y != 0.0 ? q.y : q.z;

  return lead < 0.0 ? qneg (q) : q;
}

BQuat
b_quat_align (BQuat q, BQuat reference)
{
  return qdot (q, reference) < 0.0 ? qneg (q) : q;
}

/* ---- axis-angle --------------------------------------------------------------------------- */

BQuat
b_quat_from_axis_angle (BVec3 axis, double angle)
{
  double n = b_vec3_length (axis);
  double s, c;

  if (!(n > 0.0) || !isfinite (n))
    return b_quat_identity ();
  sincos (0.5 * angle, &s, &c);
  s /= n;
  return (BQuat){ axis.x * s, axis.y * s, axis.z * s, c };
}

void
b_quat_to_axis_angle (BQuat q, BVec3 *axis, double *angle)
{
  double s;

  /* q and -q are the same rotation; w >= 0 picks the one whose angle is in [0, pi]. */
  if (q.w < 0.0)
    q = qneg (q);
  s = sqrt (q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(s > 0.0) || !isfinite (s))
    {
      if (axis)
        *axis = (BVec3){ 1.0, 0.0, 0.0 };
      if (angle)
        *angle = 0.0;
      return;
    }
  /* 2 atan2 (s, w) needs no clamp of w (w slightly above 1 is fine) and no division by
   * sin (angle/2): the axis is the vector part over its own length. */
  if (axis)
    *axis = (BVec3){ q.x / s, q.y / s, q.z / s };
  if (angle)
    *angle = 2.0 * atan2 (s, q.w);
}

/* ---- interpolation ------------------------------------------------------------------------ */

/* Brings r back to unit length. Inputs are unit, so r is unit to a few ulp and one Newton
 * step of 1/sqrt (1.5 - n/2) is exact to rounding; this is what keeps a million chained
 * slerps on the sphere. Inputs that were not unit get the full normalization. */
static inline BQuat
renormalize (BQuat r)
{
  double n = qdot (r, r);

  if (fabs (n - 1.0) > 1e-6)
    return qnormalize (r);
  return quat_scale (r, 1.5 - 0.5 * n);
}

/* Slerp on the great circle through a and b, angle theta between them (no hemisphere flip),
 * for any t: r = cos (t theta) a + sin (t theta) u, u the unit direction from a towards b.
 * It needs no division by sin (theta) and stays unit as b approaches -a, where the circle
 * itself becomes undefined; at b = -a exactly it picks a circle perpendicular to a. */
static BQuat
slerp_circle (BQuat a, BQuat b, double d, double t)
{
  BQuat u = { b.x - d * a.x, b.y - d * a.y, b.z - d * a.z, b.w - d * a.w };
  double s, e, theta, sn, cs;

  /* Gram-Schmidt a second time: when b is nearly -a, the first pass leaves rounding noise
   * of the size of u itself along a. */
  e = qdot (u, a);
  u = (BQuat){ u.x - e * a.x, u.y - e * a.y, u.z - e * a.z, u.w - e * a.w };
  s = sqrt (qdot (u, u));
  if (s < 1e-14 && d < 0.0)
    {
      u = (BQuat){ -a.y, a.x, -a.w, a.z }; /* orthogonal to a: any circle will do */
      s = 1.0;
      theta = G_PI;
    }
  else if (s == 0.0)
    return a;
  else
    theta = atan2 (s, d);
  sincos (t * theta, &sn, &cs);
  sn /= s;
  return renormalize ((BQuat){ cs * a.x + sn * u.x, cs * a.y + sn * u.y, cs * a.z + sn * u.z,
                               cs * a.w + sn * u.w });
}

/* The slerp weights sin (s psi)/sin (psi) as a series in y = cos (psi) - 1 (Eberly, "A Fast
 * and Accurate Algorithm for Computing SLERP", 2011):
 *   f (s) = s * sum_i prod_{k<=i} u_k y,   u_k = (s^2 - k^2) / (k (2k + 1)),
 * with no transcendental function and no division by sin (psi), so tiny angles are as exact
 * as large ones. Consecutive terms shrink by about |y|/2; slerp halves the angle first
 * (psi <= pi/4, |y| <= 0.293), so N_TERMS = 16 leaves a truncation error below 3e-15 rad.
 * Both weights are evaluated together, two lanes of a vector, and the product chain is
 * combined as a tree (block (A, C) means A + C * rest) so that the dependency depth is
 * log2 (16) instead of 16. */
#ifndef N_TERMS
#define N_TERMS 16
#endif

typedef double v2d __attribute__ ((vector_size (16)));

/* u_k = s^2 p_k - q_k with p_k = 1 / (k (2k + 1)) and q_k = k / (2k + 1), stored as both lanes
 * of a vector so that they are used straight from memory, without a broadcast. */
#define PQ(k)                                                                                      \
  {                                                                                                \
    { 1.0 / ((k) * (2.0 * (k) + 1.0)), 1.0 / ((k) * (2.0 * (k) + 1.0)) },                          \
    {                                                                                              \
      (k) / (2.0 * (k) + 1.0), (k) / (2.0 * (k) + 1.0)                                             \
    }                                                                                              \
  }
static const v2d series_pq[N_TERMS][2] = {
  PQ (1.0), PQ (2.0),  PQ (3.0),  PQ (4.0),  PQ (5.0),  PQ (6.0),  PQ (7.0),  PQ (8.0),
  PQ (9.0), PQ (10.0), PQ (11.0), PQ (12.0), PQ (13.0), PQ (14.0), PQ (15.0), PQ (16.0),
};
#undef PQ

/* One block (A, C) of the tree, meaning A + C * rest: two terms W_k, W_k+1 give
 * (1 + W_k, W_k W_k+1), and two adjacent blocks combine as (A_L + C_L A_R, C_L C_R). */
typedef struct
{
  v2d a, c;
} Block;

static inline __attribute__ ((always_inline)) Block
leaf_pair (const v2d (*pq)[2], v2d s2, v2d y, int k)
{
  const v2d one = { 1.0, 1.0 };
  v2d w1 = (s2 * pq[k][0] - pq[k][1]) * y;
  v2d w2 = (s2 * pq[k + 1][0] - pq[k + 1][1]) * y;

  return (Block){ one + w1, w1 * w2 };
}

static inline __attribute__ ((always_inline)) Block
join (Block l, Block r)
{
  return (Block){ l.a + l.c * r.a, l.c * r.c };
}

/* The sums S = 1 + W_1 + W_1 W_2 + ... for both lanes, f = s S. Built depth first, so that
 * only a few vectors are live at a time (16 would spill), and always_inline because as a
 * call it would spill the inputs around it. */
static inline __attribute__ ((always_inline)) v2d
slerp_series (v2d s2, double y)
{
  v2d yy = { y, y };
  const v2d (*pq)[2] = series_pq;
  Block lo, hi;

  /* Hide the table's contents from the compiler: knowing them, it rebuilds each constant
   * with a scalar load and a shuffle instead of using the stored vector. */
  __asm__("" : "+r"(pq));
  lo = join (join (leaf_pair (pq, s2, yy, 0), leaf_pair (pq, s2, yy, 2)),
             join (leaf_pair (pq, s2, yy, 4), leaf_pair (pq, s2, yy, 6)));
  hi = join (join (leaf_pair (pq, s2, yy, 8), leaf_pair (pq, s2, yy, 10)),
             join (leaf_pair (pq, s2, yy, 12), leaf_pair (pq, s2, yy, 14)));

  return lo.a + lo.c * (hi.a + hi.c);
}

/* A quaternion as two vectors (x, y) and (z, w): loaded with the same 16-byte accesses the
 * caller stored it with, and worked on two components at a time. */
typedef struct
{
  v2d xy, zw;
} Q2;

static inline Q2
q2_load (BQuat q)
{
  Q2 r;

  memcpy (&r.xy, &q.x, sizeof r.xy);
  memcpy (&r.zw, &q.z, sizeof r.zw);
  return r;
}

static inline BQuat
q2_store (Q2 q)
{
  BQuat r;

  memcpy (&r.x, &q.xy, sizeof q.xy);
  memcpy (&r.z, &q.zw, sizeof q.zw);
  return r;
}

static inline double
q2_dot (Q2 a, Q2 b)
{
  v2d p = a.xy * b.xy + a.zw * b.zw;

  return p[0] + p[1];
}

BQuat
b_quat_slerp (BQuat a, BQuat b, double t)
{
  Q2 qa = q2_load (a), qb = q2_load (b), pa, pm, r;
  double d = q2_dot (qa, qb), h, y, inv, n;
  v2d s, c, S;

  /* The hemisphere flip without a branch (copysign is bit operations; a comparison becomes a
   * jump): across random keys its direction is a coin toss, which no predictor learns. */
  c = (v2d){ copysign (1.0, d), copysign (1.0, d) };
  qb.xy *= c;
  qb.zw *= c;
  d = fabs (d);
  if (t == 0.0)
    return a;
  if (t == 1.0)
    return q2_store (qb);
  if (!(t > 0.0 && t < 1.0))
    return slerp_circle (a, q2_store (qb), d, t);
  d = d < 1.0 ? d : 1.0; /* minsd; fmin () would be a call */

  /* Half the angle: m = (a + b) / |a + b| lies at psi = theta/2 from a, cos (psi) = h, and
   * slerp (a, b, t) = f (1 - 2t) a + f (2t) m with f (s) = s S (s). */
  h = sqrt (0.5 + 0.5 * d);
  y = h - 1.0;
  inv = 0.5 / h; /* 1 / |a + b| */
  s = (v2d){ 1.0 - 2.0 * t, 2.0 * t };

  /* Everything that does not need the series is done while it runs: the result is
   * r = S0 pa + S1 pm with pa = s0 a and pm = s1 m. */
  c = s * (v2d){ 1.0, inv };
  pa.xy = qa.xy * c[0];
  pa.zw = qa.zw * c[0];
  pm.xy = (qa.xy + qb.xy) * c[1];
  pm.zw = (qa.zw + qb.zw) * c[1];
  S = slerp_series (s * s, y);
  r.xy = pa.xy * S[0] + pm.xy * S[1];
  r.zw = pa.zw * S[0] + pm.zw * S[1];
  n = q2_dot (r, r);

  /* One Newton step to unit length (see renormalize ()); only inputs that were not unit
   * are far enough off to need the full normalization. */
  if (G_UNLIKELY (fabs (n - 1.0) > 1e-6))
    return qnormalize (q2_store (r));
  n = 1.5 - 0.5 * n;
  r.xy *= n;
  r.zw *= n;
  return q2_store (r);
}

BQuat
b_quat_slerp_long (BQuat a, BQuat b, double t)
{
  if (t == 0.0)
    return a;
  if (t == 1.0)
    return b;
  return slerp_circle (a, b, qdot (a, b), t);
}

BQuat
b_quat_nlerp (BQuat a, BQuat b, double t)
{
  double u = 1.0 - t;

  if (qdot (a, b) < 0.0)
    t = -t;
  return qnormalize (
      (BQuat){ u * a.x + t * b.x, u * a.y + t * b.y, u * a.z + t * b.z, u * a.w + t * b.w });
}

BQuat
b_quat_squad_control (BQuat q_prev, BQuat q, BQuat q_next)
{
  /* s_i = q_i exp (-(log (q_i^-1 q_i+1) + log (q_i^-1 q_i-1)) / 4), Shoemake 1985. */
  BQuat inv = b_quat_conjugate (q);
  BQuat l1 = b_quat_log (qmul (inv, q_next));
  BQuat l0 = b_quat_log (qmul (inv, q_prev));
  BQuat e = { -0.25 * (l1.x + l0.x), -0.25 * (l1.y + l0.y), -0.25 * (l1.z + l0.z), 0.0 };

  return qnormalize (qmul (q, b_quat_exp (e)));
}

BQuat
b_quat_squad (BQuat q0, BQuat q1, BQuat s0, BQuat s1, double t)
{
  /* No hemisphere flips inside: the control points were built for these exact signs, and a
   * flip in the inner slerp would break the C1 joins. */
  return b_quat_slerp_long (b_quat_slerp_long (q0, q1, t), b_quat_slerp_long (s0, s1, t),
                            2.0 * t * (1.0 - t));
}
