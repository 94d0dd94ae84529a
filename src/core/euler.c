/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Euler angles in Shoemake's 24 conventions: names, composition into quaternions and matrices,
 * a decomposition that is exact at and near gimbal lock, and the closest-to-hint filter. */
#define _GNU_SOURCE /* sincos () */
#include "euler.h"

#include <math.h>
#include <string.h>

/* Two triples are the same rotation when they recompose within this angle, and a rotation
 * is at lock for b_euler_from_quat_hint () within this distance of it (euler.h). */
#define SAME_ROTATION 1e-12
#define LOCK_HINT 1e-13

static const char *const order_names[B_EULER_N_ORDERS] = {
  "XYZ", "rZYX", "XYX", "rXYX", "XZY", "rYZX", "XZX", "rXZX", "YZX", "rXZY", "YZY", "rYZY",
  "YXZ", "rZXY", "YXY", "rYXY", "ZXY", "rYXZ", "ZXZ", "rZXZ", "ZYX", "rXYZ", "ZYZ", "rZYZ",
};

/* Static frame: the last applied rotation is leftmost; rotating frame: the first is. */
#define DOT "\302\267" /* U+00B7 MIDDLE DOT */
static const char *const order_products[B_EULER_N_ORDERS] = {
  "Rz" DOT "Ry" DOT "Rx", "Rz" DOT "Ry" DOT "Rx", "Rx" DOT "Ry" DOT "Rx", "Rx" DOT "Ry" DOT "Rx",
  "Ry" DOT "Rz" DOT "Rx", "Ry" DOT "Rz" DOT "Rx", "Rx" DOT "Rz" DOT "Rx", "Rx" DOT "Rz" DOT "Rx",
  "Rx" DOT "Rz" DOT "Ry", "Rx" DOT "Rz" DOT "Ry", "Ry" DOT "Rz" DOT "Ry", "Ry" DOT "Rz" DOT "Ry",
  "Rz" DOT "Rx" DOT "Ry", "Rz" DOT "Rx" DOT "Ry", "Ry" DOT "Rx" DOT "Ry", "Ry" DOT "Rx" DOT "Ry",
  "Ry" DOT "Rx" DOT "Rz", "Ry" DOT "Rx" DOT "Rz", "Rz" DOT "Rx" DOT "Rz", "Rz" DOT "Rx" DOT "Rz",
  "Rx" DOT "Ry" DOT "Rz", "Rx" DOT "Ry" DOT "Rz", "Rz" DOT "Ry" DOT "Rz", "Rz" DOT "Ry" DOT "Rz",
};
#undef DOT

/* Shoemake's EulNext: with inner axis i and parity n, j = next[i + n], k = next[i + 1 - n]. */
static const int next_axis[4] = { 1, 2, 0, 1 };

typedef struct
{
  int i, j, k;  /* axes of the static sequence: i first applied, j middle, k the remaining one */
  double eps;   /* +1 when (i, j, k) is a cyclic permutation of (x, y, z), else -1 */
  gboolean rep; /* proper Euler: the sequence is i, j, i */
  gboolean rot; /* rotating frame: same product as the static order with v0, v2 swapped */
} Parts;

/* b_euler_order_is_valid () without the call, for the guards of the hot functions. */
#define VALID(order) ((unsigned) (order) < B_EULER_N_ORDERS)

static inline Parts
order_parts (BEulerOrder order)
{
  unsigned o = (unsigned) order;
  int i = (int) ((o >> 3) & 3);
  int n = (int) ((o >> 2) & 1);

  return (Parts){ i, next_axis[i + n], next_axis[i + 1 - n], n ? -1.0 : 1.0, (o >> 1) & 1, o & 1 };
}

BEuler
b_euler (double v0, double v1, double v2)
{
  return (BEuler){ { v0, v1, v2 } };
}

gboolean
b_euler_order_is_valid (int order)
{
  return order >= 0 && order < B_EULER_N_ORDERS;
}

const char *
b_euler_order_name (BEulerOrder order)
{
  if (!b_euler_order_is_valid ((int) order))
    return NULL;
  return order_names[order];
}

gboolean
b_euler_order_from_name (const char *name, BEulerOrder *order)
{
  g_return_val_if_fail (order != NULL, FALSE);

  if (name == NULL)
    return FALSE;
  for (int o = 0; o < B_EULER_N_ORDERS; o++)
    if (strcmp (name, order_names[o]) == 0)
      {
        *order = (BEulerOrder) o;
        return TRUE;
      }
  return FALSE;
}

