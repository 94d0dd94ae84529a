/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Keyframe tracks: sorted insertion, hemisphere continuity of rotation keys, lookup and
 * validation of the editable key arrays. */
#include "track.h"

#include <math.h>
#include <string.h>

/* Keys closer than this in time are the same key (b_track_set_key). */
#define SAME_TIME 1e-9

static const char *const interp_names[B_INTERP_N_MODES] = { "hold", "euler", "slerp", "cubic" };
static const char *const kind_names[B_TRACK_N_KINDS] = { "rotation", "translation", "scale" };

const char *
b_interp_name (BInterp interp)
{
  g_return_val_if_fail ((guint) interp < B_INTERP_N_MODES, NULL);
  return interp_names[interp];
}

gboolean
b_interp_from_name (const char *name, BInterp *interp)
{
  g_return_val_if_fail (name != NULL, FALSE);
  for (guint i = 0; i < B_INTERP_N_MODES; i++)
    if (strcmp (name, interp_names[i]) == 0)
      {
        if (interp)
          *interp = (BInterp) i;
        return TRUE;
      }
  return FALSE;
}

const char *
b_track_kind_name (BTrackKind kind)
{
  g_return_val_if_fail ((guint) kind < B_TRACK_N_KINDS, NULL);
  return kind_names[kind];
}

BKey
b_key_rotation (BQuat q)
{
  BKey key;

  /* memset, not an initializer: padding must be zero too, so keys can be hashed or
   * compared as bytes by whoever wants to. */
  memset (&key, 0, sizeof key);
  key.value.q = q;
  key.interp = B_INTERP_SLERP;
  return key;
}

BKey
b_key_vector (BVec3 v)
{
  BKey key;

  memset (&key, 0, sizeof key);
  key.value.v = v;
  key.interp = B_INTERP_SLERP;
  return key;
}

gboolean
b_key_hint_matches (const BKey *key, BEulerOrder order)
{
  g_return_val_if_fail (key != NULL, FALSE);
  if (!key->has_hint || !b_euler_order_is_valid (order))
    return FALSE;

  BQuat h = b_euler_to_quat (key->hint, order);
  BQuat q = key->value.q;
  if (b_quat_dot (h, q) < 0)
    h = b_quat_negate (h);
  return fabs (h.x - q.x) <= B_KEY_HINT_TOLERANCE && fabs (h.y - q.y) <= B_KEY_HINT_TOLERANCE
         && fabs (h.z - q.z) <= B_KEY_HINT_TOLERANCE && fabs (h.w - q.w) <= B_KEY_HINT_TOLERANCE;
}

/* Serials come from one counter so that no two track states ever share one, even when a
 * freed track's memory is reused for a new track (a cache keyed by the serial alone cannot
 * mistake one for the other). Atomic: documents may be loaded on other threads. */
static guint64 serial_counter;

static inline void
bump (BTrack *track)
{
  track->serial = __atomic_add_fetch (&serial_counter, 1, __ATOMIC_RELAXED);
}

void
b_track_touch (BTrack *track)
{
  g_return_if_fail (track != NULL);
  bump (track);
}

guint64
b_track_serial_latest (void)
{
  return __atomic_load_n (&serial_counter, __ATOMIC_RELAXED);
}

BTrack *
b_track_new (BTrackKind kind)
{
  g_return_val_if_fail ((guint) kind < B_TRACK_N_KINDS, NULL);

  BTrack *track = g_new0 (BTrack, 1);
  track->kind = kind;
  track->times = g_array_new (FALSE, FALSE, sizeof (double));
  track->keys = g_array_new (FALSE, FALSE, sizeof (BKey));
  bump (track);
  return track;
}

BTrack *
b_track_copy (const BTrack *track)
{
  g_return_val_if_fail (track != NULL, NULL);

  BTrack *copy = g_new0 (BTrack, 1);
  copy->kind = track->kind;
  copy->times = g_array_copy (track->times);
  copy->keys = g_array_copy (track->keys);
  bump (copy);
  return copy;
}

