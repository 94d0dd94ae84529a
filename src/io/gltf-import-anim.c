/* SPDX-License-Identifier: GPL-3.0-or-later */
/* glTF 2.0 import, the document half: nodes become bones (hierarchy checked for cycles and
 * second parents), animations become clips whose keys play as the glTF spec interpolates. */
#include "config.h"

#include <inttypes.h>
#include <glib/gi18n.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gltf-private.h"

typedef struct
{
  int parent;
  BVec3 t, s;
  BQuat q;
  gboolean keep;
  gboolean skip; /* has a mesh, camera or light: not a bone unless something needs it */
  int bone;
} Node;

static gboolean
get_numbers (const BGltfReader *r, const cJSON *obj, const char *pointer, const char *key,
             guint n, double *out, gboolean *present, GError **error)
{
  const cJSON *arr = cJSON_GetObjectItemCaseSensitive (obj, key), *item;
  g_autofree char *where = g_strdup_printf ("%s/%s", pointer, key);
  guint i = 0;

  *present = arr != NULL;
  if (arr == NULL)
    return TRUE;
  if (!cJSON_IsArray (arr) || cJSON_GetArraySize (arr) != (int) n)
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, where, _("expected an array of %u numbers"),
                    n);
      return FALSE;
    }
  cJSON_ArrayForEach (item, arr)
  {
    if (!cJSON_IsNumber (item) || !isfinite (item->valuedouble))
      {
        g_autofree char *p = g_strdup_printf ("%s/%u", where, i);
        b_gltf_error (r, error, B_IO_ERROR_INVALID, p, _("expected a finite number"));
        return FALSE;
      }
    out[i++] = item->valuedouble;
  }
  return TRUE;
}

/* Column-major affine matrix to translation, rotation and scale (a negative determinant goes
 * into the x scale). */
static gboolean
decompose (const double *a, Node *node)
{
  BMat3 m;
  double s[3], det;

  if (a[3] != 0 || a[7] != 0 || a[11] != 0 || a[15] != 1)
    return FALSE;
  node->t = b_vec3 (a[12], a[13], a[14]);
  for (int c = 0; c < 3; c++)
    s[c] = sqrt (a[c * 4] * a[c * 4] + a[c * 4 + 1] * a[c * 4 + 1] + a[c * 4 + 2] * a[c * 4 + 2]);
  det = a[0] * (a[5] * a[10] - a[9] * a[6]) - a[4] * (a[1] * a[10] - a[9] * a[2])
        + a[8] * (a[1] * a[6] - a[5] * a[2]);
  if (det < 0)
    s[0] = -s[0];
  node->s = b_vec3 (s[0], s[1], s[2]);
  if (s[0] == 0 || s[1] == 0 || s[2] == 0)
    {
      node->q = b_quat_identity ();
      return TRUE;
    }
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++)
      m.m[r][c] = a[c * 4 + r] / s[c];
  node->q = b_quat_normalize (b_quat_from_mat3 (m));
  return TRUE;
}

