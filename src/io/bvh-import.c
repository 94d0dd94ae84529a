/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH import: one pass over the text in place, the hierarchy into joints (bvh-hierarchy.c),
 * then MOTION line by line straight into the clip's tracks or, converting to glTF, into the
 * glTF buffer (the hot path of batch conversion). */
#include "config.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>
#ifdef G_OS_UNIX
#include <sys/mman.h>
#endif

#include "bvh-private.h"
#include "bvh-scan.h"
#include "bvh.h"

#define DEG (G_PI / 180.0)

/* "Frames:" or "Frame Time:" (the colon may follow a blank), then a blank or the value. */
static gboolean
read_label (BBvhParser *P, const char *const *words, guint n_words, const char *label)
{
  for (guint i = 0; i < n_words; i++)
    if (!b_bvh_match_word (&P->s, words[i], i == 0))
      goto bad;
  if (b_bvh_match_word (&P->s, ":", FALSE))
    return TRUE;
bad:
  if (P->s.p == P->s.end)
    return b_bvh_fail (&P->s, P->s.p, B_IO_ERROR_PARSE, _ ("truncated MOTION: expected “%s”"),
                       label);
  g_autofree char *text = b_bvh_token_text (&P->s, P->s.p);
  return b_bvh_fail (&P->s, P->s.p, B_IO_ERROR_PARSE, _ ("expected “%s”, found “%s”"), label, text);
}

/* The value after a label, on the same line; the messages say what is missing, at the end
 * of the file or of the line. */
static const char *
value_on_line (BBvhParser *P, const char *truncated, const char *missing)
{
  gsize len;
  const char *tok = b_bvh_next_token_on_line (&P->s, &len);
  if (len == 0)
    {
      b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, "%s", P->s.p == P->s.end ? truncated : missing);
      return NULL;
    }
  P->s.p = tok;
  return tok;
}

/* Rotation axes, value indices and the display order, once the hierarchy is known. */
static guint
prepare_joints (BBvhParser *P, guint *n_tracks)
{
  guint value = 0;
  *n_tracks = 0;
  for (guint i = 0; i < P->joints->len; i++)
    {
      BBvhJoint *j = b_bvh_joint_at (P, i);
      guint n_rot = 0;
      for (guint a = 0; a < 3; a++)
        j->rot_value[a] = j->pos_value[a] = j->rot_axis[a] = -1;
      for (guint k = 0; k < j->n_channels; k++)
        {
          int c = j->channels[k];
          if (c >= B_BVH_CH_XROT)
            {
              j->rot_value[n_rot] = (int) (value + k);
              j->rot_axis[n_rot] = c - B_BVH_CH_XROT;
              n_rot++;
            }
          else
            j->pos_value[c] = (int) (value + k);
        }
      value += j->n_channels;
      j->order = B_EULER_XYZ;
      if (n_rot == 3)
        {
          /* Listed first is applied last: the letters reversed give our static order. */
          gboolean ok
              = b_euler_order_from_axes (j->rot_axis[2], j->rot_axis[1], j->rot_axis[0], &j->order);
          g_assert (ok);
          (*n_tracks)++;
        }
      else if (j->end_site && j->parent >= 0)
        j->order = b_bvh_joint_at (P, j->parent)->order;
      if (j->pos_value[0] >= 0)
        (*n_tracks)++;
      j->previous = b_quat_identity ();
    }
  return value;
}

static inline BQuat
axis_quat (int axis, double angle)
{
  double s = sin (0.5 * angle), c = cos (0.5 * angle);
  BQuat q = { 0, 0, 0, c };
  if (axis == 0)
    q.x = s;
  else if (axis == 1)
    q.y = s;
  else
    q.z = s;
  return q;
}

static inline BQuat
quat_mul (BQuat a, BQuat b)
{
  return (BQuat){
    a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
    a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
  };
}

/* Keys are written into the arrays in place; the last call here, which trims them to the
 * frames read, comes after every write, so its new serial is the final one. */
