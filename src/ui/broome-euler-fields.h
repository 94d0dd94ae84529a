/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeEulerFields: the block of fields that shows one rotation as Euler angles an artist can
 * type, shared by the Edit Keyframe dialog and the Pose panel: rotation order, three angle spin
 * buttons (degrees, any value, beyond +-180 too), interpolation, the read-only quaternion and
 * axis-angle (live, with copy buttons) and the gimbal-lock warning with the equivalent triple.
 *
 * Accessible names, stable for tests and screen readers (each is also the text of the field's
 * label, which has the field as its mnemonic widget):
 *   "Rotation order", "Interpolation", "Quaternion", "Axis-angle", "Copy quaternion",
 *   "Copy axis-angle", "Gimbal lock warning", "Use equivalent";
 *   the angles by axis, in the order the rotations apply (first row first):
 *     Tait-Bryan orders (three different axes): "X angle", "Y angle", "Z angle";
 *     proper Euler orders (first axis = last axis, e.g. ZXZ): "First Z angle",
 *     "Second X angle", "Third Z angle".
 * Bad input (text, NaN, infinity, beyond +-1e6 deg) is never taken: the field gets the CSS class
 * "error" when it is committed (Enter, leaving it, or broome_euler_fields_validate), and the
 * getters report the fields invalid. */
#pragma once

#include <gtk/gtk.h>

#include "euler.h"
#include "track.h"

G_BEGIN_DECLS

#define BROOME_TYPE_EULER_FIELDS (broome_euler_fields_get_type ())
G_DECLARE_FINAL_TYPE (BroomeEulerFields, broome_euler_fields, BROOME, EULER_FIELDS, GtkBin)

/* Largest angle magnitude a field takes, in degrees. */
#define BROOME_EULER_FIELDS_MAX_DEGREES 1e6

GtkWidget *broome_euler_fields_new (void);

/* Shows a rotation (radians, in order) and interpolation; emits nothing. */
void broome_euler_fields_set (BroomeEulerFields *self, BEulerOrder order, BEuler euler,
                              BInterp interp);
BEulerOrder broome_euler_fields_get_order (BroomeEulerFields *self);
/* The angles in radians as typed; FALSE (euler untouched) while a field does not parse. */
gboolean broome_euler_fields_get_euler (BroomeEulerFields *self, BEuler *euler);
BInterp broome_euler_fields_get_interp (BroomeEulerFields *self);
/* Parses every angle field's text again and marks the bad ones; TRUE when all are good. */
gboolean broome_euler_fields_validate (BroomeEulerFields *self);

/* The gimbal warning: shown when the middle angle is within 10 deg of lock. */
gboolean broome_euler_fields_get_gimbal_warning_shown (BroomeEulerFields *self);
/* Replaces the angles by the other triple of the same rotation (b_euler_alternate), as the
 * warning's button does; emits "changed". */
void broome_euler_fields_use_equivalent (BroomeEulerFields *self);

/* Whether the Interpolation row shows (on by default). */
void broome_euler_fields_set_show_interpolation (BroomeEulerFields *self, gboolean show);
/* Labels of the form's first column, so a dialog can line its own rows up with these. */
GtkSizeGroup *broome_euler_fields_get_label_size_group (BroomeEulerFields *self);

/* Parts, for tests: the k-th angle's spin button (k in 0..2, the order's letters), the order
 * and interpolation combo boxes, the quaternion and axis-angle texts. */
GtkSpinButton *broome_euler_fields_get_angle_spin (BroomeEulerFields *self, guint k);
GtkLabel *broome_euler_fields_get_angle_label (BroomeEulerFields *self, guint k);
GtkComboBox *broome_euler_fields_get_order_combo (BroomeEulerFields *self);
GtkComboBox *broome_euler_fields_get_interp_combo (BroomeEulerFields *self);
const char *broome_euler_fields_get_quaternion_text (BroomeEulerFields *self);
const char *broome_euler_fields_get_axis_angle_text (BroomeEulerFields *self);
const char *broome_euler_fields_get_gimbal_text (BroomeEulerFields *self);

/* How the fields write an angle: at least three decimals, more (up to six) when the value needs
 * them to read back within 1e-9 deg, so numbers typed with up to six decimals come back as
 * typed. A field keeps its value's every digit while its text is the one written here. */
char *broome_euler_fields_format_degrees (double degrees);
/* What a field accepts: a finite number of degrees within the limit, "." or the locale's
 * decimal separator, an optional trailing degree sign. */
gboolean broome_euler_fields_parse_degrees (const char *text, double *degrees);

G_END_DECLS