const char *
b_euler_order_product (BEulerOrder order)
{
  if (!b_euler_order_is_valid ((int) order))
    return NULL;
  return order_products[order];
}

gboolean
b_euler_order_is_proper (BEulerOrder order)
{
  g_return_val_if_fail (b_euler_order_is_valid ((int) order), FALSE);
  return order_parts (order).rep;
}

gboolean
b_euler_order_is_rotating (BEulerOrder order)
{
  g_return_val_if_fail (b_euler_order_is_valid ((int) order), FALSE);
  return order_parts (order).rot;
}

int
b_euler_order_axis (BEulerOrder order, int k)
{
  Parts p;
  int seq[3];

  g_return_val_if_fail (b_euler_order_is_valid ((int) order), -1);
  g_return_val_if_fail (k >= 0 && k < 3, -1);

  p = order_parts (order);
  seq[0] = p.i;
  seq[1] = p.j;
  seq[2] = p.rep ? p.i : p.k;
  return p.rot ? seq[2 - k] : seq[k];
}

gboolean
b_euler_order_from_axes (int a, int b, int c, BEulerOrder *order)
{
  int parity;

  g_return_val_if_fail (order != NULL, FALSE);

  if (a < 0 || a > 2 || b < 0 || b > 2 || c < 0 || c > 2 || a == b || b == c)
    return FALSE;
  parity = b == next_axis[a] ? 0 : 1;
  *order = (BEulerOrder) (((a * 2 + parity) * 2 + (a == c)) * 2);
  return TRUE;
}

/* ---- composition -------------------------------------------------------------------------- */

typedef double v2d __attribute__ ((vector_size (16)));

/* Taylor coefficients of sin (r) = r (1 + z P (z)) and cos (r) = 1 + z Q (z), z = r^2, as
 * lane pairs (P, Q): P_k = (-1)^(k+1) / (2k+3)!, Q_k = (-1)^(k+1) / (2k+2)!. Up to z^8
 * they leave less than 1e-19 on |r| <= pi/4. */
static const v2d sincos_pq[9] = {
  { -1.0 / 6, -1.0 / 2 },
  { 1.0 / 120, 1.0 / 24 },
  { -1.0 / 5040, -1.0 / 720 },
  { 1.0 / 362880, 1.0 / 40320 },
  { -1.0 / 39916800, -1.0 / 3628800 },
  { 1.0 / 6227020800.0, 1.0 / 479001600 },
  { -1.0 / 1307674368000.0, -1.0 / 87178291200.0 },
  { 1.0 / 355687428096000.0, 1.0 / 20922789888000.0 },
  { -1.0 / 121645100408832000.0, -1.0 / 6402373705728000.0 },
};

/* sin and cos of a half angle, to within an ulp or two, without the call into libm (three of
 * these are most of an Euler to quaternion conversion, which the Euler interpolation mode
 * does per bone per frame). Cody and Waite's reduction: x = n pi/2 + r with pi/2 in three parts
 * (each n * part exact for |n| < 2^20), then both polynomials at once, one per lane, by
 * Estrin's scheme (depth 4 instead of 9). Larger arguments go to libm. */
static inline void
half_sincos (double x, double *s, double *c)
{
  static const double pio2_1 = 1.57079632673412561417e+00; /* first 33 bits of pi/2 */
  static const double pio2_2 = 6.07710050630396597660e-11; /* next 33 bits */
  static const double pio2_3 = 2.02226624871116645580e-21; /* next 33 bits */
  const v2d *k = sincos_pq;
  double n, r, z;
  v2d zz, z2, z4, z8, p, sc;
  guint64 q;

  if (G_UNLIKELY (!(fabs (x) < 1e5)))
    {
      sincos (x, s, c);
      return;
    }
  /* Round to nearest by adding and removing 1.5 * 2^52 (nearbyint () is a libm call on
   * baseline x86-64); exact for |x 2/pi| < 2^51. */
  n = (x * 6.36619772367581382433e-01 + 0x1.8p52) - 0x1.8p52; /* 2/pi */
  r = ((x - n * pio2_1) - n * pio2_2) - n * pio2_3;
  z = r * r;
  zz = (v2d){ z, z };
  z2 = zz * zz;
  z4 = z2 * z2;
  z8 = z4 * z4;
  /* Hide the table from the compiler, which would rebuild each pair from scalars. */
  __asm__("" : "+r"(k));
  p = ((k[0] + k[1] * zz) + (k[2] + k[3] * zz) * z2)
      + ((k[4] + k[5] * zz) + (k[6] + k[7] * zz) * z2) * z4 + k[8] * z8;
  sc = (v2d){ r, 1.0 } + (v2d){ r * z, z } * p;

  /* Quadrant n mod 4 rotates (s, c) by multiples of 90 deg: swap when odd, negate sin in
   * quadrants 2, 3 and cos in 1, 2. On the bits, because the compiler turns ?: into jumps,
   * which random angles make unpredictable. */
  q = (guint64) (gint64) n;
  {
    guint64 bs, bc, swap = -(q & 1), rs, rc;
    double sr = sc[0], cr = sc[1];

    memcpy (&bs, &sr, sizeof bs);
    memcpy (&bc, &cr, sizeof bc);
    rs = ((bs & ~swap) | (bc & swap)) ^ ((q & 2) << 62);
    rc = ((bc & ~swap) | (bs & swap)) ^ (((q + 1) & 2) << 62);
    memcpy (s, &rs, sizeof rs);
    memcpy (c, &rc, sizeof rc);
  }
}

