/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeDocument without a display: the pose follows time, clip and edits; selection and clip
 * are clamped when commands remove what they point at; undo state, modified flag and signals;
 * the shared rename/reparent checks; replacing the document. */

#include "config.h"

#include <math.h>

#include "broome-document.h"
#include "test-ui-common.h"

typedef struct
{
  BroomeDocument *document;
  guint changed;
  guint last_changes;
  guint pose_changed;
  guint replaced;
} Fixture;

static void
on_changed (BroomeDocument *document, guint changes, Fixture *f)
{
  f->changed++;
  f->last_changes = changes;
}

static void
on_pose_changed (BroomeDocument *document, Fixture *f)
{
  f->pose_changed++;
}

static void
on_replaced (BroomeDocument *document, Fixture *f)
{
  f->replaced++;
}

static void
fixture_set_up (Fixture *f, gconstpointer data)
{
  f->document = broome_document_new (test_demo (), NULL);
  g_signal_connect (f->document, "changed", G_CALLBACK (on_changed), f);
  g_signal_connect (f->document, "pose-changed", G_CALLBACK (on_pose_changed), f);
  g_signal_connect (f->document, "replaced", G_CALLBACK (on_replaced), f);
}

static void
fixture_tear_down (Fixture *f, gconstpointer data)
{
  g_assert_finalize_object (f->document);
}

/* The first keyed bone of the current clip and one of its key times after the first. */
static gboolean
find_keyed_bone (BroomeDocument *document, guint *bone, double *t)
{
  const BClip *clip = broome_document_get_clip (document);

  for (guint b = 0; b < clip->bones->len; b++)
    {
      const BTrack *track = b_clip_track (clip, b, B_TRACK_ROTATION);
      if (b_track_n_keys (track) >= 2)
        {
          *bone = b;
          *t = b_track_time (track, 1);
          return TRUE;
        }
    }
  return FALSE;
}

static void
test_pose_follows_time (Fixture *f, gconstpointer data)
{
  const BSkeleton *skeleton = broome_document_get_skeleton (f->document);
  g_autoptr (BPose) expected = b_pose_new (b_skeleton_n_bones (skeleton));
  const BClip *clip = broome_document_get_clip (f->document);
  const BPose *pose;
  guint bone = 0, before;
  double t = 0;

  g_assert_true (find_keyed_bone (f->document, &bone, &t));
  before = f->pose_changed;
  broome_document_set_current_time (f->document, t);
  g_assert_cmpuint (f->pose_changed, ==, before + 1);
  g_assert_cmpfloat (broome_document_get_current_time (f->document), ==, t);

  /* The document's pose is what sampling the clip gives, independently computed. */
  b_sample_clip (skeleton, clip, b_clip_map_time (clip, t), -1, NULL, expected);
  pose = broome_document_get_pose (f->document);
  for (guint b = 0; b < pose->n_bones; b++)
    g_assert_cmpfloat (b_quat_angle_between (pose->local[b].rotation, expected->local[b].rotation),
                       <, 1e-12);

  /* Setting the same time again is no change; out-of-range times clamp. */
  before = f->pose_changed;
  broome_document_set_current_time (f->document, t);
  g_assert_cmpuint (f->pose_changed, ==, before);
  broome_document_set_current_time (f->document, clip->duration + 10);
  g_assert_cmpfloat (broome_document_get_current_time (f->document), ==, clip->duration);
  broome_document_set_current_time (f->document, -3);
  g_assert_cmpfloat (broome_document_get_current_time (f->document), ==, 0);
}

static void
test_clip_change_resamples (Fixture *f, gconstpointer data)
{
  const BDocument *model = broome_document_get_model (f->document);
  guint before;

  g_assert_cmpuint (b_document_n_clips (model), >=, 2);
  broome_document_set_current_time (f->document, 0.5);
  before = f->pose_changed;
  broome_document_set_current_clip (f->document, 1);
  g_assert_cmpuint (broome_document_get_current_clip (f->document), ==, 1);
  g_assert_cmpuint (f->pose_changed, >, before);
  g_assert_true (broome_document_get_clip (f->document) == b_document_clip (model, 1));
  g_assert_cmpfloat (broome_document_get_current_time (f->document), <=,
                     b_document_clip (model, 1)->duration);
}

static void
test_undo_state_and_modified (Fixture *f, gconstpointer data)
{
  const BSkeleton *skeleton = broome_document_get_skeleton (f->document);
  g_autofree char *old_name = g_strdup (b_skeleton_bone (skeleton, 1)->name);
  g_autoptr (GError) error = NULL;

  g_assert_false (broome_document_get_modified (f->document));
  g_assert_false (broome_document_can_undo (f->document));

  g_assert_true (broome_document_rename_bone (f->document, 1, "  renamed  ", &error));
  g_assert_no_error (error);
  g_assert_cmpstr (b_skeleton_bone (skeleton, 1)->name, ==, "renamed");
  g_assert_cmpuint (f->last_changes & B_CHANGE_SKELETON, !=, 0);
  g_assert_true (broome_document_get_modified (f->document));
  g_assert_true (broome_document_can_undo (f->document));
  g_assert_nonnull (broome_document_get_undo_label (f->document));

  g_assert_true (broome_document_undo (f->document));
  g_assert_cmpstr (b_skeleton_bone (skeleton, 1)->name, ==, old_name);
  g_assert_false (broome_document_get_modified (f->document));
  g_assert_true (broome_document_can_redo (f->document));

  g_assert_true (broome_document_redo (f->document));
  broome_document_mark_saved (f->document);
  g_assert_false (broome_document_get_modified (f->document));
  g_assert_true (broome_document_undo (f->document));
  g_assert_true (broome_document_get_modified (f->document));
}

