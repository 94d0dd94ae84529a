/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The JSON output of --info and --print-pose, written by hand like the .broome file so that
 * every double reads back to the same bits the sampler produced. */
#include "cli-print.h"

#include "json-locate.h"
#include "sample.h"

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

static void
append_name_parent (GString *out, const BSkeleton *skeleton, guint b)
{
  const BBone *bone = b_skeleton_bone (skeleton, b);

  g_string_append (out, "{\"name\": ");
  b_json_append_string (out, bone->name);
  g_string_append (out, ", \"parent\": ");
  if (bone->parent >= 0)
    b_json_append_string (out, b_skeleton_bone (skeleton, (guint) bone->parent)->name);
  else
    g_string_append (out, "null");
}

void
broome_cli_append_info (GString *out, const BDocument *doc, const BDocument *prepared,
                        const BExportReport *report)
{
  guint n_bones = b_skeleton_n_bones (doc->skeleton);

  g_string_append (out, "{\n  \"bones\": [");
  for (guint b = 0; b < n_bones; b++)
    {
      g_string_append (out, b == 0 ? "\n    " : ",\n    ");
      append_name_parent (out, doc->skeleton, b);
      g_string_append_c (out, '}');
    }
  g_string_append (out, n_bones > 0 ? "\n  ],\n  \"clips\": [" : "],\n  \"clips\": [");
  for (guint c = 0; c < b_document_n_clips (doc); c++)
    {
      const BClip *clip = b_document_clip (doc, c);
      g_string_append (out, c == 0 ? "\n    {\"name\": " : ",\n    {\"name\": ");
      b_json_append_string (out, clip->name);
      g_string_append (out, ", \"duration\": ");
      b_json_append_double (out, clip->duration);
      g_string_append (out, ", \"key_rate\": ");
      b_json_append_double (out, clip->key_rate);
      g_string_append_printf (out, ", \"loop\": %s, \"keys\": %u", clip->loop ? "true" : "false",
                              b_clip_n_keys (clip));
      int p = prepared != NULL ? b_document_find_clip (prepared, clip->name) : -1;
      if (p >= 0)
        g_string_append_printf (out, ", \"keys_after\": %u",
                                b_clip_n_keys (b_document_clip (prepared, (guint) p)));
      g_string_append_c (out, '}');
    }
  g_string_append (out, b_document_n_clips (doc) > 0 ? "\n  ]" : "]");
  if (prepared != NULL && report != NULL)
    {
      g_string_append_printf (out, ",\n  \"keys_before\": %u,\n  \"keys_after\": %u",
                              report->keys_before, report->keys_after);
      g_string_append (out, ",\n  \"max_angle_error_deg\": ");
      b_json_append_double (out, report->max_angle_error * (180 / G_PI));
      g_string_append (out, ",\n  \"max_distance_error\": ");
      b_json_append_double (out, report->max_distance_error);
    }
  g_string_append (out, "\n}\n");
}

static void
append_pose (GString *out, const BDocument *doc, const BPose *pose, double time,
             const char *indent)
{
  guint n_bones = b_skeleton_n_bones (doc->skeleton);

  g_string_append_printf (out, "%s{\"time\": ", indent);
  b_json_append_double (out, time);
  g_string_append (out, ", \"bones\": [");
  for (guint b = 0; b < n_bones; b++)
    {
      g_string_append (out, b == 0 ? "\n" : ",\n");
      g_string_append_printf (out, "%s  ", indent);
      append_name_parent (out, doc->skeleton, b);
      g_string_append (out, ", \"rotation\": ");
      append_quat (out, pose->local[b].rotation);
      g_string_append (out, ", \"translation\": ");
      append_vec3 (out, pose->local[b].translation);
      g_string_append (out, ", \"world_position\": ");
      append_vec3 (out, b_pose_world_position (pose, b));
      g_string_append (out, ", \"world_rotation\": ");
      append_quat (out, b_pose_world_rotation (pose, b));
      g_string_append_c (out, '}');
    }
  if (n_bones > 0)
    g_string_append_printf (out, "\n%s", indent);
  g_string_append (out, "]}");
}

void
broome_cli_append_poses (GString *out, const BDocument *doc, guint clip, const double *times,
                         guint n_times)
{
  guint n_bones = b_skeleton_n_bones (doc->skeleton);
  const BClip *c = b_document_clip (doc, clip);
  g_autoptr (BPose) pose = b_pose_new (n_bones);
  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n_bones);
  gboolean array = n_times > 1;

  if (array)
    g_string_append (out, "[\n");
  for (guint i = 0; i < n_times; i++)
    {
      b_sample_clip (doc->skeleton, c, b_clip_map_time (c, times[i]), -1, cursor, pose);
      if (i > 0)
        g_string_append (out, ",\n");
      append_pose (out, doc, pose, times[i], array ? "  " : "");
    }
  g_string_append (out, array ? "\n]\n" : "\n");
}
