/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of sampling against poses computed by hand: each interpolation, clamping, loops,
 * multi-turn segments, world transforms through a chain, and cursor against binary search. */
#include <math.h>
#include <string.h>

#include "sample.h"

#define DEG (G_PI / 180)
#define ID b_quat (0, 0, 0, 1)

/* Rotations about one axis, written out by hand rather than through quat.c. */
static BQuat
qx (double deg)
{
  return b_quat (sin (deg * DEG / 2), 0, 0, cos (deg * DEG / 2));
}

static BQuat
qy (double deg)
{
  return b_quat (0, sin (deg * DEG / 2), 0, cos (deg * DEG / 2));
}

static BQuat
qz (double deg)
{
  return b_quat (0, 0, sin (deg * DEG / 2), cos (deg * DEG / 2));
}

/* Same rotation (q or -q) within tol per component. */
static void
assert_rotation (BQuat got, BQuat want, double tol)
{
  double d = got.x * want.x + got.y * want.y + got.z * want.z + got.w * want.w;
  double s = d < 0 ? -1 : 1;
  if (fabs (got.x - s * want.x) > tol || fabs (got.y - s * want.y) > tol
      || fabs (got.z - s * want.z) > tol || fabs (got.w - s * want.w) > tol)
    g_error ("rotation (%.17g, %.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g, %.17g)", got.x,
             got.y, got.z, got.w, want.x, want.y, want.z, want.w);
}

static void
assert_vec3 (BVec3 got, BVec3 want, double tol)
{
  if (fabs (got.x - want.x) > tol || fabs (got.y - want.y) > tol || fabs (got.z - want.z) > tol)
    g_error ("vector (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", got.x, got.y, got.z,
             want.x, want.y, want.z);
}

static void
add_rotation (BTrack *track, double t, BQuat q, BInterp interp)
{
  BKey k = b_key_rotation (q);
  k.interp = interp;
  b_track_set_key (track, t, &k);
}

static void
add_vector (BTrack *track, double t, BVec3 v, BInterp interp)
{
  BKey k = b_key_vector (v);
  k.interp = interp;
  b_track_set_key (track, t, &k);
}

static BQuat
rot (const BTrack *track, double t)
{
  return b_sample_rotation (track, t, B_EULER_XYZ, -1, NULL);
}

static BVec3
vec (const BTrack *track, double t)
{
  return b_sample_vector (track, t, -1, NULL);
}

static void
test_hold (void)
{
  g_autoptr (BTrack) r = b_track_new (B_TRACK_ROTATION);
  g_autoptr (BTrack) v = b_track_new (B_TRACK_TRANSLATION);

  add_rotation (r, 0, qz (10), B_INTERP_HOLD);
  add_rotation (r, 1, qz (90), B_INTERP_SLERP);
  assert_rotation (rot (r, 0.5), qz (10), 1e-15);
  assert_rotation (rot (r, 0.999999), qz (10), 1e-15);
  assert_rotation (rot (r, 1), qz (90), 1e-15);

  add_vector (v, 0, b_vec3 (1, 2, 3), B_INTERP_HOLD);
  add_vector (v, 2, b_vec3 (5, 5, 5), B_INTERP_HOLD);
  assert_vec3 (vec (v, 1.9), b_vec3 (1, 2, 3), 0);
  assert_vec3 (vec (v, 2), b_vec3 (5, 5, 5), 0);
}

static void
test_slerp (void)
{
  g_autoptr (BTrack) r = b_track_new (B_TRACK_ROTATION);
  g_autoptr (BTrack) v = b_track_new (B_TRACK_TRANSLATION);

  add_rotation (r, 0, qz (0), B_INTERP_SLERP);
  add_rotation (r, 2, qz (90), B_INTERP_SLERP);
  /* Stored on the far side of the sphere: set_key aligns it, so this is the short way. */
  add_rotation (r, 3, b_quat_negate (qz (150)), B_INTERP_SLERP);
  assert_rotation (rot (r, 0.5), qz (22.5), 1e-15);
  assert_rotation (rot (r, 1), qz (45), 1e-15);
  assert_rotation (rot (r, 1.5), qz (67.5), 1e-15);
  assert_rotation (rot (r, 2.25), qz (105), 1e-15);
  assert_rotation (rot (r, 2.5), qz (120), 1e-15);

  add_vector (v, 0, b_vec3 (0, 0, 0), B_INTERP_SLERP);
  add_vector (v, 2, b_vec3 (2, 4, -6), B_INTERP_EULER); /* euler on a vector is a lerp too */
  add_vector (v, 3, b_vec3 (0, 0, 0), B_INTERP_SLERP);
  assert_vec3 (vec (v, 0.5), b_vec3 (0.5, 1, -1.5), 1e-15);
  assert_vec3 (vec (v, 2.75), b_vec3 (0.5, 1, -1.5), 1e-15);
}

