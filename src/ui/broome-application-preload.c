/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading the OpenGL driver ahead of GDK (broome-application-preload.h). */

/* dladdr() is a GNU extension. */
#define _GNU_SOURCE

#include "config.h"

#include <dlfcn.h>

#include "broome-application-preload.h"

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
static gpointer
preload_gl_run (gpointer data)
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

void
broome_application_preload_gl (void)
{
  if (preload_thread == NULL)
    preload_thread = g_thread_new ("broome-preload", preload_gl_run, NULL);
}

const char *
broome_application_preload_gl_wait (void)
{
  static char *path;
  static gboolean joined;

  if (preload_thread != NULL && !joined)
    {
      path = g_thread_join (preload_thread);
      joined = TRUE;
    }
  return path;
}
