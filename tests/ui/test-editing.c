/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Keyframe editing through the widgets, under X: the Euler fields (typed angles, live
 * quaternion, refused input, gimbal warning, reordering), the Edit Keyframe dialog (live
 * preview, Cancel restores bit for bit, OK is one undo step, typed numbers come back, an order
 * change is part of the step), Insert Keyframe, the Pose panel, the Euler filter and the clip
 * chooser. Skipped without an X display. */

#include "config.h"

#include <math.h>
#include <string.h>

#include "broome-euler-fields.h"
#include "broome-keyframe-dialog.h"
#include "broome-window-editing.h"
#include "test-editing-common.h"

static const BEulerOrder tait_bryan[]
    = { B_EULER_XYZ, B_EULER_XZY, B_EULER_YZX, B_EULER_YXZ, B_EULER_ZXY, B_EULER_ZYX };

/* q and r within tol per component, q and -q alike (keys take their neighbour's hemisphere). */
static void
assert_quat_close (BQuat q, BQuat r, double tol)
{
  if (b_quat_dot (q, r) < 0)
    r = b_quat_negate (r);
  g_assert_cmpfloat (fabs (q.x - r.x), <=, tol);
  g_assert_cmpfloat (fabs (q.y - r.y), <=, tol);
  g_assert_cmpfloat (fabs (q.z - r.z), <=, tol);
  g_assert_cmpfloat (fabs (q.w - r.w), <=, tol);
}

static gboolean
has_error_class (GtkWidget *widget)
{
  return gtk_style_context_has_class (gtk_widget_get_style_context (widget), GTK_STYLE_CLASS_ERROR);
}

static BroomeEulerFields *
pose_fields (void)
{
  return broome_pose_panel_get_fields (broome_window_get_pose_panel (test_window));
}

static GtkWidget *
angle_spin (BroomeEulerFields *fields, guint k)
{
  return GTK_WIDGET (broome_euler_fields_get_angle_spin (fields, k));
}

static const char *
accessible_name (GtkWidget *widget)
{
  return atk_object_get_name (gtk_widget_get_accessible (widget));
}

/* The field whose accessible name is name ("X angle"), as a screen reader finds it. */
static GtkWidget *
spin_named (BroomeEulerFields *fields, const char *name)
{
  for (guint k = 0; k < 3; k++)
    if (g_strcmp0 (accessible_name (angle_spin (fields, k)), name) == 0)
      return angle_spin (fields, k);
  g_error ("no field named %s", name);
}

/* ---- the fields ------------------------------------------------------------------------ */

static void
count_changed (guint *count)
{
  (*count)++;
}

