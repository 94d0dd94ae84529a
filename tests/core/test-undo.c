/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the undo stack, in the style of GTK's text-history tests: tables of actions (push,
 * undo, redo, begin, end, save), each row with the state expected after it. */
#include <math.h>

#include "undo.h"

#define START 0.5 /* the clip's duration before any action */

typedef enum
{
  PUSH,      /* set the clip's duration to value, with merge tag slot tag (0: none) */
  UNDO,      /* b_undo_stack_undo returns TRUE */
  REDO,      /* b_undo_stack_redo returns TRUE */
  UNDO_NONE, /* b_undo_stack_undo returns FALSE */
  REDO_NONE, /* b_undo_stack_redo returns FALSE */
  BEGIN,     /* begin a group labelled "Group" */
  END,
  SAVE,
} Do;

typedef struct
{
  Do what;
  double value;
  guint tag;
  /* expected afterwards */
  gboolean can_undo;
  gboolean can_redo;
  gboolean modified;
  double duration;
  const char *undo_label; /* NULL: not checked */
} Action;

#define T TRUE
#define F FALSE
#define N_TAGS 4

static BDocument *
one_clip_document (void)
{
  BDocument *doc = b_document_new ();
  b_document_add_bone (doc, "root", -1, b_vec3 (0, 0, 0), b_quat (0, 0, 0, 1), B_EULER_XYZ);
  b_document_add_clip (doc, b_clip_new ("walk", START, 10, 1));
  return doc;
}

static void
run_actions (const Action *actions, guint n)
{
  g_autoptr (BDocument) doc = one_clip_document ();
  BUndoStack *stack = b_undo_stack_new (doc, NULL, NULL);
  guint tags[N_TAGS] = { 0 };

  for (guint t = 1; t < N_TAGS; t++)
    tags[t] = b_command_new_merge_tag ();
  g_assert_false (b_undo_stack_can_undo (stack));
  g_assert_false (b_undo_stack_can_redo (stack));
  g_assert_false (b_undo_stack_is_modified (stack));

  for (guint i = 0; i < n; i++)
    {
      const Action *a = &actions[i];
      BCommand *cmd;

      switch (a->what)
        {
        case PUSH:
          cmd = b_command_set_clip_props (0, a->value, 10, FALSE);
          b_command_set_merge_tag (cmd, tags[a->tag]);
          b_undo_stack_push (stack, cmd);
          break;
        case UNDO:
          g_assert_true (b_undo_stack_undo (stack));
          break;
        case REDO:
          g_assert_true (b_undo_stack_redo (stack));
          break;
        case UNDO_NONE:
          g_assert_false (b_undo_stack_undo (stack));
          break;
        case REDO_NONE:
          g_assert_false (b_undo_stack_redo (stack));
          break;
        case BEGIN:
          b_undo_stack_begin_group (stack, "Group");
          break;
        case END:
          b_undo_stack_end_group (stack);
          break;
        case SAVE:
          b_undo_stack_mark_saved (stack);
          break;
        default:
          g_assert_not_reached ();
        }

      if (b_undo_stack_can_undo (stack) != a->can_undo
          || b_undo_stack_can_redo (stack) != a->can_redo
          || b_undo_stack_is_modified (stack) != a->modified
          || b_document_clip (doc, 0)->duration != a->duration)
        g_error ("action %u: can_undo %d can_redo %d modified %d duration %g, expected "
                 "%d %d %d %g",
                 i, b_undo_stack_can_undo (stack), b_undo_stack_can_redo (stack),
                 b_undo_stack_is_modified (stack), b_document_clip (doc, 0)->duration, a->can_undo,
                 a->can_redo, a->modified, a->duration);
      if (a->undo_label)
        g_assert_cmpstr (b_undo_stack_undo_label (stack), ==, a->undo_label);
      if (!a->can_undo)
        g_assert_null (b_undo_stack_undo_label (stack));
      if (!a->can_redo)
        g_assert_null (b_undo_stack_redo_label (stack));
    }
  b_undo_stack_free (stack);
}

#define RUN(table) run_actions (table, G_N_ELEMENTS (table))

