/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Building a frame: bone shapes and leaf lengths, the selection, onion-skin ghosts of a known
 * clip, the interpolation comparison on Lander's gimbal case, gimbal rings, and the
 * Euler-matrix path against the quaternion path (the trail: test-trail.c). */
#include <math.h>
#include <string.h>

#include "render-fixture.h"
#include "scene.h"

#define DEG (G_PI / 180.0)

static void
test_bones (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  g_autoptr (BScene) scene = b_scene_new ();
  BSceneSettings settings;
  gboolean seen_neck = FALSE, seen_hand = FALSE, seen_ctrl = FALSE;
  guint spine_shapes = 0, hips_shapes = 0;

  b_scene_settings_init (&settings);
  fixture_build (scene, s, NULL, 0, -1, &settings, pose);

  /* one bone per child away from the joint, a leaf shape for each childless bone; the hips'
   * child ctrl sits on its joint and makes no shape */
  g_assert_cmpuint (scene->bones->len, ==, 7);
  g_assert_cmpuint (scene->joints->len, ==, FIX_N_BONES);
  g_assert_cmpuint (scene->lines->len, ==, 0);
  for (guint i = 0; i < scene->bones->len; i++)
    {
      const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);

      g_assert_cmpint (b->layer, ==, B_SCENE_LAYER_POSE);
      fixture_assert_vec (b->head, fixture_joints[b->bone], 1e-12);
      /* roll is a unit vector across the bone */
      g_assert_cmpfloat_with_epsilon (b_vec3_length (b->roll), 1, 1e-9);
      g_assert_cmpfloat (fabs (b_vec3_dot (b->roll, b_vec3_normalize (b_vec3_sub (b->tail, b->head)))),
                         <, 1e-9);
      switch (b->bone)
        {
        case FIX_HIPS:
          hips_shapes++;
          fixture_assert_vec (b->tail, fixture_joints[FIX_SPINE], 1e-12);
          break;
        case FIX_SPINE:
          spine_shapes++;
          g_assert_true (fixture_vec_near (b->tail, fixture_joints[FIX_NECK], 1e-12)
                         || fixture_vec_near (b->tail, fixture_joints[FIX_ARM], 1e-12));
          break;
        case FIX_NECK:
          /* leaf: half its 0.4 offset, along that offset (+Y, unturned by the hips' yaw) */
          fixture_assert_vec (b->tail, b_vec3 (0, 2.1, 0), 1e-12);
          seen_neck = TRUE;
          break;
        case FIX_ARM:
          fixture_assert_vec (b->tail, fixture_joints[FIX_HAND], 1e-12);
          break;
        case FIX_HAND:
          /* leaf along its offset +X, which the hips' 90 deg yaw turns to -Z */
          fixture_assert_vec (b->tail, b_vec3 (0, 1.8, -0.9), 1e-12);
          seen_hand = TRUE;
          break;
        case FIX_CTRL:
          /* no offset: 0.1 along its own +Y */
          fixture_assert_vec (b->tail, b_vec3 (0, 1.1, 0), 1e-12);
          seen_ctrl = TRUE;
          break;
        default:
          g_assert_not_reached ();
        }
    }
  g_assert_cmpuint (hips_shapes, ==, 1);
  g_assert_cmpuint (spine_shapes, ==, 2);
  g_assert_true (seen_neck && seen_hand && seen_ctrl);
  for (guint i = 0; i < scene->joints->len; i++)
    {
      const BSceneJoint *j = &g_array_index (scene->joints, BSceneJoint, i);

      fixture_assert_vec (j->center, fixture_joints[j->bone], 1e-12);
      g_assert_cmpfloat (j->radius, >, 0);
      g_assert_cmpfloat (j->radius, <, 0.1);
    }

  /* bounds: joints and tails, neck leaf on top, hand leaf furthest back */
  g_assert_true (scene->bounds_valid);
  fixture_assert_vec (scene->bounds_min, b_vec3 (0, 1, -0.9), 1e-12);
  fixture_assert_vec (scene->bounds_max, b_vec3 (0, 2.1, 0), 1e-12);
  fixture_assert_vec (b_scene_bone_tip (s, pose, FIX_ARM), fixture_joints[FIX_HAND], 1e-12);
  {
    BVec3 min, max;

    g_assert_true (b_scene_pose_bounds (s, pose, FIX_HAND, &min, &max));
    fixture_assert_vec (min, b_vec3 (0, 1.8, -0.9), 1e-12);
    fixture_assert_vec (max, b_vec3 (0, 1.8, -0.7), 1e-12);
    g_assert_false (b_scene_pose_bounds (s, pose, FIX_N_BONES, &min, &max));
  }
}

