/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the commands: each applied then reverted gives back an equal document, redo gives
 * the applied one again, remove_bone restores exactly, and bad arguments are refused. */
#include <math.h>

#include "command.h"

#define ID b_quat (0, 0, 0, 1)

static BQuat
qy (double rad)
{
  return b_quat (0, sin (rad / 2), 0, cos (rad / 2));
}

static void
key_track (BTrack *track, guint n, double phase)
{
  for (guint i = 0; i < n; i++)
    {
      BKey k = track->kind == B_TRACK_ROTATION ? b_key_rotation (qy (phase + 0.3 * i))
                                               : b_key_vector (b_vec3 (phase, i, 0.5 * i));
      k.interp = (guint8) ((i + (guint) (phase * 10)) % B_INTERP_N_MODES);
      b_track_set_key (track, 0.1 * i, &k);
    }
}

/* Five bones, stored with a parent after its children (spine's parent is hip at 3), and two
 * clips that key most tracks, the spine's in both. */
static BDocument *
fixture (void)
{
  BDocument *doc = b_document_new ();
  b_document_add_bone (doc, "spine", 3, b_vec3 (0, 1, 0), qy (0.1), B_EULER_XYZ); /* 0 */
  b_document_add_bone (doc, "hand.L", 0, b_vec3 (1, 0, 0), ID, B_EULER_ZXY);      /* 1 */
  b_document_add_bone (doc, "head", 0, b_vec3 (0, 1, 0), ID, B_EULER_XYZ);        /* 2 */
  b_document_add_bone (doc, "hip", -1, b_vec3 (0, 1, 0), ID, B_EULER_XYZ);        /* 3 */
  b_document_add_bone (doc, "foot", 3, b_vec3 (0, -1, 0), ID, B_EULER_YXZ);       /* 4 */
  const char *names[] = { "walk", "wave" };
  for (guint c = 0; c < 2; c++)
    {
      BClip *clip = b_clip_new (names[c], 2, 10, 5);
      for (guint b = 0; b < 5; b++)
        {
          key_track (b_clip_track (clip, b, B_TRACK_ROTATION), 2 + b + c, 0.1 * b + c);
          if (b % 2 == 0)
            key_track (b_clip_track (clip, b, B_TRACK_TRANSLATION), 3, b + c);
        }
      b_document_add_clip (doc, clip);
    }
  g_assert_true (b_document_validate (doc, NULL));
  return doc;
}

typedef BCommand *(*MakeCommand) (const BDocument *doc);

static BCommand *
make_set_track (const BDocument *doc)
{
  BTrack *track = b_track_copy (b_clip_track (b_document_clip (doc, 1), 1, B_TRACK_ROTATION));
  BKey k = b_key_rotation (qy (2));
  k.interp = B_INTERP_CUBIC;
  b_track_set_key (track, 0.05, &k);
  b_track_remove_key (track, 0);
  b_track_key (track, 1)->interp = B_INTERP_HOLD;
  return b_command_set_track (1, 1, B_TRACK_ROTATION, track, NULL);
}

static BCommand *
make_set_empty_track (const BDocument *doc)
{
  return b_command_set_track (0, 4, B_TRACK_TRANSLATION, b_track_new (B_TRACK_TRANSLATION),
                              "Delete Keys");
}

static BCommand *
make_add_bone_append (const BDocument *doc)
{
  BBone bone = { .name = "tail",
                 .parent = 3,
                 .rest_translation = { 0, 0, -1 },
                 .rest_rotation = ID,
                 .rest_scale = { 1, 1, 1 },
                 .order = B_EULER_ZYX };
  return b_command_add_bone (&bone, G_MAXUINT);
}

static BCommand *
make_add_bone_insert (const BDocument *doc)
{
  /* At 1, under the spine (0), and before the hip, whose index moves from 3 to 4. */
  BBone bone = { .name = "chest",
                 .parent = 0,
                 .rest_translation = { 0, 0.5, 0 },
                 .rest_rotation = ID,
                 .rest_scale = { 1, 1, 1 },
                 .order = B_EULER_XYZ };
  return b_command_add_bone (&bone, 1);
}

static BCommand *
make_remove_spine (const BDocument *doc)
{
  return b_command_remove_bone (0); /* two children, tracks in both clips, parent at 3 */
}

