/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH export: the skeleton as a ROOT / JOINT / End Site tree, then every frame sampled as it
 * plays (b_sample_clip) and decomposed into Euler channels that stay continuous. */
#include "config.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "bvh.h"
#include "sample.h"

#define RAD_TO_DEG (180.0 / G_PI)

gboolean
b_bvh_order_from_channels (const char *letters, BEulerOrder *order)
{
  g_return_val_if_fail (order != NULL, FALSE);
  if (letters == NULL || strlen (letters) != 3)
    return FALSE;
  int axis[3];
  for (guint k = 0; k < 3; k++)
    {
      char c = g_ascii_toupper (letters[k]);
      if (c < 'X' || c > 'Z')
        return FALSE;
      axis[k] = c - 'X';
    }
  if (axis[0] == axis[2])
    return FALSE;
  /* Listed first is applied last. */
  return b_euler_order_from_axes (axis[2], axis[1], axis[0], order);
}

gboolean
b_bvh_channel_order (BEulerOrder order, gboolean strict, BEulerOrder *out)
{
  g_return_val_if_fail (out != NULL, FALSE);
  if (!b_euler_order_is_valid (order))
    return FALSE;
  if (b_euler_order_is_proper (order))
    {
      if (strict)
        return FALSE;
      *out = B_EULER_YXZ;
      return TRUE;
    }
  int a0 = b_euler_order_axis (order, 0), a1 = b_euler_order_axis (order, 1),
      a2 = b_euler_order_axis (order, 2);
  /* A rotating order applies its last letter first: rXYZ = Rx Ry Rz is static ZYX. */
  if (b_euler_order_is_rotating (order))
    return b_euler_order_from_axes (a2, a1, a0, out);
  return b_euler_order_from_axes (a0, a1, a2, out);
}

typedef struct
{
  guint bone;
  guint depth;
  gboolean end_site;
  gboolean positions; /* 6 channels rather than 3 */
  BEulerOrder order;  /* static Tait-Bryan: what the CHANNELS line says */
  BEuler previous;    /* last frame's triple, for continuity */
} Node;

/* Names stay on one line and out of the grammar's way: the importer takes the trimmed rest
 * of the line, so only control characters and braces need replacing. */
static char *
clean_name (const char *name, guint bone)
{
  char *s = g_strdup (name ? name : "");
  for (char *c = s; *c; c++)
    if ((guchar) *c < 0x20 || *c == 0x7f || *c == '{' || *c == '}')
      *c = '_';
  g_strstrip (s);
  if (*s == '\0')
    {
      g_free (s);
      s = g_strdup_printf ("bone%u", bone);
    }
  return s;
}

/* %.15g: within 1e-15 relative of the value (far inside the 1e-9 round trip) and short for
 * the numbers a mocap file holds; -0 and rounding dust print as 0. */
static void
append_number (GString *out, double v)
{
  if (fabs (v) < 5e-13)
    v = 0;
  char buffer[G_ASCII_DTOSTR_BUF_SIZE];
  g_ascii_formatd (buffer, sizeof buffer, "%.15g", v);
  g_string_append (out, buffer);
}

/* The shortest decimal d with 1 / d == rate, so the re-imported key rate is the same double;
 * *value is what d reads back as. */
static char *
frame_time_text (double rate, double *value)
{
  for (int precision = 1; precision <= 17; precision++)
    {
      char buffer[G_ASCII_DTOSTR_BUF_SIZE];
      char format[8];
      g_snprintf (format, sizeof format, "%%.%dg", precision);
      g_ascii_formatd (buffer, sizeof buffer, format, 1.0 / rate);
      double d = g_ascii_strtod (buffer, NULL);
      if (1.0 / d == rate || precision == 17)
        {
          *value = d;
          return g_strdup (buffer);
        }
    }
  g_assert_not_reached ();
}

static gboolean
track_empty (const BClip *clip, guint bone, BTrackKind kind)
{
  return b_track_n_keys (b_clip_track (clip, bone, kind)) == 0;
}

/* Depth-first, roots and children in index order: the order of the hierarchy and of every
 * frame's values. */
