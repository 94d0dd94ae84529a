/* SPDX-License-Identifier: GPL-3.0-or-later */
/* glTF 2.0 export of clips: each track becomes one sampler whose glTF interpolation plays what
 * b_sample_clip plays, exactly where glTF can say it and baked to a tolerance elsewhere. */
#include "config.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "gltf-private.h"
#include "sample.h"

/* How one segment (key i to key i+1) is written. */
typedef enum
{
  SEG_STEP,   /* hold: the value, then the next value a float32 step before the next key */
  SEG_LINEAR, /* slerp/lerp: glTF LINEAR is shortest-path slerp and lerp */
  SEG_CUBIC,  /* a Hermite cubic: glTF CUBICSPLINE with its tangents */
  SEG_SPLIT,  /* a great-circle path longer than glTF's shortest one: cut into < 90 deg pieces */
  SEG_BAKE,   /* anything else: sampled at bake_fps, refined to the bake tolerance */
} SegKind;

typedef enum
{
  MODE_STEP,
  MODE_LINEAR,
  MODE_CUBIC,
} Mode;

static const char *const mode_names[] = { "STEP", "LINEAR", "CUBICSPLINE" };

typedef struct
{
  double t;
  double in_t[4], v[4], out_t[4];
  /* Written at the float32 just below the next key's time (the end of a hold); dropped when
   * no such float lies after the previous key. */
  gboolean before_next;
} OutKey;

typedef struct
{
  const BTrack *track;
  BEulerOrder order;
  double scale; /* multiplies translations */
  guint n;      /* 4 for rotations, 3 for vectors */
  double bake_fps;
  /* The segment of the last sample: the checks walk the track in order, so each lookup is
   * O(1) instead of a binary search (results are the same either way, sample.h). */
  guint *cursor;
} Ctx;

/* Exactness checks compare in double; anything represented exactly agrees to rounding. */
#define EXACT_TOLERANCE 1e-9

static void
get_value (const Ctx *c, double t, int key, double *v)
{
  if (c->n == 4)
    {
      BQuat q = key >= 0 ? b_quat_normalize (b_track_key (c->track, key)->value.q)
                         : b_sample_rotation (c->track, t, c->order, -1, c->cursor);
      v[0] = q.x, v[1] = q.y, v[2] = q.z, v[3] = q.w;
    }
  else
    {
      BVec3 p = key >= 0 ? b_track_key (c->track, key)->value.v
                         : b_sample_vector (c->track, t, -1, c->cursor);
      v[0] = p.x * c->scale, v[1] = p.y * c->scale, v[2] = p.z * c->scale;
    }
}

static void
sample (const Ctx *c, double t, double *v)
{
  get_value (c, t, -1, v);
}

static BQuat
to_quat (const double *v)
{
  return b_quat (v[0], v[1], v[2], v[3]);
}

/* For rotations the distance between q and the nearer of r, -r (about half the angle). */
static double
distance (const Ctx *c, const double *a, const double *b)
{
  double d = 0, e = 0;

  for (guint k = 0; k < c->n; k++)
    {
      d += (a[k] - b[k]) * (a[k] - b[k]);
      e += (a[k] + b[k]) * (a[k] + b[k]);
    }
  return sqrt (c->n == 4 ? MIN (d, e) : d);
}

static double
magnitude (const Ctx *c, const double *a)
{
  double m = 1;

  for (guint k = 0; k < c->n; k++)
    m = MAX (m, fabs (a[k]));
  return m;
}

/* What glTF LINEAR plays between a and b. */
static void
interp_linear (const Ctx *c, const double *a, const double *b, double s, double *out)
{
  if (c->n == 4)
    {
      BQuat q = b_quat_slerp (to_quat (a), to_quat (b), s);
      out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
    }
  else
    for (guint k = 0; k < 3; k++)
      out[k] = a[k] + (b[k] - a[k]) * s;
}

/* What glTF CUBICSPLINE plays (glTF 2.0, Appendix C); m0, m1 already multiplied by the
 * segment's duration. Rotations are normalized afterwards, as the spec demands. */
static void
interp_hermite (const Ctx *c, const double *p0, const double *m0, const double *p1,
                const double *m1, double s, double *out)
{
  double s2 = s * s, s3 = s2 * s;
  double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
         h11 = s3 - s2;

  for (guint k = 0; k < c->n; k++)
    out[k] = h00 * p0[k] + h10 * m0[k] + h01 * p1[k] + h11 * m1[k];
  if (c->n == 4)
    {
      BQuat q = b_quat_normalize (to_quat (out));
      out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
    }
}

