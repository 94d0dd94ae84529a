/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An OpenGL 3.3 core context on Mesa's surfaceless EGL platform, made current: the GL tests
 * and benchmarks draw into framebuffer objects of their own, without a display. */
#pragma once

#include <epoxy/egl.h>
#include <glib.h>

/* The attributes of every such context (a second one in the same share group uses them too). */
#define TEST_EGL_CONTEXT_ATTRIBS                                                                   \
  {                                                                                                \
    EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,                                    \
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE             \
  }

/* FALSE with why (allocated) saying what is missing. */
static inline gboolean
test_egl_offscreen_context (EGLDisplay *display_out, EGLContext *context_out, char **why)
{
  static const EGLint attribs[] = TEST_EGL_CONTEXT_ATTRIBS;
  EGLDisplay display;
  EGLContext context;
  EGLint major, minor;

  if (!epoxy_has_egl_extension (EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
    {
      *why = g_strdup ("no EGL_MESA_platform_surfaceless");
      return FALSE;
    }
  display = eglGetPlatformDisplayEXT (EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (display == EGL_NO_DISPLAY || !eglInitialize (display, &major, &minor))
    {
      *why = g_strdup ("eglInitialize failed on the surfaceless platform");
      return FALSE;
    }
  if (!eglBindAPI (EGL_OPENGL_API))
    {
      *why = g_strdup ("no desktop OpenGL through EGL");
      return FALSE;
    }
  /* No config, no surface: the caller draws into its own framebuffer object. */
  context = eglCreateContext (display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (context == EGL_NO_CONTEXT
      || !eglMakeCurrent (display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    {
      *why = g_strdup_printf ("no OpenGL 3.3 core context (EGL error 0x%x)", eglGetError ());
      return FALSE;
    }
  *display_out = display;
  *context_out = context;
  return TRUE;
}
