/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What every fuzz target checks about a loaded document, shared by the libFuzzer targets and
 * the corpus replay the normal suite runs (replay.c). A broken invariant aborts with a message,
 * which libFuzzer records as a crash and the replay test reports as a failure. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* The fuzzer's entry point, defined once per target. */
int LLVMFuzzerTestOneInput (const guint8 *data, size_t size);

/* Once per process: GLib criticals and warnings abort (a g_return_if_fail tripped by a loaded
 * document is a finding), messages are silenced. */
void b_fuzz_init (void);

/* A load either returned a document or set a B_IO_ERROR (G_FILE_ERROR for external glTF
 * buffers), never both, never neither. */
void b_fuzz_check_result (const BDocument *doc, GError *error, const char *what);

/* doc passes b_document_validate, every stored number is finite, and sampling every clip at
 * its keys, between them and outside its range gives finite local transforms. */
void b_fuzz_check_document (const BDocument *doc, const char *what);

/* Same bones (count, parents) and clips (count); when same_names, the same clip names and bone
 * names (except leaves without keys, which a format may turn into end sites and rename). */
void b_fuzz_check_same_structure (const BDocument *a, const BDocument *b, gboolean same_names,
                                  const char *what);

/* A folder for files a round trip writes (under /dev/shm when there is one: saves fsync). */
const char *b_fuzz_scratch_folder (void);

G_END_DECLS