static void
test_fields_typed_live (void)
{
  GtkWidget *window = gtk_window_new (GTK_WINDOW_TOPLEVEL);
  BroomeEulerFields *fields = BROOME_EULER_FIELDS (broome_euler_fields_new ());
  BEuler e;
  g_autofree char *expected = NULL;

  gtk_container_add (GTK_CONTAINER (window), GTK_WIDGET (fields));
  gtk_widget_show_all (window);

  broome_euler_fields_set (fields, B_EULER_XYZ, b_euler (0, 0, 0), B_INTERP_SLERP);
  g_assert_cmpstr (accessible_name (angle_spin (fields, 0)), ==, "X angle");
  g_assert_cmpstr (accessible_name (angle_spin (fields, 1)), ==, "Y angle");
  g_assert_cmpstr (accessible_name (angle_spin (fields, 2)), ==, "Z angle");

  /* Typing, before Enter: the read-outs already follow. */
  test_type (spin_named (fields, "X angle"), "30", FALSE);
  test_type (spin_named (fields, "Y angle"), "-45.5", FALSE);
  test_type (spin_named (fields, "Z angle"), "400", FALSE);
  g_assert_true (broome_euler_fields_get_euler (fields, &e));
  g_assert_cmpfloat (e.v[0], ==, 30 * DEG);
  g_assert_cmpfloat (e.v[1], ==, -45.5 * DEG);
  g_assert_cmpfloat (e.v[2], ==, 400 * DEG);
  BQuat q = b_euler_to_quat (e, B_EULER_XYZ);
  expected = g_strdup_printf ("%.6f, %.6f, %.6f, %.6f", q.x, q.y, q.z, q.w);
  g_assert_cmpstr (broome_euler_fields_get_quaternion_text (fields), ==, expected);
  g_assert_nonnull (strstr (broome_euler_fields_get_axis_angle_text (fields), "°"));

  /* A value with more digits than shown: leaving its field untouched keeps every digit. */
  {
    double exact = 0.123456789012;
    guint changes = 0;
    gulong id = g_signal_connect_swapped (fields, "changed", G_CALLBACK (count_changed), &changes);
    broome_euler_fields_set (fields, B_EULER_XYZ, b_euler (exact, 0, 0), B_INTERP_SLERP);
    g_autofree char *six = g_strdup_printf ("%.6f", exact / DEG);
    g_assert_cmpstr (gtk_entry_get_text (GTK_ENTRY (spin_named (fields, "X angle"))), ==, six);
    gtk_spin_button_update (GTK_SPIN_BUTTON (spin_named (fields, "X angle")));
    g_assert_true (broome_euler_fields_get_euler (fields, &e));
    g_assert_cmpfloat (e.v[0], ==, exact / DEG * DEG);
    g_assert_cmpuint (changes, ==, 0);
    g_signal_handler_disconnect (fields, id);
    test_type (spin_named (fields, "X angle"), "30", FALSE);
    test_type (spin_named (fields, "Y angle"), "-45.5", FALSE);
  }

  /* Committed values keep the typed digits. */
  gtk_spin_button_update (GTK_SPIN_BUTTON (spin_named (fields, "Y angle")));
  g_assert_cmpstr (gtk_entry_get_text (GTK_ENTRY (spin_named (fields, "Y angle"))), ==, "-45.5");
  gtk_widget_destroy (window);
}

static void
test_fields_refuse_bad_input (void)
{
  static const char *const bad[]
      = { "abc", "nan", "NaN", "inf", "-infinity", "1e400", "", "12x", "1e7" };
  GtkWidget *window = gtk_window_new (GTK_WINDOW_TOPLEVEL);
  BroomeEulerFields *fields = BROOME_EULER_FIELDS (broome_euler_fields_new ());
  BEuler e = b_euler (0.1, 0.2, 0.3);

  gtk_container_add (GTK_CONTAINER (window), GTK_WIDGET (fields));
  gtk_widget_show_all (window);
  for (guint i = 0; i < G_N_ELEMENTS (bad); i++)
    {
      broome_euler_fields_set (fields, B_EULER_ZXY, b_euler (0.1, 0.2, 0.3), B_INTERP_SLERP);
      test_type (angle_spin (fields, 1), bad[i], TRUE);
      g_assert_true (has_error_class (angle_spin (fields, 1)));
      g_assert_false (broome_euler_fields_get_euler (fields, &e));
      g_assert_false (broome_euler_fields_validate (fields));
      /* The refused text stays for the artist to fix, and the tooltip says what is wrong. */
      g_assert_cmpstr (gtk_entry_get_text (GTK_ENTRY (angle_spin (fields, 1))), ==, bad[i]);
      {
        g_autofree char *tip = gtk_widget_get_tooltip_text (angle_spin (fields, 1));
        g_autofree char *quoted = g_strdup_printf ("“%s”", bad[i]);
        g_assert_nonnull (tip);
        g_assert_nonnull (strstr (tip, quoted));
        g_assert_nonnull (strstr (tip, "not an angle"));
      }
      test_type (angle_spin (fields, 1), "12", TRUE);
      g_assert_false (has_error_class (angle_spin (fields, 1)));
      g_assert_null (gtk_widget_get_tooltip_text (angle_spin (fields, 1)));
      g_assert_true (broome_euler_fields_get_euler (fields, &e));
      g_assert_cmpfloat (e.v[1], ==, 12 * DEG);
    }
  g_assert_true (broome_euler_fields_parse_degrees ("45°", NULL));
  g_assert_true (broome_euler_fields_parse_degrees ("  -1e3 ", NULL));
  gtk_widget_destroy (window);
}

