/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading the OpenGL driver and warming the views' context up ahead of the window
 * (broome-application-preload.h). */

/* dladdr() is a GNU extension. */
#define _GNU_SOURCE

#include "config.h"

#include <dlfcn.h>

#include "broome-application-preload.h"
#include "broome-viewport.h"

typedef struct
{
  char *driver; /* the file loaded, or NULL */
} Preload;

static GThread *preload_thread;

/* Where Mesa's GLX loader looks for its drivers: LIBGL_DRIVERS_PATH when set, else the dri/
 * folder beside its own library (its configured default on Debian and Fedora alike). */
static char **
driver_dirs (void)
{
  const char *env = g_getenv ("LIBGL_DRIVERS_PATH");
  void *glx;
  void *entry;
  Dl_info info;
  char **dirs;

  if (env != NULL && *env != '\0')
    return g_strsplit (env, G_SEARCHPATH_SEPARATOR_S, -1);
  /* glvnd loads the same file later; this reference only keeps it as long as the process. */
  glx = dlopen ("libGLX_mesa.so.0", RTLD_LAZY | RTLD_LOCAL);
  if (glx == NULL)
    return NULL;
  entry = dlsym (glx, "__glx_Main");
  if (entry == NULL || dladdr (entry, &info) == 0 || info.dli_fname == NULL)
    return NULL;
  dirs = g_new0 (char *, 2);
  {
    g_autofree char *lib_dir = g_path_get_dirname (info.dli_fname);
    dirs[0] = g_build_filename (lib_dir, "dri", NULL);
  }
  return dirs;
}

/* The software driver, llvmpipe, is the one Mesa uses under LIBGL_ALWAYS_SOFTWARE, on a virtual
 * X server and without a GPU driver. Mesa builds every Gallium driver into one file (swrast_dri.so
 * and iris_dri.so are links to it, or small files over one libgallium with LLVM), and glibc
 * recognises a loaded file by its inode whatever name opens it, so this also serves a GPU. The
 * flags are those of Mesa's loader, so its dlopen() has nothing left to bind. */
static char *
load_driver (void)
{
  g_auto (GStrv) dirs = driver_dirs ();

  for (guint i = 0; dirs != NULL && dirs[i] != NULL; i++)
    {
      g_autofree char *path = g_build_filename (dirs[i], "swrast_dri.so", NULL);
      if (dlopen (path, RTLD_NOW | RTLD_GLOBAL) != NULL)
        return g_steal_pointer (&path);
    }
  return NULL;
}

static gpointer
preload_gl_run (gpointer data)
{
  Preload *result = g_new0 (Preload, 1);

  result->driver = load_driver ();
  /* The views' context, programs and shader variants (broome-viewport.h), while the window
   * is built. Once per process: a view that realizes first makes the context itself. */
  if (result->driver != NULL)
    broome_viewport_gl_warm_up ();
  return result;
}

void
broome_application_preload_gl (void)
{
  if (preload_thread == NULL)
    preload_thread = g_thread_new ("broome-preload", preload_gl_run, NULL);
}

static const Preload *
preload_join (void)
{
  static const Preload none;
  static Preload *result;

  if (preload_thread != NULL && result == NULL)
    result = g_thread_join (preload_thread);
  return result != NULL ? result : &none;
}

const char *
broome_application_preload_gl_wait (void)
{
  return preload_join ()->driver;
}