static void
test_selection (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  g_autoptr (BScene) scene = b_scene_new ();
  BSceneSettings settings;
  BColor orange = b_scene_layer_color (B_SCENE_LAYER_SELECTED);
  guint n_axes = 0;

  b_scene_settings_init (&settings);
  fixture_build (scene, s, NULL, 0, FIX_ARM, &settings, pose);
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_SELECTED), ==, 1);
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_POSE), ==, 6);
  for (guint i = 0; i < scene->bones->len; i++)
    {
      const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);

      g_assert_true ((b->layer == B_SCENE_LAYER_SELECTED) == (b->bone == FIX_ARM));
      if (b->bone == FIX_ARM)
        g_assert_cmpmem (&b->color, sizeof b->color, &orange, sizeof orange);
    }
  /* the local axes: from the arm's joint along its world X (turned to -Z), Y, Z (turned to X) */
  for (guint i = 0; i < scene->lines->len; i++)
    {
      const BSceneLine *l = &g_array_index (scene->lines, BSceneLine, i);
      BVec3 d;

      if (l->layer != B_SCENE_LAYER_AXES)
        continue;
      fixture_assert_vec (l->a, fixture_joints[FIX_ARM], 1e-12);
      d = b_vec3_normalize (b_vec3_sub (l->b, l->a));
      g_assert_true (fixture_vec_near (d, b_vec3 (0, 0, -1), 1e-9) || fixture_vec_near (d, b_vec3 (0, 1, 0), 1e-9)
                     || fixture_vec_near (d, b_vec3 (1, 0, 0), 1e-9));
      n_axes++;
    }
  g_assert_cmpuint (n_axes, ==, 3);

  settings.selected_axes = FALSE;
  settings.joints = FALSE;
  fixture_build (scene, s, NULL, 0, FIX_ARM, &settings, pose);
  g_assert_cmpuint (scene->lines->len, ==, 0);
  g_assert_cmpuint (scene->joints->len, ==, 0);
}

static void
assert_ghost_shapes (const BScene *scene, const BSkeleton *s, const BClip *clip, double t,
                     BSceneLayer layer)
{
  g_autoptr (BPose) at = b_pose_new (FIX_N_BONES);
  gboolean found = FALSE;

  /* the ghost's neck joint sits where the pose at t puts it (the spine turns, so it moves) */
  b_sample_clip (s, clip, t, -1, NULL, at);
  for (guint i = 0; i < scene->bones->len; i++)
    {
      const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);

      if (b->layer == layer && b->bone == FIX_NECK
          && fixture_vec_near (b->head, b_pose_world_position (at, FIX_NECK), 1e-12))
        found = TRUE;
    }
  if (!found)
    g_error ("no ghost of the pose at %g in layer %d", t, layer);
}

/* A clip's bounds are the union of its poses' over the clip: they hold the pose at each of the
 * 61 times they are taken at, reach where the bend takes the skeleton (not only where it
 * starts), and are no bigger than that union. */
