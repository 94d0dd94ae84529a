/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Hostile files: the limits of io.h (bones, frames, keys, sizes, JSON depth) and non-finite
 * numbers are refused with a located B_IO_ERROR before anything large is allocated (the
 * sanitizer run caps single allocations at 512 MiB, so a limit checked too late fails there),
 * and external glTF buffers that are not regular files are refused instead of read forever. */
#include <errno.h>
#include <glib/gstdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "broome-file.h"
#include "json-locate.h"
#include "robust-util.h"

static void
expect_error (const char *path, const char *data, gsize length, BIoError code, const char *fragment)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = b_io_load_data (path, data, length, &error);

  if (doc != NULL)
    g_error ("%s: loaded, expected an error with \"%s\"", path, fragment);
  g_assert_nonnull (error);
  if (error->domain != B_IO_ERROR || (int)error->code != (int)code
      || strstr (error->message, fragment) == NULL || !g_str_has_prefix (error->message, path))
    g_error ("%s: expected code %d with \"%s\", got %s %d: %s", path, code, fragment,
             g_quark_to_string (error->domain), error->code, error->message);
  g_test_message ("%s", error->message);
}

/* A BVH hierarchy of n_joints joints in a chain (the root with 6 channels, the others 3). */
static GString *
bvh_hierarchy (guint n_joints)
{
  GString *s = g_string_new ("HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n"
                             "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
                             "Yrotation\n");

  for (guint j = 1; j < n_joints; j++)
    g_string_append_printf (s,
                            "JOINT j%u\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation "
                            "Yrotation\n",
                            j);
  g_string_append (s, "End Site\n{\nOFFSET 0 1 0\n}\n");
  for (guint j = 0; j < n_joints; j++)
    g_string_append (s, "}\n");
  return s;
}

static void
test_bvh_frames (void)
{
  g_autoptr (GString) s = bvh_hierarchy (2);
  gsize hierarchy = s->len;

  /* Two billion frames promised by a 200-byte file: refused on the Frames: line. */
  g_string_append (s, "MOTION\nFrames: 2000000000\nFrame Time: 0.03\n0 0 0 0 0 0 0 0 0\n");
  expect_error ("frames.bvh", s->str, s->len, B_IO_ERROR_LIMIT, "more than 2000000 frames");
  /* Within the per-track limit but without the data: refused at the end of the data, and
   * what was reserved follows the data's size, not the promise. */
  g_string_truncate (s, hierarchy);
  g_string_append (s, "MOTION\nFrames: 1999999\nFrame Time: 0.03\n0 0 0 0 0 0 0 0 0\n");
  expect_error ("short.bvh", s->str, s->len, B_IO_ERROR_INVALID, "but the data ends after 1 frame");
  /* A number too long for any integer. */
  g_string_truncate (s, hierarchy);
  g_string_append (s, "MOTION\nFrames: 99999999999999999999999999\nFrame Time: 0.03\n");
  expect_error ("digits.bvh", s->str, s->len, B_IO_ERROR_LIMIT, "frames");
}

static void
test_bvh_total_keys (void)
{
  /* 1000 joints of 2000000 frames: per track within the limit, in all 50 times over it. */
  g_autoptr (GString) s = bvh_hierarchy (1000);

  g_string_append (s, "MOTION\nFrames: 2000000\nFrame Time: 0.03\n");
  expect_error ("keys.bvh", s->str, s->len, B_IO_ERROR_LIMIT, "keys");
}

static void
test_bvh_joints (void)
{
  g_autoptr (GString) s = bvh_hierarchy (B_IO_MAX_BONES + 1);

  g_string_append (s, "MOTION\nFrames: 0\nFrame Time: 0.03\n");
  expect_error ("joints.bvh", s->str, s->len, B_IO_ERROR_LIMIT, "joints");
}

