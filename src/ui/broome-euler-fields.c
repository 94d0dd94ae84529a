/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeEulerFields: typed Euler angles with live quaternion and axis-angle read-outs. */

#include "config.h"

#include <errno.h>
#include <glib/gi18n.h>
#include <math.h>
#include <stdlib.h>

#include "broome-euler-fields.h"
#include "broome-key-edit.h"

#define DEG (G_PI / 180.0)
#define GIMBAL_WARN_DEGREES 10.0

enum
{
  ORDER_COLUMN_ID,   /* the order's name, or "" for rows that are not an order */
  ORDER_COLUMN_TEXT, /* what the menu shows */
  ORDER_N_COLUMNS
};

struct _BroomeEulerFields
{
  GtkBin parent_instance;

  /* template widgets */
  GtkComboBox *order_combo;
  GtkLabel *angle_label0;
  GtkLabel *angle_label1;
  GtkLabel *angle_label2;
  GtkSpinButton *angle_spin0;
  GtkSpinButton *angle_spin1;
  GtkSpinButton *angle_spin2;
  GtkLabel *interp_label;
  GtkComboBoxText *interp_combo;
  GtkEntry *quat_entry;
  GtkEntry *axis_angle_entry;
  GtkInfoBar *gimbal_bar;
  GtkLabel *gimbal_label;
  GtkSizeGroup *label_group;

  BEulerOrder order;
  double degrees[3]; /* the angles as typed, valid[k] telling whether field k parses */
  gboolean valid[3];
  BInterp interp;
  gboolean updating; /* set while the widgets follow the values */
  char *shown[3];    /* the text each angle field was last given, for the field's input */
  char *quat_copy;   /* full-precision texts for the copy buttons */
  char *axis_angle_copy;
};

G_DEFINE_FINAL_TYPE (BroomeEulerFields, broome_euler_fields, GTK_TYPE_BIN)

enum
{
  CHANGED,
  N_SIGNALS
};

static guint signals[N_SIGNALS];

static const char *const axis_letters[] = { "X", "Y", "Z" };

static GtkSpinButton *
spin_at (BroomeEulerFields *self, guint k)
{
  GtkSpinButton *spins[3] = { self->angle_spin0, self->angle_spin1, self->angle_spin2 };
  return spins[k];
}

static GtkLabel *
label_at (BroomeEulerFields *self, guint k)
{
  GtkLabel *labels[3] = { self->angle_label0, self->angle_label1, self->angle_label2 };
  return labels[k];
}

static int
spin_index (BroomeEulerFields *self, GtkSpinButton *spin)
{
  for (guint k = 0; k < 3; k++)
    if (spin_at (self, k) == spin)
      return (int)k;
  g_return_val_if_reached (0);
}

char *
broome_euler_fields_format_degrees (double degrees)
{
  for (int digits = 3; digits < 6; digits++)
    {
      char *text = g_strdup_printf ("%.*f", digits, degrees);
      if (fabs (g_strtod (text, NULL) - degrees) <= 1e-9)
        return text;
      g_free (text);
    }
  return g_strdup_printf ("%.6f", degrees);
}

static gboolean
parse_with (const char *text, double *value, gboolean c_locale)
{
  char *end = NULL;
  double v;

  errno = 0;
  v = c_locale ? g_ascii_strtod (text, &end) : strtod (text, &end);
  if (end == text || errno == ERANGE)
    return FALSE;
  while (g_ascii_isspace (*end))
    end++;
  if (g_str_has_prefix (end, "°"))
    end += strlen ("°");
  while (g_ascii_isspace (*end))
    end++;
  if (*end != '\0')
    return FALSE;
  *value = v;
  return TRUE;
}

gboolean
broome_euler_fields_parse_degrees (const char *text, double *degrees)
{
  double v;

  g_return_val_if_fail (text != NULL, FALSE);

  while (g_ascii_isspace (*text))
    text++;
  if (*text == '\0')
    return FALSE;
  if (!parse_with (text, &v, TRUE) && !parse_with (text, &v, FALSE))
    return FALSE;
  /* strtod reads "nan", "inf" and "infinity": a rotation needs a number. */
  if (!isfinite (v) || fabs (v) > BROOME_EULER_FIELDS_MAX_DEGREES)
    return FALSE;
  if (degrees)
    *degrees = v;
  return TRUE;
}