static gboolean
read_node (const BGltfReader *r, const cJSON *json, int i, int n, Node *nodes, GError **error)
{
  g_autofree char *pointer = g_strdup_printf ("/nodes/%d", i);
  const cJSON *children = cJSON_GetObjectItemCaseSensitive (json, "children"), *child;
  const cJSON *ext = cJSON_GetObjectItemCaseSensitive (json, "extensions");
  double t[3], q[4], s[3], m[16];
  gboolean has_t, has_q, has_s, has_m;
  Node *node = &nodes[i];
  int k = 0;

  if (!cJSON_IsObject (json))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer, _("expected an object"));
      return FALSE;
    }
  if (!get_numbers (r, json, pointer, "translation", 3, t, &has_t, error)
      || !get_numbers (r, json, pointer, "rotation", 4, q, &has_q, error)
      || !get_numbers (r, json, pointer, "scale", 3, s, &has_s, error)
      || !get_numbers (r, json, pointer, "matrix", 16, m, &has_m, error))
    return FALSE;
  node->t = has_t ? b_vec3 (t[0], t[1], t[2]) : b_vec3 (0, 0, 0);
  node->s = has_s ? b_vec3 (s[0], s[1], s[2]) : b_vec3 (1, 1, 1);
  node->q = b_quat_identity ();
  if (has_q)
    {
      BQuat raw = b_quat (q[0], q[1], q[2], q[3]);
      if (!(b_quat_length (raw) > 1e-6))
        {
          g_autofree char *p = g_strconcat (pointer, "/rotation", NULL);
          b_gltf_error (r, error, B_IO_ERROR_INVALID, p, _("not a unit quaternion"));
          return FALSE;
        }
      node->q = b_quat_normalize (raw);
    }
  if (has_m)
    {
      g_autofree char *p = g_strconcat (pointer, "/matrix", NULL);
      if (has_t || has_q || has_s)
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                        _("a node has either a matrix or translation, rotation and scale"));
          return FALSE;
        }
      if (!decompose (m, node))
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                        _("not an affine transform (last row must be 0 0 0 1)"));
          return FALSE;
        }
    }
  node->skip = cJSON_GetObjectItemCaseSensitive (json, "mesh") != NULL
               || cJSON_GetObjectItemCaseSensitive (json, "camera") != NULL
               || cJSON_GetObjectItemCaseSensitive (ext, "KHR_lights_punctual") != NULL;
  if (children != NULL && !cJSON_IsArray (children))
    {
      g_autofree char *p = g_strconcat (pointer, "/children", NULL);
      b_gltf_error (r, error, B_IO_ERROR_INVALID, p, _("expected an array"));
      return FALSE;
    }
  cJSON_ArrayForEach (child, children)
  {
    g_autofree char *p = g_strdup_printf ("%s/children/%d", pointer, k++);
    double d = child->valuedouble;
    int c;

    if (!cJSON_IsNumber (child) || d != floor (d) || d < 0 || d >= n)
      {
        b_gltf_error (r, error, B_IO_ERROR_INVALID, p, _("not a node index (0 to %d)"), n - 1);
        return FALSE;
      }
    c = (int) d;
    if (c == i)
      {
        b_gltf_error (r, error, B_IO_ERROR_INVALID, p, _("node %d is its own child"), i);
        return FALSE;
      }
    if (nodes[c].parent >= 0)
      {
        b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                      _("node %d already has parent %d (a node has at most one parent)"), c,
                      nodes[c].parent);
        return FALSE;
      }
    nodes[c].parent = i;
  }
  return TRUE;
}

/* Each node has at most one parent, so following parents either ends at a root or loops. */
static gboolean
check_cycles (const BGltfReader *r, Node *nodes, int n, GError **error)
{
  /* 0 new, 1 on the current path, 2 done */
  g_autofree guint8 *state = g_new0 (guint8, (gsize) CLAMP (n, 1, B_IO_MAX_BONES * 16));

  for (int i = 0; i < n; i++)
    {
      int k = i;
      while (k >= 0 && state[k] == 0)
        {
          state[k] = 1;
          k = nodes[k].parent;
        }
      if (k >= 0 && state[k] == 1)
        {
          g_autofree char *p = g_strdup_printf ("/nodes/%d/children", nodes[k].parent);
          b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                        _("node %d is its own ancestor (the hierarchy has a cycle)"), k);
          return FALSE;
        }
      for (k = i; k >= 0 && state[k] == 1; k = nodes[k].parent)
        state[k] = 2;
    }
  return TRUE;
}

/* name, or name.001, name.002, ... : the first not yet taken. A taken base name remembers
 * the suffix to try next, so a file of 4096 nodes (or a million animations) of one name does
 * not try every earlier suffix again for each one. */
