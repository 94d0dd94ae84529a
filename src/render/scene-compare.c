/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Lander's figures live: the pose under each interpolation, the Euler-lerp vs slerp angle,
 * gimbal rings in the bone's Euler order, and the pose built through Euler matrices. */
#include "config.h"

#include <math.h>

#include "scene-private.h"

#define RING_SEGMENTS 64
#define RING_FRACTION 0.75

void
b_scene_build_compare (BScene *scene, const BSceneInput *input, const BSceneTopo *topo)
{
  const BSceneSettings *settings = input->settings;
  int sel = input->selected;

  for (int interp = 0; interp < B_INTERP_N_MODES; interp++)
    {
      if (!(settings->compare_mask & (1u << interp)))
        continue;
      b_sample_clip (input->skeleton, input->clip, input->time, interp, NULL, scene->scratch);
      scene->next_variant = (guint8) interp;
      b_scene_add_bones (scene, input->skeleton, topo, scene->scratch->world, NULL,
                         B_SCENE_LAYER_COMPARE, b_scene_interp_color (interp));
      scene->next_variant = 0;
    }

  if (sel >= 0)
    {
      const BTrack *track = b_clip_track (input->clip, sel, B_TRACK_ROTATION);
      BEulerOrder order = b_skeleton_bone (input->skeleton, sel)->order;

      if (b_track_n_keys (track) > 0)
        {
          BQuat e = b_sample_rotation (track, input->time, order, B_INTERP_EULER, NULL);
          BQuat s = b_sample_rotation (track, input->time, order, B_INTERP_SLERP, NULL);

          scene->compare_angle_deg = b_quat_angle_between (e, s) * 180.0 / G_PI;
        }
    }
}

/* The Euler triple the artist sees for the bone now: closest to the hint of the key that
 * starts the current segment, so the rings match the dialog. */
static BEuler
current_euler (const BSceneInput *input, BQuat q, BEulerOrder order)
{
  if (input->clip != NULL)
    {
      const BTrack *track = b_clip_track (input->clip, input->selected, B_TRACK_ROTATION);

      if (b_track_n_keys (track) > 0)
        {
          int seg = MAX (b_track_find_segment (track, input->time), 0);
          const BKey *key = b_track_key (track, seg);

          if (key->has_hint)
            return b_euler_from_quat_hint (q, order, key->hint);
        }
    }
  return b_euler_from_quat (q, order);
}

static BMat3
unit_rotation (BMat4 m)
{
  BMat3 r = b_mat4_get_mat3 (m);

  /* Scale would squash the rings; only the parent's orientation matters. */
  for (int c = 0; c < 3; c++)
    {
      double len = sqrt (r.m[0][c] * r.m[0][c] + r.m[1][c] * r.m[1][c] + r.m[2][c] * r.m[2][c]);

      if (len > 0)
        for (int row = 0; row < 3; row++)
          r.m[row][c] /= len;
    }
  return r;
}

static void
add_ring (BScene *scene, BVec3 center, BVec3 axis, double radius, BColor color, float width)
{
  BVec3 u = fabs (axis.x) < 0.9 ? b_vec3 (1, 0, 0) : b_vec3 (0, 1, 0);
  BVec3 w, prev = b_vec3 (0, 0, 0);

  u = b_vec3_normalize (b_vec3_cross (axis, u));
  w = b_vec3_cross (axis, u);
  for (int i = 0; i <= RING_SEGMENTS; i++)
    {
      double a = 2 * G_PI * i / RING_SEGMENTS;
      BVec3 p = b_vec3_add (center, b_vec3_add (b_vec3_scale (u, radius * cos (a)),
                                                b_vec3_scale (w, radius * sin (a))));

      if (i > 0)
        b_scene_add_line (scene, prev, p, color, width, B_SCENE_LAYER_GIMBAL, TRUE);
      prev = p;
    }
}

