/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Onion skin and motion trail: the pose at the neighbouring keys and in-between frames, and the
 * path of the selected bone's tip over the clip. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "scene-private.h"

/* Times closer than this are the same frame (keys sit on a grid of at most a few kHz). */
#define SAME_TIME 1e-6
/* Relative change of a world-matrix entry below which a ghost bone has not moved. */
#define MOVED 1e-9

static int
compare_doubles (gconstpointer a, gconstpointer b)
{
  double x = *(const double *) a, y = *(const double *) b;

  return (x > y) - (x < y);
}

static void
append_track_times (GArray *times, const BTrack *track)
{
  for (guint k = 0; k < b_track_n_keys (track); k++)
    {
      double t = b_track_time (track, k);

      g_array_append_val (times, t);
    }
}

GArray *
b_scene_key_times (const BClip *clip, int bone)
{
  GArray *times = g_array_new (FALSE, FALSE, sizeof (double));
  guint n_bones = clip->bones->len;
  guint out = 0;

  if (bone >= 0 && (guint) bone < n_bones)
    for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
      append_track_times (times, b_clip_track (clip, bone, kind));
  /* A bone without keys of its own still shows where the clip's keys are. */
  if (times->len == 0)
    for (guint b = 0; b < n_bones; b++)
      for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
        append_track_times (times, b_clip_track (clip, b, kind));

  g_array_sort (times, compare_doubles);
  for (guint i = 0; i < times->len; i++)
    {
      double t = g_array_index (times, double, i);

      if (out == 0 || t - g_array_index (times, double, out - 1) > SAME_TIME)
        g_array_index (times, double, out++) = t;
    }
  g_array_set_size (times, out);
  return times;
}

/* The caches below key what they keep on the bytes of what it came from. */
static void
append_bytes (GByteArray *out, gconstpointer data, gsize size)
{
  g_byte_array_append (out, data, (guint) size);
}

/* A track as a cache sees it: the object and its serial, which every change of its keys
 * renews. */
static void
append_track_source (GByteArray *out, const BTrack *track)
{
  append_bytes (out, &track, sizeof track);
  append_bytes (out, &track->serial, sizeof track->serial);
}

/* TRUE, with kept made a copy of now, when the two differ. */
static gboolean
source_changed (GByteArray *kept, const GByteArray *now)
{
  if (kept->len == now->len && memcmp (kept->data, now->data, now->len) == 0)
    return FALSE;
  g_byte_array_set_size (kept, 0);
  g_byte_array_append (kept, now->data, now->len);
  return TRUE;
}

GArray *
b_scene_key_times_cached (BScene *scene, const BClip *clip, int bone)
{
  g_autoptr (GByteArray) source = g_byte_array_new ();
  guint n_bones = clip->bones->len, own = 0;

  append_bytes (source, &clip, sizeof clip);
  append_bytes (source, &bone, sizeof bone);
  append_bytes (source, &n_bones, sizeof n_bones);
  if (bone >= 0 && (guint) bone < n_bones)
    for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
      {
        append_track_source (source, b_clip_track (clip, bone, kind));
        own += b_track_n_keys (b_clip_track (clip, bone, kind));
      }
  /* As b_scene_key_times: without keys of its own, the bone goes by every track's. */
  if (own == 0)
    for (guint b = 0; b < n_bones; b++)
      for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
        append_track_source (source, b_clip_track (clip, b, kind));

  if (source_changed (scene->key_times_source, source) || scene->key_times_cache == NULL)
    {
      g_clear_pointer (&scene->key_times_cache, g_array_unref);
      scene->key_times_cache = b_scene_key_times (clip, bone);
    }
  return g_array_ref (scene->key_times_cache);
}

