/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the fast sampling paths against the exact ones: the inline atan and sincos
 * kernels against libm, slerp through the arc form against a long-double slerp over every
 * angle, and the cursor's cached segments against sampling without a cursor (the same bits),
 * through edits, swaps, resets, interpolation overrides and the table's own forward step. */
#include <math.h>
#include <string.h>

#include "sample-private.h"

#include "../common/exact-slerp.h"

#define SEED 20261213

static BQuat
random_unit (GRand *rand)
{
  for (;;)
    {
      BQuat q = b_quat (g_rand_double_range (rand, -1, 1), g_rand_double_range (rand, -1, 1),
                        g_rand_double_range (rand, -1, 1), g_rand_double_range (rand, -1, 1));
      double n = sqrt (b_quat_dot (q, q));
      if (n > 0.1 && n < 1)
        return b_quat (q.x / n, q.y / n, q.z / n, q.w / n);
    }
}

static void
test_atan (void)
{
  /* Against libm over the whole first quadrant, densely near the reduction boundaries. */
  double worst = 0;
  for (guint i = 0; i <= 200000; i++)
    {
      double a = i * (G_PI / 2) / 200000;
      double y = sin (a), x = cos (a);
      double want = atan2 (y, x), got = b_atan2_positive (y, x);
      worst = MAX (worst, fabs (got - want) / MAX (want, 1e-300) / DBL_EPSILON);
    }
  static const double ratios[] = { 0.4375, 0.6875, 1.0, 1e-300, 1e-17, 3.0, 1e300 };
  for (guint i = 0; i < G_N_ELEMENTS (ratios); i++)
    for (int d = -2; d <= 2; d++)
      {
        double r = ratios[i] * (1 + d * DBL_EPSILON);
        double want = atan2 (r, 1), got = b_atan2_positive (r, 1);
        worst = MAX (worst, fabs (got - want) / want / DBL_EPSILON);
      }
  g_assert_cmpfloat (b_atan2_positive (1, 0), ==, G_PI / 2);
  g_assert_cmpfloat (b_atan2_positive (0, 1), ==, 0);
  /* Relative, in units of DBL_EPSILON: within an ulp of libm's (itself within one). */
  if (worst > 2)
    g_error ("atan off by %g epsilon", worst);
}

static void
test_sincos (void)
{
  double worst = 0;
  for (guint i = 0; i <= 400000; i++)
    {
      double x = -0.8 + 1.6 * i / 400000, s, c;
      b_sincos_kernel (x, &s, &c);
      worst = MAX (worst, MAX (fabs (s - sin (x)), fabs (c - cos (x))));
    }
  if (worst > 3 * DBL_EPSILON / 2)
    g_error ("sincos kernel off by %g", worst);
}

/* The kernel's short series (|x| <= 1/8, the arcs of sampled motion), relative to sin x, which
 * the absolute bound above cannot see for small x: fine steps up to and just past the switch
 * to the full series, and tiny angles down to the subnormals, against long double. Leaving
 * out one more term would be hundreds of epsilon off at 1/8. */
static void
test_sincos_small (void)
{
  double worst_s = 0, worst_c = 0, worst_x = 0;
  for (guint i = 0; i <= 200000 + 1000; i++)
    {
      double x = i <= 200000 ? 0.13 * i / 200000 : ldexp (1.0, -(int) (i - 200000));
      if (i > 200000 + 1070)
        break;
      for (int sign = -1; sign <= 1; sign += 2)
        {
          double xs = sign * x, s, c;
          b_sincos_kernel (xs, &s, &c);
          long double ws = sinl (xs), wc = cosl (xs);
          double es = ws == 0 ? fabs (s) : (double) (fabsl (s - ws) / fabsl (ws));
          double ec = (double) (fabsl (c - wc) / wc);
          if (es > worst_s)
            worst_s = es, worst_x = xs;
          worst_c = MAX (worst_c, ec);
        }
    }
  g_test_message ("short series: sin off by %.3g eps (x %.17g), cos by %.3g eps",
                  worst_s / DBL_EPSILON, worst_x, worst_c / DBL_EPSILON);
  if (worst_s > 1.5 * DBL_EPSILON || worst_c > DBL_EPSILON)
    g_error ("sincos kernel off by %g eps (sin, at %.17g) and %g eps (cos)",
             worst_s / DBL_EPSILON, worst_x, worst_c / DBL_EPSILON);
}