static void
test_bvh_non_finite (void)
{
  static const struct
  {
    const char *name, *offset, *frame;
  } cases[] = {
    { "rotation.bvh", "0 0 0", "0 0 0 1e999 0 0" },  { "position.bvh", "0 0 0", "1e999 0 0 0 0 0" },
    { "negative.bvh", "0 0 0", "0 -1e999 0 0 0 0" }, { "offset.bvh", "1e999 0 0", "0 0 0 0 0 0" },
    { "nan.bvh", "0 0 0", "0 0 0 nan 0 0" },         { "inf.bvh", "0 0 0", "0 0 0 0 inf 0" },
  };

  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_autofree char *text = g_strdup_printf (
          "HIERARCHY\nROOT r\n{\nOFFSET %s\nCHANNELS 6 Xposition Yposition Zposition Zrotation "
          "Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\n"
          "Frame Time: 0.03\n%s\n",
          cases[i].offset, cases[i].frame);
      g_autoptr (GError) error = NULL;
      g_autoptr (BDocument) doc = b_io_load_data (cases[i].name, text, strlen (text), &error);
      if (doc != NULL)
        g_error ("%s: a non-finite number was accepted", cases[i].name);
      g_assert_true (error->domain == B_IO_ERROR);
      g_assert_true (g_str_has_prefix (error->message, cases[i].name));
      g_test_message ("%s", error->message);
    }
}

static void
test_broome_limits (void)
{
  g_autoptr (GString) s = g_string_new ("{\"format\": \"broome\", \"version\": 1, \"bones\": [");
  g_autoptr (GString) deep = g_string_new (NULL);

  for (guint b = 0; b <= B_IO_MAX_BONES; b++)
    g_string_append_printf (s, "%s{\"name\": \"b%u\", \"parent\": null}", b ? ", " : "", b);
  g_string_append (s, "], \"clips\": []}");
  expect_error ("bones.broome", s->str, s->len, B_IO_ERROR_LIMIT, "4096");

  /* One level deeper than allowed: refused by the syntax check, before cJSON recurses. */
  g_string_append (deep, "{\"format\": \"broome\", \"x\": ");
  for (guint d = 0; d < B_IO_MAX_JSON_DEPTH; d++)
    g_string_append_c (deep, '[');
  for (guint d = 0; d < B_IO_MAX_JSON_DEPTH; d++)
    g_string_append_c (deep, ']');
  g_string_append_c (deep, '}');
  expect_error ("deep.broome", deep->str, deep->len, B_IO_ERROR_LIMIT, "deep");
}

/* A 64 MiB file of "0," is refused before cJSON would build a tree of some 2.5 GiB for it; the
 * syntax check alone (no tree) shows where the limit lies. */
static void
test_json_values (void)
{
  static const char head[] = "{\"format\": \"broome\", \"x\": [";
  /* The object, "broome", the array and its numbers: one value more than the limit. */
  gsize n = B_IO_MAX_JSON_VALUES - 2, length = sizeof head - 1 + 2 * n + 1;
  g_autofree char *text = g_malloc (length);
  g_autofree char *pointer = NULL, *message = NULL;
  char *p = text;
  BIoError code;
  gsize offset;

  memcpy (p, head, sizeof head - 1);
  p += sizeof head - 1;
  for (gsize i = 0; i < n; i++, p += 2)
    memcpy (p, i + 1 < n ? "0," : "0]", 2);
  *p++ = '}';
  g_assert_cmpuint (p - text, ==, length);
  expect_error ("values.broome", text, length, B_IO_ERROR_LIMIT, "values");
  /* One number less (the last ",0]}" becoming "]}  ") is exactly the limit. */
  memcpy (text + length - 4, "]}  ", 4);
  g_assert_true (
      b_json_check (text, length, B_IO_MAX_JSON_DEPTH, &code, &offset, &pointer, &message));
}

/* Warnings are located by scanning the text, so only the first 100 are: a file with thousands
 * of unnormalized quaternions still loads in linear time, with the rest counted. */
