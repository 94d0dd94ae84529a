/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What lies under the pose in one view, kept between frames: the grid alone; the background
 * (grid, and the trail's depth-tested lines and dots, colour and depth), drawn again only in a
 * rectangle around the lines that changed; and the ghosts over it, in their own layer. A jump of
 * the time, or a view without a depth renderbuffer, draws it all directly instead; a frame of
 * a leap without its ghosts keeps the background's trail as it was. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "renderer-private.h"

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

/* Grows rect by world point p (3 floats) in the view and pad pixels around it. FALSE for a
 * point behind the eye. */
static gboolean
grow_by_point (BPixelRect *rect, const float *p, double pad, const BViewFrame *v)
{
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
  return TRUE;
}

/* Grows rect by the pixels line f (B_LINE_INSTANCE_FLOATS) can touch in the view: its two ends
 * and the reach of its antialiased quad or dot around them. FALSE for an end behind the eye
 * (whose segment the line shader clips: the caller takes the whole view). */
static gboolean
grow_by_line (BPixelRect *rect, const float *f, const BViewFrame *v)
{
  double pad = 0.5 * f[10] * v->scale + 2;

  return grow_by_point (rect, f, pad, v) && grow_by_point (rect, f + 3, pad, v);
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
        b_renderer_draw_grid (r, v);
    }
  r->bg_drawn_pixels = clip != NULL ? (guint) ((clip->x1 - clip->x0) * (clip->y1 - clip->y0))
                                     : (guint) (v->width * v->height);

  g_array_set_size (r->view_staged, 0);
  n_lines = stage_lines (r, (const float *) r->view_lines->data,
                         r->view_lines->len / B_LINE_INSTANCE_FLOATS, clip, v);
  n_dots = stage_lines (r, dots, pack->n_tested_dots, clip, v);
  if (n_lines + n_dots == 0)
    return;
  b_renderer_upload (r->view_line_vbo, &r->view_line_capacity, r->view_staged);
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LEQUAL);
  glDepthMask (GL_TRUE);
  if (n_lines > 0)
    {
      b_renderer_line_uniforms (r, v->vp, v->width, v->height, v->scale);
      b_renderer_line_pointers (r->view_line_vbo, 0);
      glDrawArraysInstanced (GL_TRIANGLE_STRIP, 0, 4, n_lines);
    }
  if (n_dots > 0)
    {
      b_renderer_dot_uniforms (r, v->vp, v->scale);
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

  if (rect[2] <= 0 || rect[3] <= 0)
    return;
  glEnable (GL_SCISSOR_TEST);
  glScissor (rect[0], rect[1], rect[2], rect[3]);
  draw_background (r, v, pack, &clip, TRUE);
  glDisable (GL_SCISSOR_TEST);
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
      float p[3];

      for (int k = 0; k < 3; k++)
        p[k] = f[k] + f[3 + k] * corners[c][0] + f[6 + k] * corners[c][1]
               + f[9 + k] * corners[c][2];
      /* two pixels around it, as the end of a line of width 0 has */
      if (!grow_by_point (rect, p, 2, v))
        return FALSE;
    }
  return TRUE;
}

/* Draws again the rectangle rect (x, y, width, height) of the ghost layer (bound, valid), after
 * the same rectangle of the background changed: the background's pixels there, then the ghosts
 * that reach into it, in their order. */
static void
layer_repair (BRenderer *r, const BViewFrame *v, const BRenderPack *pack, guint n_ghosts,
              const int rect[4])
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
      b_renderer_upload (r->view_bone_vbo, &r->view_bone_capacity, r->view_bones);
      b_renderer_draw_ghosts (r, r->view_bone_vbo, n, v);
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

/* Attaches the depth renderbuffer rb of that format to the bound draw framebuffer, where a
 * format with stencil goes or one without: whatever was at the other point is taken off. */
