/* SPDX-License-Identifier: GPL-3.0-or-later */
/* glTF 2.0 import, the data half: buffers (GLB, base64 data URIs, external files), bufferViews
 * and accessors (strided, normalized, sparse), each checked against the spec and the file's
 * real size before anything is allocated for it. */
#include "config.h"

#include <inttypes.h>
#include <glib/gi18n.h>
#include <glib/gstdio.h>
#include <math.h>
#include <string.h>

#include "gltf-private.h"

/* Strict base64 (RFC 4648, padding optional): g_base64_decode skips invalid characters. */
static GBytes *
decode_base64 (const char *text, gsize length, gsize *bad)
{
  g_autoptr (GByteArray) out = g_byte_array_sized_new (length / 4 * 3 + 3);
  guint32 acc = 0;
  guint bits = 0, pad = 0;

  for (gsize i = 0; i < length; i++)
    {
      char ch = text[i];
      int v;

      if (ch == '=')
        {
          pad++;
          continue;
        }
      if (pad > 0)
        {
          *bad = i;
          return NULL;
        }
      if (ch >= 'A' && ch <= 'Z')
        v = ch - 'A';
      else if (ch >= 'a' && ch <= 'z')
        v = ch - 'a' + 26;
      else if (ch >= '0' && ch <= '9')
        v = ch - '0' + 52;
      else if (ch == '+')
        v = 62;
      else if (ch == '/')
        v = 63;
      else
        {
          *bad = i;
          return NULL;
        }
      acc = (acc << 6) | (guint32) v;
      bits += 6;
      if (bits >= 8)
        {
          guint8 byte = (guint8) (acc >> (bits - 8));
          g_byte_array_append (out, &byte, 1);
          bits -= 8;
        }
    }
  /* Leftover bits must be padding zeros, and at most two '=' may end a group. */
  if (bits >= 6 || pad > 2 || (acc & ((1u << bits) - 1)) != 0
      || (pad > 0 && (length % 4) != 0))
    {
      *bad = length;
      return NULL;
    }
  return g_byte_array_free_to_bytes (g_steal_pointer (&out));
}

static GBytes *
load_buffer_uri (BGltfReader *r, const char *uri, const char *pointer, GError **error)
{
  if (g_str_has_prefix (uri, "data:"))
    {
      const char *comma = strchr (uri, ',');
      gsize bad = 0;
      GBytes *bytes;

      if (comma == NULL || comma - uri < 12 || strncmp (comma - 7, ";base64", 7) != 0)
        {
          b_gltf_error (r, error, B_IO_ERROR_UNSUPPORTED, pointer,
                        _("only base64 data URIs are supported"));
          return NULL;
        }
      bytes = decode_base64 (comma + 1, strlen (comma + 1), &bad);
      if (bytes == NULL)
        b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                      _("invalid base64 at character %zu of the data"), bad);
      return bytes;
    }
  else
    {
      g_autofree char *scheme = g_uri_parse_scheme (uri);
      g_autofree char *relative = NULL, *dir = NULL, *full = NULL;
      g_autoptr (GError) local = NULL;
      char *contents = NULL;
      gsize length = 0;
      GStatBuf st;

      if (scheme != NULL || g_path_is_absolute (uri))
        {
          b_gltf_error (r, error, B_IO_ERROR_UNSUPPORTED, pointer,
                        _("buffer “%s” is not a data URI or a relative file name"), uri);
          return NULL;
        }
      relative = g_uri_unescape_string (uri, NULL);
      if (relative == NULL)
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer, _("invalid URI “%s”"), uri);
          return NULL;
        }
      dir = g_path_get_dirname (r->path);
      full = g_build_filename (dir, relative, NULL);
      /* Checked before reading: "../../dev/zero" would never end and a FIFO never answer,
       * and a huge file must be refused before it is in memory. */
      if (g_stat (full, &st) == 0 && (!S_ISREG (st.st_mode) || st.st_size > B_IO_MAX_FILE_SIZE))
        {
          if (S_ISREG (st.st_mode))
            b_gltf_error (r, error, B_IO_ERROR_LIMIT, pointer,
                          _("external buffer “%s” is larger than %d bytes"), uri,
                          B_IO_MAX_FILE_SIZE);
          else
            b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                          _("external buffer “%s” is not a regular file"), uri);
          return NULL;
        }
      if (!g_file_get_contents (full, &contents, &length, &local))
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                        _("cannot read external buffer “%s”: %s"), uri, local->message);
          return NULL;
        }
      if (length > B_IO_MAX_FILE_SIZE)
        {
          g_free (contents);
          b_gltf_error (r, error, B_IO_ERROR_LIMIT, pointer,
                        _("external buffer “%s” is larger than %d bytes"), uri,
                        B_IO_MAX_FILE_SIZE);
          return NULL;
        }
      return g_bytes_new_take (contents, length);
    }
}

