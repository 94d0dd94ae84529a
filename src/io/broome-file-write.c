/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writing the native .broome file. The text is written here rather than by cJSON's printer,
 * which does not print doubles so they read back bit-exact; the layout is fixed so that
 * save -> load -> save gives the same bytes. */
#include "broome-file.h"

#include <glib/gi18n.h>
#include <string.h>

#include "atomic-file.h"
#include "json-locate.h"

static void
append_numbers (GString *out, const double *v, guint n)
{
  g_string_append_c (out, '[');
  for (guint i = 0; i < n; i++)
    {
      if (i > 0)
        g_string_append (out, ", ");
      b_json_append_double (out, v[i]);
    }
  g_string_append_c (out, ']');
}

static void
append_vec3 (GString *out, BVec3 v)
{
  double a[3] = { v.x, v.y, v.z };
  append_numbers (out, a, 3);
}

static void
append_quat (GString *out, BQuat q)
{
  double a[4] = { q.x, q.y, q.z, q.w };
  append_numbers (out, a, 4);
}

/* Vector tracks keep their tangents in x, y, z. */
static void
append_tangent (GString *out, BQuat t, gboolean rotation)
{
  double a[4] = { t.x, t.y, t.z, t.w };
  append_numbers (out, a, rotation ? 4 : 3);
}

static gboolean
same_bits (const void *a, const void *b, gsize size)
{
  return memcmp (a, b, size) == 0;
}

static void
append_bone (GString *out, const BSkeleton *skeleton, const BBone *bone)
{
  const BVec3 one = { 1, 1, 1 };

  g_string_append (out, "    {\"name\": ");
  b_json_append_string (out, bone->name);
  g_string_append (out, ", \"parent\": ");
  if (bone->parent >= 0)
    b_json_append_string (out, b_skeleton_bone (skeleton, (guint) bone->parent)->name);
  else
    g_string_append (out, "null");
  g_string_append (out, ", \"rest_translation\": ");
  append_vec3 (out, bone->rest_translation);
  g_string_append (out, ", \"rest_rotation\": ");
  append_quat (out, bone->rest_rotation);
  if (!same_bits (&bone->rest_scale, &one, sizeof one))
    {
      g_string_append (out, ", \"rest_scale\": ");
      append_vec3 (out, bone->rest_scale);
    }
  g_string_append (out, ", \"order\": ");
  b_json_append_string (out, b_euler_order_name (bone->order));
  g_string_append_c (out, '}');
}

/* One key a line. Optional members only when they differ from a fresh key's defaults. */
static void
append_key (GString *out, BTrackKind kind, double time, const BKey *key)
{
  gboolean rotation = kind == B_TRACK_ROTATION;

  g_string_append (out, "            {\"time\": ");
  b_json_append_double (out, time);
  g_string_append (out, ", \"value\": ");
  if (rotation)
    append_quat (out, key->value.q);
  else
    append_vec3 (out, key->value.v);
  g_string_append (out, ", \"interp\": ");
  b_json_append_string (out, b_interp_name ((BInterp) key->interp));
  if (rotation)
    {
      BKey plain = b_key_rotation (key->value.q);
      if (key->has_hint)
        {
          g_string_append (out, ", \"hint\": ");
          append_numbers (out, key->hint.v, 3);
        }
      if (key->turns != 0)
        g_string_append_printf (out, ", \"turns\": %" G_GINT32_FORMAT, key->turns);
      if (!same_bits (&key->turn_axis, &plain.turn_axis, sizeof plain.turn_axis))
        {
          g_string_append (out, ", \"turn_axis\": ");
          append_vec3 (out, key->turn_axis);
        }
    }
  if (key->has_tangents)
    {
      g_string_append (out, ", \"in_tangent\": ");
      append_tangent (out, key->in_tangent, rotation);
      g_string_append (out, ", \"out_tangent\": ");
      append_tangent (out, key->out_tangent, rotation);
    }
  g_string_append_c (out, '}');
}

static void
append_track (GString *out, const char *bone, const BTrack *track)
{
  g_string_append (out, "        {\n          \"bone\": ");
  b_json_append_string (out, bone);
  g_string_append (out, ",\n          \"channel\": ");
  b_json_append_string (out, b_track_kind_name (track->kind));
  g_string_append (out, ",\n          \"keys\": [\n");
  for (guint i = 0; i < b_track_n_keys (track); i++)
    {
      if (i > 0)
        g_string_append (out, ",\n");
      append_key (out, track->kind, b_track_time (track, i), b_track_key (track, i));
    }
  g_string_append (out, "\n          ]\n        }");
}

static void
append_clip (GString *out, const BSkeleton *skeleton, const BClip *clip)
{
  gboolean first = TRUE;

  g_string_append (out, "    {\n      \"name\": ");
  b_json_append_string (out, clip->name);
  g_string_append (out, ",\n      \"duration\": ");
  b_json_append_double (out, clip->duration);
  g_string_append (out, ",\n      \"key_rate\": ");
  b_json_append_double (out, clip->key_rate);
  g_string_append_printf (out, ",\n      \"loop\": %s", clip->loop ? "true" : "false");
  g_string_append (out, ",\n      \"tracks\": [");
  /* Bones in index order, then rotation, translation, scale; empty tracks are the rest pose
   * and are not written. */
  for (guint b = 0; b < b_skeleton_n_bones (skeleton); b++)
    for (int k = 0; k < B_TRACK_N_KINDS; k++)
      {
        const BTrack *track = b_clip_track (clip, b, (BTrackKind) k);
        if (b_track_n_keys (track) == 0)
          continue;
        g_string_append (out, first ? "\n" : ",\n");
        first = FALSE;
        append_track (out, b_skeleton_bone (skeleton, b)->name, track);
      }
  g_string_append (out, first ? "]\n    }" : "\n      ]\n    }");
}

char *
b_broome_to_string (const BDocument *doc)
{
  g_return_val_if_fail (doc != NULL, NULL);

  GString *out = g_string_sized_new (4096);
  guint n_bones = b_skeleton_n_bones (doc->skeleton);

  g_string_append (out, "{\n  \"format\": \"broome\",\n  \"version\": 1,\n  \"bones\": [");
  for (guint i = 0; i < n_bones; i++)
    {
      g_string_append (out, i == 0 ? "\n" : ",\n");
      append_bone (out, doc->skeleton, b_skeleton_bone (doc->skeleton, i));
    }
  g_string_append (out, n_bones > 0 ? "\n  ],\n  \"clips\": [" : "],\n  \"clips\": [");
  for (guint c = 0; c < b_document_n_clips (doc); c++)
    {
      g_string_append (out, c == 0 ? "\n" : ",\n");
      append_clip (out, doc->skeleton, b_document_clip (doc, c));
    }
  g_string_append (out, b_document_n_clips (doc) > 0 ? "\n  ]\n}\n" : "]\n}\n");
  return g_string_free (out, FALSE);
}

gboolean
b_broome_save (const BDocument *doc, const char *path, GError **error)
{
  g_autofree char *message = NULL;
  g_autofree char *text = NULL;

  g_return_val_if_fail (doc != NULL && path != NULL, FALSE);

  /* What cannot be loaded back must not replace a good file. */
  if (!b_document_validate (doc, &message))
    {
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID, _("%s: cannot save: %s"), path,
                   message);
      return FALSE;
    }
  text = b_broome_to_string (doc);
  return b_atomic_write (path, text, strlen (text), error);
}
