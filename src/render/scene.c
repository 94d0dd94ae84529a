/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Building a frame's shapes from a pose: bones, joints, the selection, bounds and picking. */
#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "scene-private.h"

/* Joints closer than this are one point: a child sitting on its parent's joint makes no bone. */
#define MIN_BONE_LENGTH 1e-6
#define LEAF_FRACTION 0.5
#define LEAF_DEFAULT 0.1
#define JOINT_FRACTION 0.085
#define AXES_FRACTION 0.6

static const BColor theme[B_SCENE_N_LAYERS] = {
  [B_SCENE_LAYER_POSE] = { 0.72f, 0.72f, 0.74f, 1.0f },
  [B_SCENE_LAYER_SELECTED] = { 1.00f, 0.56f, 0.16f, 1.0f },
  [B_SCENE_LAYER_GHOST_KEY_BEFORE] = { 0.32f, 0.56f, 1.00f, 0.42f },
  [B_SCENE_LAYER_GHOST_KEY_AFTER] = { 0.36f, 0.88f, 0.42f, 0.42f },
  [B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE] = { 0.32f, 0.56f, 1.00f, 0.13f },
  [B_SCENE_LAYER_GHOST_INBETWEEN_AFTER] = { 0.36f, 0.88f, 0.42f, 0.13f },
  [B_SCENE_LAYER_COMPARE] = { 1.0f, 1.0f, 1.0f, 1.0f },
  [B_SCENE_LAYER_AXES] = { 1.0f, 1.0f, 1.0f, 1.0f },
  [B_SCENE_LAYER_TRAIL] = { 0.85f, 0.85f, 0.85f, 0.9f },
  [B_SCENE_LAYER_TRAIL_KEY] = { 1.00f, 0.84f, 0.30f, 1.0f },
  [B_SCENE_LAYER_GIMBAL] = { 1.00f, 0.86f, 0.22f, 1.0f },
};

static const BColor joint_color = { 0.50f, 0.50f, 0.53f, 1.0f };
static const BColor axis_colors[3] = {
  { 0.96f, 0.30f, 0.34f, 1.0f },
  { 0.48f, 0.82f, 0.20f, 1.0f },
  { 0.25f, 0.56f, 1.00f, 1.0f },
};

BColor
b_scene_layer_color (BSceneLayer layer)
{
  g_return_val_if_fail (layer < B_SCENE_N_LAYERS, theme[B_SCENE_LAYER_POSE]);
  return theme[layer];
}

BColor
b_scene_interp_color (BInterp interp)
{
  /* Four hues far apart, all readable on the dark background. */
  static const BColor colors[B_INTERP_N_MODES] = {
    [B_INTERP_HOLD] = { 0.95f, 0.80f, 0.25f, 1.0f },
    [B_INTERP_EULER] = { 1.00f, 0.36f, 0.36f, 1.0f },
    [B_INTERP_SLERP] = { 0.30f, 0.82f, 1.00f, 1.0f },
    [B_INTERP_CUBIC] = { 0.80f, 0.50f, 1.00f, 1.0f },
  };

  g_return_val_if_fail (interp < B_INTERP_N_MODES, theme[B_SCENE_LAYER_POSE]);
  return colors[interp];
}

const char *
b_scene_interp_label (BInterp interp)
{
  switch (interp)
    {
    case B_INTERP_HOLD:
      return _("Hold");
    case B_INTERP_EULER:
      return _("Euler lerp");
    case B_INTERP_SLERP:
      return _("Slerp");
    case B_INTERP_CUBIC:
      return _("Cubic");
    case B_INTERP_N_MODES:
    default:
      break;
    }
  g_return_val_if_reached (NULL);
}

void
b_scene_settings_init (BSceneSettings *settings)
{
  g_return_if_fail (settings != NULL);

  *settings = (BSceneSettings){
    .onion_scope = B_ONION_CHAIN,
    .onion_keys_before = 2,
    .onion_keys_after = 2,
    .onion_inbetweens = TRUE,
    .onion_max_inbetweens = 48,
    .frame_rate = 30.0,
    .trail = TRUE,
    .compare = FALSE,
    .compare_mask = (1u << B_INTERP_HOLD) | (1u << B_INTERP_EULER) | (1u << B_INTERP_SLERP)
                    | (1u << B_INTERP_CUBIC),
    .gimbal = FALSE,
    .euler_display = FALSE,
    .joints = TRUE,
    .selected_axes = TRUE,
    .onion_opacity = 0.35,
  };
}

