/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading and writing documents by file name: the format is chosen by the extension, exports
 * are resampled and reduced here (the same for every format) before the writer runs. */
#include "io.h"

#include <errno.h>
#include <glib/gi18n.h>
#include <glib/gstdio.h>
#include <string.h>

#include "atomic-file.h"
#include "broome-file.h"
#include "bvh.h"
#include "gltf.h"
#include "reduce.h"

G_DEFINE_QUARK (b-io-error-quark, b_io_error)

BFormat
b_format_from_path (const char *path)
{
  static const struct
  {
    const char *extension;
    BFormat format;
  } formats[] = {
    { ".broome", B_FORMAT_BROOME },
    { ".bvh", B_FORMAT_BVH },
    { ".gltf", B_FORMAT_GLTF },
    { ".glb", B_FORMAT_GLB },
  };
  const char *dot;

  g_return_val_if_fail (path != NULL, B_FORMAT_UNKNOWN);

  dot = strrchr (path, '.');
  if (dot == NULL || strchr (dot, G_DIR_SEPARATOR) != NULL)
    return B_FORMAT_UNKNOWN;
  for (guint i = 0; i < G_N_ELEMENTS (formats); i++)
    if (g_ascii_strcasecmp (dot, formats[i].extension) == 0)
      return formats[i].format;
  return B_FORMAT_UNKNOWN;
}

void
b_export_options_init (BExportOptions *options)
{
  g_return_if_fail (options != NULL);

  memset (options, 0, sizeof *options);
  options->clip = NULL;
  options->fps = 0;
  options->bake_fps = 30;
  options->scale = 1;
  options->bvh_order = -1;
}

static gboolean
check_format (const char *path, BFormat format, GError **error)
{
  if (format != B_FORMAT_UNKNOWN)
    return TRUE;
  g_set_error (error, B_IO_ERROR, B_IO_ERROR_FORMAT,
               _("%s: unknown file type (expected .broome, .bvh, .gltf or .glb)"), path);
  return FALSE;
}

static BDocument *
load_data (const char *path, const char *data, gsize length, GString *warnings, GError **error)
{
  BFormat format = b_format_from_path (path);

  if (!check_format (path, format, error))
    return NULL;
  switch (format)
    {
    case B_FORMAT_BROOME:
      return b_broome_load_data (path, data, length, warnings, error);
    case B_FORMAT_BVH:
      return b_bvh_load_data (path, data, length, error);
    case B_FORMAT_GLTF:
    case B_FORMAT_GLB:
      return b_gltf_load_data (path, data, length, error);
    case B_FORMAT_UNKNOWN:
    default:
      g_assert_not_reached ();
    }
}

/* Warnings of a load without a place to put them still reach the user, as log messages. */
static void
log_warnings (GString *warnings)
{
  gchar **lines = g_strsplit (warnings->str, "\n", -1);

  for (guint i = 0; lines[i] != NULL; i++)
    if (lines[i][0] != '\0')
      g_message ("%s", lines[i]);
  g_strfreev (lines);
}

BDocument *
b_io_load_data (const char *path, const char *data, gsize length, GError **error)
{
  g_autoptr (GString) warnings = g_string_new (NULL);
  BDocument *doc;

  g_return_val_if_fail (path != NULL && (data != NULL || length == 0), NULL);

  doc = load_data (path, data, length, warnings, error);
  log_warnings (warnings);
  return doc;
}

BDocument *
b_io_load_with_warnings (const char *path, GString *warnings, GError **error)
{
  g_autofree char *data = NULL;
  GStatBuf st;
  gsize length;
  int saved;

  g_return_val_if_fail (path != NULL, NULL);

  if (!check_format (path, b_format_from_path (path), error))
    return NULL;
  /* Refuse a huge file before reading it into memory. */
  if (g_stat (path, &st) != 0)
    {
      saved = errno;
      g_set_error (error, G_FILE_ERROR, g_file_error_from_errno (saved), "%s: %s", path,
                   g_strerror (saved));
      return NULL;
    }
  if (S_ISDIR (st.st_mode))
    {
      g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_ISDIR, "%s: %s", path,
                   g_strerror (EISDIR));
      return NULL;
    }
  if (st.st_size > B_IO_MAX_FILE_SIZE)
    {
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT,
                   _("%s: the file is larger than the limit of %u MiB"), path,
                   (guint) (B_IO_MAX_FILE_SIZE / (1024 * 1024)));
      return NULL;
    }
  if (!g_file_get_contents (path, &data, &length, NULL))
    {
      saved = errno;
      g_set_error (error, G_FILE_ERROR, g_file_error_from_errno (saved), "%s: %s", path,
                   g_strerror (saved));
      return NULL;
    }
  return load_data (path, data, length, warnings, error);
}

