/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The motion trail of the scene: a point per frame of the clip and a dot per key, and the
 * points and key times kept between builds while what they come from stays the same. */
#include <math.h>
#include <string.h>

#include "render-fixture.h"
#include "scene.h"

#define DEG (G_PI / 180.0)

static void
test_trail (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BPose) at = b_pose_new (FIX_N_BONES);
  g_autoptr (BScene) scene = b_scene_new ();
  BSceneSettings settings;

  b_scene_settings_init (&settings);
  settings.onion_scope = B_ONION_OFF;
  settings.frame_rate = 10;

  for (int variant = 0; variant < 2; variant++)
    {
      /* 2 s: 21 frames; 2.05 s: the end off the frame grid adds one point */
      double duration = variant == 0 ? 2.0 : 2.05;
      g_autoptr (BClip) clip = fixture_spine_clip (duration);
      guint n = variant == 0 ? 21 : 22;

      fixture_build (scene, s, clip, 0.8, FIX_SPINE, &settings, pose);
      g_assert_cmpuint (scene->trail->len, ==, n);
      for (guint i = 0; i < n; i++)
        {
          const BSceneTrailPoint *p = &g_array_index (scene->trail, BSceneTrailPoint, i);
          double t = i < 21 ? i / 10.0 : duration;

          /* the spine's tip is its first child's joint: the neck */
          g_assert_cmpfloat_with_epsilon (p->time, t, 1e-12);
          b_sample_clip (s, clip, t, -1, NULL, at);
          fixture_assert_vec (p->position, b_pose_world_position (at, FIX_NECK), 1e-12);
        }
      g_assert_cmpuint (scene->trail_keys->len, ==, 5);
      for (guint k = 0; k < 5; k++)
        {
          const BSceneTrailPoint *p = &g_array_index (scene->trail_keys, BSceneTrailPoint, k);

          g_assert_cmpfloat_with_epsilon (p->time, 0.5 * k, 1e-12);
          /* the neck at 0.4 from the spine's joint (0, 1.5, 0), turned 20k deg about Z */
          fixture_assert_vec (p->position,
                      b_vec3 (-0.4 * sin (20 * k * DEG), 1.5 + 0.4 * cos (20 * k * DEG), 0),
                      1e-12);
        }
      /* segments between frames, a dot per key and one at the current tip */
      g_assert_cmpuint (fixture_count_line_layer (scene, B_SCENE_LAYER_TRAIL), ==, n - 1);
      g_assert_cmpuint (fixture_count_line_layer (scene, B_SCENE_LAYER_TRAIL_KEY), ==, 5 + 1);
    }

  /* a bone without keys of its own shows the clip's keys */
  {
    g_autoptr (BClip) clip = fixture_spine_clip (2.0);

    fixture_build (scene, s, clip, 0.8, FIX_HAND, &settings, pose);
    g_assert_cmpuint (scene->trail_keys->len, ==, 5);
    b_sample_clip (s, clip, 1.0, -1, NULL, at);
    fixture_assert_vec (g_array_index (scene->trail_keys, BSceneTrailPoint, 2).position,
                b_scene_bone_tip (s, at, FIX_HAND), 1e-12);

    settings.trail = FALSE;
    fixture_build (scene, s, clip, 0.8, FIX_SPINE, &settings, pose);
    g_assert_cmpuint (scene->trail->len, ==, 0);
    /* and nothing without a selection */
    settings.trail = TRUE;
    fixture_build (scene, s, clip, 0.8, -1, &settings, pose);
    g_assert_cmpuint (scene->trail->len, ==, 0);
  }
}

/* The trail as a scene built from nothing draws it. */
static void
assert_trail_fresh (const BScene *scene, const BSkeleton *s, const BClip *clip, double t,
                    int selected, const BSceneSettings *settings)
{
  g_autoptr (BScene) fresh = b_scene_new ();
  g_autoptr (BPose) pose = b_pose_new (b_skeleton_n_bones (s));

  fixture_build (fresh, s, clip, t, selected, settings, pose);
  g_assert_cmpuint (scene->trail->len, ==, fresh->trail->len);
  g_assert_cmpmem (scene->trail->data, scene->trail->len * sizeof (BSceneTrailPoint),
                   fresh->trail->data, fresh->trail->len * sizeof (BSceneTrailPoint));
  g_assert_cmpmem (scene->trail_keys->data, scene->trail_keys->len * sizeof (BSceneTrailPoint),
                   fresh->trail_keys->data, fresh->trail_keys->len * sizeof (BSceneTrailPoint));
}

static BVec3
trail_point (const BScene *scene, guint i)
{
  return g_array_index (scene->trail, BSceneTrailPoint, i).position;
}

/* A scene rebuilt at another time keeps its trail's points; a change of anything they come
 * from (a key of the bone, of a child that ends it, an ancestor's rest offset, the clip's
 * length, the selection) samples them again. */
