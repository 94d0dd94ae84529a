/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the Euler filter (src/core/euler-filter.h): wrapped and branch-flipped hints come
 * out continuous, nearest to the previous key against brute force in all 24 orders, quaternion
 * signs follow their neighbours except after a segment with turns, no rotation changes, a
 * second pass changes nothing, and the command is one undoable step. */
#include <math.h>
#include <stdlib.h>

#include "euler-filter.h"
#include "undo.h"

/* Random tests: fixed seed (BROOME_TEST_SEED overrides it), printed with every failure. */
static guint32 seed = 20260613;

#define FAIL_IF(cond, ...)                                                                         \
  G_STMT_START                                                                                     \
  {                                                                                                \
    if (cond)                                                                                      \
      {                                                                                            \
        g_autofree char *msg_ = g_strdup_printf (__VA_ARGS__);                                     \
        g_test_fail_printf ("seed %u: %s", seed, msg_);                                            \
        return;                                                                                    \
      }                                                                                            \
  }                                                                                                \
  G_STMT_END

#define DEG (G_PI / 180.0)

static double
wrap (double a)
{
  a = fmod (a, 2 * G_PI);
  if (a <= -G_PI)
    a += 2 * G_PI;
  else if (a > G_PI)
    a -= 2 * G_PI;
  return a;
}

static double
distance (BEuler a, BEuler b)
{
  double d0 = a.v[0] - b.v[0], d1 = a.v[1] - b.v[1], d2 = a.v[2] - b.v[2];
  return sqrt (d0 * d0 + d1 * d1 + d2 * d2);
}

/* q and r the same rotation, sign aside, to rounding. */
static gboolean
same_rotation (BQuat q, BQuat r, double tol)
{
  return b_quat_angle_between (q, r) <= tol;
}

/* A key as an importer might leave it: the rotation stored with the sign given, the hint as
 * given (not necessarily the one the filter wants). */
static void
put_key (BTrack *track, double time, BQuat q, BEuler hint, gboolean has_hint)
{
  BKey k = b_key_rotation (q);
  guint i = b_track_set_key (track, time, &k);
  /* set_key aligns signs; undo that so the filter has something to do. */
  b_track_key (track, i)->value.q = q;
  b_track_key (track, i)->hint = hint;
  b_track_key (track, i)->has_hint = has_hint;
}

/* Turning about X through two full turns in 30 deg steps, stored as wrapped decompositions with
 * every other quaternion negated: the filter unrolls the angle and fixes the signs. */
static void
test_unwraps_full_turns (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);

  for (int i = 0; i <= 24; i++)
    {
      BEuler e = b_euler (wrap (30 * i * DEG), 0, 0);
      BQuat q = b_euler_to_quat (e, B_EULER_XYZ);
      put_key (track, 0.1 * i, i % 2 ? b_quat_negate (q) : q, e, TRUE);
    }
  g_assert_true (b_euler_filter_track (track, B_EULER_XYZ));
  for (guint i = 0; i < b_track_n_keys (track); i++)
    {
      const BKey *k = b_track_key (track, i);
      g_assert_true (k->has_hint);
      g_assert_true (b_key_hint_matches (k, B_EULER_XYZ));
      g_assert_cmpfloat_with_epsilon (k->hint.v[0], 30 * i * DEG, 1e-9);
      g_assert_cmpfloat_with_epsilon (k->hint.v[1], 0, 1e-9);
      g_assert_cmpfloat_with_epsilon (k->hint.v[2], 0, 1e-9);
      if (i > 0)
        g_assert_cmpfloat (b_quat_dot (b_track_key (track, i - 1)->value.q, k->value.q), >=, 0);
    }
}

/* The same rotation stored on the other branch (XYZ: x+180, 180-y, z+180) at every third key:
 * the filter goes back to the branch of the neighbours. */
static void
test_branch_flips (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  BEuler want[12];

  for (int i = 0; i < 12; i++)
    {
      want[i] = b_euler (10 * i * DEG, (20 + 3 * i) * DEG, -5 * i * DEG);
      BQuat q = b_euler_to_quat (want[i], B_EULER_XYZ);
      BEuler stored = i % 3 == 2 ? b_euler_alternate (want[i], B_EULER_XYZ) : want[i];
      put_key (track, 0.5 * i, q, stored, TRUE);
    }
  g_assert_true (b_euler_filter_track (track, B_EULER_XYZ));
  for (int i = 0; i < 12; i++)
    for (int k = 0; k < 3; k++)
      g_assert_cmpfloat_with_epsilon (b_track_key (track, i)->hint.v[k], want[i].v[k], 1e-9);
}

/* Every equivalent triple within three turns on each angle, on both branches: the filtered
 * hint must be at least as near to the previous one as each of them. Away from lock, these
 * are all the triples of the rotation. */