void
b_scene_changed (BScene *scene)
{
  static gsize last_serial;

  g_return_if_fail (scene != NULL);
  /* Global, so a renderer switching between scenes never mistakes one for another. */
  scene->serial = (gsize) g_atomic_pointer_add (&last_serial, 1) + 1;
}

BScene *
b_scene_new (void)
{
  BScene *scene = g_new0 (BScene, 1);

  scene->bones = g_array_new (FALSE, FALSE, sizeof (BSceneBone));
  scene->joints = g_array_new (FALSE, FALSE, sizeof (BSceneJoint));
  scene->lines = g_array_new (FALSE, FALSE, sizeof (BSceneLine));
  scene->ghosts = g_array_new (FALSE, FALSE, sizeof (BSceneGhost));
  scene->trail = g_array_new (FALSE, FALSE, sizeof (BSceneTrailPoint));
  scene->trail_keys = g_array_new (FALSE, FALSE, sizeof (BSceneTrailPoint));
  scene->trail_source = g_byte_array_new ();
  scene->key_times_source = g_byte_array_new ();
  scene->trail_cache = g_array_new (FALSE, FALSE, sizeof (BSceneTrailPoint));
  scene->trail_keys_cache = g_array_new (FALSE, FALSE, sizeof (BSceneTrailPoint));
  scene->compare_angle_deg = NAN;
  scene->gimbal_locked = -1;
  scene->gimbal_locked_onto = -1;
  b_scene_changed (scene);
  return scene;
}

void
b_scene_free (BScene *scene)
{
  if (scene == NULL)
    return;
  g_array_unref (scene->bones);
  g_array_unref (scene->joints);
  g_array_unref (scene->lines);
  g_array_unref (scene->ghosts);
  g_array_unref (scene->trail);
  g_array_unref (scene->trail_keys);
  g_byte_array_unref (scene->trail_source);
  g_byte_array_unref (scene->key_times_source);
  g_clear_pointer (&scene->key_times_cache, g_array_unref);
  g_array_unref (scene->trail_cache);
  g_array_unref (scene->trail_keys_cache);
  g_clear_pointer (&scene->scratch, b_pose_free);
  g_clear_pointer (&scene->cursor, b_sample_cursor_free);
  g_free (scene->euler_world);
  if (scene->render_cache != NULL && scene->render_cache_free != NULL)
    scene->render_cache_free (scene->render_cache);
  g_free (scene);
}

void
b_scene_ensure_scratch (BScene *scene, guint n_bones)
{
  if (scene->scratch != NULL && scene->n_scratch == n_bones)
    return;
  g_clear_pointer (&scene->scratch, b_pose_free);
  g_clear_pointer (&scene->cursor, b_sample_cursor_free);
  g_free (scene->euler_world);
  scene->scratch = b_pose_new (n_bones);
  scene->cursor = b_sample_cursor_new (n_bones);
  scene->euler_world = g_new0 (BMat4, MAX (n_bones, 1));
  scene->n_scratch = n_bones;
}

void
b_scene_topo_init (BSceneTopo *topo, const BSkeleton *skeleton)
{
  guint n = b_skeleton_n_bones (skeleton);

  topo->n = n;
  topo->first_child = g_new (int, MAX (n, 1));
  topo->next_sibling = g_new (int, MAX (n, 1));
  for (guint i = 0; i < n; i++)
    topo->first_child[i] = topo->next_sibling[i] = -1;
  /* Backwards, so each list comes out in index order like b_skeleton_children. */
  for (guint i = n; i-- > 0;)
    {
      int p = b_skeleton_bone (skeleton, i)->parent;

      if (p >= 0 && (guint) p < n)
        {
          topo->next_sibling[i] = topo->first_child[p];
          topo->first_child[p] = (int) i;
        }
    }
}

void
b_scene_topo_clear (BSceneTopo *topo)
{
  g_clear_pointer (&topo->first_child, g_free);
  g_clear_pointer (&topo->next_sibling, g_free);
  topo->n = 0;
}

BVec3
b_scene_joint (const BMat4 *world, guint bone)
{
  return b_mat4_get_translation (world[bone]);
}

