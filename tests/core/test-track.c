/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of keyframe tracks: sorted insertion, replacement, hemisphere continuity, lookup,
 * equality and the validation messages. */
#include <math.h>
#include <string.h>

#include "track.h"

/* Rotation by deg degrees about z, written out by hand rather than through quat.c. */
static BQuat
qz (double deg)
{
  double h = deg * G_PI / 360;
  BQuat q = { 0, 0, sin (h), cos (h) };
  return q;
}

static void
assert_quat_bits (BQuat got, BQuat want)
{
  g_assert_cmpfloat (got.x, ==, want.x);
  g_assert_cmpfloat (got.y, ==, want.y);
  g_assert_cmpfloat (got.z, ==, want.z);
  g_assert_cmpfloat (got.w, ==, want.w);
}

static BQuat
neg (BQuat q)
{
  BQuat r = { -q.x, -q.y, -q.z, -q.w };
  return r;
}

static double
dot (BQuat a, BQuat b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

static void
test_names (void)
{
  static const char *const names[] = { "hold", "euler", "slerp", "cubic" };
  for (guint i = 0; i < B_INTERP_N_MODES; i++)
    {
      BInterp back = B_INTERP_N_MODES;
      g_assert_cmpstr (b_interp_name ((BInterp) i), ==, names[i]);
      g_assert_true (b_interp_from_name (names[i], &back));
      g_assert_cmpint (back, ==, i);
    }
  BInterp untouched = B_INTERP_CUBIC;
  g_assert_false (b_interp_from_name ("linear", &untouched));
  g_assert_false (b_interp_from_name ("Slerp", &untouched));
  g_assert_cmpint (untouched, ==, B_INTERP_CUBIC);
  g_assert_cmpstr (b_track_kind_name (B_TRACK_ROTATION), ==, "rotation");
  g_assert_cmpstr (b_track_kind_name (B_TRACK_TRANSLATION), ==, "translation");
  g_assert_cmpstr (b_track_kind_name (B_TRACK_SCALE), ==, "scale");
}

static void
test_key_defaults (void)
{
  BKey r = b_key_rotation (qz (30));
  BKey v = b_key_vector (b_vec3 (1, 2, 3));

  g_assert_cmpint (r.interp, ==, B_INTERP_SLERP);
  g_assert_cmpint (r.turns, ==, 0);
  g_assert_false (r.has_hint);
  g_assert_false (r.has_tangents);
  assert_quat_bits (r.value.q, qz (30));
  g_assert_cmpint (v.interp, ==, B_INTERP_SLERP);
  g_assert_cmpfloat (v.value.v.x, ==, 1);
  g_assert_cmpfloat (v.value.v.z, ==, 3);
}

static void
test_set_key_order (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_TRANSLATION);
  BKey k = b_key_vector (b_vec3 (0, 0, 0));

  g_assert_cmpuint (b_track_set_key (track, 0.5, &k), ==, 0);
  g_assert_cmpuint (b_track_set_key (track, 0.1, &k), ==, 0);
  g_assert_cmpuint (b_track_set_key (track, 0.3, &k), ==, 1);
  g_assert_cmpuint (b_track_set_key (track, 0.7, &k), ==, 3);
  g_assert_cmpuint (b_track_n_keys (track), ==, 4);
  g_assert_cmpfloat (b_track_time (track, 0), ==, 0.1);
  g_assert_cmpfloat (b_track_time (track, 1), ==, 0.3);
  g_assert_cmpfloat (b_track_time (track, 2), ==, 0.5);
  g_assert_cmpfloat (b_track_time (track, 3), ==, 0.7);
  g_assert_true (b_track_validate (track, NULL));
}

