/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Poses: allocation, rest poses, and world transforms through the hierarchy (the hot loop
 * after sampling the local transforms). */
#include "sample.h"

#include <math.h>
#include <string.h>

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