static GArray *
build_nodes (const BSkeleton *skeleton, const BClip *clip, int forced_order)
{
  guint n = b_skeleton_n_bones (skeleton);
  GArray *nodes = g_array_sized_new (FALSE, TRUE, sizeof (Node), n);
  g_autofree guint *children = g_new (guint, n);
  g_autoptr (GArray) stack = g_array_new (FALSE, FALSE, sizeof (Node));
  guint n_roots = b_skeleton_children (skeleton, -1, children, n);
  for (guint i = n_roots; i-- > 0;)
    {
      Node root = { .bone = children[i], .depth = 0 };
      g_array_append_val (stack, root);
    }
  while (stack->len > 0)
    {
      Node node = g_array_index (stack, Node, stack->len - 1);
      g_array_set_size (stack, stack->len - 1);
      const BBone *bone = b_skeleton_bone (skeleton, node.bone);
      guint n_children = b_skeleton_children (skeleton, (int) node.bone, children, n);
      gboolean no_keys = track_empty (clip, node.bone, B_TRACK_ROTATION)
                         && track_empty (clip, node.bone, B_TRACK_TRANSLATION);
      node.end_site = bone->parent >= 0 && n_children == 0 && no_keys;
      node.positions = bone->parent < 0 || !track_empty (clip, node.bone, B_TRACK_TRANSLATION);
      if (forced_order >= 0)
        node.order = (BEulerOrder) forced_order;
      else if (!b_bvh_channel_order (bone->order, FALSE, &node.order))
        node.order = B_EULER_YXZ;
      g_array_append_val (nodes, node);
      for (guint i = n_children; i-- > 0;)
        {
          Node child = { .bone = children[i], .depth = node.depth + 1 };
          g_array_append_val (stack, child);
        }
    }
  return nodes;
}

static gboolean
finite_vec3 (BVec3 v)
{
  return isfinite (v.x) && isfinite (v.y) && isfinite (v.z);
}

static void
indent (GString *out, guint depth)
{
  for (guint i = 0; i < depth; i++)
    g_string_append_c (out, '\t');
}

static void
append_offset (GString *out, guint depth, BVec3 v, double scale)
{
  indent (out, depth);
  g_string_append (out, "OFFSET ");
  append_number (out, v.x * scale);
  g_string_append_c (out, ' ');
  append_number (out, v.y * scale);
  g_string_append_c (out, ' ');
  append_number (out, v.z * scale);
  g_string_append_c (out, '\n');
}

static void
write_hierarchy (GString *out, const BSkeleton *skeleton, const GArray *nodes, double scale)
{
  static const char *const axes = "XYZ";
  g_string_append (out, "HIERARCHY\n");
  guint open = 0; /* depth of braces currently open */
  for (guint i = 0; i < nodes->len; i++)
    {
      const Node *node = &g_array_index (nodes, Node, i);
      const BBone *bone = b_skeleton_bone (skeleton, node->bone);
      for (; open > node->depth; open--)
        {
          indent (out, open - 1);
          g_string_append (out, "}\n");
        }
      indent (out, node->depth);
      if (node->end_site)
        g_string_append (out, "End Site\n");
      else
        {
          g_autofree char *name = clean_name (bone->name, node->bone);
          g_string_append_printf (out, "%s %s\n", bone->parent < 0 ? "ROOT" : "JOINT", name);
        }
      indent (out, node->depth);
      g_string_append (out, "{\n");
      open = node->depth + 1;
      append_offset (out, open, bone->rest_translation, scale);
      if (node->end_site)
        continue;
      indent (out, open);
      g_string_append_printf (out, "CHANNELS %d", node->positions ? 6 : 3);
      if (node->positions)
        g_string_append (out, " Xposition Yposition Zposition");
      for (int k = 2; k >= 0; k--)
        g_string_append_printf (out, " %crotation", axes[b_euler_order_axis (node->order, k)]);
      g_string_append_c (out, '\n');
    }
  for (; open > 0; open--)
    {
      indent (out, open - 1);
      g_string_append (out, "}\n");
    }
}

/* The first frame's triple: the artist's (or the mocap file's) own numbers when the key at 0
 * has a hint in this order (or in the rotating order with the same matrix). */
