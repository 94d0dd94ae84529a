/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One frame: the scene packed once per build into one buffer per shape category (shared by
 * every view), then a fixed sequence of passes (background: grid and trail; ghosts, pose,
 * comparison, overlays). */
#include "config.h"

#include <math.h>
#include <string.h>

#include "renderer-private.h"

#define GIZMO_PIXELS 26.0
#define GIZMO_MARGIN 12.0

static const BColor background = { 0.222f, 0.222f, 0.226f, 1.0f };
static const BColor outline = { 0.05f, 0.05f, 0.055f, 1.0f };
static const BColor grid_line = { 0.48f, 0.48f, 0.50f, 0.55f };
static const BColor world_axis[3] = {
  { 0.86f, 0.26f, 0.30f, 0.9f },
  { 0.45f, 0.76f, 0.20f, 0.9f },
  { 0.24f, 0.48f, 0.88f, 0.9f },
};
static const BColor gizmo_axis[3] = {
  { 0.96f, 0.30f, 0.34f, 1.0f },
  { 0.48f, 0.82f, 0.20f, 1.0f },
  { 0.25f, 0.56f, 1.00f, 1.0f },
};

BColor
b_render_background_color (void)
{
  return background;
}

/* A bone's instance: the shape's basis scaled to the bone, built here once per bone. */
static void
push_bone (GArray *data, const BSceneBone *b, float style)
{
  BVec3 y = b_vec3_sub (b->tail, b->head);
  double len = b_vec3_length (y);
  BVec3 uy = len > 0 ? b_vec3_scale (y, 1 / len) : b_vec3 (0, 1, 0);
  BVec3 x = b_vec3_sub (b->roll, b_vec3_scale (uy, b_vec3_dot (b->roll, uy)));
  BVec3 z;

  x = b_vec3_length (x) > 1e-9 ? b_vec3_normalize (x) : b_vec3 (1, 0, 0);
  z = b_vec3_cross (x, uy);
  x = b_vec3_scale (x, len);
  z = b_vec3_scale (z, len);
  {
    float f[B_MESH_INSTANCE_FLOATS] = {
      (float) b->head.x, (float) b->head.y, (float) b->head.z, (float) x.x, (float) x.y,
      (float) x.z, (float) y.x, (float) y.y, (float) y.z, (float) z.x, (float) z.y, (float) z.z,
      b->color.r, b->color.g, b->color.b, b->color.a, style,
    };

    g_array_append_vals (data, f, B_MESH_INSTANCE_FLOATS);
  }
}

static void
push_line (GArray *data, BVec3 a, BVec3 b, BColor c, float width)
{
  float f[B_LINE_INSTANCE_FLOATS] = {
    (float) a.x, (float) a.y, (float) a.z, (float) b.x, (float) b.y, (float) b.z,
    c.r, c.g, c.b, c.a, width,
  };

  g_array_append_vals (data, f, B_LINE_INSTANCE_FLOATS);
}

static BBonePass
bone_pass (const BSceneBone *b)
{
  switch (b->layer)
    {
    case B_SCENE_LAYER_COMPARE:
      return B_BONE_PASS_COMPARE;
    case B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE:
    case B_SCENE_LAYER_GHOST_INBETWEEN_AFTER:
      return B_BONE_PASS_FAINT;
    case B_SCENE_LAYER_GHOST_KEY_BEFORE:
    case B_SCENE_LAYER_GHOST_KEY_AFTER:
      return B_BONE_PASS_GHOST;
    default:
      return b->color.a >= 1.0f ? B_BONE_PASS_OPAQUE : B_BONE_PASS_GHOST;
    }
}

static void
pack_free (gpointer data)
{
  BRenderPack *pack = data;

  g_array_unref (pack->bones);
  g_array_unref (pack->joints);
  g_array_unref (pack->lines);
  g_free (pack);
}

/* Bones grouped by pass, scene order kept within each; invisible ones (alpha 0) left out. */
static void
pack_bones (BRenderPack *pack, const BScene *scene)
{
  g_array_set_size (pack->bones, 0);
  for (int pass = 0; pass < B_N_BONE_PASSES; pass++)
    {
      pack->bone_counts[pass] = 0;
      for (guint i = 0; i < scene->bones->len; i++)
        {
          const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);

          if (bone_pass (b) != (BBonePass) pass || !(b->color.a > 0))
            continue;
          push_bone (pack->bones, b,
                     pass == B_BONE_PASS_COMPARE ? B_STYLE_WIRE + MIN (b->variant, 7)
                                                 : B_STYLE_SOLID);
          pack->bone_counts[pass]++;
        }
    }
}

static void
pack_joints (BRenderPack *pack, const BScene *scene)
{
  g_array_set_size (pack->joints, 0);
  for (guint i = 0; i < scene->joints->len; i++)
    {
      const BSceneJoint *j = &g_array_index (scene->joints, BSceneJoint, i);
      float f[B_JOINT_INSTANCE_FLOATS] = {
        (float) j->center.x, (float) j->center.y, (float) j->center.z, (float) j->radius,
        j->color.r, j->color.g, j->color.b, j->color.a,
      };

      g_array_append_vals (pack->joints, f, B_JOINT_INSTANCE_FLOATS);
    }
  pack->n_joints = scene->joints->len;
}

/* Where a line goes: 0 a depth-tested segment, 1 a depth-tested dot (the trail's keys), 2 a
 * segment on top, 3 a dot on top (the trail's now). Dots are the segments of length zero. */
static int
line_group (const BSceneLine *l)
{
  gboolean dot = l->a.x == l->b.x && l->a.y == l->b.y && l->a.z == l->b.z;

  return (l->on_top ? 2 : 0) + (dot ? 1 : 0);
}