static char *
unique_name (GHashTable *taken, const char *name)
{
  gpointer next = NULL;
  char *candidate;
  guint k;

  if (!g_hash_table_lookup_extended (taken, name, NULL, &next))
    {
      g_hash_table_insert (taken, g_strdup (name), GUINT_TO_POINTER (1));
      return g_strdup (name);
    }
  for (k = MAX (GPOINTER_TO_UINT (next), 1);; k++)
    {
      candidate = g_strdup_printf ("%s.%03u", name, k);
      if (!g_hash_table_contains (taken, candidate))
        break;
      g_free (candidate);
    }
  g_hash_table_insert (taken, g_strdup (candidate), GUINT_TO_POINTER (1));
  g_hash_table_insert (taken, g_strdup (name), GUINT_TO_POINTER (k + 1));
  return candidate;
}

static int
compare_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return x < y ? -1 : x > y;
}

/* 1 / the median key spacing, rounded when that is an integer but for float32 noise. */
static double
guess_key_rate (GArray *dts)
{
  double median, rate;

  if (dts->len == 0)
    return 30;
  qsort (dts->data, dts->len, sizeof (double), compare_double);
  median = g_array_index (dts, double, dts->len / 2);
  rate = 1 / median;
  if (!isfinite (rate) || rate <= 0 || rate > 10000)
    return 30;
  if (fabs (rate - round (rate)) < 1e-3 * rate && round (rate) >= 1)
    rate = round (rate);
  return rate;
}

typedef struct
{
  BGltfReader *r;
  Node *nodes;
  int n_nodes;
  guint n_bones;
  guint64 total_keys;
} Build;

static const char *const path_names[] = { "rotation", "translation", "scale" };

/* The "count" accessor index declares when it is a whole number that fits a guint, else 0
 * (b_gltf_read_accessor then says what is wrong). */
static guint
declared_count (const BGltfReader *r, gint64 index)
{
  const cJSON *accessors = cJSON_GetObjectItemCaseSensitive (r->root, "accessors");
  const cJSON *count;
  double d;

  if (index >= cJSON_GetArraySize (accessors))
    return 0;
  count = cJSON_GetObjectItemCaseSensitive (cJSON_GetArrayItem (accessors, (int) index),
                                            "count");
  d = cJSON_IsNumber (count) ? count->valuedouble : 0;
  return d == floor (d) && d >= 1 && d <= G_MAXUINT ? (guint) d : 0;
}

static gboolean
has_view (const BGltfReader *r, gint64 index)
{
  const cJSON *accessors = cJSON_GetObjectItemCaseSensitive (r->root, "accessors");

  return index < cJSON_GetArraySize (accessors)
         && cJSON_GetObjectItemCaseSensitive (cJSON_GetArrayItem (accessors, (int) index),
                                              "bufferView")
              != NULL;
}

static gboolean
counts_match (const BGltfReader *r, const char *op, guint n_times, guint n_values,
              guint per_key, GError **error)
{
  if ((guint64) n_values == (guint64) n_times * per_key)
    return TRUE;
  b_gltf_error (r, error, B_IO_ERROR_INVALID, op,
                per_key == 3 ? _("%u output elements for %u times; CUBICSPLINE needs 3 per "
                                 "time (in-tangent, value, out-tangent)")
                             : _("%u output elements for %u times; they must match"),
                n_values, n_times);
  return FALSE;
}

/* The JSON and the buffers read so far (every buffer a read accessor uses). */
static gsize
file_bytes (const BGltfReader *r)
{
  gsize n = r->json_length;

  for (guint i = 0; i < r->buffers->len; i++)
    if (g_ptr_array_index (r->buffers, i) != NULL)
      n += g_bytes_get_size (g_ptr_array_index (r->buffers, i));
  return n;
}

static guint64
key_budget (const BGltfReader *r)
{
  return B_IO_GLTF_FREE_KEYS + (guint64) B_IO_GLTF_KEYS_PER_BYTE * file_bytes (r);
}

/* Every clip keeps a track per bone, so clips x bones are limited by the file's size too
 * (234 empty animations over 4096 empty nodes, 19 KB, made 958 464 of them: 2 s, 400 MB). */
static guint64
clip_bone_budget (const BGltfReader *r)
{
  return MIN (B_IO_MAX_CLIP_BONES,
              B_IO_GLTF_FREE_CLIP_BONES + (guint64) B_IO_GLTF_CLIP_BONES_PER_BYTE
                                            * (file_bytes (r) + r->glb_bin_length));
}

