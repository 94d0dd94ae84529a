/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numbers typed into the dialogs' spin buttons: "nan", "inf", "1e999" and words are refused,
 * numbers outside a field's range clamped (or refused, in fields that take only valid values),
 * each with a message on the field; and every dialog's spin buttons are checked that way. */
#include <math.h>
#include <string.h>

#include "broome-bone-properties.h"
#include "broome-clip-chooser.h"
#include "broome-document.h"
#include "broome-export-dialog.h"
#include "broome-keyframe-dialog.h"
#include "broome-number-check.h"
#include "broome-preferences.h"
#include "demo.h"

static const char *const not_numbers[]
    = { "nan", "NaN", "inf", "-inf", "infinity", "1e999", "-1e400", "abc", "12abc", "" };

/* Types text into spin as an artist would and commits it (Enter or leaving the field). */
static void
type (GtkSpinButton *spin, const char *text)
{
  gtk_entry_set_text (GTK_ENTRY (spin), text);
  gtk_spin_button_update (spin);
}

static GtkSpinButton *
make_spin (GtkSpinButtonUpdatePolicy policy)
{
  GtkSpinButton *spin
      = GTK_SPIN_BUTTON (gtk_spin_button_new (gtk_adjustment_new (10, -100, 100, 1, 10, 0), 1, 2));

  gtk_spin_button_set_update_policy (spin, policy);
  g_object_ref_sink (spin);
  broome_spin_button_check_numbers (spin);
  return spin;
}

static void
expect_problem (GtkSpinButton *spin, const char *text, double value, const char *fragment)
{
  const char *problem;

  type (spin, text);
  problem = broome_spin_button_get_number_problem (spin);
  if (gtk_spin_button_get_value (spin) != value || problem == NULL
      || strstr (problem, fragment) == NULL)
    g_error ("typed “%s”: value %g (expected %g), message “%s” (expected “%s”)", text,
             gtk_spin_button_get_value (spin), value, problem ? problem : "(none)", fragment);
  g_assert_true (gtk_style_context_has_class (gtk_widget_get_style_context (GTK_WIDGET (spin)),
                                              GTK_STYLE_CLASS_WARNING));
  g_assert_cmpstr (gtk_entry_get_icon_name (GTK_ENTRY (spin), GTK_ENTRY_ICON_PRIMARY), ==,
                   "dialog-warning-symbolic");
}

static void
test_spin (void)
{
  GtkSpinButton *spin = make_spin (GTK_UPDATE_ALWAYS);

  for (guint i = 0; i < G_N_ELEMENTS (not_numbers); i++)
    {
      g_autofree char *quoted = g_strdup_printf ("“%s” is not a number", not_numbers[i]);
      expect_problem (spin, not_numbers[i], 10, quoted);
    }
  /* Leaving the field, which shows its kept value again, keeps the message. */
  gtk_spin_button_update (spin);
  g_assert_nonnull (broome_spin_button_get_number_problem (spin));
  expect_problem (spin, "250", 100, "250 is outside -100.00 to 100.00: set to 100.00");
  gtk_spin_button_update (spin);
  g_assert_nonnull (broome_spin_button_get_number_problem (spin));
  expect_problem (spin, "-1e300", -100, "set to -100.00");
  /* A good number clears the message; so does an arrow after a refusal. */
  type (spin, "42.5");
  g_assert_cmpfloat (gtk_spin_button_get_value (spin), ==, 42.5);
  g_assert_null (broome_spin_button_get_number_problem (spin));
  g_assert_null (gtk_entry_get_icon_name (GTK_ENTRY (spin), GTK_ENTRY_ICON_PRIMARY));
  expect_problem (spin, "inf", 42.5, "not a number");
  gtk_spin_button_spin (spin, GTK_SPIN_STEP_FORWARD, 1);
  g_assert_cmpfloat (gtk_spin_button_get_value (spin), ==, 43.5);
  g_assert_null (broome_spin_button_get_number_problem (spin));
  g_object_unref (spin);

  spin = make_spin (GTK_UPDATE_IF_VALID);
  expect_problem (spin, "250", 10, "250 is outside -100.00 to 100.00: the field keeps its value");
  expect_problem (spin, "nan", 10, "not a number");
  type (spin, "-99");
  g_assert_cmpfloat (gtk_spin_button_get_value (spin), ==, -99);
  g_assert_null (broome_spin_button_get_number_problem (spin));
  g_object_unref (spin);
}