static void
test_basic (void)
{
  static const Action actions[] = {
    { PUSH, 1, 0, T, F, T, 1, "Change Clip Settings" },
    { PUSH, 2, 0, T, F, T, 2 },
    { UNDO, 0, 0, T, T, T, 1 },
    { UNDO, 0, 0, F, T, F, START },
    { UNDO_NONE, 0, 0, F, T, F, START },
    { REDO, 0, 0, T, T, T, 1 },
    { REDO, 0, 0, T, F, T, 2 },
    { REDO_NONE, 0, 0, T, F, T, 2 },
    { UNDO, 0, 0, T, T, T, 1 },
    /* A push drops the redo history. */
    { PUSH, 3, 0, T, F, T, 3 },
    { REDO_NONE, 0, 0, T, F, T, 3 },
    { UNDO, 0, 0, T, T, T, 1 },
    { UNDO, 0, 0, F, T, F, START },
    { REDO, 0, 0, T, T, T, 1 },
    { REDO, 0, 0, T, F, T, 3 },
  };
  RUN (actions);
}

static void
test_merge (void)
{
  static const Action actions[] = {
    { PUSH, 1, 1, T, F, T, 1 },
    { PUSH, 2, 1, T, F, T, 2 },
    { PUSH, 3, 1, T, F, T, 3 },
    /* Another tag is another step. */
    { PUSH, 4, 2, T, F, T, 4 },
    { UNDO, 0, 0, T, T, T, 3 },
    /* The three merged pushes are one. */
    { UNDO, 0, 0, F, T, F, START },
    { REDO, 0, 0, T, T, T, 3 },
    /* Nothing merges across an undo or redo. */
    { PUSH, 5, 1, T, F, T, 5 },
    { UNDO, 0, 0, T, T, T, 3 },
    { REDO, 0, 0, T, F, T, 5 },
    /* Untagged pushes never merge. */
    { PUSH, 6, 0, T, F, T, 6 },
    { PUSH, 7, 0, T, F, T, 7 },
    { UNDO, 0, 0, T, T, T, 6 },
    { UNDO, 0, 0, T, T, T, 5 },
  };
  RUN (actions);
}

static void
test_merge_after_undo (void)
{
  static const Action actions[] = {
    { PUSH, 1, 1, T, F, T, 1 },
    { PUSH, 2, 1, T, F, T, 2 },
    { UNDO, 0, 0, F, T, F, START },
    /* The first push after the undo starts a step the next ones may merge into. */
    { PUSH, 3, 1, T, F, T, 3 },
    { PUSH, 4, 1, T, F, T, 4 },
    { UNDO, 0, 0, F, T, F, START },
    { REDO, 0, 0, T, F, T, 4 },
  };
  RUN (actions);
}

static void
test_saved (void)
{
  static const Action actions[] = {
    { SAVE, 0, 0, F, F, F, START },
    { PUSH, 1, 0, T, F, T, 1 },
    { SAVE, 0, 0, T, F, F, 1 },
    { PUSH, 2, 0, T, F, T, 2 },
    { UNDO, 0, 0, T, T, F, 1 },
    { UNDO, 0, 0, F, T, T, START },
    { REDO, 0, 0, T, T, F, 1 },
    { REDO, 0, 0, T, F, T, 2 },
    { SAVE, 0, 0, T, F, F, 2 },
    { UNDO, 0, 0, T, T, T, 1 },
    /* The saved state was in the redo history: it is gone for good. */
    { PUSH, 3, 0, T, F, T, 3 },
    { UNDO, 0, 0, T, T, T, 1 },
    { UNDO, 0, 0, F, T, T, START },
    { REDO, 0, 0, T, T, T, 1 },
    { REDO, 0, 0, T, F, T, 3 },
    /* Saving in the middle of the history. */
    { UNDO, 0, 0, T, T, T, 1 },
    { SAVE, 0, 0, T, T, F, 1 },
    { REDO, 0, 0, T, F, T, 3 },
    { UNDO, 0, 0, T, T, F, 1 },
  };
  RUN (actions);
}

/* A tagged push right after a save must not merge into the saved step: undo would then skip
 * the saved state and the marker would lie. */
