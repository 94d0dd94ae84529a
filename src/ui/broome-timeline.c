/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeTimeline: the object, its layout (time <-> x, rows), the key selection and the edits
 * the keyboard, the context menu and the window's actions share. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-keyframe-dialog.h"
#include "broome-timeline-private.h"

G_DEFINE_FINAL_TYPE (BroomeTimeline, broome_timeline, GTK_TYPE_DRAWING_AREA)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  N_PROPS
};

static GParamSpec *properties[N_PROPS];

/* The copied keys, shared by every window so keys can go from one document to another. */
static BroomeKeyClipboard *clipboard;

const BClip *
broome_timeline_clip (BroomeTimeline *self)
{
  return self->document != NULL ? broome_document_get_clip (self->document) : NULL;
}

static double
clip_duration (BroomeTimeline *self)
{
  const BClip *clip = broome_timeline_clip (self);
  return clip != NULL ? clip->duration : 1.0;
}

static double
keys_width (BroomeTimeline *self)
{
  return MAX (1.0,
              gtk_widget_get_allocated_width (GTK_WIDGET (self)) - TL_HEADER_WIDTH - 2 * TL_MARGIN);
}

double
broome_timeline_pixels_per_second (BroomeTimeline *self)
{
  if (self->zoom > 0)
    return self->zoom;
  return keys_width (self) / clip_duration (self);
}

static double
scroll_start (BroomeTimeline *self)
{
  return self->zoom > 0 ? self->scroll_time : 0;
}

double
broome_timeline_time_to_x (BroomeTimeline *self, double time)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), 0);
  return TL_HEADER_WIDTH + TL_MARGIN
         + (time - scroll_start (self)) * broome_timeline_pixels_per_second (self);
}

double
broome_timeline_x_to_time_unclamped (BroomeTimeline *self, double x)
{
  return scroll_start (self)
         + (x - TL_HEADER_WIDTH - TL_MARGIN) / broome_timeline_pixels_per_second (self);
}

double
broome_timeline_x_to_time (BroomeTimeline *self, double x)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), 0);
  return CLAMP (broome_timeline_x_to_time_unclamped (self, x), 0.0, clip_duration (self));
}

/* ---- rows ----------------------------------------------------------------------------- */

static gboolean
bone_has_keys (const BClip *clip, guint bone)
{
  for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
    if (b_track_n_keys (b_clip_track (clip, bone, kind)) > 0)
      return TRUE;
  return FALSE;
}

/* Summary first, then the selected bone (keyed or not: where its keys will go), then every
 * other keyed bone in skeleton order. */
void
broome_timeline_rebuild_rows (BroomeTimeline *self)
{
  const BClip *clip = broome_timeline_clip (self);
  int selected = self->document ? broome_document_get_selected_bone (self->document) : -1;
  int summary = -1;

  g_array_set_size (self->rows, 0);
  if (clip == NULL)
    return;
  g_array_append_val (self->rows, summary);
  if (selected >= 0 && (guint)selected < clip->bones->len)
    g_array_append_val (self->rows, selected);
  for (guint b = 0; b < clip->bones->len; b++)
    if ((int)b != selected && bone_has_keys (clip, b))
      {
        int bone = (int)b;
        g_array_append_val (self->rows, bone);
      }
}

double
broome_timeline_row_top (BroomeTimeline *self, guint row)
{
  return BROOME_TIMELINE_RULER_HEIGHT + 2 + row * TL_ROW_HEIGHT - self->scroll_y;
}

int
broome_timeline_row_at (BroomeTimeline *self, double y)
{
  double top;
  int row;

  if (y < BROOME_TIMELINE_RULER_HEIGHT)
    return -1;
  top = broome_timeline_row_top (self, 0);
  row = (int)floor ((y - top) / TL_ROW_HEIGHT);
  return row >= 0 && (guint)row < self->rows->len ? row : -1;
}

