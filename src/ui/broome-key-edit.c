/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Key edits as previews and as undoable command groups, and the key clipboard. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-key-edit.h"
#include "euler-filter.h"

#define SAME_TIME 1e-9
/* How many keys back broome_key_shown_euler looks for a typed hint. */
#define SHOWN_WINDOW 32

int
broome_key_find (const BClip *clip, guint bone, BTrackKind kind, double time)
{
  g_return_val_if_fail (clip != NULL, -1);
  if (bone >= clip->bones->len || (guint)kind >= B_TRACK_N_KINDS)
    return -1;
  return b_track_find_key (b_clip_track (clip, bone, kind), time, SAME_TIME);
}

BEuler
broome_euler_reexpress (BEuler e, BEulerOrder from, BEulerOrder to)
{
  BQuat q = b_euler_to_quat (e, from);
  BEuler hint = e;

  if (from == to)
    return e;
  if (!b_euler_order_is_proper (from) && !b_euler_order_is_proper (to))
    for (int k = 0; k < 3; k++)
      for (int j = 0; j < 3; j++)
        if (b_euler_order_axis (to, j) == b_euler_order_axis (from, k))
          hint.v[j] = e.v[k];
  return b_euler_from_quat_hint (q, to, hint);
}

BEuler
broome_key_shown_euler (const BTrack *track, guint index, BEulerOrder order)
{
  guint start = index;
  BEuler e;

  g_return_val_if_fail (track != NULL && index < b_track_n_keys (track), b_euler (0, 0, 0));

  /* A bounded walk back: past a few dozen keys without a typed hint the numbers start from the
   * plain decomposition, so a long capture without hints costs the same at every key. */
  while (start > 0 && index - start < SHOWN_WINDOW
         && !b_key_hint_matches (b_track_key (track, start), order))
    start--;
  e = b_key_hint_matches (b_track_key (track, start), order)
          ? b_track_key (track, start)->hint
          : b_euler_from_quat (b_track_key (track, start)->value.q, order);
  for (guint i = start + 1; i <= index; i++)
    {
      const BKey *key = b_track_key (track, i);
      e = b_key_hint_matches (key, order) ? key->hint
                                          : b_euler_from_quat_hint (key->value.q, order, e);
    }
  return e;
}

BEuler
broome_track_euler_at (const BTrack *track, double t, BQuat q, BEulerOrder order)
{
  int i;

  g_return_val_if_fail (track != NULL, b_euler (0, 0, 0));

  if (b_track_n_keys (track) == 0)
    return b_euler_from_quat (q, order);
  i = b_track_find_key (track, t, SAME_TIME);
  if (i >= 0)
    {
      BEuler e = broome_key_shown_euler (track, (guint)i, order);
      /* The key's numbers only while they still are this rotation (a hold override shows
       * another pose at the key's time). */
      return b_euler_from_quat_hint (q, order, e);
    }
  i = b_track_find_segment (track, t);
  return b_euler_from_quat_hint (q, order,
                                 broome_key_shown_euler (track, i < 0 ? 0 : (guint)i, order));
}

static gboolean
same_rotation (BQuat a, BQuat b)
{
  return b_quat_angle_between (a, b) <= 1e-12;
}

/* The hints of a rotation track's keys re-expressed in another order (keys without a hint stay
 * without one). */
static BTrack *
reordered_track (const BTrack *src, BEulerOrder from, BEulerOrder to)
{
  BTrack *track = b_track_copy (src);

  for (guint i = 0; i < b_track_n_keys (track); i++)
    {
      BKey *key = b_track_key (track, i);
      if (key->has_hint)
        key->hint = broome_euler_reexpress (broome_key_shown_euler (src, i, from), from, to);
    }
  return track;
}