static void
test_set_key_replace (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_TRANSLATION);
  BKey a = b_key_vector (b_vec3 (1, 0, 0));
  BKey b = b_key_vector (b_vec3 (2, 0, 0));
  BKey c = b_key_vector (b_vec3 (3, 0, 0));

  b_track_set_key (track, 0.3, &a);
  /* Within 1e-9 s it is the same key, which keeps its time. */
  g_assert_cmpuint (b_track_set_key (track, 0.3 + 5e-10, &b), ==, 0);
  g_assert_cmpuint (b_track_n_keys (track), ==, 1);
  g_assert_cmpfloat (b_track_time (track, 0), ==, 0.3);
  g_assert_cmpfloat (b_track_key (track, 0)->value.v.x, ==, 2);
  /* 2e-9 s away is another key. */
  g_assert_cmpuint (b_track_set_key (track, 0.3 + 2e-9, &c), ==, 1);
  g_assert_cmpuint (b_track_n_keys (track), ==, 2);
  g_assert_cmpfloat (b_track_key (track, 1)->value.v.x, ==, 3);
}

static void
test_set_key_normalize (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  BKey k = b_key_rotation (b_quat (0, 0, 0, 2));

  b_track_set_key (track, 0, &k);
  assert_quat_bits (b_track_key (track, 0)->value.q, b_quat (0, 0, 0, 1));

  k = b_key_rotation (b_quat (0, 0, 3, 4));
  b_track_set_key (track, 1, &k);
  g_assert_cmpfloat_with_epsilon (b_track_key (track, 1)->value.q.z, 0.6, 1e-15);
  g_assert_cmpfloat_with_epsilon (b_track_key (track, 1)->value.q.w, 0.8, 1e-15);
}

static void
test_set_key_hemisphere (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  BKey a = b_key_rotation (qz (0));
  BKey b = b_key_rotation (qz (160));
  BKey c = b_key_rotation (qz (300)); /* w < 0: the far side of the identity */

  b_track_set_key (track, 0, &a);
  b_track_set_key (track, 2, &b);
  g_assert_cmpfloat (dot (b_track_key (track, 1)->value.q, qz (160)), >, 0.999999);

  /* The inserted key flips to the previous key's side (qz (-60))... */
  g_assert_cmpuint (b_track_set_key (track, 1, &c), ==, 1);
  g_assert_cmpfloat (dot (b_track_key (track, 1)->value.q, neg (qz (300))), >, 0.999999);
  /* ...and the next key is realigned to it: dot (qz (-60), qz (160)) < 0. */
  g_assert_cmpfloat (dot (b_track_key (track, 2)->value.q, neg (qz (160))), >, 0.999999);
  for (guint i = 1; i < 3; i++)
    g_assert_cmpfloat (dot (b_track_key (track, i - 1)->value.q, b_track_key (track, i)->value.q),
                       >=, 0);

  /* Tangents are derivatives of the stored components: a flipped key flips them too. */
  BKey d = b_key_rotation (qz (170)); /* key 2 is -qz (160) now */
  d.has_tangents = TRUE;
  d.in_tangent = b_quat (0, 0, 1, 2);
  d.out_tangent = b_quat (0, 0, -3, 4);
  g_assert_cmpuint (b_track_set_key (track, 3, &d), ==, 3);
  g_assert_cmpfloat (dot (b_track_key (track, 3)->value.q, neg (qz (170))), >, 0.999999);
  assert_quat_bits (b_track_key (track, 3)->in_tangent, b_quat (0, 0, -1, -2));
  assert_quat_bits (b_track_key (track, 3)->out_tangent, b_quat (0, 0, 3, -4));
  b_track_remove_key (track, 3);

  /* Removing it leaves A and B neighbours again, realigned. */
  b_track_remove_key (track, 1);
  g_assert_cmpuint (b_track_n_keys (track), ==, 2);
  g_assert_cmpfloat (dot (b_track_key (track, 1)->value.q, qz (160)), >, 0.999999);
}