double
broome_timeline_key_y (BroomeTimeline *self, guint row, BTrackKind kind)
{
  double centre = broome_timeline_row_top (self, row) + TL_ROW_HEIGHT / 2;

  /* Rotation keys on the row's line; translation and scale, smaller, just under it. */
  switch (kind)
    {
    case B_TRACK_TRANSLATION:
      return centre + 4;
    case B_TRACK_SCALE:
      return centre + 6;
    case B_TRACK_ROTATION:
    case B_TRACK_N_KINDS:
    default:
      return centre;
    }
}

guint
broome_timeline_get_n_rows (BroomeTimeline *self)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), 0);
  return self->rows->len;
}

int
broome_timeline_get_row_bone (BroomeTimeline *self, guint row)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), -1);
  g_return_val_if_fail (row < self->rows->len, -1);
  return g_array_index (self->rows, int, row);
}

double
broome_timeline_bone_y (BroomeTimeline *self, int bone)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), -1);

  for (guint row = 0; row < self->rows->len; row++)
    if (g_array_index (self->rows, int, row) == bone)
      {
        double y = broome_timeline_row_top (self, row) + TL_ROW_HEIGHT / 2;
        if (y < BROOME_TIMELINE_RULER_HEIGHT
            || y > gtk_widget_get_allocated_height (GTK_WIDGET (self)))
          return -1;
        return y;
      }
  return -1;
}

/* ---- zoom and scroll ------------------------------------------------------------------- */

static void
clamp_scroll (BroomeTimeline *self)
{
  double height = gtk_widget_get_allocated_height (GTK_WIDGET (self));
  double rows_height = self->rows->len * TL_ROW_HEIGHT + 4;
  double visible = height - BROOME_TIMELINE_RULER_HEIGHT;

  self->scroll_y = CLAMP (self->scroll_y, 0, MAX (0, rows_height - visible));
  if (self->zoom > 0)
    {
      double span = keys_width (self) / self->zoom;
      double duration = clip_duration (self);
      self->scroll_time = CLAMP (self->scroll_time, 0, MAX (0, duration - span));
    }
}

void
broome_timeline_set_zoom (BroomeTimeline *self, double pixels_per_second)
{
  double fit;

  g_return_if_fail (BROOME_IS_TIMELINE (self));
  g_return_if_fail (pixels_per_second >= 0);

  fit = keys_width (self) / clip_duration (self);
  /* Zoomed out as far as the whole clip is fitting again. */
  if (pixels_per_second <= fit * 1.0001)
    pixels_per_second = 0;
  self->zoom = MIN (pixels_per_second, TL_MAX_ZOOM);
  clamp_scroll (self);
  broome_timeline_queue_redraw (self);
}

double
broome_timeline_get_zoom (BroomeTimeline *self)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), 0);
  return self->zoom;
}

void
broome_timeline_set_scroll (BroomeTimeline *self, double start_time)
{
  g_return_if_fail (BROOME_IS_TIMELINE (self));
  self->scroll_time = start_time;
  clamp_scroll (self);
  broome_timeline_queue_redraw (self);
}

double
broome_timeline_get_scroll (BroomeTimeline *self)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), 0);
  return scroll_start (self);
}

void
broome_timeline_set_inbetween_rate (BroomeTimeline *self, double rate)
{
  g_return_if_fail (BROOME_IS_TIMELINE (self));
  self->inbetween_rate = rate;
  broome_timeline_queue_redraw (self);
}

/* ---- edits ----------------------------------------------------------------------------- */

gboolean
broome_timeline_delete_selected (BroomeTimeline *self)
{
  gboolean done;

  g_return_val_if_fail (BROOME_IS_TIMELINE (self), FALSE);
  if (self->document == NULL || self->selection->len == 0)
    return FALSE;
  done = broome_keys_delete (self->document, (BroomeKeyRef *)self->selection->data,
                             self->selection->len);
  broome_timeline_clear_selection (self);
  return done;
}

gboolean
broome_timeline_copy (BroomeTimeline *self)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), FALSE);
  if (self->document == NULL || self->selection->len == 0)
    return FALSE;
  g_clear_pointer (&clipboard, broome_key_clipboard_free);
  clipboard = broome_key_clipboard_copy (self->document, (BroomeKeyRef *)self->selection->data,
                                         self->selection->len);
  return broome_key_clipboard_get_n_keys (clipboard) > 0;
}