/* Lander's ambiguity: Ry (180) typed as (180, 0, 180) or as (0, 180, 0) in the static order
 * XYZ (R = Rz Ry Rx). Halfway from (0, 0, 0) the lerped angles give two different poses:
 * (90, 0, 90) is qz (90) qx (90) = (1/2, 1/2, 1/2, 1/2); (0, 90, 0) is qy (90). */
static void
test_euler (void)
{
  BQuat ry180 = b_quat (0, 1, 0, 0);
  double h = sqrt (0.5);

  g_autoptr (BTrack) typed = b_track_new (B_TRACK_ROTATION);
  BKey k0 = b_key_rotation (ID);
  k0.interp = B_INTERP_EULER;
  k0.has_hint = TRUE;
  k0.hint = b_euler (0, 0, 0);
  BKey k1 = b_key_rotation (ry180);
  k1.has_hint = TRUE;
  k1.hint = b_euler (G_PI, 0, G_PI);
  b_track_set_key (typed, 0, &k0);
  b_track_set_key (typed, 1, &k1);
  assert_rotation (rot (typed, 0.5), b_quat (0.5, 0.5, 0.5, 0.5), 1e-15);
  /* At a quarter: (45, 0, 45) = qz (45) qx (45) = (c s, s^2, c s, c^2), half-angle 22.5. */
  double s = sin (22.5 * DEG), c = cos (22.5 * DEG);
  assert_rotation (rot (typed, 0.25), b_quat (c * s, s * s, c * s, c * c), 1e-15);
  /* Slerp between the same keys ignores the hints. */
  assert_rotation (b_sample_rotation (typed, 0.5, B_EULER_XYZ, B_INTERP_SLERP, NULL), qy (90),
                   1e-15);

  /* The other triple for the same key. */
  b_track_key (typed, 1)->hint = b_euler (0, G_PI, 0);
  assert_rotation (rot (typed, 0.5), b_quat (0, h, 0, h), 1e-15);

  /* A hint that no longer recomposes to the key is ignored: the triple closest to the
   * previous key's, (0, 180, 0), is used. */
  b_track_key (typed, 1)->hint = b_euler (G_PI / 2, 0, 0);
  assert_rotation (rot (typed, 0.5), b_quat (0, h, 0, h), 1e-15);
  b_track_key (typed, 1)->has_hint = FALSE;
  assert_rotation (rot (typed, 0.5), b_quat (0, h, 0, h), 1e-15);

  /* The previous key's triple steers the next one: after (180, 0, 180) typed at key 1, a key
   * 2 without a hint at Ry (180) again keeps (180, 0, 180), so segment 1 stands still. */
  b_track_key (typed, 1)->has_hint = TRUE;
  b_track_key (typed, 1)->hint = b_euler (G_PI, 0, G_PI);
  b_track_key (typed, 1)->interp = B_INTERP_EULER;
  BKey k2 = b_key_rotation (ry180);
  b_track_set_key (typed, 2, &k2);
  assert_rotation (rot (typed, 1.5), ry180, 1e-15);

  /* The order is the bone's: in ZYX (R = Rx Ry Rz) the triple (180, 0, 180) is
   * qx (180) qz (180) = Ry (-180), and halfway (90, 0, 90) is qx (90) qz (90) =
   * (1/2, -1/2, 1/2, 1/2). */
  BQuat half_zyx = b_quat (0.5, -0.5, 0.5, 0.5);
  assert_rotation (b_sample_rotation (typed, 0.5, B_EULER_ZYX, -1, NULL), half_zyx, 1e-15);
}

/* Keys without hints take the triple closest to the previous key's, unrolled from the last
 * typed one, so a lerp ends at the triple the artist typed. Keys Ry (0, 60, 120, 180), XYZ:
 * 60 typed as (0, 60, 0), 120 untyped, 180 typed as (180, 0, 180). Key 2's triple is then
 * (0, 120, 0) (closest to (0, 60, 0)), and halfway to key 3 the angles are (90, 60, 90):
 * qz (90) qy (60) qx (90). Without the unrolling, key 2 would be (180, 60, 180), whose lerp
 * to (180, 0, 180) stays on the y axis. */
static void
test_euler_unroll (void)
{
  g_autoptr (BTrack) r = b_track_new (B_TRACK_ROTATION);
  static const double typed[4][3] = { { 0, 0, 0 }, { 0, 60, 0 }, { 0 }, { 180, 0, 180 } };

  for (guint i = 0; i < 4; i++)
    {
      BKey k = b_key_rotation (qy (60.0 * i));
      k.interp = B_INTERP_EULER;
      k.has_hint = i != 2;
      k.hint = b_euler (typed[i][0] * DEG, typed[i][1] * DEG, typed[i][2] * DEG);
      b_track_set_key (r, i, &k);
    }
  assert_rotation (rot (r, 1.5), qy (90), 1e-14);
  assert_rotation (rot (r, 2.5), b_quat_mul (qz (90), b_quat_mul (qy (60), qx (90))), 1e-14);
}

