/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The OpenGL 3.3 core renderer: programs, buffers, and one frame's fixed sequence of passes. */
#include "config.h"

#include <math.h>

#include "renderer-private.h"

#define GIZMO_PIXELS 26.0
#define GIZMO_MARGIN 12.0

G_DEFINE_QUARK (b-render-error-quark, b_render_error)

static const char *const shader_files[B_N_SHADERS] = {
  [B_SHADER_GRID_VERT] = "grid.vert.glsl", [B_SHADER_GRID_FRAG] = "grid.frag.glsl",
  [B_SHADER_MESH_VERT] = "mesh.vert.glsl", [B_SHADER_MESH_FRAG] = "mesh.frag.glsl",
  [B_SHADER_LINE_VERT] = "line.vert.glsl", [B_SHADER_LINE_FRAG] = "line.frag.glsl",
};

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

typedef struct
{
  GLuint program;
  GLint eye, forward, right, up, half, ortho, normal, axis_u, axis_v, center, fade_distance,
    line_color, axis_u_color, axis_v_color, axes, pixel_scale;
} GridProgram;

typedef struct
{
  GLuint program;
  GLint view_proj, eye, view_dir, ortho, outline, pixel_scale;
} MeshProgram;

typedef struct
{
  GLuint program;
  GLint view_proj, viewport;
} LineProgram;

struct _BRenderer
{
  GridProgram grid;
  MeshProgram mesh;
  LineProgram line;

  GLuint grid_vao;
  GLuint shape_vbo;
  BShapeRanges shapes;
  GLuint bone_vao, bone_vbo;
  GLuint joint_vao, joint_vbo;
  GLuint line_vao, line_quad_vbo, line_vbo;

  /* staging, reused frame to frame */
  GArray *bone_data;
  GArray *joint_data;
  GArray *line_data;
};

const char *
b_shader_file_name (BShader shader)
{
  g_return_val_if_fail (shader < B_N_SHADERS, NULL);
  return shader_files[shader];
}

BColor
b_render_background_color (void)
{
  return background;
}

void
b_render_options_init (BRenderOptions *options)
{
  g_return_if_fail (options != NULL);

  *options = (BRenderOptions){ .grid = TRUE, .world_axes = TRUE, .gizmo = TRUE, .pixel_scale = 1 };
}