/* Two arcs at once (the cursor pairs the bones it evaluates) give the bits of one at a time:
 * random arcs from small to a quarter turn, at times where both, one or neither uses the
 * short series. */
static void
test_arc_pairs (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED + 6);

  for (guint i = 0; i < 20000; i++)
    {
      Arc arcs[2];
      double dt[2];
      BQuat one[2], two[2];
      for (guint k = 0; k < 2; k++)
        {
          double phi = (i % 4 == 3 ? G_PI : 0.8) * g_rand_double (rand);
          BQuat a = random_unit (rand);
          BQuat b = b_quat_mul (b_quat_from_axis_angle (b_vec3_normalize (b_vec3 (
                                    g_rand_double_range (rand, -1, 1),
                                    g_rand_double_range (rand, -1, 1), 1)), phi), a);
          b_arc_make (&arcs[k], 0, 1 / 30.0, a, b);
          dt[k] = g_rand_double_range (rand, 0, 1 / 30.0);
          one[k] = b_arc_eval (&arcs[k], dt[k]);
        }
      b_arc_eval2 (&arcs[0], dt[0], &arcs[1], dt[1], &two[0], &two[1]);
      if (memcmp (one, two, sizeof one) != 0)
        g_error ("pair %u: two arcs at once differ from one at a time (seed %u)", i, SEED);
    }
}

/* Slerp as the arc form computes it (b_sample_rotation on a two-key track, which goes through
 * the same segment record as the cursor), against the long-double slerp: every angle between
 * the keys from 0 to pi in fine steps (and the ends of the range), each at u in steps of 1/256
 * and just inside the ends, about random axes. The issue asks for 2e-5 rad; the bound
 * checked is far below it, so a kernel that degraded to an approximation would fail. */
#define SLERP_BOUND 1e-14

static void
test_slerp_bound (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED);
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  double worst = 0, worst_norm = 0, worst_angle = 0, worst_u = 0;
  const guint n_angles = 3000;

  for (guint i = 0; i <= n_angles + 4; i++)
    {
      /* Rotation angle between the keys: 0 .. pi, then tiny ones and pi less a hair. */
      static const double extra[] = { 1e-12, 1e-7, G_PI - 1e-9, G_PI - 1e-4 };
      double phi = i <= n_angles ? G_PI * i / n_angles : extra[i - n_angles - 1];
      BQuat a = random_unit (rand);
      BVec3 axis = b_vec3_normalize (b_vec3 (g_rand_double_range (rand, -1, 1),
                                             g_rand_double_range (rand, -1, 1),
                                             g_rand_double_range (rand, -1, 1)));
      BQuat b = b_quat_mul (b_quat_from_axis_angle (axis, phi), a);
      BKey ka = b_key_rotation (a), kb = b_key_rotation (b);

      /* Either sign of the second key: the arc flips to the short way. */
      if (g_rand_boolean (rand))
        kb.value.q = b_quat_negate (kb.value.q);
      g_array_set_size (track->times, 0);
      g_array_set_size (track->keys, 0);
      g_array_append_val (track->times, (double){ 0.0 });
      g_array_append_val (track->keys, ka);
      g_array_append_val (track->times, (double){ 1.0 });
      g_array_append_val (track->keys, kb);
      b_track_touch (track);
      for (guint k = 0; k <= 258; k++)
        {
          double u = k <= 256 ? k / 256.0 : k == 257 ? 1e-9 : 1 - 1e-9;
          long double want[4];
          double norm_error;
          exact_slerp (ka.value.q, kb.value.q, u, want);
          double e = angle_to (b_sample_rotation (track, u, B_EULER_XYZ, -1, NULL), want,
                               &norm_error);
          if (e > worst)
            worst = e, worst_angle = phi, worst_u = u;
          worst_norm = MAX (worst_norm, norm_error);
        }
    }
  g_test_message ("slerp error at most %.3g rad (angle %.17g, u %.17g), |q| - 1 at most %.3g",
                  worst, worst_angle, worst_u, worst_norm);
  if (worst > SLERP_BOUND || worst_norm > 1e-15)
    g_error ("slerp error %.3g rad at angle %.17g, u %.17g (|q| off by %.3g; seed %u)", worst,
             worst_angle, worst_u, worst_norm, SEED);
}