/* The Euler path starts at the key as stored, sign included, even when the key's triple
 * recomposes to -q. */
static void
test_euler_sign (void)
{
  g_autoptr (BTrack) r = b_track_new (B_TRACK_ROTATION);
  BKey k0 = b_key_rotation (b_quat (0, -1, 0, 0));
  k0.interp = B_INTERP_EULER;
  k0.has_hint = TRUE;
  k0.hint = b_euler (G_PI, 0, G_PI); /* recomposes to (0, 1, 0, 0) */
  BKey k1 = b_key_rotation (b_quat (0, -sqrt (0.5), 0, -sqrt (0.5)));
  b_track_set_key (r, 0, &k0);
  b_track_set_key (r, 1, &k1);

  BQuat q = rot (r, 1e-9);
  g_assert_cmpfloat (q.y, <, -0.999999);
}

/* glTF CUBICSPLINE: p(u) = h00 p0 + h10 dt m0 + h01 p1 + h11 dt m1. */
static void
test_cubic_tangents (void)
{
  g_autoptr (BTrack) v = b_track_new (B_TRACK_TRANSLATION);
  BKey a = b_key_vector (b_vec3 (0, 0, 0));
  BKey b = b_key_vector (b_vec3 (1, 0, 0));
  a.interp = B_INTERP_CUBIC;
  a.has_tangents = TRUE;
  a.out_tangent = b_quat (1, 0, 2, 0); /* per second; the segment lasts 2 s */
  b.has_tangents = TRUE;
  b.in_tangent = b_quat (0, 3, 0, 0);
  b_track_set_key (v, 0, &a);
  b_track_set_key (v, 2, &b);
  /* u = 1/2: h00 = h01 = 1/2, h10 = 1/8, h11 = -1/8; dt = 2.
   * x = 1/8 * 2 * 1 + 1/2 = 0.75; y = -1/8 * 2 * 3 = -0.75; z = 1/8 * 2 * 2 = 0.5 */
  assert_vec3 (vec (v, 1), b_vec3 (0.75, -0.75, 0.5), 1e-15);
  /* u = 1/4: h00 = 27/32, h10 = 9/64, h01 = 5/32, h11 = -3/64. */
  assert_vec3 (vec (v, 0.5), b_vec3 (9.0 / 32 + 5.0 / 32, -9.0 / 32, 9.0 / 16), 1e-15);

  g_autoptr (BTrack) r = b_track_new (B_TRACK_ROTATION);
  BKey q0 = b_key_rotation (ID);
  BKey q1 = b_key_rotation (qz (90));
  q0.interp = B_INTERP_CUBIC;
  q0.has_tangents = TRUE;
  q0.out_tangent = b_quat (0, 0, 1, 0);
  q1.has_tangents = TRUE; /* in_tangent zero */
  b_track_set_key (r, 0, &q0);
  b_track_set_key (r, 1, &q1);
  /* u = 1/2, dt = 1: raw = (0, 0, 1/8 + sin45 / 2, 1/2 + cos45 / 2), then normalized. */
  double z = 0.125 + sqrt (0.5) / 2, w = 0.5 + sqrt (0.5) / 2, n = sqrt (z * z + w * w);
  assert_rotation (rot (r, 0.5), b_quat (0, 0, z / n, w / n), 1e-15);
}

static void
test_cubic_catmull_rom (void)
{
  g_autoptr (BTrack) v = b_track_new (B_TRACK_TRANSLATION);
  for (guint i = 0; i < 4; i++)
    add_vector (v, i, b_vec3 (i * i, 0, 1), B_INTERP_CUBIC);

  /* Inner segment: slopes (4 - 0) / 2 = 2 and (9 - 1) / 2 = 4; at u = 1/2:
   * 1/2 * 1 + 1/8 * 2 + 1/2 * 4 - 1/8 * 4 = 2.25, the parabola itself. */
  assert_vec3 (vec (v, 1.5), b_vec3 (2.25, 0, 1), 1e-14);
  /* First segment: the key stands in for the missing neighbour: slope (1 - 0) / 1 = 1 at
   * key 0, 2 at key 1; at u = 1/2: 1/8 + 1/2 - 2/8 = 0.375. */
  assert_vec3 (vec (v, 0.5), b_vec3 (0.375, 0, 1), 1e-14);
  /* Last segment: slopes 4 and (9 - 4) / 1 = 5: 4 / 2 + 4 / 8 + 9 / 2 - 5 / 8 = 6.375. */
  assert_vec3 (vec (v, 2.5), b_vec3 (6.375, 0, 1), 1e-14);

  /* Uneven spacing: keys at 0, 1, 3 with x = 0, 1, 3 (a straight line) stay on it. */
  g_autoptr (BTrack) line = b_track_new (B_TRACK_TRANSLATION);
  add_vector (line, 0, b_vec3 (0, 0, 0), B_INTERP_CUBIC);
  add_vector (line, 1, b_vec3 (1, 0, 0), B_INTERP_CUBIC);
  add_vector (line, 3, b_vec3 (3, 0, 0), B_INTERP_CUBIC);
  for (double t = 0; t <= 3; t += 0.125)
    assert_vec3 (vec (line, t), b_vec3 (t, 0, 0), 1e-14);
}