static gboolean
check_linear (const Ctx *c, double ta, double tb, const double *a, const double *b)
{
  static const double probes[] = { 0.25, 0.5, 0.75 };

  for (guint p = 0; p < G_N_ELEMENTS (probes); p++)
    {
      double want[4], got[4];
      interp_linear (c, a, b, probes[p], want);
      sample (c, ta + (tb - ta) * probes[p], got);
      if (distance (c, want, got) > EXACT_TOLERANCE * magnitude (c, want))
        return FALSE;
    }
  return TRUE;
}

static gboolean
check_hermite (const Ctx *c, double ta, double tb, const double *p0, const double *m0,
               const double *p1, const double *m1)
{
  static const double probes[] = { 0.1, 0.25, 0.5, 0.75, 0.9 };

  for (guint p = 0; p < G_N_ELEMENTS (probes); p++)
    {
      double want[4], got[4];
      interp_hermite (c, p0, m0, p1, m1, probes[p], want);
      sample (c, ta + (tb - ta) * probes[p], got);
      if (distance (c, want, got) > EXACT_TOLERANCE * magnitude (c, want))
        return FALSE;
    }
  return TRUE;
}

/* A vector segment that is a cubic in time: recover its end derivatives (per segment) from
 * two inner samples, so the tangents are those b_sample_vector really uses (Catmull-Rom or
 * explicit), then confirm at other times. */
static gboolean
fit_cubic (const Ctx *c, double ta, double tb, const double *p0, const double *p1, double *m0,
           double *m1)
{
  const double sa = 1.0 / 3, sb = 2.0 / 3;
  double ra[3], rb[3];
  double a10 = sa * sa * sa - 2 * sa * sa + sa, a11 = sa * sa * sa - sa * sa;
  double b10 = sb * sb * sb - 2 * sb * sb + sb, b11 = sb * sb * sb - sb * sb;
  double det = a10 * b11 - a11 * b10;

  sample (c, ta + (tb - ta) * sa, ra);
  sample (c, ta + (tb - ta) * sb, rb);
  for (guint k = 0; k < 3; k++)
    {
      double ya = ra[k] - (2 * sa * sa * sa - 3 * sa * sa + 1) * p0[k]
                  - (-2 * sa * sa * sa + 3 * sa * sa) * p1[k];
      double yb = rb[k] - (2 * sb * sb * sb - 3 * sb * sb + 1) * p0[k]
                  - (-2 * sb * sb * sb + 3 * sb * sb) * p1[k];
      m0[k] = (ya * b11 - a11 * yb) / det;
      m1[k] = (a10 * yb - ya * b10) / det;
    }
  return check_hermite (c, ta, tb, p0, m0, p1, m1);
}

/* Cuts a multi-turn (or near half-turn) slerp into pieces glTF's shortest path plays the same
 * way; n_pieces 0 when the path is not a constant-speed great circle after all. */
static guint
split_pieces (const Ctx *c, guint i, double ta, double tb)
{
  const BKey *key = b_track_key (c->track, i);
  double a[4], b[4];
  double bound;
  guint n;

  get_value (c, ta, (int) i, a);
  get_value (c, tb, (int) i + 1, b);
  bound = b_quat_angle_between (to_quat (a), to_quat (b)) + 2 * G_PI * ABS (key->turns);
  n = MAX (2, (guint) ceil (bound / (G_PI / 2)));
  for (guint k = 0; k < n; k++)
    {
      double p[4], q[4], mid[4], want[4];
      double t0 = ta + (tb - ta) * k / n, t1 = ta + (tb - ta) * (k + 1) / n;
      if (k == 0)
        memcpy (p, a, sizeof p);
      else
        sample (c, t0, p);
      if (k + 1 == n)
        memcpy (q, b, sizeof q);
      else
        sample (c, t1, q);
      if (b_quat_angle_between (to_quat (p), to_quat (q)) >= G_PI * 0.6)
        return 0;
      sample (c, (t0 + t1) / 2, mid);
      interp_linear (c, p, q, 0.5, want);
      if (distance (c, mid, want) > EXACT_TOLERANCE)
        return 0;
    }
  return n;
}

