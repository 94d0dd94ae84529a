/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Start-up work that the editor's first frame waits for, begun early on a thread of its own:
 * loading the OpenGL driver (Mesa's, with LLVM for llvmpipe) and setting up its GLSL compiler. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* Starts that work on another thread (the first call in a process; later calls do nothing) and
 * returns at once. GDK's own loading of the driver, when the first viewport realizes, then
 * finds it loaded. The thread works on Mesa's process-wide state on a context of its own, so
 * it is waited for (broome_application_preload_gl_wait) before GDK creates its first context:
 * BroomeWindow does so when it realizes. */
void broome_application_preload_gl (void);

/* Waits for the thread of broome_application_preload_gl() (tests). Returns the path of the
 * driver it loaded, or NULL when none was started or none was found. */
const char *broome_application_preload_gl_wait (void);
/* Waits as broome_application_preload_gl_wait() does; TRUE when the thread also compiled a shader
 * on the EGL context it keeps, which leaves the GLSL compiler set up for GDK's contexts. */
gboolean broome_application_preload_gl_warmed (void);

G_END_DECLS