/* Squad of rotations about one axis is a scalar spline in the angle a: control angles
 * s_i = a_i - (a_{i+1} - 2 a_i + a_{i-1}) / 4 (missing neighbour: the key itself), and
 * angle (u) = A + 2u(1-u) (B - A) with A = lerp (a_i, a_{i+1}, u), B = lerp (s_i, s_{i+1}, u). */
static double
squad_angle (const double *a, guint n, guint i, double u)
{
  double s[2];
  for (guint j = 0; j < 2; j++)
    {
      guint k = i + j;
      double prev = k > 0 ? a[k - 1] : a[k];
      double next = k + 1 < n ? a[k + 1] : a[k];
      s[j] = a[k] - (next - 2 * a[k] + prev) / 4;
    }
  double A = a[i] + (a[i + 1] - a[i]) * u;
  double B = s[0] + (s[1] - s[0]) * u;
  return A + 2 * u * (1 - u) * (B - A);
}

static void
test_cubic_squad (void)
{
  static const double angles[] = { 0, 40, 100, 120, 60 };
  guint n = G_N_ELEMENTS (angles);
  g_autoptr (BTrack) r = b_track_new (B_TRACK_ROTATION);

  for (guint i = 0; i < n; i++)
    add_rotation (r, i, qx (angles[i]), B_INTERP_CUBIC);
  for (guint i = 0; i + 1 < n; i++)
    for (double u = 0.125; u < 1; u += 0.125)
      assert_rotation (rot (r, i + u), qx (squad_angle (angles, n, i, u)), 1e-12);

  /* Keys pass through exactly, and the curve is not the slerp one (70 deg there): squad
   * gives 71.25 deg. */
  assert_rotation (rot (r, 2), qx (100), 1e-15);
  g_assert_cmpfloat (fabs (b_quat_dot (rot (r, 1.5), qx (70))), <, cos (1 * DEG / 2));
}

static void
test_clamp (void)
{
  g_autoptr (BTrack) r = b_track_new (B_TRACK_ROTATION);
  g_autoptr (BTrack) v = b_track_new (B_TRACK_SCALE);

  /* Empty: identity and zero (b_sample_clip uses the rest value instead). */
  assert_rotation (rot (r, 0.3), ID, 1e-15);
  assert_vec3 (vec (v, 0.3), b_vec3 (0, 0, 0), 0);

  add_rotation (r, 0.5, qy (30), B_INTERP_SLERP);
  add_vector (v, 0.5, b_vec3 (2, 2, 2), B_INTERP_SLERP);
  /* One key: everywhere. */
  assert_rotation (rot (r, -100), qy (30), 1e-15);
  assert_rotation (rot (r, 100), qy (30), 1e-15);
  assert_vec3 (vec (v, 7), b_vec3 (2, 2, 2), 0);

  add_rotation (r, 1.5, qy (90), B_INTERP_SLERP);
  add_vector (v, 1.5, b_vec3 (4, 4, 4), B_INTERP_SLERP);
  assert_rotation (rot (r, 0), qy (30), 1e-15);
  assert_rotation (rot (r, 0.49), qy (30), 1e-15);
  assert_rotation (rot (r, 1.0), qy (60), 1e-15);
  assert_rotation (rot (r, 1.51), qy (90), 1e-15);
  assert_rotation (rot (r, 1e300), qy (90), 1e-15);
  assert_rotation (rot (r, NAN), qy (30), 1e-15);
  assert_vec3 (vec (v, -1), b_vec3 (2, 2, 2), 0);
  assert_vec3 (vec (v, 1), b_vec3 (3, 3, 3), 1e-15);
  assert_vec3 (vec (v, 3), b_vec3 (4, 4, 4), 0);
}

static BDocument *
one_bone_document (gboolean loop)
{
  BDocument *doc = b_document_new ();
  b_document_add_bone (doc, "root", -1, b_vec3 (0, 0, 0), ID, B_EULER_XYZ);
  BClip *clip = b_clip_new ("spin", 2, 10, 1);
  clip->loop = loop;
  b_document_add_clip (doc, clip);
  BTrack *r = b_clip_track (clip, 0, B_TRACK_ROTATION);
  add_rotation (r, 0, qz (0), B_INTERP_SLERP);
  add_rotation (r, 1, qz (90), B_INTERP_SLERP);
  add_rotation (r, 2, qz (0), B_INTERP_SLERP);
  return doc;
}