/* Lines by group, scene order kept within each. */
static void
pack_lines (BRenderPack *pack, const BScene *scene)
{
  guint *counts[4] = { &pack->n_tested, &pack->n_tested_dots, &pack->n_on_top, &pack->n_dots };

  g_array_set_size (pack->lines, 0);
  for (int group = 0; group < 4; group++)
    {
      *counts[group] = 0;
      for (guint i = 0; i < scene->lines->len; i++)
        {
          const BSceneLine *l = &g_array_index (scene->lines, BSceneLine, i);

          if (line_group (l) != group)
            continue;
          push_line (pack->lines, l->a, l->b, l->color, l->width);
          (*counts[group])++;
        }
    }
}

/* The scene's instance data, packed by the first renderer that draws this build of it: the
 * scene is the same in every view, only the camera differs. The cache is a private field of
 * the scene, hence the cast. */
static const BRenderPack *
scene_pack (const BScene *scene)
{
  BScene *s = (BScene *) scene;
  BRenderPack *pack = s->render_cache;

  if (pack == NULL)
    {
      pack = g_new0 (BRenderPack, 1);
      pack->bones = g_array_new (FALSE, FALSE, sizeof (float));
      pack->joints = g_array_new (FALSE, FALSE, sizeof (float));
      pack->lines = g_array_new (FALSE, FALSE, sizeof (float));
      s->render_cache = pack;
      s->render_cache_free = pack_free;
    }
  else if (pack->serial == scene->serial)
    return pack;
  pack_bones (pack, scene);
  pack_joints (pack, scene);
  pack_lines (pack, scene);
  pack->serial = scene->serial;
  return pack;
}

/* The corner gizmo's lines, which follow the camera. */
static void
pack_gizmo (BRenderer *r, const BCamera *camera)
{
  BVec3 f, axes[3];
  int order[3] = { 0, 1, 2 };

  g_array_set_size (r->gizmo_data, 0);
  b_camera_basis (camera, &f, NULL, NULL);
  for (int k = 0; k < 3; k++)
    axes[k] = b_vec3 (k == 0, k == 1, k == 2);
  /* Axes pointing away from the viewer first, so the nearer ones cover them. */
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++)
      if (b_vec3_dot (axes[order[j]], f) > b_vec3_dot (axes[order[i]], f))
        {
          int t = order[i];

          order[i] = order[j];
          order[j] = t;
        }
  for (int i = 0; i < 3; i++)
    {
      int k = order[i];
      BVec3 tip = axes[k];

      push_line (r->gizmo_data, b_vec3 (0, 0, 0), tip, gizmo_axis[k], 2.0f);
      push_line (r->gizmo_data, tip, tip, gizmo_axis[k], 9.0f);
    }
}

/* Maps world directions to a small rose in the lower left corner (no depth needed). */
static BMat4
gizmo_matrix (const BCamera *camera, int width, int height, double scale)
{
  BVec3 f, right, up;
  double sx = GIZMO_PIXELS * scale / (width / 2.0), sy = GIZMO_PIXELS * scale / (height / 2.0);
  double cx = -1 + (GIZMO_MARGIN + GIZMO_PIXELS) * scale / (width / 2.0);
  double cy = -1 + (GIZMO_MARGIN + GIZMO_PIXELS) * scale / (height / 2.0);
  BMat4 m = b_mat4_identity ();
  BVec3 rows[3];

  b_camera_basis (camera, &f, &right, &up);
  rows[0] = b_vec3_scale (right, sx);
  rows[1] = b_vec3_scale (up, sy);
  rows[2] = b_vec3_scale (f, 0.01);
  for (int i = 0; i < 3; i++)
    {
      m.m[i][0] = rows[i].x;
      m.m[i][1] = rows[i].y;
      m.m[i][2] = rows[i].z;
    }
  m.m[0][3] = cx;
  m.m[1][3] = cy;
  return m;
}

/* Storage is reallocated only to grow (by half as much again); otherwise the data goes into
 * the storage the buffer has, so a steady frame size costs no allocation in the driver. */
static void
upload (GLuint vbo, gsize *capacity, const GArray *data)
{
  gsize bytes = (gsize) data->len * sizeof (float);

  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  if (bytes > *capacity || *capacity == 0)
    {
      *capacity = MAX (bytes + bytes / 2, 1024);
      glBufferData (GL_ARRAY_BUFFER, *capacity, NULL, GL_DYNAMIC_DRAW);
    }
  if (bytes > 0)
    glBufferSubData (GL_ARRAY_BUFFER, 0, bytes, data->data);
}

static void
uniform_color (GLint location, BColor c)
{
  glUniform4f (location, c.r, c.g, c.b, c.a);
}

static void
uniform_vec3 (GLint location, BVec3 v)
{
  glUniform3f (location, (float) v.x, (float) v.y, (float) v.z);
}

