/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Typed numbers in spin buttons: text that is not a finite number (“nan”, “inf”, “1e999”) is
 * refused, and a number outside the field's range is clamped (or refused, for fields that
 * only take valid values), each with a warning icon whose tooltip says what happened; GTK
 * alone clamps or reverts silently. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

/* Checks the text typed into spin; a spin button with an "input" handler of its own (the
 * Euler fields) is left to it. */
void broome_spin_button_check_numbers (GtkSpinButton *spin);
/* broome_spin_button_check_numbers for every spin button inside widget (widget included). */
void broome_number_check_all (GtkWidget *widget);
/* The message shown for spin's last refused or clamped text, or NULL. */
const char *broome_spin_button_get_number_problem (GtkSpinButton *spin);

G_END_DECLS
