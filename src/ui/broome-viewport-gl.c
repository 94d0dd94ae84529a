/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeViewport's OpenGL side: the process's offscreen context, each view's framebuffer and
 * renderer, the frame drawn into it and read back into the cairo image the area paints. */

#include "config.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <glib/gi18n.h>
#include <string.h>
#include <time.h>

#include "broome-frame-log.h"
#include "broome-viewport-private.h"
#include "demo.h"

/* Why the views draw offscreen and hand GTK a picture, instead of being GtkGLAreas: a single
 * GtkGLArea makes GDK paint its whole toplevel through OpenGL, every widget's cairo drawing
 * uploaded as a texture and the window's full back buffer swapped at every frame. Under Mesa's
 * software renderer that swap is a copy of the whole window through shared memory, and it
 * took more than half of the editor's main thread during playback (more than the four views'
 * own drawing). Read back, a view costs one copy of its own pixels, and GTK repaints only the
 * areas that changed, with cairo.
 *
 * One context for the process, on EGL without a window system (surfaceless where Mesa offers
 * it): llvmpipe keeps compiled shader variants per context, so one context compiles each once.
 * Each view has its framebuffer in it, and its own BRenderer (vertex arrays, instance buffers,
 * background cache) with the programs shared. */
typedef struct
{
  EGLDisplay display;
  EGLContext context;
  EGLSurface surface; /* EGL_NO_SURFACE with EGL_KHR_surfaceless_context */
  GError *error;
  gboolean tried;
} Offscreen;

static Offscreen offscreen = { EGL_NO_DISPLAY, EGL_NO_CONTEXT, EGL_NO_SURFACE, NULL, FALSE };
/* Held while a thread sets the context up or warms it (broome_viewport_gl_warm_up). */
static GMutex offscreen_lock;
/* The renderer the warm-up compiled the programs in, which the first view shares. */
static BRenderer *warm_renderer;
static gboolean warmed;
/* once per process, after the first frame */
static gboolean warmed_every_path;

static gboolean
offscreen_fail (const char *what)
{
  offscreen.error = g_error_new (G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED, "%s (EGL error 0x%x)", what,
                                 eglGetError ());
  return FALSE;
}