static void
test_loop (void)
{
  g_autoptr (BDocument) doc = one_bone_document (TRUE);
  BClip *clip = b_document_clip (doc, 0);
  g_autoptr (BPose) pose = b_pose_new (1);

  g_assert_cmpfloat (b_clip_map_time (clip, 0.5), ==, 0.5);
  g_assert_cmpfloat (b_clip_map_time (clip, 2.5), ==, 0.5);
  g_assert_cmpfloat (b_clip_map_time (clip, 2), ==, 0);
  g_assert_cmpfloat (b_clip_map_time (clip, 7.25), ==, 1.25);
  g_assert_cmpfloat (b_clip_map_time (clip, -0.5), ==, 1.5);
  g_assert_cmpfloat (b_clip_map_time (clip, -4), ==, 0);
  g_assert_false (signbit (b_clip_map_time (clip, -4)));
  double m = b_clip_map_time (clip, -1e-20);
  g_assert_cmpfloat (m, >=, 0);
  g_assert_cmpfloat (m, <, 2);

  b_sample_clip (doc->skeleton, clip, 2.5, -1, NULL, pose);
  assert_rotation (pose->local[0].rotation, qz (45), 1e-15);
  b_sample_clip (doc->skeleton, clip, -0.5, -1, NULL, pose);
  assert_rotation (pose->local[0].rotation, qz (45), 1e-15);
  b_sample_clip (doc->skeleton, clip, 5.0, -1, NULL, pose);
  assert_rotation (pose->local[0].rotation, qz (90), 1e-15);

  /* Not looping: times pass through and clamp. */
  clip->loop = FALSE;
  g_assert_cmpfloat (b_clip_map_time (clip, 2.5), ==, 2.5);
  g_assert_cmpfloat (b_clip_map_time (clip, -0.5), ==, -0.5);
  b_sample_clip (doc->skeleton, clip, 2.5, -1, NULL, pose);
  assert_rotation (pose->local[0].rotation, qz (0), 1e-15);
  b_sample_clip (doc->skeleton, clip, 0.5, -1, NULL, pose);
  assert_rotation (pose->local[0].rotation, qz (45), 1e-15);
}

static void
test_turns (void)
{
  g_autoptr (BTrack) spin = b_track_new (B_TRACK_ROTATION);
  BKey a = b_key_rotation (ID);
  a.turns = 2;
  a.turn_axis = b_vec3 (0, 1, 0);
  BKey b = b_key_rotation (ID);
  b_track_set_key (spin, 0, &a);
  b_track_set_key (spin, 1, &b);

  /* 720 deg between two identical keys: an eighth of the way is 90 deg. */
  assert_rotation (rot (spin, 0.125), qy (90), 1e-15);
  assert_rotation (rot (spin, 0.375), qy (270), 1e-15);
  assert_rotation (rot (spin, 0.5), qy (360), 1e-15);
  assert_rotation (rot (spin, 0.625), qy (450), 1e-15);
  /* Every interpolation but hold follows the arc. */
  for (int mode = B_INTERP_EULER; mode < B_INTERP_N_MODES; mode++)
    assert_rotation (b_sample_rotation (spin, 0.125, B_EULER_XYZ, mode, NULL), qy (90), 1e-15);
  assert_rotation (b_sample_rotation (spin, 0.125, B_EULER_XYZ, B_INTERP_HOLD, NULL), ID, 1e-15);

  /* Different keys: turns add to the shortest path about its axis. */
  g_autoptr (BTrack) more = b_track_new (B_TRACK_ROTATION);
  BKey c = b_key_rotation (qz (30));
  c.turns = 1;
  BKey d = b_key_rotation (qz (120));
  b_track_set_key (more, 0, &c);
  b_track_set_key (more, 1, &d);
  /* 90 + 360 = 450 deg: at 0.2, 30 + 90; at 0.6, 30 + 270. */
  assert_rotation (rot (more, 0.2), qz (120), 1e-14);
  assert_rotation (rot (more, 0.6), qz (300), 1e-14);
  /* Negative: 90 - 360 = -270 deg, the other way round. */
  b_track_key (more, 0)->turns = -1;
  assert_rotation (rot (more, 0.5), qz (30 - 135), 1e-14);
  assert_rotation (rot (more, 1.0 / 3), qz (30 - 90), 1e-14);

  /* Keys equal but for rounding noise spin about turn_axis, not about the noise. */
  g_autoptr (BTrack) noisy = b_track_new (B_TRACK_ROTATION);
  BKey g = b_key_rotation (ID);
  g.turns = 1;
  g.turn_axis = b_vec3 (0, 0, 1);
  BKey h = b_key_rotation (b_quat (1e-13, 0, 0, 1));
  b_track_set_key (noisy, 0, &g);
  b_track_set_key (noisy, 1, &h);
  assert_rotation (rot (noisy, 0.25), qz (90), 1e-12);

  /* A rotated start: the arc is about the parent-frame axis, applied after q0. */
  g_autoptr (BTrack) tilted = b_track_new (B_TRACK_ROTATION);
  BKey e = b_key_rotation (qx (90));
  e.turns = 1;
  e.turn_axis = b_vec3 (0, 0, 1);
  BKey f = b_key_rotation (qx (90));
  b_track_set_key (tilted, 0, &e);
  b_track_set_key (tilted, 1, &f);
  BQuat want = b_quat_mul (qz (90), qx (90));
  assert_rotation (rot (tilted, 0.25), want, 1e-15);
}

