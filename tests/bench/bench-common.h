/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the C benchmarks share: thread CPU time, medians, and a seeded mocap-like clip. */
#pragma once

#include <stdio.h>

#include "document.h"

G_BEGIN_DECLS

/* Thread CPU time in seconds: on a shared machine the wall clock also counts the time other
 * processes had the core. */
double bench_cpu_seconds (void);
double bench_wall_seconds (void);
/* Sorts values in place and returns the median. */
double bench_median (double *values, guint n);
double bench_percentile (double *values, guint n, double p);

/* A skeleton of n_bones in chains of four hanging from random earlier bones (depth and
 * fan-out of a mocap rig with fingers), every bone with a rotation track of keys at key_rate
 * over duration seconds (smooth random motion: per axis a base angle plus a sine of random
 * amplitude and frequency, as mocap), the root with a translation track too; every key
 * interpolated with interp. Seeded: the same arguments give the same document. */
BDocument *bench_mocap_document (guint n_bones, double duration, double key_rate, BInterp interp,
                                 guint32 seed);

/* Writes skeleton and the first clip as JSON keyframes for the JavaScript peers:
 * {"duration", "bones": [{"name", "parent", "rest": [x, y, z]}], "rotations": [{"bone",
 * "times": [...], "values": [x, y, z, w, ...]}], "translations": [...]}, numbers exact. */
gboolean bench_write_clip_json (const BDocument *doc, const char *path, GError **error);

G_END_DECLS