static BCommand *
make_remove_hip (const BDocument *doc)
{
  return b_command_remove_bone (3); /* a root with two children */
}

static BCommand *
make_remove_leaf (const BDocument *doc)
{
  return b_command_remove_bone (4);
}

static BCommand *
make_rename_bone (const BDocument *doc)
{
  return b_command_rename_bone (2, "skull");
}

static BCommand *
make_reparent_bone (const BDocument *doc)
{
  return b_command_reparent_bone (1, 4);
}

static BCommand *
make_unparent_bone (const BDocument *doc)
{
  return b_command_reparent_bone (0, -1);
}

static BCommand *
make_set_rest (const BDocument *doc)
{
  return b_command_set_rest (4, b_vec3 (0.25, -2, 0), qy (0.7));
}

static BCommand *
make_set_bone_order (const BDocument *doc)
{
  return b_command_set_bone_order (1, B_EULER_rZYZ);
}

static BCommand *
make_add_clip (const BDocument *doc)
{
  BClip *clip = b_clip_new ("jump", 1.5, 24, 5);
  key_track (b_clip_track (clip, 3, B_TRACK_ROTATION), 4, 0.2);
  return b_command_add_clip (clip, 0);
}

static BCommand *
make_add_clip_append (const BDocument *doc)
{
  return b_command_add_clip (b_clip_new ("idle", 1, 10, 5), G_MAXUINT);
}

static BCommand *
make_remove_clip (const BDocument *doc)
{
  return b_command_remove_clip (0);
}

static BCommand *
make_rename_clip (const BDocument *doc)
{
  return b_command_rename_clip (1, "greet");
}

static BCommand *
make_set_clip_props (const BDocument *doc)
{
  return b_command_set_clip_props (0, 3.5, 30, TRUE);
}

static const struct
{
  const char *path;
  MakeCommand make;
  BChange changes;
} commands[] = {
  { "set-track", make_set_track, B_CHANGE_KEYS },
  { "set-track/empty", make_set_empty_track, B_CHANGE_KEYS },
  { "add-bone/append", make_add_bone_append, B_CHANGE_SKELETON },
  { "add-bone/insert", make_add_bone_insert, B_CHANGE_SKELETON },
  { "remove-bone/with-children", make_remove_spine, B_CHANGE_SKELETON },
  { "remove-bone/root", make_remove_hip, B_CHANGE_SKELETON },
  { "remove-bone/leaf", make_remove_leaf, B_CHANGE_SKELETON },
  { "rename-bone", make_rename_bone, B_CHANGE_SKELETON },
  { "reparent-bone", make_reparent_bone, B_CHANGE_SKELETON },
  { "reparent-bone/root", make_unparent_bone, B_CHANGE_SKELETON },
  { "set-rest", make_set_rest, B_CHANGE_SKELETON },
  { "set-bone-order", make_set_bone_order, B_CHANGE_SKELETON },
  { "add-clip", make_add_clip, B_CHANGE_CLIPS },
  { "add-clip/append", make_add_clip_append, B_CHANGE_CLIPS },
  { "remove-clip", make_remove_clip, B_CHANGE_CLIPS },
  { "rename-clip", make_rename_clip, B_CHANGE_CLIPS },
  { "set-clip-props", make_set_clip_props, B_CHANGE_CLIPS },
};

/* apply, revert, apply, revert: the document alternates between exactly two states, the
 * applied one differs from the original and stays valid. */
static void
test_round_trip (gconstpointer data)
{
  guint index = GPOINTER_TO_UINT (data);
  g_autoptr (BDocument) doc = fixture ();
  g_autoptr (BDocument) before = b_document_copy (doc);
  g_autoptr (BCommand) cmd = commands[index].make (doc);
  g_autofree char *message = NULL;

  g_assert_nonnull (cmd);
  g_assert_cmpstr (cmd->label, !=, "");
  g_assert_true ((cmd->changes & commands[index].changes) != 0);
  g_assert_true (b_command_check (cmd, doc));

  b_command_apply (cmd, doc);
  g_assert_false (b_document_equal (doc, before));
  if (!b_document_validate (doc, &message))
    g_error ("%s: %s", commands[index].path, message);
  g_autoptr (BDocument) after = b_document_copy (doc);

  b_command_revert (cmd, doc);
  g_assert_true (b_document_equal (doc, before));
  g_assert_true (b_document_validate (doc, NULL));
  b_command_apply (cmd, doc);
  g_assert_true (b_document_equal (doc, after));
  b_command_revert (cmd, doc);
  g_assert_true (b_document_equal (doc, before));
  /* The evaluation order comes back too (it follows from the parents). */
  g_assert_cmpmem (doc->skeleton->eval_order->data, doc->skeleton->eval_order->len * sizeof (guint),
                   before->skeleton->eval_order->data,
                   before->skeleton->eval_order->len * sizeof (guint));
}