static BKey
random_key (GRand *rand, BTrackKind kind)
{
  BKey k;
  if (kind == B_TRACK_ROTATION)
    k = b_key_rotation (random_unit (rand));
  else
    k = b_key_vector (b_vec3 (g_rand_double_range (rand, -2, 2), g_rand_double_range (rand, -2, 2),
                              g_rand_double_range (rand, -2, 2)));
  k.interp = (guint8) g_rand_int_range (rand, 0, B_INTERP_N_MODES);
  /* Mostly slerp and cubic, the cached kinds; now and then tangents, hints and turns. */
  if (g_rand_int_range (rand, 0, 3) > 0)
    k.interp = g_rand_boolean (rand) ? B_INTERP_SLERP : B_INTERP_CUBIC;
  if (g_rand_int_range (rand, 0, 8) == 0)
    {
      k.has_tangents = TRUE;
      k.in_tangent = b_quat (g_rand_double (rand), 0.1, -0.2, 0.3);
      k.out_tangent = b_quat (-0.3, g_rand_double (rand), 0.2, 0.1);
    }
  if (kind == B_TRACK_ROTATION && g_rand_int_range (rand, 0, 10) == 0)
    {
      k.turns = g_rand_int_range (rand, -2, 3);
      k.turn_axis = b_vec3 (0, 1, 0);
    }
  return k;
}

/* A chain of n bones (b0 the root) and one clip of their own, its tracks empty. */
static BDocument *
chain_document (guint n_bones, BEulerOrder order, const char *name, double duration,
                BClip **clip)
{
  BDocument *doc = b_document_new ();
  for (guint b = 0; b < n_bones; b++)
    {
      char bone[16];
      g_snprintf (bone, sizeof bone, "b%u", b);
      b_document_add_bone (doc, bone, (int) b - 1, b_vec3 (0, 1, 0), b_quat (0, 0, 0, 1), order);
    }
  *clip = b_clip_new (name, duration, 30, n_bones);
  b_document_add_clip (doc, *clip);
  return doc;
}

/* A skeleton of n bones (chain) and a clip whose tracks have random keys (some empty). */
static BDocument *
random_document (GRand *rand, guint n_bones, double duration)
{
  BClip *clip;
  BDocument *doc = chain_document (n_bones, B_EULER_ZXY, "random", duration, &clip);
  for (guint b = 0; b < n_bones; b++)
    for (guint kind = 0; kind < B_TRACK_N_KINDS; kind++)
      {
        BTrack *track = b_clip_track (clip, b, kind);
        guint n = g_rand_int_range (rand, 0, 4) == 0 ? 0 : g_rand_int_range (rand, 1, 40);
        for (guint i = 0; i < n; i++)
          {
            BKey k = random_key (rand, kind);
            b_track_set_key (track, g_rand_double_range (rand, 0, duration), &k);
          }
      }
  return doc;
}

static void
assert_same_pose (const BPose *a, const BPose *b, guint n, double t, const char *what)
{
  for (guint i = 0; i < n; i++)
    if (memcmp (&a->local[i], &b->local[i], sizeof (BTransform)) != 0)
      g_error ("%s: bone %u at t = %.17g differs from sampling without a cursor (seed %u)", what,
               i, t, SEED);
}

/* Cursor and no cursor, forward in small steps, at key times, in seeks and backwards, then
 * forward again (the cursor's tables made by the seeks), each interpolation override: the
 * same bits. */