static void
draw_grid (BRenderer *r, const BCamera *camera, int width, int height,
           const BRenderOptions *options)
{
  /* The plane each view looks at squarely (the floor in perspective), as its normal and the
   * two world axes lying in it. */
  static const int planes[B_VIEW_N_VIEWS] = { 2, 0, 1, 1 };
  static const int plane_axes[3][2] = { { 2, 1 }, { 0, 2 }, { 0, 1 } };
  double aspect = width > 0 && height > 0 ? (double) width / height : 1;
  int normal = planes[camera->view], au = plane_axes[normal][0], av = plane_axes[normal][1];
  BColor line = grid_line;
  BVec3 f, right, up, axis[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double hh, target[3] = { camera->target.x, camera->target.y, camera->target.z };

  b_camera_basis (camera, &f, &right, &up);
  hh = b_camera_is_ortho (camera) ? camera->ortho_half_height : tan (camera->fov_y / 2);
  if (!options->grid)
    line.a = 0;

  glUseProgram (r->grid.program);
  uniform_vec3 (r->grid.eye, b_camera_eye (camera));
  uniform_vec3 (r->grid.forward, f);
  uniform_vec3 (r->grid.right, right);
  uniform_vec3 (r->grid.up, up);
  glUniform2f (r->grid.half, (float) (hh * aspect), (float) hh);
  glUniform1i (r->grid.ortho, b_camera_is_ortho (camera));
  uniform_vec3 (r->grid.normal, axis[normal]);
  uniform_vec3 (r->grid.axis_u, axis[au]);
  uniform_vec3 (r->grid.axis_v, axis[av]);
  glUniform2f (r->grid.center, (float) target[au], (float) target[av]);
  glUniform1f (r->grid.fade_distance, (float) (camera->distance * 5));
  uniform_color (r->grid.line_color, line);
  uniform_color (r->grid.axis_u_color, world_axis[au]);
  uniform_color (r->grid.axis_v_color, world_axis[av]);
  glUniform1i (r->grid.axes, options->world_axes);
  glUniform1f (r->grid.pixel_scale, (float) options->pixel_scale);
  glBindVertexArray (r->grid_vao);
  glDrawArrays (GL_TRIANGLES, 0, 3);
}

/* The grid as the last draw had it: the cache is made only for a grid drawn twice in a row
 * (not for the first frame, nor while the camera moves). */
static gboolean
same_grid (const BRenderer *r, const BCamera *c, int width, int height, const BRenderOptions *o)
{
  const BCamera *g = &r->grid_camera;

  /* Field by field: struct padding must not count as a change. */
  return r->grid_seen && r->grid_seen_width == width && r->grid_seen_height == height
         && g->view == c->view && g->target.x == c->target.x && g->target.y == c->target.y
         && g->target.z == c->target.z && g->yaw == c->yaw && g->pitch == c->pitch
         && g->distance == c->distance && g->ortho_half_height == c->ortho_half_height
         && g->fov_y == c->fov_y && !r->grid_options.grid == !o->grid
         && !r->grid_options.world_axes == !o->world_axes
         && r->grid_options.pixel_scale == o->pixel_scale;
}

/* The view's camera and options as a ghost pass needs them. */
typedef struct
{
  const float *vp;
  BVec3 eye, view_dir;
  gboolean ortho;
} BViewUniforms;

/* The ghosts, blended, without depth writes: the pose drawn next covers them. Faint
 * in-betweens first, then the key ghosts over them, in one draw: both come as flat-lit faces of
 * the indexed octahedron (the ghost program), so their many blended pixels cost only a blend;
 * the mesh program's lighting and outline per pixel made the key ghosts the most expensive part
 * of a frame under llvmpipe. Depth-tested against the background's (the trail's): a ghost
 * behind the trail leaves it as it is, one in front tints it. */
static void
draw_ghosts (BRenderer *r, GLuint vbo, guint count, const BViewUniforms *u)
{
  if (count == 0)
    return;
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LEQUAL);
  glEnable (GL_CULL_FACE);
  glCullFace (GL_BACK);
  glUseProgram (r->ghost.program);
  glUniformMatrix4fv (r->ghost.view_proj, 1, GL_FALSE, u->vp);
  uniform_vec3 (r->ghost.eye, u->eye);
  uniform_vec3 (r->ghost.view_dir, u->view_dir);
  glUniform1i (r->ghost.ortho, u->ortho);
  glBindVertexArray (r->bone_vao);
  b_renderer_mesh_pointers (vbo, 0);
  glDrawElementsInstanced (GL_TRIANGLES, B_SHAPE_INDICES, GL_UNSIGNED_SHORT, NULL, count);
}

static void
set_line_uniforms (BRenderer *r, const float *view_proj, int width, int height, double scale)
{
  glUseProgram (r->line.program);
  glUniformMatrix4fv (r->line.view_proj, 1, GL_FALSE, view_proj);
  glUniform2f (r->line.viewport, (float) width, (float) height);
  glUniform1f (r->line.pixel_scale, (float) scale);
  glBindVertexArray (r->line_vao);
}

static void
set_dot_uniforms (BRenderer *r, const float *view_proj, double scale)
{
  glUseProgram (r->dot.program);
  glUniformMatrix4fv (r->dot.view_proj, 1, GL_FALSE, view_proj);
  glUniform1f (r->dot.pixel_scale, (float) scale);
  glBindVertexArray (r->dot_vao);
}

/* What a view is drawn with, for the background. */
typedef struct
{
  const BCamera *camera;
  int width, height;
  const BRenderOptions *options;
  const float *vp;
  const BMat4 *view_proj;
  double scale;
} BViewFrame;

/* A rectangle of window pixels, GL's way up (origin at the lower left). */
typedef struct
{
  double x0, y0, x1, y1;
} BPixelRect;

/* The depth-tested dots (the trail's keys) among the pack's lines; NULL when there are none. */
static const float *
tested_dots (const BRenderPack *pack)
{
  return pack->n_tested_dots > 0
           ? (const float *) pack->lines->data + pack->n_tested * B_LINE_INSTANCE_FLOATS
           : NULL;
}

/* Grows rect by the pixels line f (B_LINE_INSTANCE_FLOATS) can touch in the view: its two ends
 * and the reach of its antialiased quad or dot around them. FALSE for an end behind the eye
 * (whose segment the line shader clips: the caller takes the whole view). */
static gboolean
grow_by_line (BPixelRect *rect, const float *f, const BViewFrame *v)
{
  double pad = 0.5 * f[10] * v->scale + 2;

  for (int end = 0; end < 2; end++)
    {
      const float *p = f + 3 * end;
      double clip[4], x, y;

      for (int row = 0; row < 4; row++)
        clip[row] = v->view_proj->m[row][0] * p[0] + v->view_proj->m[row][1] * p[1]
                    + v->view_proj->m[row][2] * p[2] + v->view_proj->m[row][3];
      if (!(clip[3] > 1e-5))
        return FALSE;
      x = (clip[0] / clip[3] + 1) * 0.5 * v->width;
      y = (clip[1] / clip[3] + 1) * 0.5 * v->height;
      rect->x0 = MIN (rect->x0, x - pad);
      rect->y0 = MIN (rect->y0, y - pad);
      rect->x1 = MAX (rect->x1, x + pad);
      rect->y1 = MAX (rect->y1, y + pad);
    }
  return TRUE;
}

