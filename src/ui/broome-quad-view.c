/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeQuadView: the 2x2 grid of viewports, maximising, and the overlays shared by all four. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-quad-view.h"

struct _BroomeQuadView
{
  GtkOverlay parent_instance;

  /* template widgets */
  GtkGrid *grid;
  BroomeViewport *viewport_top;
  BroomeViewport *viewport_perspective;
  BroomeViewport *viewport_front;
  BroomeViewport *viewport_side;
  GtkWidget *legend;
  GtkLabel *legend_entries;
  GtkLabel *legend_angle;
  GtkLabel *euler_status;

  /* owned */
  BroomeViewState *state;

  /* borrowed */
  BroomeViewport *viewports[BROOME_QUAD_VIEW_N_VIEWPORTS];
  BroomeViewport *active;
  BroomeViewport *maximized;

  guint overlay_tick;
};

G_DEFINE_FINAL_TYPE (BroomeQuadView, broome_quad_view, GTK_TYPE_OVERLAY)

static char *
color_hex (BColor c)
{
  return g_strdup_printf ("#%02x%02x%02x", (int)lround (CLAMP (c.r, 0, 1) * 255),
                          (int)lround (CLAMP (c.g, 0, 1) * 255),
                          (int)lround (CLAMP (c.b, 0, 1) * 255));
}

static void
update_legend_entries (BroomeQuadView *self)
{
  g_autoptr (GString) markup = g_string_new (NULL);

  for (int i = 0; i < B_INTERP_N_MODES; i++)
    {
      g_autofree char *hex = color_hex (b_scene_interp_color (i));
      g_autofree char *name = g_markup_escape_text (b_scene_interp_label (i), -1);
      g_string_append_printf (markup, "%s<span foreground=\"%s\">\u25A0</span> %s", i ? "   " : "",
                              hex, name);
    }
  gtk_label_set_markup (self->legend_entries, markup->str);
}

/* The overlays read figures of the built scene, so they follow at the next frame rather than
 * forcing a rebuild on every change in between. */
static gboolean
update_overlays (GtkWidget *widget, GdkFrameClock *clock, gpointer user_data)
{
  BroomeQuadView *self = BROOME_QUAD_VIEW (widget);
  const BSceneSettings *settings = broome_view_state_get_settings (self->state);
  const BScene *scene = broome_view_state_get_scene (self->state);

  self->overlay_tick = 0;

  gtk_widget_set_visible (self->legend, settings->compare && scene != NULL);
  if (settings->compare && scene != NULL)
    {
      g_autofree char *text = NULL;
      if (isnan (scene->compare_angle_deg))
        text = g_strdup (_ ("Select a keyed bone to compare Euler lerp with slerp"));
      else
        /* TRANSLATORS: the angle between the two interpolated rotations of the bone */
        text = g_strdup_printf (_ ("Euler lerp vs slerp: %.2f°"), scene->compare_angle_deg);
      gtk_label_set_text (self->legend_angle, text);
    }

  gtk_widget_set_visible (GTK_WIDGET (self->euler_status), scene != NULL);
  if (scene != NULL)
    {
      g_autofree char *text = NULL;
      if (!settings->euler_display)
        text = g_strdup (_ ("Display through quaternions"));
      else if (scene->euler_difference < 1e-9)
        /* TRANSLATORS: the pose built from Euler matrices matches the quaternion pose */
        text = g_strdup_printf (_ ("Display through Euler matrices: agrees with quaternions "
                                   "(max difference %.1e)"),
                                scene->euler_difference);
      else
        text = g_strdup_printf (_ ("Display through Euler matrices: DIFFERS from quaternions "
                                   "(max difference %.1e)"),
                                scene->euler_difference);
      gtk_label_set_text (self->euler_status, text);
    }
  return G_SOURCE_REMOVE;
}

static void
on_state_invalidated (BroomeQuadView *self)
{
  if (self->overlay_tick == 0)
    self->overlay_tick
        = gtk_widget_add_tick_callback (GTK_WIDGET (self), update_overlays, NULL, NULL);
}

static void
on_viewport_maximized (BroomeViewport *viewport, GParamSpec *pspec, BroomeQuadView *self)
{
  gboolean maximized = broome_viewport_get_maximized (viewport);

  if (maximized)
    {
      if (self->maximized != NULL && self->maximized != viewport)
        broome_viewport_set_maximized (self->maximized, FALSE);
      self->maximized = viewport;
      self->active = viewport;
    }
  else if (self->maximized == viewport)
    self->maximized = NULL;

  /* Hidden grid children take no space, so the one left fills the homogeneous grid. */
  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    gtk_widget_set_visible (GTK_WIDGET (self->viewports[i]),
                            self->maximized == NULL || self->maximized == self->viewports[i]);
}