static void
test_clip_bounds (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BClip) clip = fixture_spine_clip (2.0);
  BVec3 min, max, lo, hi, u_min = { INFINITY, INFINITY, INFINITY };
  BVec3 u_max = { -INFINITY, -INFINITY, -INFINITY }, start_min, start_max;

  g_assert_true (b_scene_clip_bounds (s, clip, -1, &min, &max));
  for (guint i = 0; i <= 60; i++)
    {
      b_sample_clip (s, clip, 2.0 * i / 60, -1, NULL, pose);
      g_assert_true (b_scene_pose_bounds (s, pose, -1, &lo, &hi));
      if (i == 0)
        start_min = lo, start_max = hi;
      u_min = b_vec3 (MIN (u_min.x, lo.x), MIN (u_min.y, lo.y), MIN (u_min.z, lo.z));
      u_max = b_vec3 (MAX (u_max.x, hi.x), MAX (u_max.y, hi.y), MAX (u_max.z, hi.z));
    }
  fixture_assert_vec (min, u_min, 1e-12);
  fixture_assert_vec (max, u_max, 1e-12);
  /* the spine bends 80 deg towards -X: the neck's tip goes far left of where it starts */
  g_assert_cmpfloat (min.x, <, start_min.x - 0.3);
  g_assert_cmpfloat (max.y, >=, start_max.y - 1e-12);

  /* one bone: its head and tip over the clip */
  g_assert_true (b_scene_clip_bounds (s, clip, FIX_NECK, &lo, &hi));
  g_assert_cmpfloat (lo.x, >=, min.x - 1e-12);
  g_assert_cmpfloat (hi.y, <=, max.y + 1e-12);
  g_assert_false (b_scene_clip_bounds (s, clip, FIX_N_BONES, &lo, &hi));
}

