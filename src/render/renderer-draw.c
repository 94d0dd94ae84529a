/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One frame: the scene packed once per build into one buffer per shape category (shared by
 * every view), then a fixed sequence of passes: what lies under the pose (background: grid and
 * trail; ghosts; renderer-under-pose.c keeps it per view), the pose, comparison, overlays. */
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

void
b_renderer_upload (GLuint vbo, gsize *capacity, const GArray *data)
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

void
b_renderer_draw_grid (BRenderer *r, const BViewFrame *v)
{
  const BCamera *camera = v->camera;
  const BRenderOptions *options = v->options;
  int width = v->width, height = v->height;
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

/* The ghosts, blended, without depth writes: the pose drawn next covers them. Faint
 * in-betweens first, then the key ghosts over them, in one draw: both come as flat-lit faces of
 * the indexed octahedron (the ghost program), so their many blended pixels cost only a blend;
 * the mesh program's lighting and outline per pixel made the key ghosts the most expensive part
 * of a frame under llvmpipe. Depth-tested against the background's (the trail's): a ghost
 * behind the trail leaves it as it is, one in front tints it. */
void
b_renderer_draw_ghosts (BRenderer *r, GLuint vbo, guint count, const BViewFrame *v)
{
  if (count == 0)
    return;
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LEQUAL);
  glEnable (GL_CULL_FACE);
  glCullFace (GL_BACK);
  glUseProgram (r->ghost.program);
  glUniformMatrix4fv (r->ghost.view_proj, 1, GL_FALSE, v->vp);
  uniform_vec3 (r->ghost.eye, v->eye);
  uniform_vec3 (r->ghost.view_dir, v->view_dir);
  glUniform1i (r->ghost.ortho, v->ortho);
  glBindVertexArray (r->bone_vao);
  b_renderer_mesh_pointers (vbo, 0);
  glDrawElementsInstanced (GL_TRIANGLES, B_SHAPE_INDICES, GL_UNSIGNED_SHORT, NULL, count);
}

void
b_renderer_line_uniforms (BRenderer *r, const float *view_proj, int width, int height, double scale)
{
  glUseProgram (r->line.program);
  glUniformMatrix4fv (r->line.view_proj, 1, GL_FALSE, view_proj);
  glUniform2f (r->line.viewport, (float) width, (float) height);
  glUniform1f (r->line.pixel_scale, (float) scale);
  glBindVertexArray (r->line_vao);
}

void
b_renderer_dot_uniforms (BRenderer *r, const float *view_proj, double scale)
{
  glUseProgram (r->dot.program);
  glUniformMatrix4fv (r->dot.view_proj, 1, GL_FALSE, view_proj);
  glUniform1f (r->dot.pixel_scale, (float) scale);
  glBindVertexArray (r->dot_vao);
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
  /* the ghosts come first in the pack: leaving them out is drawing none of them */
  n_ghosts = options->ghosts ? passes[B_BONE_PASS_FAINT] + passes[B_BONE_PASS_GHOST] : 0;
  if (r->uploaded_serial != pack->serial)
    {
      b_renderer_upload (r->bone_vbo, &r->bone_capacity, pack->bones);
      b_renderer_upload (r->joint_vbo, &r->joint_capacity, pack->joints);
      b_renderer_upload (r->line_vbo, &r->line_capacity, pack->lines);
      r->uploaded_serial = pack->serial;
    }
  n_gizmo = 0;
  if (options->gizmo)
    {
      pack_gizmo (r, camera);
      b_renderer_upload (r->gizmo_vbo, &r->gizmo_capacity, r->gizmo_data);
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
  frame = (BViewFrame){ camera, width, height, options, vp, &view_proj, scale, eye,
                       b_vec3_scale (f, -1), ortho };
  b_renderer_simplify_lines (r, (const float *) pack->lines->data, pack->n_tested, &view_proj,
                             width, height);
  glDepthMask (GL_FALSE);
  b_renderer_draw_under_pose (r, &frame, pack, n_ghosts);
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
      b_renderer_dot_uniforms (r, vp, scale);
      b_renderer_dot_pointers (r->line_vbo,
                               pack->n_tested + pack->n_tested_dots + pack->n_on_top);
      glEnable (GL_PROGRAM_POINT_SIZE);
      glDrawArrays (GL_POINTS, 0, pack->n_dots);
      glDisable (GL_PROGRAM_POINT_SIZE);
    }
  if (pack->n_on_top > 0)
    {
      /* After the dots: the selection's rings cover the trail's now where they cross. */
      b_renderer_line_uniforms (r, vp, width, height, scale);
      b_renderer_line_pointers (r->line_vbo, pack->n_tested + pack->n_tested_dots);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, pack->n_on_top);
    }
  if (n_gizmo > 0)
    {
      b_renderer_line_uniforms (r, gvp, width, height, scale);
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