static BPixelRect
empty_rect (void)
{
  return (BPixelRect){ G_MAXDOUBLE, G_MAXDOUBLE, -G_MAXDOUBLE, -G_MAXDOUBLE };
}

static gboolean
rects_meet (const BPixelRect *a, const BPixelRect *b)
{
  return a->x0 < b->x1 && b->x0 < a->x1 && a->y0 < b->y1 && b->y0 < a->y1;
}

/* Grows rect by the lines of `now` (n of them) that are not in `kept`, and by those of `kept`
 * that are not in `now`, leaving out what the two begin and end with alike: moving the trail's
 * boundary between before and after changes a segment or two. Adds their number to *changed.
 * FALSE as grow_by_line. */
static gboolean
grow_by_changes (BPixelRect *rect, const GArray *kept, const float *now, guint n,
                 const BViewFrame *v, guint *changed)
{
  const gsize size = B_LINE_INSTANCE_FLOATS * sizeof (float);
  const float *old = (const float *) kept->data;
  guint n_old = kept->len / B_LINE_INSTANCE_FLOATS, head = 0, tail = 0;

  while (head < n_old && head < n
         && memcmp (old + head * B_LINE_INSTANCE_FLOATS, now + head * B_LINE_INSTANCE_FLOATS,
                    size)
              == 0)
    head++;
  while (tail < n_old - head && tail < n - head
         && memcmp (old + (n_old - 1 - tail) * B_LINE_INSTANCE_FLOATS,
                    now + (n - 1 - tail) * B_LINE_INSTANCE_FLOATS, size)
              == 0)
    tail++;
  *changed += (n_old - tail - head) + (n - tail - head);
  for (guint i = head; i < n_old - tail; i++)
    if (!grow_by_line (rect, old + i * B_LINE_INSTANCE_FLOATS, v))
      return FALSE;
  for (guint i = head; i < n - tail; i++)
    if (!grow_by_line (rect, now + i * B_LINE_INSTANCE_FLOATS, v))
      return FALSE;
  return TRUE;
}

/* Appends to r->view_staged the n lines at `lines` that reach into clip (all of them without
 * one), in their order; returns how many. */
static guint
stage_lines (BRenderer *r, const float *lines, guint n, const BPixelRect *clip,
             const BViewFrame *v)
{
  guint staged = 0;

  for (guint i = 0; i < n; i++)
    {
      const float *f = lines + i * B_LINE_INSTANCE_FLOATS;
      BPixelRect own = empty_rect ();

      if (clip != NULL && grow_by_line (&own, f, v) && !rects_meet (&own, clip))
        continue;
      g_array_append_vals (r->view_staged, f, B_LINE_INSTANCE_FLOATS);
      staged++;
    }
  return staged;
}

/* Copies the buffers of one framebuffer to another of the same size (within the scissor when
 * it is on). */
