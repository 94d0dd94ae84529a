/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Start-up work that the editor's first frame waits for, begun early on a thread of its own:
 * loading the OpenGL driver (Mesa's, with LLVM for llvmpipe), then the views' warm-up
 * (broome_viewport_gl_warm_up: their context, programs and shader variants). */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* Starts that work on another thread (the first call in a process; later calls do nothing) and
 * returns at once. The thread works on Mesa's process-wide state, so it is waited for
 * (broome_application_preload_gl_wait) before the views use the context: BroomeWindow does so
 * when it realizes. */
void broome_application_preload_gl (void);

/* Waits for the thread of broome_application_preload_gl() (tests). Returns the path of the
 * driver it loaded, or NULL when none was started or none was found. */
const char *broome_application_preload_gl_wait (void);

G_END_DECLS
