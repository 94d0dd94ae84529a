/* SPDX-License-Identifier: GPL-3.0-or-later */
/* glTF 2.0 export: the skeleton as a node hierarchy, the binary buffer and its accessors, and
 * the three containers (.gltf with a data URI, .gltf + .bin, .glb), all written atomically. */
#include "config.h"

#include <glib/gi18n.h>
#include <glib/gstdio.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "atomic-file.h"
#include "gltf-private.h"
#include "gltf.h"
#include "json-locate.h"

cJSON *
b_gltf_exact_number (double value)
{
  g_autoptr (GString) text = g_string_new (NULL);

  /* cJSON compares its 15-digit output with a tolerance and can drop the last bit. */
  g_assert (isfinite (value));
  b_json_append_double (text, value);
  return cJSON_CreateRaw (text->str);
}

const char *
b_gltf_accessor_type_name (guint n_comp)
{
  switch (n_comp)
    {
    case 1:
      return "SCALAR";
    case 2:
      return "VEC2";
    case 3:
      return "VEC3";
    case 4:
      return "VEC4";
    case 16:
      return "MAT4";
    default:
      g_assert_not_reached ();
    }
}

static int
add_view_json (BGltfWriter *w, gsize offset, gsize length, int target)
{
  cJSON *view = cJSON_CreateObject ();

  cJSON_AddNumberToObject (view, "buffer", 0);
  if (offset > 0)
    cJSON_AddNumberToObject (view, "byteOffset", offset);
  cJSON_AddNumberToObject (view, "byteLength", length);
  if (target != 0)
    cJSON_AddNumberToObject (view, "target", target);
  cJSON_AddItemToArray (w->buffer_views, view);
  return cJSON_GetArraySize (w->buffer_views) - 1;
}

/* Every view starts on a 4-byte boundary, which satisfies every component type. */
static int
add_buffer_view (BGltfWriter *w, const void *data, gsize length, int target)
{
  static const guint8 zeros[4] = { 0 };
  gsize offset = w->bin->len;

  g_byte_array_append (w->bin, data, length);
  if (w->bin->len % 4 != 0)
    g_byte_array_append (w->bin, zeros, 4 - w->bin->len % 4);
  return add_view_json (w, offset, length, target);
}

static cJSON *
add_accessor (BGltfWriter *w, int view, int component_type, guint count, guint n_comp)
{
  cJSON *acc = cJSON_CreateObject ();

  cJSON_AddNumberToObject (acc, "bufferView", view);
  cJSON_AddNumberToObject (acc, "componentType", component_type);
  cJSON_AddNumberToObject (acc, "count", count);
  cJSON_AddStringToObject (acc, "type", b_gltf_accessor_type_name (n_comp));
  cJSON_AddItemToArray (w->accessors, acc);
  return acc;
}

/* Sets the error for a value float32 cannot hold; returns -1 (no accessor). */
static int
not_finite (BGltfWriter *w, double value, GError **error)
{
  g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID,
               _("%s: value %g cannot be written (not a finite float32)"),
               w->what ? w->what : "glTF", value);
  return -1;
}

/* The accessor of float32 data in bufferView view. */
static int
add_float_accessor (BGltfWriter *w, int view, const float *f, guint count, guint n_comp)
{
  double mn[16], mx[16];
  cJSON *acc, *jmin, *jmax;

  /* min/max of the float32 values themselves, printed as their exact double value, so they
   * compare equal to the data however a reader rounds. */
  for (guint c = 0; c < n_comp; c++)
    mn[c] = mx[c] = f[c];
  for (guint i = 1; i < count; i++)
    for (guint c = 0; c < n_comp; c++)
      {
        double v = f[(gsize) i * n_comp + c];
        mn[c] = MIN (mn[c], v);
        mx[c] = MAX (mx[c], v);
      }
  acc = add_accessor (w, view, B_GLTF_FLOAT, count, n_comp);
  jmin = cJSON_AddArrayToObject (acc, "min");
  jmax = cJSON_AddArrayToObject (acc, "max");
  for (guint c = 0; c < n_comp; c++)
    {
      cJSON_AddItemToArray (jmin, b_gltf_exact_number (mn[c]));
      cJSON_AddItemToArray (jmax, b_gltf_exact_number (mx[c]));
    }
  return cJSON_GetArraySize (w->accessors) - 1;
}