static void
test_fields_gimbal_warning (void)
{
  GtkWidget *window = gtk_window_new (GTK_WINDOW_TOPLEVEL);
  BroomeEulerFields *fields = BROOME_EULER_FIELDS (broome_euler_fields_new ());
  BEuler e, alt;

  gtk_container_add (GTK_CONTAINER (window), GTK_WIDGET (fields));
  gtk_widget_show_all (window);
  broome_euler_fields_set (fields, B_EULER_XYZ, b_euler (30 * DEG, 0, 10 * DEG), B_INTERP_SLERP);
  test_type (spin_named (fields, "Y angle"), "70", TRUE);
  g_assert_false (broome_euler_fields_get_gimbal_warning_shown (fields));
  test_type (spin_named (fields, "Y angle"), "89", TRUE);
  g_assert_true (broome_euler_fields_get_gimbal_warning_shown (fields));
  /* It names the lost freedom and shows the other triple (x+180, 180-y, z+180). */
  g_assert_nonnull (strstr (broome_euler_fields_get_gimbal_text (fields), "X angle"));
  g_assert_nonnull (strstr (broome_euler_fields_get_gimbal_text (fields), "Z angle"));
  g_assert_nonnull (strstr (broome_euler_fields_get_gimbal_text (fields), "-150.000°"));
  g_assert_nonnull (strstr (broome_euler_fields_get_gimbal_text (fields), "91.000°"));
  g_assert_true (broome_euler_fields_get_euler (fields, &e));
  broome_euler_fields_use_equivalent (fields);
  g_assert_true (broome_euler_fields_get_euler (fields, &alt));
  assert_quat_close (b_euler_to_quat (alt, B_EULER_XYZ), b_euler_to_quat (e, B_EULER_XYZ), 1e-12);
  g_assert_cmpfloat (fabs (alt.v[1] - 91 * DEG), <, 1e-12);
  /* Beyond +-180: -91 is within 1 deg of -90. */
  test_type (spin_named (fields, "Y angle"), "-91", TRUE);
  g_assert_true (broome_euler_fields_get_gimbal_warning_shown (fields));
  test_type (spin_named (fields, "Y angle"), "-100.5", TRUE);
  g_assert_false (broome_euler_fields_get_gimbal_warning_shown (fields));

  /* Proper Euler orders lock at 0 and 180. */
  broome_euler_fields_set (fields, B_EULER_ZXZ, b_euler (0.3, 5 * DEG, 0.2), B_INTERP_SLERP);
  g_assert_cmpstr (accessible_name (angle_spin (fields, 0)), ==, "First Z angle");
  g_assert_cmpstr (accessible_name (angle_spin (fields, 1)), ==, "Second X angle");
  g_assert_cmpstr (accessible_name (angle_spin (fields, 2)), ==, "Third Z angle");
  g_assert_true (broome_euler_fields_get_gimbal_warning_shown (fields));
  gtk_widget_destroy (window);
}