static SegKind
classify (const Ctx *c, guint i, double *m0, double *m1)
{
  const BKey *key = b_track_key (c->track, i), *next = b_track_key (c->track, i + 1);
  double ta = b_track_time (c->track, i), tb = b_track_time (c->track, i + 1);
  double a[4], b[4];

  get_value (c, ta, (int) i, a);
  get_value (c, tb, (int) i + 1, b);
  if (key->interp == B_INTERP_HOLD)
    {
      double mid[4];
      sample (c, (ta + tb) / 2, mid);
      return distance (c, a, mid) <= EXACT_TOLERANCE * magnitude (c, a) ? SEG_STEP : SEG_BAKE;
    }
  if (c->n == 4)
    {
      if (key->interp == B_INTERP_SLERP)
        {
          if (key->turns == 0 && b_quat_angle_between (to_quat (a), to_quat (b)) < G_PI * 0.9
              && check_linear (c, ta, tb, a, b))
            return SEG_LINEAR;
          return split_pieces (c, i, ta, tb) > 0 ? SEG_SPLIT : SEG_BAKE;
        }
      if (key->interp == B_INTERP_CUBIC && key->has_tangents)
        {
          /* A next key without tangents ends the segment with a zero slope (sample.c). */
          BQuat zero = { 0, 0, 0, 0 };
          const BQuat *o = &key->out_tangent, *in = next->has_tangents ? &next->in_tangent : &zero;
          double dt = tb - ta;
          m0[0] = o->x * dt, m0[1] = o->y * dt, m0[2] = o->z * dt, m0[3] = o->w * dt;
          m1[0] = in->x * dt, m1[1] = in->y * dt, m1[2] = in->z * dt, m1[3] = in->w * dt;
          /* Raw values: glTF's Hermite does not flip hemispheres, and neither may we. */
          a[0] = key->value.q.x, a[1] = key->value.q.y, a[2] = key->value.q.z,
          a[3] = key->value.q.w;
          b[0] = next->value.q.x, b[1] = next->value.q.y, b[2] = next->value.q.z,
          b[3] = next->value.q.w;
          if (check_hermite (c, ta, tb, a, m0, b, m1))
            return SEG_CUBIC;
        }
      return SEG_BAKE;
    }
  if (check_linear (c, ta, tb, a, b))
    return SEG_LINEAR;
  if (fit_cubic (c, ta, tb, a, b, m0, m1))
    return SEG_CUBIC;
  return SEG_BAKE;
}

static OutKey *
push (GArray *out, double t, const double *v, guint n)
{
  OutKey k = { .t = t };

  memcpy (k.v, v, n * sizeof (double));
  g_array_append_val (out, k);
  return &g_array_index (out, OutKey, out->len - 1);
}

/* Inner sample times of a baked part, by halving wherever the chord strays from the curve. */
static void
bake_refine (const Ctx *c, double ta, const double *a, double tb, const double *b, guint depth,
             GArray *out)
{
  double tm = (ta + tb) / 2, mid[4], chord[4];
  gboolean split;

  sample (c, tm, mid);
  interp_linear (c, a, b, 0.5, chord);
  if (c->n == 4)
    split = b_quat_angle_between (to_quat (mid), to_quat (chord)) > B_GLTF_BAKE_ANGLE_TOLERANCE
            || b_quat_angle_between (to_quat (a), to_quat (b)) > G_PI / 2;
  else
    split = distance (c, mid, chord)
            > B_GLTF_BAKE_VECTOR_TOLERANCE * MAX (magnitude (c, a), magnitude (c, b));
  if (!split || depth >= 10 || tb - ta < 1e-5 || out->len > B_IO_MAX_KEYS_PER_TRACK)
    return;
  bake_refine (c, ta, a, tm, mid, depth + 1, out);
  push (out, tm, mid, c->n);
  bake_refine (c, tm, mid, tb, b, depth + 1, out);
}

/* Pushes the inner samples of [ta, tb] and then b at tb. */
static void
bake (const Ctx *c, double ta, const double *a, double tb, const double *b, GArray *out)
{
  /* Past the key limit write_sampler refuses the track: stop sampling there. */
  double pieces = ceil ((tb - ta) * c->bake_fps - 1e-6);
  guint n = (guint) CLAMP (pieces, 1, B_IO_MAX_KEYS_PER_TRACK + 1.0);
  double prev[4], prev_t = ta;

  memcpy (prev, a, sizeof prev);
  for (guint k = 1; k <= n; k++)
    {
      if (out->len > B_IO_MAX_KEYS_PER_TRACK && k < n)
        k = n;
      double t = k == n ? tb : ta + (tb - ta) * k / n, v[4];
      if (k == n)
        memcpy (v, b, sizeof v);
      else
        sample (c, t, v);
      bake_refine (c, prev_t, prev, t, v, 0, out);
      push (out, t, v, c->n);
      memcpy (prev, v, sizeof prev);
      prev_t = t;
    }
}

