/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Start-up work that the editor's first frame waits for, begun early on a thread of its own:
 * loading the OpenGL driver (Mesa's, with LLVM for llvmpipe), making the views' context,
 * compiling their programs and drawing the demo once in it. */
#pragma once

#include <epoxy/egl.h>
#include <glib.h>

#include "renderer.h"

G_BEGIN_DECLS

/* Starts that work on another thread (the first call in a process; later calls do nothing) and
 * returns at once. The thread works on Mesa's process-wide state, so it is waited for
 * (broome_application_preload_gl_wait) before anything else makes a context: BroomeWindow does
 * so when it realizes, before its views do. */
void broome_application_preload_gl (void);

/* Waits for the thread of broome_application_preload_gl() (tests). Returns the path of the
 * driver it loaded, or NULL when none was started or none was found. */
const char *broome_application_preload_gl_wait (void);
/* Waits as broome_application_preload_gl_wait() does; TRUE when the thread also made the views'
 * context, compiled their programs in it and drew the demo (and the renderer is not taken). */
gboolean broome_application_preload_gl_warmed (void);

/* Waits for the thread, then hands its context over, once: the OpenGL 3.3 core context on EGL
 * without a window system that BroomeViewport would make (surface EGL_NO_SURFACE when it is
 * surfaceless), current nowhere, and the renderer that drew the demo in it (NULL if its programs
 * failed), with the shader variants and set-up code llvmpipe compiled for that drawing. The
 * caller owns them. FALSE, nothing set, when there is none (no EGL, no driver found, already
 * taken): the caller makes its own. */
gboolean broome_application_preload_gl_take_context (EGLDisplay *display, EGLContext *context,
                                                     EGLSurface *surface, BRenderer **renderer);

/* The thread's drawing (tests compare it with a fresh renderer's): the demo scene with every
 * layer on, in the Front and the Perspective view, into a width x height RGBA8 + depth
 * framebuffer of its own, read back as the views read theirs (BGRA words, rows bottom-up) into
 * pixels, BROOME_PRELOAD_DEMO_VIEWS frames one after the other. Needs renderer's context
 * current; leaves framebuffer 0 bound. */
#define BROOME_PRELOAD_DEMO_VIEWS 2
void broome_application_preload_gl_draw_demo (BRenderer *renderer, int width, int height,
                                              guint8 *pixels);

G_END_DECLS
