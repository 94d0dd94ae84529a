/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeViewport's OpenGL side: the window's shared context, the renderer, the frame drawn into
 * the GtkGLArea, its read-back, and how the window is painted under software OpenGL. */

#include "config.h"

#include <epoxy/gl.h>
#include <glib/gi18n.h>
#include <time.h>

#include "broome-frame-log.h"
#include "broome-viewport-private.h"

static GBytes *
load_shader (BShader shader, GError **error)
{
  g_autofree char *path
      = g_strconcat ("/io/github/broome/Broome/shaders/", b_shader_file_name (shader), NULL);
  return g_resources_lookup_data (path, G_RESOURCE_LOOKUP_FLAGS_NONE, error);
}

/* One GL context for the views of a window (GtkGLArea would make one each): Mesa keeps the
 * compiled shader variants, and llvmpipe its JIT code, per context, so four contexts meant
 * compiling everything four times before the first frame, and four sets of driver state
 * behind every frame. Each area still has its own framebuffer in it, and each view its own
 * BRenderer (vertex arrays, instance buffers, grid cache) with the programs shared. The window
 * holds the context; each area holds a reference while it is realized. */
GdkGLContext *
broome_viewport_gl_create_context (GtkGLArea *area, BroomeViewport *self)
{
  GdkWindow *window = gtk_widget_get_window (GTK_WIDGET (area));
  GdkGLContext *context = g_object_get_data (G_OBJECT (window), "broome-gl-context");
  g_autoptr (GError) error = NULL;

  if (context == NULL)
    {
      context = gdk_window_create_gl_context (window, &error);
      if (context != NULL)
        {
          gdk_gl_context_set_required_version (context, 3, 3);
          if (!gdk_gl_context_realize (context, &error))
            g_clear_object (&context);
        }
      if (context == NULL)
        {
          gtk_gl_area_set_error (area, error);
          return NULL;
        }
      g_object_set_data_full (G_OBJECT (window), "broome-gl-context", context, g_object_unref);
    }
  return g_object_ref (context);
}

/* Realized viewports with a renderer: a new one in the same context, or in one that shares
 * objects with theirs, uses its programs instead of compiling its own. */
static GList *drawing_viewports;

static BRenderer *
renderer_to_share (BroomeViewport *self)
{
  GdkGLContext *context = gtk_gl_area_get_context (self->gl_area);
  GdkGLContext *shared = gdk_gl_context_get_shared_context (context);

  for (GList *l = drawing_viewports; l != NULL; l = l->next)
    {
      BroomeViewport *other = l->data;
      GdkGLContext *theirs = gtk_gl_area_get_context (other->gl_area);

      if (other != self && other->renderer != NULL
          && (theirs == context
              || (shared != NULL && gdk_gl_context_get_shared_context (theirs) == shared)))
        return other->renderer;
    }
  return NULL;
}

void
broome_viewport_gl_realize (GtkGLArea *area, BroomeViewport *self)
{
  g_autoptr (GError) error = NULL;
  GBytes *bytes[B_N_SHADERS] = { NULL };
  const char *sources[B_N_SHADERS];
  BRenderer *share;

  gtk_gl_area_make_current (area);
  if (gtk_gl_area_get_error (area) != NULL)
    return;

  share = renderer_to_share (self);
  if (share != NULL)
    {
      self->renderer = b_renderer_new_sharing (share);
      drawing_viewports = g_list_prepend (drawing_viewports, self);
      return;
    }

  for (int i = 0; i < B_N_SHADERS; i++)
    {
      bytes[i] = load_shader (i, &error);
      if (bytes[i] == NULL)
        break;
      /* Resources are NUL-terminated, so the data is a C string. */
      sources[i] = g_bytes_get_data (bytes[i], NULL);
    }
  if (error == NULL)
    self->renderer = b_renderer_new (sources, &error);
  for (int i = 0; i < B_N_SHADERS; i++)
    g_clear_pointer (&bytes[i], g_bytes_unref);

  if (self->renderer != NULL)
    drawing_viewports = g_list_prepend (drawing_viewports, self);
  else
    {
      g_autoptr (GError) shown = g_error_new (
          G_IO_ERROR, G_IO_ERROR_FAILED, _ ("The %s view cannot draw: %s"),
          b_view_label (self->camera.view), error ? error->message : _ ("unknown error"));
      g_warning ("%s", shown->message);
      gtk_gl_area_set_error (area, shown);
    }
}

void
broome_viewport_gl_unrealize (GtkGLArea *area, BroomeViewport *self)
{
  /* There is no renderer when realize failed, so an error here needs no special case. */
  gtk_gl_area_make_current (area);
  drawing_viewports = g_list_remove (drawing_viewports, self);
  g_clear_pointer (&self->renderer, b_renderer_free);
}

