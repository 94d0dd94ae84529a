/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH straight to glTF (b_bvh_convert_to_gltf): byte for byte the file that loading the BVH
 * and saving the document writes, for random hierarchies and motions, every container and
 * option the direct path takes; the cases it hands over to the document; the same errors. */
#include <glib/gstdio.h>
#include <math.h>
#include <string.h>

#include "bvh-private.h"
#include "bvh.h"

typedef struct
{
  char *dir;
  guint n_direct;   /* conversions the direct path wrote */
  guint n_fallback; /* conversions it handed over */
} Fixture;

static void
fixture_set_up (Fixture *f, gconstpointer data)
{
  GError *error = NULL;
  f->dir = g_dir_make_tmp ("test-bvh-gltf-XXXXXX", &error);
  g_assert_no_error (error);
  g_autofree char *a = g_build_filename (f->dir, "direct", NULL);
  g_autofree char *b = g_build_filename (f->dir, "doc", NULL);
  g_assert_cmpint (g_mkdir (a, 0700), ==, 0);
  g_assert_cmpint (g_mkdir (b, 0700), ==, 0);
}

/* Two levels: the fixture's folder and the two output folders in it. */
static void
remove_all (const char *dir)
{
  GDir *d = g_dir_open (dir, 0, NULL);
  const char *name;
  while (d != NULL && (name = g_dir_read_name (d)) != NULL)
    {
      g_autofree char *path = g_build_filename (dir, name, NULL);
      if (g_file_test (path, G_FILE_TEST_IS_DIR))
        remove_all (path);
      else
        g_unlink (path);
    }
  if (d != NULL)
    g_dir_close (d);
  g_rmdir (dir);
}

static void
fixture_tear_down (Fixture *f, gconstpointer data)
{
  remove_all (f->dir);
  g_free (f->dir);
}

static GBytes *
read_bytes (const char *path)
{
  char *data;
  gsize length;
  GError *error = NULL;
  g_file_get_contents (path, &data, &length, &error);
  g_assert_no_error (error);
  return g_bytes_new_take (data, length);
}

static gboolean
same_files (const char *a_path, const char *b_path, const char *what)
{
  g_autoptr (GBytes) a = read_bytes (a_path);
  g_autoptr (GBytes) b = read_bytes (b_path);
  if (g_bytes_equal (a, b))
    return TRUE;
  g_test_fail_printf ("%s: %s differs from the document path's (%zu and %zu bytes)", what, a_path,
                      g_bytes_get_size (a), g_bytes_get_size (b));
  return FALSE;
}

/* Both ways from the same text: the same bytes in the file (and the .bin beside a .gltf), or
 * the same error and no file. expect_direct: 1 the direct path must write it, 0 it must hand
 * it over, -1 either. FALSE after failing the test. */