int
b_gltf_writer_add_floats (BGltfWriter *w, const double *values, guint count, guint n_comp,
                          int target, GError **error)
{
  g_autofree float *f = g_new (float, (gsize) count * n_comp);

  g_return_val_if_fail (count > 0 && n_comp <= 16, -1);
  for (gsize i = 0; i < (gsize) count * n_comp; i++)
    {
      f[i] = (float) values[i];
      if (!isfinite (f[i]))
        return not_finite (w, values[i], error);
    }
  return add_float_accessor (
    w, add_buffer_view (w, f, sizeof (float) * count * n_comp, target), f, count, n_comp);
}

int
b_gltf_writer_add_floats_at (BGltfWriter *w, gsize offset, guint count, guint n_comp,
                             int target, GError **error)
{
  const float *f = (const float *) (w->bin->data + offset);
  gsize length = sizeof (float) * count * n_comp;

  g_return_val_if_fail (count > 0 && n_comp <= 16, -1);
  g_return_val_if_fail (offset % 4 == 0 && offset + length <= w->bin->len, -1);
  for (gsize i = 0; i < (gsize) count * n_comp; i++)
    if (!isfinite (f[i]))
      return not_finite (w, f[i], error);
  return add_float_accessor (w, add_view_json (w, offset, length, target), f, count, n_comp);
}

int
b_gltf_writer_add_uints (BGltfWriter *w, const guint32 *values, guint count, guint n_comp,
                         int component_type, int target, gboolean min_max)
{
  gsize n = (gsize) count * n_comp;
  gsize size = component_type == B_GLTF_UNSIGNED_BYTE    ? 1
               : component_type == B_GLTF_UNSIGNED_SHORT ? 2
                                                         : 4;
  g_autofree guint8 *data = g_malloc (n * size);
  guint32 mn[16], mx[16];
  cJSON *acc;

  g_return_val_if_fail (count > 0 && n_comp <= 16, -1);
  for (guint c = 0; c < n_comp; c++)
    mn[c] = mx[c] = values[c];
  for (gsize i = 0; i < n; i++)
    {
      guint32 v = values[i];
      /* glTF binary data is little-endian. */
      if (size == 1)
        data[i] = (guint8) v;
      else if (size == 2)
        {
          guint16 le = GUINT16_TO_LE ((guint16) v);
          memcpy (data + 2 * i, &le, 2);
        }
      else
        {
          guint32 le = GUINT32_TO_LE (v);
          memcpy (data + 4 * i, &le, 4);
        }
      mn[i % n_comp] = MIN (mn[i % n_comp], v);
      mx[i % n_comp] = MAX (mx[i % n_comp], v);
    }
  acc = add_accessor (w, add_buffer_view (w, data, n * size, target), component_type, count,
                      n_comp);
  if (min_max)
    {
      cJSON *jmin = cJSON_AddArrayToObject (acc, "min");
      cJSON *jmax = cJSON_AddArrayToObject (acc, "max");
      for (guint c = 0; c < n_comp; c++)
        {
          cJSON_AddItemToArray (jmin, cJSON_CreateNumber (mn[c]));
          cJSON_AddItemToArray (jmax, cJSON_CreateNumber (mx[c]));
        }
    }
  return cJSON_GetArraySize (w->accessors) - 1;
}

void
b_gltf_rest_world (const BSkeleton *skeleton, double scale, BMat4 *world)
{
  for (guint k = 0; k < skeleton->eval_order->len; k++)
    {
      guint i = g_array_index (skeleton->eval_order, guint, k);
      const BBone *bone = b_skeleton_bone (skeleton, i);
      BMat4 local = b_mat4_from_trs (b_vec3_scale (bone->rest_translation, scale),
                                     bone->rest_rotation, bone->rest_scale);

      world[i] = bone->parent >= 0 ? b_mat4_mul (world[bone->parent], local) : local;
    }
}

