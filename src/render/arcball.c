/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The arcball: pointer to ball, Shoemake's drag quaternion, the view-to-world change of frame,
 * angle snapping and the bone-local form of a world rotation. */
#include "config.h"

#include <math.h>

#include "arcball.h"

BVec3
b_arcball_map (double cx, double cy, double radius, double x, double y)
{
  double r = radius > 0 ? radius : 1;
  double px = (x - cx) / r;
  double py = (cy - y) / r;
  double d2 = px * px + py * py;

  if (d2 > 1)
    {
      double d = sqrt (d2);
      return b_vec3 (px / d, py / d, 0);
    }
  return b_vec3 (px, py, sqrt (1 - d2));
}

void
b_arcball_begin (BArcball *ball, double cx, double cy, double radius, double x, double y)
{
  g_return_if_fail (ball != NULL);

  ball->cx = cx;
  ball->cy = cy;
  ball->radius = radius > 0 ? radius : 1;
  ball->from = b_arcball_map (cx, cy, ball->radius, x, y);
}

BQuat
b_arcball_drag (const BArcball *ball, double x, double y)
{
  g_return_val_if_fail (ball != NULL, b_quat_identity ());

  BVec3 to = b_arcball_map (ball->cx, ball->cy, ball->radius, x, y);
  BVec3 axis = b_vec3_cross (ball->from, to);
  /* Both points are unit vectors, so this is a unit quaternion; normalising only removes
   * rounding. */
  return b_quat_normalize (b_quat (axis.x, axis.y, axis.z, b_vec3_dot (ball->from, to)));
}

BQuat
b_arcball_view_to_world (BQuat q, const BCamera *camera)
{
  BVec3 forward, right, up, axis;

  g_return_val_if_fail (camera != NULL, q);

  b_camera_basis (camera, &forward, &right, &up);
  /* View z points at the viewer: the camera's backward direction. */
  axis = b_vec3_add (b_vec3_add (b_vec3_scale (right, q.x), b_vec3_scale (up, q.y)),
                     b_vec3_scale (forward, -q.z));
  return b_quat (axis.x, axis.y, axis.z, q.w);
}

BQuat
b_arcball_snap (BQuat q, double step)
{
  BVec3 axis;
  double angle;

  g_return_val_if_fail (step > 0, q);

  b_quat_to_axis_angle (b_quat_normalize (q), &axis, &angle);
  angle = round (angle / step) * step;
  if (angle == 0)
    return b_quat_identity ();
  return b_quat_from_axis_angle (axis, angle);
}

BQuat
b_arcball_rotate_local (BQuat local, BQuat parent_world, BQuat world_delta)
{
  BQuat p = b_quat_normalize (parent_world);

  return b_quat_normalize (
      b_quat_mul (b_quat_mul (b_quat_conjugate (p), b_quat_mul (world_delta, p)), local));
}