/* A new order shows the same rotation in the numbers nearest the old ones, axis by axis. */
static void
test_fields_reorder (void)
{
  GtkWidget *window = gtk_window_new (GTK_WINDOW_TOPLEVEL);
  BroomeEulerFields *fields = BROOME_EULER_FIELDS (broome_euler_fields_new ());
  BEuler before = b_euler (10 * DEG, 20 * DEG, 30 * DEG), after;

  gtk_container_add (GTK_CONTAINER (window), GTK_WIDGET (fields));
  gtk_widget_show_all (window);
  broome_euler_fields_set (fields, B_EULER_XYZ, before, B_INTERP_SLERP);
  for (guint i = 0; i < G_N_ELEMENTS (tait_bryan); i++)
    {
      BEulerOrder order = tait_bryan[i];
      BEulerOrder previous = broome_euler_fields_get_order (fields);
      BEuler e;
      g_assert_true (broome_euler_fields_get_euler (fields, &e));
      gtk_combo_box_set_active_id (broome_euler_fields_get_order_combo (fields),
                                   b_euler_order_name (order));
      g_assert_cmpint (broome_euler_fields_get_order (fields), ==, order);
      g_assert_true (broome_euler_fields_get_euler (fields, &after));
      assert_quat_close (b_euler_to_quat (after, order), b_euler_to_quat (e, previous), 1e-12);
      /* The first field is about the order's first letter. */
      g_autofree char *first = g_strdup_printf ("%c angle", b_euler_order_name (order)[0]);
      g_assert_cmpstr (accessible_name (angle_spin (fields, 0)), ==, first);
      g_assert_nonnull (strstr (
          gtk_widget_get_tooltip_text (GTK_WIDGET (broome_euler_fields_get_order_combo (fields))),
          b_euler_order_product (order)));
    }
  /* Small angles barely change between orders: the same numbers, per axis, within a few deg. */
  gtk_combo_box_set_active_id (broome_euler_fields_get_order_combo (fields), "ZYX");
  broome_euler_fields_set (fields, B_EULER_ZYX, b_euler (3 * DEG, 2 * DEG, 1 * DEG),
                           B_INTERP_SLERP);
  gtk_combo_box_set_active_id (broome_euler_fields_get_order_combo (fields), "XYZ");
  g_assert_true (broome_euler_fields_get_euler (fields, &after));
  g_assert_cmpfloat (fabs (after.v[0] - 1 * DEG), <, 0.2 * DEG);
  g_assert_cmpfloat (fabs (after.v[2] - 3 * DEG), <, 0.2 * DEG);
  g_assert_cmpstr (broome_euler_fields_format_degrees (30), ==, "30.000");
  gtk_widget_destroy (window);
}

/* ---- the dialog ------------------------------------------------------------------------ */

static int
bone_named (const char *name)
{
  return b_skeleton_find (broome_document_get_skeleton (test_document ()), name);
}

static BroomeKeyframeDialog *
open_dialog (guint bone, double time)
{
  broome_document_set_selected_bone (test_document (), (int)bone);
  g_assert_true (broome_timeline_select_key (broome_window_get_timeline (test_window), bone,
                                             B_TRACK_ROTATION, time, FALSE));
  g_assert_true (broome_timeline_edit_key (broome_window_get_timeline (test_window)));
  test_drain (3);
  g_assert_nonnull (test_find_dialog ());
  return BROOME_KEYFRAME_DIALOG (test_find_dialog ());
}

static const BKey *
rotation_key (guint bone, double time)
{
  const BDocument *model = broome_document_get_model (test_document ());
  const BClip *clip = b_document_clip (model, broome_document_get_current_clip (test_document ()));
  const BTrack *track = b_clip_track (clip, bone, B_TRACK_ROTATION);
  int i = b_track_find_key (track, time, 1e-9);
  return i >= 0 ? b_track_key (track, (guint)i) : NULL;
}

/* While open, the views show the edit; the document never changes; Cancel puts everything back
 * as it was, to the bit, and leaves no undo step. */
static void
test_dialog_preview_cancel (void)
{
  g_autoptr (BDocument) before = NULL;
  g_autoptr (BPose) pose_before = NULL;
  BroomeKeyframeDialog *dialog;
  BroomeEulerFields *fields;
  guint bone;

  test_reset_document (0);
  bone = (guint)bone_named ("chest");
  broome_document_set_current_time (test_document (), 0.37);
  before = b_document_copy (broome_document_get_model (test_document ()));
  pose_before = test_pose_copy (broome_document_get_pose (test_document ()));

  dialog = open_dialog (bone, 0.5);
  fields = broome_keyframe_dialog_get_fields (dialog);
  /* The playhead goes to the key, so the views show the pose being edited. */
  g_assert_cmpfloat (broome_document_get_current_time (test_document ()), ==, 0.5);
  test_type (spin_named (fields, "X angle"), "40", FALSE);
  test_type (spin_named (fields, "Z angle"), "-25", FALSE);
  assert_quat_close (broome_document_get_pose (test_document ())->local[bone].rotation,
                     b_euler_to_quat (b_euler (40 * DEG,
                                               gtk_spin_button_get_value (
                                                   GTK_SPIN_BUTTON (spin_named (fields, "Y angle")))
                                                   * DEG,
                                               -25 * DEG),
                                      B_EULER_XYZ),
                     1e-12);
  g_assert_true (broome_document_has_preview (test_document ()));
  g_assert_true (b_document_equal (broome_document_get_model (test_document ()), before));
  g_assert_false (broome_document_can_undo (test_document ()));

  gtk_dialog_response (GTK_DIALOG (dialog), GTK_RESPONSE_CANCEL);
  test_drain (3);
  g_assert_null (test_find_dialog ());
  g_assert_false (broome_document_has_preview (test_document ()));
  g_assert_cmpfloat (broome_document_get_current_time (test_document ()), ==, 0.37);
  g_assert_true (test_pose_equal (broome_document_get_pose (test_document ()), pose_before));
  g_assert_true (b_document_equal (broome_document_get_model (test_document ()), before));
  g_assert_false (broome_document_can_undo (test_document ()));
  g_assert_false (broome_document_get_modified (test_document ()));
}