static void
test_cursor_same_bits (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED + 1);
  const guint n = 12;
  g_autoptr (BDocument) doc = random_document (rand, n, 4);
  BClip *clip = b_document_clip (doc, 0);
  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n);
  g_autoptr (BPose) a = b_pose_new (n);
  g_autoptr (BPose) b = b_pose_new (n);

  for (int override = -1; override < B_INTERP_N_MODES; override++)
    for (guint i = 0; i < 2600; i++)
      {
        const BTrack *keyed = b_clip_track (clip, i % n, B_TRACK_ROTATION);
        double t;
        if (i < 600)
          t = -0.1 + i / 120.0; /* forward, past both ends */
        else if (i < 700 && b_track_n_keys (keyed) > 0)
          {
            /* At a key time, and an ulp or so either side. */
            guint key = g_rand_int_range (rand, 0, b_track_n_keys (keyed));
            t = b_track_time (keyed, key) + (i % 3 - 1) * 1e-15;
          }
        else if (i < 900)
          t = 4.2 - (i - 700) / 50.0; /* backwards */
        else if (i < 2000)
          t = g_rand_double_range (rand, -1, 5);
        else
          t = -0.1 + (i - 2000) / 120.0; /* forward again, through the tables made by now */
        b_sample_clip (doc->skeleton, clip, t, override, cursor, a);
        b_sample_clip (doc->skeleton, clip, t, override, NULL, b);
        assert_same_pose (a, b, n, t, "cursor");
        /* And per track, as the public single-track functions give it. */
        for (guint k = 0; k < n; k++)
          {
            const BTrack *r = b_clip_track (clip, k, B_TRACK_ROTATION);
            if (b_track_n_keys (r) == 0)
              continue;
            BQuat q = b_sample_rotation (r, t, B_EULER_ZXY, override, NULL);
            g_assert_true (memcmp (&q, &b->local[k].rotation, sizeof q) == 0);
          }
      }
  /* NaN plays the first key, with a cursor too. */
  b_sample_clip (doc->skeleton, clip, NAN, -1, cursor, a);
  b_sample_clip (doc->skeleton, clip, NAN, -1, NULL, b);
  assert_same_pose (a, b, n, NAN, "NaN");
}

/* Tables made ahead (b_sample_cursor_prepare) before any pose, between poses of forward play
 * (the cursor's records then in the keys, or in tables seeks made), again over made ones and
 * for bones the clip or cursor does not have: every pose the same bits as without a cursor. */
static void
test_cursor_prepare (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED + 7);
  const guint n = 12;
  g_autoptr (BDocument) doc = random_document (rand, n, 4);
  BClip *clip = b_document_clip (doc, 0);
  g_autoptr (BPose) a = b_pose_new (n);
  g_autoptr (BPose) b = b_pose_new (n);

  for (int when = 0; when < 3; when++)
    {
      g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n);

      for (guint i = 0; i < 1500; i++)
        {
          double t = i < 500 ? -0.1 + i / 120.0 : g_rand_double_range (rand, -1, 5);

          /* 0: all first; 1: one bone at a time while playing; 2: once seeks made some */
          if ((when == 0 && i == 0) || (when == 2 && i == 700))
            for (guint k = 0; k < n + 2; k++)
              b_sample_cursor_prepare (cursor, clip, k);
          else if (when == 1 && i % 40 == 0)
            b_sample_cursor_prepare (cursor, clip, (i / 40) % n);
          b_sample_clip (doc->skeleton, clip, t, -1, cursor, a);
          b_sample_clip (doc->skeleton, clip, t, -1, NULL, b);
          assert_same_pose (a, b, n, t, "prepared cursor");
        }
    }
}

/* Forward playback over tables already made, the loop's own step from entry to entry: bones
 * with only a rotation track (some with a constant translation, one with an animated one), keys
 * at 30 Hz of every interpolation, played at several rates and looped, with edits between
 * poses; every pose the same bits as without a cursor. */
