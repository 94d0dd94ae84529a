/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeBoneProperties: the side-bar panel for the selected bone: name, parent, Euler order,
 * rest translation and rest rotation (as Euler angles in the bone's order), each edit an
 * undoable command. */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"

G_BEGIN_DECLS

#define BROOME_TYPE_BONE_PROPERTIES (broome_bone_properties_get_type ())
G_DECLARE_FINAL_TYPE (BroomeBoneProperties, broome_bone_properties, BROOME, BONE_PROPERTIES, GtkBin)

GtkWidget *broome_bone_properties_new (void);
void broome_bone_properties_set_document (BroomeBoneProperties *self, BroomeDocument *document);

G_END_DECLS
