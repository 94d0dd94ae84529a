/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The benchmarks' view into the editor (build-aux/bench): with BROOME_FRAME_LOG=PATH set, a
 * line per render, paint, scrub and start-up stage (main, startup, gtk-started, startup-done,
 * activate, window-built, presented) is appended to PATH ("MICROSECONDS EVENT ARGS", monotonic
 * clock); BROOME_BENCH_PLAY=1 plays the clip in a loop from the frame clock and
 * BROOME_BENCH_SELECT=N selects bone N, so a benchmark can drive playback without a pointer.
 * Without those variables every call returns at once. */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"

G_BEGIN_DECLS

gboolean broome_frame_log_enabled (void);
/* Appends "TIME EVENT FORMATTED" (TIME: g_get_monotonic_time) when the log is on. */
void broome_frame_log (const char *event, const char *format, ...) G_GNUC_PRINTF (2, 3);
/* A viewport is realized: logs its paints (frame clock after-paint) once per toplevel and
 * starts the benchmark playback / selection on document. */
void broome_frame_log_watch (GtkWidget *widget, BroomeDocument *document);

G_END_DECLS
