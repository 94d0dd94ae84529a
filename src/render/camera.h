/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The viewport cameras: Front, Side and Top (orthographic) and a free Perspective orbit camera,
 * their view and projection matrices, mouse navigation and the world <-> window mapping that
 * drawing and picking share. GL-free, so it is tested without a display.
 *
 * World: Y up, the character faces +Z. Front looks along -Z (screen right = +X), Side looks
 * along -X from +X (screen right = -Z), Top looks down -Y (screen right = +X, screen up = -Z).
 * Window coordinates are pixels with the origin at the top-left corner and y down; depth is
 * the OpenGL window depth in [0, 1] (0 at the near plane).
 */
#pragma once

#include "quat.h"

G_BEGIN_DECLS

typedef enum
{
  B_VIEW_FRONT,
  B_VIEW_SIDE,
  B_VIEW_TOP,
  B_VIEW_PERSPECTIVE,
  B_VIEW_N_VIEWS,
} BView;

/* Translated label of a view ("Front", "Side", "Top", "Perspective"). */
const char *b_view_label (BView view);

typedef struct
{
  BView view;
  BVec3 target;             /* the point the camera looks at and orbits around */
  double yaw;               /* radians about +Y; 0 looks from +Z (perspective only) */
  double pitch;             /* radians above the horizon, |pitch| < 90 deg (perspective only) */
  double distance;          /* eye to target; ortho views place the eye this far back too */
  double ortho_half_height; /* half the visible height in world units (ortho views) */
  double fov_y;             /* vertical field of view in radians (perspective) */
} BCamera;

/* A camera for that view looking at the origin, sized for a figure about 2 units tall. */
void b_camera_init (BCamera *camera, BView view);
/* The view preset: switches to that view's direction and projection and keeps the target and
 * the apparent size (ortho_half_height <-> distance) so the figure does not jump. */
void b_camera_set_view (BCamera *camera, BView view);
gboolean b_camera_is_ortho (const BCamera *camera);

/* Camera basis in world space: forward (from the eye to the target), right and up. */
void b_camera_basis (const BCamera *camera, BVec3 *forward, BVec3 *right, BVec3 *up);
BVec3 b_camera_eye (const BCamera *camera);
/* World -> eye (a rigid transform, the camera looks along -Z in eye space). */
BMat4 b_camera_view_matrix (const BCamera *camera);
/* Eye -> clip for a viewport of that aspect (width / height); OpenGL clip space, depth
 * -1..1. Near and far planes follow distance so zooming never clips the figure. */
BMat4 b_camera_projection_matrix (const BCamera *camera, double aspect);
/* projection * view for a width x height viewport. */
BMat4 b_camera_view_projection (const BCamera *camera, int width, int height);

/* World point -> window pixel (y down) and depth in [0, 1]. FALSE when the point is behind
 * the eye (perspective) so there is no meaningful pixel; x and y are then left untouched. */
gboolean b_camera_project (const BCamera *camera, int width, int height, BVec3 point, double *x,
                           double *y, double *depth);
/* Window pixel and depth in [0, 1] -> world point (the inverse of b_camera_project). */
BVec3 b_camera_unproject (const BCamera *camera, int width, int height, double x, double y,
                          double depth);
/* The picking ray through a window pixel: origin on the near plane, unit direction. */
void b_camera_ray (const BCamera *camera, int width, int height, double x, double y,
                   BVec3 *origin, BVec3 *direction);
/* World units per window pixel at the target's depth. */
double b_camera_pixel_size (const BCamera *camera, int height);

/* Mouse navigation; dx, dy are pointer motion in window pixels (y down). */
/* Turns the perspective camera about the target (0.5 deg per pixel); no-op in ortho views. */
void b_camera_orbit (BCamera *camera, double dx, double dy);
/* Moves the target so the point under the pointer follows the pointer. */
void b_camera_pan (BCamera *camera, int width, int height, double dx, double dy);
/* Dragging up (dy < 0) or scrolling up zooms in: the size changes by 1.01^dy (one wheel step
 * is B_CAMERA_WHEEL_PIXELS pixels). */
#define B_CAMERA_WHEEL_PIXELS 20.0
void b_camera_zoom (BCamera *camera, double dy);

/* Frames an axis-aligned box ("frame all", "frame selected"): target at its centre, zoom so
 * the box fits a width x height viewport with a margin. A degenerate box (a single joint)
 * gets a small size so the view stays usable. */
void b_camera_frame_box (BCamera *camera, int width, int height, BVec3 min, BVec3 max);

/* A BMat4 (row-major) as 16 column-major floats, the layout glUniformMatrix4fv wants with
 * transpose = GL_FALSE. */
void b_render_mat4_to_gl (BMat4 m, float out[16]);

G_END_DECLS