static void
test_trail_cache (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BScene) scene = b_scene_new ();
  g_autoptr (BClip) clip = fixture_spine_clip (2.0);
  BSceneSettings settings;
  BVec3 before;

  b_scene_settings_init (&settings);
  settings.onion_scope = B_ONION_OFF;
  settings.frame_rate = 10;

  fixture_build (scene, s, clip, 0.8, FIX_SPINE, &settings, pose);
  assert_trail_fresh (scene, s, clip, 0.8, FIX_SPINE, &settings);
  fixture_build (scene, s, clip, 1.3, FIX_SPINE, &settings, pose);
  assert_trail_fresh (scene, s, clip, 1.3, FIX_SPINE, &settings);

  /* a key of the bone itself, changed in place */
  before = trail_point (scene, 5);
  {
    BKey key = b_key_rotation (b_quat_from_axis_angle (b_vec3 (1, 0, 0), 0.7));

    b_track_set_key (b_clip_track (clip, FIX_SPINE, B_TRACK_ROTATION), 0.5, &key);
  }
  fixture_build (scene, s, clip, 1.3, FIX_SPINE, &settings, pose);
  assert_trail_fresh (scene, s, clip, 1.3, FIX_SPINE, &settings);
  g_assert_cmpfloat (b_vec3_length (b_vec3_sub (trail_point (scene, 5), before)), >, 1e-3);

  /* the child whose joint ends the bone moves */
  before = trail_point (scene, 5);
  {
    BKey key = b_key_vector (b_vec3 (0.2, 0.6, 0));

    b_track_set_key (b_clip_track (clip, FIX_NECK, B_TRACK_TRANSLATION), 0.0, &key);
  }
  fixture_build (scene, s, clip, 1.3, FIX_SPINE, &settings, pose);
  assert_trail_fresh (scene, s, clip, 1.3, FIX_SPINE, &settings);
  g_assert_cmpfloat (b_vec3_length (b_vec3_sub (trail_point (scene, 5), before)), >, 1e-3);

  /* an ancestor's rest offset */
  before = trail_point (scene, 5);
  b_skeleton_bone (s, FIX_HIPS)->rest_translation.x += 0.25;
  fixture_build (scene, s, clip, 1.3, FIX_SPINE, &settings, pose);
  assert_trail_fresh (scene, s, clip, 1.3, FIX_SPINE, &settings);
  g_assert_cmpfloat_with_epsilon (trail_point (scene, 5).x - before.x, 0.25, 1e-9);

  /* the clip's length, then another bone */
  clip->duration = 1.5;
  fixture_build (scene, s, clip, 1.3, FIX_SPINE, &settings, pose);
  assert_trail_fresh (scene, s, clip, 1.3, FIX_SPINE, &settings);
  g_assert_cmpuint (scene->trail->len, ==, 16);
  fixture_build (scene, s, clip, 1.3, FIX_HAND, &settings, pose);
  assert_trail_fresh (scene, s, clip, 1.3, FIX_HAND, &settings);
}

/* The key times (the trail's dots, the ghosts' keys) are kept between builds too: a key added
 * to a track they come from shows at the next build, as in a fresh scene. */
static void
test_key_times_cache (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BScene) scene = b_scene_new ();
  g_autoptr (BClip) clip = fixture_spine_clip (2.0);
  BSceneSettings settings;
  BKey key = b_key_rotation (b_quat_from_axis_angle (b_vec3 (0, 1, 0), 0.3));
  guint n;

  b_scene_settings_init (&settings);
  settings.onion_scope = B_ONION_OFF;
  settings.frame_rate = 10;

  /* the hand has no keys: it goes by every track's */
  fixture_build (scene, s, clip, 0.8, FIX_HAND, &settings, pose);
  n = scene->trail_keys->len;
  b_track_set_key (b_clip_track (clip, FIX_CTRL, B_TRACK_ROTATION), 1.75, &key);
  fixture_build (scene, s, clip, 0.9, FIX_HAND, &settings, pose);
  g_assert_cmpuint (scene->trail_keys->len, ==, n + 1);
  assert_trail_fresh (scene, s, clip, 0.9, FIX_HAND, &settings);

  /* the spine goes by its own, and sees a key added to them */
  fixture_build (scene, s, clip, 0.9, FIX_SPINE, &settings, pose);
  n = scene->trail_keys->len;
  b_track_set_key (b_clip_track (clip, FIX_CTRL, B_TRACK_ROTATION), 0.25, &key);
  fixture_build (scene, s, clip, 1.0, FIX_SPINE, &settings, pose);
  g_assert_cmpuint (scene->trail_keys->len, ==, n);
  b_track_set_key (b_clip_track (clip, FIX_SPINE, B_TRACK_ROTATION), 1.25, &key);
  fixture_build (scene, s, clip, 1.0, FIX_SPINE, &settings, pose);
  g_assert_cmpuint (scene->trail_keys->len, ==, n + 1);
  assert_trail_fresh (scene, s, clip, 1.0, FIX_SPINE, &settings);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/render/scene/trail", test_trail);
  g_test_add_func ("/render/scene/trail-cache", test_trail_cache);
  g_test_add_func ("/render/scene/key-times-cache", test_key_times_cache);
  return g_test_run ();
}
