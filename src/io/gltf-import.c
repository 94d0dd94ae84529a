/* SPDX-License-Identifier: GPL-3.0-or-later */
/* glTF 2.0 import, the container half: GLB chunks, JSON and the asset header, and the helpers
 * the other halves report errors with (buffers and accessors are in gltf-import-data.c). */
#include "config.h"

#include <inttypes.h>
#include <glib/gi18n.h>
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "gltf-private.h"
#include "gltf.h"
#include "json-locate.h"

void
b_gltf_error (const BGltfReader *r, GError **error, BIoError code, const char *pointer,
              const char *format, ...)
{
  g_autofree char *message = NULL;
  va_list args;

  va_start (args, format);
  message = g_strdup_vprintf (format, args);
  va_end (args);
  if (pointer != NULL)
    b_json_set_error (error, code, r->path, r->json, r->json_length, pointer, "%s", message);
  else
    g_set_error (error, B_IO_ERROR, code, "%s: %s", r->path, message);
}

void
b_gltf_note (const BGltfReader *r, const char *format, ...)
{
  g_autofree char *message = NULL;
  va_list args;

  va_start (args, format);
  message = g_strdup_vprintf (format, args);
  va_end (args);
  g_debug ("%s: %s", r->path, message);
  if (r->notes != NULL)
    g_string_append_printf (r->notes, "%s: %s\n", r->path, message);
}

gboolean
b_gltf_get_int (const BGltfReader *r, const cJSON *obj, const char *pointer, const char *key,
                gboolean required, gint64 min, gint64 max, gint64 fallback, gint64 *out,
                GError **error)
{
  const cJSON *item = cJSON_GetObjectItemCaseSensitive (obj, key);
  g_autofree char *where = g_strdup_printf ("%s/%s", pointer, key);
  double d;

  if (item == NULL)
    {
      if (required)
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer, _("“%s” is missing"), key);
          return FALSE;
        }
      *out = fallback;
      return TRUE;
    }
  d = item->valuedouble;
  if (!cJSON_IsNumber (item) || d != floor (d) || !(d >= (double) min && d <= (double) max))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, where,
                    _("expected an integer from %" PRId64 " to %" PRId64), min,
                    max);
      return FALSE;
    }
  *out = (gint64) d;
  return TRUE;
}

static guint32
read_u32 (const guint8 *p)
{
  guint32 v;
  memcpy (&v, p, 4);
  return GUINT32_FROM_LE (v);
}

static gboolean
parse_glb (BGltfReader *r, const guint8 *data, gsize length, GError **error)
{
  gsize offset = 12;
  guint32 version, total;

  if (length < 12)
    {
      b_gltf_error (r, error, B_IO_ERROR_PARSE, NULL,
                    _("GLB header: %zu bytes, 12 needed"), length);
      return FALSE;
    }
  version = read_u32 (data + 4);
  total = read_u32 (data + 8);
  if (version != 2)
    {
      b_gltf_error (r, error, B_IO_ERROR_UNSUPPORTED, NULL,
                    _("GLB header: version %u, only 2 is supported"), version);
      return FALSE;
    }
  if (total != length)
    {
      b_gltf_error (r, error, B_IO_ERROR_PARSE, NULL,
                    _("GLB header: length %u, but the file has %zu bytes"),
                    total, length);
      return FALSE;
    }
  for (guint chunk = 0; offset < length; chunk++)
    {
      guint32 chunk_length, type;

      if (length - offset < 8)
        {
          b_gltf_error (r, error, B_IO_ERROR_PARSE, NULL,
                        _("GLB chunk %u at byte %zu: truncated chunk header"),
                        chunk, offset);
          return FALSE;
        }
      chunk_length = read_u32 (data + offset);
      type = read_u32 (data + offset + 4);
      if (chunk_length > length - offset - 8)
        {
          b_gltf_error (r, error, B_IO_ERROR_PARSE, NULL,
                        _("GLB chunk %u at byte %zu"
                          ": length %u runs past the end of the file"),
                        chunk, offset, chunk_length);
          return FALSE;
        }
      if (chunk_length % 4 != 0)
        {
          b_gltf_error (r, error, B_IO_ERROR_PARSE, NULL,
                        _("GLB chunk %u at byte %zu"
                          ": length %u is not a multiple of 4"),
                        chunk, offset, chunk_length);
          return FALSE;
        }
      if (chunk == 0 && type != 0x4E4F534A)
        {
          b_gltf_error (r, error, B_IO_ERROR_PARSE, NULL,
                        _("GLB chunk 0 at byte 12: type 0x%08X, the first chunk must be JSON"),
                        type);
          return FALSE;
        }
      if (chunk == 0)
        {
          r->json = (const char *) data + offset + 8;
          r->json_length = chunk_length;
        }
      else if (type == 0x004E4942)
        {
          if (chunk != 1)
            {
              b_gltf_error (r, error, B_IO_ERROR_PARSE, NULL,
                            _("GLB chunk %u at byte %zu"
                              ": a BIN chunk must be the second chunk"),
                            chunk, offset);
              return FALSE;
            }
          r->glb_bin = data + offset + 8;
          r->glb_bin_length = chunk_length;
        }
      /* Chunks of other types are extensions' business: skipped, as the spec says. */
      offset += 8 + (gsize) chunk_length;
    }
  if (r->json == NULL)
    {
      b_gltf_error (r, error, B_IO_ERROR_PARSE, NULL, _("GLB has no JSON chunk"));
      return FALSE;
    }
  return TRUE;
}