/* A red field alone does not say what is wrong: its tooltip (and accessible description) does,
 * as the dialogs' number checks do. The angle fields have no tooltip of their own. */
static void
set_error (GtkWidget *widget, gboolean error)
{
  GtkStyleContext *context = gtk_widget_get_style_context (widget);
  g_autofree char *why = NULL;

  if (error)
    {
      gtk_style_context_add_class (context, GTK_STYLE_CLASS_ERROR);
      /* TRANSLATORS: tooltip of a refused angle field; %s: the text typed, %g: the bound */
      why = g_strdup_printf (_ ("“%s” is not an angle: type degrees, a number from −%g to %g"),
                             gtk_entry_get_text (GTK_ENTRY (widget)),
                             BROOME_EULER_FIELDS_MAX_DEGREES, BROOME_EULER_FIELDS_MAX_DEGREES);
    }
  else
    gtk_style_context_remove_class (context, GTK_STYLE_CLASS_ERROR);
  gtk_widget_set_tooltip_text (widget, why);
  atk_object_set_description (gtk_widget_get_accessible (widget), why != NULL ? why : "");
}

static gboolean
all_valid (BroomeEulerFields *self)
{
  return self->valid[0] && self->valid[1] && self->valid[2];
}

static BEuler
current_euler (BroomeEulerFields *self)
{
  return b_euler (self->degrees[0] * DEG, self->degrees[1] * DEG, self->degrees[2] * DEG);
}

/* "First X angle" and the like for proper orders, "X angle" for Tait-Bryan ones. */
static char *
angle_name (BEulerOrder order, guint k, gboolean mnemonic)
{
  const char *axis = axis_letters[b_euler_order_axis (order, (int)k)];

  if (b_euler_order_is_proper (order))
    {
      switch (k)
        {
        case 0:
          /* TRANSLATORS: label and accessible name of the first angle of a proper Euler order
           * (such as ZXZ); %s is the axis letter */
          return g_strdup_printf (_ ("First %s angle"), axis);
        case 1:
          /* TRANSLATORS: the middle angle of a proper Euler order; %s is the axis letter */
          return g_strdup_printf (_ ("Second %s angle"), axis);
        default:
          /* TRANSLATORS: the last angle of a proper Euler order; %s is the axis letter */
          return g_strdup_printf (_ ("Third %s angle"), axis);
        }
    }
  /* TRANSLATORS: label and accessible name of the angle about an axis; %s is X, Y or Z. With
   * the underscore, Alt and the axis letter go to the field. */
  return g_strdup_printf (mnemonic ? _ ("_%s angle") : _ ("%s angle"), axis);
}

static void
update_labels (BroomeEulerFields *self)
{
  const char *name = b_euler_order_name (self->order);
  const char *product = b_euler_order_product (self->order);
  g_autofree char *tooltip = NULL;

  for (guint k = 0; k < 3; k++)
    {
      g_autofree char *label = angle_name (self->order, k, TRUE);
      g_autofree char *plain = angle_name (self->order, k, FALSE);
      gtk_label_set_text_with_mnemonic (label_at (self, k), label);
      atk_object_set_name (gtk_widget_get_accessible (GTK_WIDGET (spin_at (self, k))), plain);
    }
  if (b_euler_order_is_rotating (self->order))
    /* TRANSLATORS: tooltip of the rotation order; %s: its name, then its matrix product */
    tooltip = g_strdup_printf (_ ("%s: R = %s. Each turn is about the axes the turns before it "
                                  "moved (a rotating frame)."),
                               name, product);
  else
    /* TRANSLATORS: tooltip of the rotation order; %s: its name, then its matrix product */
    tooltip = g_strdup_printf (_ ("%s: R = %s. The first letter turns first; every turn is "
                                  "about the parent's fixed axes."),
                               name, product);
  gtk_widget_set_tooltip_text (GTK_WIDGET (self->order_combo), tooltip);
  /* Screen readers hear the order chosen, and the product, as the field's description. */
  atk_object_set_description (gtk_widget_get_accessible (GTK_WIDGET (self->order_combo)), tooltip);
}