gboolean
broome_timeline_paste (BroomeTimeline *self)
{
  g_autofree BroomeKeyRef *pasted = NULL;
  const BClip *clip;
  guint n = 0;
  double t;

  g_return_val_if_fail (BROOME_IS_TIMELINE (self), FALSE);
  clip = broome_timeline_clip (self);
  if (clipboard == NULL || clip == NULL)
    return FALSE;
  pasted = g_new (BroomeKeyRef, broome_key_clipboard_get_n_keys (clipboard));
  t = broome_document_get_current_time (self->document);
  if (!broome_key_clipboard_paste (clipboard, self->document, t,
                                   broome_document_get_selected_bone (self->document), pasted, &n))
    return FALSE;
  broome_timeline_set_selection (self, pasted, n);
  return TRUE;
}

gboolean
broome_timeline_set_selection_interp (BroomeTimeline *self, BInterp interp)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), FALSE);
  if (self->document == NULL || self->selection->len == 0)
    return FALSE;
  return broome_keys_set_interp (self->document, (BroomeKeyRef *)self->selection->data,
                                 self->selection->len, interp);
}

gboolean
broome_timeline_goto_key (BroomeTimeline *self, int direction)
{
  const BClip *clip;
  int bone;
  double now, best = direction < 0 ? -G_MAXDOUBLE : G_MAXDOUBLE;
  gboolean found = FALSE;

  g_return_val_if_fail (BROOME_IS_TIMELINE (self), FALSE);
  clip = broome_timeline_clip (self);
  if (clip == NULL)
    return FALSE;
  bone = broome_document_get_selected_bone (self->document);
  now = broome_document_get_current_time (self->document);
  for (guint b = 0; b < clip->bones->len; b++)
    {
      /* The selected bone's keys when it has any, else everyone's. */
      if (bone >= 0 && bone_has_keys (clip, (guint)bone) && b != (guint)bone)
        continue;
      for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
        {
          const BTrack *track = b_clip_track (clip, b, kind);
          for (guint i = 0; i < b_track_n_keys (track); i++)
            {
              double t = b_track_time (track, i);
              if (direction < 0 ? (t < now - 1e-9 && t > best) : (t > now + 1e-9 && t < best))
                {
                  best = t;
                  found = TRUE;
                }
            }
        }
    }
  if (found)
    broome_document_set_current_time (self->document, best);
  return found;
}

void
broome_timeline_step (BroomeTimeline *self, int frames)
{
  const BClip *clip;
  double t, frame;

  g_return_if_fail (BROOME_IS_TIMELINE (self));
  clip = broome_timeline_clip (self);
  if (clip == NULL)
    return;
  t = broome_document_get_current_time (self->document);
  frame = clip->key_rate > 0 ? 1.0 / clip->key_rate : clip->duration / 10;
  broome_document_set_current_time (self->document, b_clip_snap (clip, t + frames * frame));
}

gboolean
broome_timeline_edit_key (BroomeTimeline *self)
{
  const BClip *clip;
  GtkWidget *toplevel;
  BroomeKeyframeDialog *dialog;
  int bone = -1;
  double time = 0;

  g_return_val_if_fail (BROOME_IS_TIMELINE (self), FALSE);
  clip = broome_timeline_clip (self);
  if (clip == NULL)
    return FALSE;

  for (guint i = 0; i < self->selection->len && bone < 0; i++)
    {
      const BroomeKeyRef *r = &g_array_index (self->selection, BroomeKeyRef, i);
      if (r->kind == B_TRACK_ROTATION)
        {
          bone = (int)r->bone;
          time = r->time;
        }
    }
  if (bone < 0)
    {
      bone = broome_document_get_selected_bone (self->document);
      time = broome_document_get_current_time (self->document);
      /* No key here: the dialog makes one on the key-rate grid. */
      if (bone >= 0 && broome_key_find (clip, (guint)bone, B_TRACK_ROTATION, time) < 0)
        time = CLAMP (b_clip_snap (clip, time), 0, clip->duration);
    }
  if (bone < 0)
    return FALSE;

  toplevel = gtk_widget_get_toplevel (GTK_WIDGET (self));
  dialog = broome_keyframe_dialog_new (GTK_IS_WINDOW (toplevel) ? GTK_WINDOW (toplevel) : NULL,
                                       self->document, (guint)bone, time);
  gtk_window_present (GTK_WINDOW (dialog));
  return TRUE;
}