static gboolean
add_finite_array (cJSON *obj, const char *key, const double *v, guint n, const char *bone,
                  GError **error)
{
  cJSON *arr;

  for (guint i = 0; i < n; i++)
    if (!isfinite (v[i]))
      {
        g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID,
                     _("bone “%s”: the rest %s is not finite"), bone, key);
        return FALSE;
      }
  arr = cJSON_AddArrayToObject (obj, key);
  for (guint i = 0; i < n; i++)
    cJSON_AddItemToArray (arr, b_gltf_exact_number (v[i]));
  return TRUE;
}

static gboolean
add_nodes (const BSkeleton *skeleton, double scale, cJSON *nodes, cJSON *scene_nodes,
           GError **error)
{
  guint n = b_skeleton_n_bones (skeleton);
  g_autofree guint *children = g_new (guint, MAX (n, 1));

  for (guint i = 0; i < n; i++)
    {
      const BBone *bone = b_skeleton_bone (skeleton, i);
      cJSON *node = cJSON_CreateObject ();
      BVec3 t = b_vec3_scale (bone->rest_translation, scale);
      BQuat q = b_quat_normalize (bone->rest_rotation);
      double tv[3] = { t.x, t.y, t.z }, qv[4] = { q.x, q.y, q.z, q.w };
      double sv[3] = { bone->rest_scale.x, bone->rest_scale.y, bone->rest_scale.z };
      guint n_children = b_skeleton_children (skeleton, (int) i, children, n);

      cJSON_AddItemToArray (nodes, node);
      cJSON_AddStringToObject (node, "name", bone->name);
      /* What glTF has no field for, for Broome reading its own files back. */
      if (b_euler_order_name (bone->order) != NULL)
        {
          cJSON *extras = cJSON_AddObjectToObject (node, "extras");
          cJSON_AddStringToObject (cJSON_AddObjectToObject (extras, "broome"), "order",
                                   b_euler_order_name (bone->order));
        }
      if (n_children > 0)
        {
          cJSON *arr = cJSON_AddArrayToObject (node, "children");
          for (guint c = 0; c < n_children; c++)
            cJSON_AddItemToArray (arr, cJSON_CreateNumber (children[c]));
        }
      /* b_quat_normalize turns a non-finite rotation into the identity: keep it visible. */
      if (!isfinite (b_quat_length (bone->rest_rotation)))
        qv[3] = NAN;
      /* NaN compares unequal, so a non-finite value always reaches add_finite_array. */
      if ((tv[0] != 0 || tv[1] != 0 || tv[2] != 0)
          && !add_finite_array (node, "translation", tv, 3, bone->name, error))
        return FALSE;
      if (qv[3] != 1 && !add_finite_array (node, "rotation", qv, 4, bone->name, error))
        return FALSE;
      if ((sv[0] != 1 || sv[1] != 1 || sv[2] != 1)
          && !add_finite_array (node, "scale", sv, 3, bone->name, error))
        return FALSE;
      if (bone->parent < 0)
        cJSON_AddItemToArray (scene_nodes, cJSON_CreateNumber (i));
    }
  return TRUE;
}

/* ".gltf" replaced by ".bin" (or ".bin" appended), the name the JSON refers to. */
static char *
bin_path_for (const char *path)
{
  g_autofree char *base = NULL;
  const char *dot = strrchr (path, '.');
  const char *slash = strrchr (path, G_DIR_SEPARATOR);

  if (dot != NULL && (slash == NULL || dot > slash))
    base = g_strndup (path, dot - path);
  else
    base = g_strdup (path);
  return g_strconcat (base, ".bin", NULL);
}

/* The container written in pieces (header, JSON, binary chunk), so a large buffer is not
 * copied once more into one block. */