/* root at (1, 0, 0) turned 90 deg about z; child 1 along the root's x, turned 90 more;
 * grandchild 1 along the child's x. By hand: child at (1, 1, 0), grandchild at
 * (1, 1, 0) + Rz (180) (1, 0, 0) = (0, 1, 0). The bones are stored children first. */
static void
test_world_chain (void)
{
  g_autoptr (BDocument) doc = b_document_new ();
  b_document_add_bone (doc, "hand", 1, b_vec3 (1, 0, 0), ID, B_EULER_XYZ);
  b_document_add_bone (doc, "arm", 2, b_vec3 (1, 0, 0), ID, B_EULER_XYZ);
  b_document_add_bone (doc, "shoulder", -1, b_vec3 (5, 5, 5), ID, B_EULER_XYZ);
  BClip *clip = b_clip_new ("reach", 1, 10, 3);
  b_document_add_clip (doc, clip);
  add_rotation (b_clip_track (clip, 2, B_TRACK_ROTATION), 0, qz (90), B_INTERP_SLERP);
  add_vector (b_clip_track (clip, 2, B_TRACK_TRANSLATION), 0, b_vec3 (1, 0, 0), B_INTERP_SLERP);
  add_rotation (b_clip_track (clip, 1, B_TRACK_ROTATION), 0, qz (90), B_INTERP_SLERP);

  g_autoptr (BPose) pose = b_pose_new (3);
  b_sample_clip (doc->skeleton, clip, 0.5, -1, NULL, pose);
  assert_vec3 (b_pose_world_position (pose, 2), b_vec3 (1, 0, 0), 1e-14);
  assert_vec3 (b_pose_world_position (pose, 1), b_vec3 (1, 1, 0), 1e-14);
  assert_vec3 (b_pose_world_position (pose, 0), b_vec3 (0, 1, 0), 1e-14);
  assert_rotation (b_pose_world_rotation (pose, 2), qz (90), 1e-14);
  assert_rotation (b_pose_world_rotation (pose, 1), qz (180), 1e-14);
  assert_rotation (b_pose_world_rotation (pose, 0), qz (180), 1e-14);
  /* Local values: the empty rotation track of the hand is its rest. */
  assert_rotation (pose->local[0].rotation, ID, 1e-15);
  assert_vec3 (pose->local[0].translation, b_vec3 (1, 0, 0), 0);
  assert_vec3 (pose->local[1].scale, b_vec3 (1, 1, 1), 0);
  /* The bottom row stays (0, 0, 0, 1). */
  for (guint b = 0; b < 3; b++)
    {
      g_assert_cmpfloat (pose->world[b].m[3][0], ==, 0);
      g_assert_cmpfloat (pose->world[b].m[3][3], ==, 1);
    }

  /* The shoulder scaled by 2 along its x: M = T (1, 0, 0) Rz (90) S (2, 1, 1). The arm is at
   * M (1, 0, 0) = (1, 0, 0) + Rz (90) (2, 0, 0) = (1, 2, 0); the hand at
   * M (T (1, 0, 0) + Rz (90) (1, 0, 0)) = M (1, 1, 0) = (1, 0, 0) + Rz (90) (2, 1, 0) =
   * (0, 2, 0). The arm's world matrix Rz (90) S Rz (90) has columns (-1, 0, 0), (0, -2, 0),
   * (0, 0, 1): its rotation is still Rz (180). */
  add_vector (b_clip_track (clip, 2, B_TRACK_SCALE), 0, b_vec3 (2, 1, 1), B_INTERP_SLERP);
  b_sample_clip (doc->skeleton, clip, 0.5, -1, NULL, pose);
  assert_vec3 (b_pose_world_position (pose, 1), b_vec3 (1, 2, 0), 1e-14);
  assert_vec3 (b_pose_world_position (pose, 0), b_vec3 (0, 2, 0), 1e-14);
  assert_rotation (b_pose_world_rotation (pose, 1), qz (180), 1e-14);

  /* The rest pose: identity rotations, offsets add up. */
  b_pose_set_rest (pose, doc->skeleton);
  assert_vec3 (b_pose_world_position (pose, 0), b_vec3 (7, 5, 5), 1e-14);
  assert_rotation (b_pose_world_rotation (pose, 0), ID, 1e-14);
}

