/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The OpenGL 3.3 core renderer: draws a BScene seen through a BCamera into whatever
 * framebuffer is bound (a viewport's offscreen one, or a test's). Knows nothing of
 * widgets; the caller makes its context current and passes in the shader sources (from
 * GResource in the app, from files in tests).
 *
 * One BRenderer per GL context: create it in the context's realize, free it (context current)
 * in unrealize. Vertex array objects cannot be shared between contexts, so each context keeps
 * its own renderer, but contexts of one share group share the programs and shapes
 * (b_renderer_new_sharing); the BScene is built once per frame and drawn by all of them.
 */
#pragma once

#include "scene.h"

G_BEGIN_DECLS

#define B_RENDER_ERROR (b_render_error_quark ())
GQuark b_render_error_quark (void);

typedef enum
{
  B_RENDER_ERROR_UNSUPPORTED, /* no OpenGL 3.3 core (the message says what there is) */
  B_RENDER_ERROR_COMPILE,     /* a shader failed to compile: "line.frag.glsl: <info log>" */
  B_RENDER_ERROR_LINK,        /* a program failed to link: "line: <info log>" */
} BRenderError;

/* The shader sources, one per stage, in this order. */
typedef enum
{
  B_SHADER_GRID_VERT,
  B_SHADER_GRID_FRAG,
  B_SHADER_MESH_VERT,
  B_SHADER_MESH_FRAG,
  B_SHADER_LINE_VERT,
  B_SHADER_LINE_FRAG,
  B_SHADER_JOINT_VERT,
  B_SHADER_JOINT_FRAG,
  B_N_SHADERS,
} BShader;

/* File name of a shader in ui/shaders/ ("grid.vert.glsl", ...); the GResource path is
 * "/io/github/broome/Broome/shaders/" followed by it. */
const char *b_shader_file_name (BShader shader);

typedef struct _BRenderer BRenderer;

/* In the current context; sources[B_N_SHADERS] are NUL-terminated GLSL ("#version 330 core"
 * first). NULL with a GError (B_RENDER_ERROR) when GL is too old or a shader fails. */
BRenderer *b_renderer_new (const char *const *sources, GError **error);
/* A renderer for the current context, which must be other's or share objects with it (the
 * editor's viewports draw in one context): it draws with other's programs and shapes instead
 * of compiling its own, and keeps them alive after other is freed. Added for start-up. */
BRenderer *b_renderer_new_sharing (BRenderer *other);
/* Releases the GL objects (the shared ones with the last renderer using them); the renderer's
 * context must be current. */
void b_renderer_free (BRenderer *renderer);

/* For a process that draws with Mesa's llvmpipe, once at its start: keeps the memory freed at
 * the top of the heap (up to 32 MiB) for the next allocations instead of handing it back to the
 * kernel. llvmpipe allocates and frees its scenes' 64 KiB blocks at every flush of a drawing
 * (several per view and frame), and glibc trimmed them away at 128 KiB, so every frame paid for
 * page faults again (a tenth of a frame's time on a 2-core VM). glibc only; a no-op elsewhere. */
void b_renderer_keep_freed_memory (void);

typedef struct
{
  gboolean grid;       /* ground grid (the view plane in ortho views, the floor XZ in perspective) */
  gboolean world_axes; /* the X, Y, Z axes through the origin, red / green / blue */
  gboolean gizmo;      /* the small orientation axes in the lower left corner */
  double pixel_scale;  /* framebuffer pixels per window pixel (HiDPI); line widths scale */
  /* the scene's onion-skin ghosts; off, the frame leaves them out and may show the trail split
   * between before and after where the view's kept background has it (the editor's views show
   * the pose alone while the time leaps, see broome_view_state_get_ghosts_wait) */
  gboolean ghosts;
} BRenderOptions;

/* Everything on, pixel_scale 1. */
void b_render_options_init (BRenderOptions *options);

/* Clears and draws into the bound framebuffer's width x height (framebuffer pixels), which
 * needs a depth buffer (the viewports' framebuffers have one).
 * One buffer upload per shape category and a fixed number of draw calls, whatever the number
 * of bones. Leaves depth test, blending and the bound VAO/program reset to GL defaults. */
void b_renderer_draw (BRenderer *renderer, const BCamera *camera, int width, int height,
                      const BScene *scene, const BRenderOptions *options);

/* The background colour (for a widget drawn before GL is ready). */
BColor b_render_background_color (void);

G_END_DECLS