static gboolean
write_glb (const char *path, const char *json, const GByteArray *bin, GError **error)
{
  static const char spaces[4] = "   ";
  static const char zeros[4] = { 0 };
  gsize json_len = strlen (json);
  gsize json_padded = (json_len + 3) & ~(gsize) 3;
  gsize bin_padded = (bin->len + 3) & ~(gsize) 3;
  gsize total = 12 + 8 + json_padded + (bin->len > 0 ? 8 + bin_padded : 0);
  guint32 head[5] = { GUINT32_TO_LE (0x46546C67), GUINT32_TO_LE (2), GUINT32_TO_LE (total),
                      GUINT32_TO_LE ((guint32) json_padded), GUINT32_TO_LE (0x4E4F534A) };
  guint32 chunk[2] = { GUINT32_TO_LE ((guint32) bin_padded), GUINT32_TO_LE (0x004E4942) };
  /* The JSON chunk is padded with spaces, the binary chunk with zeros (glTF 2.0, 4.4.3). */
  const char *parts[] = { (const char *) head, json, spaces, (const char *) chunk,
                          (const char *) bin->data, zeros };
  gsize lengths[] = { sizeof head, json_len, json_padded - json_len, sizeof chunk, bin->len,
                      bin_padded - bin->len };

  if (total > G_MAXUINT32)
    {
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT,
                   _("%s: the binary glTF would exceed 4 GiB"), path);
      return FALSE;
    }
  return b_atomic_write_parts (path, parts, lengths, bin->len > 0 ? 6 : 3, error);
}

/* The .bin first: a new .gltf is never left pointing at a missing or stale buffer. Until the
 * .gltf is in place the old .bin is kept under a hard link, and put back when writing the .gltf
 * fails, so a failed save leaves the old pair as it was. (A crash between the two renames
 * still pairs the old .gltf with the new .bin: two files cannot be replaced atomically.) */
static gboolean
write_with_bin (const char *path, const char *json, const char *bin_path, const GByteArray *bin,
                GError **error)
{
  g_autofree char *backup = g_strconcat (bin_path, ".XXXXXX", NULL);
  gboolean had_bin = g_file_test (bin_path, G_FILE_TEST_EXISTS), have_backup = FALSE;
  int fd = had_bin ? g_mkstemp (backup) : -1;

  /* A free name for the link: made, then removed (link does not replace). */
  if (fd >= 0)
    {
      close (fd);
      g_unlink (backup);
      have_backup = link (bin_path, backup) == 0;
    }
  if (!b_atomic_write (bin_path, (const char *) bin->data, bin->len, error))
    {
      if (have_backup)
        g_unlink (backup);
      return FALSE;
    }
  if (!b_atomic_write (path, json, strlen (json), error))
    {
      if (have_backup)
        g_rename (backup, bin_path);
      else if (!had_bin)
        g_unlink (bin_path);
      return FALSE;
    }
  if (have_backup)
    g_unlink (backup);
  return TRUE;
}

static gboolean
is_cancelled (const BExportOptions *options, GError **error)
{
  if (options->cancellable != NULL && g_cancellable_is_cancelled (options->cancellable))
    {
      g_set_error_literal (error, B_IO_ERROR, B_IO_ERROR_CANCELLED, _("Export cancelled"));
      return TRUE;
    }
  return FALSE;
}