static BVec3
leaf_tail (const BSkeleton *skeleton, const BMat4 *world, guint bone)
{
  const BBone *b = b_skeleton_bone (skeleton, bone);
  double offset = b_vec3_length (b->rest_translation);
  BVec3 dir = b_vec3 (0, 1, 0);
  double length = LEAF_DEFAULT;

  /* The rest offset points from the parent's joint to this one: continuing along it, in the
   * bone's own frame, makes the leaf turn with the bone's rotation. */
  if (offset > MIN_BONE_LENGTH)
    {
      dir = b_quat_rotate (b_quat_conjugate (b_quat_normalize (b->rest_rotation)),
                           b_vec3_scale (b->rest_translation, 1 / offset));
      length = LEAF_FRACTION * offset;
    }
  return b_mat4_mul_point (world[bone], b_vec3_scale (dir, length));
}

guint
b_scene_tails (const BSkeleton *skeleton, const BSceneTopo *topo, const BMat4 *world,
               guint bone, BSceneTailFunc emit, gpointer data)
{
  BVec3 head = b_scene_joint (world, bone);
  guint n = 0;

  for (int c = topo->first_child[bone]; c >= 0; c = topo->next_sibling[c])
    {
      BVec3 tail = b_scene_joint (world, c);

      if (b_vec3_length (b_vec3_sub (tail, head)) > MIN_BONE_LENGTH)
        {
          if (emit)
            emit (head, tail, data);
          n++;
        }
    }
  if (n == 0)
    {
      if (emit)
        emit (head, leaf_tail (skeleton, world, bone), data);
      n = 1;
    }
  return n;
}

static void
first_tail (BVec3 head, BVec3 tail, gpointer data)
{
  BVec3 *out = data;

  /* Only the first call counts; later children keep the first tail. */
  if (!isfinite (out->x))
    *out = tail;
}

static BVec3
main_tail (const BSkeleton *skeleton, const BSceneTopo *topo, const BMat4 *world, guint bone)
{
  BVec3 tail = b_vec3 (NAN, NAN, NAN);

  b_scene_tails (skeleton, topo, world, bone, first_tail, &tail);
  return tail;
}

double
b_scene_bone_length (const BSkeleton *skeleton, const BSceneTopo *topo, const BMat4 *world,
                     guint bone)
{
  return b_vec3_length (
    b_vec3_sub (main_tail (skeleton, topo, world, bone), b_scene_joint (world, bone)));
}

BVec3
b_scene_bone_tip (const BSkeleton *skeleton, const BPose *pose, guint bone)
{
  BSceneTopo topo;
  BVec3 tip;

  g_return_val_if_fail (skeleton != NULL && pose != NULL, b_vec3 (0, 0, 0));
  g_return_val_if_fail (bone < pose->n_bones, b_vec3 (0, 0, 0));

  b_scene_topo_init (&topo, skeleton);
  tip = main_tail (skeleton, &topo, pose->world, bone);
  b_scene_topo_clear (&topo);
  return tip;
}

typedef struct
{
  BScene *scene;
  const BMat4 *world;
  guint bone;
  BSceneLayer layer;
  BColor color;
  guint8 variant;
} AddBone;

static void
add_bone_shape (BVec3 head, BVec3 tail, gpointer data)
{
  AddBone *a = data;
  BVec3 dir = b_vec3_normalize (b_vec3_sub (tail, head));
  BMat3 r = b_mat4_get_mat3 (a->world[a->bone]);
  BVec3 x = b_vec3 (r.m[0][0], r.m[1][0], r.m[2][0]);
  BSceneBone shape;

  /* The bone's X axis made perpendicular to the shape; when the shape runs along X (a child
   * offset along X), Z serves instead. */
  x = b_vec3_sub (x, b_vec3_scale (dir, b_vec3_dot (x, dir)));
  if (b_vec3_length (x) < 1e-6)
    {
      x = b_vec3 (r.m[0][2], r.m[1][2], r.m[2][2]);
      x = b_vec3_sub (x, b_vec3_scale (dir, b_vec3_dot (x, dir)));
    }
  if (b_vec3_length (x) < 1e-6)
    x = fabs (dir.y) < 0.9 ? b_vec3_cross (dir, b_vec3 (0, 1, 0))
                           : b_vec3_cross (dir, b_vec3 (1, 0, 0));
  shape.head = head;
  shape.tail = tail;
  shape.roll = b_vec3_normalize (x);
  shape.color = a->color;
  shape.bone = a->bone;
  shape.layer = a->layer;
  shape.variant = a->variant;
  g_array_append_val (a->scene->bones, shape);
}