static void
attach_depth (GLuint rb, GLenum format)
{
  gboolean stencil = format == GL_DEPTH24_STENCIL8 || format == GL_DEPTH32F_STENCIL8;

  glFramebufferRenderbuffer (GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
  glFramebufferRenderbuffer (GL_DRAW_FRAMEBUFFER,
                             stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                             GL_RENDERBUFFER, rb);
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
      attach_depth (*depth, depth_format);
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

/* Records what the background's pixels were just drawn from. */
static void
keep_background_source (BRenderer *r, const BRenderPack *pack)
{
  g_array_set_size (r->bg_source, 0);
  g_array_append_vals (r->bg_source, pack->lines->data,
                       (pack->n_tested + pack->n_tested_dots) * B_LINE_INSTANCE_FLOATS);
}

/* Whether this view's lines or the scene's depth-tested dots differ from those the kept
 * background shows. */
static gboolean
lines_changed (const BRenderer *r, const BRenderPack *pack)
{
  return !same_floats (r->bg_lines, (const float *) r->view_lines->data, r->view_lines->len)
         || !same_floats (r->bg_dots, tested_dots (pack),
                          pack->n_tested_dots * B_LINE_INSTANCE_FLOATS);
}

/* Whether the scene's depth-tested lines and dots are those the background's pixels were
 * drawn from but for the lines' colours: the trail's split between before and after moved. */
static gboolean
recoloured_only (const BRenderer *r, const BRenderPack *pack)
{
  const float *kept = (const float *) r->bg_source->data;
  const float *now = (const float *) pack->lines->data;
  const gsize line_floats = (gsize) pack->n_tested * B_LINE_INSTANCE_FLOATS;
  const gsize dot_floats = (gsize) pack->n_tested_dots * B_LINE_INSTANCE_FLOATS;

  /* (empty arrays may have no data, which memcmp must not be given) */
  if (r->bg_source->len != line_floats + dot_floats
      || (dot_floats > 0
          && memcmp (kept + line_floats, now + line_floats, dot_floats * sizeof (float)) != 0))
    return FALSE;
  for (guint i = 0; i < pack->n_tested; i++)
    {
      const float *a = kept + i * B_LINE_INSTANCE_FLOATS, *b = now + i * B_LINE_INSTANCE_FLOATS;

      /* the ends and the width: all but the colour (floats 6 to 9) */
      if (memcmp (a, b, 6 * sizeof (float)) != 0 || a[10] != b[10])
        return FALSE;
    }
  return TRUE;
}

/* Fills the bound framebuffer's colour and depth with what lies under the pose (background,
 * ghosts) from the two caches. The background is kept once a second frame has the same camera
 * and options (not while the camera moves), and drawn again where its lines changed; the ghosts
 * are drawn into their layer whenever they change. FALSE when the grid is new (recorded for the
 * next frame), or the target multisampled or without a depth renderbuffer (a blit cannot write
 * it): the caller then draws it all itself. */
static gboolean
under_pose_from_cache (BRenderer *r, const BViewFrame *v, const BRenderPack *pack,
                       guint n_ghosts, gboolean multisampled)
{
  GLint target = 0, read = 0;
  gsize ghost_bytes = (gsize) n_ghosts * B_MESH_INSTANCE_FLOATS * sizeof (float);
  GLenum depth_format;
  gboolean ok = TRUE, layer_stale = FALSE;
  int repaired[4] = { 0 };
  /* A frame of a leap of the time, the ghosts left out until it rests (BRenderOptions): when
   * the trail's colours alone changed (its split between before and after), the background's
   * pixels are used as they are, the split where they have it (even when stale: the lines
   * then kept were drawn directly, not into it), and nothing is kept, so that the first frame
   * with the ghosts draws the change. Most of a jump's drawing is the trail's every segment in
   * four views (a segment per frame of the clip). */
  gboolean as_kept;

  if (multisampled)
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

  as_kept = r->bg_valid && !v->options->ghosts && recoloured_only (r, pack);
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
                b_renderer_draw_grid (r, v);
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
          keep_background_source (r, pack);
          r->bg_stale = FALSE;
        }
    }
  else if (lines_changed (r, pack) && !as_kept)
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
      keep_background_source (r, pack);
    }
  else if (r->bg_stale && !as_kept)
    {
      /* the lines of the frame drawn directly, again */
      glBindFramebuffer (GL_DRAW_FRAMEBUFFER, r->bg_fbo);
      draw_background (r, v, pack, NULL, TRUE);
      keep_background_source (r, pack);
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
          layer_repair (r, v, pack, n_ghosts, repaired);
        }
      if (!r->layer_valid)
        {
          /* the background's depth, attached: the ghosts are tested against it */
          r->layer_valid = bind_texture_target (&r->layer_fbo, &r->layer_texture,
                                                &r->layer_width, &r->layer_height, v->width,
                                                v->height, NULL, 0, NULL);
          if (r->layer_valid)
            {
              attach_depth (r->bg_depth, r->bg_depth_format);
              r->layer_valid = glCheckFramebufferStatus (GL_DRAW_FRAMEBUFFER)
                               == GL_FRAMEBUFFER_COMPLETE;
            }
          if (r->layer_valid)
            {
              copy_buffers (r->bg_fbo, r->layer_fbo, v->width, v->height, GL_COLOR_BUFFER_BIT);
              b_renderer_draw_ghosts (r, r->bone_vbo, n_ghosts, v);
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

void
b_renderer_draw_under_pose (BRenderer *r, const BViewFrame *v, const BRenderPack *pack,
                            guint n_ghosts)
{
  GLint sample_buffers = 0;

  glGetIntegerv (GL_SAMPLE_BUFFERS, &sample_buffers);
  if (under_pose_from_cache (r, v, pack, n_ghosts, sample_buffers > 0))
    return;
  /* Without the caches, but from the grid's when it is kept for this view and the target can
   * take a copy. */
  draw_background (r, v, pack, NULL, r->grid_valid && sample_buffers == 0);
  b_renderer_draw_ghosts (r, r->bone_vbo, n_ghosts, v);
}