/* The view with the keyboard is the one presets and Ctrl+Space act on. */
static gboolean
on_viewport_focus_in (GtkWidget *area, GdkEventFocus *event, BroomeViewport *viewport)
{
  BroomeQuadView *self
      = BROOME_QUAD_VIEW (gtk_widget_get_ancestor (GTK_WIDGET (viewport), BROOME_TYPE_QUAD_VIEW));

  self->active = viewport;
  return GDK_EVENT_PROPAGATE;
}

static void
broome_quad_view_dispose (GObject *object)
{
  BroomeQuadView *self = BROOME_QUAD_VIEW (object);

  if (self->overlay_tick != 0)
    {
      gtk_widget_remove_tick_callback (GTK_WIDGET (self), self->overlay_tick);
      self->overlay_tick = 0;
    }
  if (self->state != NULL)
    g_signal_handlers_disconnect_by_data (self->state, self);
  g_clear_object (&self->state);
  G_OBJECT_CLASS (broome_quad_view_parent_class)->dispose (object);
}

static void
broome_quad_view_class_init (BroomeQuadViewClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = broome_quad_view_dispose;

  g_type_ensure (BROOME_TYPE_VIEWPORT);
  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-quad-view.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, grid);
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, viewport_top);
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, viewport_perspective);
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, viewport_front);
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, viewport_side);
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, legend);
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, legend_entries);
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, legend_angle);
  gtk_widget_class_bind_template_child (widget_class, BroomeQuadView, euler_status);
}

static void
broome_quad_view_init (BroomeQuadView *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));

  self->viewports[0] = self->viewport_top;
  self->viewports[1] = self->viewport_perspective;
  self->viewports[2] = self->viewport_front;
  self->viewports[3] = self->viewport_side;
  self->active = self->viewport_perspective;

  self->state = broome_view_state_new ();
  g_signal_connect_swapped (self->state, "invalidated", G_CALLBACK (on_state_invalidated), self);

  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    {
      GtkWidget *area = broome_viewport_get_area (self->viewports[i]);

      broome_viewport_set_view_state (self->viewports[i], self->state);
      g_signal_connect (self->viewports[i], "notify::maximized", G_CALLBACK (on_viewport_maximized),
                        self);
      g_signal_connect (area, "focus-in-event", G_CALLBACK (on_viewport_focus_in),
                        self->viewports[i]);
    }
  update_legend_entries (self);
}

GtkWidget *
broome_quad_view_new (void)
{
  return g_object_new (BROOME_TYPE_QUAD_VIEW, NULL);
}

void
broome_quad_view_set_document (BroomeQuadView *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_QUAD_VIEW (self));
  broome_view_state_set_document (self->state, document);
}

BroomeViewState *
broome_quad_view_get_view_state (BroomeQuadView *self)
{
  g_return_val_if_fail (BROOME_IS_QUAD_VIEW (self), NULL);
  return self->state;
}

BroomeViewport *
broome_quad_view_get_viewport (BroomeQuadView *self, guint index)
{
  g_return_val_if_fail (BROOME_IS_QUAD_VIEW (self), NULL);
  g_return_val_if_fail (index < BROOME_QUAD_VIEW_N_VIEWPORTS, NULL);
  return self->viewports[index];
}

BroomeViewport *
broome_quad_view_get_active_viewport (BroomeQuadView *self)
{
  g_return_val_if_fail (BROOME_IS_QUAD_VIEW (self), NULL);
  return self->active;
}

BroomeViewport *
broome_quad_view_get_maximized (BroomeQuadView *self)
{
  g_return_val_if_fail (BROOME_IS_QUAD_VIEW (self), NULL);
  return self->maximized;
}

void
broome_quad_view_toggle_maximized (BroomeQuadView *self)
{
  g_return_if_fail (BROOME_IS_QUAD_VIEW (self));

  if (self->maximized != NULL)
    broome_viewport_set_maximized (self->maximized, FALSE);
  else
    broome_viewport_set_maximized (self->active, TRUE);
}

void
broome_quad_view_frame_all (BroomeQuadView *self)
{
  g_return_if_fail (BROOME_IS_QUAD_VIEW (self));
  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    broome_viewport_frame_all (self->viewports[i]);
}

void
broome_quad_view_frame_selected (BroomeQuadView *self)
{
  g_return_if_fail (BROOME_IS_QUAD_VIEW (self));
  for (guint i = 0; i < BROOME_QUAD_VIEW_N_VIEWPORTS; i++)
    broome_viewport_frame_selected (self->viewports[i]);
}