static void
test_cursor_forward (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED + 3);
  const guint n = 16;
  BClip *clip;
  g_autoptr (BDocument) doc = chain_document (n, B_EULER_XYZ, "forward", 2, &clip);
  static const double rates[] = { 60, 24, 144, 59.94 };

  clip->loop = TRUE;
  for (guint b = 0; b < n; b++)
    {
      BTrack *r = b_clip_track (clip, b, B_TRACK_ROTATION);
      for (guint i = 0; i <= 60; i++)
        {
          BKey k = b_key_rotation (random_unit (rand));
          /* Mostly slerp, as mocap; now and then a held key or a squad segment. */
          guint pick = g_rand_int_range (rand, 0, 10);
          k.interp = pick == 0 ? B_INTERP_HOLD : pick == 1 ? B_INTERP_CUBIC : B_INTERP_SLERP;
          b_track_set_key (r, i / 30.0, &k);
        }
    }
  BKey fixed = b_key_vector (b_vec3 (1, 2, 3));
  b_track_set_key (b_clip_track (clip, 2, B_TRACK_TRANSLATION), 0.5, &fixed);
  for (guint i = 0; i <= 20; i++)
    {
      BKey v = b_key_vector (b_vec3 (i, 0.5 * i, -i));
      b_track_set_key (b_clip_track (clip, 0, B_TRACK_TRANSLATION), i / 10.0, &v);
    }

  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n);
  g_autoptr (BPose) a = b_pose_new (n);
  g_autoptr (BPose) b = b_pose_new (n);
  guint poses = 0;
  for (guint r = 0; r < G_N_ELEMENTS (rates); r++)
    for (guint i = 0; i < (guint) (3 * 2 * rates[r]); i++)
      {
        double t = i / rates[r];
        /* Edits between poses, in the second loop of the first rates. */
        if (r < 2 && i == (guint) (2.5 * rates[r]))
          {
            BKey k = b_key_rotation (random_unit (rand));
            b_track_set_key (b_clip_track (clip, 5, B_TRACK_ROTATION), 1.0, &k);
          }
        if (r < 2 && i == (guint) (2.75 * rates[r]))
          {
            BTrack *e = b_clip_track (clip, 7, B_TRACK_ROTATION);
            b_track_key (e, 40)->value.q = random_unit (rand);
            b_track_touch (e);
          }
        b_sample_clip_local (doc->skeleton, clip, t, -1, cursor, a);
        b_sample_clip_local (doc->skeleton, clip, t, -1, NULL, b);
        assert_same_pose (a, b, n, t, "forward");
        poses++;
      }
  g_assert_cmpuint (poses, >, 1000);
}

/* Table entries carry the cursor's epoch, which a reset advances and which wraps after
 * SEG_EPOCH_MASK + 1 resets: an entry of the first epoch must not come back to life then,
 * after a key was written in place without b_track_touch (which is what resets are for). */
/* Seeks once the tables are made, the cursor's shortcut for bones whose record is in the table
 * and whose translation and scale are the rest values (every bone here): the segment found
 * from the keys' times, evenly spaced (the proportional guess is right) or not (it is not),
 * exactly at keys and an ulp either side, at both clamped ends and past them, with held keys
 * and squad segments (which the shortcut leaves to the general path) among the arcs, and
 * after an edit. Bit for bit against sampling without a cursor. */
static void
test_cursor_seek (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED + 5);
  const guint n = 16;
  const double duration = 3;
  BClip *clip;
  g_autoptr (BDocument) doc = chain_document (n, B_EULER_XYZ, "seek", duration, &clip);

  for (guint b = 0; b < n; b++)
    {
      BTrack *r = b_clip_track (clip, b, B_TRACK_ROTATION);
      gboolean even = b % 2 == 0;
      guint keys = even ? 91 : (guint) g_rand_int_range (rand, 2, 60);
      for (guint i = 0; i < keys; i++)
        {
          BKey k = b_key_rotation (random_unit (rand));
          guint pick = g_rand_int_range (rand, 0, 10);
          k.interp = pick == 0 ? B_INTERP_HOLD : pick == 1 ? B_INTERP_CUBIC : B_INTERP_SLERP;
          /* Odd bones: random times, some clustered, over part of the clip. */
          double t = even ? i / 30.0 : g_rand_double_range (rand, 0.2, i % 3 ? 2.5 : 0.4);
          b_track_set_key (r, t, &k);
        }
    }

  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n);
  g_autoptr (BPose) a = b_pose_new (n);
  g_autoptr (BPose) b = b_pose_new (n);
  /* Two forward passes: the second plays every track again, which makes its table. */
  for (guint pass = 0; pass < 2; pass++)
    for (guint i = 0; i <= 180; i++)
      {
        b_sample_clip_local (doc->skeleton, clip, i / 60.0, -1, cursor, a);
        b_sample_clip_local (doc->skeleton, clip, i / 60.0, -1, NULL, b);
        assert_same_pose (a, b, n, i / 60.0, "forward");
      }
  for (guint i = 0; i < 4000; i++)
    {
      const BTrack *keyed = b_clip_track (clip, i % n, B_TRACK_ROTATION);
      double t;
      if (i % 4 == 0)
        {
          guint key = g_rand_int_range (rand, 0, b_track_n_keys (keyed));
          t = nextafter (b_track_time (keyed, key), (i / 4) % 3 == 0 ? -1 : 10);
          if ((i / 4) % 3 == 2)
            t = b_track_time (keyed, key);
        }
      else
        t = g_rand_double_range (rand, -0.2, duration + 0.2);
      if (i == 2500)
        {
          BTrack *e = b_clip_track (clip, 4, B_TRACK_ROTATION);
          b_track_key (e, 10)->value.q = random_unit (rand);
          b_track_touch (e);
        }
      b_sample_clip_local (doc->skeleton, clip, t, -1, cursor, a);
      b_sample_clip_local (doc->skeleton, clip, t, -1, NULL, b);
      assert_same_pose (a, b, n, t, "seek");
    }
}

