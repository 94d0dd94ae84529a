/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeViewport: a drawing area showing the shared scene with its own camera and renderer; the
 * widget, its camera and the pointer here, the GL context and drawing in broome-viewport-gl.c. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-viewport-private.h"

#define CLICK_SLOP 4.0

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
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->area)), view_name);
  if (self->maximized)
    button_name = g_strdup_printf (_ ("Restore the four views from %s"), name);
  else
    button_name = g_strdup_printf (_ ("Maximise the %s view"), name);
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->maximize_button)), button_name);
}

void
broome_viewport_widget_size (BroomeViewport *self, int *width, int *height)
{
  *width = MAX (1, gtk_widget_get_allocated_width (GTK_WIDGET (self->area)));
  *height = MAX (1, gtk_widget_get_allocated_height (GTK_WIDGET (self->area)));
}

/* A view renders when something it shows changed (the view state's "invalidated", camera
 * moves, resizes), not at every draw of the window: hovering a button repaints its last frame. */
static void
queue_render (BroomeViewport *self)
{
  self->dirty = TRUE;
  gtk_widget_queue_draw (GTK_WIDGET (self->area));
}

/* Bounds to frame: of the selected bone in the pose shown, or (bone -1) of the skeleton over
 * its whole clip, so that playing it stays in view; FALSE with nothing to frame. */
gboolean
broome_viewport_pose_bounds (BroomeViewport *self, int bone, BVec3 *min, BVec3 *max)
{
  BroomeDocument *document = self->state ? broome_view_state_get_document (self->state) : NULL;
  const BClip *clip;

  if (document == NULL)
    return FALSE;
  clip = broome_document_get_clip (document);
  if (bone < 0 && clip != NULL)
    return b_scene_clip_bounds (broome_document_get_skeleton (document), clip, -1, min, max);
  return b_scene_pose_bounds (broome_document_get_skeleton (document),
                              broome_document_get_pose (document), bone, min, max);
}

static void
frame_bone (BroomeViewport *self, int bone)
{
  BVec3 min, max;
  int width, height;

  broome_viewport_widget_size (self, &width, &height);
  if (broome_viewport_pose_bounds (self, bone, &min, &max))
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

int
broome_viewport_pick (BroomeViewport *self, double x, double y)
{
  BroomeDocument *document;
  int width, height;

  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), -1);
  document = self->state ? broome_view_state_get_document (self->state) : NULL;
  if (document == NULL)
    return -1;
  broome_viewport_widget_size (self, &width, &height);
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
  broome_viewport_widget_size (self, &width, &height);
  return broome_rotate_drag_begin (&self->rotate, document, &self->camera, width, height, x, y);
}

static gboolean
on_area_button_press_event (GtkWidget *widget, GdkEventButton *event, BroomeViewport *self)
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
on_area_motion_notify_event (GtkWidget *widget, GdkEventMotion *event, BroomeViewport *self)
{
  double dx = event->x - self->last_x;
  double dy = event->y - self->last_y;
  int width, height;

  self->last_x = event->x;
  self->last_y = event->y;
  broome_viewport_widget_size (self, &width, &height);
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
on_area_button_release_event (GtkWidget *widget, GdkEventButton *event, BroomeViewport *self)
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
on_area_scroll_event (GtkWidget *widget, GdkEventScroll *event, BroomeViewport *self)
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
on_area_key_press_event (GtkWidget *widget, GdkEventKey *event, BroomeViewport *self)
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
on_area_enter_notify_event (GtkWidget *widget, GdkEventCrossing *event, BroomeViewport *self)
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
  g_clear_error (&self->error);
  g_clear_pointer (&self->row, g_free);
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
  g_signal_new ("rendered", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
                G_TYPE_NONE, 0);
  gtk_widget_class_bind_template_child (widget_class, BroomeViewport, area);
  gtk_widget_class_bind_template_child (widget_class, BroomeViewport, view_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeViewport, maximize_button);
  gtk_widget_class_bind_template_child (widget_class, BroomeViewport, maximize_image);
  gtk_widget_class_bind_template_callback_full (widget_class, "on_area_realize",
                                                G_CALLBACK (broome_viewport_gl_realize));
  gtk_widget_class_bind_template_callback_full (widget_class, "on_area_unrealize",
                                                G_CALLBACK (broome_viewport_gl_unrealize));
  gtk_widget_class_bind_template_callback_full (widget_class, "on_area_draw",
                                                G_CALLBACK (broome_viewport_gl_draw));
  gtk_widget_class_bind_template_callback (widget_class, on_area_button_press_event);
  gtk_widget_class_bind_template_callback (widget_class, on_area_button_release_event);
  gtk_widget_class_bind_template_callback (widget_class, on_area_motion_notify_event);
  gtk_widget_class_bind_template_callback (widget_class, on_area_scroll_event);
  gtk_widget_class_bind_template_callback (widget_class, on_area_key_press_event);
  gtk_widget_class_bind_template_callback (widget_class, on_area_enter_notify_event);
  gtk_widget_class_bind_template_callback (widget_class, on_maximize_button_toggled);

  gtk_widget_class_set_css_name (widget_class, "viewport3d");
}

static void
broome_viewport_init (BroomeViewport *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));

  self->dirty = TRUE;
  gtk_widget_add_events (GTK_WIDGET (self->area),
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

GtkWidget *
broome_viewport_get_area (BroomeViewport *self)
{
  g_return_val_if_fail (BROOME_IS_VIEWPORT (self), NULL);
  return GTK_WIDGET (self->area);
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
  area = GTK_WIDGET (self->area);
  window = gtk_widget_get_window (area);
  if (window != NULL)
    {
      /* Pointer coordinates are those of the area's window (its parent's if it had none). */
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