static void
test_onion (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BClip) clip = fixture_spine_clip (2.0);
  g_autoptr (BScene) scene = b_scene_new ();
  BSceneSettings settings;
  static const double expect_times[] = { 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7,
                                         0.8, 0.9, 1.1, 1.2, 1.3, 1.4, 1.5 };
  guint n_before = 0, n_after = 0;

  b_scene_settings_init (&settings);
  settings.onion_keys_before = 2;
  settings.onion_keys_after = 1;
  settings.frame_rate = 10;
  settings.trail = FALSE;
  /* On the key at 1 s: keys 0 and 0.5 before, 1.5 after, and every 0.1 s frame between 0 and
   * 1.5 that is neither a key nor now. */
  fixture_build (scene, s, clip, 1.0, FIX_SPINE, &settings, pose);
  g_assert_cmpuint (scene->ghosts->len, ==, G_N_ELEMENTS (expect_times));
  for (guint i = 0; i < scene->ghosts->len; i++)
    {
      const BSceneGhost *g = &g_array_index (scene->ghosts, BSceneGhost, i);
      double t = expect_times[i];
      BGhostKind kind = t == 0.0 || t == 0.5 ? B_GHOST_KEY_BEFORE
                        : t == 1.5           ? B_GHOST_KEY_AFTER
                        : t < 1.0            ? B_GHOST_INBETWEEN_BEFORE
                                             : B_GHOST_INBETWEEN_AFTER;

      g_assert_cmpfloat_with_epsilon (g->time, t, 1e-12);
      g_assert_cmpint (g->kind, ==, kind);
      n_before += kind == B_GHOST_INBETWEEN_BEFORE;
      n_after += kind == B_GHOST_INBETWEEN_AFTER;
    }
  g_assert_cmpuint (n_before, ==, 8);
  g_assert_cmpuint (n_after, ==, 4);
  /* chain of the spine: spine (2 shapes), neck, arm, hand; not the ctrl branch, and not the
   * hips, which do not move (their ghost would only tint the pose) */
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_GHOST_KEY_BEFORE), ==, 2 * 5);
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_GHOST_KEY_AFTER), ==, 1 * 5);
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE), ==, 8 * 5);
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_GHOST_INBETWEEN_AFTER), ==, 4 * 5);
  assert_ghost_shapes (scene, s, clip, 0.0, B_SCENE_LAYER_GHOST_KEY_BEFORE);
  assert_ghost_shapes (scene, s, clip, 0.5, B_SCENE_LAYER_GHOST_KEY_BEFORE);
  assert_ghost_shapes (scene, s, clip, 1.5, B_SCENE_LAYER_GHOST_KEY_AFTER);
  assert_ghost_shapes (scene, s, clip, 0.3, B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE);
  assert_ghost_shapes (scene, s, clip, 1.2, B_SCENE_LAYER_GHOST_INBETWEEN_AFTER);
  for (guint i = 0; i < scene->bones->len; i++)
    {
      const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);

      if (b->layer >= B_SCENE_LAYER_GHOST_KEY_BEFORE
          && b->layer <= B_SCENE_LAYER_GHOST_INBETWEEN_AFTER)
        {
          g_assert_cmpuint (b->bone, !=, FIX_CTRL);
          g_assert_cmpuint (b->bone, !=, FIX_HIPS);
          g_assert_cmpfloat (b->color.a, <, 1);
        }
    }

  /* whole skeleton: the moving ctrl leaf too */
  settings.onion_scope = B_ONION_SKELETON;
  fixture_build (scene, s, clip, 1.0, FIX_SPINE, &settings, pose);
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_GHOST_KEY_BEFORE), ==, 2 * 6);
  /* no selection: the whole skeleton, at the clip's keys (the union of both tracks) */
  fixture_build (scene, s, clip, 1.0, -1, &settings, pose);
  g_assert_cmpuint (scene->ghosts->len, ==, 15);
  /* but no chain to show ghosts of */
  settings.onion_scope = B_ONION_CHAIN;
  fixture_build (scene, s, clip, 1.0, -1, &settings, pose);
  g_assert_cmpuint (scene->ghosts->len, ==, 0);

  /* Between keys (0.75 s): 0.5 and 0 before, 1.0 after, frames 0.1 .. 0.9 but 0.5. */
  settings.onion_scope = B_ONION_CHAIN;
  fixture_build (scene, s, clip, 0.75, FIX_SPINE, &settings, pose);
  g_assert_cmpuint (scene->ghosts->len, ==, 3 + 8);
  g_assert_cmpfloat_with_epsilon (g_array_index (scene->ghosts, BSceneGhost, 10).time, 1.0, 1e-12);
  g_assert_cmpint (g_array_index (scene->ghosts, BSceneGhost, 10).kind, ==, B_GHOST_KEY_AFTER);
  g_assert_cmpint (g_array_index (scene->ghosts, BSceneGhost, 7).kind, ==,
                   B_GHOST_INBETWEEN_BEFORE); /* 0.7 */
  g_assert_cmpint (g_array_index (scene->ghosts, BSceneGhost, 8).kind, ==,
                   B_GHOST_INBETWEEN_AFTER); /* 0.8 */

  /* in-betweens thinned evenly to at most 5: 12 candidates, every third */
  settings.onion_max_inbetweens = 5;
  fixture_build (scene, s, clip, 1.0, FIX_SPINE, &settings, pose);
  g_assert_cmpuint (scene->ghosts->len, ==, 3 + 4);

  /* no in-betweens, no keys after the last key */
  settings.onion_inbetweens = FALSE;
  fixture_build (scene, s, clip, 2.0, FIX_SPINE, &settings, pose);
  g_assert_cmpuint (scene->ghosts->len, ==, 2);
  g_assert_cmpfloat_with_epsilon (g_array_index (scene->ghosts, BSceneGhost, 0).time, 1.0, 1e-12);

  settings.onion_scope = B_ONION_OFF;
  fixture_build (scene, s, clip, 1.0, FIX_SPINE, &settings, pose);
  g_assert_cmpuint (scene->ghosts->len, ==, 0);
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_POSE) + fixture_count_layer (scene, B_SCENE_LAYER_SELECTED),
                    ==, scene->bones->len);
}

/* R of a static XYZ triple, written out: Rz (c) Ry (b) Rx (a). */
static void
xyz_matrix (double a, double b, double c, double m[3][3])
{
  double rx[3][3] = { { 1, 0, 0 }, { 0, cos (a), -sin (a) }, { 0, sin (a), cos (a) } };
  double ry[3][3] = { { cos (b), 0, sin (b) }, { 0, 1, 0 }, { -sin (b), 0, cos (b) } };
  double rz[3][3] = { { cos (c), -sin (c), 0 }, { sin (c), cos (c), 0 }, { 0, 0, 1 } };
  double t[3][3] = { { 0 } };

  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++)
        t[i][j] += ry[i][k] * rx[k][j];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      {
        m[i][j] = 0;
        for (int k = 0; k < 3; k++)
          m[i][j] += rz[i][k] * t[k][j];
      }
}