static BEuler
first_triple (const BSkeleton *skeleton, const BClip *clip, const Node *node, BQuat q)
{
  const BTrack *track = b_clip_track (clip, node->bone, B_TRACK_ROTATION);
  BEulerOrder bone_order = b_skeleton_bone (skeleton, node->bone)->order;
  if (b_track_n_keys (track) > 0 && fabs (b_track_time (track, 0)) <= 1e-9
      && b_track_key (track, 0)->has_hint)
    {
      BEuler hint = b_track_key (track, 0)->hint;
      BEulerOrder same;
      if (bone_order == node->order)
        return b_euler_from_quat_hint (q, node->order, hint);
      if (b_euler_order_is_rotating (bone_order) && !b_euler_order_is_proper (bone_order)
          && b_bvh_channel_order (bone_order, TRUE, &same) && same == node->order)
        return b_euler_from_quat_hint (q, node->order, b_euler (hint.v[2], hint.v[1], hint.v[0]));
    }
  return b_euler_from_quat (q, node->order);
}

/* A track with a key on every frame (a capture read from BVH), whose own key times f *
 * frame_time misses by an ulp or two: sampled there, each frame is the key's value exactly,
 * not a blend with its neighbour (which a glitch of 1e200 in the next frame would spoil). NULL
 * when no track has one key a frame. */
static const BTrack *
frame_grid (const BClip *clip, guint n_frames, double frame_time)
{
  for (guint b = 0; b < clip->bones->len; b++)
    for (int k = 0; k < B_TRACK_N_KINDS; k++)
      {
        const BTrack *track = b_clip_track (clip, b, k);
        gboolean on_grid = b_track_n_keys (track) == n_frames;
        for (guint f = 0; f < n_frames && on_grid; f++)
          on_grid = fabs (b_track_time (track, f) - f * frame_time) <= 1e-9;
        if (on_grid)
          return track;
      }
  return NULL;
}

/* Sets error; returns NULL for b_bvh_to_string to return. */
static char *fail (GError **error, BIoError code, const char *format, ...) G_GNUC_PRINTF (3, 4);

static char *
fail (GError **error, BIoError code, const char *format, ...)
{
  va_list args;
  va_start (args, format);
  g_autofree char *message = g_strdup_vprintf (format, args);
  va_end (args);
  g_set_error_literal (error, B_IO_ERROR, code, message);
  return NULL;
}