/* The quaternion with components vi, vj, vk on the axes i, j, k of p. A switch rather than
 * stores to q[i], q[j], q[k]: reading three 8-byte stores back as a 16-byte value stalls
 * store forwarding, and the branch is predicted for a caller converting in one order. */
static inline BQuat
assemble (Parts p, double vi, double vj, double vk, double w)
{
  switch (p.i * 2 + (p.eps < 0.0))
    {
    case 0: /* x y z */
      return (BQuat){ vi, vj, vk, w };
    case 1: /* x z y */
      return (BQuat){ vi, vk, vj, w };
    case 2: /* y z x */
      return (BQuat){ vk, vi, vj, w };
    case 3: /* y x z */
      return (BQuat){ vj, vi, vk, w };
    case 4: /* z x y */
      return (BQuat){ vj, vk, vi, w };
    default: /* z y x */
      return (BQuat){ vk, vj, vi, w };
    }
}

BQuat
b_euler_to_quat (BEuler e, BEulerOrder order)
{
  Parts p;
  double t1, t2, t3;

  g_return_val_if_fail (VALID (order), b_quat_identity ());

  p = order_parts (order);
  /* Static angles t1 (about i, applied first), t2 (about j), t3 (about i or k). */
  t1 = p.rot ? e.v[2] : e.v[0];
  t2 = e.v[1];
  t3 = p.rot ? e.v[0] : e.v[2];

  if (p.rep)
    {
      /* q = q_i (t3) q_j (t2) q_i (t1) = [c2 cos (t+), c2 sin (t+) e_i, s2 cos (t-) e_j,
       * eps s2 sin (t-) e_k] with t+ = (t1 + t3)/2, t- = (t3 - t1)/2, expanded into products
       * of half-angle sines and cosines (Shoemake) rather than taking t1 + t3, which would
       * round away digits of large angles. */
      double s1, c1, s2, c2, s3, c3, cc, cs, sc, ss;

      half_sincos (0.5 * t1, &s1, &c1);
      half_sincos (0.5 * t2, &s2, &c2);
      half_sincos (0.5 * t3, &s3, &c3);
      cc = c1 * c3, cs = c1 * s3, sc = s1 * c3, ss = s1 * s3;
      return assemble (p, c2 * (cs + sc), s2 * (cc + ss), p.eps * s2 * (cs - sc), c2 * (cc - ss));
    }
  else
    {
      /* q = q_k (t3) q_j (t2) q_i (t1), expanded with e_i e_j = eps e_k. */
      double s1, c1, s2, c2, s3, c3;

      half_sincos (0.5 * t1, &s1, &c1);
      half_sincos (0.5 * t2, &s2, &c2);
      half_sincos (0.5 * t3, &s3, &c3);
      return assemble (p, s1 * c2 * c3 - p.eps * c1 * s2 * s3, c1 * s2 * c3 + p.eps * s1 * c2 * s3,
                       c1 * c2 * s3 - p.eps * s1 * s2 * c3, c1 * c2 * c3 + p.eps * s1 * s2 * s3);
    }
}

BMat3
b_euler_to_mat3 (BEuler e, BEulerOrder order)
{
  return b_quat_to_mat3 (b_euler_to_quat (e, order));
}

/* ---- decomposition ------------------------------------------------------------------------ */

static inline double
wrap_pi (double a)
{
  /* Sums of two atan2 results: within one turn of (-pi, pi]. */
  if (a > G_PI)
    return a - 2.0 * G_PI;
  if (a <= -G_PI)
    return a + 2.0 * G_PI;
  return a;
}

/* Below this, the vanishing half of the decomposition (|(c, d)| or |(a, b)| relative to |q|)
 * is rounding noise: the rotation is locked and the third angle is set by convention. Any
 * split of the coupled angle then recomposes within ~2 pi * 1e-14 rad. */