/* direct: the animation already in bin (b_gltf_save_direct), else NULL. */
static gboolean
save (cJSON *root, const BDocument *doc, GByteArray *bin, const BGltfDirect *direct,
      const char *path, BFormat format, const BExportOptions *options, GError **error)
{
  g_autofree char *json = NULL;
  cJSON *asset, *scenes, *scene, *scene_nodes, *nodes, *buffers, *buffer = NULL;
  BGltfWriter w = { 0 };
  double scale;

  scale = options->scale != 0 ? options->scale : 1;
  if (!isfinite (scale))
    {
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_INVALID, _("scale %g is not finite"), scale);
      return FALSE;
    }

  asset = cJSON_AddObjectToObject (root, "asset");
  cJSON_AddStringToObject (asset, "version", "2.0");
  cJSON_AddStringToObject (asset, "generator", "Broome " PACKAGE_VERSION);
  cJSON_AddNumberToObject (root, "scene", 0);
  scenes = cJSON_AddArrayToObject (root, "scenes");
  scene = cJSON_CreateObject ();
  cJSON_AddItemToArray (scenes, scene);
  scene_nodes = cJSON_AddArrayToObject (scene, "nodes");
  nodes = cJSON_AddArrayToObject (root, "nodes");

  w.bin = bin;
  w.root = root;
  w.buffer_views = cJSON_CreateArray ();
  w.accessors = cJSON_CreateArray ();
  /* Owned by root from here on; added now so every error path frees them. */
  cJSON_AddItemToObject (root, "bufferViews", w.buffer_views);
  cJSON_AddItemToObject (root, "accessors", w.accessors);

  if (!add_nodes (doc->skeleton, scale, nodes, scene_nodes, error))
    return FALSE;
  if (is_cancelled (options, error))
    return FALSE;
  if (direct != NULL ? !b_gltf_export_direct_animation (&w, doc, direct, error)
                     : !b_gltf_export_animations (&w, doc, options, error))
    return FALSE;
  if (options->gltf_skin && b_skeleton_n_bones (doc->skeleton) > 0
      && !b_gltf_export_skin (&w, doc, scale, nodes, scene_nodes, error))
    return FALSE;
  if (is_cancelled (options, error))
    return FALSE;

  /* Empty arrays are invalid glTF (minItems 1). */
  if (cJSON_GetArraySize (nodes) == 0)
    cJSON_DeleteItemFromObject (root, "nodes");
  if (cJSON_GetArraySize (scene_nodes) == 0)
    cJSON_DeleteItemFromObject (scene, "nodes");
  if (bin->len == 0)
    {
      cJSON_DeleteItemFromObject (root, "bufferViews");
      cJSON_DeleteItemFromObject (root, "accessors");
    }
  else
    {
      buffers = cJSON_AddArrayToObject (root, "buffers");
      buffer = cJSON_CreateObject ();
      cJSON_AddItemToArray (buffers, buffer);
      cJSON_AddNumberToObject (buffer, "byteLength", bin->len);
    }

  if (format == B_FORMAT_GLB)
    {
      json = cJSON_PrintUnformatted (root);
      return write_glb (path, json, bin, error);
    }

  if (bin->len > 0 && options->gltf_separate_bin)
    {
      g_autofree char *bin_path = bin_path_for (path);
      g_autofree char *bin_name = g_path_get_basename (bin_path);
      g_autofree char *uri = g_uri_escape_string (bin_name, NULL, FALSE);

      cJSON_AddStringToObject (buffer, "uri", uri);
      json = cJSON_Print (root);
      return write_with_bin (path, json, bin_path, bin, error);
    }
  if (bin->len > 0)
    {
      g_autofree char *b64 = g_base64_encode (bin->data, bin->len);
      g_autofree char *uri = g_strconcat ("data:application/octet-stream;base64,", b64, NULL);
      cJSON_AddStringToObject (buffer, "uri", uri);
    }
  json = cJSON_Print (root);
  return b_atomic_write (path, json, strlen (json), error);
}

gboolean
b_gltf_save (const BDocument *doc, const char *path, BFormat format,
             const BExportOptions *options, GError **error)
{
  BExportOptions defaults;
  GByteArray *bin;
  cJSON *root;
  gboolean ok;

  g_return_val_if_fail (doc != NULL && path != NULL, FALSE);
  g_return_val_if_fail (format == B_FORMAT_GLTF || format == B_FORMAT_GLB, FALSE);
  if (options == NULL)
    {
      b_export_options_init (&defaults);
      options = &defaults;
    }
  root = cJSON_CreateObject ();
  bin = g_byte_array_new ();
  ok = save (root, doc, bin, NULL, path, format, options, error);
  cJSON_Delete (root);
  g_byte_array_unref (bin);
  return ok;
}

gboolean
b_gltf_save_direct (const BDocument *doc, GByteArray *bin, const BGltfDirect *direct,
                    const char *path, BFormat format, const BExportOptions *options,
                    GError **error)
{
  cJSON *root;
  gboolean ok;

  g_return_val_if_fail (doc != NULL && bin != NULL && direct != NULL && path != NULL, FALSE);
  g_return_val_if_fail (format == B_FORMAT_GLTF || format == B_FORMAT_GLB, FALSE);
  g_return_val_if_fail (options != NULL && b_document_n_clips (doc) == 1, FALSE);
  root = cJSON_CreateObject ();
  ok = save (root, doc, bin, direct, path, format, options, error);
  cJSON_Delete (root);
  return ok;
}