/* Freed while applied: the command owns whatever it took out of the document. */
static void
test_free_applied (void)
{
  for (guint i = 0; i < G_N_ELEMENTS (commands); i++)
    {
      g_autoptr (BDocument) doc = fixture ();
      BCommand *cmd = commands[i].make (doc);
      b_command_apply (cmd, doc);
      b_command_free (cmd);
      g_assert_true (b_document_validate (doc, NULL));
    }
}

static const char *
parent_name (const BDocument *doc, const char *name)
{
  int i = b_skeleton_find (doc->skeleton, name);
  g_assert_cmpint (i, >=, 0);
  int p = b_skeleton_bone (doc->skeleton, (guint) i)->parent;
  return p < 0 ? NULL : b_skeleton_bone (doc->skeleton, (guint) p)->name;
}

static void
test_remove_bone_effect (void)
{
  g_autoptr (BDocument) doc = fixture ();
  BTrack *foot_walk = b_clip_track (b_document_clip (doc, 0), 4, B_TRACK_ROTATION);
  g_autoptr (BCommand) cmd = b_command_remove_bone (0);

  b_command_apply (cmd, doc);
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, 4);
  g_assert_cmpint (b_skeleton_find (doc->skeleton, "spine"), ==, -1);
  g_assert_cmpstr (parent_name (doc, "hand.L"), ==, "hip");
  g_assert_cmpstr (parent_name (doc, "head"), ==, "hip");
  g_assert_cmpstr (parent_name (doc, "foot"), ==, "hip");
  g_assert_null (parent_name (doc, "hip"));
  for (guint c = 0; c < 2; c++)
    g_assert_cmpuint (b_document_clip (doc, c)->bones->len, ==, 4);
  /* The other bones' tracks moved down with them. */
  g_assert_true (b_clip_track (b_document_clip (doc, 0), 3, B_TRACK_ROTATION) == foot_walk);

  b_command_revert (cmd, doc);
  g_assert_cmpstr (b_skeleton_bone (doc->skeleton, 0)->name, ==, "spine");
  g_assert_cmpstr (parent_name (doc, "hand.L"), ==, "spine");
  g_assert_cmpstr (parent_name (doc, "spine"), ==, "hip");
  g_assert_cmpuint (b_track_n_keys (b_clip_track (b_document_clip (doc, 1), 0, B_TRACK_ROTATION)),
                    ==, 3);
}

static void
test_add_bone_effect (void)
{
  g_autoptr (BDocument) doc = fixture ();
  g_autoptr (BCommand) cmd = make_add_bone_insert (doc);

  b_command_apply (cmd, doc);
  g_assert_cmpstr (b_skeleton_bone (doc->skeleton, 1)->name, ==, "chest");
  g_assert_cmpstr (parent_name (doc, "chest"), ==, "spine");
  g_assert_cmpstr (parent_name (doc, "spine"), ==, "hip");
  g_assert_cmpstr (parent_name (doc, "foot"), ==, "hip");
  for (guint c = 0; c < 2; c++)
    {
      const BClip *clip = b_document_clip (doc, c);
      g_assert_cmpuint (clip->bones->len, ==, 6);
      for (guint k = 0; k < B_TRACK_N_KINDS; k++)
        g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 1, (BTrackKind) k)), ==, 0);
    }
}

static void
expect_refused (BDocument *doc, BCommand *cmd)
{
  g_autoptr (BDocument) before = b_document_copy (doc);
  g_assert_nonnull (cmd);
  g_assert_false (b_command_check (cmd, doc));
  b_command_free (cmd);
  g_assert_true (b_document_equal (doc, before));
}