void
b_scene_add_bones (BScene *scene, const BSkeleton *skeleton, const BSceneTopo *topo,
                   const BMat4 *world, const guint8 *mask, BSceneLayer layer, BColor color)
{
  AddBone a = { scene, world, 0, layer, color, scene->next_variant };

  for (guint i = 0; i < topo->n; i++)
    {
      if (mask != NULL && !mask[i])
        continue;
      a.bone = i;
      b_scene_tails (skeleton, topo, world, i, add_bone_shape, &a);
    }
}

void
b_scene_add_line (BScene *scene, BVec3 a, BVec3 b, BColor color, float width, BSceneLayer layer,
                  gboolean on_top)
{
  BSceneLine line = { a, b, color, width, layer, on_top ? 1 : 0 };

  g_array_append_val (scene->lines, line);
}

static void
add_joints (BScene *scene, const BSkeleton *skeleton, const BSceneTopo *topo, const BMat4 *world,
            int selected)
{
  for (guint i = 0; i < topo->n; i++)
    {
      const BBone *b = b_skeleton_bone (skeleton, i);
      double r = JOINT_FRACTION * b_scene_bone_length (skeleton, topo, world, i);
      BSceneJoint joint;

      /* A joint at the end of a short parent bone must not swallow that bone. */
      if (b->parent >= 0 && (guint) b->parent < topo->n)
        r = MIN (r, JOINT_FRACTION * b_vec3_length (b_vec3_sub (
                                       b_scene_joint (world, i), b_scene_joint (world, b->parent))) * 1.5);
      if (!(r > 0))
        r = JOINT_FRACTION * LEAF_DEFAULT;
      joint.center = b_scene_joint (world, i);
      joint.radius = r;
      joint.bone = i;
      if ((int) i == selected)
        {
          joint.color = theme[B_SCENE_LAYER_SELECTED];
          joint.layer = B_SCENE_LAYER_SELECTED;
        }
      else
        {
          joint.color = joint_color;
          joint.layer = B_SCENE_LAYER_POSE;
        }
      g_array_append_val (scene->joints, joint);
    }
}

static void
add_selected_axes (BScene *scene, const BSkeleton *skeleton, const BSceneTopo *topo,
                   const BMat4 *world, guint bone)
{
  BVec3 head = b_scene_joint (world, bone);
  double length = AXES_FRACTION * b_scene_bone_length (skeleton, topo, world, bone);
  BMat3 r = b_mat4_get_mat3 (world[bone]);

  for (int k = 0; k < 3; k++)
    {
      BVec3 axis = b_vec3_normalize (b_vec3 (r.m[0][k], r.m[1][k], r.m[2][k]));

      b_scene_add_line (scene, head, b_vec3_add (head, b_vec3_scale (axis, length)),
                        axis_colors[k], 2.0f, B_SCENE_LAYER_AXES, TRUE);
    }
}

static void
grow_bounds (BVec3 head, BVec3 tail, gpointer data)
{
  BVec3 *mm = data;

  mm[0] = b_vec3 (MIN (mm[0].x, MIN (head.x, tail.x)), MIN (mm[0].y, MIN (head.y, tail.y)),
                  MIN (mm[0].z, MIN (head.z, tail.z)));
  mm[1] = b_vec3 (MAX (mm[1].x, MAX (head.x, tail.x)), MAX (mm[1].y, MAX (head.y, tail.y)),
                  MAX (mm[1].z, MAX (head.z, tail.z)));
}

#define EMPTY_BOUNDS { { INFINITY, INFINITY, INFINITY }, { -INFINITY, -INFINITY, -INFINITY } }

/* Grows mm (min, max) by one bone's head and tip(s) in world, or every bone's (bone -1). */
static void
grow_by_pose (const BSkeleton *skeleton, const BSceneTopo *topo, const BMat4 *world, int bone,
              BVec3 mm[2])
{
  for (guint i = 0; i < topo->n; i++)
    if (bone < 0 || (guint) bone == i)
      b_scene_tails (skeleton, topo, world, i, grow_bounds, mm);
}

/* mm as *min, *max; FALSE while it holds nothing. */
static gboolean
bounds_out (const BVec3 mm[2], BVec3 *min, BVec3 *max)
{
  if (!(mm[0].x <= mm[1].x))
    return FALSE;
  *min = mm[0];
  *max = mm[1];
  return TRUE;
}

static gboolean
bounds_of (const BSkeleton *skeleton, const BSceneTopo *topo, const BMat4 *world, int bone,
           BVec3 *min, BVec3 *max)
{
  BVec3 mm[2] = EMPTY_BOUNDS;

  grow_by_pose (skeleton, topo, world, bone, mm);
  return bounds_out (mm, min, max);
}