static void
test_saved_merge (void)
{
  static const Action actions[] = {
    { PUSH, 1, 1, T, F, T, 1 },
    { SAVE, 0, 0, T, F, F, 1 },
    { PUSH, 2, 1, T, F, T, 2 },
    /* After the save, merging resumes with the new step. */
    { PUSH, 3, 1, T, F, T, 3 },
    { UNDO, 0, 0, T, T, F, 1 },
    { UNDO, 0, 0, F, T, T, START },
    { REDO, 0, 0, T, T, F, 1 },
    { REDO, 0, 0, T, F, T, 3 },
    /* Saved, then undone to the saved state's predecessor and redone: no merge either. */
    { SAVE, 0, 0, T, F, F, 3 },
    { UNDO, 0, 0, T, T, T, 1 },
    { REDO, 0, 0, T, F, F, 3 },
    { PUSH, 4, 1, T, F, T, 4 },
    { UNDO, 0, 0, T, T, F, 3 },
  };
  RUN (actions);
}

static void
test_groups (void)
{
  static const Action actions[] = {
    { PUSH, 1, 0, T, F, T, 1 },
    { BEGIN, 0, 0, F, F, T, 1 },
    { PUSH, 2, 0, F, F, T, 2 },
    { PUSH, 3, 0, F, F, T, 3 },
    { END, 0, 0, T, F, T, 3, "Group" },
    { UNDO, 0, 0, T, T, T, 1, "Change Clip Settings" },
    { REDO, 0, 0, T, F, T, 3, "Group" },
    /* Nested: only the outermost pair makes a step. */
    { BEGIN, 0, 0, F, F, T, 3 },
    { PUSH, 4, 0, F, F, T, 4 },
    { BEGIN, 0, 0, F, F, T, 4 },
    { PUSH, 5, 0, F, F, T, 5 },
    { END, 0, 0, F, F, T, 5 },
    { PUSH, 6, 0, F, F, T, 6 },
    { END, 0, 0, T, F, T, 6, "Group" },
    { UNDO, 0, 0, T, T, T, 3 },
    { UNDO, 0, 0, T, T, T, 1 },
    { UNDO, 0, 0, F, T, F, START },
    { REDO, 0, 0, T, T, T, 1 },
    { REDO, 0, 0, T, T, T, 3 },
    { REDO, 0, 0, T, F, T, 6 },
    /* An empty group records nothing. */
    { BEGIN, 0, 0, F, F, T, 6 },
    { END, 0, 0, T, F, T, 6, "Group" },
    { UNDO, 0, 0, T, T, T, 3 },
  };
  RUN (actions);
}

static void
test_group_saved (void)
{
  static const Action actions[] = {
    { SAVE, 0, 0, F, F, F, START },
    { BEGIN, 0, 0, F, F, F, START },
    /* The open group already changed the document. */
    { PUSH, 1, 0, F, F, T, 1 },
    { END, 0, 0, T, F, T, 1 },
    { UNDO, 0, 0, F, T, F, START },
    { REDO, 0, 0, T, F, T, 1 },
  };
  RUN (actions);
}

static void
test_group_merge (void)
{
  static const Action actions[] = {
    /* A tagged group merges into the tagged group before it... */
    { BEGIN, 0, 0, F, F, F, START },
    { PUSH, 1, 1, F, F, T, 1 },
    { END, 0, 0, T, F, T, 1 },
    { BEGIN, 0, 0, F, F, T, 1 },
    { PUSH, 2, 1, F, F, T, 2 },
    { END, 0, 0, T, F, T, 2 },
    { UNDO, 0, 0, F, T, F, START },
    { REDO, 0, 0, T, F, T, 2 },
    /* ...not after a redo, not with another tag, not across different lengths. */
    { BEGIN, 0, 0, F, F, T, 2 },
    { PUSH, 3, 1, F, F, T, 3 },
    { END, 0, 0, T, F, T, 3 },
    { BEGIN, 0, 0, F, F, T, 3 },
    { PUSH, 4, 2, F, F, T, 4 },
    { END, 0, 0, T, F, T, 4 },
    { BEGIN, 0, 0, F, F, T, 4 },
    { PUSH, 5, 2, F, F, T, 5 },
    { PUSH, 6, 2, F, F, T, 6 },
    { END, 0, 0, T, F, T, 6 },
    { UNDO, 0, 0, T, T, T, 4 },
    { UNDO, 0, 0, T, T, T, 3 },
    { UNDO, 0, 0, T, T, T, 2 },
  };
  RUN (actions);
}