static void
test_cursor_epoch_wrap (void)
{
  g_autoptr (BDocument) doc = b_document_new ();
  b_document_add_bone (doc, "b", -1, b_vec3 (0, 0, 0), b_quat (0, 0, 0, 1), B_EULER_XYZ);
  BClip *clip = b_clip_new ("wrap", 1, 30, 1);
  b_document_add_clip (doc, clip);
  BTrack *r = b_clip_track (clip, 0, B_TRACK_ROTATION);
  for (guint i = 0; i <= 30; i++)
    {
      BKey k = b_key_rotation (b_quat_from_axis_angle (b_vec3 (0, 1, 0), 0.05 * i));
      b_track_set_key (r, i / 30.0, &k);
    }
  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (1);
  g_autoptr (BPose) a = b_pose_new (1);
  g_autoptr (BPose) b = b_pose_new (1);
  const double t = 10.5 / 30;

  /* Twice through, so the table holds every segment, in the first epoch. */
  for (guint pass = 0; pass < 2; pass++)
    for (guint i = 0; i <= 60; i++)
      b_sample_clip_local (doc->skeleton, clip, i / 60.0, -1, cursor, a);
  b_track_key (r, 11)->value.q = b_quat_from_axis_angle (b_vec3 (1, 0, 0), 1.0);
  for (guint i = 0; i <= SEG_EPOCH_MASK; i++)
    b_sample_cursor_reset (cursor);
  b_sample_clip_local (doc->skeleton, clip, t, -1, cursor, a);
  b_sample_clip_local (doc->skeleton, clip, t, -1, NULL, b);
  assert_same_pose (a, b, 1, t, "epoch wrapped");
}

/* One cursor through a random mix of playback and changes: forward runs, seeks, tracks
 * swapped between two clips (no serial changes: only pointers do), keys set, touched tracks,
 * resets, interpolation overrides, and the cursor handed from one clip to the other; every
 * sample the same bits as without a cursor. */
static void
test_cursor_random_ops (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED + 4);
  const guint n = 8;
  g_autoptr (BDocument) doc = random_document (rand, n, 3);
  g_autoptr (BDocument) other = random_document (rand, n, 3);
  BClip *clips[2] = { b_document_clip (doc, 0), b_document_clip (other, 0) };
  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n);
  g_autoptr (BPose) a = b_pose_new (n);
  g_autoptr (BPose) b = b_pose_new (n);
  double t = 0;
  guint which = 0;
  int override = -1;

  for (guint i = 0; i < 6000; i++)
    {
      guint op = g_rand_int_range (rand, 0, 100);
      guint bone = g_rand_int_range (rand, 0, n);
      BTrackKind kind = g_rand_int_range (rand, 0, B_TRACK_N_KINDS);
      if (op < 2)
        {
          /* The same bone's tracks of the two clips change places. */
          BTrack *mine = b_clip_track (clips[0], bone, kind);
          BTrack *theirs = b_clip_swap_track (clips[1], bone, kind, mine);
          g_assert_true (b_clip_swap_track (clips[0], bone, kind, theirs) == mine);
        }
      else if (op < 4)
        {
          BKey k = random_key (rand, kind);
          b_track_set_key (b_clip_track (clips[which], bone, kind), g_rand_double_range (rand, 0, 3),
                           &k);
        }
      else if (op < 5)
        b_sample_cursor_reset (cursor);
      else if (op < 6)
        which = 1 - which;
      else if (op < 7)
        override = g_rand_int_range (rand, -1, B_INTERP_N_MODES);
      if (op >= 60 && op < 70)
        t = g_rand_double_range (rand, -0.5, 3.5);
      else
        t += 1 / 60.0;
      if (t > 3.5)
        t = -0.2;
      b_sample_clip_local (doc->skeleton, clips[which], t, override, cursor, a);
      b_sample_clip_local (doc->skeleton, clips[which], t, override, NULL, b);
      assert_same_pose (a, b, n, t, "random ops");
    }
}