static void
test_check_refuses (void)
{
  g_autoptr (BDocument) doc = fixture ();

  /* Parent cycles: the hip under its grandchild, a bone under itself. */
  expect_refused (doc, b_command_reparent_bone (3, 1));
  expect_refused (doc, b_command_reparent_bone (3, 0));
  expect_refused (doc, b_command_reparent_bone (2, 2));
  expect_refused (doc, b_command_reparent_bone (2, 5));
  expect_refused (doc, b_command_reparent_bone (5, -1));
  /* Names stay unique and non-empty. */
  expect_refused (doc, b_command_rename_bone (2, "hip"));
  expect_refused (doc, b_command_rename_bone (2, ""));
  expect_refused (doc, b_command_rename_bone (9, "tail"));
  expect_refused (doc, b_command_rename_clip (0, "wave"));
  expect_refused (doc, b_command_rename_clip (2, "run"));
  BBone dup = { .name = "foot", .parent = -1, .rest_rotation = ID, .order = B_EULER_XYZ };
  expect_refused (doc, b_command_add_bone (&dup, G_MAXUINT));
  BBone far = { .name = "tail", .parent = -1, .rest_rotation = ID, .order = B_EULER_XYZ };
  expect_refused (doc, b_command_add_bone (&far, 7));
  BBone orphan = { .name = "tail", .parent = 6, .rest_rotation = ID, .order = B_EULER_XYZ };
  expect_refused (doc, b_command_add_bone (&orphan, G_MAXUINT));
  /* Indices. */
  expect_refused (doc, b_command_remove_bone (5));
  expect_refused (doc, b_command_set_rest (5, b_vec3 (0, 0, 0), ID));
  expect_refused (doc, b_command_set_bone_order (5, B_EULER_XYZ));
  expect_refused (
      doc, b_command_set_track (2, 0, B_TRACK_ROTATION, b_track_new (B_TRACK_ROTATION), NULL));
  expect_refused (
      doc, b_command_set_track (0, 5, B_TRACK_ROTATION, b_track_new (B_TRACK_ROTATION), NULL));
  expect_refused (doc, b_command_set_clip_props (2, 1, 10, FALSE));
  expect_refused (doc, b_command_remove_clip (2));
  /* Clips: one per bone, unique names, and the last one stays. */
  expect_refused (doc, b_command_add_clip (b_clip_new ("run", 1, 10, 4), G_MAXUINT));
  expect_refused (doc, b_command_add_clip (b_clip_new ("walk", 1, 10, 5), G_MAXUINT));
  expect_refused (doc, b_command_add_clip (b_clip_new ("run", 1, 10, 5), 3));
  g_autoptr (BCommand) remove = b_command_remove_clip (1);
  b_command_apply (remove, doc);
  expect_refused (doc, b_command_remove_clip (0));

  /* And what is allowed still is. */
  g_autoptr (BCommand) ok = b_command_rename_bone (2, "head");
  g_assert_true (b_command_check (ok, doc));
  g_autoptr (BCommand) up = b_command_reparent_bone (1, 3);
  g_assert_true (b_command_check (up, doc));
}

static void
test_constructors_refuse (void)
{
  BBone unnamed = { .name = NULL, .parent = -1, .rest_rotation = ID, .order = B_EULER_XYZ };

  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*assertion*failed*");
  g_assert_null (b_command_rename_bone (0, NULL));
  g_test_assert_expected_messages ();
  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*assertion*failed*");
  g_assert_null (b_command_add_bone (&unnamed, 0));
  g_test_assert_expected_messages ();
  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*assertion*failed*");
  g_assert_null (b_command_set_clip_props (0, 0, 10, FALSE));
  g_test_assert_expected_messages ();
  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*assertion*failed*");
  g_assert_null (b_command_set_clip_props (0, 1, NAN, FALSE));
  g_test_assert_expected_messages ();
  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*assertion*failed*");
  g_assert_null (b_command_set_rest (0, b_vec3 (0, INFINITY, 0), ID));
  g_test_assert_expected_messages ();
  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*assertion*failed*");
  g_assert_null (b_command_set_bone_order (0, (BEulerOrder) 40));
  g_test_assert_expected_messages ();
  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*assertion*failed*");
  g_assert_null (b_command_reparent_bone (0, -2));
  g_test_assert_expected_messages ();
}