/* Buffer index with at least byteLength bytes. */
static GBytes *
get_buffer (BGltfReader *r, gint64 index, const char *ref_pointer, GError **error)
{
  const cJSON *buffers = cJSON_GetObjectItemCaseSensitive (r->root, "buffers");
  g_autofree char *pointer = g_strdup_printf ("/buffers/%" PRId64, index);
  g_autofree char *uri_pointer = g_strconcat (pointer, "/uri", NULL);
  const cJSON *buffer, *uri;
  GBytes *bytes;
  gint64 byte_length;

  if (!cJSON_IsArray (buffers) || index >= cJSON_GetArraySize (buffers))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, ref_pointer,
                    _("buffer %" PRId64 " does not exist"), index);
      return NULL;
    }
  if (r->buffers->len == 0)
    g_ptr_array_set_size (r->buffers, cJSON_GetArraySize (buffers));
  if (g_ptr_array_index (r->buffers, index) != NULL)
    return g_ptr_array_index (r->buffers, index);

  buffer = cJSON_GetArrayItem (buffers, (int) index);
  if (!cJSON_IsObject (buffer))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer, _("expected an object"));
      return NULL;
    }
  if (!b_gltf_get_int (r, buffer, pointer, "byteLength", TRUE, 1, G_MAXUINT32, 0, &byte_length,
                       error))
    return NULL;
  uri = cJSON_GetObjectItemCaseSensitive (buffer, "uri");
  if (uri == NULL)
    {
      if (index != 0 || r->glb_bin == NULL)
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                        r->glb_bin == NULL && index == 0 && r->json != NULL
                          ? _("no “uri” and no GLB binary chunk")
                          : _("no “uri”"));
          return NULL;
        }
      bytes = g_bytes_new_static (r->glb_bin, r->glb_bin_length);
    }
  else if (!cJSON_IsString (uri))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, uri_pointer, _("expected a string"));
      return NULL;
    }
  else if ((bytes = load_buffer_uri (r, uri->valuestring, uri_pointer, error)) == NULL)
    return NULL;
  if (g_bytes_get_size (bytes) < (gsize) byte_length)
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                    _("byteLength is %" PRId64 " but the data has %zu"
                      " bytes"),
                    byte_length, g_bytes_get_size (bytes));
      g_bytes_unref (bytes);
      return NULL;
    }
  g_ptr_array_index (r->buffers, index) = bytes;
  return bytes;
}

/* The bytes of bufferView index, checked to lie inside its buffer; *stride is its byteStride
 * (0 when absent). */
static const guint8 *
get_view (BGltfReader *r, gint64 index, const char *ref_pointer, gsize *length, gint64 *stride,
          GError **error)
{
  const cJSON *views = cJSON_GetObjectItemCaseSensitive (r->root, "bufferViews");
  g_autofree char *pointer = g_strdup_printf ("/bufferViews/%" PRId64, index);
  g_autofree char *len_pointer = g_strconcat (pointer, "/byteLength", NULL);
  const cJSON *view;
  gint64 buffer, offset, byte_length;
  GBytes *bytes;

  if (!cJSON_IsArray (views) || index >= cJSON_GetArraySize (views))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, ref_pointer,
                    _("bufferView %" PRId64 " does not exist"), index);
      return NULL;
    }
  view = cJSON_GetArrayItem (views, (int) index);
  if (!cJSON_IsObject (view))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer, _("expected an object"));
      return NULL;
    }
  if (!b_gltf_get_int (r, view, pointer, "buffer", TRUE, 0, G_MAXINT32, 0, &buffer, error)
      || !b_gltf_get_int (r, view, pointer, "byteOffset", FALSE, 0, G_MAXUINT32, 0, &offset,
                          error)
      || !b_gltf_get_int (r, view, pointer, "byteLength", TRUE, 1, G_MAXUINT32, 0, &byte_length,
                          error)
      || !b_gltf_get_int (r, view, pointer, "byteStride", FALSE, 4, 252, 0, stride, error))
    return NULL;
  if (*stride % 4 != 0)
    {
      g_autofree char *p = g_strconcat (pointer, "/byteStride", NULL);
      b_gltf_error (r, error, B_IO_ERROR_INVALID, p, _("must be a multiple of 4"));
      return NULL;
    }
  {
    g_autofree char *p = g_strconcat (pointer, "/buffer", NULL);
    bytes = get_buffer (r, buffer, p, error);
  }
  if (bytes == NULL)
    return NULL;
  if ((guint64) offset + (guint64) byte_length > g_bytes_get_size (bytes))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, len_pointer,
                    _("bytes %" PRId64 " to %" PRId64
                      " lie outside buffer %" PRId64 " (%zu bytes)"),
                    offset, offset + byte_length, buffer, g_bytes_get_size (bytes));
      return NULL;
    }
  *length = (gsize) byte_length;
  return (const guint8 *) g_bytes_get_data (bytes, NULL) + offset;
}