static void
grow_track (BTrack *track, guint size)
{
  g_array_set_size (track->times, size);
  g_array_set_size (track->keys, size);
  b_track_touch (track);
}

/* The joint's rotation in this frame, on the previous frame's side; a0..a2 the angles in
 * listed order (radians). */
static inline BQuat
frame_rotation (BBvhJoint *j, const double *values, double *a0, double *a1, double *a2)
{
  *a0 = values[j->rot_value[0]] * DEG;
  *a1 = values[j->rot_value[1]] * DEG;
  *a2 = values[j->rot_value[2]] * DEG;
  BQuat q = quat_mul (quat_mul (axis_quat (j->rot_axis[0], *a0), axis_quat (j->rot_axis[1], *a1)),
                      axis_quat (j->rot_axis[2], *a2));
  if (q.x * j->previous.x + q.y * j->previous.y + q.z * j->previous.z + q.w * j->previous.w < 0)
    q = (BQuat){ -q.x, -q.y, -q.z, -q.w };
  j->previous = q;
  return q;
}

/* One frame's values into key `frame` of every track (the arrays are already that long). */
static void
store_frame (BBvhParser *P, guint frame, double time, const double *values,
             const BKey *rot_template, const BKey *vec_template)
{
  for (guint i = 0; i < P->joints->len; i++)
    {
      BBvhJoint *j = b_bvh_joint_at (P, i);
      if (j->rotation)
        {
          double a0, a1, a2;
          BQuat q = frame_rotation (j, values, &a0, &a1, &a2);
          BKey *key = &g_array_index (j->rotation->keys, BKey, frame);
          *key = *rot_template;
          key->value.q = q;
          key->hint = (BEuler){ { a2, a1, a0 } };
          key->has_hint = TRUE;
          g_array_index (j->rotation->times, double, frame) = time;
        }
      if (j->translation)
        {
          BKey *key = &g_array_index (j->translation->keys, BKey, frame);
          *key = *vec_template;
          key->value.v = b_vec3 (j->offset.x + values[j->pos_value[0]],
                                 j->offset.y + values[j->pos_value[1]],
                                 j->offset.z + values[j->pos_value[2]]);
          g_array_index (j->translation->times, double, frame) = time;
        }
    }
}

/* b_quat_angle_between (a, b) < 0.9 pi: the glTF writer's test for a segment it may write as
 * LINEAR. Small angles are settled without atan2 (|v| < 6 |w| means an angle below
 * 2 atan (6) = 0.895 pi, far enough from the limit for any rounding); the rest ask the
 * writer's own function. */
static inline gboolean
linear_angle (BQuat a, BQuat b)
{
  BQuat r = quat_mul (b, (BQuat){ -a.x, -a.y, -a.z, a.w });
  if (r.x * r.x + r.y * r.y + r.z * r.z < 36 * r.w * r.w)
    return TRUE;
  return b_quat_angle_between (a, b) < G_PI * 0.9;
}

/* One frame into the glTF buffer, as gltf-export-anim.c writes a key of a track this importer
 * made: the rotation normalized in double, rounded to float32 and normalized again in float;
 * the position (offset plus channels) times the export scale, rounded to float32. Anything
 * that writer would do differently (a segment it would not write as LINEAR, a value it would
 * refuse) marks the conversion inexact. */