#define LOCK_EPS 1e-14

BEuler
b_euler_from_quat (BQuat q, BEulerOrder order)
{
  Parts p;
  double v[3], a, b, c, d, ab, cd, tp, tm, t1, t2, t3;

  g_return_val_if_fail (VALID (order), b_euler (0, 0, 0));

  p = order_parts (order);
  v[0] = q.x;
  v[1] = q.y;
  v[2] = q.z;
  if (!(isfinite (q.x) && isfinite (q.y) && isfinite (q.z) && isfinite (q.w)))
    return b_euler (0, 0, 0);

  /* Bernardes and Viollet, "Quaternion to Euler angles conversion: a direct, general and
   * computationally efficient method" (2022). A proper sequence i, j, i has
   *   w = c2 cos (t+),  q_i = c2 sin (t+),  q_j = s2 cos (t-),  eps q_k = s2 sin (t-),
   * so each angle comes from an atan2 of well-scaled numbers: no asin/acos, whose accuracy
   * collapses near lock. A Tait-Bryan sequence i, j, k becomes the proper i, j, i after
   * turning the frame by 90 deg about j, q' = (1 + e_j) q / sqrt 2, with t2' = t2 + pi/2 and
   * t3' = eps t3. */
  if (p.rep)
    {
      a = q.w;
      b = v[p.i];
      c = v[p.j];
      d = p.eps * v[p.k];
    }
  else
    {
      a = q.w - v[p.j];
      b = v[p.i] + p.eps * v[p.k];
      c = v[p.j] + q.w;
      d = p.eps * v[p.k] - v[p.i];
    }
  ab = sqrt (a * a + b * b);
  cd = sqrt (c * c + d * d);
  if (!(ab + cd > 0.0))
    return b_euler (0, 0, 0);
  t2 = 2.0 * atan2 (cd, ab);

  if (cd <= LOCK_EPS * (ab + cd) || ab <= LOCK_EPS * (ab + cd))
    {
      /* Locked: only t+ (t2 = 0) or t- (t2 = pi) is defined. The convention v2 = 0 zeroes
       * t3 for static orders and t1 for rotating ones (v2 is t1 there). */
      gboolean at_zero = cd <= LOCK_EPS * (ab + cd);
      double known = at_zero ? atan2 (b, a) : atan2 (d, c);

      if (p.rot)
        {
          t1 = 0.0;
          t3 = 2.0 * known; /* t3' = t+ + t- with t1 = 0 */
        }
      else
        {
          t3 = 0.0;
          t1 = at_zero ? 2.0 * known : -2.0 * known;
        }
      t3 = p.rep ? t3 : p.eps * t3;
    }
  else
    {
      tp = atan2 (b, a);
      tm = atan2 (d, c);
      t1 = tp - tm;
      t3 = tp + tm;
      if (!p.rep)
        t3 = p.eps * t3;
    }
  if (!p.rep)
    t2 -= G_PI_2;
  t1 = wrap_pi (t1);
  t3 = wrap_pi (t3);
  return p.rot ? b_euler (t3, t2, t1) : b_euler (t1, t2, t3);
}

BEuler
b_euler_from_mat3 (BMat3 m, BEulerOrder order)
{
  return b_euler_from_quat (b_quat_from_mat3 (m), order);
}

/* ---- branches, lock, hint ----------------------------------------------------------------- */

static inline double
wrap_any (double a)
{
  double r = remainder (a, 2.0 * G_PI);

  return r <= -G_PI ? r + 2.0 * G_PI : r;
}

BEuler
b_euler_alternate (BEuler e, BEulerOrder order)
{
  g_return_val_if_fail (b_euler_order_is_valid ((int) order), e);

  if (order_parts (order).rep)
    return b_euler (wrap_any (e.v[0] + G_PI), wrap_any (-e.v[1]), wrap_any (e.v[2] + G_PI));
  return b_euler (wrap_any (e.v[0] + G_PI), wrap_any (G_PI - e.v[1]), wrap_any (e.v[2] + G_PI));
}

double
b_euler_lock_distance (BEuler e, BEulerOrder order)
{
  g_return_val_if_fail (b_euler_order_is_valid ((int) order), 0.0);

  /* Locks are at v1 = k pi (proper) and pi/2 + k pi (Tait-Bryan). */
  if (order_parts (order).rep)
    return fabs (remainder (e.v[1], G_PI));
  return fabs (remainder (e.v[1] - G_PI_2, G_PI));
}

