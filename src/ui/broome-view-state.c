/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeViewState: the display toggles, the settings they read, and the shared frame scene. */

#include "config.h"

#include "broome-view-state.h"

struct _BroomeViewState
{
  GObject parent_instance;

  /* owned */
  BroomeDocument *document;
  GSettings *settings;
  BScene *scene;

  BSceneSettings scene_settings;
  gboolean onion_skin;
  gboolean dirty;
  gboolean playing;
  gboolean scrubbed; /* the time changed by a scrub since the scene was built */
  GArray *last_ghosts; /* BSceneGhost: the scene's before a scrub built it again */
  /* Pending while the time has leapt beyond the last scene's ghosts, or a scrub changed them,
   * less than GHOSTS_SETTLE_MS ago (and playback is not running): the views leave the ghosts
   * out. */
  guint ghosts_timeout;
  gulong pose_changed_id;
  gulong selection_id;
  gulong replaced_id;
};

G_DEFINE_FINAL_TYPE (BroomeViewState, broome_view_state, G_TYPE_OBJECT)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  PROP_ONION_SKIN,
  PROP_MOTION_TRAIL,
  PROP_COMPARE,
  PROP_GIMBAL_RINGS,
  PROP_EULER_DISPLAY,
  PROP_PLAYING,
  N_PROPS
};

enum
{
  INVALIDATED,
  RESET_VIEWS,
  N_SIGNALS
};

static GParamSpec *properties[N_PROPS];
static guint signals[N_SIGNALS];

/* The display rate for in-betweens and the trail when playback follows the display (0). */
#define DISPLAY_RATE 60.0

static void
invalidate (BroomeViewState *self)
{
  self->dirty = TRUE;
  g_signal_emit (self, signals[INVALIDATED], 0);
}

static void
on_pose_changed (BroomeViewState *self)
{
  if (broome_document_is_scrubbing (self->document))
    self->scrubbed = TRUE;
  invalidate (self);
}

static void
read_settings (BroomeViewState *self)
{
  BSceneSettings *s = &self->scene_settings;
  gboolean whole;
  double rate;

  if (self->settings != NULL)
    {
      s->onion_keys_before = (guint)g_settings_get_int (self->settings, "onion-before");
      s->onion_keys_after = (guint)g_settings_get_int (self->settings, "onion-after");
      whole = g_settings_get_boolean (self->settings, "onion-whole-skeleton");
      rate = g_settings_get_double (self->settings, "playback-rate");
      s->frame_rate = rate > 0 ? rate : DISPLAY_RATE;
      s->onion_opacity = g_settings_get_double (self->settings, "onion-opacity");
      s->onion_inbetweens = g_settings_get_boolean (self->settings, "onion-inbetweens");
    }
  else
    whole = FALSE;

  if (!self->onion_skin)
    s->onion_scope = B_ONION_OFF;
  else
    s->onion_scope = whole ? B_ONION_SKELETON : B_ONION_CHAIN;
}

static void
on_settings_changed (GSettings *settings, const char *key, BroomeViewState *self)
{
  read_settings (self);
  invalidate (self);
}

/* Without the compiled schema (an uninstalled build run from elsewhere) g_settings_new would
 * abort; the view falls back to the built-in defaults instead. */
static GSettings *
settings_if_installed (void)
{
  GSettingsSchemaSource *source = g_settings_schema_source_get_default ();
  g_autoptr (GSettingsSchema) schema = NULL;
  static const char *const keys[]
      = { "onion-before",  "onion-after",    "onion-whole-skeleton", "playback-rate",
          "onion-opacity", "onion-inbetweens" };

  if (source == NULL)
    return NULL;
  schema = g_settings_schema_source_lookup (source, APPLICATION_ID, TRUE);
  if (schema == NULL)
    return NULL;
  for (guint i = 0; i < G_N_ELEMENTS (keys); i++)
    if (!g_settings_schema_has_key (schema, keys[i]))
      return NULL;
  return g_settings_new_full (schema, NULL, NULL);
}

static gboolean *
flag_of (BroomeViewState *self, guint prop_id)
{
  switch (prop_id)
    {
    case PROP_ONION_SKIN:
      return &self->onion_skin;
    case PROP_MOTION_TRAIL:
      return &self->scene_settings.trail;
    case PROP_COMPARE:
      return &self->scene_settings.compare;
    case PROP_GIMBAL_RINGS:
      return &self->scene_settings.gimbal;
    case PROP_EULER_DISPLAY:
      return &self->scene_settings.euler_display;
    default:
      return NULL;
    }
}

static void
broome_view_state_dispose (GObject *object)
{
  BroomeViewState *self = BROOME_VIEW_STATE (object);

  broome_view_state_set_document (self, NULL);
  g_clear_object (&self->settings);
  g_clear_handle_id (&self->ghosts_timeout, g_source_remove);
  G_OBJECT_CLASS (broome_view_state_parent_class)->dispose (object);
}

