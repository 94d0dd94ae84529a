/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internals of the renderer: its GL objects, the unit bone shape, and how instances are laid
 * out for the shaders. */
#pragma once

#include <epoxy/gl.h>

#include "renderer.h"

G_BEGIN_DECLS

/* Vertex of the unit octahedron: position, normal of the face it provokes, barycentric corner
 * (for the edge outline). */
#define B_SHAPE_VERTEX_FLOATS 9
#define B_SHAPE_INDICES 24
/* Bone instance: head, then the shape's X, Y (head to tail) and Z axes scaled to the bone,
 * colour, style. The basis is built on the CPU once per bone rather than per vertex. */
#define B_MESH_INSTANCE_FLOATS 17
/* Joint instance: centre, radius, colour. */
#define B_JOINT_INSTANCE_FLOATS 8
/* Line instance: a, b, colour, width. */
#define B_LINE_INSTANCE_FLOATS 11

/* Values of the mesh shader's style attribute; wires are B_STYLE_WIRE + n for the n-th
 * nested outline. */
#define B_STYLE_SOLID 0.0f
#define B_STYLE_WIRE 2.0f

/* Appends the octahedron (head at the origin, tail at +Y 1), indexed: 9 vertices
 * (B_SHAPE_VERTEX_FLOATS) and B_SHAPE_INDICES guint16 indices, counter-clockwise seen from
 * outside, each face ending at a vertex that carries its normal (flat shading). One shape for
 * every bone pass: the vertex shader runs 9 times per bone instead of 24. */
void b_shapes_build (GArray *vertices, GArray *indices);

/* Bone passes, in drawing order. Ghosts go before the pose (so the pose always reads on top of
 * its own onion skin), faint in-betweens first so the key ghosts blend over them; the
 * comparison wires after the pose (so they show where they leave it). */
typedef enum
{
  B_BONE_PASS_FAINT, /* in-between ghosts */
  B_BONE_PASS_GHOST, /* key ghosts and anything else translucent */
  B_BONE_PASS_OPAQUE,
  B_BONE_PASS_COMPARE,
  B_N_BONE_PASSES,
} BBonePass;

/* The scene's shapes as instance data, packed once per scene serial and kept in the scene
 * (BScene.render_cache) for every renderer that draws it. Line widths are in window pixels. */
typedef struct
{
  gsize serial;
  GArray *bones;  /* floats, B_MESH_INSTANCE_FLOATS each, grouped by pass */
  GArray *joints; /* floats, B_JOINT_INSTANCE_FLOATS each */
  /* floats, B_LINE_INSTANCE_FLOATS each: depth-tested segments, depth-tested dots (segments
   * of length zero, drawn as points: the trail's keys), segments on top, dots on top */
  GArray *lines;
  guint bone_counts[B_N_BONE_PASSES];
  guint n_joints, n_tested, n_tested_dots, n_on_top, n_dots;
} BRenderPack;

typedef struct
{
  GLuint program;
  GLint eye, forward, right, up, half, ortho, normal, axis_u, axis_v, center, fade_distance,
    line_color, axis_u_color, axis_v_color, axes, pixel_scale;
} BGridProgram;

typedef struct
{
  GLuint program;
  GLint view_proj, eye, view_dir, ortho, outline, pixel_scale;
} BMeshProgram;

typedef struct
{
  GLuint program;
  GLint view_proj, eye, view_dir, ortho;
} BGhostProgram;

typedef struct
{
  GLuint program;
  GLint view_proj, eye, up, right, view_dir, ortho, outline;
} BJointProgram;

typedef struct
{
  GLuint program;
  GLint view_proj, viewport, pixel_scale;
} BLineProgram;

/* What the contexts of one share group can use together: the programs (compiled, and with
 * llvmpipe JIT-compiled for each new draw state, once instead of once per view) and the static
 * shape buffers. Counted by the renderers that use it; the last one deletes it. */
typedef struct
{
  guint refs;
  BGridProgram grid;
  BMeshProgram mesh;
  BGhostProgram ghost;
  BJointProgram joint;
  BLineProgram line;
  BLineProgram dot; /* the line program's B_DOT variant (its viewport is unused) */
  GLuint shape_vbo, shape_index_vbo;
  GLuint joint_quad_vbo, line_quad_vbo;
} BRenderShared;

struct _BRenderer
{
  BRenderShared *shared;
  /* copies of the shared struct's names, as the draw code uses them */
  BGridProgram grid;
  BMeshProgram mesh;
  BGhostProgram ghost;
  BJointProgram joint;
  BLineProgram line;
  BLineProgram dot;

  /* this context's own: vertex arrays are never shared, and the instance buffers are written
   * while other contexts may be drawing from theirs */
  GLuint grid_vao;
  GLuint bone_vao, bone_vbo;
  GLuint joint_vao, joint_vbo;
  GLuint line_vao, line_vbo;
  GLuint dot_vao;
  GLuint gizmo_vbo;
  /* The depth-tested lines as this view draws them: connected runs simplified in its window
   * pixels (renderer-lines.c), rebuilt at every draw; and the buffer the background's lines and
   * dots are drawn from. */
  GLuint view_line_vbo;
  gsize view_line_capacity;
  GArray *view_lines;  /* floats, B_LINE_INSTANCE_FLOATS each */
  GArray *view_points; /* scratch: a run's points projected (x, y, kept) */
  GArray *view_stack;  /* scratch: the simplification's pending spans (guint pairs) */
  GArray *view_staged; /* scratch: the lines, then the dots, of a background draw */
  /* the ghost instances that reach into a rectangle of the layer drawn again */
  GLuint view_bone_vbo;
  gsize view_bone_capacity;
  GArray *view_bones;