static void
store_frame_direct (BBvhParser *P, guint frame, const double *values)
{
  BBvhDirect *d = P->direct;
  if (frame >= d->capacity)
    {
      d->inexact = TRUE;
      return;
    }
  for (guint i = 0; i < P->joints->len; i++)
    {
      BBvhJoint *j = b_bvh_joint_at (P, i);
      if (j->rotation_out)
        {
          double a0, a1, a2;
          BQuat u = b_quat_normalize (frame_rotation (j, values, &a0, &a1, &a2));
          if (frame > 0 && !linear_angle (j->previous_unit, u))
            d->inexact = TRUE;
          j->previous_unit = u;
          float f[4] = { (float) u.x, (float) u.y, (float) u.z, (float) u.w };
          float len = sqrtf (f[0] * f[0] + f[1] * f[1] + f[2] * f[2] + f[3] * f[3]);
          if (!(len > 0) || !isfinite (len))
            d->inexact = TRUE;
          float *out = j->rotation_out + 4 * (gsize) frame;
          for (guint k = 0; k < 4; k++)
            out[k] = f[k] / len;
        }
      if (j->translation_out)
        {
          double v[3] = { j->offset.x + values[j->pos_value[0]],
                          j->offset.y + values[j->pos_value[1]],
                          j->offset.z + values[j->pos_value[2]] };
          float *out = j->translation_out + 3 * (gsize) frame;
          for (guint k = 0; k < 3; k++)
            {
              out[k] = (float) (v[k] * d->scale);
              if (!isfinite (v[k]) || !isfinite (out[k]))
                d->inexact = TRUE;
            }
        }
    }
}

/* Converting a mapped file, the pages of frames already read are given back as the read
 * moves on: the text is read once, and holding it all would double the peak memory (an
 * error message that later counts lines from the start reads them from the file again). */
static void
release_read (BBvhParser *P, const char *read_to)
{
#if defined(G_OS_UNIX) && defined(MADV_DONTNEED)
  BBvhDirect *d = P->direct;
  const gsize page = 4096, step = 4 << 20;
  guintptr from = ((guintptr) d->released + page - 1) & ~(guintptr) (page - 1);
  guintptr to = (guintptr) read_to & ~(guintptr) (page - 1);

  if (!d->mapped || to < from + step)
    return;
  madvise ((void *) from, to - from, MADV_DONTNEED);
  d->released = (const char *) to;
#endif
}

/* The buffer laid out as the glTF writer lays out a clip whose tracks share one time input:
 * the times, then each track's values in bone order, rotation before translation. */
static void
direct_layout (BBvhParser *P, guint reserve)
{
  BBvhDirect *d = P->direct;
  guint n = P->joints->len * B_TRACK_N_KINDS;
  gsize at = 4 * (gsize) reserve;

  d->capacity = reserve;
  d->offsets = g_new (gsize, MAX (n, 1));
  for (guint i = 0; i < n; i++)
    d->offsets[i] = G_MAXSIZE;
  for (guint i = 0; i < P->joints->len; i++)
    {
      BBvhJoint *j = b_bvh_joint_at (P, i);
      if (j->rot_value[2] >= 0)
        {
          d->offsets[i * B_TRACK_N_KINDS + B_TRACK_ROTATION] = at;
          at += 16 * (gsize) reserve;
        }
      if (j->pos_value[0] >= 0)
        {
          d->offsets[i * B_TRACK_N_KINDS + B_TRACK_TRANSLATION] = at;
          at += 12 * (gsize) reserve;
        }
    }
  d->bin = g_byte_array_sized_new (at);
  g_byte_array_set_size (d->bin, at);
  for (guint i = 0; i < P->joints->len; i++)
    {
      BBvhJoint *j = b_bvh_joint_at (P, i);
      gsize r = d->offsets[i * B_TRACK_N_KINDS + B_TRACK_ROTATION];
      gsize t = d->offsets[i * B_TRACK_N_KINDS + B_TRACK_TRANSLATION];
      j->rotation_out = r != G_MAXSIZE ? (float *) (d->bin->data + r) : NULL;
      j->translation_out = t != G_MAXSIZE ? (float *) (d->bin->data + t) : NULL;
    }
}

static char *
clip_name (const char *path)
{
  g_autofree char *base = g_path_get_basename (path);
  char *dot = strrchr (base, '.');
  if (dot && dot != base)
    *dot = '\0';
  if (base[0] == '\0' || strcmp (base, ".") == 0 || strcmp (base, G_DIR_SEPARATOR_S) == 0)
    return g_strdup ("clip");
  return g_utf8_make_valid (base, -1);
}