static gboolean
same_both_ways (Fixture *f, const char *text, gsize length, const char *ext,
                const BExportOptions *options, int expect_direct, const char *what)
{
  g_autofree char *in = g_build_filename (f->dir, "clip.bvh", NULL);
  /* The same name in two folders: a .gltf names its .bin. */
  g_autofree char *direct_out = g_strdup_printf ("%s/direct/out.%s", f->dir, ext);
  g_autofree char *doc_out = g_strdup_printf ("%s/doc/out.%s", f->dir, ext);
  g_autofree char *direct_bin = g_strdup_printf ("%s/direct/out.bin", f->dir);
  g_autofree char *doc_bin = g_strdup_printf ("%s/doc/out.bin", f->dir);
  g_autoptr (GError) direct_error = NULL, doc_error = NULL;
  g_autoptr (BDocument) doc = NULL;
  gboolean used = FALSE, ok, doc_ok;

  const char *outputs[] = { direct_out, doc_out, direct_bin, doc_bin };
  for (guint i = 0; i < G_N_ELEMENTS (outputs); i++)
    g_unlink (outputs[i]);
  g_assert_true (g_file_set_contents (in, text, length, NULL));
  ok = b_bvh_convert_direct (in, text, length, direct_out, options, &used, &direct_error);
  g_assert_true (used || (!ok && direct_error == NULL));
  if (expect_direct >= 0 && used != (gboolean)expect_direct)
    {
      g_test_fail_printf ("%s: the direct path %s", what,
                          used ? "wrote it" : "handed it over, but should have written it");
      return FALSE;
    }
  used ? f->n_direct++ : f->n_fallback++;
  /* The public entry point, which falls back by itself, writes the same. */
  if (!used)
    ok = b_bvh_convert_to_gltf (in, direct_out, options, &direct_error);
  doc = b_io_load (in, &doc_error);
  doc_ok = doc != NULL && b_io_save (doc, doc_out, options, NULL, &doc_error);

  if (ok != doc_ok)
    {
      g_test_fail_printf ("%s: %s, the document path %s", what, ok ? "written" : "refused",
                          doc_ok ? "writes it" : doc_error->message);
      return FALSE;
    }
  if (!ok)
    {
      g_assert_nonnull (direct_error);
      g_assert_false (g_file_test (direct_out, G_FILE_TEST_EXISTS));
      if (g_strcmp0 (direct_error->message, doc_error->message) == 0)
        return TRUE;
      g_test_fail_printf ("%s: “%s”, the document path says “%s”", what, direct_error->message,
                          doc_error->message);
      return FALSE;
    }
  g_assert_no_error (direct_error);
  return same_files (direct_out, doc_out, what)
         && (!g_file_test (doc_bin, G_FILE_TEST_EXISTS) || same_files (direct_bin, doc_bin, what));
}

static const char *const channel_orders[]
    = { "Zrotation Xrotation Yrotation", "Xrotation Yrotation Zrotation",
        "Yrotation Zrotation Xrotation", "Zrotation Yrotation Xrotation" };

/* A random hierarchy (roots with 6 channels, some joints with positions, some without
 * channels, End Sites) and n_frames of motion: smooth steps of at most max_step degrees, and
 * with jumps a few of about 170 degrees (which glTF's LINEAR cannot play as BVH does). */
static char *
random_bvh (GRand *rand, guint n_joints, guint n_frames, double frame_time, double max_step,
            gboolean jumps)
{
  GString *s = g_string_new ("HIERARCHY\n");
  guint n_values = 0, depth = 0;
  for (guint i = 0; i < n_joints; i++)
    {
      gboolean root = i == 0;
      guint channels = root ? 6 : g_rand_int_range (rand, 0, 10) == 0 ? 0 : 3;
      if (!root && g_rand_int_range (rand, 0, 8) == 0)
        channels = 6;
      g_string_append_printf (
          s, "%*s%s j%u\n%*s{\n%*sOFFSET %.4f %.4f %.4f\n", 2 * depth, "", root ? "ROOT" : "JOINT",
          i, 2 * depth, "", 2 * depth + 2, "", g_rand_double_range (rand, -10, 10),
          g_rand_double_range (rand, -10, 10), g_rand_double_range (rand, -10, 10));
      const char *order = channel_orders[g_rand_int_range (rand, 0, 4)];
      if (channels == 6)
        g_string_append_printf (s, "%*sCHANNELS 6 Xposition Yposition Zposition %s\n",
                                2 * depth + 2, "", order);
      else if (channels == 3)
        g_string_append_printf (s, "%*sCHANNELS 3 %s\n", 2 * depth + 2, "", order);
      n_values += channels;
      depth++;
      /* Close some joints, ending a few with an End Site. */
      while (depth > 1 && g_rand_int_range (rand, 0, 3) == 0)
        {
          if (g_rand_boolean (rand))
            g_string_append_printf (s, "%*sEnd Site\n%*s{\n%*sOFFSET 0 1 0\n%*s}\n", 2 * depth, "",
                                    2 * depth, "", 2 * depth + 2, "", 2 * depth, "");
          depth--;
          g_string_append_printf (s, "%*s}\n", 2 * depth, "");
        }
    }
  while (depth-- > 0)
    g_string_append_printf (s, "%*s}\n", 2 * depth, "");
  g_string_append_printf (s, "MOTION\nFrames: %u\nFrame Time: %.9g\n", n_frames, frame_time);

  g_autofree double *v = g_new0 (double, MAX (n_values, 1));
  for (guint k = 0; k < n_values; k++)
    v[k] = g_rand_double_range (rand, -180, 180);
  for (guint f = 0; f < n_frames; f++)
    {
      for (guint k = 0; k < n_values; k++)
        {
          v[k] += g_rand_double_range (rand, -max_step, max_step);
          if (jumps && g_rand_int_range (rand, 0, 200) == 0)
            v[k] += 170;
          g_string_append_printf (s, k ? " %.4f" : "%.4f", v[k]);
        }
      g_string_append_c (s, '\n');
    }
  return g_string_free (s, FALSE);
}

