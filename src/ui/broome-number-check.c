/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Spin buttons that say why a typed number was refused or changed (see the header). */
#include "config.h"

#include "broome-number-check.h"

#include <glib/gi18n.h>
#include <math.h>

#define CHECKED_KEY "broome-number-check"
/* The value the field held when its warning was raised: the warning stays until another
 * value is entered, since GTK's own redisplay of a refused text reports value-changed. */
#define FLAGGED_KEY "broome-number-check-value"
#define MESSAGE_KEY "broome-number-check-message"

static void
set_problem (GtkSpinButton *spin, const char *message)
{
  GtkEntry *entry = GTK_ENTRY (spin);
  GtkStyleContext *context = gtk_widget_get_style_context (GTK_WIDGET (spin));

  if (message != NULL)
    {
      double *flagged = g_new (double, 1);

      *flagged = gtk_spin_button_get_value (spin);
      g_object_set_data_full (G_OBJECT (spin), FLAGGED_KEY, flagged, g_free);
      g_object_set_data_full (G_OBJECT (spin), MESSAGE_KEY, g_strdup (message), g_free);
      gtk_entry_set_icon_from_icon_name (entry, GTK_ENTRY_ICON_PRIMARY, "dialog-warning-symbolic");
      gtk_entry_set_icon_tooltip_text (entry, GTK_ENTRY_ICON_PRIMARY, message);
      gtk_style_context_add_class (context, GTK_STYLE_CLASS_WARNING);
      gtk_widget_error_bell (GTK_WIDGET (spin));
    }
  else if (g_object_get_data (G_OBJECT (spin), FLAGGED_KEY) != NULL)
    {
      g_object_set_data (G_OBJECT (spin), FLAGGED_KEY, NULL);
      g_object_set_data (G_OBJECT (spin), MESSAGE_KEY, NULL);
      gtk_entry_set_icon_from_icon_name (entry, GTK_ENTRY_ICON_PRIMARY, NULL);
      gtk_entry_set_icon_tooltip_text (entry, GTK_ENTRY_ICON_PRIMARY, NULL);
      gtk_style_context_remove_class (context, GTK_STYLE_CLASS_WARNING);
    }
}

/* As GTK's own parser (C locale first, then the user's), but the whole text must be read. */
static gboolean
parse_number (const char *text, double *value)
{
  char *end = NULL;

  while (g_ascii_isspace (*text))
    text++;
  if (*text == '\0')
    return FALSE;
  *value = g_strtod (text, &end);
  while (g_ascii_isspace (*end))
    end++;
  return end != text && *end == '\0';
}

static char *
format_number (GtkSpinButton *spin, double value)
{
  return g_strdup_printf ("%.*f", (int) gtk_spin_button_get_digits (spin), value);
}

static int
on_input (GtkSpinButton *spin, double *new_value, gpointer data)
{
  const char *text = gtk_entry_get_text (GTK_ENTRY (spin));
  double lower, upper, v;
  g_autofree char *shown = format_number (spin, gtk_spin_button_get_value (spin));
  g_autofree char *low = NULL, *high = NULL, *message = NULL;

  /* The field's own display of its value (as after a refusal, when focus leaves): nothing
   * new was typed, so a warning stays up. */
  if (g_strcmp0 (text, shown) == 0)
    {
      *new_value = gtk_spin_button_get_value (spin);
      return TRUE;
    }
  gtk_spin_button_get_range (spin, &lower, &upper);
  if (!parse_number (text, &v) || !isfinite (v))
    {
      /* GTK's "always" policy takes *new_value even with an error (clamped to the range, as a
       * field not yet given a value may need): the old value. */
      *new_value = gtk_spin_button_get_value (spin);
      message = g_strdup_printf (_("“%s” is not a number: the field keeps its value"), text);
      set_problem (spin, message);
      *(double *) g_object_get_data (G_OBJECT (spin), FLAGGED_KEY)
          = CLAMP (*new_value, lower, upper);
      return GTK_INPUT_ERROR;
    }
  *new_value = v;
  if (v >= lower && v <= upper)
    {
      set_problem (spin, NULL);
      return TRUE;
    }
  low = format_number (spin, lower);
  high = format_number (spin, upper);
  if (gtk_spin_button_get_update_policy (spin) == GTK_UPDATE_IF_VALID)
    {
      message = g_strdup_printf (_("%s is outside %s to %s: the field keeps its value"), text,
                                 low, high);
      set_problem (spin, message);
      return GTK_INPUT_ERROR;
    }
  {
    g_autofree char *clamped = format_number (spin, v < lower ? lower : upper);
    message = g_strdup_printf (_("%s is outside %s to %s: set to %s"), text, low, high, clamped);
  }
  set_problem (spin, message);
  /* The warning stands for the clamped value GTK is about to set. */
  *(double *) g_object_get_data (G_OBJECT (spin), FLAGGED_KEY) = v < lower ? lower : upper;
  return TRUE;
}

static void
on_value_changed (GtkSpinButton *spin, gpointer data)
{
  const double *flagged = g_object_get_data (G_OBJECT (spin), FLAGGED_KEY);

  if (flagged != NULL && gtk_spin_button_get_value (spin) != *flagged)
    set_problem (spin, NULL);
}

void
broome_spin_button_check_numbers (GtkSpinButton *spin)
{
  guint input = g_signal_lookup ("input", GTK_TYPE_SPIN_BUTTON);

  g_return_if_fail (GTK_IS_SPIN_BUTTON (spin));
  if (g_object_get_data (G_OBJECT (spin), CHECKED_KEY) != NULL
      || g_signal_has_handler_pending (spin, input, 0, FALSE))
    return;
  g_object_set_data (G_OBJECT (spin), CHECKED_KEY, GINT_TO_POINTER (1));
  g_signal_connect (spin, "input", G_CALLBACK (on_input), NULL);
  g_signal_connect (spin, "value-changed", G_CALLBACK (on_value_changed), NULL);
}

static void
check_child (GtkWidget *widget, gpointer data)
{
  broome_number_check_all (widget);
}

void
broome_number_check_all (GtkWidget *widget)
{
  g_return_if_fail (GTK_IS_WIDGET (widget));
  if (GTK_IS_SPIN_BUTTON (widget))
    broome_spin_button_check_numbers (GTK_SPIN_BUTTON (widget));
  else if (GTK_IS_CONTAINER (widget))
    gtk_container_forall (GTK_CONTAINER (widget), check_child, NULL);
}

const char *
broome_spin_button_get_number_problem (GtkSpinButton *spin)
{
  g_return_val_if_fail (GTK_IS_SPIN_BUTTON (spin), NULL);
  return g_object_get_data (G_OBJECT (spin), MESSAGE_KEY);
}