/* MOTION after its keyword: the header, then the frames into a new document. */
static BDocument *
read_motion (BBvhParser *P)
{
  static const char *const frames_words[] = { "Frames" };
  static const char *const time_words[] = { "Frame", "Time" };
  if (!read_label (P, frames_words, 1, "Frames:"))
    return NULL;
  const char *frames_at = value_on_line (P, _ ("truncated MOTION: expected the number of frames"),
                                         _ ("expected the number of frames"));
  if (!frames_at)
    return NULL;
  guint64 n_frames = 0;
  const char *p = frames_at;
  for (; p < P->s.end && (guint) (*p - '0') < 10; p++)
    if (n_frames <= G_MAXUINT32)
      n_frames = n_frames * 10 + (guint) (*p - '0');
  if (p == frames_at || (p < P->s.end && !b_bvh_is_space (*p)))
    {
      g_autofree char *text = b_bvh_token_text (&P->s, frames_at);
      b_bvh_fail (&P->s, frames_at, B_IO_ERROR_PARSE,
                  _ ("expected a whole number of frames, found “%s”"), text);
      return NULL;
    }
  P->s.p = p;

  guint n_tracks;
  guint n_values = prepare_joints (P, &n_tracks);
  if (n_tracks > 0 && n_frames > B_IO_MAX_KEYS_PER_TRACK)
    {
      b_bvh_fail (&P->s, frames_at, B_IO_ERROR_LIMIT, _ ("more than %u frames"),
                  B_IO_MAX_KEYS_PER_TRACK);
      return NULL;
    }
  if (n_frames * n_tracks > B_IO_MAX_TOTAL_KEYS)
    {
      b_bvh_fail (&P->s, frames_at, B_IO_ERROR_LIMIT,
                  _ ("%u frames of %u tracks are more than %u keys"), (guint) n_frames, n_tracks,
                  B_IO_MAX_TOTAL_KEYS);
      return NULL;
    }
  if (n_tracks == 0 && n_frames > G_MAXUINT32)
    n_frames = G_MAXUINT32;

  if (!read_label (P, time_words, 2, "Frame Time:"))
    return NULL;
  const char *time_at = value_on_line (P, _ ("truncated MOTION: expected the frame time"),
                                       _ ("expected the frame time"));
  if (!time_at)
    return NULL;
  p = time_at;
  double frame_time;
  if (!b_bvh_read_number (&P->s, &p, NULL, &frame_time))
    return NULL;
  P->s.p = p;
  if (frame_time == 0 && n_frames <= 1)
    frame_time = 1.0 / 30.0; /* one pose: the rate does not matter, 0 is common there */
  if (!(frame_time > 0))
    {
      b_bvh_fail (&P->s, time_at, B_IO_ERROR_INVALID, _ ("the frame time must be positive"));
      return NULL;
    }
  double key_rate = 1.0 / frame_time;
  double duration = n_frames >= 2 ? (double) (n_frames - 1) * frame_time : frame_time;
  if (!isfinite (key_rate) || !isfinite (duration))
    {
      b_bvh_fail (&P->s, time_at, B_IO_ERROR_INVALID, _ ("frame time out of range"));
      return NULL;
    }
  gsize len;
  const char *rest = b_bvh_next_token_on_line (&P->s, &len);
  if (len > 0)
    {
      g_autofree char *text = b_bvh_token_text (&P->s, rest);
      b_bvh_fail (&P->s, rest, B_IO_ERROR_PARSE, _ ("unexpected “%s” after the frame time"), text);
      return NULL;
    }

  /* Every frame line holds at least 2 bytes a value, so a small file cannot make us reserve
   * for a large Frames: count; the count is checked against the data at the end. */
  guint reserve = (guint) n_frames;
  if (n_values > 0)
    reserve = (guint) MIN (n_frames, (guint64) (P->s.end - P->s.p + 1) / (2 * n_values) + 1);

  g_autoptr (BDocument) doc = b_document_new ();
  for (guint i = 0; i < P->joints->len; i++)
    {
      BBvhJoint *j = b_bvh_joint_at (P, i);
      b_document_add_bone (doc, j->name, j->parent, j->offset, b_quat_identity (), j->order);
    }
  g_autofree char *name = clip_name (P->s.path);
  BClip *clip = b_clip_new (name, duration, key_rate, P->joints->len);
  b_document_add_clip (doc, clip);
  if (P->direct && (n_frames < 2 || n_tracks == 0))
    P->direct->inexact = TRUE; /* a padded or placeholder channel: not laid out here */
  else if (P->direct)
    direct_layout (P, reserve);
  for (guint i = 0; i < P->joints->len && !P->direct; i++)
    {
      BBvhJoint *j = b_bvh_joint_at (P, i);
      if (n_frames == 0)
        break;
      if (j->rot_value[2] >= 0)
        {
          j->rotation = b_track_new (B_TRACK_ROTATION);
          grow_track (j->rotation, reserve);
          b_clip_set_track (clip, i, B_TRACK_ROTATION, j->rotation);
        }
      if (j->pos_value[0] >= 0)
        {
          j->translation = b_track_new (B_TRACK_TRANSLATION);
          grow_track (j->translation, reserve);
          b_clip_set_track (clip, i, B_TRACK_TRANSLATION, j->translation);
        }
    }

  const BKey rot_template = b_key_rotation (b_quat_identity ());
  const BKey vec_template = b_key_vector (b_vec3 (0, 0, 0));
  g_autofree double *values = g_new (double, MAX (n_values, 1));
  guint frame = 0;
  p = P->s.p;
  const char *end = P->s.end;
  while (p < end)
    {
      const char *q = p;
      while (q < end && b_bvh_is_blank (*q))
        q++;
      if (q == end)
        break;
      if (*q == '\n')
        {
          p = q + 1;
          continue;
        }
      if (frame >= n_frames || n_values == 0)
        {
          guint line = b_bvh_line_of (&P->s, frames_at);
          b_bvh_fail (&P->s, q, B_IO_ERROR_INVALID,
                      _ ("more frames than “Frames: %u” (line %u) says"), (guint) n_frames, line);
          return NULL;
        }
      for (guint k = 0; k < n_values; k++)
        {
          while (q < end && b_bvh_is_blank (*q))
            q++;
          if (q == end || *q == '\n')
            {
              b_bvh_fail (&P->s, b_bvh_content_end (&P->s, q), B_IO_ERROR_PARSE,
                          ngettext ("frame %u has %u value, expected %u",
                                    "frame %u has %u values, expected %u", k),
                          frame + 1, k, n_values);
              return NULL;
            }
          /* The scanner inline; b_bvh_read_number (out of line) only to report a bad value. */
          const char *e = b_bvh_parse_number (q, end, &values[k]);
          if (G_LIKELY (e != NULL && (e == end || b_bvh_is_space (*e)) && isfinite (values[k])))
            q = e;
          else if (!b_bvh_read_number (&P->s, &q, NULL, &values[k]))
            return NULL;
        }
      while (q < end && b_bvh_is_blank (*q))
        q++;
      if (q < end && *q != '\n')
        {
          b_bvh_fail (&P->s, q, B_IO_ERROR_PARSE, _ ("frame %u has more than %u values"), frame + 1,
                      n_values);
          return NULL;
        }
      if (P->direct)
        {
          if (P->direct->offsets)
            store_frame_direct (P, frame, values);
          frame++;
          p = q < end ? q + 1 : q;
          release_read (P, p);
          continue;
        }
      if (frame >= reserve)
        {
          /* Not reached (see reserve), but cheap insurance against a wrong bound. */
          reserve = MIN ((guint) n_frames, MAX (reserve * 2, frame + 1));
          for (guint i = 0; i < P->joints->len; i++)
            {
              BBvhJoint *j = b_bvh_joint_at (P, i);
              if (j->rotation)
                grow_track (j->rotation, reserve);
              if (j->translation)
                grow_track (j->translation, reserve);
            }
        }
      store_frame (P, frame, frame * frame_time, values, &rot_template, &vec_template);
      frame++;
      p = q < end ? q + 1 : q;
    }
  if (frame < n_frames && n_values > 0)
    {
      guint line = b_bvh_line_of (&P->s, frames_at);
      b_bvh_fail (
          &P->s, end, B_IO_ERROR_INVALID,
          ngettext ("truncated MOTION: “Frames: %u” (line %u) but the data ends after %u frame",
                    "truncated MOTION: “Frames: %u” (line %u) but the data ends after %u frames",
                    frame),
          (guint) n_frames, line, frame);
      return NULL;
    }
  if (P->direct)
    P->direct->n_frames = frame;
  for (guint i = 0; i < P->joints->len; i++)
    {
      BBvhJoint *j = b_bvh_joint_at (P, i);
      if (j->rotation)
        grow_track (j->rotation, frame);
      if (j->translation)
        {
          grow_track (j->translation, frame);
          for (guint k = 0; k < frame; k++)
            {
              BVec3 v = b_track_key (j->translation, k)->value.v;
              if (!isfinite (v.x) || !isfinite (v.y) || !isfinite (v.z))
                {
                  b_bvh_fail (&P->s, j->where, B_IO_ERROR_INVALID,
                              _ ("“%s”: positions out of range"), j->name);
                  return NULL;
                }
            }
        }
    }
  return g_steal_pointer (&doc);
}

