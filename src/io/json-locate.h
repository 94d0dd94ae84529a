/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What cJSON lacks for Broome's JSON files: a strict syntax check with line and column (run
 * before cJSON, which recurses and reports no position), the position of the value a JSON
 * pointer names (for FILE:LINE:COL: POINTER: message errors), and exact text output
 * (numbers that read back bit-exact, escaped strings). */
#pragma once

#include <cjson/cJSON.h>

#include "io.h"

G_BEGIN_DECLS

/* Line and column (both from 1) of a byte offset. Columns count characters (code points), a
 * tab is one; a leading UTF-8 byte order mark takes no column. */
void b_json_position (const char *text, gsize length, gsize offset, guint *line, guint *column);

/* Checks that text is exactly one JSON value (RFC 8259: no comments, no trailing commas,
 * strict numbers and escapes), valid UTF-8 without NUL bytes, nested at most max_depth
 * arrays/objects deep, numbers at most 63 characters (cJSON cuts longer ones), at most
 * B_IO_MAX_JSON_VALUES values. On failure returns FALSE and gives the kind (B_IO_ERROR_PARSE,
 * or B_IO_ERROR_LIMIT for the depth and the number of values), the
 * byte offset of the problem, the JSON pointer of the value being read there and a translated
 * message (both allocated). */
gboolean b_json_check (const char *text, gsize length, guint max_depth, BIoError *error_code,
                       gsize *error_offset, char **error_pointer, char **error_message);

/* Byte offset of the value pointer names in text (which must pass b_json_check), or of its
 * deepest existing ancestor when part of the path does not exist. */
gsize b_json_locate (const char *text, gsize length, const char *pointer);

/* Size limit, b_json_check with B_IO_MAX_JSON_DEPTH, then cJSON: the parsed tree, or NULL and
 * a B_IO_ERROR_PARSE / B_IO_ERROR_LIMIT error "PATH:LINE:COL: POINTER: message". */
cJSON *b_json_parse (const char *path, const char *text, gsize length, GError **error);

/* Sets a B_IO_ERROR "PATH:LINE:COL: POINTER: message" locating pointer in text. The empty
 * pointer (the whole document) is shown as "/". */
void b_json_set_error (GError **error, BIoError code, const char *path, const char *text,
                       gsize length, const char *pointer, const char *format, ...)
  G_GNUC_PRINTF (7, 8);
/* The same text, for warnings. */
char *b_json_format_location (const char *path, const char *text, gsize length,
                              const char *pointer);

/* JSON pointers (RFC 6901): appends "/key" (escaping ~ and /) or "/index". */
void b_json_pointer_append_key (GString *pointer, const char *key);
void b_json_pointer_append_index (GString *pointer, guint index);

/* The shortest of %.15g, %.16g, %.17g that reads back to the same bits (-0 stays "-0").
 * Non-finite values, which JSON cannot hold, are written as null. */
void b_json_append_double (GString *out, double value);
/* A quoted JSON string: ", \ and control characters escaped, other UTF-8 kept as is. */
void b_json_append_string (GString *out, const char *s);

G_END_DECLS
