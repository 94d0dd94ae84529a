/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomePreferences: the Preferences window bound to the settings, the settings lookup the
 * editor shares, and the remembered window size. */

#include "config.h"

#include <glib/gi18n.h>

#include "broome-number-check.h"
#include "broome-preferences.h"

struct _BroomePreferences
{
  GtkDialog parent_instance;

  /* template widgets */
  GtkStack *stack;
  GtkComboBoxText *order_combo;
  GtkSpinButton *key_rate_spin;
  GtkSpinButton *playback_rate_spin;
  GtkSpinButton *autosave_spin;
  GtkSpinButton *window_width_spin;
  GtkSpinButton *window_height_spin;
  GtkSwitch *maximized_switch;
  GtkSpinButton *onion_before_spin;
  GtkSpinButton *onion_after_spin;
  GtkScale *onion_opacity_scale;
  GtkSwitch *whole_skeleton_switch;
  GtkSwitch *inbetweens_switch;
  GtkComboBoxText *format_combo;
  GtkSpinButton *export_fps_spin;
  GtkSpinButton *bake_fps_spin;
  GtkSpinButton *reduce_angle_spin;
  GtkSpinButton *reduce_distance_spin;
  GtkComboBoxText *bvh_order_combo;
  GtkSwitch *gltf_skin_switch;
};

G_DEFINE_FINAL_TYPE (BroomePreferences, broome_preferences, GTK_TYPE_DIALOG)

/* Every key of the schema, the widget that edits it and the property bound to it. A key
 * missing here is a key the window cannot change: tests check that none is. */
static const struct
{
  const char *key;
  gsize offset;
  const char *property;
} bindings[] = {
#define BIND(key, field, property)                                                                 \
  {                                                                                                \
    key, G_STRUCT_OFFSET (BroomePreferences, field), property                                      \
  }
  BIND ("default-euler-order", order_combo, "active-id"),
  BIND ("key-rate", key_rate_spin, "value"),
  BIND ("playback-rate", playback_rate_spin, "value"),
  BIND ("autosave-interval", autosave_spin, "value"),
  BIND ("window-width", window_width_spin, "value"),
  BIND ("window-height", window_height_spin, "value"),
  BIND ("window-maximized", maximized_switch, "active"),
  BIND ("onion-before", onion_before_spin, "value"),
  BIND ("onion-after", onion_after_spin, "value"),
  BIND ("onion-opacity", onion_opacity_scale, NULL), /* its adjustment's value */
  BIND ("onion-whole-skeleton", whole_skeleton_switch, "active"),
  BIND ("onion-inbetweens", inbetweens_switch, "active"),
  BIND ("export-last-format", format_combo, "active-id"),
  BIND ("export-fps", export_fps_spin, "value"),
  BIND ("export-bake-fps", bake_fps_spin, "value"),
  BIND ("export-reduce-angle", reduce_angle_spin, "value"),
  BIND ("export-reduce-distance", reduce_distance_spin, "value"),
  BIND ("export-bvh-order", bvh_order_combo, "active-id"),
  BIND ("export-gltf-skin", gltf_skin_switch, "active"),
#undef BIND
};

static GtkWidget **
binding_widget (BroomePreferences *self, guint i)
{
  return G_STRUCT_MEMBER_P (self, bindings[i].offset);
}

/* Settings */

static GSettings *
lookup_settings (void)
{
  GSettingsSchemaSource *source = g_settings_schema_source_get_default ();
  g_autoptr (GSettingsSchema) schema = NULL;

  if (source == NULL)
    return NULL;
  schema = g_settings_schema_source_lookup (source, APPLICATION_ID, TRUE);
  if (schema == NULL)
    return NULL;
  /* An older schema installed elsewhere would abort the first read of a newer key. */
  for (guint i = 0; i < G_N_ELEMENTS (bindings); i++)
    if (!g_settings_schema_has_key (schema, bindings[i].key))
      return NULL;
  return g_settings_new_full (schema, NULL, NULL);
}