/* The track one channel's sampler describes; NULL with an error. */
static BTrack *
read_sampler (Build *b, const cJSON *sampler, const char *pointer, BTrackKind kind,
              GArray *dts, double *last_time, GError **error)
{
  BGltfReader *r = b->r;
  const cJSON *interp_json = cJSON_GetObjectItemCaseSensitive (sampler, "interpolation");
  const char *interp = cJSON_IsString (interp_json) ? interp_json->valuestring : "LINEAR";
  g_autofree char *ip = g_strconcat (pointer, "/input", NULL);
  g_autofree char *op = g_strconcat (pointer, "/output", NULL);
  g_autofree double *times = NULL, *values = NULL;
  g_autoptr (BTrack) track = NULL;
  guint n_times, n_values, n_comp = kind == B_TRACK_ROTATION ? 4 : 3, dts_start;
  gint64 input, output;
  BInterp mode;
  guint per_key;

  if (!cJSON_IsObject (sampler))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer, _("expected an object"));
      return NULL;
    }
  if (interp_json != NULL && !cJSON_IsString (interp_json))
    {
      g_autofree char *p = g_strconcat (pointer, "/interpolation", NULL);
      b_gltf_error (r, error, B_IO_ERROR_INVALID, p, _("expected a string"));
      return NULL;
    }
  if (strcmp (interp, "LINEAR") == 0)
    mode = B_INTERP_SLERP;
  else if (strcmp (interp, "STEP") == 0)
    mode = B_INTERP_HOLD;
  else if (strcmp (interp, "CUBICSPLINE") == 0)
    mode = B_INTERP_CUBIC;
  else
    {
      g_autofree char *p = g_strconcat (pointer, "/interpolation", NULL);
      b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                    _("unknown interpolation “%s” (LINEAR, STEP or CUBICSPLINE)"), interp);
      return NULL;
    }
  per_key = mode == B_INTERP_CUBIC ? 3 : 1;
  if (!b_gltf_get_int (r, sampler, pointer, "input", TRUE, 0, G_MAXINT32, 0, &input, error)
      || !b_gltf_get_int (r, sampler, pointer, "output", TRUE, 0, G_MAXINT32, 0, &output, error))
    return NULL;
  /* The declared counts are checked against the limits before either accessor is read. An
   * accessor with a bufferView is read only once its bytes are known to be in the file; one
   * without (zeros, as the spec allows) has nothing there to bound it, so its count must
   * match the times' first. */
  n_times = declared_count (r, input);
  n_values = has_view (r, output) ? 0 : declared_count (r, output);
  if (n_times > B_IO_MAX_KEYS_PER_TRACK)
    {
      b_gltf_error (r, error, B_IO_ERROR_LIMIT, ip, _("%u keys, more than the limit of %u"),
                    n_times, B_IO_MAX_KEYS_PER_TRACK);
      return NULL;
    }
  if (b->total_keys + n_times > B_IO_MAX_TOTAL_KEYS)
    {
      b_gltf_error (r, error, B_IO_ERROR_LIMIT, ip,
                    _("more than %u keys in all, the limit"), B_IO_MAX_TOTAL_KEYS);
      return NULL;
    }
  if (n_times > 0 && n_values > 0 && !counts_match (r, op, n_times, n_values, per_key, error))
    return NULL;
  if (!b_gltf_read_accessor (r, (int) input, ip, 1, B_GLTF_ALLOW_FLOAT, &times, &n_times,
                             error)
      || !b_gltf_read_accessor (r, (int) output, op, n_comp,
                                kind == B_TRACK_ROTATION
                                  ? B_GLTF_ALLOW_FLOAT | B_GLTF_ALLOW_NORMALIZED
                                  : B_GLTF_ALLOW_FLOAT,
                                &values, &n_values, error)
      || !counts_match (r, op, n_times, n_values, per_key, error))
    return NULL;
  b->total_keys += n_times;
  if (b->total_keys > key_budget (r))
    {
      b_gltf_error (r, error, B_IO_ERROR_LIMIT, ip,
                    _("more than %" PRIu64 " keys in all from %zu"
                      " bytes of file (channels sharing accessors), the limit"),
                    key_budget (r), file_bytes (r));
      return NULL;
    }
  for (guint i = 0; i < n_times; i++)
    if (times[i] < 0 || (i > 0 && !(times[i] > times[i - 1])))
      {
        g_autofree char *p = g_strdup_printf ("/accessors/%" PRId64, input);
        b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                      times[i] < 0 ? _("time %u (%g) is negative")
                                   : _("time %u (%g) is not after the previous one; times must "
                                       "increase strictly"),
                      i, times[i]);
        return NULL;
      }

  track = b_track_new (kind);
  /* Sized once: appending key by key grew the arrays by doubling, copying them again each
   * time (most of the time of a 63 KB file of shared accessors in the fuzz build). */
  g_array_set_size (track->times, n_times);
  g_array_set_size (track->keys, n_times);
  dts_start = dts->len;
  g_array_set_size (dts, dts->len + n_times - 1);
  for (guint i = 0; i < n_times; i++)
    {
      const double *v = values + (gsize) (i * per_key + (per_key == 3)) * n_comp;
      BKey key;

      if (kind == B_TRACK_ROTATION)
        {
          BQuat q = b_quat (v[0], v[1], v[2], v[3]);
          if (!(b_quat_length (q) > 1e-6))
            {
              g_autofree char *p = g_strdup_printf ("/accessors/%" PRId64, output);
              b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                            _("rotation %u is a zero quaternion"), i);
              return NULL;
            }
          q = b_quat_normalize (q);
          /* Shortest-path slerp and steps play q and -q alike, so those keys are made
           * sign-continuous. A Hermite curve depends on the signs: they stay as written. */
          if (i > 0 && mode != B_INTERP_CUBIC)
            q = b_quat_align (q, b_track_key (track, i - 1)->value.q);
          key = b_key_rotation (q);
        }
      else
        key = b_key_vector (b_vec3 (v[0], v[1], v[2]));
      key.interp = mode;
      if (mode == B_INTERP_CUBIC)
        {
          const double *in = v - n_comp, *out = v + n_comp;
          key.has_tangents = TRUE;
          key.in_tangent = b_quat (in[0], in[1], in[2], n_comp == 4 ? in[3] : 0);
          key.out_tangent = b_quat (out[0], out[1], out[2], n_comp == 4 ? out[3] : 0);
        }
      g_array_index (track->times, double, i) = times[i];
      g_array_index (track->keys, BKey, i) = key;
      if (i > 0)
        g_array_index (dts, double, dts_start + i - 1) = times[i] - times[i - 1];
    }
  b_track_touch (track);
  *last_time = MAX (*last_time, times[n_times - 1]);
  return g_steal_pointer (&track);
}