BDocument *
b_io_load (const char *path, GError **error)
{
  g_autoptr (GString) warnings = g_string_new (NULL);
  BDocument *doc = b_io_load_with_warnings (path, warnings, error);

  log_warnings (warnings);
  return doc;
}

static void
scale_vector_track (BTrack *track, double s)
{
  for (guint i = 0; i < b_track_n_keys (track); i++)
    {
      BKey *key = b_track_key (track, i);
      key->value.v = b_vec3_scale (key->value.v, s);
      key->in_tangent.x *= s;
      key->in_tangent.y *= s;
      key->in_tangent.z *= s;
      key->out_tangent.x *= s;
      key->out_tangent.y *= s;
      key->out_tangent.z *= s;
    }
  b_track_touch (track); /* written in place: cursors' cached segments of it are stale */
}

/* A .broome export keeps only the chosen clip and applies --scale to every length. */
static BDocument *
broome_export_copy (BDocument *doc, const BExportOptions *options, GError **error)
{
  if (options->clip != NULL)
    {
      int keep = b_document_find_clip (doc, options->clip);
      if (keep < 0)
        {
          g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID, _("no clip named \"%s\""),
                       options->clip);
          b_document_free (doc);
          return NULL;
        }
      for (guint c = b_document_n_clips (doc); c-- > 0;)
        if (c != (guint) keep)
          b_clip_free (g_ptr_array_steal_index (doc->clips, c));
    }
  if (options->scale != 1)
    {
      for (guint b = 0; b < b_skeleton_n_bones (doc->skeleton); b++)
        {
          BBone *bone = b_skeleton_bone (doc->skeleton, b);
          bone->rest_translation = b_vec3_scale (bone->rest_translation, options->scale);
        }
      for (guint c = 0; c < b_document_n_clips (doc); c++)
        for (guint b = 0; b < b_skeleton_n_bones (doc->skeleton); b++)
          scale_vector_track (b_clip_track (b_document_clip (doc, c), b, B_TRACK_TRANSLATION),
                              options->scale);
    }
  return doc;
}

gboolean
b_io_save (const BDocument *doc, const char *path, const BExportOptions *options,
           BExportReport *report, GError **error)
{
  BFormat format = b_format_from_path (path);
  g_autoptr (BDocument) work = NULL;
  BExportOptions defaults, rest;
  gboolean resample;

  g_return_val_if_fail (doc != NULL && path != NULL, FALSE);

  if (options == NULL)
    {
      b_export_options_init (&defaults);
      options = &defaults;
    }
  if (report != NULL)
    {
      memset (report, 0, sizeof *report);
      for (guint c = 0; c < b_document_n_clips (doc); c++)
        report->keys_before += b_clip_n_keys (b_document_clip (doc, c));
      report->keys_after = report->keys_before;
    }
  if (!check_format (path, format, error))
    return FALSE;

  /* BVH writes one value per frame, sampled from the original clip at its key rate or at
   * options->fps; resampling or reducing keys first would only lose precision. */
  if (format == B_FORMAT_BVH)
    {
      gsize length;
      g_autofree char *text = b_bvh_to_string (doc, options, &length, error);
      return text != NULL && b_atomic_write (path, text, length, error);
    }

  resample = options->fps > 0 || options->reduce_angle > 0 || options->reduce_distance > 0;
  /* A copy only where something changes it: the glTF writer reads the document as it is, and
   * copying every key of a long capture costs as much as writing it. */
  if (resample)
    work = b_document_prepare_export (doc, options, report);
  else if (format == B_FORMAT_BROOME)
    work = b_document_copy (doc);
  /* The writers get the already resampled document and must not do it again. */
  rest = *options;
  rest.fps = 0;
  rest.reduce_angle = 0;
  rest.reduce_distance = 0;

  if (format == B_FORMAT_BROOME)
    {
      work = broome_export_copy (g_steal_pointer (&work), options, error);
      return work != NULL && b_broome_save (work, path, error);
    }
  return b_gltf_save (work != NULL ? work : doc, path, format, &rest, error);
}