/* Typed angles in each of the six orders: OK stores the quaternion of the typed numbers and the
 * numbers as the hint, changes the bone's order in the same undo step, and reopening shows the
 * numbers as typed. Undo gives back the document before, bit for bit. */
static void
test_dialog_ok_each_order (void)
{
  static const char *const typed[][3] = {
    { "30", "-45", "60" },  { "12.5", "100", "-170" }, { "-5", "33.25", "181" },
    { "270", "10", "-20" }, { "0", "89.5", "45" },     { "-123.456", "7", "0.001" },
  };
  guint bone;

  test_reset_document (0);
  bone = (guint)bone_named ("head");
  for (guint i = 0; i < G_N_ELEMENTS (tait_bryan); i++)
    {
      BEulerOrder order = tait_bryan[i];
      g_autoptr (BDocument) before = b_document_copy (broome_document_get_model (test_document ()));
      BroomeKeyframeDialog *dialog = open_dialog (bone, 0.5);
      BroomeEulerFields *fields = broome_keyframe_dialog_get_fields (dialog);
      const BKey *key;
      BEuler want;

      gtk_combo_box_set_active_id (broome_euler_fields_get_order_combo (fields),
                                   b_euler_order_name (order));
      for (int axis = 0; axis < 3; axis++)
        {
          g_autofree char *name = g_strdup_printf ("%c angle", "XYZ"[axis]);
          test_type (spin_named (fields, name), typed[i][axis], FALSE);
        }
      for (int k = 0; k < 3; k++)
        want.v[k] = g_ascii_strtod (typed[i][b_euler_order_axis (order, k)], NULL) * DEG;
      gtk_dialog_response (GTK_DIALOG (dialog), GTK_RESPONSE_OK);
      test_drain (3);
      g_assert_null (test_find_dialog ());

      key = rotation_key (bone, 0.5);
      g_assert_nonnull (key);
      g_assert_cmpint (
          b_skeleton_bone (broome_document_get_skeleton (test_document ()), bone)->order, ==,
          order);
      assert_quat_close (key->value.q, b_euler_to_quat (want, order), 1e-12);
      g_assert_true (b_key_hint_matches (key, order));
      for (int k = 0; k < 3; k++)
        g_assert_cmpfloat (key->hint.v[k], ==, want.v[k]);

      /* Reopened: the numbers as typed, in the fields named by their axes. */
      dialog = open_dialog (bone, 0.5);
      fields = broome_keyframe_dialog_get_fields (dialog);
      g_assert_cmpint (broome_euler_fields_get_order (fields), ==, order);
      for (int axis = 0; axis < 3; axis++)
        {
          g_autofree char *name = g_strdup_printf ("%c angle", "XYZ"[axis]);
          double shown
              = g_ascii_strtod (gtk_entry_get_text (GTK_ENTRY (spin_named (fields, name))), NULL);
          g_assert_cmpfloat (shown, ==, g_ascii_strtod (typed[i][axis], NULL));
        }
      gtk_dialog_response (GTK_DIALOG (dialog), GTK_RESPONSE_CANCEL);
      test_drain (2);

      /* One step, order change included. */
      g_assert_true (broome_document_undo (test_document ()));
      g_assert_true (b_document_equal (broome_document_get_model (test_document ()), before));
      g_assert_true (broome_document_redo (test_document ()));
    }
}