static BClip *
read_animation (Build *b, const cJSON *anim, int index, GHashTable *clip_names, GError **error)
{
  BGltfReader *r = b->r;
  g_autofree char *pointer = g_strdup_printf ("/animations/%d", index);
  const cJSON *name = cJSON_GetObjectItemCaseSensitive (anim, "name");
  const cJSON *channels = cJSON_GetObjectItemCaseSensitive (anim, "channels");
  const cJSON *samplers = cJSON_GetObjectItemCaseSensitive (anim, "samplers");
  g_autoptr (GArray) dts = g_array_new (FALSE, FALSE, sizeof (double));
  g_autofree BTrack **tracks = g_new0 (BTrack *, (gsize) b->n_bones * B_TRACK_N_KINDS);
  g_autofree char *clip_name = NULL;
  const cJSON *channel;
  double last_time = 0;
  BClip *clip = NULL;
  int k = 0;
  gboolean ok = TRUE;

  if (!cJSON_IsObject (anim) || !cJSON_IsArray (channels) || !cJSON_IsArray (samplers))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                    _("an animation needs “channels” and “samplers” arrays"));
      return NULL;
    }
  cJSON_ArrayForEach (channel, channels)
  {
    g_autofree char *cp = g_strdup_printf ("%s/channels/%d", pointer, k++);
    g_autofree char *tp = g_strconcat (cp, "/target", NULL);
    const cJSON *target = cJSON_GetObjectItemCaseSensitive (channel, "target");
    const cJSON *path = cJSON_GetObjectItemCaseSensitive (target, "path");
    gint64 sampler, node;
    int kind = -1, bone;
    BTrack *track;

    if (!cJSON_IsObject (channel) || !cJSON_IsObject (target))
      {
        b_gltf_error (r, error, B_IO_ERROR_INVALID, cp, _("a channel needs a “target” object"));
        ok = FALSE;
        break;
      }
    if (!b_gltf_get_int (r, channel, cp, "sampler", TRUE, 0, cJSON_GetArraySize (samplers) - 1,
                         0, &sampler, error)
        || !b_gltf_get_int (r, target, tp, "node", FALSE, 0, b->n_nodes - 1, -1, &node, error))
      {
        ok = FALSE;
        break;
      }
    if (!cJSON_IsString (path))
      {
        b_gltf_error (r, error, B_IO_ERROR_INVALID, tp, _("“path” is missing"));
        ok = FALSE;
        break;
      }
    for (int p = 0; p < B_TRACK_N_KINDS; p++)
      if (strcmp (path->valuestring, path_names[p]) == 0)
        kind = p;
    if (kind < 0 || node < 0)
      {
        b_gltf_note (r, _("%s: “%s” channel ignored (only node translation, rotation and scale "
                          "are imported)"),
                     cp, path->valuestring);
        continue;
      }
    bone = b->nodes[node].bone;
    g_assert (bone >= 0); /* animated nodes are always kept */
    if (tracks[bone * B_TRACK_N_KINDS + kind] != NULL)
      {
        b_gltf_error (r, error, B_IO_ERROR_INVALID, tp,
                      _("a second %s channel for node %" PRId64), path_names[kind],
                      node);
        ok = FALSE;
        break;
      }
    {
      g_autofree char *sp = g_strdup_printf ("%s/samplers/%" PRId64, pointer, sampler);
      track = read_sampler (b, cJSON_GetArrayItem (samplers, (int) sampler), sp, kind, dts,
                            &last_time, error);
    }
    if (track == NULL)
      {
        ok = FALSE;
        break;
      }
    tracks[bone * B_TRACK_N_KINDS + kind] = track;
  }

  if (ok)
    {
      if (cJSON_IsString (name) && name->valuestring[0] != '\0')
        clip_name = unique_name (clip_names, name->valuestring);
      else
        {
          g_autofree char *fallback = g_strdup_printf (_("animation %d"), index + 1);
          clip_name = unique_name (clip_names, fallback);
        }
      const cJSON *extras = cJSON_GetObjectItemCaseSensitive (
        cJSON_GetObjectItemCaseSensitive (anim, "extras"), "broome");
      const cJSON *rate = cJSON_GetObjectItemCaseSensitive (extras, "keyRate");
      double key_rate = guess_key_rate (dts);

      /* Broome's own files say what the key spacing can only suggest. */
      if (cJSON_IsNumber (rate) && isfinite (rate->valuedouble) && rate->valuedouble > 0)
        key_rate = rate->valuedouble;
      clip = b_clip_new (clip_name, last_time > 0 ? last_time : 1, key_rate, b->n_bones);
      clip->loop = cJSON_IsTrue (cJSON_GetObjectItemCaseSensitive (extras, "loop"));
    }
  for (guint i = 0; i < b->n_bones * B_TRACK_N_KINDS; i++)
    if (tracks[i] != NULL)
      {
        if (ok)
          b_clip_set_track (clip, i / B_TRACK_N_KINDS, i % B_TRACK_N_KINDS, tracks[i]);
        else
          b_track_free (tracks[i]);
      }
  return ok ? clip : NULL;
}

