/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The editor's start-up work done off the path to the first frame (broome-application-preload.h):
 * it still happens, and the application starts it. */
#include "config.h"

#include <dlfcn.h>
#include <epoxy/gl.h>
#include <string.h>

#include "broome-application-preload.h"
#include "test-ui-common.h"

#define W 96
#define H 72

/* The views' programs compiled afresh from the resources, as if nothing had been preloaded. */
static BRenderer *
fresh_renderer (void)
{
  GBytes *bytes[B_N_SHADERS];
  const char *sources[B_N_SHADERS];
  g_autoptr (GError) error = NULL;
  BRenderer *renderer;

  for (int i = 0; i < B_N_SHADERS; i++)
    {
      g_autofree char *path
          = g_strconcat ("/io/github/broome/Broome/shaders/", b_shader_file_name (i), NULL);
      bytes[i] = g_resources_lookup_data (path, G_RESOURCE_LOOKUP_FLAGS_NONE, &error);
      g_assert_no_error (error);
      sources[i] = g_bytes_get_data (bytes[i], NULL);
    }
  renderer = b_renderer_new (sources, &error);
  g_assert_no_error (error);
  for (int i = 0; i < B_N_SHADERS; i++)
    g_bytes_unref (bytes[i]);
  return renderer;
}

/* The context and renderer the thread hands over draw on this thread, and exactly what a
 * renderer made here from the same sources draws: the thread's compiling and drawing left
 * nothing behind that changes a frame. */
static void
check_taken_context (void)
{
  EGLDisplay display = EGL_NO_DISPLAY, other_display;
  EGLContext context = EGL_NO_CONTEXT, other_context;
  EGLSurface surface = EGL_NO_SURFACE, other_surface;
  BRenderer *taken = NULL, *other_renderer, *fresh;
  gsize size = (gsize) BROOME_PRELOAD_DEMO_VIEWS * W * H * 4;
  g_autofree guint8 *a = g_malloc0 (size);
  g_autofree guint8 *b = g_malloc0 (size);
  gsize differing = 0;

  g_assert_true (broome_application_preload_gl_take_context (&display, &context, &surface, &taken));
  g_assert_true (context != EGL_NO_CONTEXT);
  g_assert_nonnull (taken);
  /* Once only. */
  g_assert_false (broome_application_preload_gl_take_context (&other_display, &other_context,
                                                              &other_surface, &other_renderer));
  g_assert_false (broome_application_preload_gl_warmed ());
  g_assert_true (eglMakeCurrent (display, surface, surface, context));

  broome_application_preload_gl_draw_demo (taken, W, H, a);
  fresh = fresh_renderer ();
  broome_application_preload_gl_draw_demo (fresh, W, H, b);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
  g_assert_true (memcmp (a, b, size) == 0);
  /* Something was drawn over the background: the pixels of a frame are not all equal. */
  for (gsize i = 4; i < (gsize) W * H * 4; i += 4)
    differing += memcmp (a, a + i, 4) != 0;
  g_assert_cmpuint (differing, >, (gsize) W * H / 50);

  b_renderer_free (fresh);
  b_renderer_free (taken);
  eglMakeCurrent (display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext (display, context);
  if (surface != EGL_NO_SURFACE)
    eglDestroySurface (display, surface);
}

/* The application's startup begins loading the OpenGL driver; once the thread is done, the
 * driver is in the process (RTLD_NOLOAD finds only what is loaded), and with Mesa's EGL the
 * views' context is made, their programs compiled and the demo drawn in it, ready to hand over. */
static void
test_preload_gl (void)
{
  g_autoptr (BroomeApplication) app = NULL;
  const char *path;
  void *driver;

  if (dlopen ("libGLX_mesa.so.0", RTLD_LAZY | RTLD_NOLOAD) == NULL
      && dlopen ("libGLX_mesa.so.0", RTLD_LAZY) == NULL)
    {
      g_test_skip ("Mesa's GLX library is not installed");
      return;
    }
  app = test_application_new ();
  path = broome_application_preload_gl_wait ();
  g_assert_nonnull (path);
  g_assert_true (g_str_has_suffix (path, "_dri.so"));
  g_assert_true (g_file_test (path, G_FILE_TEST_IS_REGULAR));
  driver = dlopen (path, RTLD_NOW | RTLD_NOLOAD);
  g_assert_nonnull (driver);
  dlclose (driver);
  /* Joined once: later calls give the same answer, and a second start does nothing. */
  broome_application_preload_gl ();
  g_assert_true (broome_application_preload_gl_wait () == path);
  /* With Mesa's EGL the thread also made the views' context and drew the demo in it. */
  if (dlopen ("libEGL_mesa.so.0", RTLD_LAZY) != NULL)
    {
      g_assert_true (broome_application_preload_gl_warmed ());
      check_taken_context ();
    }
  else
    g_test_message ("no Mesa EGL: no context made ahead");
}

int
main (int argc, char **argv)
{
  if (!test_gtk_init (&argc, &argv))
    return 0;
  g_test_add_func ("/ui/startup/preload-gl", test_preload_gl);
  return g_test_run ();
}
