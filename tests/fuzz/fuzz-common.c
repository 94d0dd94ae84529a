/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Invariants every fuzz target checks on what a loader returns (see fuzz-common.h). */
#include "fuzz-common.h"

#include <math.h>
#include <stdio.h>
#include <glib/gstdio.h>
#include <stdlib.h>

#include "sample.h"

G_GNUC_NORETURN G_GNUC_PRINTF (2, 3) static void fail (const char *what, const char *format, ...)
{
  va_list args;

  va_start (args, format);
  fprintf (stderr, "fuzz: %s: ", what);
  vfprintf (stderr, format, args);
  fputc ('\n', stderr);
  va_end (args);
  abort ();
}

static GLogWriterOutput
quiet_writer (GLogLevelFlags level, const GLogField *fields, gsize n_fields, gpointer data)
{
  if (level & (G_LOG_LEVEL_ERROR | G_LOG_LEVEL_CRITICAL | G_LOG_LEVEL_WARNING))
    return g_log_writer_standard_streams (level, fields, n_fields, data);
  return G_LOG_WRITER_HANDLED;
}

void
b_fuzz_init (void)
{
  static gboolean done;

  if (done)
    return;
  done = TRUE;
  g_log_set_always_fatal (G_LOG_LEVEL_ERROR | G_LOG_LEVEL_CRITICAL | G_LOG_LEVEL_WARNING);
  g_log_set_writer_func (quiet_writer, NULL, NULL);
}

void
b_fuzz_check_result (const BDocument *doc, GError *error, const char *what)
{
  if (doc != NULL && error != NULL)
    fail (what, "a document and an error (%s)", error->message);
  if (doc == NULL && error == NULL)
    fail (what, "neither a document nor an error");
  if (error != NULL && error->domain != B_IO_ERROR && error->domain != G_FILE_ERROR)
    fail (what, "error in domain %s: %s", g_quark_to_string (error->domain), error->message);
  if (error != NULL && (error->message == NULL || error->message[0] == '\0'))
    fail (what, "an error without a message");
}

static gboolean
finite_vec3 (BVec3 v)
{
  return isfinite (v.x) && isfinite (v.y) && isfinite (v.z);
}

static gboolean
finite_quat (BQuat q)
{
  return isfinite (q.x) && isfinite (q.y) && isfinite (q.z) && isfinite (q.w);
}

static void
check_pose (const BPose *pose, const char *clip, double t, const char *what)
{
  for (guint b = 0; b < pose->n_bones; b++)
    {
      const BTransform *l = &pose->local[b];
      if (!finite_quat (l->rotation) || !finite_vec3 (l->translation) || !finite_vec3 (l->scale))
        fail (what, "clip \"%s\" sampled at %.17g: bone %u is not finite", clip, t, b);
      /* Sampling returns unit rotations whatever the keys were. */
      if (fabs (b_quat_dot (l->rotation, l->rotation) - 1) > 1e-6)
        fail (what, "clip \"%s\" sampled at %.17g: bone %u rotation has length^2 %.17g", clip, t, b,
              b_quat_dot (l->rotation, l->rotation));
    }
}

/* Times worth sampling: outside the range, at and between keys of the first tracks found. */
static void
sample_times (const BClip *clip, GArray *times)
{
  double extra[] = { -1, 0, clip->duration * 0.5, clip->duration, clip->duration * 2 + 0.25 };
  guint budget = 64;

  g_array_append_vals (times, extra, G_N_ELEMENTS (extra));
  for (guint b = 0; b < clip->bones->len && budget > 0; b++)
    for (int k = 0; k < B_TRACK_N_KINDS && budget > 0; k++)
      {
        const BTrack *track = b_clip_track (clip, b, k);
        guint n = b_track_n_keys (track);
        /* A few segments of each track, spread over it. */
        guint step = MAX (1, n / 4);
        for (guint i = 0; i < n && budget > 0; i += step, budget--)
          {
            double t = b_track_time (track, i), mid = t;
            if (i + 1 < n)
              mid = t + (b_track_time (track, i + 1) - t) * 0.37;
            g_array_append_val (times, t);
            g_array_append_val (times, mid);
          }
      }
}