static void
joint_clear (gpointer data)
{
  g_free (((BBvhJoint *) data)->name);
}

static BDocument *load (const char *path, const char *data, gsize length, BBvhDirect *direct,
                        GError **error);

BDocument *
b_bvh_load_data (const char *path, const char *data, gsize length, GError **error)
{
  return load (path, data, length, NULL, error);
}

BDocument *
b_bvh_load_direct (const char *path, const char *data, gsize length, BBvhDirect *direct,
                   GError **error)
{
  g_return_val_if_fail (direct != NULL && direct->bin == NULL, NULL);
  return load (path, data, length, direct, error);
}

static BDocument *
load (const char *path, const char *data, gsize length, BBvhDirect *direct, GError **error)
{
  g_return_val_if_fail (path != NULL, NULL);
  g_return_val_if_fail (data != NULL || length == 0, NULL);
  g_return_val_if_fail (error == NULL || *error == NULL, NULL);
  BBvhParser P = { 0 };
  P.s.path = path;
  P.s.data = data ? data : "";
  P.s.p = P.s.data;
  P.s.end = P.s.data + length;
  P.s.error = error;
  P.direct = direct;
  if (length > B_IO_MAX_FILE_SIZE)
    {
      b_bvh_fail (&P.s, P.s.data, B_IO_ERROR_LIMIT, _ ("larger than %u bytes"), B_IO_MAX_FILE_SIZE);
      return NULL;
    }
  if (length >= 3 && memcmp (P.s.data, "\xEF\xBB\xBF", 3) == 0)
    P.s.p += 3;
  P.joints = g_array_new (FALSE, TRUE, sizeof (BBvhJoint));
  g_array_set_clear_func (P.joints, joint_clear);
  P.names = g_hash_table_new (g_str_hash, g_str_equal);
  P.suffixes = g_hash_table_new_full (g_str_hash, g_str_equal, g_free, NULL);
  BDocument *doc = NULL;
  if (b_bvh_read_hierarchy (&P))
    doc = read_motion (&P);
  g_hash_table_unref (P.names);
  g_hash_table_unref (P.suffixes);
  g_array_unref (P.joints);
  return doc;
}
