/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers of the BVH tests: shared files, checked import and export, and comparisons of a
 * document with the reference evaluator or with another document. */
#include "bvh-check.h"

#include <math.h>
#include <string.h>

char *
bvh_check_shared_path (const char *name)
{
  const char *dir = g_getenv ("BROOME_SHARED_DATA");
  char *path = dir ? g_build_filename (dir, "bvh", name, NULL) : NULL;
  if (path == NULL || !g_file_test (path, G_FILE_TEST_EXISTS))
    {
      g_test_skip ("BROOME_SHARED_DATA/bvh is not available");
      g_clear_pointer (&path, g_free);
    }
  return path;
}

static int
compare_paths (gconstpointer a, gconstpointer b)
{
  return strcmp (*(const char *const *) a, *(const char *const *) b);
}

GPtrArray *
bvh_check_shared_files (void)
{
  GPtrArray *files = g_ptr_array_new_with_free_func (g_free);
  const char *dir = g_getenv ("BROOME_SHARED_DATA");
  g_assert_nonnull (dir);
  g_autofree char *bvh_dir = g_build_filename (dir, "bvh", NULL);
  g_autoptr (GError) error = NULL;
  g_autoptr (GDir) d = g_dir_open (bvh_dir, 0, &error);
  g_assert_no_error (error);
  const char *name;
  while ((name = g_dir_read_name (d)))
    if (g_str_has_suffix (name, ".bvh"))
      g_ptr_array_add (files, g_build_filename (bvh_dir, name, NULL));
  g_ptr_array_sort (files, compare_paths);
  g_assert_cmpuint (files->len, >, 0);
  return files;
}

char *
bvh_check_read (const char *path, gsize *length)
{
  char *text = NULL;
  g_autoptr (GError) error = NULL;
  g_file_get_contents (path, &text, length, &error);
  g_assert_no_error (error);
  return text;
}

BDocument *
bvh_check_import (const char *path, const char *text, gsize length)
{
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_bvh_load_data (path, text, length, &error);
  g_assert_no_error (error);
  g_assert_nonnull (doc);
  g_autofree char *message = NULL;
  if (!b_document_validate (doc, &message))
    g_test_fail_printf ("%s: imported document is not valid: %s", path, message);
  return doc;
}

char *
bvh_check_export (const BDocument *doc, const BExportOptions *options, gsize *length)
{
  g_autoptr (GError) error = NULL;
  char *text = b_bvh_to_string (doc, options, length, &error);
  g_assert_no_error (error);
  g_assert_nonnull (text);
  g_assert_cmpuint (strlen (text), ==, *length);
  return text;
}

double
bvh_check_angle (BQuat a, BQuat b)
{
  /* |a - b| = 2 sin (angle / 4) for the nearer sign: no acos near 1. */
  double d = 0, e = 0;
  d += (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)
       + (a.w - b.w) * (a.w - b.w);
  e += (a.x + b.x) * (a.x + b.x) + (a.y + b.y) * (a.y + b.y) + (a.z + b.z) * (a.z + b.z)
       + (a.w + b.w) * (a.w + b.w);
  return 4 * asin (MIN (1.0, sqrt (MIN (d, e)) / 2));
}

/* Written out here rather than b_quat_to_mat3: the comparison should not lean on the
 * library it checks. */
static void
quat_matrix (BQuat q, double *m)
{
  double x = q.x, y = q.y, z = q.z, w = q.w;
  m[0] = 1 - 2 * (y * y + z * z);
  m[1] = 2 * (x * y - w * z);
  m[2] = 2 * (x * z + w * y);
  m[3] = 2 * (x * y + w * z);
  m[4] = 1 - 2 * (x * x + z * z);
  m[5] = 2 * (y * z - w * x);
  m[6] = 2 * (x * z - w * y);
  m[7] = 2 * (y * z + w * x);
  m[8] = 1 - 2 * (x * x + y * y);
}

