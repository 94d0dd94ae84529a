/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reference the sampling tests and the sampling benchmark measure slerp against: the
 * closed-form slerp in long double, and the rotation angle between a sampled quaternion and
 * it. Header-only: included by tests/core/test-sample-cache.c and tests/bench/bench-sample.c. */
#pragma once

#include <math.h>

#include "quat.h"

/* The exact slerp of a and b at u in long double (closed form after the hemisphere flip). */
static inline void
exact_slerp (BQuat a, BQuat b, double u, long double out[4])
{
  long double pa[4] = { a.x, a.y, a.z, a.w }, pb[4] = { b.x, b.y, b.z, b.w };
  long double d = 0, p[4], s = 0, n = 0;

  for (int k = 0; k < 4; k++)
    d += pa[k] * pb[k];
  if (d < 0)
    for (int k = 0; k < 4; k++)
      pb[k] = -pb[k];
  d = fabsl (d);
  for (int k = 0; k < 4; k++)
    {
      p[k] = pb[k] - d * pa[k];
      s += p[k] * p[k];
    }
  long double theta = atan2l (sqrtl (s), d);
  long double wa = theta > 0 ? sinl ((1 - u) * theta) / sinl (theta) : 1 - u;
  long double wb = theta > 0 ? sinl (u * theta) / sinl (theta) : u;
  for (int k = 0; k < 4; k++)
    {
      out[k] = wa * pa[k] + wb * pb[k];
      n += out[k] * out[k];
    }
  n = sqrtl (n);
  for (int k = 0; k < 4; k++)
    out[k] /= n;
}

/* Rotation angle between q and the unit quaternion want (q and -q alike); how far |q| is from
 * 1 in *norm_error unless it is NULL. */
static inline double
angle_to (BQuat q, const long double want[4], double *norm_error)
{
  long double g[4] = { q.x, q.y, q.z, q.w }, dm = 0, ds = 0, n = 0;

  for (int k = 0; k < 4; k++)
    n += g[k] * g[k];
  n = sqrtl (n);
  if (norm_error)
    *norm_error = (double) fabsl (n - 1);
  for (int k = 0; k < 4; k++)
    {
      long double a = g[k] / n;
      dm += (a - want[k]) * (a - want[k]);
      ds += (a + want[k]) * (a + want[k]);
    }
  return (double) (4 * atan2l (sqrtl (fminl (dm, ds)), sqrtl (fmaxl (dm, ds))));
}