static gboolean
check_asset (BGltfReader *r, GError **error)
{
  static const char *const harmless[] = {
    /* Required extensions that change only meshes, materials or textures. */
    "KHR_draco_mesh_compression", "KHR_mesh_quantization", "KHR_texture_basisu",
    "KHR_texture_transform", "KHR_materials_unlit", "EXT_texture_webp",
    "KHR_materials_pbrSpecularGlossiness",
  };
  const cJSON *asset = cJSON_GetObjectItemCaseSensitive (r->root, "asset");
  const cJSON *version = cJSON_GetObjectItemCaseSensitive (asset, "version");
  const cJSON *min_version = cJSON_GetObjectItemCaseSensitive (asset, "minVersion");
  const cJSON *required = cJSON_GetObjectItemCaseSensitive (r->root, "extensionsRequired");
  const cJSON *ext;
  int i = 0;

  if (!cJSON_IsObject (asset))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, "", _("“asset” is missing"));
      return FALSE;
    }
  if (!cJSON_IsString (version))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, "/asset", _("“version” is missing"));
      return FALSE;
    }
  if (!g_str_has_prefix (version->valuestring, "2.")
      || (cJSON_IsString (min_version) && strcmp (min_version->valuestring, "2.0") != 0))
    {
      b_gltf_error (r, error, B_IO_ERROR_UNSUPPORTED, "/asset/version",
                    _("glTF version “%s”, only 2.0 is supported"), version->valuestring);
      return FALSE;
    }
  cJSON_ArrayForEach (ext, required)
  {
    gboolean ok = FALSE;
    if (!cJSON_IsString (ext))
      {
        g_autofree char *p = g_strdup_printf ("/extensionsRequired/%d", i);
        b_gltf_error (r, error, B_IO_ERROR_INVALID, p, _("expected a string"));
        return FALSE;
      }
    for (guint k = 0; k < G_N_ELEMENTS (harmless); k++)
      ok |= strcmp (ext->valuestring, harmless[k]) == 0;
    if (!ok)
      {
        g_autofree char *p = g_strdup_printf ("/extensionsRequired/%d", i);
        b_gltf_error (r, error, B_IO_ERROR_UNSUPPORTED, p,
                      _("required extension “%s” is not supported"), ext->valuestring);
        return FALSE;
      }
    i++;
  }
  return TRUE;
}

BDocument *
b_gltf_load_data_with_notes (const char *path, const char *data, gsize length, GString *notes,
                             GError **error)
{
  BGltfReader r = { 0 };
  BDocument *doc = NULL;

  g_return_val_if_fail (path != NULL && (data != NULL || length == 0), NULL);
  r.path = path;
  r.notes = notes;
  if (length > B_IO_MAX_FILE_SIZE)
    {
      b_gltf_error (&r, error, B_IO_ERROR_LIMIT, NULL, _("larger than %d bytes"),
                    B_IO_MAX_FILE_SIZE);
      return NULL;
    }
  if (length >= 4 && memcmp (data, "glTF", 4) == 0)
    {
      if (!parse_glb (&r, (const guint8 *) data, length, error))
        return NULL;
    }
  else if (b_format_from_path (path) == B_FORMAT_GLB)
    {
      b_gltf_error (&r, error, B_IO_ERROR_PARSE, NULL,
                    _("not a binary glTF (no “glTF” magic at byte 0)"));
      return NULL;
    }
  else
    {
      r.json = data;
      r.json_length = length;
    }

  /* Strict syntax, depth and number checks with line and column, then cJSON. */
  r.root = b_json_parse (path, r.json, r.json_length, error);
  if (r.root == NULL)
    return NULL;
  r.buffers = g_ptr_array_new_with_free_func ((GDestroyNotify) g_bytes_unref);
  if (!cJSON_IsObject (r.root))
    b_gltf_error (&r, error, B_IO_ERROR_INVALID, "", _("expected a JSON object"));
  else if (check_asset (&r, error))
    doc = b_gltf_build_document (&r, error);
  g_ptr_array_unref (r.buffers);
  cJSON_Delete (r.root);
  return doc;
}

BDocument *
b_gltf_load_data (const char *path, const char *data, gsize length, GError **error)
{
  return b_gltf_load_data_with_notes (path, data, length, NULL, error);
}
