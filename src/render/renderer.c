/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The OpenGL 3.3 core renderer's setup: shader programs with their errors, and the buffers and
 * vertex arrays every frame reuses (renderer-draw.c draws with them). */
#include "config.h"

#include <glib/gi18n.h>
#include <string.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "renderer-private.h"

G_DEFINE_QUARK (b-render-error-quark, b_render_error)

static const char *const shader_files[B_N_SHADERS] = {
  [B_SHADER_GRID_VERT] = "grid.vert.glsl", [B_SHADER_GRID_FRAG] = "grid.frag.glsl",
  [B_SHADER_MESH_VERT] = "mesh.vert.glsl", [B_SHADER_MESH_FRAG] = "mesh.frag.glsl",
  [B_SHADER_LINE_VERT] = "line.vert.glsl", [B_SHADER_LINE_FRAG] = "line.frag.glsl",
  [B_SHADER_JOINT_VERT] = "joint.vert.glsl", [B_SHADER_JOINT_FRAG] = "joint.frag.glsl",
};

const char *
b_shader_file_name (BShader shader)
{
  g_return_val_if_fail (shader < B_N_SHADERS, NULL);
  return shader_files[shader];
}

void
b_render_options_init (BRenderOptions *options)
{
  g_return_if_fail (options != NULL);

  *options = (BRenderOptions){
    .grid = TRUE, .world_axes = TRUE, .gizmo = TRUE, .pixel_scale = 1, .ghosts = TRUE
  };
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

/* define, when not NULL, goes right after the #version line (which must come first). */
static GLuint
compile (GLenum stage, BShader which, const char *source, const char *define, GError **error)
{
  GLuint shader = glCreateShader (stage);
  GLint ok = GL_FALSE;

  if (define != NULL)
    {
      const char *version = strstr (source, "#version");
      const char *rest = version != NULL ? strchr (version, '\n') : NULL;
      g_autofree char *line = g_strdup_printf ("#define %s 1\n", define);
      const char *parts[3] = { source, line, rest != NULL ? rest + 1 : "" };
      GLint lengths[3] = { rest != NULL ? (GLint) (rest + 1 - source) : (GLint) strlen (source),
                           -1, -1 };

      glShaderSource (shader, 3, parts, lengths);
    }
  else
    glShaderSource (shader, 1, &source, NULL);
  glCompileShader (shader);
  glGetShaderiv (shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
    {
      g_autofree char *log = info_log (shader, FALSE);

      g_set_error (error, B_RENDER_ERROR, B_RENDER_ERROR_COMPILE, "%s%s%s: %s",
                   shader_files[which], define ? " with " : "", define ? define : "",
                   *log ? log : _("compilation failed without a log"));
      glDeleteShader (shader);
      return 0;
    }
  return shader;
}

static GLuint
link (const char *name, const char *const *sources, BShader vert, BShader frag,
      const char *define, GError **error)
{
  GLuint vs, fs, program;
  GLint ok = GL_FALSE;

  vs = compile (GL_VERTEX_SHADER, vert, sources[vert], define, error);
  if (vs == 0)
    return 0;
  fs = compile (GL_FRAGMENT_SHADER, frag, sources[frag], define, error);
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
                   *log ? log : _("linking failed without a log"));
      glDeleteProgram (program);
      return 0;
    }
  return program;
}

void
b_renderer_mesh_pointers (GLuint vbo, guint first)
{
  const GLsizei stride = B_MESH_INSTANCE_FLOATS * sizeof (float);
  const size_t base = (size_t) first * stride;
  const struct
  {
    int size, offset;
  } attr[] = { { 3, 0 }, { 3, 3 }, { 3, 6 }, { 3, 9 }, { 4, 12 }, { 1, 16 } };

  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  for (guint i = 0; i < G_N_ELEMENTS (attr); i++)
    {
      glEnableVertexAttribArray (3 + i);
      glVertexAttribPointer (3 + i, attr[i].size, GL_FLOAT, GL_FALSE, stride,
                             (void *) (base + attr[i].offset * sizeof (float)));
      glVertexAttribDivisor (3 + i, 1);
    }
}

/* A line instance's start, end, colour and width at locations 1 to 4 of the bound vertex
 * array, one set per instance (divisor 1: the line quad) or per vertex (0: the dots). */
static void
line_attributes (GLuint vbo, guint first, GLuint divisor)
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
      glVertexAttribDivisor (1 + i, divisor);
    }
}

void
b_renderer_line_pointers (GLuint vbo, guint first)
{
  line_attributes (vbo, first, 1);
}