  /* What the instance buffers hold (the serial of the scene packed into them) and how big
   * their storage is: they are reallocated only to grow. */
  gsize uploaded_serial;
  gsize bone_capacity, joint_capacity, line_capacity, gizmo_capacity;

  /* The background: the grid and the depth-tested lines and dots (the trail), colour and
   * depth, which depend on the camera, the options and the trail only. During playback it is
   * copied from here instead of being drawn again; when only some of the lines changed (the
   * trail's colour moving from before to after), just the pixels they cover are drawn again
   * (background_repair). */
  GLuint grid_fbo, grid_texture; /* the grid alone, which a rectangle drawn again starts from */
  int grid_width, grid_height;
  gboolean grid_valid;
  GLuint bg_fbo, bg_texture, bg_depth;
  int bg_width, bg_height;
  GLenum bg_depth_format;
  gboolean bg_valid;
  /* the lines and dots it holds, as in view_lines and the pack; with bg_stale, those of the
   * last frame, which was drawn directly (a jump), and not its pixels */
  GArray *bg_lines, *bg_dots;
  /* the scene's depth-tested lines and dots its pixels were drawn from (before this view
   * simplified the lines), whether stale or not */
  GArray *bg_source;
  gboolean bg_stale;
  /* pixels of it the last draw drew (0 when it was copied as it was kept) */
  guint bg_drawn_pixels;
  /* the grid of the last draw (the cache is made when the next one is the same) */
  gboolean grid_seen;
  int grid_seen_width, grid_seen_height;
  BCamera grid_camera;
  BRenderOptions grid_options;
  /* The background with the ghosts over it (which write no depth; the background's depth goes
   * with it), kept while the background and the ghosts' instance data stay the same: editing a
   * pose, or playing between two keys, redraws only what moved. */
  GLuint layer_fbo, layer_texture;
  int layer_width, layer_height;
  gboolean layer_valid;
  GArray *layer_ghosts; /* floats: the ghost passes' instances of the last draw */

  /* the gizmo's lines, staged per draw (they follow the camera) */
  GArray *gizmo_data;
};

/* A view as one draw sees it: its camera, size and options, and what the passes take from
 * them. */
typedef struct
{
  const BCamera *camera;
  int width, height;
  const BRenderOptions *options;
  const float *vp;        /* view_proj, as GL takes it */
  const BMat4 *view_proj;
  double scale;           /* framebuffer pixels per window pixel */
  BVec3 eye, view_dir;    /* view_dir: towards the viewer */
  gboolean ortho;
} BViewFrame;

/* Storage is reallocated only to grow (by half as much again); otherwise the data goes into
 * the storage the buffer has, so a steady frame size costs no allocation in the driver. */
void b_renderer_upload (GLuint vbo, gsize *capacity, const GArray *data);
/* The grid (and world axes) over the bound framebuffer, as the options ask. */
void b_renderer_draw_grid (BRenderer *r, const BViewFrame *v);
/* count ghost instances of vbo, blended and depth-tested, writing no depth. */
void b_renderer_draw_ghosts (BRenderer *r, GLuint vbo, guint count, const BViewFrame *v);
/* The line and dot programs in use, with the uniforms of a view of width x height. */
void b_renderer_line_uniforms (BRenderer *r, const float *view_proj, int width, int height,
                               double scale);
void b_renderer_dot_uniforms (BRenderer *r, const float *view_proj, double scale);
/* renderer-under-pose.c: fills the bound framebuffer's colour and depth with the background
 * (grid, and r->view_lines and the pack's depth-tested dots, with their depth) and the ghosts
 * over it, from what the view keeps where it can. */
void b_renderer_draw_under_pose (BRenderer *r, const BViewFrame *v, const BRenderPack *pack,
                                 guint n_ghosts);

/* Points a vertex array's instance attributes at instance `first` of vbo: GL 3.3 has no
 * base-instance draws, so pass boundaries move the pointers instead. */
void b_renderer_mesh_pointers (GLuint vbo, guint first);
void b_renderer_line_pointers (GLuint vbo, guint first);
/* The same attributes read per vertex, for the dot program (which uses the start, colour and
 * width), from line instance `first` of vbo. */
void b_renderer_dot_pointers (GLuint vbo, guint first);

/* Fills r->view_lines with the `count` line instances at `lines`, every connected run of
 * segments of one colour and width (the trail) simplified to within a fraction of a pixel of
 * its path in a width x height view through view_proj; returns the number of instances. */
guint b_renderer_simplify_lines (BRenderer *r, const float *lines, guint count,
                                 const BMat4 *view_proj, int width, int height);

G_END_DECLS
