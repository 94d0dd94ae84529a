/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The editor's start-up work done off the path to the first frame (broome-application-preload.h):
 * it still happens, and the application starts it. */
#include "config.h"

#include <dlfcn.h>

#include "broome-application-preload.h"
#include "broome-viewport.h"
#include "test-ui-common.h"

/* The application's startup begins loading the OpenGL driver; once the thread is done, the
 * driver is in the process (RTLD_NOLOAD finds only what is loaded), and with Mesa's EGL the
 * views' warm-up is done too (no viewport exists here: nothing else started it). Before the
 * thread takes the dynamic loader's lock, the startup makes the classes Broome's interface
 * files name known (GtkBuilder would look them up with dlsym, waiting for that lock): some of
 * the window's, the export dialog's and the shortcuts window's, none of which exists here. */
static void
test_preload_gl (void)
{
  static const char *const classes[]
      = { "GtkHeaderBar", "GtkStackSwitcher", "GtkInfoBar", "GtkRevealer", "GtkShortcutsWindow" };
  g_autoptr (BroomeApplication) app = NULL;
  const char *path;
  void *driver;

  if (dlopen ("libGLX_mesa.so.0", RTLD_LAZY | RTLD_NOLOAD) == NULL
      && dlopen ("libGLX_mesa.so.0", RTLD_LAZY) == NULL)
    {
      g_test_skip ("Mesa's GLX library is not installed");
      return;
    }
  for (guint i = 0; i < G_N_ELEMENTS (classes); i++)
    g_assert_cmpuint (g_type_from_name (classes[i]), ==, 0);
  app = test_application_new ();
  for (guint i = 0; i < G_N_ELEMENTS (classes); i++)
    if (g_type_from_name (classes[i]) == 0)
      g_error ("%s is not known after the application's startup", classes[i]);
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
  /* No view exists here, so only the thread can have warmed the views up. */
  g_assert_null (g_type_class_peek (BROOME_TYPE_VIEWPORT));
  if (dlopen ("libEGL_mesa.so.0", RTLD_LAZY) != NULL)
    g_assert_true (broome_viewport_gl_warmed ());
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