/* In a CUBICSPLINE sampler the pieces of a part written as straight lines (baked vector
 * samples) get chord tangents, which make each Hermite piece that straight line. */
static void
chord_tangents (GArray *out, guint from, guint n)
{
  for (guint k = from; k + 1 < out->len; k++)
    {
      OutKey *p = &g_array_index (out, OutKey, k), *q = &g_array_index (out, OutKey, k + 1);
      for (guint j = 0; j < n; j++)
        p->out_t[j] = q->in_t[j] = (q->v[j] - p->v[j]) / (q->t - p->t);
    }
}

static Mode
convert_track (const Ctx *c, GArray *out)
{
  guint n_keys = b_track_n_keys (c->track);
  g_autofree SegKind *kinds = g_new (SegKind, MAX (n_keys, 1));
  g_autofree double *tangents = g_new0 (double, 8 * (gsize) MAX (n_keys, 1));
  gboolean all_step = TRUE, any_cubic = FALSE, cubic_ok = TRUE;
  Mode mode;
  double v[4];

  for (guint i = 0; i + 1 < n_keys; i++)
    {
      kinds[i] = classify (c, i, tangents + 8 * i, tangents + 8 * i + 4);
      all_step &= kinds[i] == SEG_STEP;
      any_cubic |= kinds[i] == SEG_CUBIC;
      /* A rotation CUBICSPLINE sampler can only hold cubic and constant parts exactly. */
      if (c->n == 4 && kinds[i] != SEG_CUBIC && kinds[i] != SEG_STEP)
        cubic_ok = FALSE;
    }
  mode = all_step ? MODE_STEP : any_cubic && cubic_ok ? MODE_CUBIC : MODE_LINEAR;
  /* Only rotations get here with cubic parts: a LINEAR sampler bakes them. */
  for (guint i = 0; mode == MODE_LINEAR && i + 1 < n_keys; i++)
    if (kinds[i] == SEG_CUBIC)
      kinds[i] = SEG_BAKE;

  get_value (c, b_track_time (c->track, 0), 0, v);
  if (mode == MODE_CUBIC && c->n == 4)
    {
      const BQuat *q = &b_track_key (c->track, 0)->value.q;
      v[0] = q->x, v[1] = q->y, v[2] = q->z, v[3] = q->w;
    }
  push (out, b_track_time (c->track, 0), v, c->n);
  for (guint i = 0; i + 1 < n_keys; i++)
    {
      double ta = b_track_time (c->track, i), tb = b_track_time (c->track, i + 1);
      double a[4], b[4];
      guint first = out->len - 1;
      OutKey *k;

      memcpy (a, g_array_index (out, OutKey, out->len - 1).v, sizeof a);
      get_value (c, tb, (int) i + 1, b);
      if (mode == MODE_CUBIC && c->n == 4)
        {
          const BQuat *q = &b_track_key (c->track, i + 1)->value.q;
          b[0] = q->x, b[1] = q->y, b[2] = q->z, b[3] = q->w;
        }
      switch (kinds[i])
        {
        case SEG_STEP:
          if (mode != MODE_STEP)
            push (out, tb, a, c->n)->before_next = TRUE;
          push (out, tb, b, c->n);
          break;
        case SEG_LINEAR:
          push (out, tb, b, c->n);
          if (mode == MODE_CUBIC)
            chord_tangents (out, first, c->n);
          break;
        case SEG_CUBIC:
          k = &g_array_index (out, OutKey, out->len - 1);
          for (guint j = 0; j < c->n; j++)
            k->out_t[j] = tangents[8 * i + j] / (tb - ta);
          k = push (out, tb, b, c->n);
          for (guint j = 0; j < c->n; j++)
            k->in_t[j] = tangents[8 * i + 4 + j] / (tb - ta);
          break;
        case SEG_SPLIT:
          {
            guint n = split_pieces (c, i, ta, tb);
            for (guint p = 1; p < n; p++)
              {
                double t = ta + (tb - ta) * p / n, s[4];
                sample (c, t, s);
                push (out, t, s, c->n);
              }
            push (out, tb, b, c->n);
          }
          break;
        case SEG_BAKE:
          bake (c, ta, a, tb, b, out);
          if (mode == MODE_CUBIC)
            chord_tangents (out, first, c->n);
          break;
        }
    }
  return mode;
}