/* Every way a track changes while a cursor holds its segment: the next sample sees it. */
static void
test_cursor_edits (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (SEED + 2);
  const guint n = 3;
  g_autoptr (BDocument) doc = random_document (rand, n, 2);
  BClip *clip = b_document_clip (doc, 0);
  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n);
  g_autoptr (BPose) a = b_pose_new (n);
  g_autoptr (BPose) b = b_pose_new (n);
  BTrack *r = b_clip_track (clip, 1, B_TRACK_ROTATION);
  BTrack *p = b_clip_track (clip, 1, B_TRACK_TRANSLATION);
  const double t = 0.77;

#define CHECK(what)                                                                            \
  do                                                                                           \
    {                                                                                          \
      b_sample_clip (doc->skeleton, clip, t, -1, cursor, a);                                   \
      b_sample_clip (doc->skeleton, clip, t, -1, NULL, b);                                     \
      assert_same_pose (a, b, n, t, what);                                                     \
    }                                                                                          \
  while (0)

  /* Start from two plain slerp keys around t on bone 1, and play through them twice so the
   * cursor's tables hold the segment. */
  g_array_set_size (r->times, 0);
  g_array_set_size (r->keys, 0);
  b_track_touch (r);
  BKey k0 = b_key_rotation (b_quat (0, 0, 0, 1)), k1 = b_key_rotation (b_quat (0, 0.6, 0, 0.8));
  b_track_set_key (r, 0.5, &k0);
  b_track_set_key (r, 1.0, &k1);
  /* Kept aside for the swap below: two keys that differ from r's by then. */
  BTrack *early = b_track_copy (r);
  BKey k3 = b_key_rotation (b_quat (0, 0, 0.8, 0.6));
  b_track_set_key (early, 0.5, &k3);
  for (guint pass = 0; pass < 2; pass++)
    for (double s = 0; s < 2; s += 1 / 60.0)
      b_sample_clip (doc->skeleton, clip, s, -1, cursor, a);
  CHECK ("start");
  BQuat before = a->local[1].rotation;

  BKey k2 = b_key_rotation (b_quat (0.6, 0, 0, 0.8));
  b_track_set_key (r, 1.0, &k2);
  CHECK ("set_key replacing the segment's end");
  g_assert_true (memcmp (&before, &a->local[1].rotation, sizeof before) != 0);

  b_track_set_key (r, 0.8, &k1);
  CHECK ("set_key inside the segment");
  b_track_remove_key (r, 1);
  CHECK ("remove_key");

  /* In place, then touched. */
  b_track_key (r, 0)->value.q = b_quat (0, 0, 0.6, 0.8);
  b_track_touch (r);
  CHECK ("in place + touch");

  /* In place without touch: a reset (what the editor does on every change) is enough. */
  b_sample_clip (doc->skeleton, clip, t, -1, cursor, a);
  b_track_key (r, 0)->interp = B_INTERP_HOLD;
  b_sample_cursor_reset (cursor);
  CHECK ("in place + reset");
  g_assert_true (memcmp (&a->local[1].rotation, &b_track_key (r, 0)->value.q, sizeof (BQuat))
                 == 0);

  /* Continuity fix, a vector track edited, a track swapped for another. */
  b_track_key (r, 0)->interp = B_INTERP_SLERP;
  b_track_key (r, 1)->value.q = b_quat_negate (b_track_key (r, 1)->value.q);
  b_track_make_continuous (r);
  CHECK ("make_continuous");
  BKey v = b_key_vector (b_vec3 (5, 6, 7));
  b_track_set_key (p, t + 0.01, &v);
  CHECK ("vector set_key");
  BTrack *copy = b_track_copy (r);
  b_track_key (copy, 0)->value.q = b_quat (0.8, 0, 0, 0.6);
  b_clip_set_track (clip, 1, B_TRACK_ROTATION, copy);
  CHECK ("track replaced by an edited copy");

  /* Swapped for a track made before the cursor last sampled (what undo does): no serial is
   * new, only the pointer in the clip. */
  BTrack *old = b_clip_swap_track (clip, 1, B_TRACK_ROTATION, early);
  CHECK ("swapped for an older track");
  BQuat from_early = a->local[1].rotation;
  early = b_clip_swap_track (clip, 1, B_TRACK_ROTATION, old);
  CHECK ("swapped back");
  /* The two tracks play differently at t, so a cursor that missed a swap would fail. */
  g_assert_true (memcmp (&from_early, &a->local[1].rotation, sizeof (BQuat)) != 0);
  b_track_free (early);

  /* The interpolation override changes what every cached segment means. */
  for (int override = B_INTERP_N_MODES - 1; override >= -1; override--)
    {
      b_sample_clip (doc->skeleton, clip, t, override, cursor, a);
      b_sample_clip (doc->skeleton, clip, t, override, NULL, b);
      assert_same_pose (a, b, n, t, "override");
    }
