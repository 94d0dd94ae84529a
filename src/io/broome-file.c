/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading the native .broome file: strict JSON check, then every member validated with its
 * location while a fresh document is built; nothing is visible to the caller until it all
 * succeeded. The schema is documented field by field in README.md, "File format". */
#include "broome-file.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "json-locate.h"

/* Quaternions this close to unit length are kept bit for bit (what Broome writes is unit up
 * to rounding); others are normalized with a warning. Below the zero limit there is no
 * direction to normalize to. */
#define UNIT_TOLERANCE 1e-9
#define ZERO_LENGTH 1e-12

typedef struct
{
  const char *path;
  const char *text;
  gsize length;
  GString *pointer; /* of the value being read */
  GString *warnings;
  GError **error;
  GHashTable *bone_index; /* name -> index + 1 */
  guint64 total_keys;
  guint n_warnings;
} Loader;

/* Locating a warning scans the text from its start, so a file of a million unnormalized keys
 * would take hours to report them all: the first ones say enough, the rest are counted. */
#define MAX_WARNINGS 100

static gsize
push_key (Loader *l, const char *key)
{
  gsize mark = l->pointer->len;
  b_json_pointer_append_key (l->pointer, key);
  return mark;
}

static gsize
push_index (Loader *l, guint index)
{
  gsize mark = l->pointer->len;
  b_json_pointer_append_index (l->pointer, index);
  return mark;
}

static void
pop (Loader *l, gsize mark)
{
  g_string_truncate (l->pointer, mark);
}

static gboolean G_GNUC_PRINTF (3, 4)
fail (Loader *l, BIoError code, const char *format, ...)
{
  g_autofree char *message = NULL;
  va_list args;

  va_start (args, format);
  message = g_strdup_vprintf (format, args);
  va_end (args);
  b_json_set_error (l->error, code, l->path, l->text, l->length, l->pointer->str, "%s", message);
  return FALSE;
}

static void G_GNUC_PRINTF (2, 3)
warn (Loader *l, const char *format, ...)
{
  g_autofree char *where = NULL;
  g_autofree char *message = NULL;
  va_list args;

  if (l->warnings == NULL || ++l->n_warnings > MAX_WARNINGS)
    return;
  va_start (args, format);
  message = g_strdup_vprintf (format, args);
  va_end (args);
  where = b_json_format_location (l->path, l->text, l->length, l->pointer->str);
  g_string_append_printf (l->warnings, "%s: %s\n", where, message);
}

/* Rejects members not in known (a typo would otherwise be silently ignored) and members that
 * appear twice (cJSON would keep the first and drop the other). Linear in the number of
 * members, which a hostile file may make large. */
static gboolean
check_members (Loader *l, const cJSON *object, const char *const *known)
{
  guint64 seen = 0;

  for (const cJSON *m = object->child; m != NULL; m = m->next)
    {
      guint i = 0;
      while (known[i] != NULL && strcmp (m->string, known[i]) != 0)
        i++;
      g_assert (i < 64);
      gsize mark = push_key (l, m->string);
      if (known[i] == NULL)
        return fail (l, B_IO_ERROR_INVALID, _("unknown member \"%s\""), m->string);
      if (seen & (G_GUINT64_CONSTANT (1) << i))
        return fail (l, B_IO_ERROR_INVALID, _("member \"%s\" appears more than once"),
                     m->string);
      seen |= G_GUINT64_CONSTANT (1) << i;
      pop (l, mark);
    }
  return TRUE;
}

/* The member called name, or NULL; a missing required member is an error located at the
 * object. Leaves the pointer at the member when found (pop with *mark). */
static const cJSON *
member (Loader *l, const cJSON *object, const char *name, gboolean required, gsize *mark)
{
  const cJSON *m = cJSON_GetObjectItemCaseSensitive (object, name);

  *mark = push_key (l, name);
  if (m == NULL)
    {
      if (required)
        fail (l, B_IO_ERROR_INVALID, _("required member is missing"));
      pop (l, *mark);
    }
  return m;
}

static gboolean
expect_object (Loader *l, const cJSON *item)
{
  return cJSON_IsObject (item) || fail (l, B_IO_ERROR_INVALID, _("expected an object"));
}

