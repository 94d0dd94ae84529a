/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a frame shows, independent of any view or GL context: bone and joint shapes of the
 * pose, the selection with its axes, onion-skin ghosts, the motion trail, the interpolation
 * comparison, gimbal rings and the "display through Euler matrices" check, plus picking.
 * Built once per frame (GL-free, testable without a display) and drawn by every viewport.
 */
#pragma once

#include "camera.h"
#include "sample.h"

G_BEGIN_DECLS

typedef struct
{
  float r, g, b, a; /* linear 0..1, straight (not premultiplied) alpha */
} BColor;

/* What a shape belongs to; the renderer draws everything with alpha < 1 after the opaque
 * shapes, without depth writes. */
typedef enum
{
  B_SCENE_LAYER_POSE,
  B_SCENE_LAYER_SELECTED,
  B_SCENE_LAYER_GHOST_KEY_BEFORE,
  B_SCENE_LAYER_GHOST_KEY_AFTER,
  B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE,
  B_SCENE_LAYER_GHOST_INBETWEEN_AFTER,
  B_SCENE_LAYER_COMPARE,  /* one per BInterp; the colour tells which */
  B_SCENE_LAYER_AXES,     /* the selected bone's local axes */
  B_SCENE_LAYER_TRAIL,
  B_SCENE_LAYER_TRAIL_KEY,
  B_SCENE_LAYER_GIMBAL,
  B_SCENE_N_LAYERS,
} BSceneLayer;

/* An octahedral bone from head to tail; roll is a unit vector perpendicular to the bone (the
 * bone's local X axis) so the shape turns with the bone's twist. */
typedef struct
{
  BVec3 head, tail, roll;
  BColor color;
  guint bone;
  guint8 layer;   /* BSceneLayer */
  guint8 variant; /* B_SCENE_LAYER_COMPARE: the BInterp (drawn a little wider each, so
                   * poses that agree nest instead of hiding one another) */
} BSceneBone;

typedef struct
{
  BVec3 center;
  double radius;
  BColor color;
  guint bone;
  guint8 layer;
} BSceneJoint;

/* A screen-space line with round caps, width in window pixels; a = b draws a dot. */
typedef struct
{
  BVec3 a, b;
  BColor color;
  float width;
  guint8 layer;
  guint8 on_top; /* drawn without depth test (gimbal rings, trail dots) */
} BSceneLine;

typedef enum
{
  B_ONION_OFF,
  B_ONION_CHAIN,    /* the selected bone, its ancestors and descendants; none unselected */
  B_ONION_SKELETON, /* every bone */
} BOnionScope;

typedef struct
{
  BOnionScope onion_scope;
  guint onion_keys_before; /* ghosts at this many neighbouring keys before the current time */
  guint onion_keys_after;
  gboolean onion_inbetweens; /* also every frame at frame_rate between the outer ghost keys */
  guint onion_max_inbetweens; /* more are thinned evenly; keeps long gaps drawable */
  double frame_rate;          /* playback rate in frames per second (in-betweens, trail) */
  gboolean trail;             /* motion trail of the selected bone's tip */
  gboolean compare;           /* interpolation comparison */
  guint compare_mask;         /* bit (1 << BInterp) for each interpolation drawn */
  gboolean gimbal;            /* gimbal rings of the selected bone */
  gboolean euler_display;     /* world transforms through Euler matrices, not quaternions */
  gboolean joints;            /* joint spheres */
  gboolean selected_axes;     /* local axes of the selected bone */
  /* Alpha of the key ghosts (the GSettings key "onion-opacity"), 0..1; the in-betweens keep
   * their theme proportion to it and fade from there. Added after the fields above. */
  double onion_opacity;
} BSceneSettings;

/* Onion skin on the selected chain, 2 keys each side with in-betweens, trail on, comparison
 * and gimbal rings off, quaternion display, 30 fps, onion opacity 0.35. */
void b_scene_settings_init (BSceneSettings *settings);

typedef struct
{
  const BSkeleton *skeleton;
  const BPose *pose;   /* the current pose (world transforms computed) */
  const BClip *clip;   /* may be NULL: no ghosts, trail or comparison */
  double time;         /* clip time of pose (after b_clip_map_time) */
  int selected;        /* bone index or -1 */
  const BSceneSettings *settings;
} BSceneInput;

typedef enum
{
  B_GHOST_KEY_BEFORE,
  B_GHOST_KEY_AFTER,
  B_GHOST_INBETWEEN_BEFORE,
  B_GHOST_INBETWEEN_AFTER,
} BGhostKind;

typedef struct
{
  double time;
  BGhostKind kind;
} BSceneGhost;

typedef struct
{
  double time;
  BVec3 position;
} BSceneTrailPoint;