void
b_track_free (BTrack *track)
{
  if (track == NULL)
    return;
  g_array_unref (track->times);
  g_array_unref (track->keys);
  g_free (track);
}

static gboolean
same_double (double a, double b)
{
  return memcmp (&a, &b, sizeof a) == 0;
}

static gboolean
same_doubles (const double *a, const double *b, guint n)
{
  return memcmp (a, b, n * sizeof (double)) == 0;
}

/* Fields a key does not use (a vector key's w, the hint without has_hint, ...) are not
 * compared: no file stores them, so they must not make a round trip unequal. */
static gboolean
key_equal (BTrackKind kind, const BKey *a, const BKey *b)
{
  guint n = kind == B_TRACK_ROTATION ? 4 : 3;

  if (a->interp != b->interp || !a->has_hint != !b->has_hint
      || !a->has_tangents != !b->has_tangents)
    return FALSE;
  if (!same_doubles (&a->value.q.x, &b->value.q.x, n))
    return FALSE;
  if (a->has_tangents
      && (!same_doubles (&a->in_tangent.x, &b->in_tangent.x, n)
          || !same_doubles (&a->out_tangent.x, &b->out_tangent.x, n)))
    return FALSE;
  if (kind != B_TRACK_ROTATION)
    return TRUE;
  if (a->has_hint && !same_doubles (a->hint.v, b->hint.v, 3))
    return FALSE;
  if (a->turns != b->turns)
    return FALSE;
  if (a->turns != 0 && !same_doubles (&a->turn_axis.x, &b->turn_axis.x, 3))
    return FALSE;
  return TRUE;
}

gboolean
b_track_equal (const BTrack *a, const BTrack *b)
{
  g_return_val_if_fail (a != NULL && b != NULL, FALSE);

  guint n = b_track_n_keys (a);
  if (a->kind != b->kind || n != b_track_n_keys (b))
    return FALSE;
  for (guint i = 0; i < n; i++)
    if (!same_double (b_track_time (a, i), b_track_time (b, i))
        || !key_equal (a->kind, b_track_key (a, i), b_track_key (b, i)))
      return FALSE;
  return TRUE;
}

/* From index on, flips each rotation key into the hemisphere of its predecessor; stops at
 * the first key that needs no flip, since the keys after it were continuous already. */
static void
realign_from (BTrack *track, guint index)
{
  guint n = b_track_n_keys (track);

  if (track->kind != B_TRACK_ROTATION)
    return;
  for (guint i = MAX (index, 1); i < n; i++)
    {
      BKey *prev = b_track_key (track, i - 1);
      BKey *key = b_track_key (track, i);
      if (prev->turns != 0 || b_quat_dot (prev->value.q, key->value.q) >= 0)
        break;
      key->value.q = b_quat_negate (key->value.q);
      /* Tangents are derivatives of the stored components: they flip with them. */
      key->in_tangent = b_quat_negate (key->in_tangent);
      key->out_tangent = b_quat_negate (key->out_tangent);
    }
}

/* First index whose time is > t (n when none): the insertion point. */
static guint
upper_bound (const BTrack *track, double t)
{
  const double *times = (const double *) track->times->data;
  guint lo = 0, hi = track->times->len;

  while (lo < hi)
    {
      guint mid = lo + (hi - lo) / 2;
      if (times[mid] <= t)
        lo = mid + 1;
      else
        hi = mid;
    }
  return lo;
}

int
b_track_find_segment (const BTrack *track, double t)
{
  g_return_val_if_fail (track != NULL, -1);
  if (isnan (t))
    return -1;
  return (int) upper_bound (track, t) - 1;
}