/* The quaternion, axis-angle and gimbal warning follow the typed angles. */
static void
update_readouts (BroomeEulerFields *self)
{
  g_clear_pointer (&self->quat_copy, g_free);
  g_clear_pointer (&self->axis_angle_copy, g_free);

  if (!all_valid (self))
    {
      gtk_entry_set_text (self->quat_entry, "—");
      gtk_entry_set_text (self->axis_angle_entry, "—");
      gtk_widget_set_visible (GTK_WIDGET (self->gimbal_bar), FALSE);
      return;
    }

  BEuler e = current_euler (self);
  BQuat q = b_euler_to_quat (e, self->order);
  BVec3 axis;
  double angle;
  g_autofree char *quat_text = NULL;
  g_autofree char *axis_text = NULL;

  b_quat_to_axis_angle (q, &axis, &angle);
  quat_text = g_strdup_printf ("%.6f, %.6f, %.6f, %.6f", q.x, q.y, q.z, q.w);
  /* TRANSLATORS: axis-angle read-out: the unit axis (x, y, z), then the angle in degrees */
  axis_text = g_strdup_printf (_ ("(%.4f, %.4f, %.4f) %.3f°"), axis.x, axis.y, axis.z, angle / DEG);
  gtk_entry_set_text (self->quat_entry, quat_text);
  gtk_entry_set_text (self->axis_angle_entry, axis_text);
  self->quat_copy = g_strdup_printf ("%.17g, %.17g, %.17g, %.17g", q.x, q.y, q.z, q.w);
  self->axis_angle_copy
      = g_strdup_printf ("%.17g, %.17g, %.17g, %.17g", axis.x, axis.y, axis.z, angle / DEG);

  double distance = b_euler_lock_distance (e, self->order);
  gboolean warn = distance < GIMBAL_WARN_DEGREES * DEG;
  if (warn)
    {
      BEuler alt = b_euler_alternate (e, self->order);
      g_autofree char *first = angle_name (self->order, 0, FALSE);
      g_autofree char *middle = angle_name (self->order, 1, FALSE);
      g_autofree char *last = angle_name (self->order, 2, FALSE);
      g_autofree char *a0 = broome_euler_fields_format_degrees (alt.v[0] / DEG);
      g_autofree char *a1 = broome_euler_fields_format_degrees (alt.v[1] / DEG);
      g_autofree char *a2 = broome_euler_fields_format_degrees (alt.v[2] / DEG);
      g_autofree char *text = NULL;
      double lock = b_euler_order_is_proper (self->order)
                        ? round (e.v[1] / G_PI) * 180
                        : round ((e.v[1] / DEG - 90) / 180) * 180 + 90;

      text = g_strdup_printf (
          /* TRANSLATORS: the gimbal-lock warning. %1$s is the middle angle's name ("Y angle"),
           * %2$.1f its distance from the lock value %3$.0f (degrees); %4$s and %5$s the first
           * and last angles' names; %6$s..%8$s the equivalent triple in degrees. */
          _ ("Gimbal lock: the %1$s is %2$.1f° from %3$.0f°. The first and last rings line up, so "
             "the %4$s and the %5$s turn about nearly the same axis: one degree of freedom is "
             "lost, and in-betweens through here can swing.\nThe same rotation: %4$s %6$s°, %1$s "
             "%7$s°, %5$s %8$s°."),
          middle, distance / DEG, lock, first, last, a0, a1, a2);
      gtk_label_set_text (self->gimbal_label, text);
    }
  gtk_widget_set_visible (GTK_WIDGET (self->gimbal_bar), warn);
}

static void
show_values (BroomeEulerFields *self)
{
  self->updating = TRUE;
  gtk_combo_box_set_active_id (self->order_combo, b_euler_order_name (self->order));
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->interp_combo), b_interp_name (self->interp));
  for (guint k = 0; k < 3; k++)
    {
      set_error (GTK_WIDGET (spin_at (self, k)), FALSE);
      gtk_spin_button_set_value (spin_at (self, k), self->degrees[k]);
    }
  self->updating = FALSE;
  update_labels (self);
  update_readouts (self);
}