static gboolean
expect_array (Loader *l, const cJSON *item)
{
  return cJSON_IsArray (item) || fail (l, B_IO_ERROR_INVALID, _("expected an array"));
}

static gboolean
get_number (Loader *l, const cJSON *item, double *out)
{
  *out = 0; /* also tells the compiler that fail() paths leave it set */
  if (!cJSON_IsNumber (item))
    return fail (l, B_IO_ERROR_INVALID, _("expected a number"));
  if (!isfinite (item->valuedouble))
    return fail (l, B_IO_ERROR_INVALID, _("number out of range"));
  *out = item->valuedouble;
  return TRUE;
}

static gboolean
get_positive (Loader *l, const cJSON *item, double *out)
{
  if (!get_number (l, item, out))
    return FALSE;
  return *out > 0 || fail (l, B_IO_ERROR_INVALID, _("expected a number greater than 0"));
}

static gboolean
get_string (Loader *l, const cJSON *item, const char **out)
{
  *out = "";
  if (!cJSON_IsString (item))
    return fail (l, B_IO_ERROR_INVALID, _("expected a string"));
  *out = item->valuestring;
  return TRUE;
}

static gboolean
get_name (Loader *l, const cJSON *item, const char **out)
{
  if (!get_string (l, item, out))
    return FALSE;
  return **out != '\0' || fail (l, B_IO_ERROR_INVALID, _("the name is empty"));
}

static gboolean
get_vector (Loader *l, const cJSON *item, guint n, double *out)
{
  guint i = 0;

  if (!cJSON_IsArray (item) || cJSON_GetArraySize (item) != (int) n)
    return fail (l, B_IO_ERROR_INVALID, _("expected an array of %u numbers"), n);
  for (const cJSON *e = item->child; e != NULL; e = e->next, i++)
    {
      gsize mark = push_index (l, i);
      if (!get_number (l, e, &out[i]))
        return FALSE;
      pop (l, mark);
    }
  return TRUE;
}

static gboolean
get_vec3 (Loader *l, const cJSON *item, BVec3 *out)
{
  double v[3];

  if (!get_vector (l, item, 3, v))
    return FALSE;
  *out = b_vec3 (v[0], v[1], v[2]);
  return TRUE;
}

static gboolean
get_quat4 (Loader *l, const cJSON *item, BQuat *out)
{
  double v[4];

  if (!get_vector (l, item, 4, v))
    return FALSE;
  *out = b_quat (v[0], v[1], v[2], v[3]);
  return TRUE;
}

/* A rotation: non-zero, normalized (with a warning) when not unit. */
static gboolean
get_rotation (Loader *l, const cJSON *item, BQuat *out)
{
  if (!get_quat4 (l, item, out))
    return FALSE;
  double len = b_quat_length (*out);
  if (!isfinite (len))
    return fail (l, B_IO_ERROR_INVALID, _("quaternion too long"));
  if (len < ZERO_LENGTH)
    return fail (l, B_IO_ERROR_INVALID, _("zero-length quaternion"));
  if (fabs (len - 1) > UNIT_TOLERANCE)
    {
      warn (l, _("quaternion of length %.9g normalized"), len);
      *out = b_quat_normalize (*out);
    }
  return TRUE;
}

/* Bone name -> index, or an error at the pointer. */
static gboolean
find_bone (Loader *l, const char *name, guint *index)
{
  gpointer v = g_hash_table_lookup (l->bone_index, name);

  *index = 0;
  if (v == NULL)
    return fail (l, B_IO_ERROR_INVALID, _("no bone named \"%s\""), name);
  *index = GPOINTER_TO_UINT (v) - 1;
  return TRUE;
}

static const char *const bone_members[] = { "name",         "parent",     "rest_translation",
                                            "rest_rotation", "rest_scale", "order",
                                            NULL };