static float
round_down (double t)
{
  float f = (float) t;
  return (double) f > t ? nextafterf (f, -INFINITY) : f;
}

static void
add_sampler (cJSON *samplers, int input, Mode mode, int output)
{
  cJSON *s = cJSON_CreateObject ();

  cJSON_AddNumberToObject (s, "input", input);
  cJSON_AddStringToObject (s, "interpolation", mode_names[mode]);
  cJSON_AddNumberToObject (s, "output", output);
  cJSON_AddItemToArray (samplers, s);
}

/* Float32 times strictly increasing, float32 rotations unit; writes the sampler. */
static gboolean
write_sampler (BGltfWriter *w, GHashTable *inputs, GArray *out, Mode mode, guint n,
               cJSON *samplers, GError **error)
{
  g_autoptr (GArray) times = g_array_new (FALSE, FALSE, sizeof (double));
  g_autoptr (GArray) values = g_array_new (FALSE, FALSE, sizeof (double));
  g_autoptr (GBytes) key = NULL;
  int input, output;
  float prev = -INFINITY;

  for (guint i = 0; i < out->len; i++)
    {
      const OutKey *k = &g_array_index (out, OutKey, i);
      /* A value that starts with a jump is written at or before its time, never after, so
       * that sampling at the key's own time already gives the new value. */
      gboolean jump
        = mode == MODE_STEP || (i > 0 && g_array_index (out, OutKey, i - 1).before_next);
      float t = jump ? round_down (k->t) : (float) k->t;
      const double *parts[3] = { k->in_t, k->v, k->out_t };

      if (k->before_next)
        {
          t = nextafterf (round_down (g_array_index (out, OutKey, i + 1).t), -INFINITY);
          if (!(t > prev))
            continue;
        }
      else if (!(t > prev))
        t = nextafterf (prev, INFINITY);
      if (!isfinite (t))
        {
          g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID,
                       _("%s: key time %g cannot be written"), w->what, k->t);
          return FALSE;
        }
      prev = t;
      g_array_append_val (times, (double) { t });
      for (guint p = mode == MODE_CUBIC ? 0 : 1; p < (mode == MODE_CUBIC ? 3u : 2u); p++)
        {
          double d[4];
          memcpy (d, parts[p], sizeof d);
          if (n == 4 && p == 1)
            {
              float f[4], len;
              for (guint j = 0; j < 4; j++)
                f[j] = (float) d[j];
              len = sqrtf (f[0] * f[0] + f[1] * f[1] + f[2] * f[2] + f[3] * f[3]);
              if (!(len > 0) || !isfinite (len))
                {
                  g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID,
                               _("%s: rotation at %g s is not a finite unit quaternion"),
                               w->what, k->t);
                  return FALSE;
                }
              for (guint j = 0; j < 4; j++)
                d[j] = f[j] / len;
            }
          g_array_append_vals (values, d, n);
        }
    }
  if (times->len > B_IO_MAX_KEYS_PER_TRACK)
    {
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT,
                   _("%s: %u keys after baking exceed the limit of %u"), w->what, times->len,
                   B_IO_MAX_KEYS_PER_TRACK);
      return FALSE;
    }

  /* Tracks keyed at the same times (every BVH track) share one input accessor. */
  {
    g_autofree float *f = g_new (float, times->len);
    for (guint i = 0; i < times->len; i++)
      f[i] = (float) g_array_index (times, double, i);
    key = g_bytes_new (f, sizeof (float) * times->len);
  }
  if (g_hash_table_contains (inputs, key))
    input = GPOINTER_TO_INT (g_hash_table_lookup (inputs, key));
  else
    {
      input = b_gltf_writer_add_floats (w, (double *) times->data, times->len, 1, 0, error);
      if (input < 0)
        return FALSE;
      g_hash_table_insert (inputs, g_bytes_ref (key), GINT_TO_POINTER (input));
    }
  output = b_gltf_writer_add_floats (w, (double *) values->data, values->len / n, n, 0, error);
  if (output < 0)
    return FALSE;
  add_sampler (samplers, input, mode, output);
  return TRUE;
}