int
b_track_find_key (const BTrack *track, double time, double tolerance)
{
  g_return_val_if_fail (track != NULL, -1);

  guint n = b_track_n_keys (track);
  guint up = isnan (time) ? 0 : upper_bound (track, time);
  int best = -1;
  double best_dt = tolerance;

  /* The nearest key is one of the two around the insertion point. */
  for (guint i = up > 0 ? up - 1 : 0; i < MIN (up + 1, n); i++)
    {
      double dt = fabs (b_track_time (track, i) - time);
      if (dt <= best_dt)
        {
          best = (int) i;
          best_dt = dt;
        }
    }
  return best;
}

guint
b_track_set_key (BTrack *track, double time, const BKey *key)
{
  g_return_val_if_fail (track != NULL, 0);
  g_return_val_if_fail (key != NULL, 0);

  BKey k = *key;
  guint index;
  int existing = b_track_find_key (track, time, SAME_TIME);

  if (track->kind == B_TRACK_ROTATION)
    k.value.q = b_quat_normalize (k.value.q);

  if (existing >= 0)
    {
      index = (guint) existing;
      *b_track_key (track, index) = k;
      /* The key keeps its time: moving it by a few nanoseconds would only reorder
       * rounding noise. */
    }
  else
    {
      index = upper_bound (track, time);
      g_array_insert_val (track->times, index, time);
      g_array_insert_val (track->keys, index, k);
    }

  realign_from (track, index);
  realign_from (track, index + 1);
  bump (track);
  return index;
}

void
b_track_remove_key (BTrack *track, guint index)
{
  g_return_if_fail (track != NULL);
  g_return_if_fail (index < b_track_n_keys (track));

  g_array_remove_index (track->times, index);
  g_array_remove_index (track->keys, index);
  /* The keys around the gap are now neighbours. */
  realign_from (track, index);
  bump (track);
}

gboolean
b_track_segment_arc (const BTrack *track, guint index, BVec3 *axis, double *angle)
{
  g_return_val_if_fail (track != NULL, FALSE);
  g_return_val_if_fail (track->kind == B_TRACK_ROTATION, FALSE);
  g_return_val_if_fail (index + 1 < b_track_n_keys (track), FALSE);

  const BKey *k0 = b_track_key (track, index);
  BQuat q0 = b_quat_normalize (k0->value.q);
  BQuat q1 = b_quat_normalize (b_track_key (track, index + 1)->value.q);
  /* The rotation taking q0 to q1, in the parent's frame. */
  BQuat d = b_quat_mul (q1, b_quat_conjugate (q0));
  if (d.w < 0)
    d = b_quat_negate (d);

  double s = sqrt (d.x * d.x + d.y * d.y + d.z * d.z);
  double theta = 2 * atan2 (s, d.w);
  BVec3 a = { 1, 0, 0 };
  gboolean ok = TRUE;

  if (theta >= B_KEY_EQUAL_ANGLE)
    a = b_vec3 (d.x / s, d.y / s, d.z / s);
  else if (k0->turns != 0 && b_vec3_length (k0->turn_axis) > 0)
    {
      a = b_vec3_normalize (k0->turn_axis);
      /* The keys are equal to rounding: the turns alone make the path. */
      theta = 0;
    }
  else if (s > 0 && k0->turns == 0)
    a = b_vec3 (d.x / s, d.y / s, d.z / s);
  else
    {
      theta = 0;
      ok = FALSE;
    }

  if (axis)
    *axis = a;
  if (angle)
    *angle = ok ? theta + 2 * G_PI * k0->turns : 0;
  return ok;
}

void
b_track_make_continuous (BTrack *track)
{
  g_return_if_fail (track != NULL);

  guint n = b_track_n_keys (track);
  /* Unconditionally: callers rebuild a track in place and end with this call. */
  bump (track);
  if (track->kind != B_TRACK_ROTATION)
    return;
  for (guint i = 1; i < n; i++)
    {
      BKey *prev = b_track_key (track, i - 1);
      BKey *key = b_track_key (track, i);
      if (prev->turns == 0 && b_quat_dot (prev->value.q, key->value.q) < 0)
        {
          key->value.q = b_quat_negate (key->value.q);
          key->in_tangent = b_quat_negate (key->in_tangent);
          key->out_tangent = b_quat_negate (key->out_tangent);
        }
    }
}