static gboolean
load_bone (Loader *l, BDocument *doc, const cJSON *item, guint index, const cJSON **parent)
{
  const char *name, *order_name;
  BVec3 translation, scale = b_vec3 (1, 1, 1);
  BQuat rotation;
  BEulerOrder order;
  const cJSON *m;
  gsize mark;

  if (!expect_object (l, item) || !check_members (l, item, bone_members))
    return FALSE;

  if (!(m = member (l, item, "name", TRUE, &mark)) || !get_name (l, m, &name))
    return FALSE;
  gpointer other = g_hash_table_lookup (l->bone_index, name);
  if (other != NULL)
    return fail (l, B_IO_ERROR_INVALID, _("duplicate bone name \"%s\" (also bone %u)"), name,
                 GPOINTER_TO_UINT (other) - 1);
  pop (l, mark);

  if (!(*parent = member (l, item, "parent", TRUE, &mark)))
    return FALSE;
  if (!cJSON_IsNull (*parent) && !cJSON_IsString (*parent))
    return fail (l, B_IO_ERROR_INVALID, _("expected a bone name or null"));
  pop (l, mark);

  if (!(m = member (l, item, "rest_translation", TRUE, &mark)) || !get_vec3 (l, m, &translation))
    return FALSE;
  pop (l, mark);
  if (!(m = member (l, item, "rest_rotation", TRUE, &mark)) || !get_rotation (l, m, &rotation))
    return FALSE;
  pop (l, mark);
  if ((m = member (l, item, "rest_scale", FALSE, &mark)))
    {
      if (!get_vec3 (l, m, &scale))
        return FALSE;
      pop (l, mark);
    }
  if (!(m = member (l, item, "order", TRUE, &mark)) || !get_string (l, m, &order_name))
    return FALSE;
  if (!b_euler_order_from_name (order_name, &order))
    return fail (l, B_IO_ERROR_INVALID, _("unknown Euler order \"%s\""), order_name);
  pop (l, mark);

  guint i = b_document_add_bone (doc, name, -1, translation, rotation, order);
  g_assert (i == index);
  /* Set every field directly: the values read are the truth, bit for bit. */
  BBone *bone = b_skeleton_bone (doc->skeleton, i);
  bone->rest_translation = translation;
  bone->rest_rotation = rotation;
  bone->rest_scale = scale;
  bone->order = order;
  g_hash_table_insert (l->bone_index, bone->name, GUINT_TO_POINTER (i + 1));
  return TRUE;
}

/* Parents by name, then cycles: each bone's chain is walked once (0 unvisited, 1 on the
 * current chain, 2 known to reach a root). */
static gboolean
link_parents (Loader *l, BDocument *doc, const cJSON **parents)
{
  guint n = b_skeleton_n_bones (doc->skeleton);
  g_autofree guint8 *state = g_new0 (guint8, n);

  for (guint i = 0; i < n; i++)
    {
      BBone *bone = b_skeleton_bone (doc->skeleton, i);
      guint p;

      if (cJSON_IsNull (parents[i]))
        continue;
      gsize mark = push_index (l, i);
      push_key (l, "parent");
      if (!find_bone (l, parents[i]->valuestring, &p))
        return FALSE;
      if (p == i)
        return fail (l, B_IO_ERROR_INVALID, _("a bone cannot be its own parent"));
      bone->parent = (int) p;
      pop (l, mark);
    }
  for (guint i = 0; i < n; i++)
    {
      guint b = i;
      while (state[b] == 0)
        {
          state[b] = 1;
          int p = b_skeleton_bone (doc->skeleton, b)->parent;
          if (p < 0)
            break;
          b = (guint) p;
        }
      if (state[b] == 1 && b_skeleton_bone (doc->skeleton, b)->parent >= 0)
        {
          g_autoptr (GString) cycle = g_string_new (b_skeleton_bone (doc->skeleton, b)->name);
          guint c = b;
          do
            {
              c = (guint) b_skeleton_bone (doc->skeleton, c)->parent;
              g_string_append_printf (cycle, " → %s", b_skeleton_bone (doc->skeleton, c)->name);
            }
          while (c != b);
          push_index (l, b);
          push_key (l, "parent");
          return fail (l, B_IO_ERROR_INVALID, _("the parents form a cycle: %s"), cycle->str);
        }
      for (b = i; state[b] == 1; b = (guint) b_skeleton_bone (doc->skeleton, b)->parent)
        {
          state[b] = 2;
          if (b_skeleton_bone (doc->skeleton, b)->parent < 0)
            break;
        }
    }
  b_skeleton_update_order (doc->skeleton);
  return TRUE;
}

