/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The viewport cameras: matrices, the world <-> window mapping, and mouse navigation. */
#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "camera.h"

#define MIN_SIZE 1e-4
#define MAX_SIZE 1e6
#define MAX_PITCH (89.0 * G_PI / 180.0)
#define ORBIT_RADIANS_PER_PIXEL (0.5 * G_PI / 180.0)
#define FRAME_MARGIN 1.15

const char *
b_view_label (BView view)
{
  switch (view)
    {
    case B_VIEW_FRONT:
      return _("Front");
    case B_VIEW_SIDE:
      return _("Side");
    case B_VIEW_TOP:
      return _("Top");
    case B_VIEW_PERSPECTIVE:
      return _("Perspective");
    case B_VIEW_N_VIEWS:
    default:
      break;
    }
  g_return_val_if_reached (NULL);
}

void
b_camera_init (BCamera *camera, BView view)
{
  g_return_if_fail (camera != NULL);
  g_return_if_fail (view < B_VIEW_N_VIEWS);

  camera->view = view;
  camera->target = b_vec3 (0, 1, 0);
  /* From the front right and a little above, as a modeller's default view. */
  camera->yaw = 35.0 * G_PI / 180.0;
  camera->pitch = 20.0 * G_PI / 180.0;
  camera->fov_y = 40.0 * G_PI / 180.0;
  camera->distance = 6.0;
  camera->ortho_half_height = camera->distance * tan (camera->fov_y / 2);
}

void
b_camera_set_view (BCamera *camera, BView view)
{
  g_return_if_fail (camera != NULL);
  g_return_if_fail (view < B_VIEW_N_VIEWS);

  /* Zoom and frame keep distance and ortho_half_height in step, so the apparent size at the
   * target carries over; only the direction and projection change. */
  camera->view = view;
}

gboolean
b_camera_is_ortho (const BCamera *camera)
{
  return camera->view != B_VIEW_PERSPECTIVE;
}

void
b_camera_basis (const BCamera *camera, BVec3 *forward, BVec3 *right, BVec3 *up)
{
  BVec3 f, r, u;

  switch (camera->view)
    {
    case B_VIEW_FRONT:
      f = b_vec3 (0, 0, -1);
      r = b_vec3 (1, 0, 0);
      u = b_vec3 (0, 1, 0);
      break;
    case B_VIEW_SIDE:
      f = b_vec3 (-1, 0, 0);
      r = b_vec3 (0, 0, -1);
      u = b_vec3 (0, 1, 0);
      break;
    case B_VIEW_TOP:
      f = b_vec3 (0, -1, 0);
      r = b_vec3 (1, 0, 0);
      u = b_vec3 (0, 0, -1);
      break;
    case B_VIEW_PERSPECTIVE:
    case B_VIEW_N_VIEWS:
    default:
      {
        double cp = cos (camera->pitch), sp = sin (camera->pitch);
        double cy = cos (camera->yaw), sy = sin (camera->yaw);

        f = b_vec3 (-cp * sy, -sp, -cp * cy);
        r = b_vec3 (cy, 0, -sy);
        u = b_vec3_cross (r, f);
      }
      break;
    }
  if (forward)
    *forward = f;
  if (right)
    *right = r;
  if (up)
    *up = u;
}

BVec3
b_camera_eye (const BCamera *camera)
{
  BVec3 f;

  b_camera_basis (camera, &f, NULL, NULL);
  return b_vec3_sub (camera->target, b_vec3_scale (f, camera->distance));
}

BMat4
b_camera_view_matrix (const BCamera *camera)
{
  BVec3 f, r, u, eye = b_camera_eye (camera);
  BMat4 m = b_mat4_identity ();
  BVec3 rows[3];

  b_camera_basis (camera, &f, &r, &u);
  rows[0] = r;
  rows[1] = u;
  rows[2] = b_vec3_scale (f, -1);
  for (int i = 0; i < 3; i++)
    {
      m.m[i][0] = rows[i].x;
      m.m[i][1] = rows[i].y;
      m.m[i][2] = rows[i].z;
      m.m[i][3] = -b_vec3_dot (rows[i], eye);
    }
  return m;
}

