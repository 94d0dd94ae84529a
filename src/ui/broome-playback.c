/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomePlayback: the transport bar and frame-clock playback. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-playback.h"

struct _BroomePlayback
{
  GtkBox parent_instance;

  /* template widgets */
  GtkToggleButton *play_button;
  GtkImage *play_image;
  GtkComboBoxText *rate_combo;
  GtkLabel *time_label;

  /* owned */
  BroomeDocument *document;
  GSettings *settings;

  gboolean playing;
  gboolean loop;
  gboolean hold;
  double rate;
  guint tick_id;
  gint64 start_us;   /* frame time the count starts from; 0 until the first frame */
  double start_time; /* clip time at start_us */
  double played;     /* start_time + elapsed, unwrapped */
  double last_set;   /* the time playback set last, to notice a scrub */
  gboolean setting;  /* set while playback itself moves the playhead */
  gulong time_id;
  gulong clip_id;
  gulong settings_id;
};

G_DEFINE_FINAL_TYPE (BroomePlayback, broome_playback, GTK_TYPE_BOX)

enum
{
  PROP_0,
  PROP_PLAYING,
  PROP_LOOP,
  PROP_RATE,
  PROP_SAMPLING,
  N_PROPS
};

static GParamSpec *properties[N_PROPS];

static void
update_time_label (BroomePlayback *self)
{
  const BClip *clip = self->document ? broome_document_get_clip (self->document) : NULL;
  g_autofree char *text = NULL;
  double t;

  if (clip == NULL)
    {
      gtk_label_set_text (self->time_label, "");
      return;
    }
  t = broome_document_get_current_time (self->document);
  /* TRANSLATORS: the transport bar's clock: time and duration in seconds, then the frame at the
   * clip's key rate */
  text = g_strdup_printf (_ ("%.2f / %.2f s · frame %.1f"), t, clip->duration, t * clip->key_rate);
  gtk_label_set_text (self->time_label, text);
}

/* The clip time playback shows for the unwrapped time t: the playback rate's frame at or
 * before t, wrapped when looping, the end when not. */
static double
shown_time (BroomePlayback *self, const BClip *clip, double t, gboolean *ended)
{
  *ended = FALSE;
  if (self->rate > 0)
    t = floor (t * self->rate + 1e-9) / self->rate;
  if (t >= clip->duration)
    {
      if (self->loop && clip->duration > 0)
        t = fmod (t, clip->duration);
      else
        {
          t = clip->duration;
          *ended = TRUE;
        }
    }
  return t;
}

static gboolean
on_tick (GtkWidget *widget, GdkFrameClock *clock, gpointer data)
{
  BroomePlayback *self = BROOME_PLAYBACK (widget);
  const BClip *clip = self->document ? broome_document_get_clip (self->document) : NULL;
  gint64 now = gdk_frame_clock_get_frame_time (clock);
  gboolean ended;
  double t;

  if (clip == NULL)
    {
      broome_playback_pause (self);
      return G_SOURCE_REMOVE;
    }
  if (self->start_us == 0)
    {
      self->start_us = now;
      self->played = self->start_time;
    }
  /* From the start every time, never a sum of frame steps: no drift. */
  self->played = self->start_time + (double)(now - self->start_us) / G_USEC_PER_SEC;
  t = shown_time (self, clip, self->played, &ended);

  self->setting = TRUE;
  broome_document_set_current_time (self->document, t);
  self->last_set = broome_document_get_current_time (self->document);
  self->setting = FALSE;
  if (ended)
    {
      self->tick_id = 0;
      broome_playback_pause (self);
      return G_SOURCE_REMOVE;
    }
  return G_SOURCE_CONTINUE;
}

static void
restart_count (BroomePlayback *self)
{
  const BClip *clip = self->document ? broome_document_get_clip (self->document) : NULL;
  double t = self->document ? broome_document_get_current_time (self->document) : 0;

  /* The count starts on a playback frame, so the first frame does not step back. */
  if (self->rate > 0)
    t = round (t * self->rate) / self->rate;
  if (clip != NULL && t >= clip->duration - 1e-9)
    t = 0;
  self->start_time = t;
  self->played = t;
  self->start_us = 0;
}

/* Scrubbing while playing goes on playing from where the playhead went. */
static void
on_time_changed (BroomePlayback *self)
{
  update_time_label (self);
  if (self->playing && !self->setting
      && broome_document_get_current_time (self->document) != self->last_set)
    {
      self->start_time = broome_document_get_current_time (self->document);
      self->start_us = 0;
    }
}

