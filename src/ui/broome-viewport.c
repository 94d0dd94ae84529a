/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeViewport: a GtkGLArea drawing the shared scene with its own camera and renderer. */

#include "config.h"

#include <epoxy/gl.h>
#include <glib/gi18n.h>
#include <math.h>
#include <time.h>

#include "broome-frame-log.h"
#include "broome-rotate-drag.h"
#include "broome-viewport.h"
#include "renderer.h"

#define CLICK_SLOP 4.0

typedef enum
{
  DRAG_NONE,
  DRAG_CLICK, /* left button down, not yet moved: a pick on release */
  DRAG_ORBIT,
  DRAG_PAN,
  DRAG_ZOOM,
  DRAG_ROTATE, /* the rotate tool: a left drag turns the selected bone */
} DragMode;

struct _BroomeViewport
{
  GtkOverlay parent_instance;

  /* template widgets */
  GtkGLArea *gl_area;
  GtkLabel *view_label;
  GtkToggleButton *maximize_button;
  GtkImage *maximize_image;

  /* owned */
  BroomeViewState *state;
  BRenderer *renderer;

  BCamera camera;
  gboolean framed; /* the first frame-all waits for a real size */
  gboolean maximized;
  gulong invalidated_id;
  gulong reset_id;

  DragMode drag;
  double press_x, press_y;
  double last_x, last_y;
  BroomeRotateDrag rotate; /* active during a rotate-tool drag or after R until a click */
};

G_DEFINE_FINAL_TYPE (BroomeViewport, broome_viewport, GTK_TYPE_OVERLAY)

/* The view turning a bone after R: a click or Escape in any view ends it (the pointer may have
 * wandered into another). */
static BroomeViewport *modal_rotation;

enum
{
  PROP_0,
  PROP_VIEW,
  PROP_VIEW_STATE,
  PROP_MAXIMIZED,
  N_PROPS
};

static GParamSpec *properties[N_PROPS];

static void
update_labels (BroomeViewport *self)
{
  const char *name = b_view_label (self->camera.view);
  g_autofree char *view_name = g_strdup_printf (_ ("%s view"), name);
  g_autofree char *button_name = NULL;

  gtk_label_set_text (self->view_label, name);
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->gl_area)), view_name);
  if (self->maximized)
    button_name = g_strdup_printf (_ ("Restore the four views from %s"), name);
  else
    button_name = g_strdup_printf (_ ("Maximise the %s view"), name);
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->maximize_button)), button_name);
}

static void
widget_size (BroomeViewport *self, int *width, int *height)
{
  *width = MAX (1, gtk_widget_get_allocated_width (GTK_WIDGET (self->gl_area)));
  *height = MAX (1, gtk_widget_get_allocated_height (GTK_WIDGET (self->gl_area)));
}

static void
queue_render (BroomeViewport *self)
{
  gtk_gl_area_queue_render (self->gl_area);
}

/* Bounds of the pose to frame; FALSE with nothing to frame. */
static gboolean
pose_bounds (BroomeViewport *self, int bone, BVec3 *min, BVec3 *max)
{
  BroomeDocument *document = self->state ? broome_view_state_get_document (self->state) : NULL;

  if (document == NULL)
    return FALSE;
  return b_scene_pose_bounds (broome_document_get_skeleton (document),
                              broome_document_get_pose (document), bone, min, max);
}

static void
frame_bone (BroomeViewport *self, int bone)
{
  BVec3 min, max;
  int width, height;

  widget_size (self, &width, &height);
  if (pose_bounds (self, bone, &min, &max))
    b_camera_frame_box (&self->camera, width, height, min, max);
  queue_render (self);
}

void
broome_viewport_frame_all (BroomeViewport *self)
{
  g_return_if_fail (BROOME_IS_VIEWPORT (self));
  frame_bone (self, -1);
}

void
broome_viewport_frame_selected (BroomeViewport *self)
{
  BroomeDocument *document;

  g_return_if_fail (BROOME_IS_VIEWPORT (self));
  document = self->state ? broome_view_state_get_document (self->state) : NULL;
  frame_bone (self, document ? broome_document_get_selected_bone (document) : -1);
}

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
static GdkGLContext *
on_gl_area_create_context (GtkGLArea *area, BroomeViewport *self)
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

static void
on_gl_area_realize (GtkGLArea *area, BroomeViewport *self)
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

