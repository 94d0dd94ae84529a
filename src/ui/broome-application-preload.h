/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Start-up work that the editor's first frame waits for, begun early on a thread of its own:
 * loading the OpenGL driver (Mesa's, with LLVM for llvmpipe). */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* Starts loading the OpenGL driver on another thread (the first call in a process; later
 * calls do nothing) and returns at once. GDK's own loading of the driver, when the first
 * viewport realizes, then finds it loaded or waits for this to finish it. */
void broome_application_preload_gl (void);

/* Waits for the thread of broome_application_preload_gl() (tests). Returns the path of the
 * driver it loaded, or NULL when none was started or none was found. */
const char *broome_application_preload_gl_wait (void);

G_END_DECLS