static void
draw_frame (BroomeViewport *self, int *fb_width, int *fb_height)
{
  const BScene *scene = self->state ? broome_view_state_get_scene (self->state) : NULL;
  int scale = gtk_widget_get_scale_factor (GTK_WIDGET (self->gl_area));
  BRenderOptions options;
  int width, height;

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
  if (scene == NULL || self->renderer == NULL)
    {
      BColor bg = b_render_background_color ();
      glClearColor (bg.r, bg.g, bg.b, 1);
      glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      return;
    }
  b_render_options_init (&options);
  options.pixel_scale = scale;
  b_renderer_draw (self->renderer, &self->camera, *fb_width, *fb_height, scene, &options);
}

static gint64
process_cpu_us (void)
{
  struct timespec t;

  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &t);
  return (gint64) t.tv_sec * G_USEC_PER_SEC + t.tv_nsec / 1000;
}

gboolean
broome_viewport_gl_render (GtkGLArea *area, GdkGLContext *context, BroomeViewport *self)
{
  int w, h;

  if (gtk_gl_area_get_error (area) != NULL)
    return FALSE;
  if (G_UNLIKELY (broome_frame_log_enabled ()))
    {
      /* Benchmarks: the handler's time including the GL work it queued (glFinish), and the
       * CPU time the process spent meanwhile (llvmpipe's threads included), which waiting for
       * a core on a loaded machine does not inflate. */
      BroomeDocument *document = self->state ? broome_view_state_get_document (self->state) : NULL;
      gint64 start = g_get_monotonic_time (), cpu = process_cpu_us ();
      draw_frame (self, &w, &h);
      glFinish ();
      broome_frame_log ("render", "%d %.9g %" G_GINT64_FORMAT " %d %d %" G_GINT64_FORMAT,
                        self->camera.view,
                        document ? broome_document_get_current_time (document) : 0.0,
                        g_get_monotonic_time () - start, w, h, process_cpu_us () - cpu);
      broome_frame_log_watch (GTK_WIDGET (area), document);
      return TRUE;
    }
  draw_frame (self, &w, &h);
  return TRUE;
}

GBytes *
broome_viewport_read_pixels (BroomeViewport *self, int *width, int *height, GError **error)
{
  GError *gl_error;
  guint8 *data;
  int w, h;

  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), NULL);

  if (!gtk_widget_get_realized (GTK_WIDGET (self->gl_area)))
    {
      g_set_error_literal (error, G_IO_ERROR, G_IO_ERROR_NOT_INITIALIZED,
                           "the viewport is not realized");
      return NULL;
    }
  gtk_gl_area_make_current (self->gl_area);
  if ((gl_error = gtk_gl_area_get_error (self->gl_area)) != NULL)
    {
      g_set_error_literal (error, gl_error->domain, gl_error->code, gl_error->message);
      return NULL;
    }
  gtk_gl_area_attach_buffers (self->gl_area);
  draw_frame (self, &w, &h);
  glFinish ();

  data = g_malloc ((gsize)w * h * 4);
  glPixelStorei (GL_PACK_ALIGNMENT, 1);
  glReadPixels (0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, data);
  *width = w;
  *height = h;
  return g_bytes_new_take (data, (gsize)w * h * 4);
}

/* Mesa's drivers open /dev/dri; NVIDIA's own open /dev/nvidia*. Without either (a container, a
 * virtual machine, CI under Xvfb) OpenGL is llvmpipe. */
static gboolean
software_gl_only (void)
{
  const char *soft = g_getenv ("LIBGL_ALWAYS_SOFTWARE");
  const char *gallium = g_getenv ("GALLIUM_DRIVER");
  g_autoptr (GDir) dri = NULL;
  const char *name;

  if ((soft != NULL && *soft != '\0' && g_strcmp0 (soft, "0") != 0
       && g_ascii_strcasecmp (soft, "false") != 0)
      || g_strcmp0 (gallium, "llvmpipe") == 0 || g_strcmp0 (gallium, "softpipe") == 0)
    return TRUE;
  if (g_file_test ("/dev/nvidia0", G_FILE_TEST_EXISTS))
    return FALSE;
  dri = g_dir_open ("/dev/dri", 0, NULL);
  if (dri != NULL)
    while ((name = g_dir_read_name (dri)) != NULL)
      if (g_str_has_prefix (name, "card") || g_str_has_prefix (name, "renderD"))
        return FALSE;
  return TRUE;
}

void
broome_viewport_choose_window_painting (void)
{
  if (g_getenv ("GDK_GL") == NULL && software_gl_only ())
    g_setenv ("GDK_GL", "software-draw-surface", FALSE);
}
