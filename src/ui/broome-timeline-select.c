/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The timeline's key selection and its hit tests: which key is under the pointer, which lie in
 * a rubber band, which share a time. */

#include "config.h"

#include <math.h>

#include "broome-timeline-private.h"

/* ---- selection ------------------------------------------------------------------------- */

/* The selection is an array (its order is the API's) and a hash set of the same keys, so that
 * drawing a long motion capture with every key selected stays linear. The set holds times in
 * tenths of a microsecond; a lookup tries the neighbouring tenths too, so a key found by a time
 * a rounding away (a dragged key's original time) still matches. */
typedef struct
{
  guint bone;
  guint kind;
  gint64 tick;
} SelKey;

static guint
sel_key_hash (gconstpointer p)
{
  const SelKey *k = p;
  return g_int64_hash (&k->tick) ^ (k->bone * 2654435761u) ^ (k->kind << 29);
}

static gboolean
sel_key_equal (gconstpointer a, gconstpointer b)
{
  const SelKey *x = a, *y = b;
  return x->bone == y->bone && x->kind == y->kind && x->tick == y->tick;
}

GHashTable *
broome_timeline_selection_set_new (void)
{
  return g_hash_table_new_full (sel_key_hash, sel_key_equal, g_free, NULL);
}

static gint64
time_tick (double time)
{
  return (gint64)llround (time * 1e7);
}

static void
selection_index (BroomeTimeline *self, const BroomeKeyRef *ref)
{
  SelKey *k = g_new (SelKey, 1);

  k->bone = ref->bone;
  k->kind = ref->kind;
  k->tick = time_tick (ref->time);
  g_hash_table_add (self->selected_set, k);
}

gboolean
broome_timeline_is_selected (BroomeTimeline *self, guint bone, BTrackKind kind, double time)
{
  SelKey k = { bone, kind, time_tick (time) };

  if (self->selection->len == 0)
    return FALSE;
  for (int d = -1; d <= 1; d++)
    {
      SelKey n = k;
      n.tick += d;
      if (g_hash_table_contains (self->selected_set, &n))
        return TRUE;
    }
  return FALSE;
}

void
broome_timeline_selection_clear (BroomeTimeline *self)
{
  g_array_set_size (self->selection, 0);
  g_hash_table_remove_all (self->selected_set);
}

void
broome_timeline_selection_add (BroomeTimeline *self, const BroomeKeyRef *ref)
{
  if (broome_timeline_is_selected (self, ref->bone, ref->kind, ref->time))
    return;
  g_array_append_val (self->selection, *ref);
  selection_index (self, ref);
}

/* Keeps the keys keep (data) says, in order; the set is rebuilt. */
static void
selection_filter (BroomeTimeline *self,
                  gboolean (*keep) (BroomeTimeline *, const BroomeKeyRef *, gpointer),
                  gpointer data)
{
  guint kept = 0;

  g_hash_table_remove_all (self->selected_set);
  for (guint i = 0; i < self->selection->len; i++)
    {
      BroomeKeyRef ref = g_array_index (self->selection, BroomeKeyRef, i);
      if (!keep (self, &ref, data))
        continue;
      g_array_index (self->selection, BroomeKeyRef, kept++) = ref;
      selection_index (self, &ref);
    }
  g_array_set_size (self->selection, kept);
}

static gboolean
keep_unless_same (BroomeTimeline *self, const BroomeKeyRef *ref, gpointer data)
{
  const BroomeKeyRef *gone = data;
  return !(ref->bone == gone->bone && ref->kind == gone->kind
           && fabs (ref->time - gone->time) <= 1e-9);
}

void
broome_timeline_selection_remove (BroomeTimeline *self, const BroomeKeyRef *ref)
{
  if (broome_timeline_is_selected (self, ref->bone, ref->kind, ref->time))
    selection_filter (self, keep_unless_same, (gpointer)ref);
}

void
broome_timeline_selection_changed (BroomeTimeline *self)
{
  broome_timeline_queue_redraw (self);
}

static gboolean
keep_existing (BroomeTimeline *self, const BroomeKeyRef *ref, gpointer data)
{
  const BClip *clip = data;
  return clip != NULL && broome_key_find (clip, ref->bone, ref->kind, ref->time) >= 0;
}

/* Keys that an edit or undo took away leave the selection. */
void
broome_timeline_prune_selection (BroomeTimeline *self)
{
  if (self->selection->len > 0)
    selection_filter (self, keep_existing, (gpointer)broome_timeline_clip (self));
}

const BroomeKeyRef *
broome_timeline_get_selection (BroomeTimeline *self, guint *n_keys)
{
  g_return_val_if_fail (BROOME_IS_TIMELINE (self), NULL);
  if (n_keys)
    *n_keys = self->selection->len;
  return (const BroomeKeyRef *)self->selection->data;
}

void
broome_timeline_set_selection (BroomeTimeline *self, const BroomeKeyRef *keys, guint n_keys)
{
  g_return_if_fail (BROOME_IS_TIMELINE (self));
  broome_timeline_selection_clear (self);
  for (guint i = 0; i < n_keys; i++)
    broome_timeline_selection_add (self, &keys[i]);
  broome_timeline_prune_selection (self);
  broome_timeline_selection_changed (self);
}