static void
emit_changed (BroomeEulerFields *self)
{
  update_readouts (self);
  g_signal_emit (self, signals[CHANGED], 0);
}

/* Typing updates the read-outs and the preview as soon as the text is a number; the field is
 * only marked bad once committed, so "-" on the way to "-45" is not an error. */
static void
on_angle_spin_changed (GtkEditable *editable, BroomeEulerFields *self)
{
  int k = spin_index (self, GTK_SPIN_BUTTON (editable));
  double v;

  if (self->updating)
    return;
  if (broome_euler_fields_parse_degrees (gtk_entry_get_text (GTK_ENTRY (editable)), &v))
    {
      gboolean same = self->valid[k] && v == self->degrees[k];
      self->degrees[k] = v;
      self->valid[k] = TRUE;
      set_error (GTK_WIDGET (editable), FALSE);
      if (!same)
        emit_changed (self);
    }
  else if (self->valid[k])
    {
      self->valid[k] = FALSE;
      update_readouts (self);
    }
}

static int
on_angle_spin_input (GtkSpinButton *spin, double *new_value, BroomeEulerFields *self)
{
  int k = spin_index (self, spin);
  double v;

  /* Text as the fields wrote it stands for the value it shows, all its digits: leaving a field
   * the artist did not touch changes nothing. */
  if (self->valid[k] && self->shown[k] != NULL
      && g_strcmp0 (gtk_entry_get_text (GTK_ENTRY (spin)), self->shown[k]) == 0)
    {
      *new_value = self->degrees[k];
      return TRUE;
    }

  if (!broome_euler_fields_parse_degrees (gtk_entry_get_text (GTK_ENTRY (spin)), &v))
    {
      self->valid[k] = FALSE;
      set_error (GTK_WIDGET (spin), TRUE);
      update_readouts (self);
      return GTK_INPUT_ERROR;
    }
  *new_value = v;
  return TRUE;
}

/* The spin button would write the value at its three digits; typed values keep theirs. While
 * the text is bad it stays as typed, so the artist sees what was refused. */
static gboolean
on_angle_spin_output (GtkSpinButton *spin, BroomeEulerFields *self)
{
  int k = spin_index (self, spin);
  g_autofree char *text = NULL;
  gboolean updating = self->updating;

  if (!self->valid[k])
    return TRUE;
  text = broome_euler_fields_format_degrees (gtk_spin_button_get_value (spin));
  g_free (self->shown[k]);
  self->shown[k] = g_strdup (text);
  if (g_strcmp0 (text, gtk_entry_get_text (GTK_ENTRY (spin))) != 0)
    {
      double typed;
      /* The adjustment holds the typed value; only rewrite text that reads differently. */
      if (!(broome_euler_fields_parse_degrees (gtk_entry_get_text (GTK_ENTRY (spin)), &typed)
            && typed == gtk_spin_button_get_value (spin)))
        {
          self->updating = TRUE;
          gtk_entry_set_text (GTK_ENTRY (spin), text);
          self->updating = updating;
        }
    }
  return TRUE;
}

/* Arrows, the wheel, page keys and a committed text all end here. */
static void
on_angle_spin_value_changed (GtkSpinButton *spin, BroomeEulerFields *self)
{
  int k = spin_index (self, spin);
  double v = gtk_spin_button_get_value (spin);

  if (self->updating || v == self->degrees[k])
    {
      /* GTK reports its own refusal of bad text as value-changed with the value unchanged:
       * the field stays refused. */
      return;
    }
  self->degrees[k] = v;
  if (!self->valid[k])
    {
      /* An arrow from a refused text: the number replaces it. */
      g_autofree char *text = broome_euler_fields_format_degrees (v);
      self->valid[k] = TRUE;
      self->updating = TRUE;
      gtk_entry_set_text (GTK_ENTRY (spin), text);
      self->updating = FALSE;
    }
  set_error (GTK_WIDGET (spin), FALSE);
  emit_changed (self);
}