/* Bad text: OK refuses, the field is marked, nothing is stored; Apply then commits one step and
 * the dialog stays. */
static void
test_dialog_refuses_bad_input (void)
{
  g_autoptr (BDocument) before = NULL;
  BroomeKeyframeDialog *dialog;
  BroomeEulerFields *fields;
  guint bone;

  test_reset_document (0);
  bone = (guint)bone_named ("chest");
  before = b_document_copy (broome_document_get_model (test_document ()));
  dialog = open_dialog (bone, 0.2);
  fields = broome_keyframe_dialog_get_fields (dialog);
  test_type (spin_named (fields, "Y angle"), "inf", FALSE);
  gtk_dialog_response (GTK_DIALOG (dialog), GTK_RESPONSE_OK);
  test_drain (2);
  g_assert_true (test_find_dialog () == GTK_WIDGET (dialog));
  g_assert_true (has_error_class (spin_named (fields, "Y angle")));
  g_assert_true (b_document_equal (broome_document_get_model (test_document ()), before));

  test_type (spin_named (fields, "Y angle"), "15", FALSE);
  g_assert_true (broome_keyframe_dialog_apply (dialog));
  g_assert_true (test_find_dialog () == GTK_WIDGET (dialog));
  g_assert_true (broome_document_can_undo (test_document ()));
  gtk_dialog_response (GTK_DIALOG (dialog), GTK_RESPONSE_CANCEL);
  test_drain (2);
  /* Cancel after Apply keeps what was applied. */
  g_assert_cmpfloat (rotation_key (bone, 0.2)->hint.v[1], ==, 15 * DEG);
  g_assert_true (broome_document_undo (test_document ()));
  g_assert_true (b_document_equal (broome_document_get_model (test_document ()), before));
}

/* Moving the key in the dialog retimes it in the same step. */
static void
test_dialog_retime (void)
{
  BroomeKeyframeDialog *dialog;
  guint bone;

  test_reset_document (1); /* wave: 2 s */
  bone = (guint)bone_named ("head");
  dialog = open_dialog (bone, 0.5);
  test_type (GTK_WIDGET (broome_keyframe_dialog_get_time_spin (dialog)), "0.55", TRUE);
  gtk_dialog_response (GTK_DIALOG (dialog), GTK_RESPONSE_OK);
  test_drain (2);
  g_assert_null (rotation_key (bone, 0.5));
  g_assert_nonnull (rotation_key (bone, 0.55));
  g_assert_true (broome_document_undo (test_document ()));
  g_assert_nonnull (rotation_key (bone, 0.5));
  g_assert_null (rotation_key (bone, 0.55));
}

/* ---- Insert Keyframe, the Pose panel ---------------------------------------------------- */

static void
test_insert_keyframe (void)
{
  g_autoptr (BPose) before = NULL;
  guint bone;
  const BKey *key;

  test_reset_document (1);
  bone = (guint)bone_named ("neck"); /* no keys in "wave" */
  g_assert_null (rotation_key (bone, 0.5));
  broome_document_set_selected_bone (test_document (), (int)bone);
  broome_document_set_current_time (test_document (), 0.53);
  test_drain (2);
  /* The key goes on the key-rate grid, with the pose there. */
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "insert-keyframe", NULL);
  test_drain (2);
  key = rotation_key (bone, 0.5);
  g_assert_nonnull (key);
  g_assert_cmpfloat (broome_document_get_current_time (test_document ()), ==, 0.5);
  g_assert_true (b_key_hint_matches (key, B_EULER_XYZ));
  guint n;
  const BroomeKeyRef *sel
      = broome_timeline_get_selection (broome_window_get_timeline (test_window), &n);
  g_assert_cmpuint (n, ==, 1);
  g_assert_cmpfloat (sel[0].time, ==, 0.5);

  /* Between keys (the gimbal clip keys 0 s and 1 s): a new key with the in-between pose, which
   * therefore does not move; off the grid, the key goes to the nearest frame. */
  test_reset_document (2);
  bone = (guint)bone_named ("gimbal");
  broome_document_set_selected_bone (test_document (), (int)bone);
  broome_document_set_current_time (test_document (), 0.3);
  before = test_pose_copy (broome_document_get_pose (test_document ()));
  g_assert_null (rotation_key (bone, 0.3));
  g_assert_true (broome_window_editing_insert_keyframe (test_window));
  g_assert_nonnull (rotation_key (bone, 0.3));
  assert_quat_close (broome_document_get_pose (test_document ())->local[bone].rotation,
                     before->local[bone].rotation, 1e-12);
  broome_document_set_current_time (test_document (), 0.66);
  g_assert_true (broome_window_editing_insert_keyframe (test_window));
  g_assert_nonnull (rotation_key (bone, 0.7));
}

