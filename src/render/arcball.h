/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shoemake's arcball (Graphics Interface 1992): a pointer drag inside a circle on screen as a
 * rotation, for turning a bone in any viewport. The circle is a ball seen from the front; a
 * press and the current pointer position are two points on it, and the rotation is the
 * quaternion [from x to, from . to], which turns by twice the arc between them, so a drag from
 * the centre to the rim is half a turn and dragging back undoes any path (no drift). GL-free.
 *
 * View space here: x right, y up, z toward the viewer (window pixels have y down). */
#pragma once

#include "camera.h"

G_BEGIN_DECLS

typedef struct
{
  double cx, cy; /* the ball's centre in window pixels, y down */
  double radius; /* in pixels, > 0 */
  BVec3 from;    /* the press point on the ball, unit, view space */
} BArcball;

/* The unit vector on the ball under window pixel (x, y): inside the circle, the point on the
 * front hemisphere; outside, the nearest point of the rim (z = 0). */
BVec3 b_arcball_map (double cx, double cy, double radius, double x, double y);
void b_arcball_begin (BArcball *ball, double cx, double cy, double radius, double x, double y);
/* The rotation, in view space, from the press point to the pointer at (x, y). */
BQuat b_arcball_drag (const BArcball *ball, double x, double y);
/* A view-space rotation as the same rotation in world space for that camera (its axis mapped
 * through the camera's right, up and backward vectors). */
BQuat b_arcball_view_to_world (BQuat view_rotation, const BCamera *camera);
/* The rotation with its angle (taken in [0, 180] deg) rounded to a multiple of step radians,
 * about the same axis; the identity when it rounds to 0. Ctrl-dragging snaps to 5 deg. */
BQuat b_arcball_snap (BQuat q, double step);
/* A bone's new local rotation after its world rotation parent_world * local turns by
 * world_delta: parent_world^-1 * world_delta * parent_world * local. */
BQuat b_arcball_rotate_local (BQuat local, BQuat parent_world, BQuat world_delta);

G_END_DECLS