static BTrack *
edited_rotation_track (const BTrack *src, BEulerOrder old_order, const BroomeRotationEdit *edit)
{
  BTrack *track = old_order == edit->order ? b_track_copy (src)
                                           : reordered_track (src, old_order, edit->order);
  int old = isnan (edit->old_time) ? -1 : b_track_find_key (track, edit->old_time, SAME_TIME);
  BQuat q = b_euler_to_quat (edit->euler, edit->order);
  BKey key;

  if (old >= 0)
    {
      key = *b_track_key (track, (guint)old);
      b_track_remove_key (track, (guint)old);
    }
  else
    key = b_key_rotation (q);
  /* Explicit tangents (from glTF) describe the old value's curve, not the new one's. */
  if (!same_rotation (key.value.q, q))
    key.has_tangents = FALSE;
  key.value.q = q;
  key.hint = edit->euler;
  key.has_hint = TRUE;
  key.interp = (guint8)edit->interp;
  b_track_set_key (track, edit->time, &key);
  return track;
}

static const BClip *
model_clip (BroomeDocument *document)
{
  const BDocument *model = broome_document_get_model (document);
  guint clip = broome_document_get_current_clip (document);

  return clip < b_document_n_clips (model) ? b_document_clip (model, clip) : NULL;
}

void
broome_rotation_edit_preview (BroomeDocument *document, const BroomeRotationEdit *edit)
{
  const BDocument *model;
  const BClip *clip;
  BSkeleton *skeleton = NULL;
  BEulerOrder old_order;
  BTrack *track;
  BTrackKind kind = B_TRACK_ROTATION;

  g_return_if_fail (BROOME_IS_DOCUMENT (document));
  g_return_if_fail (edit != NULL);

  model = broome_document_get_model (document);
  clip = model_clip (document);
  g_return_if_fail (clip != NULL && edit->bone < b_skeleton_n_bones (model->skeleton));

  old_order = b_skeleton_bone (model->skeleton, edit->bone)->order;
  track
      = edited_rotation_track (b_clip_track (clip, edit->bone, B_TRACK_ROTATION), old_order, edit);
  if (old_order != edit->order)
    {
      skeleton = b_skeleton_copy (model->skeleton);
      b_skeleton_bone (skeleton, edit->bone)->order = edit->order;
    }
  broome_document_set_preview_tracks (document, skeleton, 1, &edit->bone, &kind, &track);
}

static void
push_tagged (BroomeDocument *document, BCommand *cmd, guint merge_tag)
{
  if (merge_tag != 0)
    b_command_set_merge_tag (cmd, merge_tag);
  broome_document_push (document, cmd);
}

void
broome_rotation_edit_commit (BroomeDocument *document, const BroomeRotationEdit *edit,
                             const char *label, guint merge_tag)
{
  const BDocument *model;
  const BClip *clip;
  guint current;
  BEulerOrder old_order;
  BTrack *track;
  gboolean reorder;

  g_return_if_fail (BROOME_IS_DOCUMENT (document));
  g_return_if_fail (edit != NULL);

  broome_document_clear_preview (document);
  model = broome_document_get_model (document);
  clip = model_clip (document);
  g_return_if_fail (clip != NULL && edit->bone < b_skeleton_n_bones (model->skeleton));
  current = broome_document_get_current_clip (document);
  old_order = b_skeleton_bone (model->skeleton, edit->bone)->order;
  reorder = old_order != edit->order;

  track
      = edited_rotation_track (b_clip_track (clip, edit->bone, B_TRACK_ROTATION), old_order, edit);
  if (!reorder && b_track_equal (track, b_clip_track (clip, edit->bone, B_TRACK_ROTATION)))
    {
      b_track_free (track);
      return;
    }

  if (reorder)
    {
      broome_document_begin_group (document, label);
      push_tagged (document, b_command_set_bone_order (edit->bone, edit->order), merge_tag);
      /* The hints of the bone's keys in the other clips are in the old order too. */
      for (guint c = 0; c < b_document_n_clips (model); c++)
        {
          const BTrack *other;
          if (c == current)
            continue;
          other = b_clip_track (b_document_clip (model, c), edit->bone, B_TRACK_ROTATION);
          if (b_track_n_keys (other) == 0)
            continue;
          push_tagged (document,
                       b_command_set_track (c, edit->bone, B_TRACK_ROTATION,
                                            reordered_track (other, old_order, edit->order), label),
                       merge_tag);
        }
    }
  push_tagged (document, b_command_set_track (current, edit->bone, B_TRACK_ROTATION, track, label),
               merge_tag);
  if (reorder)
    broome_document_end_group (document);
}