static char *
info_log (GLuint object, gboolean is_program)
{
  GLint length = 0;
  char *log;

  if (is_program)
    glGetProgramiv (object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv (object, GL_INFO_LOG_LENGTH, &length);
  log = g_malloc0 (MAX (length, 1) + 1);
  if (length > 0)
    {
      if (is_program)
        glGetProgramInfoLog (object, length, NULL, log);
      else
        glGetShaderInfoLog (object, length, NULL, log);
    }
  g_strchomp (log);
  return log;
}

static GLuint
compile (GLenum stage, BShader which, const char *source, GError **error)
{
  GLuint shader = glCreateShader (stage);
  GLint ok = GL_FALSE;

  glShaderSource (shader, 1, &source, NULL);
  glCompileShader (shader);
  glGetShaderiv (shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
    {
      g_autofree char *log = info_log (shader, FALSE);

      g_set_error (error, B_RENDER_ERROR, B_RENDER_ERROR_COMPILE, "%s: %s", shader_files[which],
                   *log ? log : "compilation failed without a log");
      glDeleteShader (shader);
      return 0;
    }
  return shader;
}

static GLuint
link (const char *name, const char *const *sources, BShader vert, BShader frag, GError **error)
{
  GLuint vs, fs, program;
  GLint ok = GL_FALSE;

  vs = compile (GL_VERTEX_SHADER, vert, sources[vert], error);
  if (vs == 0)
    return 0;
  fs = compile (GL_FRAGMENT_SHADER, frag, sources[frag], error);
  if (fs == 0)
    {
      glDeleteShader (vs);
      return 0;
    }
  program = glCreateProgram ();
  glAttachShader (program, vs);
  glAttachShader (program, fs);
  glLinkProgram (program);
  glDetachShader (program, vs);
  glDetachShader (program, fs);
  glDeleteShader (vs);
  glDeleteShader (fs);
  glGetProgramiv (program, GL_LINK_STATUS, &ok);
  if (!ok)
    {
      g_autofree char *log = info_log (program, TRUE);

      g_set_error (error, B_RENDER_ERROR, B_RENDER_ERROR_LINK, "%s: %s", name,
                   *log ? log : "linking failed without a log");
      glDeleteProgram (program);
      return 0;
    }
  return program;
}

static void
setup_shape_attributes (BRenderer *r)
{
  const GLsizei stride = B_SHAPE_VERTEX_FLOATS * sizeof (float);

  glBindBuffer (GL_ARRAY_BUFFER, r->shape_vbo);
  for (int i = 0; i < 3; i++)
    {
      glEnableVertexAttribArray (i);
      glVertexAttribPointer (i, 3, GL_FLOAT, GL_FALSE, stride, (void *) (i * 3 * sizeof (float)));
    }
}

/* Points the instance attributes at instance `first` of the bound instance buffer: GL 3.3 has
 * no base-instance draws, so the pass boundaries move the pointers instead. */
static void
mesh_instance_pointers (GLuint vbo, guint first)
{
  const GLsizei stride = B_MESH_INSTANCE_FLOATS * sizeof (float);
  const size_t base = (size_t) first * stride;
  const struct
  {
    int size, offset;
  } attr[] = { { 3, 0 }, { 3, 3 }, { 3, 6 }, { 4, 9 }, { 1, 13 } };

  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  for (guint i = 0; i < G_N_ELEMENTS (attr); i++)
    {
      glEnableVertexAttribArray (3 + i);
      glVertexAttribPointer (3 + i, attr[i].size, GL_FLOAT, GL_FALSE, stride,
                             (void *) (base + attr[i].offset * sizeof (float)));
      glVertexAttribDivisor (3 + i, 1);
    }
}

static void
line_instance_pointers (GLuint vbo, guint first)
{
  const GLsizei stride = B_LINE_INSTANCE_FLOATS * sizeof (float);
  const size_t base = (size_t) first * stride;
  const struct
  {
    int size, offset;
  } attr[] = { { 3, 0 }, { 3, 3 }, { 4, 6 }, { 1, 10 } };

  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  for (guint i = 0; i < G_N_ELEMENTS (attr); i++)
    {
      glEnableVertexAttribArray (1 + i);
      glVertexAttribPointer (1 + i, attr[i].size, GL_FLOAT, GL_FALSE, stride,
                             (void *) (base + attr[i].offset * sizeof (float)));
      glVertexAttribDivisor (1 + i, 1);
    }
}

static void
create_buffers (BRenderer *r)
{
  static const float quad[] = { 0, -1, 0, 1, 1, -1, 1, 1 };
  g_autoptr (GArray) shapes = g_array_new (FALSE, FALSE, sizeof (float));

  b_shapes_build (shapes, &r->shapes);
  glGenBuffers (1, &r->shape_vbo);
  glBindBuffer (GL_ARRAY_BUFFER, r->shape_vbo);
  glBufferData (GL_ARRAY_BUFFER, shapes->len * sizeof (float), shapes->data, GL_STATIC_DRAW);

  glGenVertexArrays (1, &r->grid_vao);

  glGenBuffers (1, &r->bone_vbo);
  glGenVertexArrays (1, &r->bone_vao);
  glBindVertexArray (r->bone_vao);
  setup_shape_attributes (r);
  mesh_instance_pointers (r->bone_vbo, 0);

  glGenBuffers (1, &r->joint_vbo);
  glGenVertexArrays (1, &r->joint_vao);
  glBindVertexArray (r->joint_vao);
  setup_shape_attributes (r);
  mesh_instance_pointers (r->joint_vbo, 0);

  glGenBuffers (1, &r->line_quad_vbo);
  glBindBuffer (GL_ARRAY_BUFFER, r->line_quad_vbo);
  glBufferData (GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glGenBuffers (1, &r->line_vbo);
  glGenVertexArrays (1, &r->line_vao);
  glBindVertexArray (r->line_vao);
  glBindBuffer (GL_ARRAY_BUFFER, r->line_quad_vbo);
  glEnableVertexAttribArray (0);
  glVertexAttribPointer (0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof (float), NULL);
  line_instance_pointers (r->line_vbo, 0);

  glBindVertexArray (0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
}

#define U(prog, field, name) (prog).field = glGetUniformLocation ((prog).program, name)

BRenderer *
b_renderer_new (const char *const *sources, GError **error)
{
  g_autofree BRenderer *r = NULL;
  int version;

  g_return_val_if_fail (sources != NULL, NULL);
  g_return_val_if_fail (error == NULL || *error == NULL, NULL);
  for (int i = 0; i < B_N_SHADERS; i++)
    g_return_val_if_fail (sources[i] != NULL, NULL);

  version = epoxy_gl_version ();
  if (!epoxy_is_desktop_gl () || version < 33)
    {
      g_set_error (error, B_RENDER_ERROR, B_RENDER_ERROR_UNSUPPORTED,
                   "OpenGL 3.3 core is needed, this context is %s %d.%d",
                   epoxy_is_desktop_gl () ? "OpenGL" : "OpenGL ES", version / 10, version % 10);
      return NULL;
    }

  r = g_new0 (BRenderer, 1);
  r->grid.program = link ("grid", sources, B_SHADER_GRID_VERT, B_SHADER_GRID_FRAG, error);
  if (r->grid.program == 0)
    return NULL;
  r->mesh.program = link ("mesh", sources, B_SHADER_MESH_VERT, B_SHADER_MESH_FRAG, error);
  if (r->mesh.program == 0)
    {
      glDeleteProgram (r->grid.program);
      return NULL;
    }
  r->line.program = link ("line", sources, B_SHADER_LINE_VERT, B_SHADER_LINE_FRAG, error);
  if (r->line.program == 0)
    {
      glDeleteProgram (r->grid.program);
      glDeleteProgram (r->mesh.program);
      return NULL;
    }

  U (r->grid, eye, "u_eye");
  U (r->grid, forward, "u_forward");
  U (r->grid, right, "u_right");
  U (r->grid, up, "u_up");
  U (r->grid, half, "u_half");
  U (r->grid, ortho, "u_ortho");
  U (r->grid, normal, "u_normal");
  U (r->grid, axis_u, "u_axis_u");
  U (r->grid, axis_v, "u_axis_v");
  U (r->grid, center, "u_center");
  U (r->grid, fade_distance, "u_fade_distance");
  U (r->grid, line_color, "u_line_color");
  U (r->grid, axis_u_color, "u_axis_u_color");
  U (r->grid, axis_v_color, "u_axis_v_color");
  U (r->grid, axes, "u_axes");
  U (r->grid, pixel_scale, "u_pixel_scale");
  U (r->mesh, view_proj, "u_view_proj");
  U (r->mesh, eye, "u_eye");
  U (r->mesh, view_dir, "u_view_dir");
  U (r->mesh, ortho, "u_ortho");
  U (r->mesh, outline, "u_outline");
  U (r->mesh, pixel_scale, "u_pixel_scale");
  U (r->line, view_proj, "u_view_proj");
  U (r->line, viewport, "u_viewport");

  create_buffers (r);
  r->bone_data = g_array_new (FALSE, FALSE, sizeof (float));
  r->joint_data = g_array_new (FALSE, FALSE, sizeof (float));
  r->line_data = g_array_new (FALSE, FALSE, sizeof (float));
  return g_steal_pointer (&r);
}

void
b_renderer_free (BRenderer *r)
{
  GLuint buffers[6], arrays[4];

  if (r == NULL)
    return;
  buffers[0] = r->shape_vbo;
  buffers[1] = r->bone_vbo;
  buffers[2] = r->joint_vbo;
  buffers[3] = r->line_quad_vbo;
  buffers[4] = r->line_vbo;
  buffers[5] = 0;
  arrays[0] = r->grid_vao;
  arrays[1] = r->bone_vao;
  arrays[2] = r->joint_vao;
  arrays[3] = r->line_vao;
  glDeleteBuffers (5, buffers);
  glDeleteVertexArrays (4, arrays);
  glDeleteProgram (r->grid.program);
  glDeleteProgram (r->mesh.program);
  glDeleteProgram (r->line.program);
  g_array_unref (r->bone_data);
  g_array_unref (r->joint_data);
  g_array_unref (r->line_data);
  g_free (r);
}

static void
push_mesh (GArray *data, BVec3 head, BVec3 tail, BVec3 roll, BColor c, float style)
{
  float f[B_MESH_INSTANCE_FLOATS] = {
    (float) head.x, (float) head.y, (float) head.z, (float) tail.x, (float) tail.y,
    (float) tail.z, (float) roll.x, (float) roll.y, (float) roll.z, c.r, c.g, c.b, c.a, style,
  };

  g_array_append_vals (data, f, B_MESH_INSTANCE_FLOATS);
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

/* Ghosts are drawn before the pose (so the pose always reads on top of its own onion skin),
 * the comparison wires after it (so they show where they leave it). */
typedef enum
{
  BONE_PASS_GHOST,
  BONE_PASS_OPAQUE,
  BONE_PASS_COMPARE,
  N_BONE_PASSES,
} BonePass;

static BonePass
bone_pass (const BSceneBone *b)
{
  if (b->layer == B_SCENE_LAYER_COMPARE)
    return BONE_PASS_COMPARE;
  return b->color.a >= 1.0f ? BONE_PASS_OPAQUE : BONE_PASS_GHOST;
}

/* Bones grouped by pass, scene order kept within each; counts[pass] says how many. */
static void
pack_bones (BRenderer *r, const BScene *scene, guint counts[N_BONE_PASSES])
{
  g_array_set_size (r->bone_data, 0);
  for (int pass = 0; pass < N_BONE_PASSES; pass++)
    {
      counts[pass] = 0;
      for (guint i = 0; i < scene->bones->len; i++)
        {
          const BSceneBone *b = &g_array_index (scene->bones, BSceneBone, i);

          if (bone_pass (b) != (BonePass) pass)
            continue;
          push_mesh (r->bone_data, b->head, b->tail, b->roll, b->color,
                     pass == BONE_PASS_COMPARE ? B_STYLE_WIRE + MIN (b->variant, 7)
                                               : B_STYLE_SOLID);
          counts[pass]++;
        }
    }
}

static void
pack_joints (BRenderer *r, const BScene *scene)
{
  g_array_set_size (r->joint_data, 0);
  for (guint i = 0; i < scene->joints->len; i++)
    {
      const BSceneJoint *j = &g_array_index (scene->joints, BSceneJoint, i);

      push_mesh (r->joint_data, j->center, b_vec3_add (j->center, b_vec3 (0, j->radius, 0)),
                 b_vec3 (1, 0, 0), j->color, B_STYLE_SPHERE);
    }
}

/* Lines: depth-tested, then on top, then the gizmo; returns the first two counts. */
static void
pack_lines (BRenderer *r, const BScene *scene, const BCamera *camera, double scale,
            gboolean gizmo, guint *n_tested, guint *n_on_top)
{
  *n_tested = *n_on_top = 0;
  g_array_set_size (r->line_data, 0);
  for (int pass = 0; pass < 2; pass++)
    for (guint i = 0; i < scene->lines->len; i++)
      {
        const BSceneLine *l = &g_array_index (scene->lines, BSceneLine, i);

        if ((l->on_top != 0) != (pass == 1))
          continue;
        push_line (r->line_data, l->a, l->b, l->color, (float) (l->width * scale));
        if (pass == 0)
          (*n_tested)++;
        else
          (*n_on_top)++;
      }
  if (gizmo)
    {
      BVec3 f, axes[3];
      int order[3] = { 0, 1, 2 };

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

          push_line (r->line_data, b_vec3 (0, 0, 0), tip, gizmo_axis[k], (float) (2.0 * scale));
          push_line (r->line_data, tip, tip, gizmo_axis[k], (float) (9.0 * scale));
        }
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

static void
upload (GLuint vbo, GArray *data)
{
  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  /* Orphaning: the driver hands out fresh storage instead of waiting for the last frame. */
  glBufferData (GL_ARRAY_BUFFER, MAX (data->len, 1) * sizeof (float), NULL, GL_STREAM_DRAW);
  if (data->len > 0)
    glBufferSubData (GL_ARRAY_BUFFER, 0, data->len * sizeof (float), data->data);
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

static void
set_line_uniforms (BRenderer *r, const float *view_proj, int width, int height)
{
  glUseProgram (r->line.program);
  glUniformMatrix4fv (r->line.view_proj, 1, GL_FALSE, view_proj);
  glUniform2f (r->line.viewport, (float) width, (float) height);
  glBindVertexArray (r->line_vao);
}

static void
draw_bones (BRenderer *r, guint first, guint count)
{
  if (count == 0)
    return;
  glUseProgram (r->mesh.program);
  glBindVertexArray (r->bone_vao);
  mesh_instance_pointers (r->bone_vbo, first);
  glDrawArraysInstanced (GL_TRIANGLES, r->shapes.first_octahedron, r->shapes.n_octahedron, count);
}

void
b_renderer_draw (BRenderer *r, const BCamera *camera, int width, int height,
                 const BScene *scene, const BRenderOptions *options)
{
  BRenderOptions defaults;
  float vp[16], gvp[16];
  guint passes[N_BONE_PASSES], n_joints, n_tested, n_on_top, n_lines;
  double scale;
  BVec3 f;

  g_return_if_fail (r != NULL && camera != NULL && scene != NULL);

  if (options == NULL)
    {
      b_render_options_init (&defaults);
      options = &defaults;
    }
  scale = options->pixel_scale > 0 ? options->pixel_scale : 1;
  b_render_mat4_to_gl (b_camera_view_projection (camera, width, height), vp);
  b_render_mat4_to_gl (gizmo_matrix (camera, width, height, scale), gvp);
  b_camera_basis (camera, &f, NULL, NULL);

  pack_bones (r, scene, passes);
  pack_joints (r, scene);
  n_joints = r->joint_data->len / B_MESH_INSTANCE_FLOATS;
  pack_lines (r, scene, camera, scale, options->gizmo, &n_tested, &n_on_top);
  n_lines = r->line_data->len / B_LINE_INSTANCE_FLOATS;
  upload (r->bone_vbo, r->bone_data);
  upload (r->joint_vbo, r->joint_data);
  upload (r->line_vbo, r->line_data);

  glViewport (0, 0, width, height);
  glClearColor (background.r, background.g, background.b, 1);
  glClearDepth (1);
  glDepthMask (GL_TRUE);
  glColorMask (GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable (GL_BLEND);
  /* Straight alpha for colour, and alpha kept at 1 so the toolkit does not see through. */
  glBlendFuncSeparate (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable (GL_DEPTH_TEST);

  /* 1. the grid, under everything, writing no depth */
  if (options->grid || options->world_axes)
    draw_grid (r, camera, width, height, options);

  glUseProgram (r->mesh.program);
  glUniformMatrix4fv (r->mesh.view_proj, 1, GL_FALSE, vp);
  uniform_vec3 (r->mesh.eye, b_camera_eye (camera));
  uniform_vec3 (r->mesh.view_dir, b_vec3_scale (f, -1));
  glUniform1i (r->mesh.ortho, b_camera_is_ortho (camera));
  uniform_color (r->mesh.outline, outline);
  glUniform1f (r->mesh.pixel_scale, (float) scale);
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LEQUAL);
  glEnable (GL_CULL_FACE);
  glCullFace (GL_BACK);

  /* 2. ghosts, blended, without depth writes: the pose drawn next covers them */
  glDepthMask (GL_FALSE);
  draw_bones (r, 0, passes[BONE_PASS_GHOST]);

  /* 3. the pose: joints and bones */
  glDepthMask (GL_TRUE);
  if (n_joints > 0)
    {
      glBindVertexArray (r->joint_vao);
      glDrawArraysInstanced (GL_TRIANGLES, r->shapes.first_sphere, r->shapes.n_sphere, n_joints);
    }
  draw_bones (r, passes[BONE_PASS_GHOST], passes[BONE_PASS_OPAQUE]);

  /* 4. comparison wires and depth-tested lines (the trail), without depth writes */
  glDepthMask (GL_FALSE);
  draw_bones (r, passes[BONE_PASS_GHOST] + passes[BONE_PASS_OPAQUE], passes[BONE_PASS_COMPARE]);
  mesh_instance_pointers (r->bone_vbo, 0);
  glDisable (GL_CULL_FACE);
  if (n_tested > 0)
    {
      set_line_uniforms (r, vp, width, height);
      line_instance_pointers (r->line_vbo, 0);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, n_tested);
    }

  /* 5. on top: the selection's axes, gimbal rings, trail dots; then the corner gizmo */
  glDisable (GL_DEPTH_TEST);
  if (n_on_top > 0)
    {
      set_line_uniforms (r, vp, width, height);
      line_instance_pointers (r->line_vbo, n_tested);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, n_on_top);
    }
  if (n_lines > n_tested + n_on_top)
    {
      set_line_uniforms (r, gvp, width, height);
      line_instance_pointers (r->line_vbo, n_tested + n_on_top);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, n_lines - n_tested - n_on_top);
    }
  line_instance_pointers (r->line_vbo, 0);

  glDepthMask (GL_TRUE);
  glDisable (GL_BLEND);
  glBlendFunc (GL_ONE, GL_ZERO);
  glDepthFunc (GL_LESS);
  glBindVertexArray (0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
  glUseProgram (0);
}