static void
test_compare_lander (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BClip) clip = b_clip_new ("lander", 1.0, 30, FIX_N_BONES);
  g_autoptr (BScene) scene = b_scene_new ();
  BTrack *track = b_clip_track (clip, FIX_HIPS, B_TRACK_ROTATION);
  BSceneSettings settings;
  BKey k0 = b_key_rotation (b_quat_identity ());
  BKey k1 = b_key_rotation (b_euler_to_quat (b_euler (G_PI, 0, G_PI), B_EULER_XYZ));
  double me[3][3], m0[3][3], m1[3][3], ms[3][3], trace = 0, expect;
  double half_angle_deg;
  guint per_interp[B_INTERP_N_MODES] = { 0 };

  /* Lander's case: (0, 0, 0) to (180, 0, 180), the same orientation as (0, 180, 0). */
  k0.hint = b_euler (0, 0, 0);
  k0.has_hint = TRUE;
  k1.hint = b_euler (G_PI, 0, G_PI);
  k1.has_hint = TRUE;
  b_track_set_key (track, 0, &k0);
  b_track_set_key (track, 1, &k1);

  /* Expected, from matrices written out: Euler lerp halfway is (90, 0, 90); slerp halfway
   * is half the key's rotation, and the key's matrix is Rz (180) Rx (180) = Ry (180), so
   * slerp gives Ry (90). The angle between them follows from the trace. */
  xyz_matrix (G_PI / 2, 0, G_PI / 2, me);
  xyz_matrix (0, 0, 0, m0);
  xyz_matrix (G_PI, 0, G_PI, m1);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      g_assert_cmpfloat_with_epsilon (m1[i][j], (i == j) ? (i == 1 ? 1 : -1) : 0, 1e-12);
  xyz_matrix (0, G_PI / 2, 0, ms);
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      trace += me[k][i] * ms[k][i]; /* trace (me^T ms) */
  expect = acos (CLAMP ((trace - 1) / 2, -1, 1)) * 180 / G_PI;
  (void) m0;

  b_scene_settings_init (&settings);
  settings.compare = TRUE;
  settings.onion_scope = B_ONION_OFF;
  settings.trail = FALSE;
  fixture_build (scene, s, clip, 0.5, FIX_HIPS, &settings, pose);
  half_angle_deg = scene->compare_angle_deg;
  g_test_message ("Euler lerp vs slerp halfway: %.12f deg (expected %.12f)", half_angle_deg,
                  expect);
  g_assert_cmpfloat_with_epsilon (half_angle_deg, expect, 1e-6);
  g_assert_cmpfloat_with_epsilon (expect, 90, 1e-9);

  /* each interpolation's pose, in its colour; the spine's joint shows where the hips point:
   * (0, 0.5, 0) from the hips under Ry (90) stays up, under Rz (90) Rx (90) turns to +Z */
  for (guint i = 0; i < scene->bones->len; i++)
    {
      const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);

      if (b->layer != B_SCENE_LAYER_COMPARE)
        continue;
      for (int m = 0; m < B_INTERP_N_MODES; m++)
        {
          BColor c = b_scene_interp_color (m);

          if (memcmp (&c, &b->color, sizeof c) != 0)
            continue;
          per_interp[m]++;
          if (b->bone == FIX_HIPS && m == B_INTERP_EULER)
            fixture_assert_vec (b->tail, b_vec3 (0, 1, 0.5), 1e-9);
          if (b->bone == FIX_HIPS && (m == B_INTERP_SLERP || m == B_INTERP_HOLD))
            fixture_assert_vec (b->tail, b_vec3 (0, 1.5, 0), 1e-9);
        }
    }
  for (int m = 0; m < B_INTERP_N_MODES; m++)
    {
      g_assert_cmpuint (per_interp[m], ==, 7);
      g_assert_nonnull (b_scene_interp_label (m));
      for (int n = 0; n < m; n++)
        {
          BColor a = b_scene_interp_color (m), c = b_scene_interp_color (n);

          g_assert_true (fabsf (a.r - c.r) + fabsf (a.g - c.g) + fabsf (a.b - c.b) > 0.2f);
        }
    }

  /* at a key both methods agree */
  fixture_build (scene, s, clip, 1.0, FIX_HIPS, &settings, pose);
  g_assert_cmpfloat_with_epsilon (scene->compare_angle_deg, 0, 1e-6);
  /* without a rotation track there is nothing to compare */
  fixture_build (scene, s, clip, 0.5, FIX_ARM, &settings, pose);
  g_assert_true (isnan (scene->compare_angle_deg));
  settings.compare = FALSE;
  fixture_build (scene, s, clip, 0.5, FIX_HIPS, &settings, pose);
  g_assert_cmpuint (fixture_count_layer (scene, B_SCENE_LAYER_COMPARE), ==, 0);
}