static void
test_set_key_turns_keep_sign (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  BKey a = b_key_rotation (qz (0));
  BKey b = b_key_rotation (neg (qz (90)));

  a.turns = 1;
  b_track_set_key (track, 0, &a);
  b_track_set_key (track, 1, &b);
  /* Across a segment with turns the sign is the artist's, not ours. */
  g_assert_cmpfloat (dot (b_track_key (track, 1)->value.q, neg (qz (90))), >, 0.999999);

  b_track_make_continuous (track);
  g_assert_cmpfloat (dot (b_track_key (track, 1)->value.q, neg (qz (90))), >, 0.999999);

  /* Without turns the same key is flipped over. */
  b_track_key (track, 0)->turns = 0;
  b_track_make_continuous (track);
  g_assert_cmpfloat (dot (b_track_key (track, 1)->value.q, qz (90)), >, 0.999999);
}

static void
test_make_continuous (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);

  /* Appended directly, as a loader would, with alternating signs. */
  for (guint i = 0; i < 6; i++)
    {
      double t = i;
      BKey k = b_key_rotation (i % 2 ? neg (qz (30.0 * i)) : qz (30.0 * i));
      k.has_tangents = TRUE;
      k.out_tangent = i % 2 ? b_quat (0, 0, -1, 0) : b_quat (0, 0, 1, 0);
      g_array_append_val (track->times, t);
      g_array_append_val (track->keys, k);
    }
  b_track_make_continuous (track);
  for (guint i = 0; i < 6; i++)
    {
      const BKey *k = b_track_key (track, i);
      g_assert_cmpfloat (dot (k->value.q, qz (30.0 * i)), >, 0.999999);
      /* Tangents are derivatives of the components: they flip with the key. */
      g_assert_cmpfloat (k->out_tangent.z, ==, 1);
    }
}

static void
test_find (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_SCALE);
  BKey k = b_key_vector (b_vec3 (1, 1, 1));

  g_assert_cmpint (b_track_find_segment (track, 0.5), ==, -1);
  g_assert_cmpint (b_track_find_key (track, 0.5, 1), ==, -1);
  for (guint i = 0; i < 5; i++)
    b_track_set_key (track, 0.25 * i, &k);

  g_assert_cmpint (b_track_find_segment (track, -1), ==, -1);
  g_assert_cmpint (b_track_find_segment (track, 0), ==, 0);
  g_assert_cmpint (b_track_find_segment (track, 0.3), ==, 1);
  g_assert_cmpint (b_track_find_segment (track, 0.5), ==, 2);
  g_assert_cmpint (b_track_find_segment (track, 0.74), ==, 2);
  g_assert_cmpint (b_track_find_segment (track, 1.0), ==, 4);
  g_assert_cmpint (b_track_find_segment (track, 7.0), ==, 4);
  g_assert_cmpint (b_track_find_segment (track, NAN), ==, -1);

  g_assert_cmpint (b_track_find_key (track, 0.5, 1e-9), ==, 2);
  g_assert_cmpint (b_track_find_key (track, 0.51, 1e-9), ==, -1);
  g_assert_cmpint (b_track_find_key (track, 0.51, 0.02), ==, 2);
  g_assert_cmpint (b_track_find_key (track, 0.49, 0.02), ==, 2);
  /* Nearest wins when two are within tolerance. */
  g_assert_cmpint (b_track_find_key (track, 0.37, 0.2), ==, 1);
  g_assert_cmpint (b_track_find_key (track, 0.38, 0.2), ==, 2);
  g_assert_cmpint (b_track_find_key (track, -0.01, 0.02), ==, 0);
  g_assert_cmpint (b_track_find_key (track, 1.01, 0.02), ==, 4);
}

