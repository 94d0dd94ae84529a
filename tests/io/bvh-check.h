/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the BVH test programs share: reading the shared files, importing with the error shown
 * on failure, and comparing a document with the reference evaluator or with another document
 * frame by frame. Failures are reported with g_test_fail_printf naming frame and bone. */
#pragma once

#include "bvh-reference.h"
#include "bvh.h"
#include "sample.h"

G_BEGIN_DECLS

/* $BROOME_SHARED_DATA/bvh/<name>, or NULL (with the test skipped) when it is not there. */
char *bvh_check_shared_path (const char *name);
/* Sorted paths of every .bvh file in $BROOME_SHARED_DATA/bvh (fails the test if none). */
GPtrArray *bvh_check_shared_files (void);
char *bvh_check_read (const char *path, gsize *length);
/* b_bvh_load_data, failing the test with the error's message. */
BDocument *bvh_check_import (const char *path, const char *text, gsize length);
/* b_bvh_to_string, failing the test with the error's message. */
char *bvh_check_export (const BDocument *doc, const BExportOptions *options, gsize *length);

/* Angle of the rotation between unit quaternions a and b (either sign), accurate near 0. */
double bvh_check_angle (BQuat a, BQuat b);

/* The document imported from text against the reference evaluator's reading of it: the
 * skeleton (names, parents, offsets, orders) and, at every frame, every joint's world
 * position and local rotation matrix within tolerance. Returns FALSE after failing. */
gboolean bvh_check_against_reference (const BDocument *doc, const char *text, double tolerance);

/* The motion of clip 0 of a and b, bones matched by name, sampled at frames f / rate_a and
 * f / rate_b for f < n_frames: local rotations within max_angle (radians), world joint
 * positions within max_distance. Every bone of a must be in b. Returns FALSE after failing. */
gboolean bvh_check_same_motion (const BDocument *a, double rate_a, const BDocument *b,
                                double rate_b, guint n_frames, double max_angle,
                                double max_distance);

G_END_DECLS