/* ---- the object ------------------------------------------------------------------------ */

static void
update_accessible (BroomeTimeline *self)
{
  const BClip *clip = broome_timeline_clip (self);
  g_autofree char *text = NULL;
  double t;

  if (clip == NULL)
    return;
  t = broome_document_get_current_time (self->document);
  /* TRANSLATORS: accessible description of the timeline: the playhead time in seconds, then
   * its frame and the last frame at the clip's key rate */
  text = g_strdup_printf (_ ("Playhead at %.2f s, frame %g of %g"), t,
                          round (t * clip->key_rate * 100) / 100,
                          round (clip->duration * clip->key_rate * 100) / 100);
  atk_object_set_description (gtk_widget_get_accessible (GTK_WIDGET (self)), text);
}

static void
on_document_changed (BroomeTimeline *self)
{
  /* A drag's preview would show keys the change may have moved. */
  broome_timeline_cancel_drag (self);
  broome_timeline_prune_selection (self);
  broome_timeline_rebuild_rows (self);
  clamp_scroll (self);
  broome_timeline_queue_redraw (self);
}

void
broome_timeline_queue_redraw (BroomeTimeline *self)
{
  self->layer_valid = FALSE;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

/* Only the playhead moved. */
static void
on_time_changed (BroomeTimeline *self)
{
  update_accessible (self);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
on_rows_changed (BroomeTimeline *self)
{
  broome_timeline_prune_selection (self);
  broome_timeline_rebuild_rows (self);
  clamp_scroll (self);
  update_accessible (self);
  broome_timeline_queue_redraw (self);
}

static void
on_clip_changed (BroomeTimeline *self)
{
  broome_timeline_cancel_drag (self);
  broome_timeline_selection_clear (self);
  self->zoom = 0;
  on_rows_changed (self);
}

/* Also after an edit's preview (a key dragged, a dialog's change not yet applied), which has
 * no signal of its own: the draw sees from the clip and its tracks whether the rows changed. */
static void
on_pose_changed (BroomeTimeline *self)
{
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
broome_timeline_size_allocate (GtkWidget *widget, GtkAllocation *allocation)
{
  GTK_WIDGET_CLASS (broome_timeline_parent_class)->size_allocate (widget, allocation);
  clamp_scroll (BROOME_TIMELINE (widget));
}

static void
broome_timeline_get_preferred_height (GtkWidget *widget, int *minimum, int *natural)
{
  BroomeTimeline *self = BROOME_TIMELINE (widget);
  guint rows = MAX (3, MIN (self->rows->len, 7));

  *minimum = (int)(BROOME_TIMELINE_RULER_HEIGHT + 3 * TL_ROW_HEIGHT + 6);
  *natural = (int)(BROOME_TIMELINE_RULER_HEIGHT + rows * TL_ROW_HEIGHT + 6);
}

static void
broome_timeline_dispose (GObject *object)
{
  BroomeTimeline *self = BROOME_TIMELINE (object);

  broome_timeline_set_document (self, NULL);
  G_OBJECT_CLASS (broome_timeline_parent_class)->dispose (object);
}

static void
broome_timeline_finalize (GObject *object)
{
  BroomeTimeline *self = BROOME_TIMELINE (object);

  g_array_unref (self->rows);
  g_array_unref (self->selection);
  g_hash_table_unref (self->selected_set);
  g_clear_pointer (&self->rubber_base, g_array_unref);
  g_clear_pointer (&self->layer, cairo_surface_destroy);
  G_OBJECT_CLASS (broome_timeline_parent_class)->finalize (object);
}

static void
broome_timeline_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  BroomeTimeline *self = BROOME_TIMELINE (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT:
      g_value_set_object (value, self->document);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_timeline_set_property (GObject *object, guint prop_id, const GValue *value,
                              GParamSpec *pspec)
{
  BroomeTimeline *self = BROOME_TIMELINE (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT:
      broome_timeline_set_document (self, g_value_get_object (value));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_timeline_class_init (BroomeTimelineClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = broome_timeline_dispose;
  object_class->finalize = broome_timeline_finalize;
  object_class->get_property = broome_timeline_get_property;
  object_class->set_property = broome_timeline_set_property;
  widget_class->draw = broome_timeline_draw;
  widget_class->button_press_event = broome_timeline_button_press;
  widget_class->button_release_event = broome_timeline_button_release;
  widget_class->motion_notify_event = broome_timeline_motion_notify;
  widget_class->scroll_event = broome_timeline_scroll;
  widget_class->key_press_event = broome_timeline_key_press;
  widget_class->query_tooltip = broome_timeline_query_tooltip;
  widget_class->size_allocate = broome_timeline_size_allocate;
  widget_class->get_preferred_height = broome_timeline_get_preferred_height;

  properties[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, BROOME_TYPE_DOCUMENT,
                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, properties);

  gtk_widget_class_set_css_name (widget_class, "timeline");
}

static void
broome_timeline_init (BroomeTimeline *self)
{
  GtkWidget *widget = GTK_WIDGET (self);
  AtkObject *accessible;

  self->rows = g_array_new (FALSE, FALSE, sizeof (int));
  self->selection = g_array_new (FALSE, FALSE, sizeof (BroomeKeyRef));
  self->selected_set = broome_timeline_selection_set_new ();

  gtk_widget_set_can_focus (widget, TRUE);
  gtk_widget_set_has_tooltip (widget, TRUE);
  gtk_widget_add_events (widget, GDK_BUTTON_PRESS_MASK | GDK_BUTTON_RELEASE_MASK
                                     | GDK_POINTER_MOTION_MASK | GDK_KEY_PRESS_MASK
                                     | GDK_SCROLL_MASK | GDK_SMOOTH_SCROLL_MASK);

  accessible = gtk_widget_get_accessible (widget);
  atk_object_set_name (accessible, _ ("Timeline"));
  atk_object_set_role (accessible, ATK_ROLE_SLIDER);
}

GtkWidget *
broome_timeline_new (void)
{
  return g_object_new (BROOME_TYPE_TIMELINE, NULL);
}

BroomeDocument *
broome_timeline_get_document (BroomeTimeline *self)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), NULL);
  return self->document;
}

void
broome_timeline_set_document (BroomeTimeline *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_TIMELINE (self));
  g_return_if_fail (document == NULL || BROOME_IS_DOCUMENT (document));

  if (self->document == document)
    return;

  broome_timeline_cancel_drag (self);
  if (self->document != NULL)
    {
      g_clear_signal_handler (&self->pose_changed_id, self->document);
      g_clear_signal_handler (&self->changed_id, self->document);
      g_clear_signal_handler (&self->selection_id, self->document);
      g_clear_signal_handler (&self->clip_id, self->document);
      g_clear_signal_handler (&self->time_id, self->document);
      g_clear_object (&self->document);
    }
  broome_timeline_selection_clear (self);
  if (document != NULL)
    {
      self->document = g_object_ref (document);
      self->pose_changed_id
          = g_signal_connect_swapped (document, "pose-changed", G_CALLBACK (on_pose_changed), self);
      self->changed_id
          = g_signal_connect_swapped (document, "changed", G_CALLBACK (on_document_changed), self);
      self->selection_id = g_signal_connect_swapped (document, "notify::selected-bone",
                                                     G_CALLBACK (on_rows_changed), self);
      self->clip_id = g_signal_connect_swapped (document, "notify::current-clip",
                                                G_CALLBACK (on_clip_changed), self);
      self->time_id = g_signal_connect_swapped (document, "notify::current-time",
                                                G_CALLBACK (on_time_changed), self);
    }
  self->zoom = 0;
  self->scroll_y = 0;
  broome_timeline_rebuild_rows (self);
  update_accessible (self);
  gtk_widget_queue_resize (GTK_WIDGET (self));
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_DOCUMENT]);
}