static void
broome_view_state_finalize (GObject *object)
{
  BroomeViewState *self = BROOME_VIEW_STATE (object);

  g_clear_pointer (&self->scene, b_scene_free);
  g_clear_pointer (&self->last_ghosts, g_array_unref);
  G_OBJECT_CLASS (broome_view_state_parent_class)->finalize (object);
}

static void
broome_view_state_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  BroomeViewState *self = BROOME_VIEW_STATE (object);
  gboolean *flag = flag_of (self, prop_id);

  if (flag != NULL)
    g_value_set_boolean (value, *flag);
  else if (prop_id == PROP_DOCUMENT)
    g_value_set_object (value, self->document);
  else if (prop_id == PROP_PLAYING)
    g_value_set_boolean (value, self->playing);
  else
    G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
}

static void
broome_view_state_set_property (GObject *object, guint prop_id, const GValue *value,
                                GParamSpec *pspec)
{
  BroomeViewState *self = BROOME_VIEW_STATE (object);
  gboolean *flag = flag_of (self, prop_id);

  if (flag != NULL)
    {
      gboolean on = g_value_get_boolean (value);
      if (*flag == on)
        return;
      *flag = on;
      read_settings (self);
      g_object_notify_by_pspec (object, pspec);
      invalidate (self);
    }
  else if (prop_id == PROP_DOCUMENT)
    broome_view_state_set_document (self, g_value_get_object (value));
  else if (prop_id == PROP_PLAYING)
    {
      if (self->playing == g_value_get_boolean (value))
        return;
      self->playing = g_value_get_boolean (value);
      g_object_notify_by_pspec (object, pspec);
    }
  else
    G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
}

static void
broome_view_state_class_init (BroomeViewStateClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  const GParamFlags flags = G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;

  object_class->dispose = broome_view_state_dispose;
  object_class->finalize = broome_view_state_finalize;
  object_class->get_property = broome_view_state_get_property;
  object_class->set_property = broome_view_state_set_property;

  properties[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, BROOME_TYPE_DOCUMENT, flags);
  properties[PROP_ONION_SKIN] = g_param_spec_boolean ("onion-skin", NULL, NULL, TRUE, flags);
  properties[PROP_MOTION_TRAIL] = g_param_spec_boolean ("motion-trail", NULL, NULL, TRUE, flags);
  properties[PROP_COMPARE] = g_param_spec_boolean ("compare", NULL, NULL, FALSE, flags);
  properties[PROP_GIMBAL_RINGS] = g_param_spec_boolean ("gimbal-rings", NULL, NULL, FALSE, flags);
  properties[PROP_EULER_DISPLAY] = g_param_spec_boolean ("euler-display", NULL, NULL, FALSE, flags);
  /* playing: playback is running (bound to BroomePlayback:playing); its frames, a loop's
   * wrap included, always show the ghosts. */
  properties[PROP_PLAYING] = g_param_spec_boolean ("playing", NULL, NULL, FALSE, flags);
  g_object_class_install_properties (object_class, N_PROPS, properties);

  /* invalidated: something the viewports show changed; they queue a render. */
  signals[INVALIDATED] = g_signal_new ("invalidated", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST,
                                       0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  /* reset-views: a different skeleton is shown (new document); the views frame it anew. */
  signals[RESET_VIEWS] = g_signal_new ("reset-views", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST,
                                       0, NULL, NULL, NULL, G_TYPE_NONE, 0);
}

static void
reset_views (BroomeViewState *self)
{
  g_signal_emit (self, signals[RESET_VIEWS], 0);
}

static void
broome_view_state_init (BroomeViewState *self)
{
  b_scene_settings_init (&self->scene_settings);
  self->onion_skin = self->scene_settings.onion_scope != B_ONION_OFF;
  self->scene = b_scene_new ();
  self->last_ghosts = g_array_new (FALSE, FALSE, sizeof (BSceneGhost));
  self->dirty = TRUE;

  self->settings = settings_if_installed ();
  if (self->settings != NULL)
    g_signal_connect (self->settings, "changed", G_CALLBACK (on_settings_changed), self);
  read_settings (self);
}

BroomeViewState *
broome_view_state_new (void)
{
  return g_object_new (BROOME_TYPE_VIEW_STATE, NULL);
}

BroomeDocument *
broome_view_state_get_document (BroomeViewState *self)
{
  g_return_val_if_fail (BROOME_IS_VIEW_STATE (self), NULL);
  return self->document;
}

void
broome_view_state_set_document (BroomeViewState *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_VIEW_STATE (self));
  g_return_if_fail (document == NULL || BROOME_IS_DOCUMENT (document));

  if (self->document == document)
    return;
  if (self->document != NULL)
    {
      g_clear_signal_handler (&self->pose_changed_id, self->document);
      g_clear_signal_handler (&self->selection_id, self->document);
      g_clear_signal_handler (&self->replaced_id, self->document);
      g_clear_object (&self->document);
    }
  if (document != NULL)
    {
      self->document = g_object_ref (document);
      /* Every document change ends in a re-sample, so pose-changed covers edits too. */
      self->pose_changed_id
          = g_signal_connect_swapped (document, "pose-changed", G_CALLBACK (on_pose_changed), self);
      self->selection_id = g_signal_connect_swapped (document, "notify::selected-bone",
                                                     G_CALLBACK (invalidate), self);
      self->replaced_id
          = g_signal_connect_swapped (document, "replaced", G_CALLBACK (reset_views), self);
    }
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_DOCUMENT]);
  invalidate (self);
  reset_views (self);
}