/* A spin button with its own "input" handler (the Euler fields parse degrees) is left to it. */
static int
own_input (GtkSpinButton *spin, double *value, gpointer data)
{
  *value = 7;
  return TRUE;
}

static void
test_own_input (void)
{
  GtkSpinButton *spin
      = GTK_SPIN_BUTTON (gtk_spin_button_new (gtk_adjustment_new (10, -100, 100, 1, 10, 0), 1, 2));

  g_object_ref_sink (spin);
  g_signal_connect (spin, "input", G_CALLBACK (own_input), NULL);
  broome_spin_button_check_numbers (spin);
  type (spin, "inf");
  g_assert_cmpfloat (gtk_spin_button_get_value (spin), ==, 7);
  g_assert_null (broome_spin_button_get_number_problem (spin));
  g_object_unref (spin);
}

static void
collect_spins (GtkWidget *widget, gpointer spins)
{
  if (GTK_IS_SPIN_BUTTON (widget))
    g_ptr_array_add (spins, widget);
  else if (GTK_IS_CONTAINER (widget))
    gtk_container_forall (GTK_CONTAINER (widget), collect_spins, spins);
}

static void
collect_menu_buttons (GtkWidget *widget, gpointer buttons)
{
  if (GTK_IS_MENU_BUTTON (widget))
    g_ptr_array_add (buttons, widget);
  else if (GTK_IS_CONTAINER (widget))
    gtk_container_forall (GTK_CONTAINER (widget), collect_menu_buttons, buttons);
}

/* Every spin button of the widget (n_expected of them, inside it or in extra) refuses "inf"
 * with a message and keeps its value. */
static void
check_dialog (const char *name, GtkWidget *widget, GtkWidget *extra, guint n_expected)
{
  g_autoptr (GPtrArray) spins = g_ptr_array_new ();

  collect_spins (widget, spins);
  if (extra != NULL)
    collect_spins (extra, spins);
  g_test_message ("%s: %u spin buttons", name, spins->len);
  g_assert_cmpuint (spins->len, ==, n_expected);
  for (guint i = 0; i < spins->len; i++)
    {
      GtkSpinButton *spin = g_ptr_array_index (spins, i);
      double lower, upper, before;

      /* A field not given a value yet may hold one outside its range, which GTK clamps. */
      gtk_spin_button_get_range (spin, &lower, &upper);
      before = CLAMP (gtk_spin_button_get_value (spin), lower, upper);

      type (spin, "1e999");
      if (gtk_spin_button_get_value (spin) != before
          || broome_spin_button_get_number_problem (spin) == NULL)
        g_error ("%s: spin button %u (%s) took “1e999” as %g without a message", name, i,
                 gtk_buildable_get_name (GTK_BUILDABLE (spin)), gtk_spin_button_get_value (spin));
    }
}

