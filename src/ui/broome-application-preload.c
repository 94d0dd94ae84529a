/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading the OpenGL driver and setting up its GLSL compiler ahead of GDK
 * (broome-application-preload.h). */

/* dladdr() is a GNU extension. */
#define _GNU_SOURCE

#include "config.h"

#include <dlfcn.h>
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "broome-application-preload.h"
#include "demo.h"
#include "scene.h"

typedef struct
{
  char *driver; /* the file loaded, or NULL */
  /* The views' context (see broome_application_preload_gl_take_context), current nowhere, and
   * the renderer that drew the demo in it; EGL_NO_CONTEXT / NULL when it could not be made. */
  EGLDisplay display;
  EGLContext context;
  EGLSurface surface;
  BRenderer *renderer;
  gboolean taken;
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

/* The views' context as BroomeViewport makes its own (broome-viewport-gl.c): OpenGL 3.3 core on
 * EGL without a window system, surfaceless where Mesa offers it, else the default display with a
 * 1x1 pbuffer. Left current on this thread; FALSE when there is none. */
static gboolean
make_context (Preload *p)
{
  static const EGLint context_attribs[] = { EGL_CONTEXT_MAJOR_VERSION,
                                            3,
                                            EGL_CONTEXT_MINOR_VERSION,
                                            3,
                                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                            EGL_NONE };
  static const EGLint config_attribs[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                           EGL_OPENGL_BIT, EGL_NONE };
  static const EGLint pbuffer_attribs[] = { EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE };
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = EGL_NO_CONFIG_KHR;
  EGLSurface surface = EGL_NO_SURFACE;
  EGLContext context;
  EGLint major, minor, n = 0;

  if (epoxy_has_egl_extension (EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
    display = eglGetPlatformDisplayEXT (EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (display == EGL_NO_DISPLAY)
    display = eglGetDisplay (EGL_DEFAULT_DISPLAY);
  if (display == EGL_NO_DISPLAY || !eglInitialize (display, &major, &minor)
      || !eglBindAPI (EGL_OPENGL_API))
    return FALSE;
  if (!epoxy_has_egl_extension (display, "EGL_KHR_no_config_context")
      || !epoxy_has_egl_extension (display, "EGL_KHR_surfaceless_context"))
    if (!eglChooseConfig (display, config_attribs, &config, 1, &n) || n < 1)
      return FALSE;
  context = eglCreateContext (display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT)
    return FALSE;
  if (config != EGL_NO_CONFIG_KHR)
    surface = eglCreatePbufferSurface (display, config, pbuffer_attribs);
  if ((config != EGL_NO_CONFIG_KHR && surface == EGL_NO_SURFACE)
      || !eglMakeCurrent (display, surface, surface, context))
    {
      if (surface != EGL_NO_SURFACE)
        eglDestroySurface (display, surface);
      eglDestroyContext (display, context);
      return FALSE;
    }
  p->display = display;
  p->context = context;
  p->surface = surface;
  return TRUE;
}

/* The views' programs, from the same sources as theirs. */
static BRenderer *
new_renderer (void)
{
  GBytes *bytes[B_N_SHADERS] = { NULL };
  const char *sources[B_N_SHADERS];
  BRenderer *renderer = NULL;
  int i;

  for (i = 0; i < B_N_SHADERS; i++)
    {
      g_autofree char *path
          = g_strconcat ("/io/github/broome/Broome/shaders/", b_shader_file_name (i), NULL);
      bytes[i] = g_resources_lookup_data (path, G_RESOURCE_LOOKUP_FLAGS_NONE, NULL);
      if (bytes[i] == NULL)
        break;
      sources[i] = g_bytes_get_data (bytes[i], NULL);
    }
  if (i == B_N_SHADERS)
    renderer = b_renderer_new (sources, NULL);
  for (i = 0; i < B_N_SHADERS; i++)
    g_clear_pointer (&bytes[i], g_bytes_unref);
  return renderer;
}

/* llvmpipe compiles a shader variant for each program and state (blending, depth, formats) at
 * its first draw, and triangle set-up code for each; Mesa's disk cache keeps only the first
 * kind, and both are kept per context. So the demo is drawn here, into a framebuffer of the
 * views' formats and read back as they read theirs, with every layer the scene has on (ghosts,
 * in-betweens, trail, comparison, gimbal, joints; one of each kind is enough): the window's
 * first frame then finds its variants compiled. Small, since they do not depend on the size. */
void
broome_application_preload_gl_draw_demo (BRenderer *renderer, int width, int height,
                                         guint8 *pixels)
{
  /* The views differ only in uniforms: one orthographic and the perspective one. */
  static const BView views[BROOME_PRELOAD_DEMO_VIEWS] = { B_VIEW_FRONT, B_VIEW_PERSPECTIVE };
  g_autoptr (BDocument) doc = b_demo_load (NULL);
  const BClip *clip;
  BSceneSettings settings;
  BSceneInput input;
  BRenderOptions options;
  BScene *scene;
  BPose *pose;
  GLuint fbo, renderbuffers[2];
  guint n_bones;

  if (doc == NULL)
    return;
  n_bones = b_skeleton_n_bones (doc->skeleton);
  clip = b_document_n_clips (doc) > 0 ? b_document_clip (doc, 0) : NULL;
  pose = b_pose_new (n_bones);
  b_scene_settings_init (&settings);
  settings.onion_scope = B_ONION_SKELETON;
  settings.onion_keys_before = settings.onion_keys_after = 1;
  settings.onion_max_inbetweens = 2;
  settings.compare = settings.gimbal = TRUE;
  input.skeleton = doc->skeleton;
  input.pose = pose;
  input.clip = clip;
  input.time = clip != NULL ? clip->duration / 2 : 0;
  input.selected = n_bones > 1 ? 1 : (int) n_bones - 1;
  input.settings = &settings;
  if (clip != NULL)
    b_sample_clip (doc->skeleton, clip, input.time, -1, NULL, pose);
  else
    b_pose_set_rest (pose, doc->skeleton);
  scene = b_scene_new ();
  b_scene_build (scene, &input);

  glGenFramebuffers (1, &fbo);
  glGenRenderbuffers (2, renderbuffers);
  glBindFramebuffer (GL_FRAMEBUFFER, fbo);
  glBindRenderbuffer (GL_RENDERBUFFER, renderbuffers[0]);
  glRenderbufferStorage (GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                             renderbuffers[0]);
  glBindRenderbuffer (GL_RENDERBUFFER, renderbuffers[1]);
  glRenderbufferStorage (GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                             renderbuffers[1]);
  glBindRenderbuffer (GL_RENDERBUFFER, 0);
  if (glCheckFramebufferStatus (GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE)
    for (guint i = 0; i < G_N_ELEMENTS (views); i++)
      {
        BCamera camera;
        BVec3 min, max;

        b_camera_init (&camera, views[i]);
        if (b_scene_pose_bounds (doc->skeleton, pose, -1, &min, &max))
          b_camera_frame_box (&camera, width, height, min, max);
        b_render_options_init (&options);
        b_renderer_draw (renderer, &camera, width, height, scene, &options);
        glPixelStorei (GL_PACK_ALIGNMENT, 4);
        glReadPixels (0, 0, width, height, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV,
                      pixels + (gsize) i * width * height * 4);
      }
  glBindFramebuffer (GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers (1, &fbo);
  glDeleteRenderbuffers (2, renderbuffers);
  b_scene_free (scene);
  b_pose_free (pose);
}

#define WARM_WIDTH 128
#define WARM_HEIGHT 96

static gpointer
preload_gl_run (gpointer data)
{
  Preload *result = g_new0 (Preload, 1);

  result->display = EGL_NO_DISPLAY;
  result->context = EGL_NO_CONTEXT;
  result->surface = EGL_NO_SURFACE;
  result->driver = load_driver ();
  if (result->driver != NULL && make_context (result))
    {
      result->renderer = new_renderer ();
      if (result->renderer != NULL)
        {
          g_autofree guint8 *pixels
              = g_malloc ((gsize) BROOME_PRELOAD_DEMO_VIEWS * WARM_WIDTH * WARM_HEIGHT * 4);
          broome_application_preload_gl_draw_demo (result->renderer, WARM_WIDTH, WARM_HEIGHT,
                                                   pixels);
          glFinish ();
        }
      /* Handed to the main thread: current nowhere. */
      eglMakeCurrent (result->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglReleaseThread ();
    }
  return result;
}

void
broome_application_preload_gl (void)
{
  if (preload_thread == NULL)
    preload_thread = g_thread_new ("broome-preload", preload_gl_run, NULL);
}

static Preload *
preload_join (void)
{
  static Preload none = { NULL, EGL_NO_DISPLAY, EGL_NO_CONTEXT, EGL_NO_SURFACE, NULL, FALSE };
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
  return preload_join ()->renderer != NULL;
}

gboolean
broome_application_preload_gl_take_context (EGLDisplay *display, EGLContext *context,
                                            EGLSurface *surface, BRenderer **renderer)
{
  Preload *p = preload_join ();

  g_return_val_if_fail (display != NULL && context != NULL && surface != NULL, FALSE);
  g_return_val_if_fail (renderer != NULL, FALSE);

  if (p->taken || p->context == EGL_NO_CONTEXT)
    return FALSE;
  p->taken = TRUE;
  *display = p->display;
  *context = p->context;
  *surface = p->surface;
  *renderer = g_steal_pointer (&p->renderer);
  return TRUE;
}