/* A new order shows the same rotation, in the numbers nearest the old ones. */
static void
on_order_combo_changed (GtkComboBox *combo, BroomeEulerFields *self)
{
  const char *id = gtk_combo_box_get_active_id (combo);
  BEulerOrder order;

  if (self->updating || id == NULL || !b_euler_order_from_name (id, &order) || order == self->order)
    return;
  if (all_valid (self))
    {
      BEuler e = broome_euler_reexpress (current_euler (self), self->order, order);
      for (guint k = 0; k < 3; k++)
        self->degrees[k] = e.v[k] / DEG;
    }
  self->order = order;
  show_values (self);
  g_signal_emit (self, signals[CHANGED], 0);
}

static void
on_interp_combo_changed (GtkComboBox *combo, BroomeEulerFields *self)
{
  const char *id = gtk_combo_box_get_active_id (combo);
  BInterp interp;

  if (self->updating || id == NULL || !b_interp_from_name (id, &interp) || interp == self->interp)
    return;
  self->interp = interp;
  g_signal_emit (self, signals[CHANGED], 0);
}

static void
copy_text (BroomeEulerFields *self, const char *text)
{
  if (text != NULL)
    gtk_clipboard_set_text (gtk_widget_get_clipboard (GTK_WIDGET (self), GDK_SELECTION_CLIPBOARD),
                            text, -1);
}

static void
on_copy_quat_button_clicked (GtkButton *button, BroomeEulerFields *self)
{
  copy_text (self, self->quat_copy);
}

static void
on_copy_axis_angle_button_clicked (GtkButton *button, BroomeEulerFields *self)
{
  copy_text (self, self->axis_angle_copy);
}

static void
on_equivalent_button_clicked (GtkButton *button, BroomeEulerFields *self)
{
  broome_euler_fields_use_equivalent (self);
}

static gboolean
order_row_is_separator (GtkTreeModel *model, GtkTreeIter *iter, gpointer data)
{
  g_autofree char *id = NULL;
  g_autofree char *text = NULL;

  gtk_tree_model_get (model, iter, ORDER_COLUMN_ID, &id, ORDER_COLUMN_TEXT, &text, -1);
  return id != NULL && *id == '\0' && text != NULL && *text == '\0';
}

static void
append_order (GtkTreeStore *store, GtkTreeIter *parent, BEulerOrder order)
{
  GtkTreeIter iter;
  g_autofree char *text = NULL;

  text = g_strdup_printf ("%s    %s", b_euler_order_name (order), b_euler_order_product (order));
  gtk_tree_store_append (store, &iter, parent);
  gtk_tree_store_set (store, &iter, ORDER_COLUMN_ID, b_euler_order_name (order), ORDER_COLUMN_TEXT,
                      text, -1);
}

/* The six Tait-Bryan orders about fixed axes are what artists use, so they come first; the
 * proper Euler and rotating-frame orders wait under "More". */
static void
fill_order_combo (BroomeEulerFields *self)
{
  static const BEulerOrder common[]
      = { B_EULER_XYZ, B_EULER_XZY, B_EULER_YZX, B_EULER_YXZ, B_EULER_ZXY, B_EULER_ZYX };
  static const BEulerOrder more[] = {
    B_EULER_XYX,  B_EULER_XZX,     B_EULER_YZY,  B_EULER_YXY,  B_EULER_ZXZ,
    B_EULER_ZYZ,  (BEulerOrder)-1, B_EULER_rXYZ, B_EULER_rXZY, B_EULER_rYZX,
    B_EULER_rYXZ, B_EULER_rZXY,    B_EULER_rZYX, B_EULER_rXYX, B_EULER_rXZX,
    B_EULER_rYZY, B_EULER_rYXY,    B_EULER_rZXZ, B_EULER_rZYZ,
  };
  g_autoptr (GtkTreeStore) store
      = gtk_tree_store_new (ORDER_N_COLUMNS, G_TYPE_STRING, G_TYPE_STRING);
  GtkTreeIter parent, iter;

  for (guint i = 0; i < G_N_ELEMENTS (common); i++)
    append_order (store, NULL, common[i]);
  gtk_tree_store_append (store, &parent, NULL);
  gtk_tree_store_set (store, &parent, ORDER_COLUMN_ID, "", ORDER_COLUMN_TEXT, _ ("More"), -1);
  for (guint i = 0; i < G_N_ELEMENTS (more); i++)
    {
      if (more[i] != (BEulerOrder)-1)
        {
          append_order (store, &parent, more[i]);
          continue;
        }
      /* Between the proper Euler orders and the rotating-frame ones. */
      gtk_tree_store_append (store, &iter, &parent);
      gtk_tree_store_set (store, &iter, ORDER_COLUMN_ID, "", ORDER_COLUMN_TEXT, "", -1);
    }
  gtk_combo_box_set_model (self->order_combo, GTK_TREE_MODEL (store));
  gtk_combo_box_set_id_column (self->order_combo, ORDER_COLUMN_ID);
  gtk_combo_box_set_row_separator_func (self->order_combo, order_row_is_separator, NULL, NULL);
}