static void
test_copy_equal (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  for (guint i = 0; i < 4; i++)
    {
      BKey k = b_key_rotation (qz (20.0 * i));
      k.interp = (guint8) (i % B_INTERP_N_MODES);
      b_track_set_key (track, 0.1 * i, &k);
    }
  g_autoptr (BTrack) copy = b_track_copy (track);
  g_assert_true (b_track_equal (track, copy));

  /* Fields a key does not use are not compared. */
  b_track_key (copy, 1)->hint = b_euler (1, 2, 3);
  b_track_key (copy, 2)->turn_axis = b_vec3 (0, 1, 0);
  b_track_key (copy, 3)->in_tangent = b_quat (5, 5, 5, 5);
  g_assert_true (b_track_equal (track, copy));

  /* Used ones are, bitwise: -0.0 is not 0.0. */
  b_track_key (copy, 1)->has_hint = TRUE;
  g_assert_false (b_track_equal (track, copy));
  b_track_key (copy, 1)->has_hint = FALSE;
  b_track_key (copy, 0)->value.q.x = -0.0;
  g_assert_false (b_track_equal (track, copy));
  b_track_key (copy, 0)->value.q.x = 0.0;
  g_assert_true (b_track_equal (track, copy));
  g_array_index (copy->times, double, 3) = nextafter (b_track_time (track, 3), 1);
  g_assert_false (b_track_equal (track, copy));

  /* The copy is deep. */
  g_array_index (copy->times, double, 3) = b_track_time (track, 3);
  b_track_remove_key (copy, 0);
  g_assert_cmpuint (b_track_n_keys (track), ==, 4);

  g_autoptr (BTrack) vectors = b_track_new (B_TRACK_SCALE);
  g_autoptr (BTrack) rotations = b_track_new (B_TRACK_ROTATION);
  g_assert_false (b_track_equal (vectors, rotations));
}

static void
test_hint_matches (void)
{
  BEuler e = b_euler (0.3, -0.2, 1.1);
  BKey k = b_key_rotation (b_euler_to_quat (e, B_EULER_XYZ));

  g_assert_false (b_key_hint_matches (&k, B_EULER_XYZ));
  k.has_hint = TRUE;
  k.hint = e;
  g_assert_true (b_key_hint_matches (&k, B_EULER_XYZ));
  k.value.q = b_quat_negate (k.value.q);
  g_assert_true (b_key_hint_matches (&k, B_EULER_XYZ));
  g_assert_false (b_key_hint_matches (&k, B_EULER_ZYX));
  k.hint.v[1] += 1e-6;
  g_assert_false (b_key_hint_matches (&k, B_EULER_XYZ));
}

static void
test_segment_arc (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  BKey a = b_key_rotation (qz (0));
  BKey b = b_key_rotation (qz (90));
  BVec3 axis;
  double angle;

  b_track_set_key (track, 0, &a);
  b_track_set_key (track, 1, &b);
  g_assert_true (b_track_segment_arc (track, 0, &axis, &angle));
  g_assert_cmpfloat_with_epsilon (angle, G_PI / 2, 1e-14);
  g_assert_cmpfloat_with_epsilon (axis.z, 1, 1e-14);

  b_track_key (track, 0)->turns = -1;
  g_assert_true (b_track_segment_arc (track, 0, &axis, &angle));
  g_assert_cmpfloat_with_epsilon (angle, G_PI / 2 - 2 * G_PI, 1e-14);

  /* Equal keys: the turn axis carries the spin, and without one there is none. */
  b_track_key (track, 1)->value.q = qz (0);
  b_track_key (track, 0)->turns = 2;
  g_assert_false (b_track_segment_arc (track, 0, &axis, &angle));
  g_assert_cmpfloat (angle, ==, 0);
  b_track_key (track, 0)->turn_axis = b_vec3 (0, 2, 0);
  g_assert_true (b_track_segment_arc (track, 0, &axis, &angle));
  g_assert_cmpfloat_with_epsilon (angle, 4 * G_PI, 1e-14);
  g_assert_cmpfloat (axis.y, ==, 1);
  /* Keys equal but for rounding noise: the noise has no meaningful axis, turn_axis wins. */
  b_track_key (track, 1)->value.q = b_quat (1e-13, 0, 0, 1);
  g_assert_true (b_track_segment_arc (track, 0, &axis, &angle));
  g_assert_cmpfloat (axis.y, ==, 1);
  g_assert_cmpfloat_with_epsilon (angle, 4 * G_PI, 1e-12);
}

