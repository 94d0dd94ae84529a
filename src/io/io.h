/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading and writing documents by file name: the error domain every loader reports in, the
 * export options the command line and the export dialog share, and the dispatch by extension
 * (.broome, .bvh, .gltf, .glb). Loaders parse, validate and build a new document; they never
 * touch one that is open. Writers write a temporary file beside the target and rename it. */
#pragma once

#include <gio/gio.h>
#include "document.h"

G_BEGIN_DECLS

#define B_IO_ERROR (b_io_error_quark ())
GQuark b_io_error_quark (void);

typedef enum
{
  B_IO_ERROR_PARSE,       /* not the syntax of the format */
  B_IO_ERROR_INVALID,     /* well-formed but wrong: missing field, wrong type, bad value */
  B_IO_ERROR_UNSUPPORTED, /* a version or feature Broome does not read */
  B_IO_ERROR_LIMIT,       /* larger than the limits that keep hostile files safe */
  B_IO_ERROR_FORMAT,      /* unknown file extension */
  B_IO_ERROR_WRITE,       /* the file could not be written */
  B_IO_ERROR_CANCELLED,
} BIoError;

typedef enum
{
  B_FORMAT_UNKNOWN,
  B_FORMAT_BROOME,
  B_FORMAT_BVH,
  B_FORMAT_GLTF, /* .gltf: JSON, buffer embedded as a data URI unless gltf_separate_bin */
  B_FORMAT_GLB,
} BFormat;

/* By extension, case-insensitive. */
BFormat b_format_from_path (const char *path);

/* Limits that make hostile files safe; each breach is a B_IO_ERROR_LIMIT with a message. */
#define B_IO_MAX_BONES 4096
#define B_IO_MAX_KEYS_PER_TRACK 2000000
#define B_IO_MAX_TOTAL_KEYS 50000000
#define B_IO_MAX_FILE_SIZE (1024 * 1024 * 1024)
#define B_IO_MAX_JSON_DEPTH 64

typedef struct
{
  const char *clip;       /* NULL: every clip (glTF, .broome) or the first (BVH) */
  double fps;             /* > 0: resample every track at this rate; 0: keep keys */
  double bake_fps;        /* glTF: rate for baked segments (euler, squad cubic, turns); 30 */
  double reduce_angle;    /* > 0: key reduction tolerance in radians */
  double reduce_distance; /* > 0: world-position tolerance in file units */
  double scale;           /* lengths multiplied by this; 1 */
  int bvh_order;          /* BEulerOrder forcing every BVH joint's channels, or -1 */
  gboolean gltf_skin;     /* glTF: add a skin and a simple bone mesh */
  gboolean gltf_separate_bin; /* .gltf: write FILE.bin beside it instead of a data URI */
  /* Progress in [0, 1] and cancellation for long exports (may be NULL). */
  void (*progress) (double fraction, gpointer user_data);
  gpointer progress_data;
  GCancellable *cancellable;
} BExportOptions;

/* What an export did, for --info and the export dialog. */
typedef struct
{
  guint keys_before;
  guint keys_after;
  double max_angle_error;    /* radians, measured by re-sampling */
  double max_distance_error; /* file units, measured by re-sampling */
} BExportReport;

void b_export_options_init (BExportOptions *options);

/* Loads any supported format, chosen by extension. */
BDocument *b_io_load (const char *path, GError **error);
/* Loads from memory; path is only used for messages and to pick the format (and for
 * external glTF buffers, relative to it). */
BDocument *b_io_load_data (const char *path, const char *data, gsize length, GError **error);
/* Writes any supported format, chosen by extension, atomically. report may be NULL. */
gboolean b_io_save (const BDocument *doc, const char *path, const BExportOptions *options,
                    BExportReport *report, GError **error);

/* Added with the .broome loader: b_io_load, handing the loader's warnings (one a line, e.g.
 * normalized quaternions) to the caller instead of logging them with g_message(). */
BDocument *b_io_load_with_warnings (const char *path, GString *warnings, GError **error);
/* Added with the .broome loader: clips times bones, since every clip holds tracks for every
 * bone (a small file of many empty clips must not claim gigabytes). */
#define B_IO_MAX_CLIP_BONES (1024 * 1024)

/* Added for robustness: values (numbers, strings, members' values, arrays, objects) in one
 * JSON file, checked before cJSON builds its tree, which takes some 80 bytes a value: a
 * 1 GiB file of "0," would otherwise ask for 40 GiB. 32 Mi values hold a .broome of about
 * 2.5 million keys (a 31-joint capture of 36000 frames needs 14 Mi). */
#define B_IO_MAX_JSON_VALUES (32u * 1024 * 1024)

/* Added for robustness: glTF channels may share accessors, so a few kilobytes can describe
 * millions of keys (one 4000-key time accessor and one all-zero output shared by 800 channels:
 * a 63 KB GLB, 1 GB of tracks). A glTF file's keys in all are at most B_IO_GLTF_FREE_KEYS plus
 * B_IO_GLTF_KEYS_PER_BYTE for each byte of its JSON and buffers; exporters write 4 to 16
 * bytes a key (a time shared by the channels, a value each, 1 byte a component at least). */
#define B_IO_GLTF_FREE_KEYS 65536
#define B_IO_GLTF_KEYS_PER_BYTE 1
/* The same for clips x bones (each clip keeps a track per bone), within B_IO_MAX_CLIP_BONES. */
#define B_IO_GLTF_FREE_CLIP_BONES 65536
#define B_IO_GLTF_CLIP_BONES_PER_BYTE 1

G_END_DECLS
