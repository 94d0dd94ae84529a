/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The native .broome file: JSON ("format": "broome", "version": 1), lossless and strict. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* Errors read FILE:LINE:COL: JSON-POINTER: what is wrong. Non-unit quaternions are normalized
 * and reported through warnings (may be NULL: one message per line appended). */
BDocument *b_broome_load_data (const char *path, const char *data, gsize length,
                               GString *warnings, GError **error);
/* The whole file text; doubles written so they read back bit-exact ("%.17g" shortest). */
char *b_broome_to_string (const BDocument *doc);
gboolean b_broome_save (const BDocument *doc, const char *path, GError **error);

G_END_DECLS