static gboolean
load_bones (Loader *l, BDocument *doc, const cJSON *bones)
{
  guint n = (guint) cJSON_GetArraySize (bones), i = 0;
  g_autofree const cJSON **parents = g_new0 (const cJSON *, MAX (n, 1));

  if (n > B_IO_MAX_BONES)
    return fail (l, B_IO_ERROR_LIMIT, _("%u bones, more than the limit of %u"), n,
                 B_IO_MAX_BONES);
  for (const cJSON *b = bones->child; b != NULL; b = b->next, i++)
    {
      gsize mark = push_index (l, i);
      if (!load_bone (l, doc, b, i, &parents[i]))
        return FALSE;
      pop (l, mark);
    }
  return link_parents (l, doc, parents);
}


static const char *const key_members[] = { "time",      "value",      "interp",
                                           "hint",      "turns",      "turn_axis",
                                           "in_tangent", "out_tangent", NULL };

/* An optional member that only rotation keys may have. */
static const cJSON *
rotation_member (Loader *l, const cJSON *item, const char *name, BTrackKind kind, gsize *mark,
                 gboolean *ok)
{
  const cJSON *m = member (l, item, name, FALSE, mark);

  if (m != NULL && kind != B_TRACK_ROTATION)
    {
      *ok = fail (l, B_IO_ERROR_INVALID, _("only rotation keys have \"%s\""), name);
      return NULL;
    }
  return m;
}

static gboolean
get_tangent (Loader *l, const cJSON *item, BTrackKind kind, BQuat *out)
{
  if (kind == B_TRACK_ROTATION)
    return get_quat4 (l, item, out);
  BVec3 v;
  if (!get_vec3 (l, item, &v))
    return FALSE;
  out->x = v.x;
  out->y = v.y;
  out->z = v.z;
  return TRUE;
}

static gboolean
load_key (Loader *l, const cJSON *item, BTrackKind kind, double *time, BKey *key)
{
  const cJSON *m, *in, *out;
  const char *interp_name;
  BInterp interp;
  gboolean ok = TRUE;
  gsize mark;

  if (!expect_object (l, item) || !check_members (l, item, key_members))
    return FALSE;
  if (!(m = member (l, item, "time", TRUE, &mark)) || !get_number (l, m, time))
    return FALSE;
  pop (l, mark);

  if (!(m = member (l, item, "value", TRUE, &mark)))
    return FALSE;
  if (kind == B_TRACK_ROTATION)
    {
      BQuat q;
      if (!get_rotation (l, m, &q))
        return FALSE;
      *key = b_key_rotation (q);
      key->value.q = q;
    }
  else
    {
      BVec3 v;
      if (!get_vec3 (l, m, &v))
        return FALSE;
      *key = b_key_vector (v);
      key->value.v = v;
    }
  pop (l, mark);

  if (!(m = member (l, item, "interp", TRUE, &mark)) || !get_string (l, m, &interp_name))
    return FALSE;
  if (!b_interp_from_name (interp_name, &interp))
    return fail (l, B_IO_ERROR_INVALID,
                 _("unknown interpolation \"%s\" (expected hold, euler, slerp or cubic)"),
                 interp_name);
  key->interp = (guint8) interp;
  pop (l, mark);

  if ((m = rotation_member (l, item, "hint", kind, &mark, &ok)))
    {
      BVec3 h;
      if (!get_vec3 (l, m, &h))
        return FALSE;
      key->hint = b_euler (h.x, h.y, h.z);
      key->has_hint = TRUE;
      pop (l, mark);
    }
  if (ok && (m = rotation_member (l, item, "turns", kind, &mark, &ok)))
    {
      double turns;
      if (!get_number (l, m, &turns))
        return FALSE;
      if (turns != floor (turns) || fabs (turns) > B_KEY_MAX_TURNS)
        return fail (l, B_IO_ERROR_INVALID, _("expected a whole number of turns from %d to %d"),
                     -B_KEY_MAX_TURNS, B_KEY_MAX_TURNS);
      key->turns = (gint32) turns;
      pop (l, mark);
    }
  if (ok && (m = rotation_member (l, item, "turn_axis", kind, &mark, &ok)))
    {
      if (!get_vec3 (l, m, &key->turn_axis))
        return FALSE;
      pop (l, mark);
    }
  if (!ok)
    return FALSE;

  in = cJSON_GetObjectItemCaseSensitive (item, "in_tangent");
  out = cJSON_GetObjectItemCaseSensitive (item, "out_tangent");
  if ((in == NULL) != (out == NULL))
    {
      push_key (l, in == NULL ? "in_tangent" : "out_tangent");
      return fail (l, B_IO_ERROR_INVALID,
                   _("required member is missing (in_tangent and out_tangent come together)"));
    }
  if (in != NULL)
    {
      mark = push_key (l, "in_tangent");
      if (!get_tangent (l, in, kind, &key->in_tangent))
        return FALSE;
      pop (l, mark);
      push_key (l, "out_tangent");
      if (!get_tangent (l, out, kind, &key->out_tangent))
        return FALSE;
      pop (l, mark);
      key->has_tangents = TRUE;
    }
  return TRUE;
}