static void
on_gl_area_unrealize (GtkGLArea *area, BroomeViewport *self)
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

  widget_size (self, &width, &height);
  if (!self->framed && scene != NULL && width > 1 && height > 1)
    {
      BVec3 min, max;
      if (pose_bounds (self, -1, &min, &max))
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

static gboolean
on_gl_area_render (GtkGLArea *area, GdkGLContext *context, BroomeViewport *self)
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

int
broome_viewport_pick (BroomeViewport *self, double x, double y)
{
  BroomeDocument *document;
  int width, height;

  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), -1);
  document = self->state ? broome_view_state_get_document (self->state) : NULL;
  if (document == NULL)
    return -1;
  widget_size (self, &width, &height);
  return b_scene_pick (&self->camera, width, height, broome_document_get_skeleton (document),
                       broome_document_get_pose (document), x, y);
}

/* The window's "Rotate tool" toggle (win.rotate-tool), if the window has one. */
static gboolean
rotate_tool_active (BroomeViewport *self)
{
  GtkWidget *toplevel = gtk_widget_get_toplevel (GTK_WIDGET (self));
  GActionGroup *group = gtk_widget_get_action_group (toplevel, "win");
  g_autoptr (GVariant) state = NULL;

  if (group == NULL || !g_action_group_has_action (group, "rotate-tool"))
    return FALSE;
  state = g_action_group_get_action_state (group, "rotate-tool");
  return state != NULL && g_variant_is_of_type (state, G_VARIANT_TYPE_BOOLEAN)
         && g_variant_get_boolean (state);
}

static gboolean
begin_rotate_at (BroomeViewport *self, double x, double y)
{
  BroomeDocument *document = self->state ? broome_view_state_get_document (self->state) : NULL;
  int width, height;

  if (document == NULL)
    return FALSE;
  widget_size (self, &width, &height);
  return broome_rotate_drag_begin (&self->rotate, document, &self->camera, width, height, x, y);
}

static gboolean
on_gl_area_button_press_event (GtkWidget *widget, GdkEventButton *event, BroomeViewport *self)
{
  gboolean shift = (event->state & GDK_SHIFT_MASK) != 0;
  gboolean alt = (event->state & GDK_MOD1_MASK) != 0;
  gboolean ctrl = (event->state & GDK_CONTROL_MASK) != 0;

  if (event->type != GDK_BUTTON_PRESS)
    return GDK_EVENT_PROPAGATE;
  gtk_widget_grab_focus (widget);
  if (modal_rotation != NULL)
    {
      /* R's rotation: the left button keeps it, any other drops it. */
      BroomeViewport *rotating = modal_rotation;
      modal_rotation = NULL;
      broome_rotate_drag_end (&rotating->rotate, event->button == GDK_BUTTON_PRIMARY);
      return GDK_EVENT_STOP;
    }

  self->press_x = self->last_x = event->x;
  self->press_y = self->last_y = event->y;
  if (event->button == GDK_BUTTON_MIDDLE || (event->button == GDK_BUTTON_PRIMARY && alt))
    {
      /* Ortho views cannot orbit, so a plain middle drag pans them (as the Side or Top view
       * would otherwise ignore the most common gesture). */
      if (ctrl)
        self->drag = DRAG_ZOOM;
      else if (shift || b_camera_is_ortho (&self->camera))
        self->drag = DRAG_PAN;
      else
        self->drag = DRAG_ORBIT;
    }
  else if (event->button == GDK_BUTTON_PRIMARY && rotate_tool_active (self)
           && begin_rotate_at (self, event->x, event->y))
    self->drag = DRAG_ROTATE;
  else if (event->button == GDK_BUTTON_PRIMARY)
    self->drag = DRAG_CLICK;
  else
    return GDK_EVENT_PROPAGATE;
  return GDK_EVENT_STOP;
}

static gboolean
on_gl_area_motion_notify_event (GtkWidget *widget, GdkEventMotion *event, BroomeViewport *self)
{
  double dx = event->x - self->last_x;
  double dy = event->y - self->last_y;
  int width, height;

  self->last_x = event->x;
  self->last_y = event->y;
  widget_size (self, &width, &height);
  if (self->rotate.active)
    {
      broome_rotate_drag_update (&self->rotate, event->x, event->y,
                                 (event->state & GDK_CONTROL_MASK) != 0);
      return GDK_EVENT_STOP;
    }

  switch (self->drag)
    {
    case DRAG_ORBIT:
      b_camera_orbit (&self->camera, dx, dy);
      break;
    case DRAG_PAN:
      b_camera_pan (&self->camera, width, height, dx, dy);
      break;
    case DRAG_ZOOM:
      b_camera_zoom (&self->camera, dy);
      break;
    case DRAG_CLICK:
    case DRAG_NONE:
    default:
      return GDK_EVENT_PROPAGATE;
    }
  queue_render (self);
  return GDK_EVENT_STOP;
}

