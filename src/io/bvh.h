/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH motion capture: import (the whole grammar, errors with line and column) and export
 * (per-bone channel order, continuous angles). */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* One clip named after the file (without extension), one key per frame, slerp segments.
 *
 * What the importer decides where files differ:
 * - keywords and channel names are matched case-insensitively ("End site", "XROTATION");
 *   a joint name is the rest of its line, trimmed (names may contain spaces);
 * - lines end at LF (CRLF works: CR counts as a blank); a leading UTF-8 BOM is skipped;
 * - CHANNELS lists 0, 3 or 6 channels: each of X/Y/Z position and X/Y/Z rotation at most
 *   once, rotations all three or none, positions all three or none, any order; a joint
 *   without CHANNELS has none. End Sites have an OFFSET and nothing else;
 * - each frame is one line holding exactly as many values as the hierarchy has channels;
 *   blank lines are skipped;
 * - a duplicate joint name is made unique ("Hand", "Hand_2", ...) rather than refused, so
 *   batch conversion of real files does not stop on a naming slip; End Sites are named
 *   "<parent>_end" (made unique the same way);
 * - 0 or 1 frames are valid; then the clip lasts one frame time (clips cannot be empty) and
 *   "Frame Time: 0" is accepted, meaning 30 fps;
 * - joints without rotation channels display as XYZ, End Sites as their parent.
 * Errors are B_IO_ERROR_PARSE (syntax), _INVALID (wrong values, Frames: disagreeing with the
 * data) or _LIMIT, with messages "PATH:LINE:COLUMN: what" (columns count characters, a tab
 * is one). */
BDocument *b_bvh_load_data (const char *path, const char *data, gsize length, GError **error);

/* The clip options->clip (or the first), at its key rate or options->fps.
 *
 * - Channel order per joint: the bone's order when it is a static Tait-Bryan order; a
 *   rotating Tait-Bryan order becomes the static order with the same matrix (rXYZ -> ZYX);
 *   proper Euler orders (XYX, ...) cannot be written as BVH channels and fall back to the
 *   most common mocap order, "Zrotation Xrotation Yrotation" (our YXZ).
 *   options->bvh_order >= 0 forces one order on every joint (mapped the same way; a proper
 *   Euler order is refused with B_IO_ERROR_UNSUPPORTED).
 * - Roots have 6 channels, other joints 3 unless they have translation keys. Leaf bones with
 *   neither rotation nor translation keys become End Sites.
 * - Frames at i * frame time from 0 over the clip's duration, sampled with b_sample_clip (so
 *   every interpolation exports as it plays); a clip whose keys are all at time 0 writes 1
 *   frame. "Frame Time:" is the shortest decimal whose reciprocal is the rate, so the
 *   re-imported key rate is the same double. Numbers are printed with 15 significant digits.
 * - OFFSET is the rest translation, position channels the rest of the sampled translation;
 *   rest rotations are folded into the rotation channels; scale is not representable and is
 *   dropped. Lengths are multiplied by options->scale (1 when 0).
 * - Angles come from b_euler_from_quat_hint with the previous frame's triple (the first
 *   frame starts from its key's hint), so there are no 360 degree jumps.
 * options may be NULL (defaults). */
char *b_bvh_to_string (const BDocument *doc, const BExportOptions *options, gsize *length,
                       GError **error);

/* Added by the BVH engineer. */

/* The order of a CHANNELS list given as its letters in file order ("ZXY" means
 * "Zrotation Xrotation Yrotation", which is our static YXZ), case-insensitive; FALSE unless
 * three distinct letters of X, Y, Z. For --bvh-rotation-order. */
gboolean b_bvh_order_from_channels (const char *letters, BEulerOrder *order);
/* The order a BVH export writes for a bone's order (see above): a static Tait-Bryan order;
 * FALSE for a proper Euler order when strict, else YXZ for those. */
gboolean b_bvh_channel_order (BEulerOrder order, gboolean strict, BEulerOrder *out);

/* Added for batch conversion: b_io_save (b_io_load (path), out_path, options) for a .bvh
 * file and a .glb or .gltf out_path, with the same result and errors, but for the common
 * case (no --clip, --export-fps or --reduce; segments glTF plays as LINEAR) without
 * building tracks: a fraction of the time and memory. options may be NULL. */
gboolean b_bvh_convert_to_gltf (const char *path, const char *out_path,
                                const BExportOptions *options, GError **error);

G_END_DECLS