static void
test_refusals (Fixture *f, gconstpointer data)
{
  const BSkeleton *skeleton = broome_document_get_skeleton (f->document);
  g_autofree char *taken = g_strdup (b_skeleton_bone (skeleton, 2)->name);
  g_autoptr (GError) error = NULL;
  guint changed = f->changed;
  int root = -1;
  guint leaf;

  g_assert_false (broome_document_rename_bone (f->document, 1, taken, &error));
  g_assert_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA);
  g_assert_nonnull (strstr (error->message, taken));
  g_clear_error (&error);
  g_assert_false (broome_document_rename_bone (f->document, 1, "   ", &error));
  g_assert_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA);
  g_clear_error (&error);

  /* A root under one of its descendants is a cycle; under itself too. */
  for (guint b = 0; b < b_skeleton_n_bones (skeleton) && root < 0; b++)
    if (b_skeleton_bone (skeleton, b)->parent < 0)
      root = (int)b;
  g_assert_cmpint (root, >=, 0);
  leaf = 0;
  for (guint b = 0; b < b_skeleton_n_bones (skeleton); b++)
    if (b_skeleton_is_ancestor (skeleton, (guint)root, b))
      leaf = b;
  g_assert_false (broome_document_reparent_bone (f->document, (guint)root, (int)leaf, &error));
  g_assert_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA);
  g_clear_error (&error);
  g_assert_false (broome_document_reparent_bone (f->document, (guint)root, root, &error));
  g_clear_error (&error);
  g_assert_cmpuint (f->changed, ==, changed);
  g_assert_false (broome_document_can_undo (f->document));

  /* A legal reparent goes through, and undoes. */
  g_assert_true (broome_document_reparent_bone (f->document, leaf, -1, &error));
  g_assert_no_error (error);
  g_assert_cmpint (b_skeleton_bone (skeleton, leaf)->parent, ==, -1);
  g_assert_true (broome_document_undo (f->document));
  g_assert_cmpint (b_skeleton_bone (skeleton, leaf)->parent, >=, 0);
}

/* Removing the selected bone (the last one) clears the selection before anyone hears. */
static void
test_selection_clamped (Fixture *f, gconstpointer data)
{
  const BSkeleton *skeleton = broome_document_get_skeleton (f->document);
  guint n = b_skeleton_n_bones (skeleton);

  broome_document_set_selected_bone (f->document, (int)n - 1);
  broome_document_push (f->document, b_command_remove_bone (n - 1));
  g_assert_cmpuint (b_skeleton_n_bones (skeleton), ==, n - 1);
  g_assert_cmpint (broome_document_get_selected_bone (f->document), ==, -1);
  g_assert_cmpuint (broome_document_get_pose (f->document)->n_bones, ==, n - 1);

  g_assert_true (broome_document_undo (f->document));
  g_assert_cmpuint (broome_document_get_pose (f->document)->n_bones, ==, n);
}

static void
test_replace (Fixture *f, gconstpointer data)
{
  g_autoptr (BDocument) other = b_document_new ();
  g_autoptr (GFile) file = g_file_new_for_path ("/tmp/other.broome");
  g_autofree char *title = NULL;

  b_document_add_bone (other, "root", -1, b_vec3 (0, 0, 0), b_quat_identity (), B_EULER_XYZ);
  b_document_add_clip (other, b_clip_new ("idle", 2.0, 10.0, 1));
  broome_document_set_selected_bone (f->document, 3);
  broome_document_set_current_time (f->document, 0.3);
  broome_document_rename_bone (f->document, 1, "edited", NULL);

  broome_document_replace (f->document, g_steal_pointer (&other), file);
  g_assert_cmpuint (f->replaced, ==, 1);
  g_assert_cmpuint (b_skeleton_n_bones (broome_document_get_skeleton (f->document)), ==, 1);
  g_assert_cmpint (broome_document_get_selected_bone (f->document), ==, -1);
  g_assert_cmpfloat (broome_document_get_current_time (f->document), ==, 0);
  g_assert_false (broome_document_get_modified (f->document));
  g_assert_false (broome_document_can_undo (f->document));
  g_assert_cmpuint (broome_document_get_pose (f->document)->n_bones, ==, 1);
  title = broome_document_dup_title (f->document);
  g_assert_cmpstr (title, ==, "other.broome");
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

#define ADD(path, fn) g_test_add (path, Fixture, NULL, fixture_set_up, fn, fixture_tear_down)
  ADD ("/ui/document/pose-follows-time", test_pose_follows_time);
  ADD ("/ui/document/clip-change-resamples", test_clip_change_resamples);
  ADD ("/ui/document/undo-state-and-modified", test_undo_state_and_modified);
  ADD ("/ui/document/refusals", test_refusals);
  ADD ("/ui/document/selection-clamped", test_selection_clamped);
  ADD ("/ui/document/replace", test_replace);
#undef ADD
  return g_test_run ();
}