static gboolean
get_channel (Loader *l, const cJSON *item, BTrackKind *kind)
{
  const char *name;

  *kind = B_TRACK_ROTATION;
  if (!get_string (l, item, &name))
    return FALSE;
  for (int k = 0; k < B_TRACK_N_KINDS; k++)
    if (strcmp (name, b_track_kind_name ((BTrackKind) k)) == 0)
      {
        *kind = (BTrackKind) k;
        return TRUE;
      }
  return fail (l, B_IO_ERROR_INVALID,
               _("unknown channel \"%s\" (expected rotation, translation or scale)"), name);
}

/* Appends the keys of one track, checking times strictly increase; rotation keys that flip
 * hemisphere against the previous key (outside a segment with turns) are made continuous
 * with a warning, as the model requires. */
static gboolean
load_keys (Loader *l, const cJSON *keys, BTrack *track)
{
  gboolean flipped = FALSE;
  guint i = 0;

  for (const cJSON *k = keys->child; k != NULL; k = k->next, i++)
    {
      double time;
      BKey key;
      gsize mark = push_index (l, i);

      if (!load_key (l, k, track->kind, &time, &key))
        return FALSE;
      if (i > 0)
        {
          double prev = b_track_time (track, i - 1);
          const BKey *pk = b_track_key (track, i - 1);
          gsize m2 = push_key (l, "time");
          if (time == prev)
            return fail (l, B_IO_ERROR_INVALID, _("duplicate key time %.17g (as key %u)"), time,
                         i - 1);
          if (time < prev)
            return fail (l, B_IO_ERROR_INVALID,
                         _("key times must increase (%.17g comes after %.17g)"), time, prev);
          pop (l, m2);
          if (track->kind == B_TRACK_ROTATION && pk->turns == 0
              && b_quat_dot (pk->value.q, key.value.q) < 0)
            {
              push_key (l, "value");
              warn (l, _("quaternion sign flipped to follow the previous key"));
              flipped = TRUE;
            }
        }
      g_array_append_val (track->times, time);
      g_array_append_val (track->keys, key);
      pop (l, mark);
    }
  if (flipped)
    b_track_make_continuous (track);
  return TRUE;
}

static const char *const track_members[] = { "bone", "channel", "keys", NULL };