static void
copy_buffers (GLuint from, GLuint to, int width, int height, GLbitfield buffers)
{
  glBindFramebuffer (GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer (GL_DRAW_FRAMEBUFFER, to);
  glBlitFramebuffer (0, 0, width, height, 0, 0, width, height, buffers, GL_NEAREST);
}

/* The background into the bound framebuffer, colour and depth (within the scissor when clip is
 * given, which it is set to): the grid (copied from the grid's cache when from_grid), then the
 * depth-tested lines (r->view_lines, this view's trail) and dots (the trail's keys) blended over
 * it, writing their depth where they cover at least half a pixel (line.frag.glsl), so that
 * their antialiased edge does not hide a bone behind it. With clip, only the lines and dots
 * reaching into it are drawn: the others leave its pixels alone. */
static void
draw_background (BRenderer *r, const BViewFrame *v, const BRenderPack *pack,
                 const BPixelRect *clip, gboolean from_grid)
{
  const float *dots = tested_dots (pack);
  guint n_lines, n_dots;

  glDisable (GL_CULL_FACE);
  glDisable (GL_DEPTH_TEST);
  glColorMask (GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask (GL_TRUE);
  if (from_grid)
    {
      GLint target = 0, read = 0;

      /* the grid as kept (the copy keeps to the scissor) */
      glGetIntegerv (GL_DRAW_FRAMEBUFFER_BINDING, &target);
      glGetIntegerv (GL_READ_FRAMEBUFFER_BINDING, &read);
      glClear (GL_DEPTH_BUFFER_BIT);
      copy_buffers (r->grid_fbo, (GLuint) target, v->width, v->height, GL_COLOR_BUFFER_BIT);
      glBindFramebuffer (GL_READ_FRAMEBUFFER, (GLuint) read);
      glDepthMask (GL_FALSE);
    }
  else
    {
      glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glDepthMask (GL_FALSE);
      if (v->options->grid || v->options->world_axes)
        draw_grid (r, v->camera, v->width, v->height, v->options);
    }
  r->bg_drawn_pixels = (guint) (v->width * v->height);

  g_array_set_size (r->view_staged, 0);
  n_lines = stage_lines (r, (const float *) r->view_lines->data,
                         r->view_lines->len / B_LINE_INSTANCE_FLOATS, clip, v);
  n_dots = stage_lines (r, dots, pack->n_tested_dots, clip, v);
  if (n_lines + n_dots == 0)
    return;
  upload (r->view_line_vbo, &r->view_line_capacity, r->view_staged);
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LEQUAL);
  glDepthMask (GL_TRUE);
  if (n_lines > 0)
    {
      set_line_uniforms (r, v->vp, v->width, v->height, v->scale);
      b_renderer_line_pointers (r->view_line_vbo, 0);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, n_lines);
    }
  if (n_dots > 0)
    {
      set_dot_uniforms (r, v->vp, v->scale);
      b_renderer_dot_pointers (r->view_line_vbo, n_lines);
      glEnable (GL_PROGRAM_POINT_SIZE);
      glDrawArrays (GL_POINTS, 0, n_dots);
      glDisable (GL_PROGRAM_POINT_SIZE);
    }
  glColorMask (GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask (GL_FALSE);
  glDisable (GL_DEPTH_TEST);
}

/* The rectangle (x, y, width, height) of the kept background that r->view_lines and the pack's
 * dots change, around the lines that differ, and their number (old and new); FALSE when it has
 * no bounds (a line's end behind the eye). */
static gboolean
background_changes (BRenderer *r, const BViewFrame *v, const BRenderPack *pack, int rect_out[4],
                    guint *changed)
{
  const float *dots = tested_dots (pack);
  BPixelRect rect = empty_rect ();
  int x0, y0, x1, y1;

  *changed = 0;
  if (!grow_by_changes (&rect, r->bg_lines, (const float *) r->view_lines->data,
                        r->view_lines->len / B_LINE_INSTANCE_FLOATS, v, changed)
      || !grow_by_changes (&rect, r->bg_dots, dots, pack->n_tested_dots, v, changed))
    return FALSE;
  x0 = (int) floor (MAX (rect.x0, 0));
  y0 = (int) floor (MAX (rect.y0, 0));
  x1 = (int) ceil (MIN (rect.x1, v->width));
  y1 = (int) ceil (MIN (rect.y1, v->height));
  rect_out[0] = x0;
  rect_out[1] = y0;
  rect_out[2] = MAX (x1 - x0, 0);
  rect_out[3] = MAX (y1 - y0, 0);
  return TRUE;
}

/* Draws that rectangle of the kept background (bound) again. */
static void
background_repair (BRenderer *r, const BViewFrame *v, const BRenderPack *pack, const int rect[4])
{
  BPixelRect clip = { rect[0], rect[1], rect[0] + rect[2], rect[1] + rect[3] };

  r->bg_drawn_pixels = (guint) (rect[2] * rect[3]);
  if (rect[2] <= 0 || rect[3] <= 0)
    return;
  glEnable (GL_SCISSOR_TEST);
  glScissor (rect[0], rect[1], rect[2], rect[3]);
  draw_background (r, v, pack, &clip, TRUE);
  glDisable (GL_SCISSOR_TEST);
  r->bg_drawn_pixels = (guint) (rect[2] * rect[3]);
}

/* Grows rect by the pixels bone instance f (B_MESH_INSTANCE_FLOATS) can cover in the view: the
 * six corners of its octahedron. FALSE for a corner behind the eye. */
static gboolean
grow_by_bone (BPixelRect *rect, const float *f, const BViewFrame *v)
{
  static const float corners[6][3] = {
    { 0, 0, 0 }, { 0, 1, 0 }, { 0.1f, 0.1f, 0.1f }, { 0.1f, 0.1f, -0.1f }, { -0.1f, 0.1f, -0.1f },
    { -0.1f, 0.1f, 0.1f },
  };

  for (int c = 0; c < 6; c++)
    {
      float p[B_LINE_INSTANCE_FLOATS] = { 0 };

      for (int k = 0; k < 3; k++)
        p[k] = p[3 + k] = f[k] + f[3 + k] * corners[c][0] + f[6 + k] * corners[c][1]
                          + f[9 + k] * corners[c][2];
      /* a point of width 0: two pixels around it, as a line's end has */
      if (!grow_by_line (rect, p, v))
        return FALSE;
    }
  return TRUE;
}

/* Draws again the rectangle rect (x, y, width, height) of the ghost layer (bound, valid), after
 * the same rectangle of the background changed: the background's pixels there, then the ghosts
 * that reach into it, in their order. */
static void
layer_repair (BRenderer *r, const BViewFrame *v, const BRenderPack *pack, guint n_ghosts,
              const BViewUniforms *u, const int rect[4])
{
  BPixelRect clip = { rect[0], rect[1], rect[0] + rect[2], rect[1] + rect[3] };
  guint n = 0;

  if (rect[2] <= 0 || rect[3] <= 0)
    return;
  glEnable (GL_SCISSOR_TEST);
  glScissor (rect[0], rect[1], rect[2], rect[3]);
  copy_buffers (r->bg_fbo, r->layer_fbo, v->width, v->height, GL_COLOR_BUFFER_BIT);
  g_array_set_size (r->view_bones, 0);
  for (guint i = 0; i < n_ghosts; i++)
    {
      const float *f = (const float *) pack->bones->data + i * B_MESH_INSTANCE_FLOATS;
      BPixelRect own = empty_rect ();

      if (grow_by_bone (&own, f, v) && !rects_meet (&own, &clip))
        continue;
      g_array_append_vals (r->view_bones, f, B_MESH_INSTANCE_FLOATS);
      n++;
    }
  if (n > 0)
    {
      upload (r->view_bone_vbo, &r->view_bone_capacity, r->view_bones);
      draw_ghosts (r, r->view_bone_vbo, n, u);
    }
  glDisable (GL_SCISSOR_TEST);
}

/* The internal format of the depth renderbuffer of the bound draw framebuffer (0 when it has
 * none, or is the window's own). */
static GLenum
target_depth_format (GLint target)
{
  GLint type = GL_NONE, name = 0, format = 0, bound = 0;

  if (target == 0)
    return 0;
  glGetFramebufferAttachmentParameteriv (GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                         GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type != GL_RENDERBUFFER)
    return 0;
  glGetFramebufferAttachmentParameteriv (GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                         GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
  glGetIntegerv (GL_RENDERBUFFER_BINDING, &bound);
  glBindRenderbuffer (GL_RENDERBUFFER, (GLuint) name);
  glGetRenderbufferParameteriv (GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &format);
  glBindRenderbuffer (GL_RENDERBUFFER, (GLuint) bound);
  return (GLenum) format;
}

static GLenum
depth_attachment (GLenum format)
{
  return format == GL_DEPTH24_STENCIL8 || format == GL_DEPTH32F_STENCIL8
             ? GL_DEPTH_STENCIL_ATTACHMENT
             : GL_DEPTH_ATTACHMENT;
}

/* Makes fbo a colour target of width x height (a texture, created or resized as needed), with
 * depth (the renderbuffer *depth, in the format given, made here when *depth is 0 and the
 * size or format changed) unless depth is NULL, and binds it for drawing; FALSE when the driver
 * cannot complete it. */
static gboolean
bind_texture_target (GLuint *fbo, GLuint *texture, int *cur_width, int *cur_height, int width,
                     int height, GLuint *depth, GLenum depth_format, GLenum *cur_depth_format)
{
  gboolean resized = *cur_width != width || *cur_height != height;

  if (*fbo == 0)
    {
      glGenFramebuffers (1, fbo);
      glGenTextures (1, texture);
    }
  glBindFramebuffer (GL_DRAW_FRAMEBUFFER, *fbo);
  if (resized)
    {
      glBindTexture (GL_TEXTURE_2D, *texture);
      glTexImage2D (GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
      glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glBindTexture (GL_TEXTURE_2D, 0);
      glFramebufferTexture2D (GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, *texture,
                              0);
      *cur_width = width;
      *cur_height = height;
    }
  if (depth != NULL && cur_depth_format != NULL && (resized || *cur_depth_format != depth_format))
    {
      if (*depth == 0)
        glGenRenderbuffers (1, depth);
      glBindRenderbuffer (GL_RENDERBUFFER, *depth);
      glRenderbufferStorage (GL_RENDERBUFFER, depth_format, width, height);
      glBindRenderbuffer (GL_RENDERBUFFER, 0);
      /* a format with stencil or without may have been attached at the other point */
      glFramebufferRenderbuffer (GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                 0);
      glFramebufferRenderbuffer (GL_DRAW_FRAMEBUFFER, depth_attachment (depth_format),
                                 GL_RENDERBUFFER, *depth);
      *cur_depth_format = depth_format;
    }
  return glCheckFramebufferStatus (GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

/* Whether kept holds the n floats at now (an empty array's data may be NULL, which memcmp must
 * not be given). */
static gboolean
same_floats (const GArray *kept, const float *now, guint n)
{
  return kept->len == n && (n == 0 || memcmp (kept->data, now, n * sizeof (float)) == 0);
}

static void
keep_background_lines (BRenderer *r, const BRenderPack *pack)
{
  g_array_set_size (r->bg_lines, 0);
  g_array_append_vals (r->bg_lines, r->view_lines->data, r->view_lines->len);
  g_array_set_size (r->bg_dots, 0);
  g_array_append_vals (r->bg_dots, tested_dots (pack),
                       pack->n_tested_dots * B_LINE_INSTANCE_FLOATS);
}

/* Fills the bound framebuffer's colour and depth with what lies under the pose (background,
 * ghosts) from the two caches. The background is kept once a second frame has the same camera
 * and options (not while the camera moves), and drawn again where its lines changed; the ghosts
 * are drawn into their layer whenever they change. FALSE when the grid is new (recorded for the
 * next frame), or the target multisampled or without a depth renderbuffer (a blit cannot write
 * it): the caller then draws it all itself. */
static gboolean
under_pose_from_cache (BRenderer *r, const BViewFrame *v, const BRenderPack *pack,
                       guint n_ghosts, const BViewUniforms *u)
{
  GLint target = 0, read = 0, sample_buffers = 0;
  gsize ghost_bytes = (gsize) n_ghosts * B_MESH_INSTANCE_FLOATS * sizeof (float);
  GLenum depth_format;
  gboolean ok = TRUE, layer_stale = FALSE;
  int repaired[4] = { 0 };

  glGetIntegerv (GL_SAMPLE_BUFFERS, &sample_buffers);
  if (sample_buffers > 0)
    return FALSE;
  if (!same_grid (r, v->camera, v->width, v->height, v->options))
    {
      r->grid_seen = TRUE;
      r->grid_seen_width = v->width;
      r->grid_seen_height = v->height;
      r->grid_camera = *v->camera;
      r->grid_options = *v->options;
      r->grid_valid = r->bg_valid = r->layer_valid = FALSE;
      g_array_set_size (r->layer_ghosts, 0);
      g_array_append_vals (r->layer_ghosts, pack->bones->data, n_ghosts * B_MESH_INSTANCE_FLOATS);
      return FALSE;
    }
  glGetIntegerv (GL_DRAW_FRAMEBUFFER_BINDING, &target);
  glGetIntegerv (GL_READ_FRAMEBUFFER_BINDING, &read);
  depth_format = target_depth_format (target);
  if (depth_format == 0)
    return FALSE;
  r->bg_drawn_pixels = 0;

  if (!r->bg_valid || r->bg_depth_format != depth_format)
    {
      r->layer_valid = FALSE;
      if (!r->grid_valid)
        {
          r->grid_valid = bind_texture_target (&r->grid_fbo, &r->grid_texture, &r->grid_width,
                                               &r->grid_height, v->width, v->height, NULL, 0,
                                               NULL);
          if (r->grid_valid)
            {
              glClear (GL_COLOR_BUFFER_BIT);
              if (v->options->grid || v->options->world_axes)
                draw_grid (r, v->camera, v->width, v->height, v->options);
            }
        }
      r->bg_valid = r->grid_valid
                    && bind_texture_target (&r->bg_fbo, &r->bg_texture, &r->bg_width,
                                            &r->bg_height, v->width, v->height, &r->bg_depth,
                                            depth_format, &r->bg_depth_format);
      if (r->bg_valid)
        {
          draw_background (r, v, pack, NULL, TRUE);
          keep_background_lines (r, pack);
          r->bg_stale = FALSE;
        }
    }
  else if (!same_floats (r->bg_lines, (const float *) r->view_lines->data, r->view_lines->len)
           || !same_floats (r->bg_dots, tested_dots (pack),
                            pack->n_tested_dots * B_LINE_INSTANCE_FLOATS))
    {
      guint changed;

      if (!background_changes (r, v, pack, repaired, &changed) || changed > 16
          || (gint64) repaired[2] * repaired[3] > (gint64) v->width * v->height / 4)
        {
          /* Much of it changed (the time jumped, as a click on the timeline makes it, where
           * playing moves the trail's boundary a segment or two): this frame is drawn directly,
           * one drawing where the caches would take three that wait for one another. The
           * lines are kept, not their pixels: the next frame that changes little from these
           * draws the background whole again. */
          r->bg_stale = TRUE;
          r->layer_valid = FALSE;
          keep_background_lines (r, pack);
          glBindFramebuffer (GL_READ_FRAMEBUFFER, read);
          return FALSE;
        }
      glBindFramebuffer (GL_DRAW_FRAMEBUFFER, r->bg_fbo);
      if (r->bg_stale)
        {
          draw_background (r, v, pack, NULL, TRUE);
          r->bg_stale = r->layer_valid = FALSE;
        }
      else
        {
          background_repair (r, v, pack, repaired);
          layer_stale = TRUE;
        }
      keep_background_lines (r, pack);
    }
  else if (r->bg_stale)
    {
      /* the lines of the frame drawn directly, again */
      glBindFramebuffer (GL_DRAW_FRAMEBUFFER, r->bg_fbo);
      draw_background (r, v, pack, NULL, TRUE);
      r->bg_stale = r->layer_valid = FALSE;
    }

  if (!r->bg_valid)
    ok = FALSE;
  else if (n_ghosts == 0)
    {
      if (layer_stale)
        r->layer_valid = FALSE;
      copy_buffers (r->bg_fbo, target, v->width, v->height,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
  else
    {
      /* New ghosts go straight into the layer: copying it out costs next to nothing (a frame
       * of playback at 60 Hz shows each key's ghosts twice). */
      if (r->layer_ghosts->len * sizeof (float) != ghost_bytes
          || memcmp (r->layer_ghosts->data, pack->bones->data, ghost_bytes) != 0)
        {
          g_array_set_size (r->layer_ghosts, 0);
          g_array_append_vals (r->layer_ghosts, pack->bones->data,
                               n_ghosts * B_MESH_INSTANCE_FLOATS);
          r->layer_valid = FALSE;
        }
      else if (r->layer_valid && layer_stale)
        {
          /* the same ghosts over a background changed in a rectangle */
          glBindFramebuffer (GL_DRAW_FRAMEBUFFER, r->layer_fbo);
          layer_repair (r, v, pack, n_ghosts, u, repaired);
        }
      if (!r->layer_valid)
        {
          /* the background's depth, attached: the ghosts are tested against it */
          r->layer_valid = bind_texture_target (&r->layer_fbo, &r->layer_texture,
                                                &r->layer_width, &r->layer_height, v->width,
                                                v->height, NULL, 0, NULL);
          if (r->layer_valid)
            {
              glFramebufferRenderbuffer (GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT,
                                         GL_RENDERBUFFER, 0);
              glFramebufferRenderbuffer (GL_DRAW_FRAMEBUFFER,
                                         depth_attachment (r->bg_depth_format), GL_RENDERBUFFER,
                                         r->bg_depth);
              r->layer_valid = glCheckFramebufferStatus (GL_DRAW_FRAMEBUFFER)
                               == GL_FRAMEBUFFER_COMPLETE;
            }
          if (r->layer_valid)
            {
              copy_buffers (r->bg_fbo, r->layer_fbo, v->width, v->height, GL_COLOR_BUFFER_BIT);
              draw_ghosts (r, r->bone_vbo, n_ghosts, u);
            }
        }
      if (r->layer_valid)
        {
          copy_buffers (r->layer_fbo, target, v->width, v->height, GL_COLOR_BUFFER_BIT);
          copy_buffers (r->bg_fbo, target, v->width, v->height, GL_DEPTH_BUFFER_BIT);
        }
      else
        ok = FALSE;
    }
  glBindFramebuffer (GL_DRAW_FRAMEBUFFER, target);
  glBindFramebuffer (GL_READ_FRAMEBUFFER, read);
  return ok;
}

/* The same without the caches (but the grid's, when it is kept for this view and the target
 * can take a copy). */
static void
draw_under_pose (BRenderer *r, const BViewFrame *v, const BRenderPack *pack, guint n_ghosts,
                 const BViewUniforms *u)
{
  GLint sample_buffers = 0;

  glGetIntegerv (GL_SAMPLE_BUFFERS, &sample_buffers);
  draw_background (r, v, pack, NULL, r->grid_valid && sample_buffers == 0);
  draw_ghosts (r, r->bone_vbo, n_ghosts, u);
}

/* Every pointer change happens right after binding its own vertex array: a stray one would
 * rewire whichever array happened to be bound. */
static void
draw_bones (BRenderer *r, guint first, guint count)
{
  if (count == 0)
    return;
  glUseProgram (r->mesh.program);
  glBindVertexArray (r->bone_vao);
  b_renderer_mesh_pointers (r->bone_vbo, first);
  glDrawElementsInstanced (GL_TRIANGLES, B_SHAPE_INDICES, GL_UNSIGNED_SHORT, NULL, count);
}

void
b_renderer_draw (BRenderer *r, const BCamera *camera, int width, int height,
                 const BScene *scene, const BRenderOptions *options)
{
  BRenderOptions defaults;
  float vp[16], gvp[16];
  BMat4 view_proj;
  BViewUniforms u;
  BViewFrame frame;
  const BRenderPack *pack;
  guint n_ghosts;
  const guint *passes;
  guint n_gizmo;
  double scale;
  BVec3 f, eye;
  gboolean ortho;

  g_return_if_fail (r != NULL && camera != NULL && scene != NULL);

  if (options == NULL)
    {
      b_render_options_init (&defaults);
      options = &defaults;
    }
  scale = options->pixel_scale > 0 ? options->pixel_scale : 1;
  view_proj = b_camera_view_projection (camera, width, height);
  b_render_mat4_to_gl (view_proj, vp);
  b_render_mat4_to_gl (gizmo_matrix (camera, width, height, scale), gvp);
  b_camera_basis (camera, &f, NULL, NULL);
  eye = b_camera_eye (camera);
  ortho = b_camera_is_ortho (camera);

  /* Packed once per scene build, uploaded once per build into this context's buffers: a
   * camera move redraws from what is there. */
  pack = scene_pack (scene);
  passes = pack->bone_counts;
  n_ghosts = passes[B_BONE_PASS_FAINT] + passes[B_BONE_PASS_GHOST];
  if (r->uploaded_serial != pack->serial)
    {
      upload (r->bone_vbo, &r->bone_capacity, pack->bones);
      upload (r->joint_vbo, &r->joint_capacity, pack->joints);
      upload (r->line_vbo, &r->line_capacity, pack->lines);
      r->uploaded_serial = pack->serial;
    }
  n_gizmo = 0;
  if (options->gizmo)
    {
      pack_gizmo (r, camera);
      upload (r->gizmo_vbo, &r->gizmo_capacity, r->gizmo_data);
      n_gizmo = r->gizmo_data->len / B_LINE_INSTANCE_FLOATS;
    }

  glViewport (0, 0, width, height);
  glDisable (GL_SCISSOR_TEST);
  glClearColor (background.r, background.g, background.b, 1);
  glClearDepth (1);
  glDepthMask (GL_TRUE);
  glColorMask (GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable (GL_BLEND);
  /* Straight alpha for colour, and alpha kept at 1 so the toolkit does not see through. */
  glBlendFuncSeparate (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable (GL_DEPTH_TEST);

  /* 1. under everything: the background (grid, and the trail simplified in this view's pixels,
   * with its depth) and the ghosts, writing no depth */
  u.vp = vp;
  u.eye = eye;
  u.view_dir = b_vec3_scale (f, -1);
  u.ortho = ortho;
  frame = (BViewFrame){ camera, width, height, options, vp, &view_proj, scale };
  b_renderer_simplify_lines (r, (const float *) pack->lines->data, pack->n_tested, &view_proj,
                             width, height);
  glDepthMask (GL_FALSE);
  if (!under_pose_from_cache (r, &frame, pack, n_ghosts, &u))
    draw_under_pose (r, &frame, pack, n_ghosts, &u);
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LEQUAL);
  glEnable (GL_CULL_FACE);
  glCullFace (GL_BACK);

  glUseProgram (r->mesh.program);
  glUniformMatrix4fv (r->mesh.view_proj, 1, GL_FALSE, vp);
  uniform_vec3 (r->mesh.eye, eye);
  uniform_vec3 (r->mesh.view_dir, b_vec3_scale (f, -1));
  glUniform1i (r->mesh.ortho, ortho);
  uniform_color (r->mesh.outline, outline);
  glUniform1f (r->mesh.pixel_scale, (float) scale);

  /* 2. the pose: joints and bones */
  glEnable (GL_DEPTH_TEST);
  glDepthMask (GL_TRUE);
  draw_bones (r, passes[B_BONE_PASS_FAINT] + passes[B_BONE_PASS_GHOST],
              passes[B_BONE_PASS_OPAQUE]);
  if (pack->n_joints > 0)
    {
      BVec3 right, up;

      b_camera_basis (camera, NULL, &right, &up);
      glDisable (GL_CULL_FACE);
      glUseProgram (r->joint.program);
      glUniformMatrix4fv (r->joint.view_proj, 1, GL_FALSE, vp);
      uniform_vec3 (r->joint.eye, eye);
      uniform_vec3 (r->joint.up, up);
      uniform_vec3 (r->joint.right, right);
      uniform_vec3 (r->joint.view_dir, b_vec3_scale (f, -1));
      glUniform1i (r->joint.ortho, ortho);
      uniform_color (r->joint.outline, outline);
      glBindVertexArray (r->joint_vao);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, pack->n_joints);
      glEnable (GL_CULL_FACE);
    }

  /* 3. comparison wires, without depth writes */
  glDepthMask (GL_FALSE);
  draw_bones (r,
              passes[B_BONE_PASS_FAINT] + passes[B_BONE_PASS_GHOST] + passes[B_BONE_PASS_OPAQUE],
              passes[B_BONE_PASS_COMPARE]);
  glDisable (GL_CULL_FACE);

  /* 4. on top: the trail's now, the selection's axes and gimbal rings over it; then the corner
   * gizmo */
  glDisable (GL_DEPTH_TEST);
  if (pack->n_dots > 0)
    {
      set_dot_uniforms (r, vp, scale);
      b_renderer_dot_pointers (r->line_vbo,
                               pack->n_tested + pack->n_tested_dots + pack->n_on_top);
      glEnable (GL_PROGRAM_POINT_SIZE);
      glDrawArrays (GL_POINTS, 0, pack->n_dots);
      glDisable (GL_PROGRAM_POINT_SIZE);
    }
  if (pack->n_on_top > 0)
    {
      /* After the dots: the selection's rings cover the trail's now where they cross. */
      set_line_uniforms (r, vp, width, height, scale);
      b_renderer_line_pointers (r->line_vbo, pack->n_tested + pack->n_tested_dots);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, pack->n_on_top);
    }
  if (n_gizmo > 0)
    {
      set_line_uniforms (r, gvp, width, height, scale);
      b_renderer_line_pointers (r->gizmo_vbo, 0);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, n_gizmo);
    }

  glDepthMask (GL_TRUE);
  glDisable (GL_BLEND);
  glBlendFunc (GL_ONE, GL_ZERO);
  glDepthFunc (GL_LESS);
  glBindVertexArray (0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
  glUseProgram (0);
}