static BVec3
ry90 (BVec3 v)
{
  return b_vec3 (v.z, v.y, -v.x);
}

static void
gimbal_case (BEulerOrder order, double a, double b, double c, BScene *scene)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  BSceneSettings settings;
  BSceneInput in = { s, pose, NULL, 0, FIX_SPINE, &settings };

  b_skeleton_bone (s, FIX_SPINE)->order = order;
  pose->local[FIX_SPINE].rotation = b_euler_to_quat (b_euler (a * DEG, b * DEG, c * DEG), order);
  b_pose_compute_world (pose, s);
  b_scene_settings_init (&settings);
  settings.gimbal = TRUE;
  b_scene_build (scene, &in);
  g_assert_true (scene->gimbal_valid);
  g_assert_cmpuint (fixture_count_line_layer (scene, B_SCENE_LAYER_GIMBAL), ==, 3 * 64);
}

static void
test_gimbal (void)
{
  g_autoptr (BScene) scene = b_scene_new ();
  double c20 = cos (20 * DEG), s20 = sin (20 * DEG), c40 = cos (40 * DEG), s40 = sin (40 * DEG);
  BColor warn = b_scene_layer_color (B_SCENE_LAYER_GIMBAL);
  guint n_warn = 0;

  /* XYZ (30, 40, 20): R = Rz (20) Ry (40) Rx (30). In the parent's frame the Z ring's axis is
   * Z, the Y ring's is Rz (20) Y, the X ring's Rz (20) Ry (40) X; the parent (hips) is turned
   * 90 deg about Y. */
  gimbal_case (B_EULER_XYZ, 30, 40, 20, scene);
  fixture_assert_vec (scene->gimbal_axes[2], ry90 (b_vec3 (0, 0, 1)), 1e-9);
  fixture_assert_vec (scene->gimbal_axes[1], ry90 (b_vec3 (-s20, c20, 0)), 1e-9);
  fixture_assert_vec (scene->gimbal_axes[0], ry90 (b_vec3 (c20 * c40, s20 * c40, -s40)), 1e-9);
  g_assert_cmpfloat_with_epsilon (scene->gimbal_lock_distance, 50 * DEG, 1e-9);
  g_assert_cmpint (scene->gimbal_locked, ==, -1);
  for (guint i = 0; i < scene->lines->len; i++)
    {
      const BSceneLine *l = &g_array_index (scene->lines, BSceneLine, i);

      /* every ring point is the same distance from the spine's joint */
      if (l->layer == B_SCENE_LAYER_GIMBAL)
        g_assert_cmpfloat (b_vec3_length (b_vec3_sub (l->a, fixture_joints[FIX_SPINE])), >, 0.05);
      n_warn += l->layer == B_SCENE_LAYER_GIMBAL && !memcmp (&l->color, &warn, sizeof warn);
    }
  g_assert_cmpuint (n_warn, ==, 0);

  /* At 90 deg the X ring's axis has turned onto Z's: locked, and that ring highlighted. */
  gimbal_case (B_EULER_XYZ, 30, 90, 0, scene);
  g_assert_cmpfloat (scene->gimbal_lock_distance, <, 1e-6);
  g_assert_cmpint (scene->gimbal_locked, ==, 0);
  g_assert_cmpint (scene->gimbal_locked_onto, ==, 2);
  g_assert_cmpfloat_with_epsilon (fabs (b_vec3_dot (scene->gimbal_axes[0], scene->gimbal_axes[2])),
                                  1, 1e-9);
  n_warn = 0;
  for (guint i = 0; i < scene->lines->len; i++)
    {
      const BSceneLine *l = &g_array_index (scene->lines, BSceneLine, i);

      n_warn += l->layer == B_SCENE_LAYER_GIMBAL && !memcmp (&l->color, &warn, sizeof warn);
    }
  g_assert_cmpuint (n_warn, ==, 64);

  /* within 10 deg warns, 11 deg does not */
  gimbal_case (B_EULER_XYZ, 30, 85, 0, scene);
  g_assert_cmpint (scene->gimbal_locked, ==, 0);
  gimbal_case (B_EULER_XYZ, 30, -79, 0, scene);
  g_assert_cmpint (scene->gimbal_locked, ==, -1);

  /* rotating rXYZ: R = Rx (10) Ry (85) Rz (0); the Z ring (applied innermost) turns onto X */
  gimbal_case (B_EULER_rXYZ, 10, 85, 0, scene);
  g_assert_cmpint (scene->gimbal_locked, ==, 2);
  g_assert_cmpint (scene->gimbal_locked_onto, ==, 0);
  fixture_assert_vec (scene->gimbal_axes[0], ry90 (b_vec3 (1, 0, 0)), 1e-9);
  fixture_assert_vec (scene->gimbal_axes[1], ry90 (b_vec3 (0, cos (10 * DEG), sin (10 * DEG))), 1e-9);

  /* proper XYX near 0: locks too */
  gimbal_case (B_EULER_XYX, 20, 5, 30, scene);
  g_assert_cmpint (scene->gimbal_locked, ==, 0);
  g_assert_cmpint (scene->gimbal_locked_onto, ==, 2);
}

