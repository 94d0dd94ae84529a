/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeExportDialog: what the command line's export offers (format, clip, resampling and
 * baking rates, key-reduction tolerances, BVH rotation order, glTF skin), starting from the
 * last options used; it exports a copy of the document in a worker thread with progress and
 * Cancel, and reports the keys kept and the measured errors. */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"
#include "io.h"

G_BEGIN_DECLS

#define BROOME_TYPE_EXPORT_DIALOG (broome_export_dialog_get_type ())
G_DECLARE_FINAL_TYPE (BroomeExportDialog, broome_export_dialog, BROOME, EXPORT_DIALOG, GtkDialog)

GtkWidget *broome_export_dialog_new (GtkWindow *parent, BroomeDocument *document);

/* The options as the widgets set them; the clip name is borrowed from the dialog. */
void broome_export_dialog_get_options (BroomeExportDialog *self, BExportOptions *options);
BFormat broome_export_dialog_get_format (BroomeExportDialog *self);
void broome_export_dialog_set_format (BroomeExportDialog *self, BFormat format);
/* NULL for every clip. */
void broome_export_dialog_set_clip (BroomeExportDialog *self, const char *clip);

/* Starts the export to path as the Export button does after its file chooser (the
 * extension is made to match the format). The options are saved as the next defaults.
 * "finished" (a GError or NULL on success) is emitted when it ends. */
void broome_export_dialog_export_to (BroomeExportDialog *self, const char *path);
gboolean broome_export_dialog_is_running (BroomeExportDialog *self);
/* Cancels a running export; what was there before stays, no partial file is written. */
void broome_export_dialog_cancel (BroomeExportDialog *self);
/* What the dialog reports after the export (keys, errors) or its error, or NULL. */
const char *broome_export_dialog_get_result (BroomeExportDialog *self);
/* The report of the last successful export. */
const BExportReport *broome_export_dialog_get_report (BroomeExportDialog *self);
/* Highest progress fraction the writer reported (0 to 1) in the last export. */
double broome_export_dialog_get_progress (BroomeExportDialog *self);

/* The extension ("gltf", "glb", "bvh") of an export format. */
const char *broome_export_format_extension (BFormat format);

G_END_DECLS