BroomeRotationEdit
broome_rotation_edit_at (BroomeDocument *document, guint bone, double time)
{
  const BDocument *model = broome_document_get_model (document);
  const BClip *clip = model_clip (document);
  const BBone *b;
  const BTrack *track;
  BroomeRotationEdit edit = { 0 };
  BQuat q;
  int segment;

  g_return_val_if_fail (clip != NULL && bone < b_skeleton_n_bones (model->skeleton), edit);

  b = b_skeleton_bone (model->skeleton, bone);
  track = b_clip_track (clip, bone, B_TRACK_ROTATION);
  q = b_track_n_keys (track) > 0 ? b_sample_rotation (track, time, b->order, -1, NULL)
                                 : b->rest_rotation;
  segment = b_track_find_segment (track, time);

  edit.bone = bone;
  edit.old_time = b_track_find_key (track, time, SAME_TIME) >= 0 ? time : NAN;
  edit.time = time;
  edit.order = b->order;
  edit.euler = broome_track_euler_at (track, time, q, b->order);
  /* A key that splits a segment keeps the segment's interpolation on both halves. */
  edit.interp = segment >= 0                 ? b_track_key (track, (guint)segment)->interp
                : b_track_n_keys (track) > 0 ? b_track_key (track, 0)->interp
                                             : B_INTERP_SLERP;
  return edit;
}

/* ---- several keys --------------------------------------------------------------------- */

static gboolean
same_track (const BroomeKeyRef *a, const BroomeKeyRef *b)
{
  return a->bone == b->bone && a->kind == b->kind;
}

/* By track, then time. */
static int
compare_refs (const void *a, const void *b)
{
  const BroomeKeyRef *x = a, *y = b;

  if (x->bone != y->bone)
    return x->bone < y->bone ? -1 : 1;
  if (x->kind != y->kind)
    return x->kind < y->kind ? -1 : 1;
  return (x->time > y->time) - (x->time < y->time);
}

/* What an edit does to one track: refs are that track's keys, sorted by time. */
typedef void (*TrackEdit) (BTrack *track, const BroomeKeyRef *refs, guint n, gpointer data);

/* Calls fn once per track the refs touch with a copy of it; hands the changed copies to done
 * (which takes them), one per track. */
typedef void (*TrackDone) (guint bone, BTrackKind kind, BTrack *track, gpointer data);

static void
for_each_track (const BClip *clip, const BroomeKeyRef *keys, guint n, TrackEdit fn, gpointer data,
                TrackDone done, gpointer done_data)
{
  g_autofree BroomeKeyRef *sorted = g_memdup2 (keys, MAX (n, 1) * sizeof *keys);

  qsort (sorted, n, sizeof *sorted, compare_refs);
  for (guint i = 0, j; i < n; i = j)
    {
      const BTrack *original;
      BTrack *track;

      for (j = i; j < n && same_track (&sorted[i], &sorted[j]); j++)
        ;
      if (sorted[i].bone >= clip->bones->len || (guint)sorted[i].kind >= B_TRACK_N_KINDS)
        continue;
      original = b_clip_track (clip, sorted[i].bone, sorted[i].kind);
      track = b_track_copy (original);
      fn (track, &sorted[i], j - i, data);
      if (b_track_equal (track, original))
        b_track_free (track);
      else
        done (sorted[i].bone, sorted[i].kind, track, done_data);
    }
}

typedef struct
{
  guint current;
  const char *label;
  GPtrArray *commands;
} CommandsData;

static void
add_command (guint bone, BTrackKind kind, BTrack *track, gpointer data)
{
  CommandsData *c = data;
  g_ptr_array_add (c->commands, b_command_set_track (c->current, bone, kind, track, c->label));
}