void
b_scene_build_gimbal (BScene *scene, const BSceneInput *input, const BSceneTopo *topo)
{
  static const BColor axis_colors[3] = {
    { 0.96f, 0.30f, 0.34f, 1.0f },
    { 0.48f, 0.82f, 0.20f, 1.0f },
    { 0.25f, 0.56f, 1.00f, 1.0f },
  };
  guint sel = input->selected;
  const BBone *bone = b_skeleton_bone (input->skeleton, sel);
  BEulerOrder order = bone->order;
  gboolean rotating = b_euler_order_is_rotating (order);
  BEuler e = current_euler (input, input->pose->local[sel].rotation, order);
  BMat3 parent = bone->parent >= 0 ? unit_rotation (input->pose->world[bone->parent])
                                   : b_mat3_identity ();
  BVec3 center = b_scene_joint (input->pose->world, sel);
  double length = b_scene_bone_length (input->skeleton, topo, input->pose->world, sel);

  for (int k = 0; k < 3; k++)
    {
      BEuler outer = e;
      int axis = b_euler_order_axis (order, k);
      BVec3 unit = b_vec3 (axis == 0, axis == 1, axis == 2);

      /* An angle's axis is moved only by the rotations applied after it (static frame: the
       * later letters; rotating frame: the earlier ones); zeroing the others leaves exactly
       * that product. */
      for (int j = 0; j < 3; j++)
        if (rotating ? j >= k : j <= k)
          outer.v[j] = 0;
      scene->gimbal_axes[k] = b_vec3_normalize (
        b_mat3_mul_vec3 (parent, b_mat3_mul_vec3 (b_euler_to_mat3 (outer, order), unit)));
    }
  scene->gimbal_valid = TRUE;
  scene->gimbal_lock_distance = b_euler_lock_distance (e, order);
  if (scene->gimbal_lock_distance < B_SCENE_GIMBAL_WARN)
    {
      /* At lock the innermost axis (moved by both others) lines up with the outermost. */
      scene->gimbal_locked = rotating ? 2 : 0;
      scene->gimbal_locked_onto = rotating ? 0 : 2;
    }

  for (int k = 0; k < 3; k++)
    {
      /* The outermost ring is the largest, so collapsed rings still show as two circles. */
      int rank = rotating ? k : 2 - k;
      double radius = length * RING_FRACTION * (1.0 - 0.1 * rank);
      gboolean locked = k == scene->gimbal_locked;

      add_ring (scene, center, scene->gimbal_axes[k], MAX (radius, 1e-3),
                locked ? b_scene_layer_color (B_SCENE_LAYER_GIMBAL)
                       : axis_colors[b_euler_order_axis (order, k)],
                locked ? 4.0f : 2.0f);
    }
}

void
b_scene_euler_world (const BSkeleton *skeleton, const BPose *pose, BMat4 *world)
{
  g_return_if_fail (skeleton != NULL && pose != NULL && world != NULL);
  g_return_if_fail (pose->n_bones == b_skeleton_n_bones (skeleton));

  for (guint k = 0; k < skeleton->eval_order->len; k++)
    {
      guint i = g_array_index (skeleton->eval_order, guint, k);
      const BBone *bone = b_skeleton_bone (skeleton, i);
      const BTransform *local = &pose->local[i];
      BEuler e = b_euler_from_quat (local->rotation, bone->order);
      BMat3 r = b_euler_to_mat3 (e, bone->order);
      BMat4 m = b_mat4_identity ();
      double s[3] = { local->scale.x, local->scale.y, local->scale.z };

      for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
          m.m[row][col] = r.m[row][col] * s[col];
      m.m[0][3] = local->translation.x;
      m.m[1][3] = local->translation.y;
      m.m[2][3] = local->translation.z;
      world[i] = bone->parent >= 0 ? b_mat4_mul (world[bone->parent], m) : m;
    }
}

double
b_scene_euler_difference (const BSkeleton *skeleton, const BPose *pose)
{
  g_autofree BMat4 *world = NULL;
  double max = 0;

  g_return_val_if_fail (skeleton != NULL && pose != NULL, INFINITY);
  g_return_val_if_fail (pose->n_bones == b_skeleton_n_bones (skeleton), INFINITY);

  world = g_new (BMat4, MAX (pose->n_bones, 1));
  b_scene_euler_world (skeleton, pose, world);
  for (guint i = 0; i < pose->n_bones; i++)
    for (int row = 0; row < 4; row++)
      for (int col = 0; col < 4; col++)
        max = MAX (max, fabs (world[i].m[row][col] - pose->world[i].m[row][col]));
  return max;
}