void
b_fuzz_check_document (const BDocument *doc, const char *what)
{
  g_autofree char *message = NULL;
  const BSkeleton *skeleton = doc->skeleton;
  guint n_bones = b_skeleton_n_bones (skeleton);

  if (!b_document_validate (doc, &message))
    fail (what, "the loader returned an invalid document: %s", message);
  for (guint b = 0; b < n_bones; b++)
    {
      const BBone *bone = b_skeleton_bone (skeleton, b);
      if (!finite_vec3 (bone->rest_translation) || !finite_quat (bone->rest_rotation)
          || !finite_vec3 (bone->rest_scale))
        fail (what, "bone %u: rest transform is not finite", b);
    }
  for (guint c = 0; c < b_document_n_clips (doc); c++)
    {
      const BClip *clip = b_document_clip (doc, c);
      g_autoptr (BPose) pose = b_pose_new (n_bones);
      g_autoptr (BSampleCursor) cursor = b_sample_cursor_new (n_bones);
      g_autoptr (GArray) times = g_array_new (FALSE, FALSE, sizeof (double));

      sample_times (clip, times);
      for (guint i = 0; i < times->len; i++)
        {
          double t = g_array_index (times, double, i);
          b_sample_clip (skeleton, clip, t, -1, cursor, pose);
          check_pose (pose, clip->name, t, what);
        }
      /* Every interpolation the comparison view can force, at one time inside the clip. */
      for (int interp = 0; interp < B_INTERP_N_MODES; interp++)
        {
          double t = clip->duration * 0.61;
          b_sample_clip (skeleton, clip, t, interp, NULL, pose);
          check_pose (pose, clip->name, t, what);
        }
    }
}

static gboolean
is_bare_leaf (const BDocument *doc, guint bone)
{
  guint child;

  if (b_skeleton_children (doc->skeleton, (int)bone, &child, 1) > 0)
    return FALSE;
  for (guint c = 0; c < b_document_n_clips (doc); c++)
    for (int k = 0; k < B_TRACK_N_KINDS; k++)
      if (b_track_n_keys (b_clip_track (b_document_clip (doc, c), bone, k)) > 0)
        return FALSE;
  return TRUE;
}

void
b_fuzz_check_same_structure (const BDocument *a, const BDocument *b, gboolean same_names,
                             const char *what)
{
  guint n = b_skeleton_n_bones (a->skeleton);

  if (n != b_skeleton_n_bones (b->skeleton))
    fail (what, "%u bones became %u", n, b_skeleton_n_bones (b->skeleton));
  for (guint i = 0; i < n; i++)
    {
      const BBone *x = b_skeleton_bone (a->skeleton, i), *y = b_skeleton_bone (b->skeleton, i);
      if (x->parent != y->parent)
        fail (what, "bone %u: parent %d became %d", i, x->parent, y->parent);
      if (same_names && !is_bare_leaf (a, i) && g_strcmp0 (x->name, y->name) != 0)
        fail (what, "bone %u: name \"%s\" became \"%s\"", i, x->name, y->name);
    }
  if (b_document_n_clips (a) != b_document_n_clips (b))
    fail (what, "%u clips became %u", b_document_n_clips (a), b_document_n_clips (b));
  for (guint c = 0; same_names && c < b_document_n_clips (a); c++)
    if (g_strcmp0 (b_document_clip (a, c)->name, b_document_clip (b, c)->name) != 0)
      fail (what, "clip %u: name \"%s\" became \"%s\"", c, b_document_clip (a, c)->name,
            b_document_clip (b, c)->name);
}

static char *scratch;

static void
remove_scratch (void)
{
  g_autoptr (GDir) dir = g_dir_open (scratch, 0, NULL);
  const char *name;

  while (dir != NULL && (name = g_dir_read_name (dir)) != NULL)
    {
      g_autofree char *path = g_build_filename (scratch, name, NULL);
      g_remove (path);
    }
  g_rmdir (scratch);
  g_clear_pointer (&scratch, g_free);
}

const char *
b_fuzz_scratch_folder (void)
{
  if (scratch == NULL)
    {
      g_autofree char *template = NULL;
      const char *base
          = g_file_test ("/dev/shm", G_FILE_TEST_IS_DIR) ? "/dev/shm" : g_get_tmp_dir ();
      template = g_build_filename (base, "broome-fuzz-XXXXXX", NULL);
      scratch = g_mkdtemp (g_steal_pointer (&template));
      if (scratch == NULL)
        fail ("scratch", "cannot make a folder in %s", base);
      atexit (remove_scratch);
    }
  return scratch;
}