/* The changed tracks as one undo step (a group of set_track commands). */
static gboolean
edit_tracks (BroomeDocument *document, const BroomeKeyRef *keys, guint n, TrackEdit fn,
             gpointer data, const char *label)
{
  const BClip *clip = model_clip (document);
  g_autoptr (GPtrArray) commands = g_ptr_array_new_with_free_func ((GDestroyNotify)b_command_free);
  CommandsData c = { broome_document_get_current_clip (document), label, commands };

  g_return_val_if_fail (clip != NULL, FALSE);

  for_each_track (clip, keys, n, fn, data, add_command, &c);
  if (commands->len == 0)
    return FALSE;

  broome_document_clear_preview (document);
  broome_document_begin_group (document, label);
  for (guint i = 0; i < commands->len; i++)
    broome_document_push (document, g_steal_pointer (&g_ptr_array_index (commands, i)));
  broome_document_end_group (document);
  return TRUE;
}

/* The track without the keys removed[] marks and with the added ones (sorted by time), which
 * replace kept keys at their time. Built by appending in time order: linear, where removing
 * and inserting key by key would be quadratic on a long capture. */
static void
rebuild_track (BTrack *track, const guint8 *removed, GArray *add_times, GArray *add_keys)
{
  g_autoptr (GArray) times = track->times;
  g_autoptr (GArray) keys = track->keys;
  guint n = times->len, i = 0, j = 0;

  track->times = g_array_sized_new (FALSE, FALSE, sizeof (double), n + add_times->len);
  track->keys = g_array_sized_new (FALSE, FALSE, sizeof (BKey), n + add_times->len);
  while (i < n || j < add_times->len)
    {
      double kept = i < n ? g_array_index (times, double, i) : G_MAXDOUBLE;
      double added = j < add_times->len ? g_array_index (add_times, double, j) : G_MAXDOUBLE;

      if (i < n && removed[i])
        i++;
      else if (j < add_times->len && added <= kept + SAME_TIME)
        {
          if (fabs (added - kept) <= SAME_TIME)
            i++; /* replaced */
          g_array_append_val (track->times, added);
          g_array_append_vals (track->keys, &g_array_index (add_keys, BKey, j), 1);
          j++;
        }
      else
        {
          g_array_append_val (track->times, kept);
          g_array_append_vals (track->keys, &g_array_index (keys, BKey, i), 1);
          i++;
        }
    }
  /* Keys next to a gap or a newcomer take their neighbour's hemisphere, as b_track_set_key
   * would have made them. */
  b_track_make_continuous (track);
}

typedef struct
{
  double dt;
} MoveData;

static void
move_keys (BTrack *track, const BroomeKeyRef *refs, guint n, gpointer data)
{
  const MoveData *move = data;
  g_autofree guint8 *removed = g_new0 (guint8, MAX (b_track_n_keys (track), 1));
  g_autoptr (GArray) times = g_array_new (FALSE, FALSE, sizeof (double));
  g_autoptr (GArray) keys = g_array_new (FALSE, FALSE, sizeof (BKey));

  /* refs are sorted and move by one dt, so the moved keys stay sorted. */
  for (guint i = 0; i < n; i++)
    {
      int k = b_track_find_key (track, refs[i].time, SAME_TIME);
      double t;
      if (k < 0 || removed[k])
        continue;
      removed[k] = 1;
      t = b_track_time (track, (guint)k) + move->dt;
      g_array_append_val (times, t);
      g_array_append_vals (keys, b_track_key (track, (guint)k), 1);
    }
  rebuild_track (track, removed, times, keys);
}

static double
clamp_dt (BroomeDocument *document, const BroomeKeyRef *keys, guint n, double dt)
{
  const BClip *clip = model_clip (document);
  double lo = G_MAXDOUBLE, hi = -G_MAXDOUBLE;

  for (guint i = 0; i < n; i++)
    {
      lo = MIN (lo, keys[i].time);
      hi = MAX (hi, keys[i].time);
    }
  if (n == 0 || clip == NULL)
    return 0;
  return CLAMP (dt, -lo, MAX (0.0, clip->duration - hi));
}