static gboolean
check_skeleton (const BDocument *doc, const BvhRef *ref)
{
  const BSkeleton *s = doc->skeleton;
  if (b_skeleton_n_bones (s) != ref->n_joints)
    {
      g_test_fail_printf ("%u bones, the reference has %u joints", b_skeleton_n_bones (s),
                          ref->n_joints);
      return FALSE;
    }
  for (guint i = 0; i < ref->n_joints; i++)
    {
      const BvhRefJoint *j = &ref->joints[i];
      const BBone *bone = b_skeleton_bone (s, i);
      g_autofree char *expected = NULL;
      if (j->end_site)
        expected = g_strconcat (b_skeleton_bone (s, j->parent)->name, "_end", NULL);
      else
        expected = g_strdup (j->name);
      /* A name the file repeats gets a suffix; otherwise it must come through unchanged. */
      guint uses = 0;
      for (guint k = 0; k < ref->n_joints; k++)
        {
          const BvhRefJoint *o = &ref->joints[k];
          uses += o->end_site ? j->end_site && o->parent == j->parent
                              : strcmp (o->name, expected) == 0;
        }
      gboolean name_ok = uses == 1 ? strcmp (bone->name, expected) == 0
                                   : g_str_has_prefix (bone->name, expected);
      if (bone->parent != j->parent || bone->rest_translation.x != j->offset[0]
          || bone->rest_translation.y != j->offset[1] || bone->rest_translation.z != j->offset[2]
          || bone->rest_rotation.w != 1 || bone->rest_rotation.x != 0 || bone->rest_rotation.y != 0
          || bone->rest_rotation.z != 0 || !name_ok)
        {
          g_test_fail_printf ("bone %u (%s): parent %d, rest (%g %g %g) differ from joint %s", i,
                              bone->name, bone->parent, bone->rest_translation.x,
                              bone->rest_translation.y, bone->rest_translation.z, expected);
          return FALSE;
        }
      char letters[4] = { 0 };
      guint n = 0;
      for (int k = j->n_channels - 1; k >= 0; k--)
        if (j->kind[k] == 'r')
          letters[n++] = (char) ('X' + j->axis[k]);
      if (n == 3 && strcmp (b_euler_order_name (bone->order), letters) != 0)
        {
          g_test_fail_printf ("bone %s: order %s, channels read backwards give %s", bone->name,
                              b_euler_order_name (bone->order), letters);
          return FALSE;
        }
    }
  return TRUE;
}

/* Keys: one per frame at f * frame time, hints the file's numbers, signs continuous. */
static gboolean
check_keys (const BDocument *doc, const BvhRef *ref)
{
  const BClip *clip = b_document_clip (doc, 0);
  for (guint i = 0; i < ref->n_joints; i++)
    {
      const BvhRefJoint *j = &ref->joints[i];
      int rot[3], n_rot = 0, pos[3] = { -1, -1, -1 };
      for (int k = 0; k < j->n_channels; k++)
        if (j->kind[k] == 'r')
          rot[n_rot++] = k;
        else
          pos[j->axis[k]] = k;
      const BTrack *r = b_clip_track (clip, i, B_TRACK_ROTATION);
      const BTrack *t = b_clip_track (clip, i, B_TRACK_TRANSLATION);
      guint want_r = n_rot == 3 ? ref->n_frames : 0, want_t = pos[0] >= 0 ? ref->n_frames : 0;
      if (b_track_n_keys (r) != want_r || b_track_n_keys (t) != want_t
          || b_track_n_keys (b_clip_track (clip, i, B_TRACK_SCALE)) != 0)
        {
          g_test_fail_printf ("joint %u: %u rotation and %u translation keys, expected %u, %u", i,
                              b_track_n_keys (r), b_track_n_keys (t), want_r, want_t);
          return FALSE;
        }
      for (guint f = 0; f < want_r; f++)
        {
          const BKey *key = b_track_key (r, f);
          double h[3];
          for (int k = 0; k < 3; k++)
            h[k] = bvh_ref_value (ref, f, i, rot[2 - k]) * M_PI / 180;
          gboolean hint_ok = key->has_hint;
          for (int k = 0; k < 3; k++)
            hint_ok = hint_ok && fabs (key->hint.v[k] - h[k]) <= 1e-14 * MAX (1, fabs (h[k]));
          double dot = 1;
          if (f > 0)
            {
              BQuat a = b_track_key (r, f - 1)->value.q, b = key->value.q;
              dot = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
            }
          /* The dialog shows the hint only while it recomposes (in the bone's order). */
          hint_ok = hint_ok && b_key_hint_matches (key, b_skeleton_bone (doc->skeleton, i)->order);
          if (b_track_time (r, f) != f * ref->frame_time || key->interp != B_INTERP_SLERP
              || !hint_ok || dot < 0)
            {
              g_test_fail_printf ("joint %u frame %u: time %.17g, interp %d, hint %d (%g %g %g), "
                                  "dot with previous %g",
                                  i, f, b_track_time (r, f), key->interp, key->has_hint,
                                  key->hint.v[0], key->hint.v[1], key->hint.v[2], dot);
              return FALSE;
            }
        }
      for (guint f = 0; f < want_t; f++)
        {
          BVec3 v = b_track_key (t, f)->value.v;
          double e[3];
          for (int a = 0; a < 3; a++)
            e[a] = j->offset[a] + bvh_ref_value (ref, f, i, pos[a]);
          if (fabs (v.x - e[0]) > 1e-12 || fabs (v.y - e[1]) > 1e-12 || fabs (v.z - e[2]) > 1e-12
              || b_track_time (t, f) != f * ref->frame_time)
            {
              g_test_fail_printf ("joint %u frame %u: translation (%g %g %g), expected (%g %g %g)",
                                  i, f, v.x, v.y, v.z, e[0], e[1], e[2]);
              return FALSE;
            }
        }
    }
  return TRUE;
}