/* The clamped value after a channel's last key, held to the clip's end, so that glTF players
 * (which take the animation's length from its keys) play the whole duration. */
static void
pad_to_duration (GArray *out, Mode mode, guint n, double duration)
{
  OutKey *last = &g_array_index (out, OutKey, out->len - 1);
  double v[4];

  if (!((float) duration > (float) last->t))
    return;
  memcpy (v, last->v, sizeof v);
  if (mode == MODE_CUBIC)
    memset (last->out_t, 0, sizeof last->out_t);
  push (out, duration, v, n);
}

static const char *const paths[] = { "rotation", "translation", "scale" };

/* The clip's animation object with its name and extras; its channels and samplers arrays. */
static void
begin_animation (BGltfWriter *w, const BClip *clip, cJSON **channels, cJSON **samplers)
{
  cJSON *anim = cJSON_CreateObject ();

  cJSON_AddItemToArray (cJSON_GetObjectItem (w->root, "animations"), anim);
  cJSON_AddStringToObject (anim, "name", clip->name);
  {
    /* What glTF has no field for, for Broome reading its own files back. */
    cJSON *extras = cJSON_AddObjectToObject (cJSON_AddObjectToObject (anim, "extras"), "broome");
    if (isfinite (clip->key_rate))
      cJSON_AddItemToObject (extras, "keyRate", b_gltf_exact_number (clip->key_rate));
    cJSON_AddBoolToObject (extras, "loop", clip->loop);
  }
  *channels = cJSON_AddArrayToObject (anim, "channels");
  *samplers = cJSON_AddArrayToObject (anim, "samplers");
}

/* The channel of the last sampler, animating path kind of node bone. */
static void
add_channel (cJSON *channels, cJSON *samplers, guint bone, int kind)
{
  cJSON *ch = cJSON_CreateObject (), *target;

  cJSON_AddNumberToObject (ch, "sampler", cJSON_GetArraySize (samplers) - 1);
  target = cJSON_AddObjectToObject (ch, "target");
  cJSON_AddNumberToObject (target, "node", bone);
  cJSON_AddStringToObject (target, "path", paths[kind]);
  cJSON_AddItemToArray (channels, ch);
}

static gboolean
export_clip (BGltfWriter *w, const BDocument *doc, const BClip *clip,
             const BExportOptions *options, guint *done, guint total, GError **error)
{
  const BSkeleton *skeleton = doc->skeleton;
  g_autoptr (GHashTable) inputs
    = g_hash_table_new_full (g_bytes_hash, g_bytes_equal, (GDestroyNotify) g_bytes_unref, NULL);
  cJSON *channels, *samplers;
  gboolean padded = FALSE;
  double scale = options->scale != 0 ? options->scale : 1;

  begin_animation (w, clip, &channels, &samplers);

  for (guint bone = 0; bone < b_skeleton_n_bones (skeleton); bone++)
    for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
      {
        const BTrack *track = b_clip_track (clip, bone, kind);
        g_autoptr (GArray) out = g_array_new (FALSE, TRUE, sizeof (OutKey));
        g_autofree char *what = NULL;
        guint cursor = 0;
        Ctx c = { track, b_skeleton_bone (skeleton, bone)->order,
                  kind == B_TRACK_TRANSLATION ? scale : 1, kind == B_TRACK_ROTATION ? 4 : 3,
                  options->bake_fps > 0 ? options->bake_fps : 30, &cursor };
        Mode mode;

        if (options->cancellable != NULL && g_cancellable_is_cancelled (options->cancellable))
          {
            g_set_error_literal (error, B_IO_ERROR, B_IO_ERROR_CANCELLED, _("Export cancelled"));
            return FALSE;
          }
        if (options->progress != NULL)
          options->progress ((double) (*done)++ / MAX (total, 1), options->progress_data);
        if (b_track_n_keys (track) == 0)
          continue;
        what = g_strdup_printf (_("clip “%s”, bone “%s”, %s"), clip->name,
                                b_skeleton_bone (skeleton, bone)->name, paths[kind]);
        w->what = what;
        if (!(b_track_time (track, 0) >= 0))
          {
            g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID,
                         _("%s: key time %g is before 0, which glTF cannot store"), what,
                         b_track_time (track, 0));
            return FALSE;
          }
        mode = convert_track (&c, out);
        if (!padded)
          pad_to_duration (out, mode, c.n, clip->duration);
        padded = TRUE;
        if (!write_sampler (w, inputs, out, mode, c.n, samplers, error))
          return FALSE;
        add_channel (channels, samplers, bone, kind);
      }

  if (cJSON_GetArraySize (channels) == 0)
    {
      /* glTF animations need a channel: hold the first bone's rest rotation for the clip. */
      g_autoptr (GArray) out = g_array_new (FALSE, TRUE, sizeof (OutKey));
      g_autofree char *what = g_strdup_printf (_("clip “%s”"), clip->name);
      BQuat q = b_quat_normalize (b_skeleton_bone (skeleton, 0)->rest_rotation);
      double v[4] = { q.x, q.y, q.z, q.w };
      cJSON *ch = cJSON_CreateObject (), *target;

      w->what = what;
      push (out, 0, v, 4);
      pad_to_duration (out, MODE_STEP, 4, clip->duration);
      if (!write_sampler (w, inputs, out, MODE_STEP, 4, samplers, error))
        {
          cJSON_Delete (ch);
          return FALSE;
        }
      cJSON_AddNumberToObject (ch, "sampler", 0);
      target = cJSON_AddObjectToObject (ch, "target");
      cJSON_AddNumberToObject (target, "node", 0);
      cJSON_AddStringToObject (target, "path", "rotation");
      cJSON_AddItemToArray (channels, ch);
    }
  w->what = NULL;
  return TRUE;
}