static void
test_euler_path (void)
{
  const guint32 seed = 20261213;
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);
  g_autoptr (BSkeleton) s = b_skeleton_new ();
  g_autoptr (BPose) pose = NULL;
  g_autoptr (BScene) scene = b_scene_new ();
  g_autoptr (BScene) quat_scene = b_scene_new ();
  BSceneSettings settings;
  const guint n = 48;
  double diff;

  g_test_message ("seed %u", seed);
  for (guint i = 0; i < n; i++)
    {
      char name[16];
      int parent = i == 0 ? -1 : g_rand_int_range (rand, 0, i);
      BQuat rest = b_quat_normalize (b_quat (g_rand_double_range (rand, -1, 1),
                                             g_rand_double_range (rand, -1, 1),
                                             g_rand_double_range (rand, -1, 1),
                                             g_rand_double_range (rand, -1, 1)));

      g_snprintf (name, sizeof name, "b%u", i);
      b_skeleton_add_bone (s, name, parent,
                           b_vec3 (g_rand_double_range (rand, -1, 1),
                                   g_rand_double_range (rand, 0.1, 1),
                                   g_rand_double_range (rand, -1, 1)),
                           rest, (BEulerOrder) (i % B_EULER_N_ORDERS));
    }
  b_skeleton_update_order (s);
  pose = b_pose_new (n);
  b_pose_set_rest (pose, s);
  for (guint i = 0; i < n; i++)
    {
      BEulerOrder order = b_skeleton_bone (s, i)->order;
      BEuler e = b_euler (g_rand_double_range (rand, -G_PI, G_PI),
                          g_rand_double_range (rand, -G_PI, G_PI),
                          g_rand_double_range (rand, -G_PI, G_PI));

      /* every third bone exactly at gimbal lock, where the decomposition is degenerate */
      if (i % 3 == 0)
        e.v[1] = b_euler_order_is_proper (order) ? (i % 2 ? 0 : G_PI) : (i % 2 ? G_PI / 2 : -G_PI / 2);
      pose->local[i].rotation = b_euler_to_quat (e, order);
      pose->local[i].scale = b_vec3 (g_rand_double_range (rand, 0.5, 2),
                                     g_rand_double_range (rand, 0.5, 2),
                                     g_rand_double_range (rand, 0.5, 2));
    }
  b_pose_compute_world (pose, s);

  diff = b_scene_euler_difference (s, pose);
  g_test_message ("max |Euler path - quaternion path| = %g", diff);
  g_assert_cmpfloat (diff, <, 1e-9);

  /* drawn through Euler matrices: the same shapes, and the difference reported */
  b_scene_settings_init (&settings);
  settings.euler_display = TRUE;
  {
    BSceneInput in = { s, pose, NULL, 0, 5, &settings };

    b_scene_build (scene, &in);
    settings.euler_display = FALSE;
    b_scene_build (quat_scene, &in);
  }
  g_assert_cmpfloat_with_epsilon (scene->euler_difference, diff, 1e-15);
  g_assert_cmpfloat (quat_scene->euler_difference, ==, 0);
  g_assert_cmpuint (scene->bones->len, ==, quat_scene->bones->len);
  for (guint i = 0; i < scene->bones->len; i++)
    {
      const BSceneBone *a = &g_array_index (scene->bones, BSceneBone, i);
      const BSceneBone *b = &g_array_index (quat_scene->bones, BSceneBone, i);

      fixture_assert_vec (a->head, b->head, 1e-9);
      fixture_assert_vec (a->tail, b->tail, 1e-9);
    }

  /* and the check notices a pose whose world matrices do not follow its local rotations */
  pose->local[n - 1].rotation = b_quat_mul (pose->local[n - 1].rotation,
                                            b_quat_from_axis_angle (b_vec3 (0, 1, 0), 0.1));
  g_assert_cmpfloat (b_scene_euler_difference (s, pose), >, 0.01);
}