/* Near and far planes in eye-space distance (ortho: near may be behind the eye). */
static void
clip_planes (const BCamera *camera, double *near_plane, double *far_plane)
{
  if (b_camera_is_ortho (camera))
    {
      /* Ortho depth is linear, so a generous range costs nothing and nothing behind the
       * eye is ever clipped away when the user pans through the figure. */
      double reach = camera->distance + 50.0 * camera->ortho_half_height;

      *near_plane = -reach;
      *far_plane = camera->distance + reach;
    }
  else
    {
      *near_plane = camera->distance * 0.01;
      *far_plane = camera->distance * 100.0;
    }
}

BMat4
b_camera_projection_matrix (const BCamera *camera, double aspect)
{
  BMat4 p = { { { 0 } } };
  double n, f;

  if (!(aspect > 0))
    aspect = 1;
  clip_planes (camera, &n, &f);
  if (b_camera_is_ortho (camera))
    {
      double h = camera->ortho_half_height, w = h * aspect;

      p.m[0][0] = 1 / w;
      p.m[1][1] = 1 / h;
      p.m[2][2] = -2 / (f - n);
      p.m[2][3] = -(f + n) / (f - n);
      p.m[3][3] = 1;
    }
  else
    {
      double c = 1 / tan (camera->fov_y / 2);

      p.m[0][0] = c / aspect;
      p.m[1][1] = c;
      p.m[2][2] = (f + n) / (n - f);
      p.m[2][3] = 2 * f * n / (n - f);
      p.m[3][2] = -1;
    }
  return p;
}

static double
aspect_of (int width, int height)
{
  return width > 0 && height > 0 ? (double) width / height : 1.0;
}

BMat4
b_camera_view_projection (const BCamera *camera, int width, int height)
{
  return b_mat4_mul (b_camera_projection_matrix (camera, aspect_of (width, height)),
                     b_camera_view_matrix (camera));
}

gboolean
b_camera_project (const BCamera *camera, int width, int height, BVec3 point, double *x,
                  double *y, double *depth)
{
  BMat4 vp = b_camera_view_projection (camera, width, height);
  double in[4] = { point.x, point.y, point.z, 1 }, c[4];

  for (int i = 0; i < 4; i++)
    c[i] = vp.m[i][0] * in[0] + vp.m[i][1] * in[1] + vp.m[i][2] * in[2] + vp.m[i][3] * in[3];
  if (!(c[3] > 1e-12))
    return FALSE;
  if (x)
    *x = (c[0] / c[3] + 1) / 2 * width;
  if (y)
    *y = (1 - c[1] / c[3]) / 2 * height;
  if (depth)
    *depth = (c[2] / c[3] + 1) / 2;
  return TRUE;
}

BVec3
b_camera_unproject (const BCamera *camera, int width, int height, double x, double y,
                    double depth)
{
  double aspect = aspect_of (width, height), n, f;
  double nx = width > 0 ? 2 * x / width - 1 : 0;
  double ny = height > 0 ? 1 - 2 * y / height : 0;
  double nz = 2 * depth - 1;
  double xe, ye, ze;
  BVec3 fw, r, u;

  clip_planes (camera, &n, &f);
  if (b_camera_is_ortho (camera))
    {
      ye = ny * camera->ortho_half_height;
      xe = nx * camera->ortho_half_height * aspect;
      ze = -(nz * (f - n) + (f + n)) / 2;
    }
  else
    {
      double a = (f + n) / (n - f), b = 2 * f * n / (n - f);
      double c = 1 / tan (camera->fov_y / 2);

      ze = -b / (nz + a);
      xe = nx * -ze * aspect / c;
      ye = ny * -ze / c;
    }
  b_camera_basis (camera, &fw, &r, &u);
  return b_vec3_add (b_camera_eye (camera),
                     b_vec3_add (b_vec3_add (b_vec3_scale (r, xe), b_vec3_scale (u, ye)),
                                 b_vec3_scale (fw, -ze)));
}