static void
test_pose_panel_keys_playhead (void)
{
  BroomeEulerFields *fields = pose_fields ();
  guint bone;
  const BKey *key;

  test_reset_document (1);
  bone = (guint)bone_named ("spine"); /* XYZ, no keys in "wave" */
  broome_document_set_selected_bone (test_document (), (int)bone);
  broome_document_set_current_time (test_document (), 0.73);
  test_drain (2);
  g_assert_null (rotation_key (bone, 0.7));

  /* Three changes in one field are one undo step. */
  broome_pose_panel_new_step (broome_window_get_pose_panel (test_window));
  test_type (spin_named (fields, "X angle"), "1", FALSE);
  test_type (spin_named (fields, "X angle"), "12", FALSE);
  test_type (spin_named (fields, "X angle"), "12.5", TRUE);
  key = rotation_key (bone, 0.7);
  g_assert_nonnull (key);
  g_assert_cmpfloat (broome_document_get_current_time (test_document ()), ==, 0.7);
  g_assert_cmpfloat (key->hint.v[0], ==, 12.5 * DEG);
  g_assert_cmpstr (gtk_entry_get_text (GTK_ENTRY (spin_named (fields, "X angle"))), ==, "12.5");
  g_assert_true (broome_document_undo (test_document ()));
  g_assert_null (rotation_key (bone, 0.7));
  g_assert_false (broome_document_can_undo (test_document ()));

  /* A spin button's arrows after a new field session: its own step. */
  g_assert_true (broome_document_redo (test_document ()));
  broome_pose_panel_new_step (broome_window_get_pose_panel (test_window));
  gtk_spin_button_spin (GTK_SPIN_BUTTON (spin_named (fields, "Y angle")), GTK_SPIN_STEP_FORWARD, 1);
  gtk_spin_button_spin (GTK_SPIN_BUTTON (spin_named (fields, "Y angle")), GTK_SPIN_STEP_FORWARD, 1);
  g_assert_true (broome_document_undo (test_document ()));
  g_assert_nonnull (rotation_key (bone, 0.7));
  g_assert_cmpfloat (rotation_key (bone, 0.7)->hint.v[0], ==, 12.5 * DEG);
}

/* ---- the Euler filter and clips --------------------------------------------------------- */

static void
test_filter_euler (void)
{
  BroomeDocument *document = test_document ();
  BTrack *track = b_track_new (B_TRACK_ROTATION);
  guint bone;

  test_reset_document (2); /* gimbal */
  bone = (guint)bone_named ("gimbal");
  for (int i = 0; i <= 10; i++)
    {
      /* A turn past 180 deg stored wrapped: the hints jump by 360 at the wrap. */
      double x = remainder (40.0 * i, 360.0) * DEG;
      BKey k = b_key_rotation (b_euler_to_quat (b_euler (x, 0, 0), B_EULER_XYZ));
      k.hint = b_euler (x, 0, 0);
      k.has_hint = TRUE;
      b_track_set_key (track, 0.1 * i, &k);
    }
  broome_document_push (document, b_command_set_track (2, bone, B_TRACK_ROTATION, track, NULL));
  g_autoptr (BDocument) before = b_document_copy (broome_document_get_model (document));
  broome_document_set_selected_bone (document, (int)bone);
  g_action_group_activate_action (G_ACTION_GROUP (test_window), "filter-euler",
                                  g_variant_new_string ("selected"));
  for (int i = 0; i <= 10; i++)
    g_assert_cmpfloat (fabs (rotation_key (bone, 0.1 * i)->hint.v[0] - 40.0 * i * DEG), <, 1e-9);
  g_assert_true (broome_document_undo (document));
  g_assert_true (b_document_equal (broome_document_get_model (document), before));
}