static void
test_merge (void)
{
  g_autoptr (BDocument) doc = fixture ();
  g_autoptr (BDocument) before = b_document_copy (doc);

  /* Two edits of one track: one revert undoes both. */
  BCommand *a = make_set_track (doc);
  b_command_apply (a, doc);
  BTrack *second = b_track_copy (b_clip_track (b_document_clip (doc, 1), 1, B_TRACK_ROTATION));
  b_track_remove_key (second, 0);
  BCommand *b = b_command_set_track (1, 1, B_TRACK_ROTATION, second, NULL);
  b_command_apply (b, doc);
  g_autoptr (BDocument) final = b_document_copy (doc);
  g_assert_true (a->klass->merge (a, b));
  b_command_free (b);
  b_command_revert (a, doc);
  g_assert_true (b_document_equal (doc, before));
  b_command_apply (a, doc);
  g_assert_true (b_document_equal (doc, final));

  /* Another track does not merge. */
  BCommand *c = make_set_empty_track (doc);
  g_assert_false (a->klass->merge (a, c));
  b_command_free (c);
  b_command_free (a);

  /* Renames of one bone merge; of another they do not. */
  g_autoptr (BDocument) doc2 = fixture ();
  BCommand *r1 = b_command_rename_bone (2, "sk");
  BCommand *r2 = b_command_rename_bone (2, "skull");
  BCommand *r3 = b_command_rename_bone (1, "hand.R");
  b_command_apply (r1, doc2);
  b_command_apply (r2, doc2);
  g_assert_true (r1->klass->merge (r1, r2));
  g_assert_false (r1->klass->merge (r1, r3));
  g_assert_cmpstr (b_skeleton_bone (doc2->skeleton, 2)->name, ==, "skull");
  b_command_revert (r1, doc2);
  g_assert_cmpstr (b_skeleton_bone (doc2->skeleton, 2)->name, ==, "head");
  b_command_apply (r1, doc2);
  g_assert_cmpstr (b_skeleton_bone (doc2->skeleton, 2)->name, ==, "skull");
  b_command_free (r1);
  b_command_free (r2);
  b_command_free (r3);

  /* Commands that restore structure never merge. */
  BCommand *rm = b_command_remove_bone (0);
  g_assert_null (rm->klass->merge);
  b_command_free (rm);
}

static void
test_labels (void)
{
  /* The tests run in the C locale: the untranslated labels. */
  static const struct
  {
    MakeCommand make;
    const char *label;
  } labels[] = {
    { make_set_track, "Edit Keys" },      { make_set_empty_track, "Delete Keys" },
    { make_add_bone_append, "Add Bone" }, { make_remove_leaf, "Remove Bone" },
    { make_rename_bone, "Rename Bone" },  { make_reparent_bone, "Reparent Bone" },
    { make_set_rest, "Set Rest Pose" },   { make_set_bone_order, "Change Rotation Order" },
    { make_add_clip, "Add Clip" },        { make_remove_clip, "Remove Clip" },
    { make_rename_clip, "Rename Clip" },  { make_set_clip_props, "Change Clip Settings" },
  };
  g_autoptr (BDocument) doc = fixture ();

  for (guint i = 0; i < G_N_ELEMENTS (labels); i++)
    {
      g_autoptr (BCommand) cmd = labels[i].make (doc);
      g_assert_cmpstr (cmd->label, ==, labels[i].label);
    }

  guint t1 = b_command_new_merge_tag ();
  guint t2 = b_command_new_merge_tag ();
  g_assert_cmpuint (t1, !=, 0);
  g_assert_cmpuint (t2, !=, 0);
  g_assert_cmpuint (t1, !=, t2);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  for (guint i = 0; i < G_N_ELEMENTS (commands); i++)
    {
      g_autofree char *path = g_strdup_printf ("/core/command/round-trip/%s", commands[i].path);
      g_test_add_data_func (path, GUINT_TO_POINTER (i), test_round_trip);
    }
  g_test_add_func ("/core/command/free-applied", test_free_applied);
  g_test_add_func ("/core/command/remove-bone/effect", test_remove_bone_effect);
  g_test_add_func ("/core/command/add-bone/effect", test_add_bone_effect);
  g_test_add_func ("/core/command/check-refuses", test_check_refuses);
  g_test_add_func ("/core/command/constructors-refuse", test_constructors_refuse);
  g_test_add_func ("/core/command/merge", test_merge);
  g_test_add_func ("/core/command/labels", test_labels);

  return g_test_run ();
}