typedef struct
{
  GArray *bones; /* guint */
  GArray *kinds; /* BTrackKind */
  GPtrArray *tracks;
} PreviewData;

static void
add_preview (guint bone, BTrackKind kind, BTrack *track, gpointer data)
{
  PreviewData *p = data;
  g_array_append_val (p->bones, bone);
  g_array_append_val (p->kinds, kind);
  g_ptr_array_add (p->tracks, track);
}

double
broome_keys_preview_move (BroomeDocument *document, const BroomeKeyRef *keys, guint n, double dt)
{
  const BClip *clip = model_clip (document);
  g_autoptr (GArray) bones = g_array_new (FALSE, FALSE, sizeof (guint));
  g_autoptr (GArray) kinds = g_array_new (FALSE, FALSE, sizeof (BTrackKind));
  g_autoptr (GPtrArray) tracks = g_ptr_array_new ();
  PreviewData p = { bones, kinds, tracks };
  MoveData move;

  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), 0);
  g_return_val_if_fail (clip != NULL, 0);

  move.dt = clamp_dt (document, keys, n, dt);
  for_each_track (clip, keys, n, move_keys, &move, add_preview, &p);
  broome_document_set_preview_tracks (document, NULL, tracks->len, (guint *)bones->data,
                                      (BTrackKind *)kinds->data, (BTrack **)tracks->pdata);
  return move.dt;
}

gboolean
broome_keys_move (BroomeDocument *document, const BroomeKeyRef *keys, guint n, double dt,
                  BroomeKeyRef *new_refs)
{
  MoveData move;

  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), FALSE);

  move.dt = clamp_dt (document, keys, n, dt);
  if (new_refs != NULL)
    for (guint i = 0; i < n; i++)
      {
        new_refs[i] = keys[i];
        new_refs[i].time = keys[i].time + move.dt;
      }
  if (move.dt == 0)
    return FALSE;
  return edit_tracks (document, keys, n, move_keys, &move, _ ("Move Keys"));
}

static void
delete_keys (BTrack *track, const BroomeKeyRef *refs, guint n, gpointer data)
{
  g_autofree guint8 *removed = g_new0 (guint8, MAX (b_track_n_keys (track), 1));
  g_autoptr (GArray) none_times = g_array_new (FALSE, FALSE, sizeof (double));
  g_autoptr (GArray) none_keys = g_array_new (FALSE, FALSE, sizeof (BKey));

  for (guint i = 0; i < n; i++)
    {
      int k = b_track_find_key (track, refs[i].time, SAME_TIME);
      if (k >= 0)
        removed[k] = 1;
    }
  rebuild_track (track, removed, none_times, none_keys);
}

gboolean
broome_keys_delete (BroomeDocument *document, const BroomeKeyRef *keys, guint n)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), FALSE);
  return edit_tracks (document, keys, n, delete_keys, NULL,
                      g_dngettext (NULL, "Delete Key", "Delete Keys", n));
}

static void
set_interp (BTrack *track, const BroomeKeyRef *refs, guint n, gpointer data)
{
  BInterp interp = GPOINTER_TO_INT (data);

  for (guint i = 0; i < n; i++)
    {
      int k = b_track_find_key (track, refs[i].time, SAME_TIME);
      if (k >= 0)
        b_track_key (track, (guint)k)->interp = (guint8)interp;
    }
}

gboolean
broome_keys_set_interp (BroomeDocument *document, const BroomeKeyRef *keys, guint n, BInterp interp)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), FALSE);
  g_return_val_if_fail ((guint)interp < B_INTERP_N_MODES, FALSE);
  return edit_tracks (document, keys, n, set_interp, GINT_TO_POINTER (interp),
                      _ ("Change Interpolation"));
}

