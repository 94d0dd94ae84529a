/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Resampling ("store 10 fps, play 30+") and error-bounded key reduction, on a copy of a clip,
 * for every export format. The error is measured by re-sampling, not assumed. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* Every track of clip re-keyed at fps (keys at 0, 1/fps, ... and the last key's time),
 * slerp/linear segments, sampled from the original. */
BClip *b_clip_resample (const BSkeleton *skeleton, const BClip *clip, double fps);
/* Removes keys while the clip stays within max_angle (radians, every bone's local rotation)
 * and max_distance (world joint positions; <= 0: unbounded) of the original at every original
 * key time. Fills report (keys before/after, measured maximum errors). */
BClip *b_clip_reduce (const BSkeleton *skeleton, const BClip *clip, double max_angle,
                      double max_distance, BExportReport *report);
/* Maximum errors of candidate against reference, sampled at the given times. */
void b_clip_measure_error (const BSkeleton *skeleton, const BClip *reference,
                           const BClip *candidate, const double *times, guint n_times,
                           double *max_angle, double *max_distance);
/* Applies options->fps and the reduction tolerances to every clip of a copy of doc. */
BDocument *b_document_prepare_export (const BDocument *doc, const BExportOptions *options,
                                      BExportReport *report);

G_END_DECLS