GSettings *
broome_preferences_get_settings (void)
{
  static GSettings *settings;
  static gsize once;

  if (g_once_init_enter (&once))
    {
      settings = lookup_settings ();
      g_once_init_leave (&once, 1);
    }
  return settings;
}

BEulerOrder
broome_preferences_get_default_order (void)
{
  GSettings *settings = broome_preferences_get_settings ();
  g_autofree char *name = NULL;
  BEulerOrder order = B_EULER_XYZ;

  if (settings != NULL)
    {
      name = g_settings_get_string (settings, "default-euler-order");
      b_euler_order_from_name (name, &order);
    }
  return order;
}

double
broome_preferences_get_key_rate (void)
{
  GSettings *settings = broome_preferences_get_settings ();
  return settings != NULL ? g_settings_get_double (settings, "key-rate") : 10.0;
}

double
broome_preferences_get_playback_rate (void)
{
  GSettings *settings = broome_preferences_get_settings ();
  return settings != NULL ? g_settings_get_double (settings, "playback-rate") : 30.0;
}

/* The window size */

typedef struct
{
  int width, height;
  gboolean maximized;
} WindowState;

static void
on_window_size_allocate (GtkWindow *window, GdkRectangle *allocation, WindowState *state)
{
  /* The size to come back to is the one before maximising or tiling. */
  if (!state->maximized)
    gtk_window_get_size (window, &state->width, &state->height);
}

static gboolean
on_window_state_event (GtkWidget *window, GdkEventWindowState *event, WindowState *state)
{
  state->maximized = (event->new_window_state & GDK_WINDOW_STATE_MAXIMIZED) != 0;
  return GDK_EVENT_PROPAGATE;
}

static void
on_window_destroy (GtkWindow *window, WindowState *state)
{
  GSettings *settings = broome_preferences_get_settings ();

  if (settings == NULL)
    return;
  if (state->width > 0 && state->height > 0)
    {
      g_settings_set_int (settings, "window-width", state->width);
      g_settings_set_int (settings, "window-height", state->height);
    }
  g_settings_set_boolean (settings, "window-maximized", state->maximized);
}

void
broome_preferences_track_window (GtkWindow *window)
{
  GSettings *settings = broome_preferences_get_settings ();
  WindowState *state;

  g_return_if_fail (GTK_IS_WINDOW (window));

  if (settings == NULL)
    return;
  state = g_new0 (WindowState, 1);
  g_object_set_data_full (G_OBJECT (window), "broome-window-state", state, g_free);
  gtk_window_set_default_size (window, g_settings_get_int (settings, "window-width"),
                               g_settings_get_int (settings, "window-height"));
  if (g_settings_get_boolean (settings, "window-maximized"))
    gtk_window_maximize (window);
  g_signal_connect (window, "size-allocate", G_CALLBACK (on_window_size_allocate), state);
  g_signal_connect (window, "window-state-event", G_CALLBACK (on_window_state_event), state);
  g_signal_connect (window, "destroy", G_CALLBACK (on_window_destroy), state);
}

/* The dialog */

static void
fill_orders (BroomePreferences *self)
{
  /* Tait-Bryan before proper Euler, static before rotating: the orders artists use most
   * come first. */
  for (int pass = 0; pass < 4; pass++)
    for (int o = 0; o < B_EULER_N_ORDERS; o++)
      {
        gboolean proper = b_euler_order_is_proper (o);
        gboolean rotating = b_euler_order_is_rotating (o);
        g_autofree char *text = NULL;

        if ((pass & 1) != rotating || (pass >> 1) != proper)
          continue;
        /* TRANSLATORS: an Euler order name and its matrix product, e.g. "XYZ (Rz·Ry·Rx)" */
        text = g_strdup_printf (_ ("%s (%s)"), b_euler_order_name (o), b_euler_order_product (o));
        gtk_combo_box_text_append (self->order_combo, b_euler_order_name (o), text);
      }
}

/* BVH channels can only express the six static Tait-Bryan orders (a rotating order has the
 * same channels as a static one, a proper order repeats a channel). */