static gboolean
is_key_time (const GArray *key_times, double t)
{
  guint lo = 0, hi = key_times->len;

  /* First key >= t - SAME_TIME, then see whether it is within SAME_TIME of t. */
  while (lo < hi)
    {
      guint mid = (lo + hi) / 2;

      if (g_array_index (key_times, double, mid) < t - SAME_TIME)
        lo = mid + 1;
      else
        hi = mid;
    }
  return lo < key_times->len && fabs (g_array_index (key_times, double, lo) - t) <= SAME_TIME;
}

static int
compare_ghosts (gconstpointer a, gconstpointer b)
{
  return compare_doubles (&((const BSceneGhost *) a)->time, &((const BSceneGhost *) b)->time);
}

/* A bone's shape depends on its own world matrix and its children's joints: when none of
 * those moved, the ghost would only tint the current pose, so it is left out. */
static gboolean
bone_moved (const BSceneTopo *topo, const BMat4 *ghost, const BMat4 *now, guint bone)
{
  for (int row = 0; row < 3; row++)
    for (int col = 0; col < 4; col++)
      if (fabs (ghost[bone].m[row][col] - now[bone].m[row][col])
          > MOVED * (1 + fabs (now[bone].m[row][col])))
        return TRUE;
  for (int c = topo->first_child[bone]; c >= 0; c = topo->next_sibling[c])
    for (int row = 0; row < 3; row++)
      if (fabs (ghost[c].m[row][3] - now[c].m[row][3]) > MOVED * (1 + fabs (now[c].m[row][3])))
        return TRUE;
  return FALSE;
}

static void
draw_ghost (BScene *scene, const BSceneInput *input, const BSceneTopo *topo, const guint8 *mask,
            guint8 *moved, const BSceneGhost *ghost, double span)
{
  static const BSceneLayer layers[] = {
    [B_GHOST_KEY_BEFORE] = B_SCENE_LAYER_GHOST_KEY_BEFORE,
    [B_GHOST_KEY_AFTER] = B_SCENE_LAYER_GHOST_KEY_AFTER,
    [B_GHOST_INBETWEEN_BEFORE] = B_SCENE_LAYER_GHOST_INBETWEEN_BEFORE,
    [B_GHOST_INBETWEEN_AFTER] = B_SCENE_LAYER_GHOST_INBETWEEN_AFTER,
  };
  BSceneLayer layer = layers[ghost->kind];
  BColor color = b_scene_layer_color (layer);
  double opacity = input->settings->onion_opacity;

  /* The setting is the key ghosts' alpha; the in-betweens keep the theme's ratio to it. */
  opacity = opacity >= 0 ? MIN (opacity, 1.0) : 0.0;
  color.a = (float) MIN (1.0, color.a * opacity
                                / b_scene_layer_color (B_SCENE_LAYER_GHOST_KEY_BEFORE).a);

  b_sample_clip (input->skeleton, input->clip, ghost->time, -1, scene->cursor, scene->scratch);
  for (guint i = 0; i < topo->n; i++)
    moved[i] = (mask == NULL || mask[i])
               && bone_moved (topo, scene->scratch->world, input->pose->world, i);
  /* In-betweens fade with their distance from now, so the nearest frames read first. */
  if (ghost->kind == B_GHOST_INBETWEEN_BEFORE || ghost->kind == B_GHOST_INBETWEEN_AFTER)
    color.a *= (float) (1.0 - 0.6 * fabs (ghost->time - input->time) / MAX (span, SAME_TIME));
  b_scene_add_bones (scene, input->skeleton, topo, scene->scratch->world, moved, layer, color);
}