static gboolean
on_gl_area_button_release_event (GtkWidget *widget, GdkEventButton *event, BroomeViewport *self)
{
  DragMode drag = self->drag;
  BroomeDocument *document;

  self->drag = DRAG_NONE;
  if (drag == DRAG_ROTATE)
    {
      gboolean moved = self->rotate.moved;
      broome_rotate_drag_end (&self->rotate, TRUE);
      if (moved)
        return GDK_EVENT_STOP;
      /* A click with the rotate tool still picks a bone. */
      drag = DRAG_CLICK;
    }
  if (drag != DRAG_CLICK || event->button != GDK_BUTTON_PRIMARY)
    return drag != DRAG_NONE ? GDK_EVENT_STOP : GDK_EVENT_PROPAGATE;
  if (hypot (event->x - self->press_x, event->y - self->press_y) > CLICK_SLOP)
    return GDK_EVENT_STOP;

  document = self->state ? broome_view_state_get_document (self->state) : NULL;
  if (document != NULL)
    broome_document_set_selected_bone (document, broome_viewport_pick (self, event->x, event->y));
  return GDK_EVENT_STOP;
}

static gboolean
on_gl_area_scroll_event (GtkWidget *widget, GdkEventScroll *event, BroomeViewport *self)
{
  double dx, dy;

  switch (event->direction)
    {
    case GDK_SCROLL_UP:
      b_camera_zoom (&self->camera, -B_CAMERA_WHEEL_PIXELS);
      break;
    case GDK_SCROLL_DOWN:
      b_camera_zoom (&self->camera, B_CAMERA_WHEEL_PIXELS);
      break;
    case GDK_SCROLL_SMOOTH:
      if (!gdk_event_get_scroll_deltas ((GdkEvent *)event, &dx, &dy))
        return GDK_EVENT_PROPAGATE;
      b_camera_zoom (&self->camera, dy * B_CAMERA_WHEEL_PIXELS);
      break;
    case GDK_SCROLL_LEFT:
    case GDK_SCROLL_RIGHT:
    default:
      return GDK_EVENT_PROPAGATE;
    }
  queue_render (self);
  return GDK_EVENT_STOP;
}

/* Blender's numpad keys for the presets: 1 front, 3 side, 7 top, 5 or 0 perspective. */
static gboolean
on_gl_area_key_press_event (GtkWidget *widget, GdkEventKey *event, BroomeViewport *self)
{
  switch (event->keyval)
    {
    case GDK_KEY_Escape:
      if (modal_rotation != NULL)
        {
          BroomeViewport *rotating = modal_rotation;
          modal_rotation = NULL;
          broome_rotate_drag_end (&rotating->rotate, FALSE);
          return GDK_EVENT_STOP;
        }
      if (!self->rotate.active)
        return GDK_EVENT_PROPAGATE;
      broome_rotate_drag_end (&self->rotate, FALSE);
      self->drag = DRAG_NONE;
      return GDK_EVENT_STOP;
    case GDK_KEY_KP_1:
    case GDK_KEY_KP_End:
      broome_viewport_set_view (self, B_VIEW_FRONT);
      return GDK_EVENT_STOP;
    case GDK_KEY_KP_3:
    case GDK_KEY_KP_Page_Down:
      broome_viewport_set_view (self, B_VIEW_SIDE);
      return GDK_EVENT_STOP;
    case GDK_KEY_KP_7:
    case GDK_KEY_KP_Home:
      broome_viewport_set_view (self, B_VIEW_TOP);
      return GDK_EVENT_STOP;
    case GDK_KEY_KP_5:
    case GDK_KEY_KP_Begin:
    case GDK_KEY_KP_0:
    case GDK_KEY_KP_Insert:
      broome_viewport_set_view (self, B_VIEW_PERSPECTIVE);
      return GDK_EVENT_STOP;
    default:
      return GDK_EVENT_PROPAGATE;
    }
}

/* The view under the pointer takes the keyboard, as in Blender, so presets and framing keys
 * go to the view the artist looks at. */