/* Which nodes become bones: joints, animated nodes and plain transform nodes, with all their
 * ancestors; mesh, camera and light nodes only when something below them is kept. */
static void
choose_bones (Build *b, const cJSON *root)
{
  const cJSON *skin, *joint, *anim, *channel;
  Node *nodes = b->nodes;
  int n = b->n_nodes, dropped = 0;

  for (int i = 0; i < n; i++)
    nodes[i].keep = !nodes[i].skip;
  cJSON_ArrayForEach (skin, cJSON_GetObjectItemCaseSensitive (root, "skins"))
  {
    cJSON_ArrayForEach (joint, cJSON_GetObjectItemCaseSensitive (skin, "joints"))
    {
      if (cJSON_IsNumber (joint) && joint->valuedouble >= 0 && joint->valuedouble < n)
        nodes[(int) joint->valuedouble].keep = TRUE;
    }
  }
  cJSON_ArrayForEach (anim, cJSON_GetObjectItemCaseSensitive (root, "animations"))
  {
    cJSON_ArrayForEach (channel, cJSON_GetObjectItemCaseSensitive (anim, "channels"))
    {
      const cJSON *target = cJSON_GetObjectItemCaseSensitive (channel, "target");
      const cJSON *node = cJSON_GetObjectItemCaseSensitive (target, "node");
      const cJSON *path = cJSON_GetObjectItemCaseSensitive (target, "path");
      if (cJSON_IsNumber (node) && node->valuedouble >= 0 && node->valuedouble < n
          && node->valuedouble == floor (node->valuedouble) && cJSON_IsString (path)
          && (strcmp (path->valuestring, "translation") == 0
              || strcmp (path->valuestring, "rotation") == 0
              || strcmp (path->valuestring, "scale") == 0))
        nodes[(int) node->valuedouble].keep = TRUE;
    }
  }
  for (int i = 0; i < n; i++)
    if (nodes[i].keep)
      for (int p = nodes[i].parent; p >= 0 && !nodes[p].keep; p = nodes[p].parent)
        nodes[p].keep = TRUE;
  for (int i = 0; i < n; i++)
    dropped += !nodes[i].keep;
  if (dropped == n)
    {
      /* A still scene of meshes: its nodes are all there is to show. */
      for (int i = 0; i < n; i++)
        nodes[i].keep = TRUE;
      dropped = 0;
    }
  if (dropped > 0)
    b_gltf_note (b->r, g_dngettext (GETTEXT_PACKAGE,
                                    "%d mesh, camera or light node that no joint, animation "
                                    "or other node needs was not imported",
                                    "%d mesh, camera or light nodes that no joint, animation "
                                    "or other node needs were not imported",
                                    dropped),
                 dropped);
}