typedef struct
{
  /* shapes, in drawing order within each array */
  GArray *bones;  /* BSceneBone */
  GArray *joints; /* BSceneJoint */
  GArray *lines;  /* BSceneLine */

  /* what was built, for the UI's status and for tests */
  GArray *ghosts;     /* BSceneGhost, in time order */
  GArray *trail;      /* BSceneTrailPoint, every frame of the clip at frame_rate */
  GArray *trail_keys; /* BSceneTrailPoint, the selected bone's tip at its keys */
  /* Angle in degrees between the Euler-lerp and the slerp local rotation of the selected bone
   * at the current time; NAN when there is no selection, clip or rotation track. */
  double compare_angle_deg;
  /* Gimbal rings of the selected bone (valid when gimbal_valid): the world direction of the
   * axis of each Euler angle v[k], the distance of the middle angle from lock, and the angle
   * index whose ring has collapsed onto ring gimbal_locked_onto (both -1 when not within
   * B_SCENE_GIMBAL_WARN of lock). */
  gboolean gimbal_valid;
  BVec3 gimbal_axes[3];
  double gimbal_lock_distance;
  int gimbal_locked;
  int gimbal_locked_onto;
  /* Max abs difference of world-matrix entries between the Euler-matrix and the quaternion
   * path for the current pose (computed when euler_display is on, else 0). */
  double euler_difference;
  /* Bounds of the current pose's shapes (joints and bone tails), for "frame all". */
  BVec3 bounds_min, bounds_max;
  gboolean bounds_valid;

  /*< private >*/
  BPose *scratch;
  BSampleCursor *cursor;
  BMat4 *euler_world;
  guint n_scratch;
  guint8 next_variant;
  /* Unique among all scenes, new at every build (and b_scene_changed): the renderers pack and
   * upload the shapes once per serial, not once per view. */
  gsize serial;
  gpointer render_cache;
  GDestroyNotify render_cache_free;
  /* The trail's points of the last build and what they were sampled from (scene-onion.c):
   * playback and editing elsewhere rebuild the scene every frame, the trail rarely changes. */
  GByteArray *trail_source;
  GArray *trail_cache, *trail_keys_cache; /* BSceneTrailPoint */
  /* The key times the ghosts and the trail's dots go by, and the tracks they came from (a
   * capture's clip has a key per frame on every track: sorting them all took longer than
   * drawing). */
  GByteArray *key_times_source;
  GArray *key_times_cache; /* double; NULL before the first */
} BScene;

#define B_SCENE_GIMBAL_WARN (10.0 * G_PI / 180.0)

BScene *b_scene_new (void);
void b_scene_free (BScene *scene);
/* Rebuilds every array from the input (reusing their memory frame to frame). */
void b_scene_build (BScene *scene, const BSceneInput *input);
/* Call after changing the shape arrays of a built scene by hand, so renderers that drew it
 * before pick up the change (b_scene_build does this itself). Added for the renderer's cache. */
void b_scene_changed (BScene *scene);

/* Legend of the comparison view: colour and translated name ("Hold", "Euler lerp", "Slerp",
 * "Cubic") of each interpolation. */
BColor b_scene_interp_color (BInterp interp);
const char *b_scene_interp_label (BInterp interp);
/* Colour of a layer in the theme (the selected bone, ghosts before/after, ...). */
BColor b_scene_layer_color (BSceneLayer layer);

/* The end of a bone's shape: its first child's joint when that is away from its own joint,
 * else a leaf length along its rest direction (half the bone's rest offset, or 0.1 units). */
BVec3 b_scene_bone_tip (const BSkeleton *skeleton, const BPose *pose, guint bone);
/* Bounds of one bone's head and tip(s), or of every bone with bone = -1; FALSE when there
 * is nothing (no bones). For "frame selected" / "frame all". */
gboolean b_scene_pose_bounds (const BSkeleton *skeleton, const BPose *pose, int bone,
                              BVec3 *min, BVec3 *max);
/* The same over the whole clip: the union of the pose's bounds at 61 evenly spaced times from
 * its start to its end, so that what plays stays in view (a jumping jack's arms, a walk's
 * path). For "frame all" and a file's first framing. */
gboolean b_scene_clip_bounds (const BSkeleton *skeleton, const BClip *clip, int bone, BVec3 *min,
                              BVec3 *max);

/* Lander's Figure 3: world transforms built from b_euler_to_mat3 of each bone's Euler
 * decomposition (in the bone's order) instead of its quaternion. world has n_bones entries. */
void b_scene_euler_world (const BSkeleton *skeleton, const BPose *pose, BMat4 *world);
/* Max abs difference of world-matrix entries between the two paths. */
double b_scene_euler_difference (const BSkeleton *skeleton, const BPose *pose);

/* The bone under window pixel (x, y) (y down) in a width x height view, or -1: the nearest
 * projected joint within B_SCENE_PICK_JOINT_PIXELS, else the nearest bone segment (joint to
 * tip) within B_SCENE_PICK_BONE_PIXELS; nearer to the eye wins a tie. */
#define B_SCENE_PICK_JOINT_PIXELS 10.0
#define B_SCENE_PICK_BONE_PIXELS 6.0
int b_scene_pick (const BCamera *camera, int width, int height, const BSkeleton *skeleton,
                  const BPose *pose, double x, double y);

G_DEFINE_AUTOPTR_CLEANUP_FUNC (BScene, b_scene_free)

G_END_DECLS