/* first_track: per bone and channel, the index + 1 of the track that set it. */
static gboolean
load_track (Loader *l, BClip *clip, const cJSON *item, guint index, guint *first_track)
{
  g_autoptr (BTrack) track = NULL;
  g_autofree char *message = NULL;
  const cJSON *m, *keys;
  const char *bone_name;
  BTrackKind kind;
  guint bone;
  gsize mark;

  if (!expect_object (l, item) || !check_members (l, item, track_members))
    return FALSE;
  if (!(m = member (l, item, "bone", TRUE, &mark)) || !get_string (l, m, &bone_name)
      || !find_bone (l, bone_name, &bone))
    return FALSE;
  pop (l, mark);
  if (!(m = member (l, item, "channel", TRUE, &mark)) || !get_channel (l, m, &kind))
    return FALSE;
  pop (l, mark);
  guint *first = &first_track[bone * B_TRACK_N_KINDS + kind];
  if (*first != 0)
    return fail (l, B_IO_ERROR_INVALID,
                 _("a second %s track for bone \"%s\" (the first is track %u)"),
                 b_track_kind_name (kind), bone_name, *first - 1);
  *first = index + 1;

  if (!(keys = member (l, item, "keys", TRUE, &mark)) || !expect_array (l, keys))
    return FALSE;
  guint n = (guint) cJSON_GetArraySize (keys);
  if (n > B_IO_MAX_KEYS_PER_TRACK)
    return fail (l, B_IO_ERROR_LIMIT, _("%u keys, more than the limit of %u per track"), n,
                 B_IO_MAX_KEYS_PER_TRACK);
  l->total_keys += n;
  if (l->total_keys > B_IO_MAX_TOTAL_KEYS)
    return fail (l, B_IO_ERROR_LIMIT, _("more than the limit of %u keys in a file"),
                 B_IO_MAX_TOTAL_KEYS);
  track = b_track_new (kind);
  if (!load_keys (l, keys, track))
    return FALSE;
  pop (l, mark);
  if (!b_track_validate (track, &message))
    return fail (l, B_IO_ERROR_INVALID, "%s", message);
  b_clip_set_track (clip, bone, kind, g_steal_pointer (&track));
  return TRUE;
}

static const char *const clip_members[] = { "name", "duration", "key_rate", "loop", "tracks",
                                            NULL };

static gboolean
load_clip (Loader *l, BDocument *doc, const cJSON *item, GHashTable *clip_names, guint index)
{
  guint n_bones = b_skeleton_n_bones (doc->skeleton);
  g_autoptr (BClip) clip = NULL;
  g_autofree guint *first_track = g_new0 (guint, MAX (n_bones, 1) * B_TRACK_N_KINDS);
  double duration, key_rate;
  const char *name;
  const cJSON *m, *tracks;
  gsize mark;
  guint i = 0;

  if (!expect_object (l, item) || !check_members (l, item, clip_members))
    return FALSE;
  if (!(m = member (l, item, "name", TRUE, &mark)) || !get_name (l, m, &name))
    return FALSE;
  gpointer other = g_hash_table_lookup (clip_names, name);
  if (other != NULL)
    return fail (l, B_IO_ERROR_INVALID, _("duplicate clip name \"%s\" (also clip %u)"), name,
                 GPOINTER_TO_UINT (other) - 1);
  g_hash_table_insert (clip_names, (gpointer) name, GUINT_TO_POINTER (index + 1));
  pop (l, mark);
  if (!(m = member (l, item, "duration", TRUE, &mark)) || !get_positive (l, m, &duration))
    return FALSE;
  pop (l, mark);
  if (!(m = member (l, item, "key_rate", TRUE, &mark)) || !get_positive (l, m, &key_rate))
    return FALSE;
  pop (l, mark);
  if (!(m = member (l, item, "loop", TRUE, &mark)))
    return FALSE;
  if (!cJSON_IsBool (m))
    return fail (l, B_IO_ERROR_INVALID, _("expected true or false"));
  pop (l, mark);

  clip = b_clip_new (name, duration, key_rate, n_bones);
  clip->duration = duration;
  clip->key_rate = key_rate;
  clip->loop = cJSON_IsTrue (m);
  if (!(tracks = member (l, item, "tracks", TRUE, &mark)) || !expect_array (l, tracks))
    return FALSE;
  for (const cJSON *t = tracks->child; t != NULL; t = t->next, i++)
    {
      gsize mark2 = push_index (l, i);
      if (!load_track (l, clip, t, i, first_track))
        return FALSE;
      pop (l, mark2);
    }
  pop (l, mark);
  b_document_add_clip (doc, g_steal_pointer (&clip));
  return TRUE;
}