static guint
component_size (gint64 type)
{
  switch (type)
    {
    case B_GLTF_BYTE:
    case B_GLTF_UNSIGNED_BYTE:
      return 1;
    case B_GLTF_SHORT:
    case B_GLTF_UNSIGNED_SHORT:
      return 2;
    case B_GLTF_UNSIGNED_INT:
    case B_GLTF_FLOAT:
      return 4;
    default:
      return 0;
    }
}

/* One little-endian component; normalized integers as the spec maps them to [-1, 1]. */
static double
read_component (const guint8 *p, gint64 type)
{
  switch (type)
    {
    case B_GLTF_BYTE:
      return MAX ((gint8) p[0] / 127.0, -1.0);
    case B_GLTF_UNSIGNED_BYTE:
      return p[0] / 255.0;
    case B_GLTF_SHORT:
      return MAX ((gint16) GINT16_FROM_LE (*(const gint16 *) (const void *) p) / 32767.0,
                  -1.0);
    case B_GLTF_UNSIGNED_SHORT:
      return GUINT16_FROM_LE (*(const guint16 *) (const void *) p) / 65535.0;
    case B_GLTF_FLOAT:
      {
        guint32 bits;
        float f;
        memcpy (&bits, p, 4);
        bits = GUINT32_FROM_LE (bits);
        memcpy (&f, &bits, 4);
        return f;
      }
    default:
      g_assert_not_reached ();
    }
}

static guint32
read_index (const guint8 *p, gint64 type)
{
  guint16 s;
  guint32 u;

  switch (type)
    {
    case B_GLTF_UNSIGNED_BYTE:
      return p[0];
    case B_GLTF_UNSIGNED_SHORT:
      memcpy (&s, p, 2);
      return GUINT16_FROM_LE (s);
    default:
      memcpy (&u, p, 4);
      return GUINT32_FROM_LE (u);
    }
}

/* Elements count of elem_size bytes at stride from offset must fit in the view. */
static gboolean
check_fits (const BGltfReader *r, const char *pointer, gint64 offset, gint64 count,
            gint64 stride, gint64 elem_size, gsize view_length, GError **error)
{
  guint64 end = (guint64) offset + (guint64) (count - 1) * (guint64) stride + (guint64) elem_size;

  if (end > view_length)
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                    _("%" PRId64 " elements of %" PRId64
                      " bytes from offset %" PRId64 " need %" PRIu64
                      " bytes, the bufferView has %zu"),
                    count, elem_size, offset, end, view_length);
      return FALSE;
    }
  return TRUE;
}

/* A sparse substitution whose indices and values were checked to lie in their views. */
typedef struct
{
  gint64 n, itype;
  const guint8 *indices, *values;
  const char *pointer; /* of the indices, for errors */
} Sparse;