char *
b_bvh_to_string (const BDocument *doc, const BExportOptions *options, gsize *length, GError **error)
{
  g_return_val_if_fail (doc != NULL, NULL);
  g_return_val_if_fail (error == NULL || *error == NULL, NULL);
  BExportOptions defaults = { .bvh_order = -1 };
  if (options == NULL)
    options = &defaults;

  const BClip *clip = NULL;
  if (options->clip)
    {
      int index = b_document_find_clip (doc, options->clip);
      if (index < 0)
        return fail (error, B_IO_ERROR_INVALID, _ ("no clip named “%s”"), options->clip);
      clip = b_document_clip (doc, index);
    }
  else if (b_document_n_clips (doc) > 0)
    clip = b_document_clip (doc, 0);
  else
    return fail (error, B_IO_ERROR_INVALID, _ ("the document has no clip to export"));
  const BSkeleton *skeleton = doc->skeleton;
  guint n_bones = b_skeleton_n_bones (skeleton);
  if (n_bones == 0)
    return fail (error, B_IO_ERROR_INVALID, _ ("the document has no bones to export"));

  int forced = -1;
  if (options->bvh_order >= 0)
    {
      BEulerOrder order;
      if (!b_bvh_channel_order ((BEulerOrder) options->bvh_order, TRUE, &order))
        {
          const char *name = b_euler_order_name ((BEulerOrder) options->bvh_order);
          return fail (error, B_IO_ERROR_UNSUPPORTED,
                       _ ("BVH channels cannot express the Euler order %s"), name ? name : "?");
        }
      forced = (int) order;
    }
  double rate = options->fps > 0 ? options->fps : clip->key_rate;
  if (!(rate > 0) || !isfinite (rate) || !isfinite (1.0 / rate))
    return fail (error, B_IO_ERROR_INVALID, _ ("frame rate %g is not usable"), rate);
  double scale = options->scale != 0 ? options->scale : 1.0;
  /* BVH has no infinity: lengths that overflow once scaled are refused, not written. */
  for (guint b = 0; b < n_bones; b++)
    {
      const BBone *bone = b_skeleton_bone (skeleton, b);
      if (!finite_vec3 (b_vec3_scale (bone->rest_translation, scale)))
        return fail (error, B_IO_ERROR_INVALID,
                     _ ("bone “%s”: the offset scaled by %g is out of range"),
                     bone->name, scale);
    }

  double frame_time;
  g_autofree char *frame_time_str = frame_time_text (rate, &frame_time);
  /* A clip whose keys all sit at 0 holds one pose: one frame says it. */
  double frames
      = b_clip_last_key_time (clip) > 0 ? floor (clip->duration / frame_time + 1e-9) + 1 : 1;
  if (!(frames <= B_IO_MAX_KEYS_PER_TRACK))
    return fail (error, B_IO_ERROR_LIMIT, _ ("%.15g frames are more than %u"), frames,
                 B_IO_MAX_KEYS_PER_TRACK);
  guint n_frames = (guint) frames;

  g_autoptr (GArray) nodes = build_nodes (skeleton, clip, forced);
  guint n_channels = 0, n_tracks = 0;
  for (guint i = 0; i < nodes->len; i++)
    {
      const Node *node = &g_array_index (nodes, Node, i);
      n_channels += node->end_site ? 0 : node->positions ? 6 : 3;
      n_tracks += node->end_site ? 0 : node->positions ? 2 : 1;
    }
  /* What the importer would refuse is not written either. */
  if ((guint64) n_frames * n_tracks > B_IO_MAX_TOTAL_KEYS)
    return fail (error, B_IO_ERROR_LIMIT, _ ("%u frames of %u tracks are more than %u keys"),
                 n_frames, n_tracks, B_IO_MAX_TOTAL_KEYS);
  gsize guess = 4096 + (gsize) n_frames * n_channels * 8;
  GString *out = g_string_sized_new (MIN (guess, 64 * 1024 * 1024));
  write_hierarchy (out, skeleton, nodes, scale);
  g_string_append_printf (out, "MOTION\nFrames: %u\nFrame Time: %s\n", n_frames, frame_time_str);
  const BTrack *grid = frame_grid (clip, n_frames, frame_time);

  g_autoptr (BPose) pose = b_pose_new (n_bones);
  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n_bones);
  for (guint f = 0; f < n_frames; f++)
    {
      if (options->cancellable && g_cancellable_is_cancelled (options->cancellable))
        {
          g_string_free (out, TRUE);
          return fail (error, B_IO_ERROR_CANCELLED, _ ("export cancelled"));
        }
      if (options->progress && f % 256 == 0)
        options->progress ((double) f / n_frames, options->progress_data);
      b_sample_clip (skeleton, clip, grid ? b_track_time (grid, f) : f * frame_time, -1, cursor,
                     pose);
      for (guint i = 0; i < nodes->len; i++)
        {
          Node *node = &g_array_index (nodes, Node, i);
          if (node->end_site)
            continue;
          const BTransform *local = &pose->local[node->bone];
          if (node->positions)
            {
              BVec3 rest = b_skeleton_bone (skeleton, node->bone)->rest_translation;
              BVec3 d = b_vec3_scale (b_vec3_sub (local->translation, rest), scale);
              /* Relative to the OFFSET, a translation can overflow where neither did. */
              if (!finite_vec3 (d))
                {
                  g_string_free (out, TRUE);
                  return fail (error, B_IO_ERROR_INVALID,
                               _ ("bone “%s”: the position at frame %u is out of range"),
                               b_skeleton_bone (skeleton, node->bone)->name, f + 1);
                }
              append_number (out, d.x);
              g_string_append_c (out, ' ');
              append_number (out, d.y);
              g_string_append_c (out, ' ');
              append_number (out, d.z);
              g_string_append_c (out, ' ');
            }
          BQuat q = local->rotation;
          node->previous = f == 0 ? first_triple (skeleton, clip, node, q)
                                  : b_euler_from_quat_hint (q, node->order, node->previous);
          for (int k = 2; k >= 0; k--)
            {
              append_number (out, node->previous.v[k] * RAD_TO_DEG);
              g_string_append_c (out, ' ');
            }
        }
      out->str[out->len - 1] = '\n'; /* the blank after the last value */
    }
  if (options->progress)
    options->progress (1.0, options->progress_data);
  if (length)
    *length = out->len;
  return g_string_free (out, FALSE);
}