void
broome_timeline_clear_selection (BroomeTimeline *self)
{
  g_return_if_fail (BROOME_IS_TIMELINE (self));
  broome_timeline_selection_clear (self);
  broome_timeline_selection_changed (self);
}

gboolean
broome_timeline_select_key (BroomeTimeline *self, guint bone, BTrackKind kind, double time,
                            gboolean add)
{
  const BClip *clip;
  int index;
  BroomeKeyRef ref;

  g_return_val_if_fail (BROOME_IS_TIMELINE (self), FALSE);
  clip = broome_timeline_clip (self);
  index = clip ? broome_key_find (clip, bone, kind, time) : -1;
  if (index < 0)
    return FALSE;
  if (!add)
    broome_timeline_selection_clear (self);
  ref = (BroomeKeyRef){ bone, kind, b_track_time (b_clip_track (clip, bone, kind), (guint)index) };
  broome_timeline_selection_add (self, &ref);
  broome_timeline_selection_changed (self);
  return TRUE;
}

void
broome_timeline_keys_at_time (BroomeTimeline *self, double time, GArray *out)
{
  const BClip *clip = broome_timeline_clip (self);

  if (clip == NULL)
    return;
  for (guint b = 0; b < clip->bones->len; b++)
    for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
      {
        const BTrack *track = b_clip_track (clip, b, kind);
        int k = b_track_find_key (track, time, 1e-9);
        if (k >= 0)
          {
            BroomeKeyRef ref = { b, kind, b_track_time (track, (guint)k) };
            g_array_append_val (out, ref);
          }
      }
}

/* The first key of track at or after t (n_keys when none). */
guint
broome_timeline_first_key_from (const BTrack *track, double t)
{
  int i = b_track_find_segment (track, t);

  if (i < 0)
    return 0;
  return b_track_time (track, (guint)i) >= t ? (guint)i : (guint)i + 1;
}

gboolean
broome_timeline_key_at (BroomeTimeline *self, double x, double y, BroomeKeyRef *key,
                        gboolean *summary)
{
  const BClip *clip = broome_timeline_clip (self);
  int row = broome_timeline_row_at (self, y);
  double reach = TL_KEY_RADIUS + 2;
  double t0, t1, best = G_MAXDOUBLE;
  gboolean found = FALSE;
  int bone;

  if (clip == NULL || row < 0 || x < TL_HEADER_WIDTH)
    return FALSE;
  bone = g_array_index (self->rows, int, row);
  if (summary)
    *summary = bone < 0;
  t0 = broome_timeline_x_to_time_unclamped (self, x - reach);
  t1 = broome_timeline_x_to_time_unclamped (self, x + reach);
  for (guint b = bone >= 0 ? (guint)bone : 0; b < (bone >= 0 ? (guint)bone + 1 : clip->bones->len);
       b++)
    /* Rotation last, so it wins where markers overlap: it is the key the dialog edits. */
    for (int kind = B_TRACK_N_KINDS - 1; kind >= 0; kind--)
      {
        const BTrack *track = b_clip_track (clip, b, kind);
        double ky = broome_timeline_key_y (self, (guint)row, bone < 0 ? B_TRACK_ROTATION : kind);

        if (fabs (y - ky) > reach)
          continue;
        for (guint i = broome_timeline_first_key_from (track, t0);
             i < b_track_n_keys (track) && b_track_time (track, i) <= t1; i++)
          {
            double kx = broome_timeline_time_to_x (self, b_track_time (track, i));
            double d = fabs (kx - x) + (kind == B_TRACK_ROTATION ? 0 : 0.5);
            if (d <= best)
              {
                best = d;
                *key = (BroomeKeyRef){ b, kind, b_track_time (track, i) };
                found = TRUE;
              }
          }
      }
  return found;
}

/* Every key whose marker lies in the rectangle (a key may come twice: once from its bone's row,
 * once from the summary row; adding to the selection keeps one). */
void
broome_timeline_keys_in_rect (BroomeTimeline *self, double x0, double y0, double x1, double y1,
                              GArray *out)
{
  const BClip *clip = broome_timeline_clip (self);
  double ly = MIN (y0, y1), hy = MAX (y0, y1);
  double t0 = broome_timeline_x_to_time_unclamped (self, MIN (x0, x1));
  double t1 = broome_timeline_x_to_time_unclamped (self, MAX (x0, x1));

  if (clip == NULL)
    return;
  for (guint row = 0; row < self->rows->len; row++)
    {
      int bone = g_array_index (self->rows, int, row);
      for (guint b = bone >= 0 ? (guint)bone : 0;
           b < (bone >= 0 ? (guint)bone + 1 : clip->bones->len); b++)
        for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
          {
            const BTrack *track = b_clip_track (clip, b, kind);
            double ky = broome_timeline_key_y (self, row, bone < 0 ? B_TRACK_ROTATION : kind);
            if (ky < ly || ky > hy)
              continue;
            for (guint i = broome_timeline_first_key_from (track, t0);
                 i < b_track_n_keys (track) && b_track_time (track, i) <= t1; i++)
              {
                BroomeKeyRef ref = { b, kind, b_track_time (track, i) };
                g_array_append_val (out, ref);
              }
          }
    }
}