static gboolean
check_sparse (BGltfReader *r, const cJSON *sparse, const char *pointer, gint64 count,
              guint n_comp, gint64 type, char **ip, Sparse *out, GError **error)
{
  g_autofree char *vp = g_strconcat (pointer, "/values", NULL);
  const cJSON *indices = cJSON_GetObjectItemCaseSensitive (sparse, "indices");
  const cJSON *vals = cJSON_GetObjectItemCaseSensitive (sparse, "values");
  gint64 n, iview, ioff, itype, vview, voff, stride;
  const guint8 *idata, *vdata;
  gsize ilen, vlen;

  *ip = g_strconcat (pointer, "/indices", NULL);
  if (!b_gltf_get_int (r, sparse, pointer, "count", TRUE, 1, count, 0, &n, error))
    return FALSE;
  if (!cJSON_IsObject (indices) || !cJSON_IsObject (vals))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                    _("needs “indices” and “values” objects"));
      return FALSE;
    }
  if (!b_gltf_get_int (r, indices, *ip, "bufferView", TRUE, 0, G_MAXINT32, 0, &iview, error)
      || !b_gltf_get_int (r, indices, *ip, "byteOffset", FALSE, 0, G_MAXUINT32, 0, &ioff, error)
      || !b_gltf_get_int (r, indices, *ip, "componentType", TRUE, 0, G_MAXINT32, 0, &itype,
                          error)
      || !b_gltf_get_int (r, vals, vp, "bufferView", TRUE, 0, G_MAXINT32, 0, &vview, error)
      || !b_gltf_get_int (r, vals, vp, "byteOffset", FALSE, 0, G_MAXUINT32, 0, &voff, error))
    return FALSE;
  if (itype != B_GLTF_UNSIGNED_BYTE && itype != B_GLTF_UNSIGNED_SHORT
      && itype != B_GLTF_UNSIGNED_INT)
    {
      g_autofree char *p = g_strconcat (*ip, "/componentType", NULL);
      b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                    _("sparse indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"));
      return FALSE;
    }
  if ((idata = get_view (r, iview, *ip, &ilen, &stride, error)) == NULL
      || !check_fits (r, *ip, ioff, n, component_size (itype), component_size (itype), ilen,
                      error)
      || (vdata = get_view (r, vview, vp, &vlen, &stride, error)) == NULL
      || !check_fits (r, vp, voff, n, component_size (type) * n_comp,
                      component_size (type) * n_comp, vlen, error))
    return FALSE;
  out->n = n;
  out->itype = itype;
  out->indices = idata + ioff;
  out->values = vdata + voff;
  out->pointer = *ip;
  return TRUE;
}

static gboolean
apply_sparse (BGltfReader *r, const Sparse *sparse, gint64 count, guint n_comp, gint64 type,
              double *values, GError **error)
{
  guint isize = component_size (sparse->itype), csize = component_size (type);
  guint32 prev = 0;

  for (gint64 k = 0; k < sparse->n; k++)
    {
      guint32 index = read_index (sparse->indices + k * isize, sparse->itype);
      if (index >= count || (k > 0 && index <= prev))
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, sparse->pointer,
                        _("index %u at position %" PRId64
                          " is not increasing or not below count %" PRId64),
                        index, k, count);
          return FALSE;
        }
      prev = index;
      for (guint c = 0; c < n_comp; c++)
        values[(gsize) index * n_comp + c]
          = read_component (sparse->values + (k * n_comp + c) * csize, type);
    }
  return TRUE;
}