void
b_scene_build_onion (BScene *scene, const BSceneInput *input, const BSceneTopo *topo,
                     const guint8 *mask, const GArray *key_times)
{
  const BSceneSettings *settings = input->settings;
  double t = input->time, lo = t, hi = t;
  guint n_keys = key_times->len, first_after = 0, n_before = 0, n_after = 0;
  g_autoptr (GArray) between = g_array_new (FALSE, FALSE, sizeof (BSceneGhost));
  g_autofree guint8 *moved = NULL;

  while (first_after < n_keys && g_array_index (key_times, double, first_after) <= t + SAME_TIME)
    first_after++;
  /* The last key at or before t that is not t itself ends the "before" run. */
  for (guint i = first_after; i-- > 0 && n_before < settings->onion_keys_before;)
    {
      double kt = g_array_index (key_times, double, i);
      BSceneGhost g = { kt, B_GHOST_KEY_BEFORE };

      if (kt >= t - SAME_TIME)
        continue;
      g_array_append_val (scene->ghosts, g);
      lo = kt;
      n_before++;
    }
  for (guint i = first_after; i < n_keys && n_after < settings->onion_keys_after; i++)
    {
      BSceneGhost g = { g_array_index (key_times, double, i), B_GHOST_KEY_AFTER };

      g_array_append_val (scene->ghosts, g);
      hi = g.time;
      n_after++;
    }

  if (settings->onion_inbetweens && settings->frame_rate > 0 && hi > lo)
    {
      double rate = settings->frame_rate;
      double first = ceil (lo * rate - SAME_TIME * rate), last = floor (hi * rate + SAME_TIME * rate);
      guint stride = 1, kept = 0;

      /* Frames on the playback grid (i / rate), as playback shows them. */
      for (double f = first; f <= last; f++)
        {
          BSceneGhost g = { f / rate, f / rate < t ? B_GHOST_INBETWEEN_BEFORE
                                                   : B_GHOST_INBETWEEN_AFTER };

          if (g.time <= lo + SAME_TIME || g.time >= hi - SAME_TIME
              || fabs (g.time - t) <= SAME_TIME || is_key_time (key_times, g.time))
            continue;
          g_array_append_val (between, g);
        }
      if (settings->onion_max_inbetweens > 0 && between->len > settings->onion_max_inbetweens)
        stride = (between->len + settings->onion_max_inbetweens - 1)
                 / settings->onion_max_inbetweens;
      for (guint i = 0; i < between->len; i += stride)
        g_array_index (between, BSceneGhost, kept++) = g_array_index (between, BSceneGhost, i);
      g_array_set_size (between, kept);
    }

  /* Faint in-betweens first, so the key ghosts blend over them. */
  moved = g_new (guint8, MAX (topo->n, 1));
  for (guint i = 0; i < between->len; i++)
    draw_ghost (scene, input, topo, mask, moved, &g_array_index (between, BSceneGhost, i),
                MAX (t - lo, hi - t));
  for (guint i = 0; i < scene->ghosts->len; i++)
    draw_ghost (scene, input, topo, mask, moved, &g_array_index (scene->ghosts, BSceneGhost, i),
                MAX (t - lo, hi - t));

  g_array_append_vals (scene->ghosts, between->data, between->len);
  g_array_sort (scene->ghosts, compare_ghosts);
}

/* The local transform of one bone at t, as b_sample_clip computes it. */
static BMat4
local_matrix (const BSkeleton *skeleton, const BClip *clip, guint bone, double t)
{
  const BBone *b = b_skeleton_bone (skeleton, bone);
  const BTrack *rt = b_clip_track (clip, bone, B_TRACK_ROTATION);
  const BTrack *tt = b_clip_track (clip, bone, B_TRACK_TRANSLATION);
  const BTrack *st = b_clip_track (clip, bone, B_TRACK_SCALE);
  BQuat r = b_track_n_keys (rt) ? b_sample_rotation (rt, t, b->order, -1, NULL) : b->rest_rotation;
  BVec3 tr = b_track_n_keys (tt) ? b_sample_vector (tt, t, -1, NULL) : b->rest_translation;
  BVec3 s = b_track_n_keys (st) ? b_sample_vector (st, t, -1, NULL) : b->rest_scale;

  return b_mat4_from_trs (tr, r, s);
}

/* World matrices of the bone's ancestors, the bone and its children at t, written into world
 * (only those entries): the trail needs the tip of one bone, not the whole pose. */