gboolean
b_scene_pose_bounds (const BSkeleton *skeleton, const BPose *pose, int bone, BVec3 *min,
                     BVec3 *max)
{
  BSceneTopo topo;
  gboolean ok;

  g_return_val_if_fail (skeleton != NULL && pose != NULL && min != NULL && max != NULL, FALSE);
  g_return_val_if_fail (pose->n_bones == b_skeleton_n_bones (skeleton), FALSE);

  if (bone >= (int) pose->n_bones)
    return FALSE;
  b_scene_topo_init (&topo, skeleton);
  ok = bounds_of (skeleton, &topo, pose->world, bone, min, max);
  b_scene_topo_clear (&topo);
  return ok;
}

gboolean
b_scene_clip_bounds (const BSkeleton *skeleton, const BClip *clip, int bone, BVec3 *min,
                     BVec3 *max)
{
  /* Enough for a clip's extremes within the views' framing margin: 2 s of it at 30 fps. */
  const guint n_times = 61;
  guint n = b_skeleton_n_bones (skeleton);
  BVec3 mm[2] = EMPTY_BOUNDS;
  BSceneTopo topo;
  BPose *pose;

  g_return_val_if_fail (skeleton != NULL && clip != NULL && min != NULL && max != NULL, FALSE);

  if (bone >= (int) n || n == 0)
    return FALSE;
  b_scene_topo_init (&topo, skeleton);
  pose = b_pose_new (n);
  for (guint i = 0; i < n_times; i++)
    {
      b_sample_clip (skeleton, clip, clip->duration * i / (n_times - 1), -1, NULL, pose);
      grow_by_pose (skeleton, &topo, pose->world, bone, mm);
    }
  b_pose_free (pose);
  b_scene_topo_clear (&topo);
  return bounds_out (mm, min, max);
}

static guint8 *
chain_mask (const BSkeleton *skeleton, int selected)
{
  guint n = b_skeleton_n_bones (skeleton);
  guint8 *mask = g_new0 (guint8, MAX (n, 1));

  for (guint i = 0; i < n; i++)
    mask[i] = selected < 0 || (guint) selected == i
              || b_skeleton_is_ancestor (skeleton, i, selected)
              || b_skeleton_is_ancestor (skeleton, selected, i);
  return mask;
}

void
b_scene_build (BScene *scene, const BSceneInput *input)
{
  const BSkeleton *skeleton;
  const BSceneSettings *settings;
  const BMat4 *world;
  g_autoptr (GArray) key_times = NULL;
  g_autofree guint8 *mask = NULL;
  g_autofree guint8 *unselected = NULL;
  BSceneTopo topo;
  guint n;
  int selected;

  g_return_if_fail (scene != NULL && input != NULL);
  g_return_if_fail (input->skeleton != NULL && input->pose != NULL && input->settings != NULL);
  g_return_if_fail (input->pose->n_bones == b_skeleton_n_bones (input->skeleton));

  skeleton = input->skeleton;
  settings = input->settings;
  n = b_skeleton_n_bones (skeleton);
  selected = input->selected >= 0 && (guint) input->selected < n ? input->selected : -1;

  g_array_set_size (scene->bones, 0);
  g_array_set_size (scene->joints, 0);
  g_array_set_size (scene->lines, 0);
  g_array_set_size (scene->ghosts, 0);
  g_array_set_size (scene->trail, 0);
  g_array_set_size (scene->trail_keys, 0);
  scene->compare_angle_deg = NAN;
  scene->gimbal_valid = FALSE;
  scene->gimbal_locked = scene->gimbal_locked_onto = -1;
  scene->gimbal_lock_distance = NAN;
  scene->euler_difference = 0;
  scene->bounds_valid = FALSE;

  b_scene_ensure_scratch (scene, n);
  b_scene_topo_init (&topo, skeleton);

  world = input->pose->world;
  if (settings->euler_display)
    {
      b_scene_euler_world (skeleton, input->pose, scene->euler_world);
      scene->euler_difference = b_scene_euler_difference (skeleton, input->pose);
      world = scene->euler_world;
    }

  /* Ghosts and comparison first: the renderer keeps array order within a pass. */
  if (input->clip != NULL)
    {
      key_times = b_scene_key_times_cached (scene, input->clip, selected);
      /* Without a selection there is no chain: ghosts of everything only when asked for. */
      if (settings->onion_scope == B_ONION_SKELETON
          || (settings->onion_scope == B_ONION_CHAIN && selected >= 0))
        {
          mask = settings->onion_scope == B_ONION_CHAIN ? chain_mask (skeleton, selected) : NULL;
          b_scene_build_onion (scene, input, &topo, mask, key_times);
        }
      if (settings->compare)
        b_scene_build_compare (scene, input, &topo);
    }

  /* The selected bone is drawn in its own colour, so the others go through a mask. */
  unselected = g_new (guint8, MAX (n, 1));
  for (guint i = 0; i < n; i++)
    unselected[i] = (int) i != selected;
  b_scene_add_bones (scene, skeleton, &topo, world, unselected, B_SCENE_LAYER_POSE,
                     theme[B_SCENE_LAYER_POSE]);
  if (selected >= 0)
    {
      for (guint i = 0; i < n; i++)
        unselected[i] = !unselected[i];
      b_scene_add_bones (scene, skeleton, &topo, world, unselected, B_SCENE_LAYER_SELECTED,
                         theme[B_SCENE_LAYER_SELECTED]);
    }
  if (settings->joints)
    add_joints (scene, skeleton, &topo, world, selected);
  if (selected >= 0 && settings->selected_axes)
    add_selected_axes (scene, skeleton, &topo, world, selected);

  if (selected >= 0 && input->clip != NULL && settings->trail)
    b_scene_build_trail (scene, input, &topo, key_times);
  if (selected >= 0 && settings->gimbal)
    b_scene_build_gimbal (scene, input, &topo);

  scene->bounds_valid = bounds_of (skeleton, &topo, world, -1, &scene->bounds_min,
                                   &scene->bounds_max);
  b_scene_topo_clear (&topo);
  b_scene_changed (scene);
}