#undef CHECK
}

/* Serials: new on creation, copy and every change; never shared. */
static void
test_serial (void)
{
  g_autoptr (BTrack) a = b_track_new (B_TRACK_ROTATION);
  g_autoptr (BTrack) b = b_track_new (B_TRACK_ROTATION);
  guint64 s = a->serial;
  BKey k = b_key_rotation (b_quat (0, 0, 0, 1));

  g_assert_cmpuint (s, !=, 0);
  g_assert_cmpuint (b->serial, !=, s);
  b_track_set_key (a, 1, &k);
  g_assert_cmpuint (a->serial, !=, s);
  s = a->serial;
  g_autoptr (BTrack) c = b_track_copy (a);
  g_assert_cmpuint (c->serial, !=, s);
  g_assert_cmpuint (a->serial, ==, s);
  b_track_remove_key (a, 0);
  g_assert_cmpuint (a->serial, !=, s);
  s = a->serial;
  b_track_make_continuous (a);
  g_assert_cmpuint (a->serial, !=, s);
  s = a->serial;
  b_track_touch (a);
  g_assert_cmpuint (a->serial, !=, s);

  /* The latest serial is the last one handed out, and stays while nothing changes. */
  g_assert_cmpuint (b_track_serial_latest (), ==, a->serial);
  guint64 latest = b_track_serial_latest ();
  g_assert_cmpint (b_track_find_key (a, 1, 1e-9), ==, -1);
  g_assert_cmpuint (b_track_serial_latest (), ==, latest);
  b_track_set_key (b, 2, &k);
  g_assert_cmpuint (b_track_serial_latest (), ==, b->serial);
  g_assert_cmpuint (b->serial, >, latest);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/core/sample-cache/atan", test_atan);
  g_test_add_func ("/core/sample-cache/sincos", test_sincos);
  g_test_add_func ("/core/sample-cache/sincos-small", test_sincos_small);
  g_test_add_func ("/core/sample-cache/arc-pairs", test_arc_pairs);
  g_test_add_func ("/core/sample-cache/slerp-bound", test_slerp_bound);
  g_test_add_func ("/core/sample-cache/serial", test_serial);
  g_test_add_func ("/core/sample-cache/cursor-same-bits", test_cursor_same_bits);
  g_test_add_func ("/core/sample-cache/cursor-edits", test_cursor_edits);
  g_test_add_func ("/core/sample-cache/cursor-forward", test_cursor_forward);
  g_test_add_func ("/core/sample-cache/cursor-seek", test_cursor_seek);
  g_test_add_func ("/core/sample-cache/cursor-prepare", test_cursor_prepare);
  g_test_add_func ("/core/sample-cache/cursor-epoch-wrap", test_cursor_epoch_wrap);
  g_test_add_func ("/core/sample-cache/cursor-random-ops", test_cursor_random_ops);
  return g_test_run ();
}