static double
brute_force_nearest (BQuat q, BEulerOrder order, BEuler prev)
{
  BEuler base[2];
  double best = INFINITY;

  base[0] = b_euler_from_quat (q, order);
  base[1] = b_euler_alternate (base[0], order);
  for (int b = 0; b < 2; b++)
    for (int i = -3; i <= 3; i++)
      for (int j = -3; j <= 3; j++)
        for (int k = -3; k <= 3; k++)
          {
            BEuler e = b_euler (base[b].v[0] + 2 * G_PI * i, base[b].v[1] + 2 * G_PI * j,
                                base[b].v[2] + 2 * G_PI * k);
            best = MIN (best, distance (e, prev));
          }
  return best;
}

static void
test_random_brute_force (void)
{
  GRand *rand = g_rand_new_with_seed (seed);

  for (int order = 0; order < B_EULER_N_ORDERS; order++)
    for (int trial = 0; trial < 6; trial++)
      {
        g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
        g_autoptr (BTrack) original = NULL;
        gboolean proper = b_euler_order_is_proper (order);
        BEuler e = b_euler (0, proper ? G_PI / 2 : 0, 0);
        guint n = 20;

        for (guint i = 0; i < n; i++)
          {
            /* A wandering pose that stays at least 0.6 deg from lock on the middle angle. */
            for (int k = 0; k < 3; k++)
              e.v[k] += g_rand_double_range (rand, -0.9, 0.9);
            double lo = proper ? 0.01 : -G_PI / 2 + 0.01,
                   hi = proper ? G_PI - 0.01 : G_PI / 2 - 0.01;
            e.v[1] = CLAMP (e.v[1], lo, hi);
            BQuat q = b_euler_to_quat (e, order);
            /* Stored: a random equivalent, a random sign, and sometimes no hint at all. */
            BEuler stored = g_rand_boolean (rand) ? b_euler_alternate (e, order) : e;
            for (int k = 0; k < 3; k++)
              stored.v[k] += 2 * G_PI * g_rand_int_range (rand, -2, 3);
            put_key (track, 0.25 * i, g_rand_boolean (rand) ? b_quat_negate (q) : q, stored,
                     g_rand_int_range (rand, 0, 5) != 0);
          }
        original = b_track_copy (track);
        b_euler_filter_track (track, order);

        for (guint i = 0; i < n; i++)
          {
            const BKey *k = b_track_key (track, i);
            const BKey *o = b_track_key (original, i);
            FAIL_IF (!same_rotation (k->value.q, o->value.q, 1e-15),
                     "%s key %u: the rotation changed", b_euler_order_name (order), i);
            FAIL_IF (!b_key_hint_matches (k, order), "%s key %u: the hint does not recompose",
                     b_euler_order_name (order), i);
            if (i == 0)
              continue;
            const BKey *p = b_track_key (track, i - 1);
            FAIL_IF (b_quat_dot (p->value.q, k->value.q) < 0, "%s key %u: sign not continuous",
                     b_euler_order_name (order), i);
            double got = distance (k->hint, p->hint);
            double best = brute_force_nearest (k->value.q, order, p->hint);
            FAIL_IF (got > best + 1e-9,
                     "%s key %u: %.17g from the previous hint, brute force %.17g",
                     b_euler_order_name (order), i, got, best);
          }
      }
  g_rand_free (rand);
}

/* A second pass finds nothing to do, and changes no bit. */
static void
test_idempotent (void)
{
  GRand *rand = g_rand_new_with_seed (seed);
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);

  for (guint i = 0; i < 30; i++)
    {
      BEuler e = b_euler (g_rand_double_range (rand, -4, 4), g_rand_double_range (rand, -1.5, 1.5),
                          g_rand_double_range (rand, -4, 4));
      put_key (track, 0.1 * i, b_euler_to_quat (e, B_EULER_ZXY), e, g_rand_boolean (rand));
    }
  b_euler_filter_track (track, B_EULER_ZXY);
  g_autoptr (BTrack) once = b_track_copy (track);
  g_assert_false (b_euler_filter_track (track, B_EULER_ZXY));
  g_assert_true (b_track_equal (once, track));
  g_rand_free (rand);
}

/* Angles an artist typed that are already continuous, beyond 180 deg included, stay exactly as
 * typed. */
static void
test_keeps_typed_continuous_hints (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  const double x[] = { 0, 100, 200, 300, 420, 350 };

  for (guint i = 0; i < G_N_ELEMENTS (x); i++)
    {
      BEuler e = b_euler (x[i] * DEG, 15 * DEG, -200 * DEG);
      BKey k = b_key_rotation (b_euler_to_quat (e, B_EULER_YZX));
      k.hint = e;
      k.has_hint = TRUE;
      b_track_set_key (track, 0.2 * i, &k);
    }
  g_autoptr (BTrack) before = b_track_copy (track);
  g_assert_false (b_euler_filter_track (track, B_EULER_YZX));
  g_assert_true (b_track_equal (before, track));
}