static gboolean
load_clips (Loader *l, BDocument *doc, const cJSON *clips)
{
  g_autoptr (GHashTable) names = g_hash_table_new (g_str_hash, g_str_equal);
  guint i = 0;

  if (clips->child == NULL)
    return fail (l, B_IO_ERROR_INVALID, _("a document needs at least one clip"));
  /* Every clip holds a (possibly empty) track per bone and channel. */
  guint64 n_clips = (guint64) cJSON_GetArraySize (clips);
  if (n_clips * b_skeleton_n_bones (doc->skeleton) > B_IO_MAX_CLIP_BONES)
    return fail (l, B_IO_ERROR_LIMIT,
                 _("%u clips of %u bones, more than the limit of %u bone tracks in all"),
                 (guint) n_clips, b_skeleton_n_bones (doc->skeleton), B_IO_MAX_CLIP_BONES);
  for (const cJSON *c = clips->child; c != NULL; c = c->next, i++)
    {
      gsize mark = push_index (l, i);
      if (!load_clip (l, doc, c, names, i))
        return FALSE;
      pop (l, mark);
    }
  return TRUE;
}

static const char *const root_members[] = { "format", "version", "bones", "clips", NULL };

static gboolean
load_root (Loader *l, BDocument *doc, const cJSON *root)
{
  const cJSON *m;
  const char *format;
  double version;
  gsize mark;

  if (!expect_object (l, root))
    return FALSE;
  /* Format and version first: a newer file may well have members this version does not know,
   * and "unsupported version" is the useful message then. */
  if (!(m = member (l, root, "format", TRUE, &mark)) || !get_string (l, m, &format))
    return FALSE;
  if (strcmp (format, "broome") != 0)
    return fail (l, B_IO_ERROR_UNSUPPORTED, _("not a Broome file (format \"%s\")"), format);
  pop (l, mark);
  if (!(m = member (l, root, "version", TRUE, &mark)) || !get_number (l, m, &version))
    return FALSE;
  if (version != 1)
    return fail (l, B_IO_ERROR_UNSUPPORTED,
                 _("version %g is not supported (this Broome reads version 1)"), version);
  pop (l, mark);
  if (!check_members (l, root, root_members))
    return FALSE;

  if (!(m = member (l, root, "bones", TRUE, &mark)) || !expect_array (l, m)
      || !load_bones (l, doc, m))
    return FALSE;
  pop (l, mark);
  if (!(m = member (l, root, "clips", TRUE, &mark)) || !expect_array (l, m)
      || !load_clips (l, doc, m))
    return FALSE;
  pop (l, mark);
  return TRUE;
}

BDocument *
b_broome_load_data (const char *path, const char *data, gsize length, GString *warnings,
                    GError **error)
{
  g_autoptr (GString) pointer = g_string_new (NULL);
  g_autoptr (GHashTable) bone_index = g_hash_table_new (g_str_hash, g_str_equal);
  g_autoptr (BDocument) doc = NULL;
  g_autofree char *message = NULL;
  GError *local = NULL;
  Loader l = { path, data, length, pointer, warnings, &local, bone_index, 0, 0 };

  g_return_val_if_fail (path != NULL && (data != NULL || length == 0), NULL);
  g_return_val_if_fail (error == NULL || *error == NULL, NULL);

  /* The warnings of a load that fails go with it. */
  gsize warnings_len = warnings != NULL ? warnings->len : 0;
  cJSON *root = b_json_parse (path, data, length, error);
  if (root == NULL)
    return NULL;
  doc = b_document_new ();
  gboolean ok = load_root (&l, doc, root);
  cJSON_Delete (root);
  if (ok && !b_document_validate (doc, &message))
    {
      g_string_truncate (pointer, 0);
      ok = fail (&l, B_IO_ERROR_INVALID, "%s", message);
    }
  if (!ok)
    {
      if (warnings != NULL)
        g_string_truncate (warnings, warnings_len);
      g_propagate_error (error, local);
      return NULL;
    }
  if (warnings != NULL && l.n_warnings > MAX_WARNINGS)
    g_string_append_printf (warnings,
                            ngettext ("%s: %u more warning like these\n",
                                      "%s: %u more warnings like these\n",
                                      l.n_warnings - MAX_WARNINGS),
                            path, l.n_warnings - MAX_WARNINGS);
  return g_steal_pointer (&doc);
}