static void
chain_world (const BSkeleton *skeleton, const BClip *clip, const BSceneTopo *topo, guint bone,
             double t, BMat4 *world)
{
  guint chain[64], depth = 0;
  BMat4 m = b_mat4_identity ();
  int b = (int) bone;

  /* As b_sample_clip does: a looping clip's end is its start. */
  t = b_clip_map_time (clip, t);

  while (b >= 0 && depth < G_N_ELEMENTS (chain))
    {
      chain[depth++] = (guint) b;
      b = b_skeleton_bone (skeleton, b)->parent;
    }
  if (b >= 0)
    {
      /* Deeper than the chain buffer: let b_sample_clip do it the long way. */
      BPose *pose = b_pose_new (topo->n);

      b_sample_clip (skeleton, clip, t, -1, NULL, pose);
      memcpy (world, pose->world, sizeof (BMat4) * topo->n);
      b_pose_free (pose);
      return;
    }
  while (depth-- > 0)
    {
      m = b_mat4_mul (m, local_matrix (skeleton, clip, chain[depth], t));
      world[chain[depth]] = m;
    }
  for (int c = topo->first_child[bone]; c >= 0; c = topo->next_sibling[c])
    world[c] = b_mat4_mul (world[bone], local_matrix (skeleton, clip, c, t));
}

static void
take_first (BVec3 head, BVec3 tail, gpointer data)
{
  BVec3 *out = data;

  if (!isfinite (out->x))
    *out = tail;
}

static BVec3
tip_at (BScene *scene, const BSceneInput *input, const BSceneTopo *topo, double t)
{
  BVec3 tip = b_vec3 (NAN, NAN, NAN);
  BMat4 *world = scene->scratch->world;

  chain_world (input->skeleton, input->clip, topo, input->selected, t, world);
  b_scene_tails (input->skeleton, topo, world, input->selected, take_first, &tip);
  return tip;
}

/* One bone's part of what the trail is sampled from: its rest transform and its tracks. */
static void
append_bone_source (GByteArray *out, const BSkeleton *skeleton, const BClip *clip, guint bone)
{
  const BBone *b = b_skeleton_bone (skeleton, bone);

  append_bytes (out, &bone, sizeof bone);
  append_bytes (out, &b->parent, sizeof b->parent);
  append_bytes (out, &b->rest_translation, sizeof b->rest_translation);
  append_bytes (out, &b->rest_rotation, sizeof b->rest_rotation);
  append_bytes (out, &b->rest_scale, sizeof b->rest_scale);
  append_bytes (out, &b->order, sizeof b->order);
  for (int k = 0; k < B_TRACK_N_KINDS; k++)
    append_track_source (out, b_clip_track (clip, bone, k));
}

/* Everything the trail's points depend on, as bytes to compare: the clip's timing, the rate,
 * the selected bone with its ancestors (their transforms place it) and children (their joints
 * end it), and the key times. */
static void
trail_source (GByteArray *out, const BSceneInput *input, const BSceneTopo *topo,
              const GArray *key_times, double rate)
{
  const BClip *clip = input->clip;
  guint n = topo->n;

  g_byte_array_set_size (out, 0);
  append_bytes (out, &input->skeleton, sizeof input->skeleton);
  append_bytes (out, &clip, sizeof clip);
  append_bytes (out, &n, sizeof n);
  append_bytes (out, &clip->duration, sizeof clip->duration);
  append_bytes (out, &clip->loop, sizeof clip->loop);
  append_bytes (out, &rate, sizeof rate);
  append_bytes (out, &input->selected, sizeof input->selected);
  for (int b = input->selected; b >= 0; b = b_skeleton_bone (input->skeleton, b)->parent)
    append_bone_source (out, input->skeleton, clip, (guint) b);
  for (int c = topo->first_child[input->selected]; c >= 0; c = topo->next_sibling[c])
    append_bone_source (out, input->skeleton, clip, (guint) c);
  append_bytes (out, &key_times->len, sizeof key_times->len);
  append_bytes (out, key_times->data, key_times->len * sizeof (double));
}