/* Beyond this many radians (160000 turns) a + 2 pi k is no longer within 1e-9 rad of the
 * rotation it stands for (the spacing of doubles there is 1e-10 and grows): a hint that far out
 * (a file's 1e300 degrees) is not followed, the angle stays in [-pi, pi]. */
#define MAX_TURN_HINT 1e6

static inline double
nearest_turn (double a, double target)
{
  /* a + 2 pi k closest to target. */
  if (G_UNLIKELY (!(fabs (target) <= MAX_TURN_HINT)))
    return a;
  return a + 2.0 * G_PI * nearbyint ((target - a) / (2.0 * G_PI));
}

static inline double
dist2 (BEuler a, BEuler b)
{
  double d0 = a.v[0] - b.v[0], d1 = a.v[1] - b.v[1], d2 = a.v[2] - b.v[2];

  return d0 * d0 + d1 * d1 + d2 * d2;
}

static inline BEuler
shift_towards (BEuler e, BEuler hint)
{
  return b_euler (nearest_turn (e.v[0], hint.v[0]), nearest_turn (e.v[1], hint.v[1]),
                  nearest_turn (e.v[2], hint.v[2]));
}

/* Sign s with v0 + s v2 the angle that stays defined at the lock of e (its middle angle at
 * the lock value): with t+- = (t1 +- t3')/2 from b_euler_from_quat, t2' = 0 fixes t1 + t3'
 * and t2' = pi fixes t3' - t1; t3' = eps t3 for Tait-Bryan. Swapping v0 and v2 for rotating
 * orders changes the line only by the factor s. */
static double
lock_sign (BEuler e, Parts p)
{
  gboolean at_zero;

  if (p.rep)
    at_zero = fabs (remainder (e.v[1], 2.0 * G_PI)) < G_PI_2;
  else
    at_zero = fabs (remainder (e.v[1] + G_PI_2, 2.0 * G_PI)) < G_PI_2; /* t2 = -pi/2 */
  if (p.rep)
    return at_zero ? 1.0 : -1.0;
  return at_zero ? p.eps : -p.eps;
}

BEuler
b_euler_from_quat_hint (BQuat q, BEulerOrder order, BEuler hint)
{
  BEuler e, best, cand;
  double best_d;

  g_return_val_if_fail (b_euler_order_is_valid ((int) order), hint);

  /* A hint beyond MAX_TURN_HINT is not given back even when it stands for q: its degrees
   * would not come back as the same double through a file (x pi / 180 and back, decimal
   * digits), and at that size an ulp is many turns, so its reader would get another rotation. */
  if (fabs (hint.v[0]) <= MAX_TURN_HINT && fabs (hint.v[1]) <= MAX_TURN_HINT
      && fabs (hint.v[2]) <= MAX_TURN_HINT
      && b_quat_angle_between (b_euler_to_quat (hint, order), q) <= SAME_ROTATION)
    return hint;

  e = b_euler_from_quat (q, order);
  best = shift_towards (e, hint);
  best_d = dist2 (best, hint);
  cand = shift_towards (b_euler_alternate (e, order), hint);
  if (dist2 (cand, hint) < best_d)
    {
      best = cand;
      best_d = dist2 (cand, hint);
    }

  /* At lock (middle angle within LOCK_HINT of it) every split of the coupled angle along
   * v0 + s v2 = const recomposes to q within SAME_ROTATION: moving by lambda along that line
   * turns the rotation by about lambda * lock distance <= pi * 1e-13. Take the split nearest
   * the hint, the hint projected on the line: that keeps a dialog showing the artist's own
   * split at 90 deg and a BVH curve continuous through the lock. */
  if (b_euler_lock_distance (e, order) <= LOCK_HINT)
    {
      Parts p = order_parts (order);
      double s = lock_sign (e, p);
      double r;

      cand = best; /* its middle angle is already the nearest one to the hint */
      r = wrap_any ((cand.v[0] + s * cand.v[2]) - (hint.v[0] + s * hint.v[2]));
      cand.v[0] = hint.v[0] + 0.5 * r;
      cand.v[2] = hint.v[2] + 0.5 * s * r;
      if (dist2 (cand, hint) < best_d
          && b_quat_angle_between (b_euler_to_quat (cand, order), q) <= SAME_ROTATION)
        best = cand;
    }
  return best;
}

BEuler
b_euler_lerp (BEuler a, BEuler b, double t)
{
  return b_euler ((1.0 - t) * a.v[0] + t * b.v[0], (1.0 - t) * a.v[1] + t * b.v[1],
                  (1.0 - t) * a.v[2] + t * b.v[2]);
}