static void
test_override (void)
{
  g_autoptr (BTrack) r = b_track_new (B_TRACK_ROTATION);
  add_rotation (r, 0, qz (0), B_INTERP_HOLD);
  add_rotation (r, 1, qz (80), B_INTERP_HOLD);
  add_rotation (r, 2, qz (0), B_INTERP_HOLD);

  assert_rotation (rot (r, 0.5), qz (0), 1e-15);
  assert_rotation (b_sample_rotation (r, 0.5, B_EULER_XYZ, B_INTERP_SLERP, NULL), qz (40), 1e-15);
  /* Euler angles about z alone lerp like slerp. */
  assert_rotation (b_sample_rotation (r, 0.25, B_EULER_XYZ, B_INTERP_EULER, NULL), qz (20), 1e-14);
  assert_rotation (b_sample_rotation (r, 1.5, B_EULER_XYZ, B_INTERP_HOLD, NULL), qz (80), 1e-15);

  g_autoptr (BTrack) v = b_track_new (B_TRACK_TRANSLATION);
  add_vector (v, 0, b_vec3 (0, 0, 0), B_INTERP_CUBIC);
  add_vector (v, 1, b_vec3 (1, 0, 0), B_INTERP_CUBIC);
  add_vector (v, 2, b_vec3 (4, 0, 0), B_INTERP_CUBIC);
  assert_vec3 (b_sample_vector (v, 0.5, B_INTERP_SLERP, NULL), b_vec3 (0.5, 0, 0), 1e-15);
  assert_vec3 (b_sample_vector (v, 0.5, B_INTERP_HOLD, NULL), b_vec3 (0, 0, 0), 0);
}

/* Random clips: every interpolation, hints, tangents, turns; random key spacing. */
static BDocument *
random_document (GRand *rand, guint n_bones)
{
  BDocument *doc = b_document_new ();
  for (guint b = 0; b < n_bones; b++)
    {
      g_autofree char *name = g_strdup_printf ("bone%u", b);
      int parent = b == 0 ? -1 : g_rand_int_range (rand, 0, (gint32) b);
      b_document_add_bone (doc, name, parent, b_vec3 (0, 1, 0), ID,
                           (BEulerOrder) g_rand_int_range (rand, 0, B_EULER_N_ORDERS));
    }
  BClip *clip = b_clip_new ("random", 4, 10, n_bones);
  b_document_add_clip (doc, clip);
  for (guint b = 0; b < n_bones; b++)
    for (guint kind = 0; kind < B_TRACK_N_KINDS; kind++)
      {
        BTrack *track = b_clip_track (clip, b, (BTrackKind) kind);
        guint n = (guint) g_rand_int_range (rand, 0, 12);
        double t = g_rand_double_range (rand, -0.5, 0.5);
        for (guint i = 0; i < n; i++)
          {
            BKey k;
            if (kind == B_TRACK_ROTATION)
              {
                BEuler e = b_euler (g_rand_double_range (rand, -3, 3),
                                    g_rand_double_range (rand, -1.5, 1.5),
                                    g_rand_double_range (rand, -3, 3));
                BEulerOrder order = b_skeleton_bone (doc->skeleton, b)->order;
                k = b_key_rotation (b_euler_to_quat (e, order));
                k.has_hint = g_rand_boolean (rand);
                k.hint = e;
                if (g_rand_int_range (rand, 0, 5) == 0)
                  {
                    k.turns = g_rand_int_range (rand, -2, 3);
                    k.turn_axis = b_vec3 (0, 0, 1);
                  }
              }
            else
              k = b_key_vector (
                  b_vec3 (g_rand_double (rand), g_rand_double (rand), g_rand_double (rand)));
            k.interp = (guint8) g_rand_int_range (rand, 0, B_INTERP_N_MODES);
            if (k.interp == B_INTERP_CUBIC && g_rand_boolean (rand))
              {
                k.has_tangents = TRUE;
                k.in_tangent = b_quat (g_rand_double (rand), 0, g_rand_double (rand), 0.5);
                k.out_tangent = b_quat (0, g_rand_double (rand), 0.25, g_rand_double (rand));
              }
            b_track_set_key (track, t, &k);
            t += g_rand_double_range (rand, 0.01, 0.8);
          }
      }
  return doc;
}

