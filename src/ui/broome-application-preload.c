/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading the OpenGL driver and setting up its GLSL compiler ahead of GDK
 * (broome-application-preload.h). */

/* dladdr() is a GNU extension. */
#define _GNU_SOURCE

#include "config.h"

#include <dlfcn.h>
#include <string.h>
/* Only types and names: the calls go through pointers from libEGL itself, never libepoxy,
 * whose dispatch GDK's context on the main thread goes through. */
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "broome-application-preload.h"

typedef struct
{
  char *driver;   /* the file loaded, or NULL */
  gboolean glsl;  /* the GLSL compiler's one-time set-up done */
} Preload;

static GThread *preload_thread;
/* The context that keeps the GLSL compiler's set-up alive (see warm_glsl), for the process. */
static EGLDisplay warm_display;
static EGLContext warm_context;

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

#define WARM_GL_FRAGMENT_SHADER 0x8B30

typedef unsigned int (*CreateShaderFunc) (unsigned int type);
typedef void (*ShaderSourceFunc) (unsigned int shader, int count, const char *const *strings,
                                  const int *lengths);
typedef void (*ShaderFunc) (unsigned int shader);

/* Mesa sets up its GLSL compiler (the built-in functions) at the first shader compiled in the
 * process, ~25 ms of CPU under llvmpipe, and shares it with every context while one lives: done
 * here on a context of this thread's own (EGL, no window) that is kept, the viewports' first
 * compile finds it ready (their programs: ~33 -> ~11 ms). */
static gboolean
warm_glsl (void)
{
  static const char *const source = "#version 330 core\n"
                                     "out vec4 color;\n"
                                     "void main () { color = vec4 (normalize (vec3 (1.0)), 1.0); }\n";
  static const EGLint attributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  void *egl = dlopen ("libEGL.so.1", RTLD_LAZY | RTLD_LOCAL);
  PFNEGLGETPROCADDRESSPROC get_proc;
  PFNEGLQUERYSTRINGPROC query_string;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_display;
  PFNEGLINITIALIZEPROC initialize;
  PFNEGLBINDAPIPROC bind_api;
  PFNEGLCREATECONTEXTPROC create_context;
  PFNEGLMAKECURRENTPROC make_current;
  PFNEGLDESTROYCONTEXTPROC destroy_context;
  PFNEGLTERMINATEPROC terminate;
  PFNEGLRELEASETHREADPROC release_thread;
  CreateShaderFunc create_shader;
  ShaderSourceFunc shader_source;
  ShaderFunc compile_shader, delete_shader;
  const char *extensions;
  EGLDisplay display;
  EGLContext context;
  EGLint major, minor;
  unsigned int shader;

  if (egl == NULL || (get_proc = dlsym (egl, "eglGetProcAddress")) == NULL)
    return FALSE;
  query_string = (PFNEGLQUERYSTRINGPROC) get_proc ("eglQueryString");
  get_display = (PFNEGLGETPLATFORMDISPLAYEXTPROC) get_proc ("eglGetPlatformDisplayEXT");
  initialize = (PFNEGLINITIALIZEPROC) get_proc ("eglInitialize");
  bind_api = (PFNEGLBINDAPIPROC) get_proc ("eglBindAPI");
  create_context = (PFNEGLCREATECONTEXTPROC) get_proc ("eglCreateContext");
  make_current = (PFNEGLMAKECURRENTPROC) get_proc ("eglMakeCurrent");
  destroy_context = (PFNEGLDESTROYCONTEXTPROC) get_proc ("eglDestroyContext");
  terminate = (PFNEGLTERMINATEPROC) get_proc ("eglTerminate");
  release_thread = (PFNEGLRELEASETHREADPROC) get_proc ("eglReleaseThread");
  if (query_string == NULL || get_display == NULL || initialize == NULL || bind_api == NULL
      || create_context == NULL || make_current == NULL || destroy_context == NULL
      || terminate == NULL || release_thread == NULL)
    return FALSE;
  extensions = query_string (EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (extensions == NULL || strstr (extensions, "EGL_MESA_platform_surfaceless") == NULL)
    return FALSE;
  display = get_display (EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (display == EGL_NO_DISPLAY || !initialize (display, &major, &minor))
    return FALSE;
  extensions = query_string (display, EGL_EXTENSIONS);
  context = EGL_NO_CONTEXT;
  if (extensions != NULL && strstr (extensions, "EGL_KHR_no_config_context") != NULL
      && strstr (extensions, "EGL_KHR_surfaceless_context") != NULL && bind_api (EGL_OPENGL_API))
    context = create_context (display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT || !make_current (display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    {
      if (context != EGL_NO_CONTEXT)
        destroy_context (display, context);
      terminate (display);
      release_thread ();
      return FALSE;
    }
  create_shader = (CreateShaderFunc) get_proc ("glCreateShader");
  shader_source = (ShaderSourceFunc) get_proc ("glShaderSource");
  compile_shader = (ShaderFunc) get_proc ("glCompileShader");
  delete_shader = (ShaderFunc) get_proc ("glDeleteShader");
  shader = create_shader != NULL ? create_shader (WARM_GL_FRAGMENT_SHADER) : 0;
  if (shader != 0 && shader_source != NULL && compile_shader != NULL && delete_shader != NULL)
    {
      shader_source (shader, 1, &source, NULL);
      compile_shader (shader);
      delete_shader (shader);
    }
  /* Mesa keeps that set-up only while a context lives: this one stays, current nowhere. */
  make_current (display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  release_thread ();
  warm_display = display;
  warm_context = context;
  return shader != 0;
}

static gpointer
preload_gl_run (gpointer data)
{
  Preload *result = g_new0 (Preload, 1);

  result->driver = load_driver ();
  if (result->driver != NULL)
    result->glsl = warm_glsl ();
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

gboolean
broome_application_preload_gl_warmed (void)
{
  return preload_join ()->glsl;
}
