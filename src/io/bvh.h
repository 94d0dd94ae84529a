/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH motion capture: import (the whole grammar, errors with line and column) and export
 * (per-bone channel order, continuous angles). */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* One clip named after the file (without extension), one key per frame, slerp segments. */
BDocument *b_bvh_load_data (const char *path, const char *data, gsize length, GError **error);
/* The clip options->clip (or the first), at its key rate or options->fps. */
char *b_bvh_to_string (const BDocument *doc, const BExportOptions *options, gsize *length,
                       GError **error);

G_END_DECLS