static void
test_dialogs (void)
{
  g_autoptr (BroomeDocument) document = broome_document_new (b_document_new (), NULL);
  GtkWidget *bone = g_object_ref_sink (broome_bone_properties_new ());
  GtkWidget *chooser = g_object_ref_sink (broome_clip_chooser_new ());
  GtkWidget *preferences = broome_preferences_new (NULL);
  GtkWidget *export = broome_export_dialog_new (NULL, document);
  GtkWidget *popover = NULL;

  g_assert_nonnull (preferences); /* NULL without the settings schema */

  /* The clip chooser's fields are in its button's popover. */
  {
    g_autoptr (GPtrArray) all = g_ptr_array_new ();
    collect_menu_buttons (chooser, all);
    g_assert_cmpuint (all->len, ==, 1);
    popover = GTK_WIDGET (gtk_menu_button_get_popover (g_ptr_array_index (all, 0)));
    g_assert_nonnull (popover);
  }
  check_dialog ("bone properties", bone, NULL, 6);
  check_dialog ("clip chooser", chooser, popover, 2);
  check_dialog ("export dialog", export, NULL, 4);
  check_dialog ("preferences", preferences, NULL, 11);
  /* The keyframe dialog's time and frame (its Euler fields parse degrees themselves). */
  {
    g_autoptr (GError) error = NULL;
    g_autoptr (BroomeDocument) demo = broome_document_new (b_demo_load (&error), NULL);
    BroomeKeyframeDialog *key = broome_keyframe_dialog_new (NULL, demo, 0, 0);
    GtkSpinButton *time = broome_keyframe_dialog_get_time_spin (key);
    double before = gtk_spin_button_get_value (time);

    g_assert_no_error (error);
    expect_problem (time, "1e999", before, "not a number");
    expect_problem (time, "1e6", before, "the field keeps its value");
    gtk_widget_destroy (GTK_WIDGET (key));
  }
  gtk_widget_destroy (export);
  gtk_widget_destroy (preferences);
  gtk_widget_destroy (chooser);
  g_object_unref (chooser);
  gtk_widget_destroy (bone);
  g_object_unref (bone);
}

/* Editing one axis of a bone's rest translation leaves the others as they were, even one
 * beyond the fields' range of +-1e6 (which the fields show clamped). */
static void
test_bone_axes (void)
{
  BDocument *model = b_document_new ();
  g_autoptr (BroomeDocument) document = NULL;
  GtkWidget *panel = g_object_ref_sink (broome_bone_properties_new ());
  g_autoptr (GPtrArray) spins = g_ptr_array_new ();
  BVec3 t;

  b_skeleton_add_bone (model->skeleton, "far", -1, b_vec3 (5e7, 0.123456789, -3e9),
                       b_quat_identity (), B_EULER_XYZ);
  b_document_add_clip (model, b_clip_new ("rest", 1, 30, 1));
  document = broome_document_new (model, NULL);
  broome_bone_properties_set_document (BROOME_BONE_PROPERTIES (panel), document);
  broome_document_set_selected_bone (document, 0);
  collect_spins (panel, spins);
  for (guint i = 0; i < spins->len; i++)
    {
      GtkSpinButton *spin = g_ptr_array_index (spins, i);
      if (g_strcmp0 (gtk_buildable_get_name (GTK_BUILDABLE (spin)), "tz_spin") == 0)
        gtk_spin_button_set_value (spin, 2.5);
    }
  t = b_skeleton_bone (broome_document_get_skeleton (document), 0)->rest_translation;
  g_assert_cmpfloat (t.x, ==, 5e7);
  g_assert_cmpfloat (t.y, ==, 0.123456789);
  g_assert_cmpfloat (t.z, ==, 2.5);
  broome_bone_properties_set_document (BROOME_BONE_PROPERTIES (panel), NULL);
  gtk_widget_destroy (panel);
  g_object_unref (panel);
}

int
main (int argc, char **argv)
{
  g_setenv ("NO_AT_BRIDGE", "1", TRUE);
  g_test_init (&argc, &argv, NULL);
  if (!gtk_init_check (&argc, &argv))
    {
      g_print ("1..0 # SKIP no X display\n");
      return 0;
    }
  g_test_add_func ("/robust/number-check/spin", test_spin);
  g_test_add_func ("/robust/number-check/own-input", test_own_input);
  g_test_add_func ("/robust/number-check/dialogs", test_dialogs);
  g_test_add_func ("/robust/number-check/bone-axes", test_bone_axes);
  return g_test_run ();
}