gboolean
b_gltf_read_accessor (BGltfReader *r, int index, const char *ref_pointer, guint n_comp,
                      guint allow, double **values, guint *count_out, GError **error)
{
  static const char *const type_names[] = { NULL, "SCALAR", "VEC2", "VEC3", "VEC4" };
  const cJSON *accessors = cJSON_GetObjectItemCaseSensitive (r->root, "accessors");
  g_autofree char *pointer = g_strdup_printf ("/accessors/%d", index);
  g_autofree char *type_pointer = g_strconcat (pointer, "/type", NULL);
  g_autofree char *ct_pointer = g_strconcat (pointer, "/componentType", NULL);
  g_autofree char *count_pointer = g_strconcat (pointer, "/count", NULL);
  g_autofree char *sparse_pointer = g_strconcat (pointer, "/sparse", NULL);
  g_autofree char *indices_pointer = NULL;
  g_autofree double *out = NULL;
  const cJSON *acc, *type, *normalized, *sparse;
  const guint8 *data = NULL;
  gint64 ctype, count, view, offset, stride = 0;
  gboolean is_normalized;
  Sparse sub = { 0 };
  guint csize;

  g_assert (n_comp >= 1 && n_comp <= 4);
  if (!cJSON_IsArray (accessors) || index < 0 || index >= cJSON_GetArraySize (accessors))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, ref_pointer, _("accessor %d does not exist"),
                    index);
      return FALSE;
    }
  acc = cJSON_GetArrayItem (accessors, index);
  if (!cJSON_IsObject (acc))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer, _("expected an object"));
      return FALSE;
    }
  type = cJSON_GetObjectItemCaseSensitive (acc, "type");
  if (!cJSON_IsString (type) || strcmp (type->valuestring, type_names[n_comp]) != 0)
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, type != NULL ? type_pointer : pointer,
                    _("expected type “%s” (referenced from %s)"), type_names[n_comp],
                    ref_pointer);
      return FALSE;
    }
  if (!b_gltf_get_int (r, acc, pointer, "componentType", TRUE, 0, G_MAXINT32, 0, &ctype, error)
      || !b_gltf_get_int (r, acc, pointer, "count", TRUE, 1, B_IO_MAX_KEYS_PER_TRACK * 3, 0,
                          &count, error)
      || !b_gltf_get_int (r, acc, pointer, "byteOffset", FALSE, 0, G_MAXUINT32, 0, &offset,
                          error))
    return FALSE;
  normalized = cJSON_GetObjectItemCaseSensitive (acc, "normalized");
  is_normalized = cJSON_IsTrue (normalized);
  csize = component_size (ctype);
  if (!((ctype == B_GLTF_FLOAT && (allow & B_GLTF_ALLOW_FLOAT) && !is_normalized)
        || (ctype != B_GLTF_FLOAT && ctype != B_GLTF_UNSIGNED_INT && csize != 0
            && is_normalized && (allow & B_GLTF_ALLOW_NORMALIZED))))
    {
      b_gltf_error (r, error, B_IO_ERROR_INVALID, ct_pointer,
                    (allow & B_GLTF_ALLOW_NORMALIZED)
                      ? _("expected FLOAT or a normalized integer type (referenced from %s)")
                      : _("expected FLOAT (5126) (referenced from %s)"),
                    ref_pointer);
      return FALSE;
    }
  if (offset % csize != 0)
    {
      g_autofree char *p = g_strconcat (pointer, "/byteOffset", NULL);
      b_gltf_error (r, error, B_IO_ERROR_INVALID, p,
                    _("not a multiple of the component size %u"), csize);
      return FALSE;
    }
  if (!b_gltf_get_int (r, acc, pointer, "bufferView", FALSE, 0, G_MAXINT32, -1, &view, error))
    return FALSE;
  /* Every byte the elements come from is checked to be in the file before the elements are
   * allocated: a declared count alone must not claim memory. */
  if (view >= 0)
    {
      g_autofree char *vp = g_strconcat (pointer, "/bufferView", NULL);
      gsize length;
      gint64 elem = (gint64) csize * n_comp;

      data = get_view (r, view, vp, &length, &stride, error);
      if (data == NULL)
        return FALSE;
      if (stride == 0)
        stride = elem;
      else if (stride < elem)
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, vp,
                        _("byteStride %" PRId64 " is less than the element size %"
                          PRId64),
                        stride, elem);
          return FALSE;
        }
      if (!check_fits (r, count_pointer, offset, count, stride, elem, length, error))
        return FALSE;
    }
  sparse = cJSON_GetObjectItemCaseSensitive (acc, "sparse");
  if (sparse != NULL)
    {
      if (!cJSON_IsObject (sparse))
        {
          b_gltf_error (r, error, B_IO_ERROR_INVALID, sparse_pointer, _("expected an object"));
          return FALSE;
        }
      if (!check_sparse (r, sparse, sparse_pointer, count, n_comp, ctype, &indices_pointer,
                         &sub, error))
        return FALSE;
    }

  out = g_try_new0 (double, (gsize) count * n_comp);
  if (out == NULL)
    {
      b_gltf_error (r, error, B_IO_ERROR_LIMIT, count_pointer, _("too many elements"));
      return FALSE;
    }
  if (data != NULL)
    for (gint64 i = 0; i < count; i++)
      for (guint c = 0; c < n_comp; c++)
        out[i * n_comp + c] = read_component (data + offset + i * stride + c * csize, ctype);
  if (sparse != NULL && !apply_sparse (r, &sub, count, n_comp, ctype, out, error))
    return FALSE;
  for (gint64 i = 0; i < count * n_comp; i++)
    if (!isfinite (out[i]))
      {
        b_gltf_error (r, error, B_IO_ERROR_INVALID, pointer,
                      _("element %" PRId64 " is not a finite number"), i / n_comp);
        return FALSE;
      }
  *values = g_steal_pointer (&out);
  *count_out = (guint) count;
  return TRUE;
}