void
b_renderer_dot_pointers (GLuint vbo, guint first)
{
  line_attributes (vbo, first, 0);
}

static void
joint_pointers (GLuint vbo)
{
  const GLsizei stride = B_JOINT_INSTANCE_FLOATS * sizeof (float);
  const struct
  {
    int size, offset;
  } attr[] = { { 3, 0 }, { 1, 3 }, { 4, 4 } };

  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  for (guint i = 0; i < G_N_ELEMENTS (attr); i++)
    {
      glEnableVertexAttribArray (1 + i);
      glVertexAttribPointer (1 + i, attr[i].size, GL_FLOAT, GL_FALSE, stride,
                             (void *) (attr[i].offset * sizeof (float)));
      glVertexAttribDivisor (1 + i, 1);
    }
}

static GLuint
static_buffer (GLenum target, gsize bytes, const void *data)
{
  GLuint vbo;

  glGenBuffers (1, &vbo);
  glBindBuffer (target, vbo);
  glBufferData (target, bytes, data, GL_STATIC_DRAW);
  return vbo;
}

/* The shapes every context draws with. */
static void
create_shared_buffers (BRenderShared *sh)
{
  /* lines: x 0 at a, 1 at b, y across; joints: a square around the centre */
  static const float line_quad[] = { 0, -1, 0, 1, 1, -1, 1, 1 };
  static const float joint_quad[] = { -1, -1, 1, -1, -1, 1, 1, 1 };
  g_autoptr (GArray) shape = g_array_new (FALSE, FALSE, sizeof (float));
  g_autoptr (GArray) indices = g_array_new (FALSE, FALSE, sizeof (guint16));

  b_shapes_build (shape, indices);
  g_assert (indices->len == B_SHAPE_INDICES);
  sh->shape_vbo = static_buffer (GL_ARRAY_BUFFER, shape->len * sizeof (float), shape->data);
  sh->shape_index_vbo = static_buffer (GL_ELEMENT_ARRAY_BUFFER, indices->len * sizeof (guint16),
                                       indices->data);
  sh->line_quad_vbo = static_buffer (GL_ARRAY_BUFFER, sizeof line_quad, line_quad);
  sh->joint_quad_vbo = static_buffer (GL_ARRAY_BUFFER, sizeof joint_quad, joint_quad);
  glBindBuffer (GL_ELEMENT_ARRAY_BUFFER, 0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
}

/* A vertex array whose attribute 0 is a 2D quad (triangle strip) from vbo. */
static GLuint
quad_vao (GLuint vbo)
{
  GLuint vao;

  glGenVertexArrays (1, &vao);
  glBindVertexArray (vao);
  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  glEnableVertexAttribArray (0);
  glVertexAttribPointer (0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof (float), NULL);
  return vao;
}

/* This context's vertex arrays over the shared shapes and its own instance buffers. */
static void
create_arrays (BRenderer *r)
{
  const BRenderShared *sh = r->shared;
  const GLsizei stride = B_SHAPE_VERTEX_FLOATS * sizeof (float);

  glGenVertexArrays (1, &r->grid_vao);

  /* Every bone pass (the mesh and the ghost program alike): the indexed shape and this
   * context's instance buffer. */
  glGenBuffers (1, &r->bone_vbo);
  glGenVertexArrays (1, &r->bone_vao);
  glBindVertexArray (r->bone_vao);
  glBindBuffer (GL_ARRAY_BUFFER, sh->shape_vbo);
  glBindBuffer (GL_ELEMENT_ARRAY_BUFFER, sh->shape_index_vbo);
  for (int i = 0; i < 3; i++)
    {
      glEnableVertexAttribArray (i);
      glVertexAttribPointer (i, 3, GL_FLOAT, GL_FALSE, stride, (void *) (i * 3 * sizeof (float)));
    }
  b_renderer_mesh_pointers (r->bone_vbo, 0);

  glGenBuffers (1, &r->gizmo_vbo);
  glGenBuffers (1, &r->joint_vbo);
  r->joint_vao = quad_vao (sh->joint_quad_vbo);
  joint_pointers (r->joint_vbo);

  glGenBuffers (1, &r->line_vbo);
  r->line_vao = quad_vao (sh->line_quad_vbo);
  b_renderer_line_pointers (r->line_vbo, 0);

  glGenVertexArrays (1, &r->dot_vao);
  glGenBuffers (1, &r->view_line_vbo);
  glGenBuffers (1, &r->view_bone_vbo);

  glBindVertexArray (0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
}

#define U(prog, field, name) (prog).field = glGetUniformLocation ((prog).program, name)

static void
delete_programs (BRenderShared *sh)
{
  /* 0 is ignored: this also cleans up after a failed link. */
  glDeleteProgram (sh->grid.program);
  glDeleteProgram (sh->mesh.program);
  glDeleteProgram (sh->line.program);
  glDeleteProgram (sh->joint.program);
  glDeleteProgram (sh->ghost.program);
  glDeleteProgram (sh->dot.program);
}

static BRenderShared *
shared_new (const char *const *sources, GError **error)
{
  g_autofree BRenderShared *sh = NULL;
  int version = epoxy_gl_version ();

  if (!epoxy_is_desktop_gl () || version < 33)
    {
      g_set_error (error, B_RENDER_ERROR, B_RENDER_ERROR_UNSUPPORTED,
                   _("OpenGL 3.3 core is needed, this context is %s %d.%d"),
                   epoxy_is_desktop_gl () ? "OpenGL" : "OpenGL ES", version / 10, version % 10);
      return NULL;
    }

  sh = g_new0 (BRenderShared, 1);
  if ((sh->grid.program
       = link ("grid", sources, B_SHADER_GRID_VERT, B_SHADER_GRID_FRAG, NULL, error))
          == 0
      || (sh->mesh.program
          = link ("mesh", sources, B_SHADER_MESH_VERT, B_SHADER_MESH_FRAG, NULL, error))
             == 0
      || (sh->line.program
          = link ("line", sources, B_SHADER_LINE_VERT, B_SHADER_LINE_FRAG, NULL, error))
             == 0
      || (sh->joint.program
          = link ("joint", sources, B_SHADER_JOINT_VERT, B_SHADER_JOINT_FRAG, NULL, error))
             == 0
      || (sh->ghost.program
          = link ("ghost", sources, B_SHADER_MESH_VERT, B_SHADER_MESH_FRAG, "B_GHOST", error))
             == 0
      || (sh->dot.program
          = link ("dot", sources, B_SHADER_LINE_VERT, B_SHADER_LINE_FRAG, "B_DOT", error))
             == 0)
    {
      delete_programs (sh);
      return NULL;
    }

  U (sh->grid, eye, "u_eye");
  U (sh->grid, forward, "u_forward");
  U (sh->grid, right, "u_right");
  U (sh->grid, up, "u_up");
  U (sh->grid, half, "u_half");
  U (sh->grid, ortho, "u_ortho");
  U (sh->grid, normal, "u_normal");
  U (sh->grid, axis_u, "u_axis_u");
  U (sh->grid, axis_v, "u_axis_v");
  U (sh->grid, center, "u_center");
  U (sh->grid, fade_distance, "u_fade_distance");
  U (sh->grid, line_color, "u_line_color");
  U (sh->grid, axis_u_color, "u_axis_u_color");
  U (sh->grid, axis_v_color, "u_axis_v_color");
  U (sh->grid, axes, "u_axes");
  U (sh->grid, pixel_scale, "u_pixel_scale");
  U (sh->mesh, view_proj, "u_view_proj");
  U (sh->mesh, eye, "u_eye");
  U (sh->mesh, view_dir, "u_view_dir");
  U (sh->mesh, ortho, "u_ortho");
  U (sh->mesh, outline, "u_outline");
  U (sh->mesh, pixel_scale, "u_pixel_scale");
  U (sh->joint, view_proj, "u_view_proj");
  U (sh->joint, eye, "u_eye");
  U (sh->joint, up, "u_up");
  U (sh->joint, right, "u_right");
  U (sh->joint, view_dir, "u_view_dir");
  U (sh->joint, ortho, "u_ortho");
  U (sh->joint, outline, "u_outline");
  U (sh->line, view_proj, "u_view_proj");
  U (sh->line, viewport, "u_viewport");
  U (sh->line, pixel_scale, "u_pixel_scale");
  U (sh->ghost, view_proj, "u_view_proj");
  U (sh->ghost, eye, "u_eye");
  U (sh->ghost, view_dir, "u_view_dir");
  U (sh->ghost, ortho, "u_ortho");
  U (sh->dot, view_proj, "u_view_proj");
  U (sh->dot, viewport, "u_viewport");
  U (sh->dot, pixel_scale, "u_pixel_scale");

  create_shared_buffers (sh);
  return g_steal_pointer (&sh);
}

static void
shared_unref (BRenderShared *sh)
{
  GLuint buffers[4];

  if (--sh->refs > 0)
    return;
  buffers[0] = sh->shape_vbo;
  buffers[1] = sh->shape_index_vbo;
  buffers[2] = sh->joint_quad_vbo;
  buffers[3] = sh->line_quad_vbo;
  glDeleteBuffers (G_N_ELEMENTS (buffers), buffers);
  delete_programs (sh);
  g_free (sh);
}

static BRenderer *
renderer_with (BRenderShared *sh)
{
  BRenderer *r = g_new0 (BRenderer, 1);

  sh->refs++;
  r->shared = sh;
  r->grid = sh->grid;
  r->mesh = sh->mesh;
  r->ghost = sh->ghost;
  r->joint = sh->joint;
  r->line = sh->line;
  r->dot = sh->dot;
  create_arrays (r);
  r->gizmo_data = g_array_new (FALSE, FALSE, sizeof (float));
  r->view_lines = g_array_new (FALSE, FALSE, sizeof (float));
  r->view_points = g_array_new (FALSE, FALSE, sizeof (float));
  r->view_stack = g_array_new (FALSE, FALSE, sizeof (guint));
  r->view_staged = g_array_new (FALSE, FALSE, sizeof (float));
  r->view_bones = g_array_new (FALSE, FALSE, sizeof (float));
  r->bg_lines = g_array_new (FALSE, FALSE, sizeof (float));
  r->bg_dots = g_array_new (FALSE, FALSE, sizeof (float));
  r->bg_source = g_array_new (FALSE, FALSE, sizeof (float));
  r->layer_ghosts = g_array_new (FALSE, FALSE, sizeof (float));
  return r;
}

BRenderer *
b_renderer_new (const char *const *sources, GError **error)
{
  BRenderShared *sh;

  g_return_val_if_fail (sources != NULL, NULL);
  g_return_val_if_fail (error == NULL || *error == NULL, NULL);
  for (int i = 0; i < B_N_SHADERS; i++)
    g_return_val_if_fail (sources[i] != NULL, NULL);

  sh = shared_new (sources, error);
  return sh != NULL ? renderer_with (sh) : NULL;
}

BRenderer *
b_renderer_new_sharing (BRenderer *other)
{
  g_return_val_if_fail (other != NULL, NULL);

  return renderer_with (other->shared);
}

void
b_renderer_free (BRenderer *r)
{
  GLuint buffers[6], arrays[5];

  if (r == NULL)
    return;
  buffers[0] = r->bone_vbo;
  buffers[1] = r->joint_vbo;
  buffers[2] = r->line_vbo;
  buffers[3] = r->gizmo_vbo;
  buffers[4] = r->view_line_vbo;
  buffers[5] = r->view_bone_vbo;
  arrays[0] = r->grid_vao;
  arrays[1] = r->bone_vao;
  arrays[2] = r->joint_vao;
  arrays[3] = r->line_vao;
  arrays[4] = r->dot_vao;
  glDeleteBuffers (G_N_ELEMENTS (buffers), buffers);
  glDeleteVertexArrays (G_N_ELEMENTS (arrays), arrays);
  if (r->grid_fbo != 0)
    glDeleteFramebuffers (1, &r->grid_fbo);
  if (r->grid_texture != 0)
    glDeleteTextures (1, &r->grid_texture);
  if (r->bg_fbo != 0)
    glDeleteFramebuffers (1, &r->bg_fbo);
  if (r->bg_texture != 0)
    glDeleteTextures (1, &r->bg_texture);
  if (r->bg_depth != 0)
    glDeleteRenderbuffers (1, &r->bg_depth);
  if (r->layer_fbo != 0)
    glDeleteFramebuffers (1, &r->layer_fbo);
  if (r->layer_texture != 0)
    glDeleteTextures (1, &r->layer_texture);
  shared_unref (r->shared);
  g_array_unref (r->gizmo_data);
  g_array_unref (r->view_lines);
  g_array_unref (r->view_points);
  g_array_unref (r->view_stack);
  g_array_unref (r->view_staged);
  g_array_unref (r->view_bones);
  g_array_unref (r->bg_lines);
  g_array_unref (r->bg_dots);
  g_array_unref (r->bg_source);
  g_array_unref (r->layer_ghosts);
  g_free (r);
}

void
b_renderer_keep_freed_memory (void)
{
#ifdef __GLIBC__
  /* Setting one of these fixes the others at their defaults, the mmap threshold among them: it
   * is raised too, so blocks up to the same size come from the heap and stay there. */
  mallopt (M_MMAP_THRESHOLD, 32 << 20);
  mallopt (M_TRIM_THRESHOLD, 32 << 20);
  mallopt (M_TOP_PAD, 1 << 20);
#endif
}