static gboolean
on_gl_area_enter_notify_event (GtkWidget *widget, GdkEventCrossing *event, BroomeViewport *self)
{
  GtkWidget *toplevel = gtk_widget_get_toplevel (widget);
  GtkWidget *focus = GTK_IS_WINDOW (toplevel) ? gtk_window_get_focus (GTK_WINDOW (toplevel)) : NULL;

  if (focus == NULL || BROOME_IS_VIEWPORT (gtk_widget_get_ancestor (focus, BROOME_TYPE_VIEWPORT)))
    gtk_widget_grab_focus (widget);
  return GDK_EVENT_PROPAGATE;
}

/* Frames at the next render, when the pose and the size are known. */
static void
on_state_reset_views (BroomeViewport *self)
{
  self->framed = FALSE;
  queue_render (self);
}

static void
on_maximize_button_toggled (GtkToggleButton *button, BroomeViewport *self)
{
  broome_viewport_set_maximized (self, gtk_toggle_button_get_active (button));
}

static void
broome_viewport_dispose (GObject *object)
{
  BroomeViewport *self = BROOME_VIEWPORT (object);

  if (modal_rotation == self)
    modal_rotation = NULL;
  broome_rotate_drag_end (&self->rotate, FALSE);
  broome_viewport_set_view_state (self, NULL);
  G_OBJECT_CLASS (broome_viewport_parent_class)->dispose (object);
}

static void
broome_viewport_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  BroomeViewport *self = BROOME_VIEWPORT (object);

  switch (prop_id)
    {
    case PROP_VIEW:
      g_value_set_int (value, self->camera.view);
      break;
    case PROP_VIEW_STATE:
      g_value_set_object (value, self->state);
      break;
    case PROP_MAXIMIZED:
      g_value_set_boolean (value, self->maximized);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_viewport_set_property (GObject *object, guint prop_id, const GValue *value,
                              GParamSpec *pspec)
{
  BroomeViewport *self = BROOME_VIEWPORT (object);

  switch (prop_id)
    {
    case PROP_VIEW:
      broome_viewport_set_view (self, g_value_get_int (value));
      break;
    case PROP_VIEW_STATE:
      broome_viewport_set_view_state (self, g_value_get_object (value));
      break;
    case PROP_MAXIMIZED:
      broome_viewport_set_maximized (self, g_value_get_boolean (value));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_viewport_class_init (BroomeViewportClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  const GParamFlags flags = G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;

  object_class->dispose = broome_viewport_dispose;
  object_class->get_property = broome_viewport_get_property;
  object_class->set_property = broome_viewport_set_property;

  properties[PROP_VIEW]
      = g_param_spec_int ("view", NULL, NULL, 0, B_VIEW_N_VIEWS - 1, B_VIEW_PERSPECTIVE, flags);
  properties[PROP_VIEW_STATE]
      = g_param_spec_object ("view-state", NULL, NULL, BROOME_TYPE_VIEW_STATE, flags);
  properties[PROP_MAXIMIZED] = g_param_spec_boolean ("maximized", NULL, NULL, FALSE, flags);
  g_object_class_install_properties (object_class, N_PROPS, properties);

  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-viewport.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeViewport, gl_area);
  gtk_widget_class_bind_template_child (widget_class, BroomeViewport, view_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeViewport, maximize_button);
  gtk_widget_class_bind_template_child (widget_class, BroomeViewport, maximize_image);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_realize);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_unrealize);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_render);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_button_press_event);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_button_release_event);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_motion_notify_event);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_scroll_event);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_key_press_event);
  gtk_widget_class_bind_template_callback (widget_class, on_gl_area_enter_notify_event);
  gtk_widget_class_bind_template_callback (widget_class, on_maximize_button_toggled);

  gtk_widget_class_set_css_name (widget_class, "viewport3d");
}

static void
broome_viewport_init (BroomeViewport *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));

  gtk_gl_area_set_required_version (self->gl_area, 3, 3);
  /* A view renders when something it shows changed (queue_render: the view state's
   * "invalidated", camera moves, resizes), not at every draw of the window: GDK's GL painting
   * redraws the whole window whenever it cannot tell what the back buffer holds (no
   * GLX_EXT_buffer_age, as under Xvfb), so hovering a button re-rendered all four views. The
   * area keeps its last frame and composites it again. */
  gtk_gl_area_set_auto_render (self->gl_area, FALSE);
  g_signal_connect (self->gl_area, "create-context", G_CALLBACK (on_gl_area_create_context), self);
  gtk_widget_add_events (GTK_WIDGET (self->gl_area),
                         GDK_BUTTON_PRESS_MASK | GDK_BUTTON_RELEASE_MASK | GDK_POINTER_MOTION_MASK
                             | GDK_SCROLL_MASK | GDK_SMOOTH_SCROLL_MASK | GDK_KEY_PRESS_MASK
                             | GDK_ENTER_NOTIFY_MASK);
  b_camera_init (&self->camera, B_VIEW_PERSPECTIVE);
  update_labels (self);
}