static void
test_random (Fixture *f, gconstpointer data)
{
  guint32 seed = g_test_rand_int ();
  g_test_message ("seed %u", seed);
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);
  static const char *const exts[] = { "glb", "gltf" };

  for (guint round = 0; round < 60; round++)
    {
      BExportOptions options;
      b_export_options_init (&options);
      guint n_joints = g_rand_int_range (rand, 1, 25);
      guint n_frames = g_rand_int_range (rand, 2, 120);
      gboolean jumps = round % 4 == 3;
      double frame_time = round % 7 == 0 ? 1.0 / 120 : g_rand_double_range (rand, 0.001, 0.2);
      g_autofree char *text = random_bvh (rand, n_joints, n_frames, frame_time, 20, jumps);
      const char *ext = exts[round % 2];
      if (round % 3 == 1)
        options.scale = g_rand_double_range (rand, 0.001, 100);
      options.gltf_skin = round % 5 == 2;
      options.gltf_separate_bin = round % 4 == 1;
      g_autofree char *what = g_strdup_printf ("seed %u round %u", seed, round);
      /* Jumps are random: the direct path may or may not meet one. */
      if (!same_both_ways (f, text, strlen (text), ext, &options, jumps ? -1 : 1, what))
        return;
    }
  g_test_message ("%u written directly, %u handed over", f->n_direct, f->n_fallback);
  g_assert_cmpuint (f->n_direct, >=, 45);
}

/* A conversion the document path refuses: the direct path hands it over, and the error is
 * the same either way, with no file written. */
static void
same_error (Fixture *f, const char *text, const char *what)
{
  g_autofree char *in = g_build_filename (f->dir, "refused.bvh", NULL);
  g_autofree char *out = g_build_filename (f->dir, "refused.glb", NULL);
  g_autoptr (GError) direct_error = NULL, doc_error = NULL;
  BExportOptions options;
  gboolean used = TRUE;

  b_export_options_init (&options);
  g_assert_true (g_file_set_contents (in, text, -1, NULL));
  g_assert_false (b_bvh_convert_direct (in, text, strlen (text), out, &options, &used, NULL));
  g_assert_false (used);
  g_assert_false (b_bvh_convert_to_gltf (in, out, &options, &direct_error));
  g_autoptr (BDocument) doc = b_io_load (in, NULL);
  g_assert_nonnull (doc);
  g_assert_false (b_io_save (doc, out, &options, NULL, &doc_error));
  g_assert_nonnull (direct_error);
  g_test_message ("%s: %s", what, doc_error->message);
  g_assert_cmpstr (direct_error->message, ==, doc_error->message);
  g_assert_false (g_file_test (out, G_FILE_TEST_EXISTS));
}

/* What the direct path hands over: one frame (the writer pads the channel to the clip's
 * length), no channels (a placeholder channel), a near half turn between frames, a position
 * float32 cannot hold, and options that change the clip. Each still matches the document. */