gboolean
b_gltf_export_animations (BGltfWriter *w, const BDocument *doc, const BExportOptions *options,
                          GError **error)
{
  guint n_bones = b_skeleton_n_bones (doc->skeleton);
  guint done = 0, total = 0;
  int only = -1;

  if (options->clip != NULL)
    {
      only = b_document_find_clip (doc, options->clip);
      if (only < 0)
        {
          g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID, _("no clip named “%s”"),
                       options->clip);
          return FALSE;
        }
    }
  if (!isfinite (options->bake_fps))
    {
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID, _("bake rate %g is not finite"),
                   options->bake_fps);
      return FALSE;
    }
  /* Without nodes there is nothing a channel could target. */
  if (n_bones == 0 || b_document_n_clips (doc) == 0)
    return TRUE;
  total = n_bones * B_TRACK_N_KINDS * (only >= 0 ? 1 : b_document_n_clips (doc));
  cJSON_AddArrayToObject (w->root, "animations");
  for (guint i = 0; i < b_document_n_clips (doc); i++)
    if ((only < 0 || (guint) only == i)
        && !export_clip (w, doc, b_document_clip (doc, i), options, &done, total, error))
      return FALSE;
  if (options->progress != NULL)
    options->progress (1.0, options->progress_data);
  return TRUE;
}

gboolean
b_gltf_export_direct_animation (BGltfWriter *w, const BDocument *doc, const BGltfDirect *direct,
                                GError **error)
{
  const BClip *clip = b_document_clip (doc, 0);
  cJSON *channels, *samplers;
  int input = -1;

  g_return_val_if_fail (b_document_n_clips (doc) == 1 && direct->n_keys >= 2, FALSE);

  cJSON_AddArrayToObject (w->root, "animations");
  begin_animation (w, clip, &channels, &samplers);
  w->what = clip->name;
  for (guint bone = 0; bone < b_skeleton_n_bones (doc->skeleton); bone++)
    for (int kind = 0; kind < B_TRACK_N_KINDS; kind++)
      {
        gsize offset = direct->offsets[bone * B_TRACK_N_KINDS + kind];
        int output;

        if (offset == G_MAXSIZE)
          continue;
        g_return_val_if_fail (kind != B_TRACK_SCALE, FALSE);
        /* As write_sampler: the first track's times become the input every other shares. */
        if (input < 0
            && (input = b_gltf_writer_add_floats_at (w, direct->times_offset, direct->n_keys, 1,
                                                     0, error))
                   < 0)
          return FALSE;
        output = b_gltf_writer_add_floats_at (w, offset, direct->n_keys,
                                              kind == B_TRACK_ROTATION ? 4 : 3, 0, error);
        if (output < 0)
          return FALSE;
        add_sampler (samplers, input, MODE_LINEAR, output);
        add_channel (channels, samplers, bone, kind);
      }
  w->what = NULL;
  g_return_val_if_fail (input >= 0, FALSE);
  return TRUE;
}