static void
test_clip_chooser (void)
{
  BroomeClipChooser *chooser = broome_window_get_clip_chooser (test_window);
  BroomeDocument *document = test_document ();
  const BDocument *model;
  g_autoptr (GError) error = NULL;

  test_reset_document (0);
  model = broome_document_get_model (document);
  g_assert_nonnull (
      strstr (gtk_header_bar_get_subtitle (broome_window_get_header_bar (test_window)), "walk"));
  g_assert_true (broome_clip_chooser_duplicate (chooser));
  g_assert_cmpuint (b_document_n_clips (model), ==, 4);
  g_assert_cmpuint (broome_document_get_current_clip (document), ==, 3);
  g_assert_cmpstr (broome_document_get_clip (document)->name, ==, "walk copy");
  g_assert_true (b_track_equal (b_clip_track (b_document_clip (model, 0), 0, B_TRACK_ROTATION),
                                b_clip_track (b_document_clip (model, 3), 0, B_TRACK_ROTATION)));
  g_assert_false (broome_clip_chooser_rename (chooser, "wave", &error));
  g_assert_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA);
  g_clear_error (&error);
  g_assert_false (broome_clip_chooser_rename (chooser, "  ", &error));
  g_clear_error (&error);
  g_assert_true (broome_clip_chooser_rename (chooser, "run", &error));
  g_assert_no_error (error);
  g_assert_nonnull (
      strstr (gtk_header_bar_get_subtitle (broome_window_get_header_bar (test_window)), "run"));
  g_assert_true (broome_clip_chooser_add (chooser));
  g_assert_cmpstr (broome_document_get_clip (document)->name, ==, "Clip");
  g_assert_cmpfloat (broome_document_get_clip (document)->key_rate, >, 0);
  g_assert_true (broome_clip_chooser_delete (chooser));
  g_assert_cmpuint (b_document_n_clips (model), ==, 4);
  /* Each was one step. */
  for (int i = 0; i < 4; i++)
    g_assert_true (broome_document_undo (document));
  g_assert_cmpuint (b_document_n_clips (model), ==, 3);
  g_assert_false (broome_document_can_undo (document));
  /* The last clip stays. */
  while (b_document_n_clips (model) > 1)
    g_assert_true (broome_clip_chooser_delete (chooser));
  g_assert_false (broome_clip_chooser_delete (chooser));
}

int
main (int argc, char **argv)
{
  int status;

  if (!test_editing_init (&argc, &argv))
    return 0;
  g_test_add_func ("/ui/editing/fields/typed-live", test_fields_typed_live);
  g_test_add_func ("/ui/editing/fields/refuse-bad-input", test_fields_refuse_bad_input);
  g_test_add_func ("/ui/editing/fields/gimbal-warning", test_fields_gimbal_warning);
  g_test_add_func ("/ui/editing/fields/reorder", test_fields_reorder);
  g_test_add_func ("/ui/editing/dialog/preview-cancel", test_dialog_preview_cancel);
  g_test_add_func ("/ui/editing/dialog/ok-each-order", test_dialog_ok_each_order);
  g_test_add_func ("/ui/editing/dialog/refuses-bad-input", test_dialog_refuses_bad_input);
  g_test_add_func ("/ui/editing/dialog/retime", test_dialog_retime);
  g_test_add_func ("/ui/editing/insert-keyframe", test_insert_keyframe);
  g_test_add_func ("/ui/editing/pose-panel/keys-playhead", test_pose_panel_keys_playhead);
  g_test_add_func ("/ui/editing/filter-euler", test_filter_euler);
  g_test_add_func ("/ui/editing/clip-chooser", test_clip_chooser);
  status = g_test_run ();
  test_editing_finish ();
  return status;
}