BDocument *
b_gltf_build_document (BGltfReader *r, GError **error)
{
  const cJSON *json_nodes = cJSON_GetObjectItemCaseSensitive (r->root, "nodes");
  const cJSON *anims = cJSON_GetObjectItemCaseSensitive (r->root, "animations"), *item;
  g_autoptr (GHashTable) bone_names = g_hash_table_new_full (g_str_hash, g_str_equal, g_free,
                                                             NULL);
  g_autoptr (GHashTable) clip_names = g_hash_table_new_full (g_str_hash, g_str_equal, g_free,
                                                             NULL);
  g_autoptr (BDocument) doc = b_document_new ();
  g_autofree Node *nodes = NULL;
  g_autofree char *message = NULL;
  Build b = { r };
  int n = 0, i = 0;

  if (json_nodes != NULL && !cJSON_IsArray (json_nodes))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, "/nodes", _("expected an array"));
      return NULL;
    }
  if (anims != NULL && !cJSON_IsArray (anims))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, "/animations", _("expected an array"));
      return NULL;
    }
  n = cJSON_GetArraySize (json_nodes);
  if (n > B_IO_MAX_BONES * 16)
    {
      b_gltf_error (r, error, B_IO_ERROR_LIMIT, "/nodes", _("%d nodes, more than %d"), n,
                    B_IO_MAX_BONES * 16);
      return NULL;
    }
  nodes = g_new0 (Node, MAX (n, 1));
  for (int k = 0; k < n; k++)
    nodes[k].parent = nodes[k].bone = -1;
  cJSON_ArrayForEach (item, json_nodes)
  {
    if (!read_node (r, item, i, n, nodes, error))
      return NULL;
    i++;
  }
  if (!check_cycles (r, nodes, n, error))
    return NULL;
  b.nodes = nodes;
  b.n_nodes = n;
  choose_bones (&b, r->root);

  for (int k = 0; k < n; k++)
    if (nodes[k].keep)
      {
        const cJSON *name = cJSON_GetObjectItemCaseSensitive (cJSON_GetArrayItem (json_nodes, k),
                                                              "name");
        g_autofree char *fallback = g_strdup_printf (_("node %d"), k);
        g_autofree char *unique = unique_name (
          bone_names,
          cJSON_IsString (name) && name->valuestring[0] != '\0' ? name->valuestring : fallback);

        if (b.n_bones >= B_IO_MAX_BONES)
          {
            b_gltf_error (r, error, B_IO_ERROR_LIMIT, "/nodes", _("more than %d bones"),
                          B_IO_MAX_BONES);
            return NULL;
          }
        const cJSON *order = cJSON_GetObjectItemCaseSensitive (
          cJSON_GetObjectItemCaseSensitive (
            cJSON_GetObjectItemCaseSensitive (cJSON_GetArrayItem (json_nodes, k), "extras"),
            "broome"),
          "order");
        BEulerOrder euler = B_EULER_XYZ;

        /* The display order Broome wrote; other files get XYZ. */
        if (cJSON_IsString (order))
          b_euler_order_from_name (order->valuestring, &euler);
        /* Appended directly, the order computed once below: b_skeleton_add_bone and
         * set_parent recompute it for every bone, quadratic in the bones (4096 took 2 s in
         * the fuzz build). */
        BBone bone = { .name = g_steal_pointer (&unique), .parent = -1,
                       .rest_translation = nodes[k].t, .rest_rotation = nodes[k].q,
                       .rest_scale = nodes[k].s, .order = euler };
        nodes[k].bone = (int) b.n_bones++;
        g_array_append_val (doc->skeleton->bones, bone);
      }
  /* Parents are set once every bone exists: glTF lists children before parents as often as
   * not. The hierarchy was checked for cycles above, and a kept node's parent is kept. */
  for (int k = 0; k < n; k++)
    if (nodes[k].keep && nodes[k].parent >= 0)
      {
        g_assert (nodes[nodes[k].parent].bone >= 0);
        b_skeleton_bone (doc->skeleton, nodes[k].bone)->parent = nodes[nodes[k].parent].bone;
      }
  b_skeleton_update_order (doc->skeleton);

  /* Every clip holds a (possibly empty) track per bone and channel: a small file of many
   * empty animations over many nodes must not claim gigabytes (60 KB took 6.6 GB). */
  if ((guint64) cJSON_GetArraySize (anims) * b.n_bones > clip_bone_budget (r))
    {
      b_gltf_error (r, error, B_IO_ERROR_LIMIT, "/animations",
                    _("%d animations of %u bones, more than the limit of %" PRIu64
                      " bone tracks in all for %zu bytes of file"),
                    cJSON_GetArraySize (anims), b.n_bones, clip_bone_budget (r),
                    file_bytes (r));
      return NULL;
    }
  i = 0;
  cJSON_ArrayForEach (item, anims)
  {
    BClip *clip = read_animation (&b, item, i++, clip_names, error);
    if (clip == NULL)
      return NULL;
    b_document_add_clip (doc, clip);
  }
  if (b_document_n_clips (doc) == 0)
    b_document_add_clip (doc, b_clip_new ("rest", 1, 30, b.n_bones));

  if (!b_document_validate (doc, &message))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, NULL, "%s", message);
      return NULL;
    }
  return g_steal_pointer (&doc);
}