/* Whether t lies outside the span of the scene's ghosts, which are in time order (none:
 * FALSE). */
static gboolean
beyond_ghosts (const BScene *scene, double t)
{
  guint n = scene->ghosts->len;

  return n > 0
         && (t < g_array_index (scene->ghosts, BSceneGhost, 0).time
             || t > g_array_index (scene->ghosts, BSceneGhost, n - 1).time);
}

/* Whether the scene's ghosts are drawn as the last ones were (built at another time): the
 * same times and kinds, and no in-between among them (those fade with their distance from
 * the time). */
static gboolean
same_ghosts (const GArray *last, const BScene *scene)
{
  if (last->len != scene->ghosts->len)
    return FALSE;
  for (guint i = 0; i < last->len; i++)
    {
      const BSceneGhost *a = &g_array_index (last, BSceneGhost, i);
      const BSceneGhost *b = &g_array_index (scene->ghosts, BSceneGhost, i);

      if (a->time != b->time || a->kind != b->kind || b->kind == B_GHOST_INBETWEEN_BEFORE
          || b->kind == B_GHOST_INBETWEEN_AFTER)
        return FALSE;
    }
  return TRUE;
}

/* How long the time stays without leaping before the ghosts that waited are drawn: longer
 * than the pointer's events of a drag are apart, so that dragging fast along the timeline
 * shows the poses without ghosts coming and going every other frame. */
#define GHOSTS_SETTLE_MS 60

static gboolean
show_ghosts (gpointer data)
{
  BroomeViewState *self = data;

  self->ghosts_timeout = 0;
  /* The same scene, drawn again with its ghosts. */
  g_signal_emit (self, signals[INVALIDATED], 0);
  return G_SOURCE_REMOVE;
}

const BScene *
broome_view_state_get_scene (BroomeViewState *self)
{
  BSceneInput input;
  gboolean leap, scrub_step;

  g_return_val_if_fail (BROOME_IS_VIEW_STATE (self), NULL);

  if (self->document == NULL)
    return NULL;
  if (!self->dirty)
    return self->scene;

  input.skeleton = broome_document_get_skeleton (self->document);
  input.pose = broome_document_get_pose (self->document);
  input.clip = broome_document_get_clip (self->document);
  input.time = input.clip != NULL
                   ? b_clip_map_time (input.clip, broome_document_get_current_time (self->document))
                   : 0;
  input.selected = broome_document_get_selected_bone (self->document);
  input.settings = &self->scene_settings;
  /* A jump of the time (Home, End, a click far along the timeline) changes every ghost, and
   * so does most of a scrub's every move: drawing them takes most of a frame under a software
   * renderer, so the views show the new pose at once and the ghosts once the time settles.
   * Playback and steps (the keys, the playback bar) keep the ghosts of every frame. */
  leap = !self->playing && beyond_ghosts (self->scene, input.time);
  scrub_step = !self->playing && self->scrubbed && !leap;
  if (scrub_step)
    {
      g_array_set_size (self->last_ghosts, 0);
      g_array_append_vals (self->last_ghosts, self->scene->ghosts->data,
                           self->scene->ghosts->len);
    }
  b_scene_build (self->scene, &input);
  if (scrub_step && !same_ghosts (self->last_ghosts, self->scene))
    leap = TRUE;
  self->dirty = FALSE;
  self->scrubbed = FALSE;
  /* each leap waits anew (a drag leaps at every event) */
  if (self->playing || self->scene->ghosts->len == 0 || leap)
    g_clear_handle_id (&self->ghosts_timeout, g_source_remove);
  if (leap && self->scene->ghosts->len > 0)
    self->ghosts_timeout = g_timeout_add (GHOSTS_SETTLE_MS, show_ghosts, self);
  return self->scene;
}

gboolean
broome_view_state_get_ghosts_wait (BroomeViewState *self)
{
  g_return_val_if_fail (BROOME_IS_VIEW_STATE (self), FALSE);
  return self->ghosts_timeout != 0;
}

const BSceneSettings *
broome_view_state_get_settings (BroomeViewState *self)
{
  g_return_val_if_fail (BROOME_IS_VIEW_STATE (self), NULL);
  return &self->scene_settings;
}

GSettings *
broome_view_state_get_gsettings (BroomeViewState *self)
{
  g_return_val_if_fail (BROOME_IS_VIEW_STATE (self), NULL);
  return self->settings;
}