/* The onion-opacity setting is the key ghosts' alpha; the in-betweens keep the theme's ratio
 * to it (and fade with distance below that); every build gets a new serial. */
static void
test_onion_opacity (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BClip) clip = fixture_spine_clip (2.0);
  g_autoptr (BScene) scene = b_scene_new ();
  const double opacities[] = { 0.35, 0.8, 0.0, 1.0 };
  double ratio = b_scene_layer_color (B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE).a
                 / b_scene_layer_color (B_SCENE_LAYER_GHOST_KEY_BEFORE).a;
  BSceneSettings settings;
  gsize serial = scene->serial;

  b_scene_settings_init (&settings);
  g_assert_cmpfloat (settings.onion_opacity, ==, 0.35);
  settings.frame_rate = 10;
  for (guint k = 0; k < G_N_ELEMENTS (opacities); k++)
    {
      guint n_key = 0, n_between = 0;

      settings.onion_opacity = opacities[k];
      fixture_build (scene, s, clip, 1.0, FIX_SPINE, &settings, pose);
      g_assert_cmpuint (scene->serial, !=, serial);
      serial = scene->serial;
      for (guint i = 0; i < scene->bones->len; i++)
        {
          const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);

          if (b->layer == B_SCENE_LAYER_GHOST_KEY_BEFORE || b->layer == B_SCENE_LAYER_GHOST_KEY_AFTER)
            {
              g_assert_cmpfloat_with_epsilon (b->color.a, opacities[k], 1e-6);
              n_key++;
            }
          else if (b->layer == B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE
                   || b->layer == B_SCENE_LAYER_GHOST_INBETWEEN_AFTER)
            {
              g_assert_cmpfloat (b->color.a, <=, opacities[k] * ratio + 1e-6);
              g_assert_cmpfloat (b->color.a, >=, 0.4 * opacities[k] * ratio - 1e-6);
              n_between++;
            }
        }
      g_assert_cmpuint (n_key, >, 0);
      g_assert_cmpuint (n_between, >, 0);
    }
  b_scene_changed (scene);
  g_assert_cmpuint (scene->serial, !=, serial);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/render/scene/bones", test_bones);
  g_test_add_func ("/render/scene/selection", test_selection);
  g_test_add_func ("/render/scene/clip-bounds", test_clip_bounds);
  g_test_add_func ("/render/scene/onion", test_onion);
  g_test_add_func ("/render/scene/onion/opacity", test_onion_opacity);
  g_test_add_func ("/render/scene/compare/lander", test_compare_lander);
  g_test_add_func ("/render/scene/gimbal", test_gimbal);
  g_test_add_func ("/render/scene/euler-path", test_euler_path);
  return g_test_run ();
}