/* The selected bone's tip at every frame of the clip and at its keys, into scene->trail and
 * scene->trail_keys. */
static void
sample_trail (BScene *scene, const BSceneInput *input, const BSceneTopo *topo,
              const GArray *key_times, double rate)
{
  double duration = input->clip->duration;
  guint n_frames = (guint) floor (duration * rate + SAME_TIME * rate);

  for (guint i = 0; i <= n_frames; i++)
    {
      BSceneTrailPoint p = { i / rate, b_vec3 (0, 0, 0) };

      p.position = tip_at (scene, input, topo, p.time);
      g_array_append_val (scene->trail, p);
    }
  /* A duration off the frame grid still ends the path at the clip's end. */
  if (duration - n_frames / rate > SAME_TIME)
    {
      BSceneTrailPoint p = { duration, tip_at (scene, input, topo, duration) };

      g_array_append_val (scene->trail, p);
    }
  for (guint i = 0; i < key_times->len; i++)
    {
      BSceneTrailPoint p = { g_array_index (key_times, double, i), b_vec3 (0, 0, 0) };

      if (p.time < -SAME_TIME || p.time > duration + SAME_TIME)
        continue;
      p.position = tip_at (scene, input, topo, p.time);
      g_array_append_val (scene->trail_keys, p);
    }
}

void
b_scene_build_trail (BScene *scene, const BSceneInput *input, const BSceneTopo *topo,
                     const GArray *key_times)
{
  static const BColor before = { 0.45f, 0.65f, 1.00f, 0.95f };
  static const BColor after = { 0.50f, 0.92f, 0.55f, 0.95f };
  static const BColor now = { 1.0f, 1.0f, 1.0f, 1.0f };
  const BSceneSettings *settings = input->settings;
  double rate = settings->frame_rate > 0 ? settings->frame_rate : 30.0;
  g_autoptr (GByteArray) source = g_byte_array_new ();
  BVec3 current;

  trail_source (source, input, topo, key_times, rate);
  if (!source_changed (scene->trail_source, source))
    {
      g_array_append_vals (scene->trail, scene->trail_cache->data, scene->trail_cache->len);
      g_array_append_vals (scene->trail_keys, scene->trail_keys_cache->data,
                           scene->trail_keys_cache->len);
    }
  else
    {
      sample_trail (scene, input, topo, key_times, rate);
      g_array_set_size (scene->trail_cache, 0);
      g_array_append_vals (scene->trail_cache, scene->trail->data, scene->trail->len);
      g_array_set_size (scene->trail_keys_cache, 0);
      g_array_append_vals (scene->trail_keys_cache, scene->trail_keys->data,
                           scene->trail_keys->len);
    }

  for (guint i = 1; i < scene->trail->len; i++)
    {
      const BSceneTrailPoint *a = &g_array_index (scene->trail, BSceneTrailPoint, i - 1);
      const BSceneTrailPoint *b = &g_array_index (scene->trail, BSceneTrailPoint, i);

      b_scene_add_line (scene, a->position, b->position, b->time <= input->time ? before : after,
                        2.0f, B_SCENE_LAYER_TRAIL, FALSE);
    }
  for (guint i = 0; i < scene->trail_keys->len; i++)
    {
      BVec3 p = g_array_index (scene->trail_keys, BSceneTrailPoint, i).position;

      /* depth-tested as the path they lie on; the dot of now stays on top */
      b_scene_add_line (scene, p, p, b_scene_layer_color (B_SCENE_LAYER_TRAIL_KEY), 7.0f,
                        B_SCENE_LAYER_TRAIL_KEY, FALSE);
    }
  current = b_scene_bone_tip (input->skeleton, input->pose, input->selected);
  b_scene_add_line (scene, current, current, now, 8.0f, B_SCENE_LAYER_TRAIL_KEY, TRUE);
}
