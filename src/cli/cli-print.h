/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The JSON that --info and --print-pose print, with doubles that read back bit-exact. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* {"bones": [{"name", "parent"}], "clips": [{"name", "duration", "key_rate", "loop", "keys"}]},
 * plus, when prepared (the document after --export-fps/--reduce) is not NULL, each clip's
 * "keys_after" and the report's "keys_before", "keys_after", "max_angle_error_deg" and
 * "max_distance_error". */
void broome_cli_append_info (GString *out, const BDocument *doc, const BDocument *prepared,
                             const BExportReport *report);

/* {"time", "bones": [{"name", "parent", "rotation", "translation", "world_position",
 * "world_rotation"}]} for each time, in an array when there are several. */
void broome_cli_append_poses (GString *out, const BDocument *doc, guint clip,
                              const double *times, guint n_times);

G_END_DECLS
