/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Euler angles in all 24 conventions of Shoemake's "Euler Angle Conversion" (Graphics Gems
 * IV, 1994), to and from quaternions and matrices, and the closest-to-hint decomposition that
 * keeps dialogs and curves continuous.
 *
 * An order is Shoemake's four bits: inner axis i (X=0, Y=1, Z=2), parity, repetition and
 * frame, value ((i*2 + parity)*2 + repetition)*2 + frame. The integer is for code only;
 * files and the UI use the order's name (b_euler_order_name()).
 *
 * Naming follows Maya and Blender, which artists know. The letters are the axes in the order
 * the rotations are applied, and v[0], v[1], v[2] of a BEuler are the angles about the first,
 * second and third letter. On column vectors (v' = R v):
 *
 *   static frame (plain name, about the parent's fixed axes)
 *     "XYZ"  R = Rz(v2) Ry(v1) Rx(v0)      "XZY"  R = Ry(v2) Rz(v1) Rx(v0)
 *     "YZX"  R = Rx(v2) Rz(v1) Ry(v0)      "YXZ"  R = Rz(v2) Rx(v1) Ry(v0)
 *     "ZXY"  R = Ry(v2) Rx(v1) Rz(v0)      "ZYX"  R = Rx(v2) Ry(v1) Rz(v0)
 *     "XYX"  R = Rx(v2) Ry(v1) Rx(v0)      ... and likewise XZX, YZY, YXY, ZXZ, ZYZ
 *   rotating frame ("r" prefix: each rotation about the axes the previous ones moved)
 *     "rXYZ" R = Rx(v0) Ry(v1) Rz(v2)      ... and likewise for the other 11 sequences
 *
 * three.js and Lander's 1998 column name orders by the product instead: their "XYZ" is
 * q = qx * qy * qz, R = Rx Ry Rz, which is our "ZYX" (same matrix as our "rXYZ"). With
 * angles: three's Euler (a, b, c, "XYZ") = our ZYX (c, b, a) = our rXYZ (a, b, c).
 * A BVH channel list "Zrotation Yrotation Xrotation" is R = Rz Ry Rx: our "XYZ" (the
 * channel letters read backwards give our static name).
 *
 * graphene (graphene_euler_t, used by the tests as an independent check) names the same 24
 * orders with a frame prefix: our "ABC" is GRAPHENE_EULER_ORDER_SABC, our "rABC" is
 * GRAPHENE_EULER_ORDER_RABC (XYZ = SXYZ, rZYX = RZYX, ZXZ = SZXZ, rXYZ = RXYZ, ...); its
 * deprecated GRAPHENE_EULER_ORDER_XYZ ... _ZYX are SXYZ ... SZYX. Graphene 1.10 takes the
 * angles of graphene_euler_init_from_radians () by axis (x about X ...), gives those of a
 * decomposition by position (get_x = our v0), and its matrices act on row vectors (its
 * matrix is our transpose). tests/core/test-graphene.c has the full table and the parts of
 * graphene that are wrong (proper orders, euler_to_quaternion).
 *
 * Gimbal lock: the middle angle v1 at +-90 deg (Tait-Bryan: three different axes) or at
 * 0 / 180 deg (proper Euler: first and last axis the same).
 */
#pragma once

#include "quat.h"

G_BEGIN_DECLS

typedef enum
{
  B_EULER_XYZ = 0,
  B_EULER_rZYX = 1,
  B_EULER_XYX = 2,
  B_EULER_rXYX = 3,
  B_EULER_XZY = 4,
  B_EULER_rYZX = 5,
  B_EULER_XZX = 6,
  B_EULER_rXZX = 7,
  B_EULER_YZX = 8,
  B_EULER_rXZY = 9,
  B_EULER_YZY = 10,
  B_EULER_rYZY = 11,
  B_EULER_YXZ = 12,
  B_EULER_rZXY = 13,
  B_EULER_YXY = 14,
  B_EULER_rYXY = 15,
  B_EULER_ZXY = 16,
  B_EULER_rYXZ = 17,
  B_EULER_ZXZ = 18,
  B_EULER_rZXZ = 19,
  B_EULER_ZYX = 20,
  B_EULER_rXYZ = 21,
  B_EULER_ZYZ = 22,
  B_EULER_rZYZ = 23,
  B_EULER_N_ORDERS = 24,
} BEulerOrder;

/* Three angles in radians; v[k] turns about axis b_euler_order_axis (order, k). */
typedef struct
{
  double v[3];
} BEuler;

BEuler b_euler (double v0, double v1, double v2);

/* "XYZ", "rZYX", ...; NULL for an invalid order. */
const char *b_euler_order_name (BEulerOrder order);
/* The order with that name; FALSE (and *order untouched) for an unknown name. */
gboolean b_euler_order_from_name (const char *name, BEulerOrder *order);
/* The matrix product for display, e.g. "Rz·Ry·Rx" for "XYZ" (UTF-8, static string). */
const char *b_euler_order_product (BEulerOrder order);
gboolean b_euler_order_is_valid (int order);
/* Proper Euler (first and last axis equal) rather than Tait-Bryan. */
gboolean b_euler_order_is_proper (BEulerOrder order);
gboolean b_euler_order_is_rotating (BEulerOrder order);
/* Axis (0 = X, 1 = Y, 2 = Z) of the k-th angle, k in 0..2. */
int b_euler_order_axis (BEulerOrder order, int k);
/* The static order whose letters are the given axes (first applied first), e.g. 0,1,2 ->
 * XYZ; FALSE when the axes do not form an order (a == b or b == c). */
gboolean b_euler_order_from_axes (int a, int b, int c, BEulerOrder *order);

BQuat b_euler_to_quat (BEuler e, BEulerOrder order);
BMat3 b_euler_to_mat3 (BEuler e, BEulerOrder order);
/* Defined everywhere: at gimbal lock it returns a triple that recomposes to the same
 * rotation (v2 = 0 by convention there), never NaN. v0, v2 in (-pi, pi]; v1 in [-pi/2, pi/2]
 * (Tait-Bryan) or [0, pi] (proper). Every angle comes from an atan2 (no asin/acos), so the
 * triple recomposes to q within 1e-13 rad also next to the lock. q need not be unit. */
BEuler b_euler_from_quat (BQuat q, BEulerOrder order);
BEuler b_euler_from_mat3 (BMat3 m, BEulerOrder order);
/* The triple equivalent to q nearest to hint (both branches, any multiple of 2 pi on each
 * angle, and at lock the split of the coupled angle that is nearest): the Euler filter.
 * Returns hint itself when hint already recomposes to q within 1e-12. Nearest is in the
 * Euclidean distance of the three angles. "At lock" means the middle angle within 1e-13 rad
 * of a lock value, where every split recomposes within 1e-12 rad; the result is then the
 * hint projected on the line v0 +- v2 = const. Farther from lock only the two branches are
 * the same rotation (however close the lock). */
BEuler b_euler_from_quat_hint (BQuat q, BEulerOrder order, BEuler hint);
/* The other branch of the same rotation: Tait-Bryan (v0+pi, pi-v1, v2+pi), proper Euler
 * (v0+pi, -v1, v2+pi), each angle wrapped to (-pi, pi]. */
BEuler b_euler_alternate (BEuler e, BEulerOrder order);
/* Distance in radians of the middle angle from the nearest gimbal-lock value (any turn:
 * pi/2 + k pi for Tait-Bryan, k pi for proper Euler). */
double b_euler_lock_distance (BEuler e, BEulerOrder order);
/* Component-wise lerp: the flawed method the column warns about, kept to show it. */
BEuler b_euler_lerp (BEuler a, BEuler b, double t);

G_END_DECLS