static void
broome_euler_fields_finalize (GObject *object)
{
  BroomeEulerFields *self = BROOME_EULER_FIELDS (object);

  g_free (self->quat_copy);
  g_free (self->axis_angle_copy);
  for (guint k = 0; k < 3; k++)
    g_free (self->shown[k]);
  G_OBJECT_CLASS (broome_euler_fields_parent_class)->finalize (object);
}

static void
broome_euler_fields_class_init (BroomeEulerFieldsClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->finalize = broome_euler_fields_finalize;

  /* changed: the artist changed the order, an angle (a valid one) or the interpolation. */
  signals[CHANGED] = g_signal_new ("changed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL,
                                   NULL, NULL, G_TYPE_NONE, 0);

  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-euler-fields.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, order_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, angle_label0);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, angle_label1);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, angle_label2);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, angle_spin0);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, angle_spin1);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, angle_spin2);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, interp_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, interp_combo);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, quat_entry);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, axis_angle_entry);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, gimbal_bar);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, gimbal_label);
  gtk_widget_class_bind_template_child (widget_class, BroomeEulerFields, label_group);
  gtk_widget_class_bind_template_callback (widget_class, on_order_combo_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_angle_spin_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_angle_spin_value_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_angle_spin_input);
  gtk_widget_class_bind_template_callback (widget_class, on_angle_spin_output);
  gtk_widget_class_bind_template_callback (widget_class, on_interp_combo_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_copy_quat_button_clicked);
  gtk_widget_class_bind_template_callback (widget_class, on_copy_axis_angle_button_clicked);
  gtk_widget_class_bind_template_callback (widget_class, on_equivalent_button_clicked);

  gtk_widget_class_set_css_name (widget_class, "eulerfields");
}

static void
broome_euler_fields_init (BroomeEulerFields *self)
{
  static const char *const names[]
      = { N_ ("Rotation order"), N_ ("Interpolation"), N_ ("Quaternion"), N_ ("Axis-angle") };
  GtkWidget *named[G_N_ELEMENTS (names)];

  gtk_widget_init_template (GTK_WIDGET (self));
  fill_order_combo (self);

  /* The labels are the names; said once more so every toolkit version reports them. */
  named[0] = GTK_WIDGET (self->order_combo);
  named[1] = GTK_WIDGET (self->interp_combo);
  named[2] = GTK_WIDGET (self->quat_entry);
  named[3] = GTK_WIDGET (self->axis_angle_entry);
  for (guint i = 0; i < G_N_ELEMENTS (names); i++)
    atk_object_set_name (gtk_widget_get_accessible (named[i]), _ (names[i]));

  self->order = B_EULER_XYZ;
  self->interp = B_INTERP_SLERP;
  for (guint k = 0; k < 3; k++)
    self->valid[k] = TRUE;
  show_values (self);
}

GtkWidget *
broome_euler_fields_new (void)
{
  return g_object_new (BROOME_TYPE_EULER_FIELDS, NULL);
}