gboolean
bvh_check_against_reference (const BDocument *doc, const char *text, double tolerance)
{
  g_autofree char *message = NULL;
  g_autoptr (BvhRef) ref = bvh_ref_parse (text, &message);
  if (ref == NULL)
    {
      g_test_fail_printf ("the reference evaluator cannot read the text: %s", message);
      return FALSE;
    }
  if (b_document_n_clips (doc) != 1)
    {
      g_test_fail_printf ("%u clips, expected 1", b_document_n_clips (doc));
      return FALSE;
    }
  const BClip *clip = b_document_clip (doc, 0);
  double frame_time = ref->frame_time > 0 ? ref->frame_time : 1.0 / 30;
  double duration = ref->n_frames >= 2 ? (ref->n_frames - 1) * frame_time : frame_time;
  if (clip->key_rate != 1.0 / frame_time || fabs (clip->duration - duration) > 1e-12 * duration)
    {
      g_test_fail_printf ("key rate %.17g, duration %.17g; expected %.17g, %.17g", clip->key_rate,
                          clip->duration, 1.0 / frame_time, duration);
      return FALSE;
    }
  if (!check_skeleton (doc, ref) || !check_keys (doc, ref))
    return FALSE;

  guint n = ref->n_joints;
  g_autofree double *position = g_new (double, n * 3);
  g_autofree double *rotation = g_new (double, n * 9);
  g_autoptr (BPose) pose = b_pose_new (n);
  g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n);
  for (guint f = 0; f < MAX (ref->n_frames, 1); f++)
    {
      if (ref->n_frames > 0)
        bvh_ref_pose (ref, f, position, rotation, NULL);
      else
        {
          /* No frames: the rest pose, which is every channel at 0. */
          g_autoptr (BvhRef) zero = bvh_ref_parse (text, &message);
          g_free (zero->values);
          zero->n_frames = 1;
          zero->values = g_new0 (double, zero->n_channels + 1);
          bvh_ref_pose (zero, 0, position, rotation, NULL);
        }
      b_sample_clip (doc->skeleton, clip, f * ref->frame_time, -1, cursor, pose);
      for (guint i = 0; i < n; i++)
        {
          BVec3 p = b_pose_world_position (pose, i);
          double m[9];
          quat_matrix (pose->local[i].rotation, m);
          double dp = MAX (MAX (fabs (p.x - position[i * 3]), fabs (p.y - position[i * 3 + 1])),
                           fabs (p.z - position[i * 3 + 2]));
          double dm = 0;
          for (int k = 0; k < 9; k++)
            dm = MAX (dm, fabs (m[k] - rotation[i * 9 + k]));
          if (dp > tolerance || dm > tolerance)
            {
              g_test_fail_printf ("frame %u bone %s: position (%.12g %.12g %.12g) vs reference "
                                  "(%.12g %.12g %.12g), rotation matrix off by %g",
                                  f, b_skeleton_bone (doc->skeleton, i)->name, p.x, p.y, p.z,
                                  position[i * 3], position[i * 3 + 1], position[i * 3 + 2], dm);
              return FALSE;
            }
        }
    }
  return TRUE;
}

gboolean
bvh_check_same_motion (const BDocument *a, double rate_a, const BDocument *b, double rate_b,
                       guint n_frames, double max_angle, double max_distance)
{
  guint na = b_skeleton_n_bones (a->skeleton), nb = b_skeleton_n_bones (b->skeleton);
  g_autofree int *match = g_new (int, na);
  for (guint i = 0; i < na; i++)
    {
      match[i] = b_skeleton_find (b->skeleton, b_skeleton_bone (a->skeleton, i)->name);
      if (match[i] < 0)
        {
          g_test_fail_printf ("bone %s is missing", b_skeleton_bone (a->skeleton, i)->name);
          return FALSE;
        }
    }
  g_autoptr (BPose) pa = b_pose_new (na);
  g_autoptr (BPose) pb = b_pose_new (nb);
  const BClip *ca = b_document_clip (a, 0), *cb = b_document_clip (b, 0);
  for (guint f = 0; f < n_frames; f++)
    {
      b_sample_clip (a->skeleton, ca, f / rate_a, -1, NULL, pa);
      b_sample_clip (b->skeleton, cb, f / rate_b, -1, NULL, pb);
      for (guint i = 0; i < na; i++)
        {
          double angle = bvh_check_angle (pa->local[i].rotation, pb->local[match[i]].rotation);
          BVec3 d = b_vec3_sub (b_pose_world_position (pa, i),
                                b_pose_world_position (pb, (guint) match[i]));
          double distance = b_vec3_length (d);
          if (angle > max_angle || distance > max_distance)
            {
              g_test_fail_printf ("frame %u bone %s: local rotations %.3g rad apart, joints %.3g "
                                  "apart",
                                  f, b_skeleton_bone (a->skeleton, i)->name, angle, distance);
              return FALSE;
            }
        }
    }
  return TRUE;
}