static gboolean
poses_identical (const BPose *a, const BPose *b)
{
  return memcmp (a->local, b->local, a->n_bones * sizeof (BTransform)) == 0
         && memcmp (a->world, b->world, a->n_bones * sizeof (BMat4)) == 0;
}

static void
test_cursor_random (void)
{
  guint32 seed = 7031;
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);
  g_test_message ("seed %u", seed);

  for (guint round = 0; round < 20; round++)
    {
      g_autoptr (BDocument) doc = random_document (rand, 12);
      BClip *clip = b_document_clip (doc, 0);
      clip->loop = round % 2;
      g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (12);
      g_autoptr (BPose) with = b_pose_new (12);
      g_autoptr (BPose) without = b_pose_new (12);
      double t = -1;

      for (guint i = 0; i < 400; i++)
        {
          /* Mostly forward playback at various speeds, sometimes a jump anywhere. */
          if (g_rand_int_range (rand, 0, 10) == 0)
            t = g_rand_double_range (rand, -1, 10);
          else
            t += g_rand_double_range (rand, 0, 0.2);
          int mode = g_rand_int_range (rand, 0, 4) == 0 ? g_rand_int_range (rand, 0, 4) : -1;
          b_sample_clip (doc->skeleton, clip, t, mode, cursor, with);
          b_sample_clip (doc->skeleton, clip, t, mode, NULL, without);
          if (!poses_identical (with, without))
            g_error ("seed %u, round %u: cursor and binary search differ at t = %.17g", seed, round,
                     t);
        }
      /* A cursor made for fewer bones is ignored, not overrun. */
      g_autoptr (BSampleCursor) small = b_sample_cursor_new (3);
      b_sample_clip (doc->skeleton, clip, 1.3, -1, small, with);
      b_sample_clip (doc->skeleton, clip, 1.3, -1, NULL, without);
      g_assert_true (poses_identical (with, without));
      b_sample_cursor_reset (cursor);
      b_sample_clip (doc->skeleton, clip, 3.3, -1, cursor, with);
      b_sample_clip (doc->skeleton, clip, 3.3, -1, NULL, without);
      g_assert_true (poses_identical (with, without));
    }
}

/* Sampling is continuous inside segments: no jumps in the pose between close times, for
 * every interpolation (a sign slip or a wrong segment would show up as one). */
static void
test_continuity_random (void)
{
  guint32 seed = 4242;
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);
  g_test_message ("seed %u", seed);

  for (guint round = 0; round < 10; round++)
    {
      g_autoptr (BDocument) doc = random_document (rand, 6);
      BClip *clip = b_document_clip (doc, 0);
      for (guint b = 0; b < 6; b++)
        {
          const BTrack *track = b_clip_track (clip, b, B_TRACK_ROTATION);
          BEulerOrder order = b_skeleton_bone (doc->skeleton, b)->order;
          for (guint i = 0; i + 1 < b_track_n_keys (track); i++)
            {
              double t0 = b_track_time (track, i), t1 = b_track_time (track, i + 1);
              BQuat prev = b_sample_rotation (track, t0, order, -1, NULL);
              for (guint s = 1; s <= 64; s++)
                {
                  BQuat q = b_sample_rotation (track, t0 + (t1 - t0) * s / 64.5, order, -1, NULL);
                  double d = fabs (b_quat_dot (prev, q));
                  /* Turns move up to 5 pi over the segment and an Euler lerp of typed
                   * triples at most 6 + 3 + 6 rad: < 0.25 rad per 1/64.5 step. */
                  if (d < cos (0.25 / 2))
                    g_error ("seed %u: bone %u segment %u jumps at step %u (dot %g)", seed, b, i, s,
                             d);
                  prev = q;
                }
            }
        }
    }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/core/sample/hold", test_hold);
  g_test_add_func ("/core/sample/slerp", test_slerp);
  g_test_add_func ("/core/sample/euler", test_euler);
  g_test_add_func ("/core/sample/euler/unroll", test_euler_unroll);
  g_test_add_func ("/core/sample/euler/sign", test_euler_sign);
  g_test_add_func ("/core/sample/cubic/tangents", test_cubic_tangents);
  g_test_add_func ("/core/sample/cubic/catmull-rom", test_cubic_catmull_rom);
  g_test_add_func ("/core/sample/cubic/squad", test_cubic_squad);
  g_test_add_func ("/core/sample/clamp", test_clamp);
  g_test_add_func ("/core/sample/loop", test_loop);
  g_test_add_func ("/core/sample/turns", test_turns);
  g_test_add_func ("/core/sample/world/chain", test_world_chain);
  g_test_add_func ("/core/sample/override", test_override);
  g_test_add_func ("/core/sample/cursor/random", test_cursor_random);
  g_test_add_func ("/core/sample/continuity/random", test_continuity_random);

  return g_test_run ();
}