static void
test_handed_over (Fixture *f, gconstpointer data)
{
  static const char head[] = "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n"
                             " CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
                             "Yrotation\n}\nMOTION\n";
  BExportOptions options;
  b_export_options_init (&options);

  g_autofree char *one = g_strconcat (head, "Frames: 1\nFrame Time: 0.04\n0 1 2 3 4 5\n", NULL);
  g_autofree char *turn = g_strconcat (head, "Frames: 3\nFrame Time: 0.04\n0 1 2 0 0 0\n",
                                       "0 1 2 0 0 170\n0 1 2 0 0 175\n", NULL);
  g_autofree char *far
      = g_strconcat (head, "Frames: 2\nFrame Time: 0.04\n0 1 2 0 0 0\n", "1e39 1 2 0 0 0\n", NULL);
  static const char none[] = "HIERARCHY\nROOT a\n{\n OFFSET 0 1 0\n}\nMOTION\nFrames: 2\n"
                             "Frame Time: 0.1\n\n\n";
  g_autofree char *plain = g_strconcat (head, "Frames: 3\nFrame Time: 0.04\n0 1 2 0 0 0\n",
                                        "0 1 2 0 0 10\n0 1 2 0 0 20\n", NULL);

  same_both_ways (f, one, strlen (one), "glb", &options, 0, "one frame");
  same_both_ways (f, none, strlen (none), "glb", &options, 0, "no channels");
  same_both_ways (f, turn, strlen (turn), "glb", &options, 0, "a 170 degree step");
  same_both_ways (f, plain, strlen (plain), "glb", &options, 1, "the same file without it");
  options.fps = 10;
  same_both_ways (f, plain, strlen (plain), "glb", &options, 0, "--export-fps");
  options.fps = 0;
  options.reduce_angle = 0.01;
  same_both_ways (f, plain, strlen (plain), "gltf", &options, 0, "--reduce");
  options.reduce_angle = 0;
  options.clip = "clip";
  same_both_ways (f, plain, strlen (plain), "glb", &options, 0, "--clip");
  options.clip = NULL;
  same_error (f, far, "a position beyond float32");
}

/* Frame times float32 rounds to the same time (denormals): the writer nudges them apart, and
 * so must the direct path; times beyond float32, which the writer refuses. */
static void
test_frame_times (Fixture *f, gconstpointer data)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (7);
  BExportOptions options;
  b_export_options_init (&options);
  g_autofree char *tiny = random_bvh (rand, 3, 50, 1e-45, 1, FALSE);
  same_both_ways (f, tiny, strlen (tiny), "glb", &options, 1, "frame time 1e-45 s");
  g_autofree char *slow = random_bvh (rand, 3, 50, 1e7, 1, FALSE);
  same_both_ways (f, slow, strlen (slow), "glb", &options, 1, "frame time 1e7 s");
  g_autofree char *endless = random_bvh (rand, 3, 50, 1e38, 1, FALSE);
  same_error (f, endless, "frame time 1e38 s");
}

/* The fuzzers' BVH inputs (odd grammar, huge and tiny numbers, limits): the same file or the
 * same error either way. */
static void
test_fuzz_corpus (Fixture *f, gconstpointer data)
{
  static const char *const corpora[] = { "bvh", "bvh-roundtrip" };
  BExportOptions options;
  guint n = 0;

  b_export_options_init (&options);
  for (guint c = 0; c < G_N_ELEMENTS (corpora); c++)
    {
      g_autofree char *dir
          = g_test_build_filename (G_TEST_DIST, "fuzz", "corpus", corpora[c], NULL);
      g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
      const char *name;
      g_assert_nonnull (d);
      while ((name = g_dir_read_name (d)) != NULL)
        {
          g_autofree char *path = g_build_filename (dir, name, NULL);
          g_autoptr (GBytes) text = read_bytes (path);
          g_autofree char *what = g_strdup_printf ("%s/%s", corpora[c], name);
          if (!same_both_ways (f, g_bytes_get_data (text, NULL), g_bytes_get_size (text),
                               n % 2 ? "gltf" : "glb", &options, -1, what))
            return;
          n++;
        }
    }
  g_test_message ("%u inputs: %u written directly, %u handed over", n, f->n_direct, f->n_fallback);
  g_assert_cmpuint (f->n_direct, >, 0);
}

/* A file of some 10 MB converted from its mapping, which gives back the pages it has read:
 * the same bytes as the document path, and with a bad value in the last frame the same
 * located error (its line counted from the start again). */