void
b_camera_ray (const BCamera *camera, int width, int height, double x, double y,
              BVec3 *origin, BVec3 *direction)
{
  BVec3 a = b_camera_unproject (camera, width, height, x, y, 0);
  BVec3 b = b_camera_unproject (camera, width, height, x, y, 1);

  if (origin)
    *origin = a;
  if (direction)
    *direction = b_vec3_normalize (b_vec3_sub (b, a));
}

double
b_camera_pixel_size (const BCamera *camera, int height)
{
  double h = b_camera_is_ortho (camera) ? camera->ortho_half_height
                                        : camera->distance * tan (camera->fov_y / 2);

  return 2 * h / MAX (height, 1);
}

void
b_camera_orbit (BCamera *camera, double dx, double dy)
{
  g_return_if_fail (camera != NULL);

  if (b_camera_is_ortho (camera))
    return;
  /* The figure follows the pointer: dragging right turns it to the right. */
  camera->yaw = remainder (camera->yaw - dx * ORBIT_RADIANS_PER_PIXEL, 2 * G_PI);
  camera->pitch = CLAMP (camera->pitch + dy * ORBIT_RADIANS_PER_PIXEL, -MAX_PITCH, MAX_PITCH);
}

void
b_camera_pan (BCamera *camera, int width, int height, double dx, double dy)
{
  double s = b_camera_pixel_size (camera, height);
  BVec3 r, u;

  g_return_if_fail (camera != NULL);

  b_camera_basis (camera, NULL, &r, &u);
  camera->target = b_vec3_add (camera->target,
                               b_vec3_add (b_vec3_scale (r, -dx * s), b_vec3_scale (u, dy * s)));
}

static void
set_size (BCamera *camera, double half_height)
{
  half_height = CLAMP (half_height, MIN_SIZE, MAX_SIZE);
  camera->ortho_half_height = half_height;
  camera->distance = half_height / tan (camera->fov_y / 2);
}

void
b_camera_zoom (BCamera *camera, double dy)
{
  g_return_if_fail (camera != NULL);

  if (!isfinite (dy))
    return;
  set_size (camera, camera->ortho_half_height * pow (1.01, CLAMP (dy, -1000, 1000)));
}

void
b_camera_frame_box (BCamera *camera, int width, int height, BVec3 min, BVec3 max)
{
  double aspect = aspect_of (width, height);
  BVec3 center = b_vec3_scale (b_vec3_add (min, max), 0.5);
  BVec3 f, r, u;
  double ex = 0, ey = 0, radius = 0;

  g_return_if_fail (camera != NULL);

  b_camera_basis (camera, &f, &r, &u);
  for (int i = 0; i < 8; i++)
    {
      BVec3 c = b_vec3 (i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z);
      BVec3 d = b_vec3_sub (c, center);

      ex = MAX (ex, fabs (b_vec3_dot (d, r)));
      ey = MAX (ey, fabs (b_vec3_dot (d, u)));
      radius = MAX (radius, b_vec3_length (d));
    }
  camera->target = center;
  if (b_camera_is_ortho (camera))
    {
      set_size (camera, MAX (MAX (ey, ex / aspect) * FRAME_MARGIN, 0.1));
    }
  else
    {
      /* The bounding sphere fits the narrower of the two fields of view; the size at the
       * target then follows from the distance. */
      double half_v = camera->fov_y / 2;
      double half_h = atan (tan (half_v) * aspect);
      double dist = MAX (radius, 0.1) * FRAME_MARGIN / sin (MIN (half_v, half_h));

      set_size (camera, dist * tan (half_v));
    }
}

void
b_render_mat4_to_gl (BMat4 m, float out[16])
{
  for (int col = 0; col < 4; col++)
    for (int row = 0; row < 4; row++)
      out[col * 4 + row] = (float) m.m[row][col];
}
