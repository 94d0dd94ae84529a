/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Start-up work that the editor's first frame waits for, begun early on a thread of its own:
 * loading the OpenGL driver (Mesa's, with LLVM for llvmpipe), then the views' warm-up
 * (broome_viewport_gl_warm_up: their context, programs and shader variants). */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* Starts that work on another thread (the first call in a process; later calls do nothing) and
 * returns at once. The views wait only for the warm-up (the first to realize waits for the
 * context it holds), so the window's own realizing and mapping go on meanwhile; the driver's
 * loading before it needs no wait (a dlopen() of the same file waits inside glibc). */
void broome_application_preload_gl (void);

/* Waits for the thread of broome_application_preload_gl() (tests). Returns the path of the
 * driver it loaded, or NULL when none was started or none was found. */
const char *broome_application_preload_gl_wait (void);

G_END_DECLS