void
broome_preferences_fill_bvh_orders (GtkComboBoxText *combo)
{
  static const BEulerOrder orders[]
      = { B_EULER_XYZ, B_EULER_XZY, B_EULER_YXZ, B_EULER_YZX, B_EULER_ZXY, B_EULER_ZYX };

  gtk_combo_box_text_append (combo, "", _ ("Each bone’s own order"));
  for (guint i = 0; i < G_N_ELEMENTS (orders); i++)
    {
      const char *name = b_euler_order_name (orders[i]);
      char channels[4] = { name[2], name[1], name[0], '\0' };
      /* TRANSLATORS: an Euler order and the BVH channel letters it writes, e.g.
       * "XYZ (channels ZYX)": BVH lists the last rotation first */
      g_autofree char *text = g_strdup_printf (_ ("%s (channels %s)"), name, channels);
      gtk_combo_box_text_append (combo, name, text);
    }
}

/* The pages' switcher is the title of the dialog's header bar, which exists from here on. */
static void
broome_preferences_constructed (GObject *object)
{
  BroomePreferences *self = BROOME_PREFERENCES (object);
  GtkWidget *bar;
  GtkWidget *switcher = gtk_stack_switcher_new ();

  G_OBJECT_CLASS (broome_preferences_parent_class)->constructed (object);
  bar = gtk_dialog_get_header_bar (GTK_DIALOG (self));
  gtk_stack_switcher_set_stack (GTK_STACK_SWITCHER (switcher), self->stack);
  gtk_widget_show (switcher);
  if (bar != NULL)
    gtk_header_bar_set_custom_title (GTK_HEADER_BAR (bar), switcher);
  else
    gtk_container_add (GTK_CONTAINER (gtk_dialog_get_content_area (GTK_DIALOG (self))), switcher);
}

static void
broome_preferences_class_init (BroomePreferencesClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->constructed = broome_preferences_constructed;

  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-preferences.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, stack);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, order_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, key_rate_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, playback_rate_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, autosave_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, window_width_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, window_height_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, maximized_switch);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, onion_before_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, onion_after_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, onion_opacity_scale);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, whole_skeleton_switch);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, inbetweens_switch);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, format_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, export_fps_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, bake_fps_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, reduce_angle_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, reduce_distance_spin);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, bvh_order_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomePreferences, gltf_skin_switch);
}

static void
broome_preferences_init (BroomePreferences *self)
{
  GSettings *settings = broome_preferences_get_settings ();

  gtk_widget_init_template (GTK_WIDGET (self));
  /* Typed "inf" or an out-of-range number is refused or clamped with a message. */
  broome_number_check_all (GTK_WIDGET (self));
  fill_orders (self);
  broome_preferences_fill_bvh_orders (self->bvh_order_combo);
  if (settings == NULL)
    return;
  for (guint i = 0; i < G_N_ELEMENTS (bindings); i++)
    {
      GObject *target = G_OBJECT (*binding_widget (self, i));
      const char *property = bindings[i].property;

      if (property == NULL)
        {
          target = G_OBJECT (gtk_range_get_adjustment (GTK_RANGE (target)));
          property = "value";
        }
      g_settings_bind (settings, bindings[i].key, target, property, G_SETTINGS_BIND_DEFAULT);
    }
}

GtkWidget *
broome_preferences_new (GtkWindow *parent)
{
  g_return_val_if_fail (parent == NULL || GTK_IS_WINDOW (parent), NULL);

  if (broome_preferences_get_settings () == NULL)
    return NULL;
  return g_object_new (BROOME_TYPE_PREFERENCES, "transient-for", parent, "use-header-bar", TRUE,
                       NULL);
}

GtkWidget *
broome_preferences_get_widget (BroomePreferences *self, const char *key)
{
  g_return_val_if_fail (BROOME_IS_PREFERENCES (self), NULL);
  g_return_val_if_fail (key != NULL, NULL);

  for (guint i = 0; i < G_N_ELEMENTS (bindings); i++)
    if (g_str_equal (bindings[i].key, key))
      return *binding_widget (self, i);
  return NULL;
}