/* A multi-key drag: every motion is a group moving keys on two tracks with one tag. The whole
 * drag undoes in one step and redoes to its end. */
static void
test_drag_two_tracks (void)
{
  g_autoptr (BDocument) doc = b_document_new ();
  b_document_add_bone (doc, "a", -1, b_vec3 (0, 0, 0), b_quat (0, 0, 0, 1), B_EULER_XYZ);
  b_document_add_bone (doc, "b", 0, b_vec3 (0, 1, 0), b_quat (0, 0, 0, 1), B_EULER_XYZ);
  BClip *clip = b_clip_new ("walk", 1, 10, 2);
  b_document_add_clip (doc, clip);
  for (guint b = 0; b < 2; b++)
    for (guint i = 0; i < 3; i++)
      {
        BKey k = b_key_vector (b_vec3 (b, i, 0));
        b_track_set_key (b_clip_track (clip, b, B_TRACK_TRANSLATION), 0.1 * i, &k);
      }
  g_autoptr (BDocument) before = b_document_copy (doc);
  BUndoStack *stack = b_undo_stack_new (doc, NULL, NULL);
  guint tag = b_command_new_merge_tag ();

  for (guint step = 1; step <= 3; step++)
    {
      b_undo_stack_begin_group (stack, "Move Keys");
      for (guint b = 0; b < 2; b++)
        {
          BTrack *t
              = b_track_copy (b_clip_track (b_document_clip (doc, 0), b, B_TRACK_TRANSLATION));
          /* Key 1 dragged right by 0.01 s per motion. */
          BKey k = *b_track_key (t, 1);
          b_track_remove_key (t, 1);
          b_track_set_key (t, 0.1 + 0.01 * step, &k);
          BCommand *cmd = b_command_set_track (0, b, B_TRACK_TRANSLATION, t, "Move Keys");
          b_command_set_merge_tag (cmd, tag);
          b_undo_stack_push (stack, cmd);
        }
      b_undo_stack_end_group (stack);
    }
  g_autoptr (BDocument) after = b_document_copy (doc);
  g_assert_cmpfloat (
      b_track_time (b_clip_track (b_document_clip (doc, 0), 1, B_TRACK_TRANSLATION), 1), ==,
      0.1 + 0.01 * 3);

  g_assert_true (b_undo_stack_undo (stack));
  g_assert_false (b_undo_stack_can_undo (stack));
  g_assert_true (b_document_equal (doc, before));
  g_assert_true (b_undo_stack_redo (stack));
  g_assert_true (b_document_equal (doc, after));
  g_assert_cmpstr (b_undo_stack_undo_label (stack), ==, "Move Keys");
  b_undo_stack_free (stack);
}

typedef struct
{
  guint changed;
  BChange changes;
  guint state_changed;
} Counts;

static void
on_changed (gpointer user_data, BChange changes)
{
  Counts *c = user_data;
  c->changed++;
  c->changes |= changes;
}

static void
on_state_changed (gpointer user_data)
{
  Counts *c = user_data;
  c->state_changed++;
}