static void
test_broome_warnings (void)
{
  g_autoptr (BDocument) doc = b_document_new ();
  g_autoptr (GString) warnings = g_string_new (NULL);
  g_autoptr (GError) error = NULL;
  g_autofree char *text = NULL;
  g_auto (GStrv) lines = NULL;
  BClip *clip = b_clip_new ("c", 100, 30, 1);
  GString *s;

  b_document_add_bone (doc, "a", -1, b_vec3 (0, 0, 0), b_quat_identity (), B_EULER_XYZ);
  b_document_add_clip (doc, clip);
  for (guint k = 0; k < 3000; k++)
    {
      BKey key = b_key_rotation (b_quat_identity ());
      b_track_set_key (b_clip_track (clip, 0, B_TRACK_ROTATION), k / 30.0, &key);
    }
  text = b_broome_to_string (doc);
  s = g_string_new (text);
  g_assert_cmpuint (g_string_replace (s, "[0, 0, 0, 1]", "[0, 0, 0, 2]", 0), ==,
                    3000 + 1); /* and the rest rotation */
  g_autoptr (BDocument) back = b_broome_load_data ("w.broome", s->str, s->len, warnings, &error);
  g_string_free (s, TRUE);
  g_assert_no_error (error);
  g_assert_nonnull (back);
  lines = g_strsplit (warnings->str, "\n", -1);
  g_assert_cmpuint (g_strv_length (lines), ==, 100 + 1 + 1); /* and the empty tail */
  g_assert_nonnull (strstr (lines[0], "normalized"));
  g_assert_true (g_str_has_prefix (lines[0], "w.broome:"));
  g_assert_cmpstr (lines[100], ==, "w.broome: 2901 more warnings like these");
}

static const char gltf_head[] = "{\"asset\": {\"version\": \"2.0\"}, ";

static void
test_gltf_sizes (void)
{
  static const struct
  {
    const char *name, *body;
    BIoError code;
    const char *fragment;
  } cases[] = {
    /* A 4 GiB buffer promised by 8 bytes of data. */
    { "buffer.gltf",
      "\"buffers\": [{\"byteLength\": 4294967295, \"uri\": "
      "\"data:application/octet-stream;base64,AAAAAAAAAAA=\"}], "
      "\"bufferViews\": [{\"buffer\": 0, \"byteLength\": 8}], "
      "\"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 2, "
      "\"type\": \"SCALAR\"}], "
      "\"nodes\": [{\"name\": \"a\"}], \"animations\": [{\"channels\": [{\"sampler\": 0, "
      "\"target\": {\"node\": 0, \"path\": \"translation\"}}], \"samplers\": [{\"input\": 0, "
      "\"output\": 0}]}]}",
      B_IO_ERROR_INVALID, "byteLength" },
    /* A billion elements in an accessor over 8 bytes: more keys than a track may have,
     * refused by the key limit before the accessor is read. */
    { "count.gltf",
      "\"buffers\": [{\"byteLength\": 8, \"uri\": "
      "\"data:application/octet-stream;base64,AAAAAAAAAAA=\"}], "
      "\"bufferViews\": [{\"buffer\": 0, \"byteLength\": 8}], "
      "\"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 1000000000, "
      "\"type\": \"SCALAR\"}], "
      "\"nodes\": [{\"name\": \"a\"}], \"animations\": [{\"channels\": [{\"sampler\": 0, "
      "\"target\": {\"node\": 0, \"path\": \"translation\"}}], \"samplers\": [{\"input\": 0, "
      "\"output\": 0}]}]}",
      B_IO_ERROR_LIMIT, "1000000000 keys, more than the limit" },
    /* 3 million times (within what an accessor may declare, over the key limit) promised by
     * 8 bytes: the limit, not 24 MB of doubles and then "outside the bufferView". */
    { "keys.gltf",
      "\"buffers\": [{\"byteLength\": 8, \"uri\": "
      "\"data:application/octet-stream;base64,AAAAAAAAAAA=\"}], "
      "\"bufferViews\": [{\"buffer\": 0, \"byteLength\": 8}], "
      "\"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 3000000, "
      "\"type\": \"SCALAR\"}], "
      "\"nodes\": [{\"name\": \"a\"}], \"animations\": [{\"channels\": [{\"sampler\": 0, "
      "\"target\": {\"node\": 0, \"path\": \"translation\"}}], \"samplers\": [{\"input\": 0, "
      "\"output\": 0}]}]}",
      B_IO_ERROR_LIMIT, "/samplers/0/input: 3000000 keys, more than the limit" },
    /* An output accessor without a bufferView (zeros, which the spec allows) declaring 6
     * million rotations for 2 times: refused by the count before 192 MB of zeros exist. */
    { "zeros.gltf",
      "\"buffers\": [{\"byteLength\": 8, \"uri\": "
      "\"data:application/octet-stream;base64,AAAAAAAAgD8=\"}], "
      "\"bufferViews\": [{\"buffer\": 0, \"byteLength\": 8}], "
      "\"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 2, "
      "\"type\": \"SCALAR\"}, {\"componentType\": 5126, \"count\": 6000000, "
      "\"type\": \"VEC4\"}], "
      "\"nodes\": [{\"name\": \"a\"}], \"animations\": [{\"channels\": [{\"sampler\": 0, "
      "\"target\": {\"node\": 0, \"path\": \"rotation\"}}], \"samplers\": [{\"input\": 0, "
      "\"output\": 1}]}]}",
      B_IO_ERROR_INVALID, "/output: 6000000 output elements for 2 times" },
    /* Non-finite floats in the binary data (NaN, +inf): refused, not imported. */
    { "nan.gltf",
      "\"buffers\": [{\"byteLength\": 32, \"uri\": "
      "\"data:application/octet-stream;base64,AAAAAAAAgD8AAMB/AAAAAAAAAAAAAIB/AAAAAAAAAAA=\"}], "
      "\"bufferViews\": [{\"buffer\": 0, \"byteLength\": 8}, {\"buffer\": 0, \"byteOffset\": 8, "
      "\"byteLength\": 24}], "
      "\"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 2, "
      "\"type\": \"SCALAR\", \"min\": [0], \"max\": [1]}, {\"bufferView\": 1, "
      "\"componentType\": 5126, \"count\": 2, \"type\": \"VEC3\"}], "
      "\"nodes\": [{\"name\": \"a\"}], \"animations\": [{\"channels\": [{\"sampler\": 0, "
      "\"target\": {\"node\": 0, \"path\": \"translation\"}}], \"samplers\": [{\"input\": 0, "
      "\"output\": 1}]}]}",
      B_IO_ERROR_INVALID, "finite" },
    { "translation.gltf", "\"nodes\": [{\"name\": \"a\", \"translation\": [1e999, 0, 0]}]}",
      B_IO_ERROR_INVALID, "translation" },
  };

  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_autofree char *text = g_strconcat (gltf_head, cases[i].body, NULL);
      expect_error (cases[i].name, text, strlen (text), cases[i].code, cases[i].fragment);
    }
}

