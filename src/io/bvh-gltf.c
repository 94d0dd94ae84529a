/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH straight to glTF for batch conversion: the frames go from the text into the glTF
 * writer's buffer, with no tracks in between (a key is some 160 bytes, a float32 channel
 * value 4), and anything that path would write differently goes through the document. */
#include "config.h"

#include <glib/gstdio.h>
#include <math.h>

#include "bvh-private.h"
#include "bvh.h"
#include "gltf-private.h"

/* Options under which the document path exports a BVH file's clip as it is. */
static gboolean
plain_options (const BExportOptions *options)
{
  return options->clip == NULL && options->fps == 0 && options->reduce_angle == 0
         && options->reduce_distance == 0 && isfinite (options->bake_fps)
         && options->progress == NULL && options->cancellable == NULL;
}

/* The float32 times write_sampler (gltf-export-anim.c) writes for keys at i * frame_time:
 * each rounded, and nudged up where rounding would repeat the previous one. FALSE where that
 * writer would refuse them or pad the channel to the clip's duration. */
static gboolean
fill_times (float *times, guint n, double frame_time, double duration)
{
  float prev = -INFINITY;

  for (guint i = 0; i < n; i++)
    {
      float t = (float)(i * frame_time);
      if (!(t > prev))
        t = nextafterf (prev, INFINITY);
      if (!isfinite (t))
        return FALSE;
      times[i] = prev = t;
    }
  return !((float)duration > (float)((n - 1) * frame_time));
}

static gboolean convert (const char *path, const char *data, gsize length, gboolean mapped,
                         const char *out_path, const BExportOptions *options, gboolean *used,
                         GError **error);

gboolean
b_bvh_convert_direct (const char *path, const char *data, gsize length, const char *out_path,
                      const BExportOptions *options, gboolean *used, GError **error)
{
  return convert (path, data, length, FALSE, out_path, options, used, error);
}

static gboolean
convert (const char *path, const char *data, gsize length, gboolean mapped, const char *out_path,
         const BExportOptions *options, gboolean *used, GError **error)
{
  BFormat format = b_format_from_path (out_path);
  BBvhDirect direct = { 0 };
  g_autoptr (BDocument) doc = NULL;
  gboolean ok = FALSE;

  g_return_val_if_fail (path != NULL && out_path != NULL && options != NULL && used != NULL, FALSE);
  *used = FALSE;
  if ((format != B_FORMAT_GLB && format != B_FORMAT_GLTF) || !plain_options (options))
    return FALSE;
  direct.scale = options->scale != 0 ? options->scale : 1;
  direct.mapped = mapped;
  direct.released = data;
  /* A file the importer refuses goes the other way too, for the same message. */
  doc = b_bvh_load_direct (path, data, length, &direct, NULL);
  if (doc != NULL && !direct.inexact && direct.n_frames == direct.capacity)
    {
      const BClip *clip = b_document_clip (doc, 0);
      BGltfDirect layout = { direct.n_frames, 0, direct.offsets };
      if (fill_times ((float *)direct.bin->data, direct.n_frames, 1.0 / clip->key_rate,
                      clip->duration))
        {
          *used = TRUE;
          ok = b_gltf_save_direct (doc, direct.bin, &layout, out_path, format, options, error);
        }
    }
  if (direct.bin != NULL)
    g_byte_array_unref (direct.bin);
  g_free (direct.offsets);
  return ok;
}

gboolean
b_bvh_convert_to_gltf (const char *path, const char *out_path, const BExportOptions *options,
                       GError **error)
{
  g_autoptr (GMappedFile) map = NULL;
  g_autoptr (BDocument) doc = NULL;
  BExportOptions defaults;
  GStatBuf st;
  gboolean used = FALSE, ok = FALSE;

  g_return_val_if_fail (path != NULL && out_path != NULL, FALSE);
  if (options == NULL)
    {
      b_export_options_init (&defaults);
      options = &defaults;
    }
  /* Mapped, not read: the text is read once, front to back, and never copied. The checks of
   * b_io_load come first, and it gives their messages. */
  if (b_format_from_path (path) == B_FORMAT_BVH && g_stat (path, &st) == 0 && S_ISREG (st.st_mode)
      && st.st_size > 0 && st.st_size <= B_IO_MAX_FILE_SIZE
      && (map = g_mapped_file_new (path, FALSE, NULL)) != NULL)
    ok = convert (path, g_mapped_file_get_contents (map), g_mapped_file_get_length (map), TRUE,
                  out_path, options, &used, error);
  if (used)
    return ok;
  g_clear_pointer (&map, g_mapped_file_unref);
  doc = b_io_load (path, error);
  return doc != NULL && b_io_save (doc, out_path, options, NULL, error);
}