static void
test_callbacks (void)
{
  static const BUndoCallbacks callbacks = { on_changed, on_state_changed };
  g_autoptr (BDocument) doc = one_clip_document ();
  Counts c = { 0 };
  BUndoStack *stack = b_undo_stack_new (doc, &callbacks, &c);

  b_undo_stack_push (stack, b_command_rename_bone (0, "hip"));
  g_assert_cmpuint (c.changed, ==, 1);
  g_assert_cmpint (c.changes, ==, B_CHANGE_SKELETON);
  g_assert_cmpuint (c.state_changed, ==, 1);

  c = (Counts){ 0 };
  b_undo_stack_begin_group (stack, "Both");
  b_undo_stack_push (stack, b_command_set_clip_props (0, 2, 10, TRUE));
  b_undo_stack_push (
      stack, b_command_set_track (0, 0, B_TRACK_ROTATION, b_track_new (B_TRACK_ROTATION), NULL));
  /* Each apply reports what it changed; the state only settles at the end. */
  g_assert_cmpuint (c.changed, ==, 2);
  g_assert_cmpuint (c.state_changed, ==, 0);
  b_undo_stack_end_group (stack);
  g_assert_cmpuint (c.state_changed, ==, 1);

  c = (Counts){ 0 };
  b_undo_stack_undo (stack);
  g_assert_cmpuint (c.changed, ==, 1);
  g_assert_cmpint (c.changes, ==, B_CHANGE_CLIPS | B_CHANGE_KEYS);
  g_assert_cmpuint (c.state_changed, ==, 1);

  c = (Counts){ 0 };
  b_undo_stack_redo (stack);
  g_assert_cmpint (c.changes, ==, B_CHANGE_CLIPS | B_CHANGE_KEYS);
  b_undo_stack_mark_saved (stack);
  g_assert_cmpuint (c.state_changed, ==, 2);

  /* A file was opened: history forgotten, nothing modified. */
  g_autoptr (BDocument) other = one_clip_document ();
  c = (Counts){ 0 };
  b_undo_stack_push (stack, b_command_rename_clip (0, "run"));
  g_assert_true (b_undo_stack_is_modified (stack));
  b_undo_stack_reset (stack, other);
  g_assert_true (b_undo_stack_get_document (stack) == other);
  g_assert_false (b_undo_stack_can_undo (stack));
  g_assert_false (b_undo_stack_can_redo (stack));
  g_assert_false (b_undo_stack_is_modified (stack));
  g_assert_cmpint (c.changes, ==, B_CHANGE_SKELETON | B_CHANGE_CLIPS | B_CHANGE_KEYS);
  g_assert_cmpuint (c.state_changed, ==, 2);
  b_undo_stack_free (stack);
}

static void
test_refused (void)
{
  g_autoptr (BDocument) doc = b_document_new ();
  b_document_add_bone (doc, "a", -1, b_vec3 (0, 0, 0), b_quat (0, 0, 0, 1), B_EULER_XYZ);
  b_document_add_bone (doc, "b", 0, b_vec3 (0, 1, 0), b_quat (0, 0, 0, 1), B_EULER_XYZ);
  b_document_add_clip (doc, b_clip_new ("walk", 1, 10, 2));
  g_autoptr (BDocument) before = b_document_copy (doc);
  BUndoStack *stack = b_undo_stack_new (doc, NULL, NULL);

  /* a under its own child: a cycle, refused, nothing recorded. */
  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*command_applies*");
  b_undo_stack_push (stack, b_command_reparent_bone (0, 1));
  g_test_assert_expected_messages ();
  g_assert_true (b_document_equal (doc, before));
  g_assert_false (b_undo_stack_can_undo (stack));
  g_assert_false (b_undo_stack_is_modified (stack));

  /* No undo inside a group. */
  b_undo_stack_begin_group (stack, "Open");
  g_test_expect_message (NULL, G_LOG_LEVEL_CRITICAL, "*depth == 0*");
  g_assert_false (b_undo_stack_undo (stack));
  g_test_assert_expected_messages ();
  b_undo_stack_end_group (stack);

  /* The allowed way round works. */
  b_undo_stack_push (stack, b_command_reparent_bone (1, -1));
  b_undo_stack_push (stack, b_command_reparent_bone (0, 1));
  g_assert_cmpint (b_skeleton_bone (doc->skeleton, 0)->parent, ==, 1);
  g_assert_cmpuint (g_array_index (doc->skeleton->eval_order, guint, 0), ==, 1);
  b_undo_stack_undo (stack);
  b_undo_stack_undo (stack);
  g_assert_true (b_document_equal (doc, before));
  b_undo_stack_free (stack);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/core/undo/basic", test_basic);
  g_test_add_func ("/core/undo/merge", test_merge);
  g_test_add_func ("/core/undo/merge/after-undo", test_merge_after_undo);
  g_test_add_func ("/core/undo/saved", test_saved);
  g_test_add_func ("/core/undo/saved/merge", test_saved_merge);
  g_test_add_func ("/core/undo/group", test_groups);
  g_test_add_func ("/core/undo/group/saved", test_group_saved);
  g_test_add_func ("/core/undo/group/merge", test_group_merge);
  g_test_add_func ("/core/undo/group/drag-two-tracks", test_drag_two_tracks);
  g_test_add_func ("/core/undo/callbacks", test_callbacks);
  g_test_add_func ("/core/undo/refused", test_refused);

  return g_test_run ();
}