/* The sign after a segment with turns belongs to the path: it is not flipped. */
static void
test_turns_keep_sign (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_ROTATION);
  BQuat a = b_euler_to_quat (b_euler (0, 0, 0), B_EULER_XYZ);
  BQuat b = b_quat_negate (b_euler_to_quat (b_euler (0.5, 0, 0), B_EULER_XYZ));

  put_key (track, 0, a, b_euler (0, 0, 0), TRUE);
  put_key (track, 1, b, b_euler (0.5, 0, 0), TRUE);
  b_track_key (track, 0)->turns = 1;
  b_euler_filter_track (track, B_EULER_XYZ);
  g_assert_cmpfloat (b_track_key (track, 1)->value.q.w, ==, b.w);
  g_assert_cmpfloat (b_track_key (track, 1)->value.q.x, ==, b.x);
}

static void
test_other_tracks_untouched (void)
{
  g_autoptr (BTrack) track = b_track_new (B_TRACK_TRANSLATION);
  BKey k = b_key_vector (b_vec3 (1, 2, 3));

  b_track_set_key (track, 0, &k);
  g_assert_false (b_euler_filter_track (track, B_EULER_XYZ));
  g_autoptr (BTrack) empty = b_track_new (B_TRACK_ROTATION);
  g_assert_false (b_euler_filter_track (empty, B_EULER_XYZ));
}

/* The command: apply filters, revert gives back the document bit for bit, one undo step, and
 * nothing to push for a filtered track or a bone that does not exist. */
static void
test_command (void)
{
  g_autoptr (BDocument) doc = b_document_new ();
  b_document_add_bone (doc, "root", -1, b_vec3 (0, 0, 0), b_quat_identity (), B_EULER_ZYX);
  b_document_add_bone (doc, "arm", 0, b_vec3 (1, 0, 0), b_quat_identity (), B_EULER_XYZ);
  BClip *clip = b_clip_new ("turn", 3, 10, 2);
  for (int i = 0; i <= 12; i++)
    {
      BEuler e = b_euler (wrap (40 * i * DEG), 0.2, 0);
      BQuat q = b_euler_to_quat (e, B_EULER_XYZ);
      put_key (b_clip_track (clip, 1, B_TRACK_ROTATION), 0.25 * i, i % 2 ? b_quat_negate (q) : q, e,
               TRUE);
    }
  b_document_add_clip (doc, clip);
  g_autoptr (BDocument) original = b_document_copy (doc);

  g_assert_null (b_command_euler_filter (doc, 0, 0)); /* no keys */
  g_assert_null (b_command_euler_filter (doc, 1, 1)); /* no such clip */
  g_assert_null (b_command_euler_filter (doc, 0, 2)); /* no such bone */

  BUndoStack *stack = b_undo_stack_new (doc, NULL, NULL);
  BCommand *cmd = b_command_euler_filter (doc, 0, 1);
  g_assert_nonnull (cmd);
  g_assert_cmpstr (cmd->label, ==, "Filter Euler Angles");
  b_undo_stack_push (stack, cmd);
  const BTrack *filtered = b_clip_track (b_document_clip (doc, 0), 1, B_TRACK_ROTATION);
  g_assert_cmpfloat_with_epsilon (b_track_key (filtered, 12)->hint.v[0], 480 * DEG, 1e-9);
  g_assert_null (b_command_euler_filter (doc, 0, 1));
  g_assert_true (b_undo_stack_undo (stack));
  g_assert_true (b_document_equal (doc, original));
  g_assert_false (b_undo_stack_can_undo (stack));
  g_assert_true (b_undo_stack_redo (stack));
  g_assert_false (b_document_equal (doc, original));
  b_undo_stack_free (stack);
}

int
main (int argc, char **argv)
{
  const char *s = g_getenv ("BROOME_TEST_SEED");

  if (s)
    seed = (guint32)strtoul (s, NULL, 10);
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/core/euler-filter/unwraps-full-turns", test_unwraps_full_turns);
  g_test_add_func ("/core/euler-filter/branch-flips", test_branch_flips);
  g_test_add_func ("/core/euler-filter/brute-force", test_random_brute_force);
  g_test_add_func ("/core/euler-filter/idempotent", test_idempotent);
  g_test_add_func ("/core/euler-filter/keeps-typed", test_keeps_typed_continuous_hints);
  g_test_add_func ("/core/euler-filter/turns-keep-sign", test_turns_keep_sign);
  g_test_add_func ("/core/euler-filter/other-tracks", test_other_tracks_untouched);
  g_test_add_func ("/core/euler-filter/command", test_command);
  return g_test_run ();
}