void
broome_euler_fields_set (BroomeEulerFields *self, BEulerOrder order, BEuler euler, BInterp interp)
{
  g_return_if_fail (BROOME_IS_EULER_FIELDS (self));
  g_return_if_fail (b_euler_order_is_valid (order));
  g_return_if_fail ((guint)interp < B_INTERP_N_MODES);

  self->order = order;
  self->interp = interp;
  for (guint k = 0; k < 3; k++)
    {
      /* Degrees round-trip to the same radians only up to the last bit; the fields hold what
       * the artist would have typed. */
      self->degrees[k] = CLAMP (euler.v[k] / DEG, -BROOME_EULER_FIELDS_MAX_DEGREES,
                                BROOME_EULER_FIELDS_MAX_DEGREES);
      self->valid[k] = isfinite (euler.v[k]);
    }
  show_values (self);
}

BEulerOrder
broome_euler_fields_get_order (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), B_EULER_XYZ);
  return self->order;
}

gboolean
broome_euler_fields_get_euler (BroomeEulerFields *self, BEuler *euler)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), FALSE);

  if (!all_valid (self))
    return FALSE;
  if (euler)
    *euler = current_euler (self);
  return TRUE;
}

BInterp
broome_euler_fields_get_interp (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), B_INTERP_SLERP);
  return self->interp;
}

gboolean
broome_euler_fields_validate (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), FALSE);

  for (guint k = 0; k < 3; k++)
    {
      GtkSpinButton *spin = spin_at (self, k);
      double v;
      if (broome_euler_fields_parse_degrees (gtk_entry_get_text (GTK_ENTRY (spin)), &v))
        {
          if (!self->valid[k] || v != self->degrees[k])
            {
              self->degrees[k] = v;
              self->valid[k] = TRUE;
              emit_changed (self);
            }
          set_error (GTK_WIDGET (spin), FALSE);
        }
      else
        {
          self->valid[k] = FALSE;
          set_error (GTK_WIDGET (spin), TRUE);
        }
    }
  update_readouts (self);
  return all_valid (self);
}

gboolean
broome_euler_fields_get_gimbal_warning_shown (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), FALSE);
  return gtk_widget_get_visible (GTK_WIDGET (self->gimbal_bar));
}

void
broome_euler_fields_use_equivalent (BroomeEulerFields *self)
{
  BEuler alt;

  g_return_if_fail (BROOME_IS_EULER_FIELDS (self));

  if (!all_valid (self))
    return;
  alt = b_euler_alternate (current_euler (self), self->order);
  for (guint k = 0; k < 3; k++)
    self->degrees[k] = alt.v[k] / DEG;
  show_values (self);
  g_signal_emit (self, signals[CHANGED], 0);
}

void
broome_euler_fields_set_show_interpolation (BroomeEulerFields *self, gboolean show)
{
  g_return_if_fail (BROOME_IS_EULER_FIELDS (self));
  gtk_widget_set_visible (GTK_WIDGET (self->interp_label), show);
  gtk_widget_set_visible (GTK_WIDGET (self->interp_combo), show);
}

GtkSizeGroup *
broome_euler_fields_get_label_size_group (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), NULL);
  return self->label_group;
}

GtkSpinButton *
broome_euler_fields_get_angle_spin (BroomeEulerFields *self, guint k)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), NULL);
  g_return_val_if_fail (k < 3, NULL);
  return spin_at (self, k);
}

GtkLabel *
broome_euler_fields_get_angle_label (BroomeEulerFields *self, guint k)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), NULL);
  g_return_val_if_fail (k < 3, NULL);
  return label_at (self, k);
}

GtkComboBox *
broome_euler_fields_get_order_combo (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), NULL);
  return self->order_combo;
}

GtkComboBox *
broome_euler_fields_get_interp_combo (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), NULL);
  return GTK_COMBO_BOX (self->interp_combo);
}

const char *
broome_euler_fields_get_quaternion_text (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), NULL);
  return gtk_entry_get_text (self->quat_entry);
}

const char *
broome_euler_fields_get_axis_angle_text (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), NULL);
  return gtk_entry_get_text (self->axis_angle_entry);
}

const char *
broome_euler_fields_get_gimbal_text (BroomeEulerFields *self)
{
  g_return_val_if_fail (BROOME_IS_EULER_FIELDS (self), NULL);
  return gtk_label_get_text (self->gimbal_label);
}
