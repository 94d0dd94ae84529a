/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Vectors, rotation matrices and unit quaternions in double precision: the value types
 * everything in Broome computes with, and the interpolations between rotations.
 *
 * Prefix: value types of src/core are named B<Thing> and their functions b_<thing>_<verb>()
 * (the short form of the project prefix "broome", used only for these small types).
 *
 * Conventions, once for the whole project:
 * - column vectors: a matrix acts as v' = M v, and M = A * B applies B first;
 * - BMat3/BMat4 are stored row-major: m[row][col];
 * - BQuat is laid out x, y, z, w (glTF order); q and -q are the same rotation;
 * - angles are radians everywhere inside; degrees only at the edges (UI, BVH, CLI text).
 */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

typedef struct
{
  double x, y, z;
} BVec3;

/* A quaternion x i + y j + z k + w. Layout x, y, z, w. */
typedef struct
{
  double x, y, z, w;
} BQuat;

typedef struct
{
  double m[3][3];
} BMat3;

typedef struct
{
  double m[4][4];
} BMat4;

/* vectors */
BVec3 b_vec3 (double x, double y, double z);
BVec3 b_vec3_add (BVec3 a, BVec3 b);
BVec3 b_vec3_sub (BVec3 a, BVec3 b);
BVec3 b_vec3_scale (BVec3 a, double s);
double b_vec3_dot (BVec3 a, BVec3 b);
BVec3 b_vec3_cross (BVec3 a, BVec3 b);
double b_vec3_length (BVec3 a);
/* Returns the zero vector unchanged. */
BVec3 b_vec3_normalize (BVec3 a);
BVec3 b_vec3_lerp (BVec3 a, BVec3 b, double t);

/* matrices */
BMat3 b_mat3_identity (void);
BMat3 b_mat3_mul (BMat3 a, BMat3 b);
BVec3 b_mat3_mul_vec3 (BMat3 a, BVec3 v);
BMat3 b_mat3_transpose (BMat3 a);
BMat4 b_mat4_identity (void);
BMat4 b_mat4_mul (BMat4 a, BMat4 b);
/* translate(t) * rotate(q) * scale(s) */
BMat4 b_mat4_from_trs (BVec3 t, BQuat q, BVec3 s);
/* a (p, 1); divided by the resulting w only when it is not 1 (projective matrices). */
BVec3 b_mat4_mul_point (BMat4 a, BVec3 p);
BVec3 b_mat4_get_translation (BMat4 a);
BMat3 b_mat4_get_mat3 (BMat4 a);

/* quaternions */
BQuat b_quat (double x, double y, double z, double w);
BQuat b_quat_identity (void);
/* a * b: applies b first, then a (as the matrices do). */
BQuat b_quat_mul (BQuat a, BQuat b);
BQuat b_quat_conjugate (BQuat q);
/* conjugate / |q|^2; the identity for the zero quaternion. */
BQuat b_quat_inverse (BQuat q);
double b_quat_dot (BQuat a, BQuat b);
double b_quat_length (BQuat q);
/* Unit length; the identity for a zero (or non-finite) quaternion. */
BQuat b_quat_normalize (BQuat q);
BQuat b_quat_negate (BQuat q);
BVec3 b_quat_rotate (BQuat q, BVec3 v);
/* Rotation matrix of a unit quaternion (scaled by 2/|q|^2, so a slightly non-unit q still
 * gives an orthonormal matrix). */
BMat3 b_quat_to_mat3 (BQuat q);
/* Shepperd's method: picks the largest of w, x, y, z to divide by, robust for every trace
 * sign. The matrix must be a rotation (orthonormal, det +1) up to rounding. */
BQuat b_quat_from_mat3 (BMat3 m);
/* log of a unit quaternion: (axis * angle/2, 0); exp is its inverse. */
BQuat b_quat_log (BQuat q);
BQuat b_quat_exp (BQuat q);
/* Angle in [0, pi] of the rotation that takes a to b (q and -q count as the same); from
 * atan2, so accurate for tiny angles, where 2 acos (|dot|) is not. */
double b_quat_angle_between (BQuat a, BQuat b);
/* The sign-canonical form: w > 0, or the first non-zero of (w, x, y, z) positive. */
BQuat b_quat_canonical (BQuat q);
/* -q when dot (q, reference) < 0: keeps consecutive keys in one hemisphere. */
BQuat b_quat_align (BQuat q, BQuat reference);

/* axis-angle: axis need not be unit; a zero axis gives the identity. */
BQuat b_quat_from_axis_angle (BVec3 axis, double angle);
/* angle in [0, pi], |w| clamped to 1; the identity gives axis (1, 0, 0) and angle 0. */
void b_quat_to_axis_angle (BQuat q, BVec3 *axis, double *angle);

/* interpolation: t in [0, 1] (values outside extrapolate); unit inputs, results are unit. */
/* Shortest path: flips b to a's hemisphere first. t = 0 and t = 1 return a and (flipped) b
 * exactly. For t in (0, 1) the weights come from a series without acos, sin or a division
 * by sin (theta) (Eberly 2011), so tiny and large angles are equally exact (below 3e-15 rad
 * from the closed form); outside [0, 1] the closed form on the great circle is used. */
BQuat b_quat_slerp (BQuat a, BQuat b, double t);
/* Slerp along the path as given, without the hemisphere flip (for multi-turn segments). */
BQuat b_quat_slerp_long (BQuat a, BQuat b, double t);
/* Normalized lerp, after the same hemisphere flip as slerp. */
BQuat b_quat_nlerp (BQuat a, BQuat b, double t);
/* Shoemake's intermediate control point s_i for squad through q_prev, q, q_next
 * (all in one hemisphere). */
BQuat b_quat_squad_control (BQuat q_prev, BQuat q, BQuat q_next);
/* squad (q0, q1, s0, s1, t) = slerp (slerp (q0, q1, t), slerp (s0, s1, t), 2t(1-t)), the
 * inner slerps without hemisphere flip (b_quat_slerp_long): the control points are built
 * for the signs given. C1 at the keys when consecutive segments share their control point
 * and the keys are evenly spaced in time. */
BQuat b_quat_squad (BQuat q0, BQuat q1, BQuat s0, BQuat s1, double t);

G_END_DECLS