static gboolean
finite_n (const double *v, guint n)
{
  for (guint i = 0; i < n; i++)
    if (!isfinite (v[i]))
      return FALSE;
  return TRUE;
}

/* The shortest of %.15g, %.16g, %.17g that reads back as d: "0.1", not "0.10000000000000001",
 * so messages show the number the file had. */
static void
format_time (char buf[32], double d)
{
  static const char *const formats[] = { "%.15g", "%.16g", "%.17g" };

  for (guint i = 0; i < G_N_ELEMENTS (formats); i++)
    {
      g_ascii_formatd (buf, 32, formats[i], d);
      if (g_ascii_strtod (buf, NULL) == d)
        return;
    }
}

static gboolean key_fail (char **message, const BTrack *track, guint i, const char *format, ...)
    G_GNUC_PRINTF (4, 5);

static gboolean
key_fail (char **message, const BTrack *track, guint i, const char *format, ...)
{
  if (message)
    {
      va_list args;
      va_start (args, format);
      g_autofree char *what = g_strdup_vprintf (format, args);
      va_end (args);
      *message = g_strdup_printf ("%s key %u: %s", b_track_kind_name (track->kind), i, what);
    }
  return FALSE;
}

gboolean
b_track_validate (const BTrack *track, char **message)
{
  g_return_val_if_fail (track != NULL, FALSE);

  if (message)
    *message = NULL;
  if ((guint) track->kind >= B_TRACK_N_KINDS)
    {
      if (message)
        *message = g_strdup_printf ("track kind %d does not exist", (int) track->kind);
      return FALSE;
    }
  if (track->times->len != track->keys->len)
    {
      if (message)
        *message
            = g_strdup_printf ("%s track: %u times but %u keys", b_track_kind_name (track->kind),
                               track->times->len, track->keys->len);
      return FALSE;
    }

  gboolean rotation = track->kind == B_TRACK_ROTATION;
  guint n_values = rotation ? 4 : 3;
  guint n = b_track_n_keys (track);
  for (guint i = 0; i < n; i++)
    {
      double t = b_track_time (track, i);
      const BKey *key = b_track_key (track, i);

      if (!isfinite (t))
        return key_fail (message, track, i, "time %g is not finite", t);
      if (i > 0 && !(t > b_track_time (track, i - 1)))
        {
          char a[32], b[32];
          format_time (a, t);
          format_time (b, b_track_time (track, i - 1));
          return key_fail (message, track, i, "time %s is not after %s", a, b);
        }
      if (!finite_n (&key->value.q.x, n_values))
        return key_fail (message, track, i, "value is not finite");
      if (rotation && b_quat_dot (key->value.q, key->value.q) == 0)
        return key_fail (message, track, i, "quaternion has zero length");
      if (key->interp >= B_INTERP_N_MODES)
        return key_fail (message, track, i, "interpolation %u does not exist", key->interp);
      if (key->has_tangents
          && (!finite_n (&key->in_tangent.x, n_values)
              || !finite_n (&key->out_tangent.x, n_values)))
        return key_fail (message, track, i, "tangent is not finite");
      if (!rotation)
        continue;
      if (key->has_hint && !finite_n (key->hint.v, 3))
        return key_fail (message, track, i, "Euler hint is not finite");
      if (key->turns != 0)
        {
          if (key->turns > B_KEY_MAX_TURNS || key->turns < -B_KEY_MAX_TURNS)
            return key_fail (message, track, i, "%d turns is more than %d", (int) key->turns,
                             B_KEY_MAX_TURNS);
          if (!finite_n (&key->turn_axis.x, 3))
            return key_fail (message, track, i, "turn axis is not finite");
          /* Between equal keys the shortest path has no axis to turn about. */
          if (i + 1 < n && !b_track_segment_arc (track, i, NULL, NULL))
            return key_fail (message, track, i, "turns between equal keys need a turn axis");
        }
    }
  return TRUE;
}
