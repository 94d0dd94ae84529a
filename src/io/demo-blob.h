/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The demo scene in the binary form the build makes of data/demo.broome (make-demo-blob):
 * the document's fields as this build lays them out, so starting the command line or the
 * editor does not parse and check 40 KB of JSON. Private to demo.c and its tests. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* The document's bones, clips and keys, with the build's sizes of its types first. */
GBytes *b_demo_blob_write (const BDocument *doc);
/* The document written by b_demo_blob_write in this build, or NULL when data is anything
 * else (another build's sizes, truncated, a bone or key that does not validate). */
BDocument *b_demo_blob_read (const guint8 *data, gsize length);

/* The blob compiled into this build (demo-blob-data.c, generated). */
extern const guint8 b_demo_blob_data[];
extern const gsize b_demo_blob_length;

G_END_DECLS