static void
apply_hold (BroomePlayback *self)
{
  if (self->document != NULL)
    broome_document_set_interp_override (self->document, self->hold ? B_INTERP_HOLD : -1);
}

void
broome_playback_set_playing (BroomePlayback *self, gboolean playing)
{
  g_return_if_fail (BROOME_IS_PLAYBACK (self));

  playing = playing && self->document != NULL && broome_document_get_clip (self->document);
  if (playing == self->playing)
    return;
  self->playing = playing;
  if (playing)
    {
      restart_count (self);
      self->tick_id = gtk_widget_add_tick_callback (GTK_WIDGET (self), on_tick, NULL, NULL);
    }
  else if (self->tick_id != 0)
    {
      gtk_widget_remove_tick_callback (GTK_WIDGET (self), self->tick_id);
      self->tick_id = 0;
    }
  gtk_image_set_from_icon_name (
      self->play_image, playing ? "media-playback-pause-symbolic" : "media-playback-start-symbolic",
      GTK_ICON_SIZE_BUTTON);
  atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (self->play_button)),
                       playing ? _ ("Pause") : _ ("Play"));
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_PLAYING]);
}

void
broome_playback_play (BroomePlayback *self)
{
  broome_playback_set_playing (self, TRUE);
}

void
broome_playback_pause (BroomePlayback *self)
{
  broome_playback_set_playing (self, FALSE);
}

gboolean
broome_playback_get_playing (BroomePlayback *self)
{
  g_return_val_if_fail (BROOME_IS_PLAYBACK (self), FALSE);
  return self->playing;
}

gboolean
broome_playback_get_loop (BroomePlayback *self)
{
  g_return_val_if_fail (BROOME_IS_PLAYBACK (self), FALSE);
  return self->loop;
}

void
broome_playback_set_loop (BroomePlayback *self, gboolean loop)
{
  g_return_if_fail (BROOME_IS_PLAYBACK (self));
  loop = !!loop;
  if (loop == self->loop)
    return;
  self->loop = loop;
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_LOOP]);
}

double
broome_playback_get_rate (BroomePlayback *self)
{
  g_return_val_if_fail (BROOME_IS_PLAYBACK (self), 0);
  return self->rate;
}

static void
show_rate (BroomePlayback *self)
{
  char id[32];

  g_snprintf (id, sizeof id, "%g", self->rate);
  if (!gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->rate_combo), id))
    {
      /* A rate from the settings that the menu does not list. */
      g_autofree char *text = g_strdup_printf (_ ("%g fps"), self->rate);
      gtk_combo_box_text_append (self->rate_combo, id, text);
      gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->rate_combo), id);
    }
}

void
broome_playback_set_rate (BroomePlayback *self, double rate)
{
  g_return_if_fail (BROOME_IS_PLAYBACK (self));
  g_return_if_fail (rate >= 0 && isfinite (rate));

  if (rate == self->rate)
    return;
  self->rate = rate;
  show_rate (self);
  if (self->settings != NULL && g_settings_get_double (self->settings, "playback-rate") != rate)
    g_settings_set_double (self->settings, "playback-rate", rate);
  if (self->playing)
    {
      /* Keep going from the frame shown, on the new rate's grid. */
      restart_count (self);
    }
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_RATE]);
}

gboolean
broome_playback_get_hold (BroomePlayback *self)
{
  g_return_val_if_fail (BROOME_IS_PLAYBACK (self), FALSE);
  return self->hold;
}

void
broome_playback_set_hold (BroomePlayback *self, gboolean hold)
{
  g_return_if_fail (BROOME_IS_PLAYBACK (self));
  hold = !!hold;
  if (hold == self->hold)
    return;
  self->hold = hold;
  apply_hold (self);
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_SAMPLING]);
}

gint64
broome_playback_get_start_frame_time (BroomePlayback *self)
{
  g_return_val_if_fail (BROOME_IS_PLAYBACK (self), 0);
  return self->start_us;
}

double
broome_playback_get_played_time (BroomePlayback *self)
{
  g_return_val_if_fail (BROOME_IS_PLAYBACK (self), 0);
  return self->played;
}

static void
on_rate_combo_changed (GtkComboBox *combo, BroomePlayback *self)
{
  const char *id = gtk_combo_box_get_active_id (combo);
  if (id != NULL)
    broome_playback_set_rate (self, g_ascii_strtod (id, NULL));
}

static void
on_settings_changed (GSettings *settings, const char *key, BroomePlayback *self)
{
  if (g_strcmp0 (key, "playback-rate") == 0)
    broome_playback_set_rate (self, g_settings_get_double (settings, key));
}