static void
test_gltf_nodes (void)
{
  g_autoptr (GString) s = g_string_new (gltf_head);

  g_string_append (s, "\"nodes\": [");
  for (guint n = 0; n <= B_IO_MAX_BONES * 16; n++)
    g_string_append (s, n ? ", {}" : "{}");
  g_string_append (s, "]}");
  expect_error ("nodes.gltf", s->str, s->len, B_IO_ERROR_LIMIT, "nodes");
}

/* 4096 bones in 257 empty animations: every clip keeps a track per bone, over the limit of
 * bone tracks in all (a 60 KB file that took 6.6 GB before it was checked). */
static void
test_gltf_clip_bones (void)
{
  g_autoptr (GString) s = g_string_new (gltf_head);
  guint n_clips = B_IO_MAX_CLIP_BONES / B_IO_MAX_BONES + 1;

  g_string_append (s, "\"nodes\": [");
  for (guint n = 0; n < B_IO_MAX_BONES; n++)
    g_string_append (s, n ? ",{}" : "{}");
  g_string_append (s, "], \"animations\": [");
  for (guint a = 0; a < n_clips; a++)
    g_string_append (s, &",{\"channels\":[],\"samplers\":[]}"[a == 0]);
  g_string_append (s, "]}");
  expect_error ("clips.gltf", s->str, s->len, B_IO_ERROR_LIMIT, "bone tracks in all");

  /* Under that limit but far beyond what 14 KB may claim: 20 clips of 4096 bones. */
  g_string_assign (s, gltf_head);
  g_string_append (s, "\"nodes\": [");
  for (guint n = 0; n < B_IO_MAX_BONES; n++)
    g_string_append (s, n ? ",{}" : "{}");
  g_string_append (s, "], \"animations\": [");
  for (guint a = 0; a < 20; a++)
    g_string_append (s, &",{\"channels\":[],\"samplers\":[]}"[a == 0]);
  g_string_append (s, "]}");
  expect_error ("small.gltf", s->str, s->len, B_IO_ERROR_LIMIT, "bytes of file");
}