guint
broome_keys_filter_euler (BroomeDocument *document, int bone)
{
  const BDocument *model;
  guint current, first, last, changed = 0;
  g_autoptr (GPtrArray) commands = g_ptr_array_new_with_free_func ((GDestroyNotify)b_command_free);

  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), 0);

  model = broome_document_get_model (document);
  current = broome_document_get_current_clip (document);
  first = bone >= 0 ? (guint)bone : 0;
  last = bone >= 0 ? (guint)bone + 1 : b_skeleton_n_bones (model->skeleton);
  for (guint b = first; b < last; b++)
    {
      BCommand *cmd = b_command_euler_filter (model, current, b);
      if (cmd != NULL)
        g_ptr_array_add (commands, cmd);
    }
  if (commands->len == 0)
    return 0;
  broome_document_clear_preview (document);
  broome_document_begin_group (document, _ ("Filter Euler Angles"));
  for (guint i = 0; i < commands->len; i++, changed++)
    broome_document_push (document, g_steal_pointer (&g_ptr_array_index (commands, i)));
  broome_document_end_group (document);
  return changed;
}

/* ---- clipboard ------------------------------------------------------------------------ */

typedef struct
{
  char *bone_name;
  BEulerOrder order;
  BTrackKind kind;
  double dt;
  BKey key;
} CopiedKey;

struct _BroomeKeyClipboard
{
  GArray *keys; /* CopiedKey */
  gboolean one_bone;
};

static void
copied_key_clear (CopiedKey *key)
{
  g_free (key->bone_name);
}

BroomeKeyClipboard *
broome_key_clipboard_copy (BroomeDocument *document, const BroomeKeyRef *keys, guint n)
{
  const BDocument *model;
  const BClip *clip;
  BroomeKeyClipboard *board;
  double first = G_MAXDOUBLE;

  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), NULL);
  model = broome_document_get_model (document);
  clip = model_clip (document);
  g_return_val_if_fail (clip != NULL, NULL);

  board = g_new0 (BroomeKeyClipboard, 1);
  board->keys = g_array_new (FALSE, FALSE, sizeof (CopiedKey));
  g_array_set_clear_func (board->keys, (GDestroyNotify)copied_key_clear);
  board->one_bone = TRUE;
  for (guint i = 0; i < n; i++)
    if (broome_key_find (clip, keys[i].bone, keys[i].kind, keys[i].time) >= 0)
      first = MIN (first, keys[i].time);
  for (guint i = 0; i < n; i++)
    {
      int k = broome_key_find (clip, keys[i].bone, keys[i].kind, keys[i].time);
      const BBone *bone;
      CopiedKey c;
      if (k < 0)
        continue;
      bone = b_skeleton_bone (model->skeleton, keys[i].bone);
      c.bone_name = g_strdup (bone->name);
      c.order = bone->order;
      c.kind = keys[i].kind;
      c.dt = keys[i].time - first;
      c.key = *b_track_key (b_clip_track (clip, keys[i].bone, keys[i].kind), (guint)k);
      if (c.kind == B_TRACK_ROTATION && c.key.has_hint)
        c.key.hint = broome_key_shown_euler (b_clip_track (clip, keys[i].bone, c.kind), (guint)k,
                                             bone->order);
      if (board->keys->len > 0
          && g_strcmp0 (g_array_index (board->keys, CopiedKey, 0).bone_name, c.bone_name) != 0)
        board->one_bone = FALSE;
      g_array_append_val (board->keys, c);
    }
  return board;
}

void
broome_key_clipboard_free (BroomeKeyClipboard *clipboard)
{
  if (clipboard == NULL)
    return;
  g_array_unref (clipboard->keys);
  g_free (clipboard);
}

guint
broome_key_clipboard_get_n_keys (const BroomeKeyClipboard *clipboard)
{
  g_return_val_if_fail (clipboard != NULL, 0);
  return clipboard->keys->len;
}

typedef struct
{
  const BroomeKeyClipboard *board;
  const BSkeleton *skeleton;
  double time;
  double duration;
  int target_bone;
  BroomeKeyRef *new_refs;
  guint *n_new;
} PasteData;

static int
paste_target (const PasteData *p, const CopiedKey *c)
{
  if (p->board->one_bone && p->target_bone >= 0)
    return p->target_bone;
  return b_skeleton_find (p->skeleton, c->bone_name);
}

typedef struct
{
  double time;
  BKey key;
} TimedKey;

