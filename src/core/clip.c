/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Clips: per-bone track storage kept in step with the skeleton, key counts, the snapping grid
 * and validation. */
#include "clip.h"

#include <math.h>
#include <string.h>

static void
bone_tracks_clear (gpointer data)
{
  BBoneTracks *bt = data;
  for (guint k = 0; k < B_TRACK_N_KINDS; k++)
    g_clear_pointer (&bt->tracks[k], b_track_free);
}

static GArray *
bone_tracks_array_new (void)
{
  GArray *bones = g_array_new (FALSE, FALSE, sizeof (BBoneTracks));
  g_array_set_clear_func (bones, bone_tracks_clear);
  return bones;
}

static void
bone_tracks_init (BBoneTracks *bt)
{
  for (guint k = 0; k < B_TRACK_N_KINDS; k++)
    bt->tracks[k] = b_track_new ((BTrackKind) k);
}

BClip *
b_clip_new (const char *name, double duration, double key_rate, guint n_bones)
{
  g_return_val_if_fail (name != NULL, NULL);

  BClip *clip = g_new0 (BClip, 1);
  clip->name = g_strdup (name);
  clip->duration = duration;
  clip->key_rate = key_rate;
  clip->bones = bone_tracks_array_new ();
  g_array_set_size (clip->bones, n_bones);
  for (guint i = 0; i < n_bones; i++)
    bone_tracks_init (&g_array_index (clip->bones, BBoneTracks, i));
  return clip;
}

BClip *
b_clip_copy (const BClip *clip)
{
  g_return_val_if_fail (clip != NULL, NULL);

  BClip *copy = g_new0 (BClip, 1);
  copy->name = g_strdup (clip->name);
  copy->duration = clip->duration;
  copy->key_rate = clip->key_rate;
  copy->loop = clip->loop;
  copy->bones = bone_tracks_array_new ();
  g_array_set_size (copy->bones, clip->bones->len);
  for (guint i = 0; i < clip->bones->len; i++)
    for (guint k = 0; k < B_TRACK_N_KINDS; k++)
      g_array_index (copy->bones, BBoneTracks, i).tracks[k]
          = b_track_copy (b_clip_track (clip, i, (BTrackKind) k));
  return copy;
}

void
b_clip_free (BClip *clip)
{
  if (clip == NULL)
    return;
  g_free (clip->name);
  g_array_unref (clip->bones);
  g_free (clip);
}

gboolean
b_clip_equal (const BClip *a, const BClip *b)
{
  g_return_val_if_fail (a != NULL && b != NULL, FALSE);

  if (g_strcmp0 (a->name, b->name) != 0 || memcmp (&a->duration, &b->duration, sizeof (double))
      || memcmp (&a->key_rate, &b->key_rate, sizeof (double)) || !a->loop != !b->loop
      || a->bones->len != b->bones->len)
    return FALSE;
  for (guint i = 0; i < a->bones->len; i++)
    for (guint k = 0; k < B_TRACK_N_KINDS; k++)
      if (!b_track_equal (b_clip_track (a, i, (BTrackKind) k), b_clip_track (b, i, (BTrackKind) k)))
        return FALSE;
  return TRUE;
}

void
b_clip_set_track (BClip *clip, guint bone, BTrackKind kind, BTrack *track)
{
  g_return_if_fail (clip != NULL);
  g_return_if_fail (bone < clip->bones->len);
  g_return_if_fail ((guint) kind < B_TRACK_N_KINDS);
  g_return_if_fail (track != NULL && track->kind == kind);

  BBoneTracks *bt = &g_array_index (clip->bones, BBoneTracks, bone);
  if (bt->tracks[kind] != track)
    b_track_free (bt->tracks[kind]);
  bt->tracks[kind] = track;
}

BTrack *
b_clip_swap_track (BClip *clip, guint bone, BTrackKind kind, BTrack *track)
{
  g_return_val_if_fail (clip != NULL, NULL);
  g_return_val_if_fail (bone < clip->bones->len, NULL);
  g_return_val_if_fail ((guint) kind < B_TRACK_N_KINDS, NULL);
  g_return_val_if_fail (track != NULL && track->kind == kind, NULL);

  BBoneTracks *bt = &g_array_index (clip->bones, BBoneTracks, bone);
  BTrack *old = bt->tracks[kind];
  bt->tracks[kind] = track;
  return old;
}

void
b_clip_insert_bone (BClip *clip, guint index, BBoneTracks *tracks)
{
  g_return_if_fail (clip != NULL);
  g_return_if_fail (index <= clip->bones->len);

  BBoneTracks bt = { { NULL } };
  if (tracks)
    bt = *tracks;
  for (guint k = 0; k < B_TRACK_N_KINDS; k++)
    if (bt.tracks[k] == NULL)
      bt.tracks[k] = b_track_new ((BTrackKind) k);
  g_array_insert_val (clip->bones, index, bt);
}