static gboolean
offscreen_create (void)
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
  EGLConfig config = EGL_NO_CONFIG_KHR;
  EGLint major, minor, n = 0;

  if (epoxy_has_egl_extension (EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
    offscreen.display
        = eglGetPlatformDisplayEXT (EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (offscreen.display == EGL_NO_DISPLAY)
    offscreen.display = eglGetDisplay (EGL_DEFAULT_DISPLAY);
  if (offscreen.display == EGL_NO_DISPLAY || !eglInitialize (offscreen.display, &major, &minor))
    return offscreen_fail (_ ("EGL cannot be initialised"));
  if (!eglBindAPI (EGL_OPENGL_API))
    return offscreen_fail (_ ("EGL offers no desktop OpenGL"));
  if (!epoxy_has_egl_extension (offscreen.display, "EGL_KHR_no_config_context")
      || !epoxy_has_egl_extension (offscreen.display, "EGL_KHR_surfaceless_context"))
    if (!eglChooseConfig (offscreen.display, config_attribs, &config, 1, &n) || n < 1)
      return offscreen_fail (_ ("EGL has no configuration for offscreen OpenGL"));
  offscreen.context
      = eglCreateContext (offscreen.display, config, EGL_NO_CONTEXT, context_attribs);
  if (offscreen.context == EGL_NO_CONTEXT)
    return offscreen_fail (_ ("no OpenGL 3.3 core context"));
  if (config != EGL_NO_CONFIG_KHR)
    {
      offscreen.surface = eglCreatePbufferSurface (offscreen.display, config, pbuffer_attribs);
      if (offscreen.surface == EGL_NO_SURFACE)
        return offscreen_fail (_ ("EGL cannot make an offscreen surface"));
    }
  return TRUE;
}

/* Makes the context on the first call (offscreen_lock held); TRUE when this call made it. */
static gboolean
create_once (void)
{
  if (offscreen.tried)
    return FALSE;
  offscreen.tried = TRUE;
  return offscreen_create ();
}

/* Makes the views' context current; FALSE (error set) when there is none. */
static gboolean
make_current (GError **error)
{
  g_mutex_lock (&offscreen_lock);
  create_once ();
  g_mutex_unlock (&offscreen_lock);
  /* Current already from the last view drawn: nothing else in the process makes one. */
  if (offscreen.error == NULL && eglGetCurrentContext () != offscreen.context
      && !eglMakeCurrent (offscreen.display, offscreen.surface, offscreen.surface,
                          offscreen.context))
    offscreen_fail (_ ("the OpenGL context cannot be made current"));
  if (offscreen.error != NULL)
    {
      g_propagate_error (error, g_error_copy (offscreen.error));
      return FALSE;
    }
  return TRUE;
}

static GBytes *
load_shader (BShader shader, GError **error)
{
  g_autofree char *path
      = g_strconcat ("/io/github/broome/Broome/shaders/", b_shader_file_name (shader), NULL);
  return g_resources_lookup_data (path, G_RESOURCE_LOOKUP_FLAGS_NONE, error);
}

/* Realized viewports with a renderer: a new one shares its programs. */
static GList *drawing_viewports;

/* A renderer with the programs compiled, in the current context. */
static BRenderer *
compile_renderer (GError **error)
{
  GBytes *bytes[B_N_SHADERS] = { NULL };
  const char *sources[B_N_SHADERS];
  BRenderer *renderer = NULL;

  for (int i = 0; i < B_N_SHADERS; i++)
    {
      bytes[i] = load_shader (i, error);
      if (bytes[i] == NULL)
        break;
      /* Resources are NUL-terminated, so the data is a C string. */
      sources[i] = g_bytes_get_data (bytes[i], NULL);
    }
  if (bytes[B_N_SHADERS - 1] != NULL)
    renderer = b_renderer_new (sources, error);
  for (int i = 0; i < B_N_SHADERS; i++)
    g_clear_pointer (&bytes[i], g_bytes_unref);
  return renderer;
}

static BRenderer *
new_renderer (GError **error)
{
  BRenderer *renderer;

  if (drawing_viewports != NULL)
    return b_renderer_new_sharing (((BroomeViewport *) drawing_viewports->data)->renderer);
  if (warm_renderer == NULL)
    return compile_renderer (error);
  /* The first view takes over the warm-up's programs (a renderer keeps what it shares). */
  renderer = b_renderer_new_sharing (warm_renderer);
  g_clear_pointer (&warm_renderer, b_renderer_free);
  return renderer;
}

/* The framebuffers the views draw into, by size. A view's frame is read back as soon as it is
 * drawn, and the next one starts from the renderer's own caches, so views of one size take
 * turns in one framebuffer: fresh memory is dear (under this machine's virtualisation a page
 * costs ~15 us the first time it is touched), and four views' colour and depth buffers of
 * their own cost more at start-up than drawing in them. Three sizes are kept: the four views
 * of a window may differ by a pixel, and one of them may be maximised. */
#define N_TARGETS 3

typedef struct
{
  GLuint fbo, renderbuffers[2]; /* colour, depth */
  int width, height;
  guint64 used;
} Target;

static Target targets[N_TARGETS];
static guint64 targets_clock;

static void
target_clear (Target *t)
{
  if (t->fbo == 0)
    return;
  glDeleteFramebuffers (1, &t->fbo);
  glDeleteRenderbuffers (2, t->renderbuffers);
  *t = (Target){ 0 };
}

/* Binds a framebuffer of width x height with colour and depth (the one least recently used
 * makes way for a new size); FALSE if the driver cannot complete it. */
static gboolean
bind_target (int width, int height)
{
  Target *t = NULL;

  for (guint i = 0; i < N_TARGETS && t == NULL; i++)
    if (targets[i].fbo != 0 && targets[i].width == width && targets[i].height == height)
      t = &targets[i];
  if (t == NULL)
    {
      t = &targets[0];
      for (guint i = 1; i < N_TARGETS; i++)
        if (targets[i].used < t->used)
          t = &targets[i];
      target_clear (t);
      glGenFramebuffers (1, &t->fbo);
      glGenRenderbuffers (2, t->renderbuffers);
      glBindFramebuffer (GL_FRAMEBUFFER, t->fbo);
      glBindRenderbuffer (GL_RENDERBUFFER, t->renderbuffers[0]);
      glRenderbufferStorage (GL_RENDERBUFFER, GL_RGBA8, width, height);
      glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                 t->renderbuffers[0]);
      glBindRenderbuffer (GL_RENDERBUFFER, t->renderbuffers[1]);
      glRenderbufferStorage (GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
      glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                 t->renderbuffers[1]);
      glBindRenderbuffer (GL_RENDERBUFFER, 0);
      t->width = width;
      t->height = height;
    }
  t->used = ++targets_clock;
  glBindFramebuffer (GL_FRAMEBUFFER, t->fbo);
  return glCheckFramebufferStatus (GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

/* The warm-up's framebuffer: small, and of no power-of-two side, as a view's are (llvmpipe
 * compiles the texture copies of the caches apart for those). */
#define WARM_WIDTH 66
#define WARM_HEIGHT 50

static gpointer
load_demo (gpointer data)
{
  return b_demo_load (NULL);
}

/* The demo the warm-ups draw, loaded once: loaded again for the warm-up after the first frame,
 * its new tracks' serials made the timeline draw its kept rows again at the first click
 * (b_track_serial_latest). NULL if it cannot be loaded. */
static const BDocument *
warm_up_document (void)
{
  static GOnce once = G_ONCE_INIT;

  return g_once (&once, load_demo, NULL);
}

/* Draws what a view's frames draw, so that llvmpipe compiles its shader variants (per program
 * and state: blending, depth, formats) here: the demo's pose with ghosts of each kind (two
 * in-betweens are enough), the comparison, the trail, gimbal rings and axes of a selected
 * bone, into a small framebuffer of the views' formats, in a perspective and an ortho view,
 * along each path renderer-under-pose.c takes (the caches made, used, repaired, passed by). */
static void
draw_warm_up_frames (BRenderer *renderer, gboolean every_path)
{
  /* The times drawn and how many times each: a frame drawn directly, then into the caches,
   * then from them; then, with every_path, a jump (the trail's colours change all along: drawn
   * directly, from the grid's cache), the same frame again (the background drawn again whole)
   * and a step of playback (the background and the ghosts drawn again in a rectangle). */
  static const struct
  {
    double time;
    int passes;
  } steps[] = { { 0.5, 3 }, { 0.05, 2 }, { 0.05 + 1 / 60.0, 1 } };
  const BDocument *doc = warm_up_document ();
  g_autoptr (BScene) scene = b_scene_new ();
  const BClip *clip = doc != NULL && doc->clips->len > 0 ? b_document_clip (doc, 0) : NULL;
  BSceneSettings settings;
  BSceneInput input = { 0 };
  BRenderOptions options;
  BCamera camera;
  BPose *pose;
  BVec3 min, max;

  if (clip == NULL)
    return;
  pose = b_pose_new (b_skeleton_n_bones (doc->skeleton));
  b_scene_settings_init (&settings);
  settings.onion_scope = B_ONION_SKELETON;
  settings.onion_keys_before = settings.onion_keys_after = 1;
  settings.onion_inbetweens = TRUE;
  settings.onion_max_inbetweens = 2;
  settings.compare = settings.gimbal = settings.selected_axes = TRUE;
  input = (BSceneInput){ doc->skeleton, pose, clip, 0, 1, &settings };

  if (bind_target (WARM_WIDTH, WARM_HEIGHT))
    for (int view = 0; view < 2; view++)
      for (guint step = 0; step < (every_path ? G_N_ELEMENTS (steps) : 1); step++)
        {
          input.time = b_clip_map_time (clip, steps[step].time);
          b_sample_clip (doc->skeleton, clip, input.time, -1, NULL, pose);
          b_scene_build (scene, &input);
          if (step == 0)
            {
              b_camera_init (&camera, view == 0 ? B_VIEW_PERSPECTIVE : B_VIEW_FRONT);
              if (b_scene_pose_bounds (doc->skeleton, pose, -1, &min, &max))
                b_camera_frame_box (&camera, WARM_WIDTH, WARM_HEIGHT, min, max);
            }
          b_render_options_init (&options);
          for (int pass = 0; pass < steps[step].passes; pass++)
            b_renderer_draw (renderer, &camera, WARM_WIDTH, WARM_HEIGHT, scene, &options);
        }
  glFinish ();
  glBindFramebuffer (GL_FRAMEBUFFER, 0);
  b_pose_free (pose);
}

void
broome_viewport_gl_warm_up (void)
{
  g_mutex_lock (&offscreen_lock);
  if (create_once ()
      && eglMakeCurrent (offscreen.display, offscreen.surface, offscreen.surface,
                         offscreen.context))
    {
      warm_renderer = compile_renderer (NULL);
      if (warm_renderer != NULL)
        draw_warm_up_frames (warm_renderer, FALSE);
      /* Free for the views on the main thread. */
      eglMakeCurrent (offscreen.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      warmed = warm_renderer != NULL;
    }
  g_mutex_unlock (&offscreen_lock);
}

gboolean
broome_viewport_gl_warmed (void)
{
  return warmed;
}

/* The paths the start-up's warm-up leaves out, which the first click on the timeline or the
 * first frames of playback take: compiled here, after the first frame (~40 ms of llvmpipe's
 * compiler that start-up would wait for), with a renderer of their own. */
static gboolean
warm_up_every_path (gpointer data)
{
  BRenderer *renderer;

  if (drawing_viewports == NULL || !make_current (NULL))
    return G_SOURCE_REMOVE;
  renderer = b_renderer_new_sharing (((BroomeViewport *) drawing_viewports->data)->renderer);
  draw_warm_up_frames (renderer, TRUE);
  b_renderer_free (renderer);
  return G_SOURCE_REMOVE;
}

void
broome_viewport_gl_realize (GtkWidget *area, BroomeViewport *self)
{
  g_autoptr (GError) error = NULL;

  g_clear_error (&self->error);
  if (make_current (&error))
    self->renderer = new_renderer (&error);
  if (self->renderer != NULL)
    {
      drawing_viewports = g_list_prepend (drawing_viewports, self);
      return;
    }
  self->error = g_error_new (G_IO_ERROR, G_IO_ERROR_FAILED, _ ("The %s view cannot draw: %s"),
                             b_view_label (self->camera.view),
                             error ? error->message : _ ("unknown error"));
  g_warning ("%s", self->error->message);
}

void
broome_viewport_gl_unrealize (GtkWidget *area, BroomeViewport *self)
{
  drawing_viewports = g_list_remove (drawing_viewports, self);
  if (self->renderer != NULL && make_current (NULL))
    {
      g_clear_pointer (&self->renderer, b_renderer_free);
      if (drawing_viewports == NULL)
        for (guint i = 0; i < N_TARGETS; i++)
          target_clear (&targets[i]);
    }
  g_clear_pointer (&self->image, cairo_surface_destroy);
}

static gint64
process_cpu_us (void)
{
  struct timespec t;

  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &t);
  return (gint64) t.tv_sec * G_USEC_PER_SEC + t.tv_nsec / 1000;
}

/* Draws the current frame into the view's framebuffer, left bound, without the onion skin's
 * ghosts unless `ghosts`; FALSE (error set) when there is nothing to draw with. */
static gboolean
draw_frame (BroomeViewport *self, gboolean ghosts, int *fb_width, int *fb_height, GError **error)
{
  const BScene *scene = self->state ? broome_view_state_get_scene (self->state) : NULL;
  int scale = gtk_widget_get_scale_factor (GTK_WIDGET (self->area));
  BRenderOptions options;
  int width, height;

  if (self->error != NULL)
    {
      g_propagate_error (error, g_error_copy (self->error));
      return FALSE;
    }
  if (self->renderer == NULL)
    {
      g_set_error_literal (error, G_IO_ERROR, G_IO_ERROR_NOT_INITIALIZED,
                           "the viewport is not realized");
      return FALSE;
    }
  if (!make_current (error))
    return FALSE;
  broome_viewport_widget_size (self, &width, &height);
  if (!self->framed && scene != NULL && width > 1 && height > 1)
    {
      BVec3 min, max;
      if (broome_viewport_pose_bounds (self, -1, &min, &max))
        b_camera_frame_box (&self->camera, width, height, min, max);
      self->framed = TRUE;
    }
  *fb_width = width * scale;
  *fb_height = height * scale;
  if (!bind_target (*fb_width, *fb_height))
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED,
                   _ ("The %s view cannot make a %d×%d framebuffer"),
                   b_view_label (self->camera.view), *fb_width, *fb_height);
      return FALSE;
    }

  if (scene == NULL)
    {
      BColor bg = b_render_background_color ();
      glClearColor (bg.r, bg.g, bg.b, 1);
      glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
  else
    {
      b_render_options_init (&options);
      options.pixel_scale = scale;
      options.ghosts = ghosts;
      b_renderer_draw (self->renderer, &self->camera, *fb_width, *fb_height, scene, &options);
    }
  return TRUE;
}

/* Whether the views' context reads back with GL_MESA_pack_invert (-1: not asked yet). */
static int has_pack_invert = -1;

/* Renders into the picture the area paints (top row first, as cairo has it). */
static void
render_image (BroomeViewport *self)
{
  g_autoptr (GError) error = NULL;
  BroomeDocument *document = self->state ? broome_view_state_get_document (self->state) : NULL;
  int scale = gtk_widget_get_scale_factor (GTK_WIDGET (self->area));
  gint64 start = 0, cpu = 0;
  int w, h, stride;
  guint8 *dst;
  gboolean pack_invert;
  /* the ghosts wait a frame after a jump of the time (broome_view_state_get_ghosts_wait) */
  gboolean ghosts;

  if (G_UNLIKELY (broome_frame_log_enabled ()))
    {
      start = g_get_monotonic_time ();
      cpu = process_cpu_us ();
    }
  /* the scene first: building it is what tells whether the ghosts wait */
  if (self->state != NULL)
    broome_view_state_get_scene (self->state);
  ghosts = self->state == NULL || !broome_view_state_get_ghosts_wait (self->state);
  if (!draw_frame (self, ghosts, &w, &h, &error))
    {
      if (self->error == NULL)
        self->error = g_steal_pointer (&error);
      return;
    }
  if (has_pack_invert < 0)
    has_pack_invert = epoxy_has_gl_extension ("GL_MESA_pack_invert");
  pack_invert = has_pack_invert > 0;
  if (self->image == NULL || cairo_image_surface_get_width (self->image) != w
      || cairo_image_surface_get_height (self->image) != h)
    {
      g_clear_pointer (&self->image, cairo_surface_destroy);
      self->image = cairo_image_surface_create (CAIRO_FORMAT_RGB24, w, h);
      self->row = g_realloc (self->row, (gsize) w * 4);
    }
  cairo_surface_set_device_scale (self->image, scale, scale);
  cairo_surface_flush (self->image);
  dst = cairo_image_surface_get_data (self->image);
  stride = cairo_image_surface_get_stride (self->image);
  /* Straight into the picture (cairo's pixels are native-endian xRGB words), top row first:
   * GL's come bottom-up, which Mesa's pack_invert turns as it copies; without it the rows are
   * turned here. */
  glPixelStorei (GL_PACK_ALIGNMENT, 4);
  glPixelStorei (GL_PACK_ROW_LENGTH, stride / 4);
  if (pack_invert)
    glPixelStorei (GL_PACK_INVERT_MESA, GL_TRUE);
  glReadPixels (0, 0, w, h, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, dst);
  glPixelStorei (GL_PACK_ROW_LENGTH, 0);
  if (pack_invert)
    glPixelStorei (GL_PACK_INVERT_MESA, GL_FALSE);
  else
    for (int y = 0; y < h / 2; y++)
      {
        guint8 *top = dst + (gsize) y * stride, *bottom = dst + (gsize) (h - 1 - y) * stride;

        memcpy (self->row, top, (gsize) w * 4);
        memcpy (top, bottom, (gsize) w * 4);
        memcpy (bottom, self->row, (gsize) w * 4);
      }
  cairo_surface_mark_dirty (self->image);
  if (!warmed_every_path)
    {
      warmed_every_path = TRUE;
      g_idle_add_full (G_PRIORITY_LOW, warm_up_every_path, NULL, NULL);
    }
  if (G_UNLIKELY (broome_frame_log_enabled ()))
    {
      /* Benchmarks: the view's drawing and its read-back (which waits for the GL work), and
       * the CPU time the process spent meanwhile (llvmpipe's threads included), which waiting
       * for a core on a loaded machine does not inflate; last, whether it drew the ghosts. */
      broome_frame_log ("render", "%d %.9g %" G_GINT64_FORMAT " %d %d %" G_GINT64_FORMAT " %d",
                        self->camera.view,
                        document ? broome_document_get_current_time (document) : 0.0,
                        g_get_monotonic_time () - start, w, h, process_cpu_us () - cpu, ghosts);
      broome_frame_log_watch (GTK_WIDGET (self->area), document);
    }
}

static void
draw_error (GtkWidget *area, cairo_t *cr, const char *message)
{
  GtkStyleContext *style = gtk_widget_get_style_context (area);
  int width = gtk_widget_get_allocated_width (area);
  int height = gtk_widget_get_allocated_height (area);
  g_autoptr (PangoLayout) layout = gtk_widget_create_pango_layout (area, message);
  int lw, lh;

  gtk_render_background (style, cr, 0, 0, width, height);
  pango_layout_set_width (layout, MAX (1, width - 24) * PANGO_SCALE);
  pango_layout_set_wrap (layout, PANGO_WRAP_WORD_CHAR);
  pango_layout_set_alignment (layout, PANGO_ALIGN_CENTER);
  pango_layout_get_pixel_size (layout, &lw, &lh);
  gtk_render_layout (style, cr, 12, MAX (0, (height - lh) / 2), layout);
}

gboolean
broome_viewport_gl_draw (GtkWidget *area, cairo_t *cr, BroomeViewport *self)
{
  int scale = gtk_widget_get_scale_factor (area);
  int w, h;

  broome_viewport_widget_size (self, &w, &h);
  if (self->error == NULL
      && (self->dirty || self->image == NULL
          || cairo_image_surface_get_width (self->image) != w * scale
          || cairo_image_surface_get_height (self->image) != h * scale))
    {
      render_image (self);
      self->dirty = FALSE;
      if (self->error == NULL)
        g_signal_emit_by_name (self, "rendered");
    }
  if (self->error != NULL)
    {
      draw_error (area, cr, self->error->message);
      return TRUE;
    }
  cairo_set_source_surface (cr, self->image, 0, 0);
  cairo_set_operator (cr, CAIRO_OPERATOR_SOURCE);
  cairo_paint (cr);
  return TRUE;
}

const GError *
broome_viewport_get_error (BroomeViewport *self)
{
  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), NULL);
  return self->error;
}

GBytes *
broome_viewport_read_pixels (BroomeViewport *self, int *width, int *height, GError **error)
{
  guint8 *data;
  int w, h;

  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), NULL);

  if (!gtk_widget_get_realized (GTK_WIDGET (self->area)))
    {
      g_set_error_literal (error, G_IO_ERROR, G_IO_ERROR_NOT_INITIALIZED,
                           "the viewport is not realized");
      return NULL;
    }
  if (!draw_frame (self, TRUE, &w, &h, error))
    return NULL;
  glFinish ();
  data = g_malloc ((gsize) w * h * 4);
  glPixelStorei (GL_PACK_ALIGNMENT, 1);
  glReadPixels (0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, data);
  *width = w;
  *height = h;
  return g_bytes_new_take (data, (gsize) w * h * 4);
}