static BTrack *
valid_rotation_track (void)
{
  BTrack *track = b_track_new (B_TRACK_ROTATION);
  for (guint i = 0; i < 4; i++)
    {
      BKey k = b_key_rotation (qz (10.0 * i));
      b_track_set_key (track, 0.25 * i, &k);
    }
  return track;
}

static void
assert_invalid (const BTrack *track, const char *expected)
{
  g_autofree char *message = NULL;
  g_assert_false (b_track_validate (track, &message));
  g_assert_cmpstr (message, ==, expected);
  g_assert_false (b_track_validate (track, NULL));
}

static void
test_validate (void)
{
  g_autofree char *message = NULL;
  g_autoptr (BTrack) good = valid_rotation_track ();
  g_assert_true (b_track_validate (good, &message));
  g_assert_null (message);

  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    g_array_index (t->times, double, 2) = 0.25;
    assert_invalid (t, "rotation key 2: time 0.25 is not after 0.25");
    g_array_index (t->times, double, 2) = 0.1;
    assert_invalid (t, "rotation key 2: time 0.1 is not after 0.25");
  }
  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    g_array_index (t->times, double, 0) = NAN;
    assert_invalid (t, "rotation key 0: time nan is not finite");
  }
  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    b_track_key (t, 3)->value.q.y = INFINITY;
    assert_invalid (t, "rotation key 3: value is not finite");
  }
  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    b_track_key (t, 1)->value.q = b_quat (0, 0, 0, 0);
    assert_invalid (t, "rotation key 1: quaternion has zero length");
  }
  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    b_track_key (t, 1)->interp = 7;
    assert_invalid (t, "rotation key 1: interpolation 7 does not exist");
  }
  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    b_track_key (t, 2)->has_tangents = TRUE;
    b_track_key (t, 2)->out_tangent.w = NAN;
    assert_invalid (t, "rotation key 2: tangent is not finite");
  }
  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    b_track_key (t, 2)->has_hint = TRUE;
    b_track_key (t, 2)->hint.v[2] = -INFINITY;
    assert_invalid (t, "rotation key 2: Euler hint is not finite");
  }
  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    b_track_key (t, 1)->turns = B_KEY_MAX_TURNS + 1;
    assert_invalid (t, "rotation key 1: 1001 turns is more than 1000");
  }
  {
    g_autoptr (BTrack) t = valid_rotation_track ();
    b_track_key (t, 2)->value.q = b_track_key (t, 1)->value.q;
    b_track_key (t, 1)->turns = 2;
    assert_invalid (t, "rotation key 1: turns between equal keys need a turn axis");
    b_track_key (t, 1)->turn_axis = b_vec3 (0, 1, 0);
    g_assert_true (b_track_validate (t, NULL));
  }
  {
    g_autoptr (BTrack) t = b_track_new (B_TRACK_TRANSLATION);
    BKey k = b_key_vector (b_vec3 (0, 0, 0));
    b_track_set_key (t, 0, &k);
    k.value.v.z = NAN;
    b_track_set_key (t, 1, &k);
    assert_invalid (t, "translation key 1: value is not finite");
  }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/core/track/names", test_names);
  g_test_add_func ("/core/track/key-defaults", test_key_defaults);
  g_test_add_func ("/core/track/set-key/order", test_set_key_order);
  g_test_add_func ("/core/track/set-key/replace", test_set_key_replace);
  g_test_add_func ("/core/track/set-key/normalize", test_set_key_normalize);
  g_test_add_func ("/core/track/set-key/hemisphere", test_set_key_hemisphere);
  g_test_add_func ("/core/track/set-key/turns-keep-sign", test_set_key_turns_keep_sign);
  g_test_add_func ("/core/track/make-continuous", test_make_continuous);
  g_test_add_func ("/core/track/find", test_find);
  g_test_add_func ("/core/track/copy-equal", test_copy_equal);
  g_test_add_func ("/core/track/hint-matches", test_hint_matches);
  g_test_add_func ("/core/track/segment-arc", test_segment_arc);
  g_test_add_func ("/core/track/validate", test_validate);

  return g_test_run ();
}