static int
compare_timed (const void *a, const void *b)
{
  double x = ((const TimedKey *)a)->time, y = ((const TimedKey *)b)->time;
  return (x > y) - (x < y);
}

static void
paste_keys (BTrack *track, const BroomeKeyRef *refs, guint n, gpointer data)
{
  PasteData *p = data;
  guint bone = refs[0].bone;
  BEulerOrder order = b_skeleton_bone (p->skeleton, bone)->order;
  g_autoptr (GArray) pasted = g_array_new (FALSE, FALSE, sizeof (TimedKey));
  g_autoptr (GArray) times = g_array_new (FALSE, FALSE, sizeof (double));
  g_autoptr (GArray) keys = g_array_new (FALSE, FALSE, sizeof (BKey));
  g_autofree guint8 *removed = g_new0 (guint8, MAX (b_track_n_keys (track), 1));

  for (guint i = 0; i < p->board->keys->len; i++)
    {
      const CopiedKey *c = &g_array_index (p->board->keys, CopiedKey, i);
      TimedKey k = { p->time + c->dt, c->key };

      if (c->kind != refs[0].kind || paste_target (p, c) != (int)bone
          || k.time > p->duration + 1e-9)
        continue;
      k.time = MIN (k.time, p->duration);
      if (c->kind == B_TRACK_ROTATION && k.key.has_hint && c->order != order)
        k.key.hint = broome_euler_reexpress (k.key.hint, c->order, order);
      if (track->kind == B_TRACK_ROTATION)
        k.key.value.q = b_quat_normalize (k.key.value.q);
      g_array_append_val (pasted, k);
    }
  g_array_sort (pasted, compare_timed);
  for (guint i = 0; i < pasted->len; i++)
    {
      const TimedKey *k = &g_array_index (pasted, TimedKey, i);
      /* Two copied keys on one time: the later one wins, as pasting one by one would. */
      if (i + 1 < pasted->len
          && g_array_index (pasted, TimedKey, i + 1).time - k->time <= SAME_TIME)
        continue;
      g_array_append_val (times, k->time);
      g_array_append_vals (keys, &k->key, 1);
      if (p->new_refs != NULL)
        p->new_refs[(*p->n_new)++] = (BroomeKeyRef){ bone, track->kind, k->time };
    }
  rebuild_track (track, removed, times, keys);
}

gboolean
broome_key_clipboard_paste (const BroomeKeyClipboard *clipboard, BroomeDocument *document,
                            double time, int target_bone, BroomeKeyRef *new_refs, guint *n_new)
{
  const BClip *clip;
  PasteData p;
  g_autoptr (GArray) tracks = g_array_new (FALSE, FALSE, sizeof (BroomeKeyRef));
  guint count = 0;

  g_return_val_if_fail (clipboard != NULL, FALSE);
  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), FALSE);
  clip = model_clip (document);
  g_return_val_if_fail (clip != NULL, FALSE);

  p.board = clipboard;
  p.skeleton = broome_document_get_model (document)->skeleton;
  p.time = time;
  p.duration = clip->duration;
  p.target_bone = target_bone < (int)b_skeleton_n_bones (p.skeleton) ? target_bone : -1;
  p.new_refs = new_refs;
  p.n_new = &count;

  /* One ref per target track; paste_keys sees the track's bone and kind in refs[0]. */
  for (guint i = 0; i < clipboard->keys->len; i++)
    {
      const CopiedKey *c = &g_array_index (clipboard->keys, CopiedKey, i);
      int bone = paste_target (&p, c);
      BroomeKeyRef ref = { bone >= 0 ? (guint)bone : G_MAXUINT, c->kind, time + c->dt };
      if (bone >= 0)
        g_array_append_val (tracks, ref);
    }
  if (n_new != NULL)
    *n_new = 0;
  if (!edit_tracks (document, (BroomeKeyRef *)tracks->data, tracks->len, paste_keys, &p,
                    g_dngettext (NULL, "Paste Key", "Paste Keys", clipboard->keys->len)))
    return FALSE;
  if (n_new != NULL)
    *n_new = count;
  return TRUE;
}