/* One 4000-key time accessor and one all-zero output (no bufferView) shared by 800 channels:
 * 3.2 million keys from 60 KB (1 GB of tracks before this limit). Refused by the keys a byte
 * of file may describe; the same file with 8 channels loads. */
static GString *
shared_accessors (guint n_nodes, guint n_anims)
{
  const guint n = 4000;
  g_autofree float *times = g_new (float, n);
  g_autofree char *base64 = NULL;
  GString *s = g_string_new (gltf_head);

  for (guint i = 0; i < n; i++)
    times[i] = (float) i / 30;
  base64 = g_base64_encode ((const guchar *) times, n * sizeof (float));
  g_string_append_printf (s,
                          "\"buffers\": [{\"byteLength\": %u, \"uri\": "
                          "\"data:application/octet-stream;base64,%s\"}], "
                          "\"bufferViews\": [{\"buffer\": 0, \"byteLength\": %u}], "
                          "\"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, "
                          "\"count\": %u, \"type\": \"SCALAR\"}, {\"componentType\": 5126, "
                          "\"count\": %u, \"type\": \"VEC3\"}], \"nodes\": [",
                          n * 4, base64, n * 4, n, n);
  for (guint k = 0; k < n_nodes; k++)
    g_string_append (s, &",{}"[k == 0]);
  g_string_append (s, "], \"animations\": [");
  for (guint a = 0; a < n_anims; a++)
    {
      g_string_append (s, &",{\"samplers\": [{\"input\": 0, \"output\": 1}], "
                          "\"channels\": ["[a == 0]);
      for (guint k = 0; k < n_nodes; k++)
        g_string_append_printf (s, "%s{\"sampler\": 0, \"target\": {\"node\": %u, "
                                   "\"path\": \"translation\"}}",
                                k ? "," : "", k);
      g_string_append (s, "]}");
    }
  g_string_append (s, "]}");
  return s;
}

static void
test_gltf_shared_accessors (void)
{
  g_autoptr (GString) hostile = shared_accessors (400, 2);
  g_autoptr (GString) fine = shared_accessors (4, 2);
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL;

  expect_error ("shared.gltf", hostile->str, hostile->len, B_IO_ERROR_LIMIT,
                "(channels sharing accessors)");
  doc = b_io_load_data ("fine.gltf", fine->str, fine->len, &error);
  g_assert_no_error (error);
  g_assert_cmpuint (b_clip_n_keys (b_document_clip (doc, 0)), ==, 4 * 4000);
}

/* 4096 nodes of one name (each name tried every earlier suffix once, quadratic) and a node
 * named like a suffix: every bone gets the first free name.NNN, in order. */
static void
test_gltf_same_names (void)
{
  g_autoptr (GString) s = g_string_new (gltf_head);
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL;
  const BSkeleton *skeleton;

  g_string_append (s, "\"nodes\": [{\"name\": \"a\"}, {\"name\": \"a.002\"}");
  for (guint n = 2; n < B_IO_MAX_BONES; n++)
    g_string_append (s, ", {\"name\": \"a\"}");
  g_string_append (s, "]}");
  doc = b_io_load_data ("names.gltf", s->str, s->len, &error);
  g_assert_no_error (error);
  skeleton = doc->skeleton;
  g_assert_cmpuint (b_skeleton_n_bones (skeleton), ==, B_IO_MAX_BONES);
  g_assert_cmpstr (b_skeleton_bone (skeleton, 0)->name, ==, "a");
  g_assert_cmpstr (b_skeleton_bone (skeleton, 1)->name, ==, "a.002");
  g_assert_cmpstr (b_skeleton_bone (skeleton, 2)->name, ==, "a.001");
  g_assert_cmpstr (b_skeleton_bone (skeleton, 3)->name, ==, "a.003");
  g_assert_cmpstr (b_skeleton_bone (skeleton, 4)->name, ==, "a.004");
  g_assert_cmpstr (b_skeleton_bone (skeleton, B_IO_MAX_BONES - 1)->name, ==, "a.4095");
  g_assert_true (b_skeleton_validate (skeleton, NULL));
}