/* Distance from p to the segment ab in 2D. */
static double
segment_distance (double px, double py, double ax, double ay, double bx, double by,
                  double *t_out)
{
  double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;

  t = CLAMP (t, 0, 1);
  *t_out = t;
  return hypot (px - (ax + t * dx), py - (ay + t * dy));
}

typedef struct
{
  const BCamera *camera;
  int width, height;
  double x, y;
  guint bone;
  int best;
  double best_distance, best_depth;
} Pick;

/* Smaller distance wins; within half a pixel the nearer one does, so a bone in front
 * beats the one it hides. */
static void
pick_consider (Pick *p, double distance, double depth)
{
  if (p->best < 0 || distance < p->best_distance - 0.5
      || (distance < p->best_distance + 0.5 && depth < p->best_depth))
    {
      p->best = (int) p->bone;
      p->best_distance = distance;
      p->best_depth = depth;
    }
}

static void
pick_segment (BVec3 head, BVec3 tail, gpointer data)
{
  Pick *p = data;
  double ax, ay, az, bx, by, bz, t, d;

  if (!b_camera_project (p->camera, p->width, p->height, head, &ax, &ay, &az)
      || !b_camera_project (p->camera, p->width, p->height, tail, &bx, &by, &bz))
    return;
  d = segment_distance (p->x, p->y, ax, ay, bx, by, &t);
  if (d <= B_SCENE_PICK_BONE_PIXELS)
    pick_consider (p, d, az + t * (bz - az));
}

int
b_scene_pick (const BCamera *camera, int width, int height, const BSkeleton *skeleton,
              const BPose *pose, double x, double y)
{
  Pick p = { camera, width, height, x, y, 0, -1, 0, 0 };
  BSceneTopo topo;

  g_return_val_if_fail (camera != NULL && skeleton != NULL && pose != NULL, -1);
  g_return_val_if_fail (pose->n_bones == b_skeleton_n_bones (skeleton), -1);

  /* Joints first: a click on a joint means that bone, even where its parent's shape ends. */
  for (guint i = 0; i < pose->n_bones; i++)
    {
      double jx, jy, jz, d;

      if (!b_camera_project (camera, width, height, b_scene_joint (pose->world, i), &jx, &jy,
                             &jz))
        continue;
      d = hypot (x - jx, y - jy);
      p.bone = i;
      if (d <= B_SCENE_PICK_JOINT_PIXELS)
        pick_consider (&p, d, jz);
    }
  if (p.best >= 0)
    return p.best;

  b_scene_topo_init (&topo, skeleton);
  for (guint i = 0; i < pose->n_bones; i++)
    {
      p.bone = i;
      b_scene_tails (skeleton, &topo, pose->world, i, pick_segment, &p);
    }
  b_scene_topo_clear (&topo);
  return p.best;
}