GtkWidget *
broome_viewport_new (BView view)
{
  return g_object_new (BROOME_TYPE_VIEWPORT, "view", (int)view, NULL);
}

BroomeViewState *
broome_viewport_get_view_state (BroomeViewport *self)
{
  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), NULL);
  return self->state;
}

void
broome_viewport_set_view_state (BroomeViewport *self, BroomeViewState *state)
{
  g_return_if_fail (BROOME_IS_VIEWPORT (self));
  g_return_if_fail (state == NULL || BROOME_IS_VIEW_STATE (state));

  if (self->state == state)
    return;
  if (self->state != NULL)
    {
      g_clear_signal_handler (&self->invalidated_id, self->state);
      g_clear_signal_handler (&self->reset_id, self->state);
      g_clear_object (&self->state);
    }
  if (state != NULL)
    {
      self->state = g_object_ref (state);
      self->invalidated_id
          = g_signal_connect_swapped (state, "invalidated", G_CALLBACK (queue_render), self);
      self->reset_id = g_signal_connect_swapped (state, "reset-views",
                                                 G_CALLBACK (on_state_reset_views), self);
    }
  on_state_reset_views (self);
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_VIEW_STATE]);
}

GtkGLArea *
broome_viewport_get_gl_area (BroomeViewport *self)
{
  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), NULL);
  return self->gl_area;
}

const BCamera *
broome_viewport_get_camera (BroomeViewport *self)
{
  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), NULL);
  return &self->camera;
}

BView
broome_viewport_get_view (BroomeViewport *self)
{
  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), B_VIEW_PERSPECTIVE);
  return self->camera.view;
}

void
broome_viewport_set_view (BroomeViewport *self, BView view)
{
  g_return_if_fail (BROOME_IS_VIEWPORT (self));
  g_return_if_fail (view < B_VIEW_N_VIEWS);

  if (view == self->camera.view)
    return;
  b_camera_set_view (&self->camera, view);
  update_labels (self);
  queue_render (self);
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_VIEW]);
}

gboolean
broome_viewport_get_maximized (BroomeViewport *self)
{
  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), FALSE);
  return self->maximized;
}

void
broome_viewport_set_maximized (BroomeViewport *self, gboolean maximized)
{
  g_return_if_fail (BROOME_IS_VIEWPORT (self));

  maximized = !!maximized;
  if (maximized == self->maximized)
    return;
  self->maximized = maximized;
  gtk_toggle_button_set_active (self->maximize_button, maximized);
  gtk_image_set_from_icon_name (self->maximize_image,
                                maximized ? "view-restore-symbolic" : "view-fullscreen-symbolic",
                                GTK_ICON_SIZE_BUTTON);
  gtk_widget_set_tooltip_text (GTK_WIDGET (self->maximize_button),
                               maximized ? _ ("Back to the four views (Ctrl+Space)")
                                         : _ ("Maximise this view (Ctrl+Space)"));
  update_labels (self);
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_MAXIMIZED]);
}

gboolean
broome_viewport_begin_rotate (BroomeViewport *self)
{
  GtkWidget *area;
  GdkWindow *window;
  GtkAllocation alloc;
  int x = 0, y = 0;

  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), FALSE);
  area = GTK_WIDGET (self->gl_area);
  window = gtk_widget_get_window (area);
  if (window != NULL)
    {
      /* The area draws into its parent's window: pointer coordinates are that window's. */
      gdk_window_get_device_position (
          window,
          gdk_seat_get_pointer (gdk_display_get_default_seat (gtk_widget_get_display (area))), &x,
          &y, NULL);
      gtk_widget_get_allocation (area, &alloc);
      if (!gtk_widget_get_has_window (area))
        {
          x -= alloc.x;
          y -= alloc.y;
        }
    }
  if (modal_rotation != NULL)
    broome_rotate_drag_end (&modal_rotation->rotate, FALSE);
  modal_rotation = NULL;
  if (!begin_rotate_at (self, x, y))
    return FALSE;
  modal_rotation = self;
  gtk_widget_grab_focus (area);
  return TRUE;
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