static void
test_glb_header (void)
{
  /* "glTF", version 2, total length 4 GiB - 1, then a JSON chunk claiming 4 GiB - 16. */
  static const guint8 glb[] = { 'g',  'l',  'T',  'F',  2,   0,   0,   0,   0xff, 0xff, 0xff, 0xff,
                                0xf0, 0xff, 0xff, 0xff, 'J', 'S', 'O', 'N', '{',  '}',  ' ',  ' ' };
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = b_io_load_data ("x.glb", (const char *)glb, sizeof glb, &error);

  g_assert_null (doc);
  g_assert_true (error->domain == B_IO_ERROR);
  g_test_message ("%s", error->message);
}

/* An external buffer that is a FIFO (would block forever) or a device such as /dev/zero
 * (would be read until memory runs out). */
static void
test_gltf_special_buffers (void)
{
  g_autofree char *folder = robust_make_folder ();
  g_autofree char *fifo = g_build_filename (folder, "pipe.bin", NULL);
  g_autofree char *path = g_build_filename (folder, "x.gltf", NULL);
  g_autoptr (GString) up = g_string_new (NULL);
  const char *targets[2];

  g_assert_cmpint (mkfifo (fifo, 0600), ==, 0);
  /* From the folder up to the root, then down to /dev/zero: a relative URI. */
  for (const char *p = folder; *p; p++)
    if (*p == G_DIR_SEPARATOR)
      g_string_append (up, "../");
  g_string_append (up, "dev/zero");
  targets[0] = "pipe.bin";
  targets[1] = up->str;
  for (guint i = 0; i < G_N_ELEMENTS (targets); i++)
    {
      g_autofree char *text = g_strdup_printf (
          "%s\"buffers\": [{\"byteLength\": 8, \"uri\": \"%s\"}], \"bufferViews\": [{\"buffer\": "
          "0, \"byteLength\": 8}], \"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, "
          "\"count\": 2, \"type\": \"SCALAR\", \"min\": [0], \"max\": [1]}], \"nodes\": "
          "[{\"name\": \"a\"}], \"animations\": [{\"channels\": [{\"sampler\": 0, \"target\": "
          "{\"node\": 0, \"path\": \"translation\"}}], \"samplers\": [{\"input\": 0, \"output\": "
          "0}]}]}",
          gltf_head, targets[i]);
      expect_error (path, text, strlen (text), B_IO_ERROR_INVALID, "not a regular file");
    }
  robust_remove_folder (folder);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/robust/limits/bvh/frames", test_bvh_frames);
  g_test_add_func ("/robust/limits/bvh/total-keys", test_bvh_total_keys);
  g_test_add_func ("/robust/limits/bvh/joints", test_bvh_joints);
  g_test_add_func ("/robust/limits/bvh/non-finite", test_bvh_non_finite);
  g_test_add_func ("/robust/limits/broome", test_broome_limits);
  g_test_add_func ("/robust/limits/json-values", test_json_values);
  g_test_add_func ("/robust/limits/broome-warnings", test_broome_warnings);
  g_test_add_func ("/robust/limits/gltf/sizes", test_gltf_sizes);
  g_test_add_func ("/robust/limits/gltf/nodes", test_gltf_nodes);
  g_test_add_func ("/robust/limits/gltf/clip-bones", test_gltf_clip_bones);
  g_test_add_func ("/robust/limits/gltf/shared-accessors", test_gltf_shared_accessors);
  g_test_add_func ("/robust/limits/gltf/same-names", test_gltf_same_names);
  g_test_add_func ("/robust/limits/glb/header", test_glb_header);
  g_test_add_func ("/robust/limits/gltf/special-buffers", test_gltf_special_buffers);
  return g_test_run ();
}