static void
broome_playback_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  BroomePlayback *self = BROOME_PLAYBACK (object);

  switch (prop_id)
    {
    case PROP_PLAYING:
      g_value_set_boolean (value, self->playing);
      break;
    case PROP_LOOP:
      g_value_set_boolean (value, self->loop);
      break;
    case PROP_RATE:
      g_value_set_double (value, self->rate);
      break;
    case PROP_SAMPLING:
      g_value_set_string (value, self->hold ? "hold" : "inbetween");
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_playback_set_property (GObject *object, guint prop_id, const GValue *value,
                              GParamSpec *pspec)
{
  BroomePlayback *self = BROOME_PLAYBACK (object);

  switch (prop_id)
    {
    case PROP_PLAYING:
      broome_playback_set_playing (self, g_value_get_boolean (value));
      break;
    case PROP_LOOP:
      broome_playback_set_loop (self, g_value_get_boolean (value));
      break;
    case PROP_RATE:
      broome_playback_set_rate (self, g_value_get_double (value));
      break;
    case PROP_SAMPLING:
      broome_playback_set_hold (self, g_strcmp0 (g_value_get_string (value), "hold") == 0);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_playback_dispose (GObject *object)
{
  BroomePlayback *self = BROOME_PLAYBACK (object);

  broome_playback_pause (self);
  broome_playback_set_document (self, NULL);
  broome_playback_set_settings (self, NULL);
  G_OBJECT_CLASS (broome_playback_parent_class)->dispose (object);
}

static void
broome_playback_class_init (BroomePlaybackClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  const GParamFlags flags = G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;

  object_class->dispose = broome_playback_dispose;
  object_class->get_property = broome_playback_get_property;
  object_class->set_property = broome_playback_set_property;

  properties[PROP_PLAYING] = g_param_spec_boolean ("playing", NULL, NULL, FALSE, flags);
  properties[PROP_LOOP] = g_param_spec_boolean ("loop", NULL, NULL, TRUE, flags);
  properties[PROP_RATE] = g_param_spec_double ("rate", NULL, NULL, 0, 1000, 30, flags);
  properties[PROP_SAMPLING] = g_param_spec_string ("sampling", NULL, NULL, "inbetween", flags);
  g_object_class_install_properties (object_class, N_PROPS, properties);

  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-playback.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomePlayback, play_button);
  gtk_widget_class_bind_template_child (widget_class, BroomePlayback, play_image);
  gtk_widget_class_bind_template_child (widget_class, BroomePlayback, rate_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomePlayback, time_label);
  gtk_widget_class_bind_template_callback (widget_class, on_rate_combo_changed);

  gtk_widget_class_set_css_name (widget_class, "transport");
}

static void
broome_playback_init (BroomePlayback *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  self->loop = TRUE;
  self->rate = 30;
  show_rate (self);
}

GtkWidget *
broome_playback_new (void)
{
  return g_object_new (BROOME_TYPE_PLAYBACK, NULL);
}

void
broome_playback_set_document (BroomePlayback *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_PLAYBACK (self));
  g_return_if_fail (document == NULL || BROOME_IS_DOCUMENT (document));

  if (self->document == document)
    return;
  broome_playback_pause (self);
  if (self->document != NULL)
    {
      g_clear_signal_handler (&self->time_id, self->document);
      g_clear_signal_handler (&self->clip_id, self->document);
      g_clear_object (&self->document);
    }
  if (document != NULL)
    {
      self->document = g_object_ref (document);
      self->time_id = g_signal_connect_swapped (document, "notify::current-time",
                                                G_CALLBACK (on_time_changed), self);
      self->clip_id = g_signal_connect_swapped (document, "notify::current-clip",
                                                G_CALLBACK (update_time_label), self);
      apply_hold (self);
    }
  update_time_label (self);
}

void
broome_playback_set_settings (BroomePlayback *self, GSettings *settings)
{
  g_return_if_fail (BROOME_IS_PLAYBACK (self));
  g_return_if_fail (settings == NULL || G_IS_SETTINGS (settings));

  if (self->settings == settings)
    return;
  if (self->settings != NULL)
    {
      g_clear_signal_handler (&self->settings_id, self->settings);
      g_clear_object (&self->settings);
    }
  if (settings != NULL)
    {
      self->settings = g_object_ref (settings);
      self->settings_id
          = g_signal_connect (settings, "changed", G_CALLBACK (on_settings_changed), self);
      broome_playback_set_rate (self, g_settings_get_double (settings, "playback-rate"));
    }
}