static void
test_large_mapped (Fixture *f, gconstpointer data)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (11);
  g_autofree char *text = random_bvh (rand, 60, 6500, 1.0 / 120, 2, FALSE);
  g_autofree char *in = g_build_filename (f->dir, "large.bvh", NULL);
  g_autofree char *direct_out = g_build_filename (f->dir, "direct", "large.glb", NULL);
  g_autofree char *doc_out = g_build_filename (f->dir, "doc", "large.glb", NULL);
  g_autoptr (GError) error = NULL;
  gsize length = strlen (text);

  g_assert_cmpuint (length, >, 8 << 20);
  g_assert_true (g_file_set_contents (in, text, length, NULL));
  g_assert_true (b_bvh_convert_to_gltf (in, direct_out, NULL, &error));
  g_assert_no_error (error);
  g_autoptr (BDocument) doc = b_io_load (in, &error);
  g_assert_no_error (error);
  g_assert_true (b_io_save (doc, doc_out, NULL, NULL, &error));
  g_assert_no_error (error);
  same_files (direct_out, doc_out, "a 10 MB file");

  /* The last value of the last frame made unreadable. */
  char *last = text + length - 2;
  while (last > text && *last != ' ')
    last--;
  last[1] = 'x';
  g_assert_true (g_file_set_contents (in, text, length, NULL));
  g_autoptr (GError) direct_error = NULL, doc_error = NULL;
  g_assert_false (b_bvh_convert_to_gltf (in, direct_out, NULL, &direct_error));
  g_assert_null (b_io_load (in, &doc_error));
  g_assert_nonnull (direct_error);
  g_test_message ("%s", direct_error->message);
  g_assert_cmpstr (direct_error->message, ==, doc_error->message);
}

/* Every malformed file of the corpus: the same message as loading it. */
static void
test_errors (Fixture *f, gconstpointer data)
{
  g_autofree char *dir = g_test_build_filename (G_TEST_DIST, "io", "data", "bvh-bad", NULL);
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  g_autofree char *out = g_build_filename (f->dir, "bad.glb", NULL);
  const char *name;
  guint n = 0;

  g_assert_nonnull (d);
  while ((name = g_dir_read_name (d)) != NULL)
    {
      if (!g_str_has_suffix (name, ".bvh"))
        continue;
      g_autofree char *path = g_build_filename (dir, name, NULL);
      g_autoptr (GError) load_error = NULL, convert_error = NULL;
      g_autoptr (BDocument) doc = b_io_load (path, &load_error);
      if (doc != NULL)
        continue;
      g_assert_false (b_bvh_convert_to_gltf (path, out, NULL, &convert_error));
      g_assert_nonnull (convert_error);
      g_assert_cmpstr (convert_error->message, ==, load_error->message);
      g_assert_false (g_file_test (out, G_FILE_TEST_EXISTS));
      n++;
    }
  g_assert_cmpuint (n, >, 10);
  /* A missing file, and a folder, as b_io_load says. */
  g_autofree char *missing = g_build_filename (f->dir, "missing.bvh", NULL);
  g_autoptr (GError) a = NULL, b = NULL;
  g_assert_false (b_bvh_convert_to_gltf (missing, out, NULL, &a));
  g_assert_null (b_io_load (missing, &b));
  g_assert_cmpstr (a->message, ==, b->message);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add ("/io/bvh-gltf/random", Fixture, NULL, fixture_set_up, test_random, fixture_tear_down);
  g_test_add ("/io/bvh-gltf/handed-over", Fixture, NULL, fixture_set_up, test_handed_over,
              fixture_tear_down);
  g_test_add ("/io/bvh-gltf/frame-times", Fixture, NULL, fixture_set_up, test_frame_times,
              fixture_tear_down);
  g_test_add ("/io/bvh-gltf/fuzz-corpus", Fixture, NULL, fixture_set_up, test_fuzz_corpus,
              fixture_tear_down);
  g_test_add ("/io/bvh-gltf/large-mapped", Fixture, NULL, fixture_set_up, test_large_mapped,
              fixture_tear_down);
  g_test_add ("/io/bvh-gltf/errors", Fixture, NULL, fixture_set_up, test_errors, fixture_tear_down);
  return g_test_run ();
}