void
b_clip_steal_bone (BClip *clip, guint index, BBoneTracks *tracks)
{
  g_return_if_fail (clip != NULL);
  g_return_if_fail (index < clip->bones->len);
  g_return_if_fail (tracks != NULL);

  BBoneTracks *bt = &g_array_index (clip->bones, BBoneTracks, index);
  *tracks = *bt;
  memset (bt, 0, sizeof *bt);
  g_array_remove_index (clip->bones, index);
}

void
b_clip_remove_bone (BClip *clip, guint index)
{
  g_return_if_fail (clip != NULL);
  g_return_if_fail (index < clip->bones->len);

  g_array_remove_index (clip->bones, index);
}

void
b_clip_set_name (BClip *clip, const char *name)
{
  g_return_if_fail (clip != NULL);
  g_return_if_fail (name != NULL);

  char *copy = g_strdup (name);
  g_free (clip->name);
  clip->name = copy;
}

guint
b_clip_n_keys (const BClip *clip)
{
  g_return_val_if_fail (clip != NULL, 0);

  guint n = 0;
  for (guint i = 0; i < clip->bones->len; i++)
    for (guint k = 0; k < B_TRACK_N_KINDS; k++)
      n += b_track_n_keys (b_clip_track (clip, i, (BTrackKind) k));
  return n;
}

double
b_clip_last_key_time (const BClip *clip)
{
  g_return_val_if_fail (clip != NULL, 0);

  double last = 0;
  gboolean any = FALSE;
  for (guint i = 0; i < clip->bones->len; i++)
    for (guint k = 0; k < B_TRACK_N_KINDS; k++)
      {
        const BTrack *track = b_clip_track (clip, i, (BTrackKind) k);
        guint n = b_track_n_keys (track);
        if (n > 0 && (!any || b_track_time (track, n - 1) > last))
          {
            last = b_track_time (track, n - 1);
            any = TRUE;
          }
      }
  return last;
}

double
b_clip_snap (const BClip *clip, double t)
{
  g_return_val_if_fail (clip != NULL, t);

  if (!(clip->key_rate > 0) || !isfinite (clip->key_rate) || !isfinite (t))
    return t;
  /* Divide rather than multiply by the period, so that 3 / 10 gives the double 0.3 the
   * artist sees, not 3 * 0.1. */
  return round (t * clip->key_rate) / clip->key_rate;
}

static gboolean clip_fail (char **message, const BClip *clip, const char *format, ...)
    G_GNUC_PRINTF (3, 4);

static gboolean
clip_fail (char **message, const BClip *clip, const char *format, ...)
{
  if (message)
    {
      va_list args;
      va_start (args, format);
      g_autofree char *what = g_strdup_vprintf (format, args);
      va_end (args);
      *message = g_strdup_printf ("clip \"%s\": %s", clip->name ? clip->name : "", what);
    }
  return FALSE;
}

gboolean
b_clip_validate_bones (const BClip *clip, const BSkeleton *skeleton, guint n_bones, char **message)
{
  g_return_val_if_fail (clip != NULL, FALSE);

  if (message)
    *message = NULL;
  if (skeleton)
    n_bones = b_skeleton_n_bones (skeleton);
  if (clip->name == NULL || *clip->name == '\0')
    return clip_fail (message, clip, "empty name");
  if (!g_utf8_validate (clip->name, -1, NULL))
    return clip_fail (message, clip, "name is not UTF-8");
  if (!isfinite (clip->duration) || !(clip->duration > 0))
    return clip_fail (message, clip, "duration %g is not a positive number", clip->duration);
  if (!isfinite (clip->key_rate) || !(clip->key_rate > 0))
    return clip_fail (message, clip, "key rate %g is not a positive number", clip->key_rate);
  if (clip->bones->len != n_bones)
    return clip_fail (message, clip, "tracks for %u bones, the skeleton has %u", clip->bones->len,
                      n_bones);

  for (guint i = 0; i < n_bones; i++)
    for (guint k = 0; k < B_TRACK_N_KINDS; k++)
      {
        const BTrack *track = b_clip_track (clip, i, (BTrackKind) k);
        g_autofree char *what = NULL;
        g_autofree char *bone = NULL;

        if (skeleton && b_skeleton_bone (skeleton, i)->name)
          bone = g_strdup_printf ("bone \"%s\"", b_skeleton_bone (skeleton, i)->name);
        else
          bone = g_strdup_printf ("bone %u", i);
        if (track == NULL)
          return clip_fail (message, clip, "%s: no %s track", bone, b_track_kind_name (k));
        if (track->kind != (BTrackKind) k)
          return clip_fail (message, clip, "%s: the %s track has kind %d", bone,
                            b_track_kind_name (k), (int) track->kind);
        if (!b_track_validate (track, message ? &what : NULL))
          return clip_fail (message, clip, "%s: %s", bone, what);
      }
  return TRUE;
}

gboolean
b_clip_validate (const BClip *clip, guint n_bones, char **message)
{
  return b_clip_validate_bones (clip, NULL, n_bones, message);
}
