/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH import: every shared file against the independent reference evaluator, the grammar's
 * variants (CRLF, tabs, blank lines, case, several roots, 6-channel joints, 0 and 1 frames),
 * the number scanner, and the malformed corpus with its located errors. */
#include <math.h>
#include <string.h>

#include "bvh-check.h"
#include "bvh-scan.h"

static void
test_shared_files (void)
{
  g_autoptr (GPtrArray) files = bvh_check_shared_files ();
  for (guint i = 0; i < files->len; i++)
    {
      const char *path = g_ptr_array_index (files, i);
      gsize length;
      g_autofree char *text = bvh_check_read (path, &length);
      g_autoptr (BDocument) doc = bvh_check_import (path, text, length);
      g_test_message ("%s: %u bones, %u keys", path, b_skeleton_n_bones (doc->skeleton),
                      b_clip_n_keys (b_document_clip (doc, 0)));
      g_autofree char *base = g_path_get_basename (path);
      *strrchr (base, '.') = '\0';
      g_assert_cmpstr (b_document_clip (doc, 0)->name, ==, base);
      if (!bvh_check_against_reference (doc, text, 1e-9))
        return;
    }
}

/* A small file with what the shared ones lack: a second root, a 6-channel joint that lists
 * its positions last, a position-only joint, a joint without CHANNELS, three orders. */
static const char base_text[] = "HIERARCHY\n"
                                "ROOT Hips\n"
                                "{\n"
                                "  OFFSET 1 2 3\n"
                                "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
                                "Yrotation\n"
                                "  JOINT Chest\n"
                                "  {\n"
                                "    OFFSET 0 5.5 0\n"
                                "    CHANNELS 6 Xrotation Yrotation Zrotation Xposition Yposition "
                                "Zposition\n"
                                "    JOINT Neck\n"
                                "    {\n"
                                "      OFFSET 0 3 0.25\n"
                                "      CHANNELS 3 Yrotation Zrotation Xrotation\n"
                                "      End Site\n"
                                "      {\n"
                                "        OFFSET 0 1 0\n"
                                "      }\n"
                                "    }\n"
                                "  }\n"
                                "  JOINT Leg\n"
                                "  {\n"
                                "    OFFSET 1 -1 0\n"
                                "    CHANNELS 3 Zposition Xposition Yposition\n"
                                "    End Site\n"
                                "    {\n"
                                "      OFFSET 0 -4 0\n"
                                "    }\n"
                                "  }\n"
                                "  JOINT Tail\n"
                                "  {\n"
                                "    OFFSET 0 0 -1\n"
                                "    End Site\n"
                                "    {\n"
                                "      OFFSET 0 0 -2\n"
                                "    }\n"
                                "  }\n"
                                "}\n"
                                "ROOT Prop\n"
                                "{\n"
                                "  OFFSET 10 0 0\n"
                                "  CHANNELS 3 Zrotation Yrotation Xrotation\n"
                                "  End Site\n"
                                "  {\n"
                                "    OFFSET 1 0 0\n"
                                "  }\n"
                                "}\n"
                                "MOTION\n"
                                "Frames: 4\n"
                                "Frame Time: .04\n"
                                "0.5 0 -1 10 20 30 5 -15 25 0.1 0.2 0.3 40 -50 60 1 2 3 179 0 0\n"
                                "0.6 0.1 -1 12 89.5 30 5 -15 25 0.1 0.2 0.3 40 -50 60 1 2 3 -179 "
                                "0 0\n"
                                "0.7 0.2 -1 14 90 30 5 -90 25 0.1 0.2 0.3 40 -50 60 1 2 3 -170 "
                                "1e1 -2.5E-1\n"
                                "0.8 0.3 -1 16 91 30 5 -91 25 0.1 0.2 0.3 40 -50 60 1 2 3 -160 "
                                "0.123456789012345678 -0\n";

static char *
replace (const char *text, const char *from, const char *to)
{
  g_auto (GStrv) parts = g_strsplit (text, from, -1);
  return g_strjoinv (to, parts);
}

static void
test_variants (void)
{
  g_autoptr (BDocument) base = bvh_check_import ("base.bvh", base_text, strlen (base_text));
  if (!bvh_check_against_reference (base, base_text, 1e-9))
    return;
  g_assert_cmpuint (b_skeleton_n_bones (base->skeleton), ==, 10);
  g_assert_cmpstr (b_skeleton_bone (base->skeleton, 8)->name, ==, "Prop");
  g_assert_cmpint (b_skeleton_bone (base->skeleton, 8)->parent, ==, -1);
  g_assert_cmpstr (b_euler_order_name (b_skeleton_bone (base->skeleton, 0)->order), ==, "YXZ");
  g_assert_cmpstr (b_euler_order_name (b_skeleton_bone (base->skeleton, 1)->order), ==, "ZYX");
  g_assert_cmpstr (b_euler_order_name (b_skeleton_bone (base->skeleton, 2)->order), ==, "XZY");
  /* The position-only Leg: a translation track, no rotation track. */
  const BClip *clip = b_document_clip (base, 0);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 4, B_TRACK_TRANSLATION)), ==, 4);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 4, B_TRACK_ROTATION)), ==, 0);
  BVec3 leg = b_track_key (b_clip_track (clip, 4, B_TRACK_TRANSLATION), 0)->value.v;
  g_assert_cmpfloat (leg.x, ==, 1 + 2.0);
  g_assert_cmpfloat (leg.y, ==, -1 + 3.0);
  g_assert_cmpfloat (leg.z, ==, 0 + 1.0);

  struct
  {
    const char *what;
    char *text;
  } variants[] = {
    { "CRLF", replace (base_text, "\n", "\r\n") },
    { "tabs", replace (base_text, " ", "\t") },
    { "blank lines", replace (base_text, "\n", "\n\n \t\r\n") },
    { "case", replace (base_text, "End Site", "end site") },
    { "upper channels", replace (base_text, "rotation", "ROTATION") },
    { "mixed keywords", replace (base_text, "OFFSET", "Offset") },
    { "byte order mark", g_strconcat ("\xEF\xBB\xBF", base_text, NULL) },
    { "no final newline", g_strndup (base_text, strlen (base_text) - 1) },
    { "mixed line ends", replace (base_text, "}\n", "}\r\n") },
    { "braces on the name line", replace (base_text, "\n  {", " {") },
  };
  for (guint i = 0; i < G_N_ELEMENTS (variants); i++)
    {
      g_test_message ("variant: %s", variants[i].what);
      g_autoptr (BDocument) doc
          = bvh_check_import ("base.bvh", variants[i].text, strlen (variants[i].text));
      if (!b_document_equal (base, doc))
        g_test_fail_printf ("variant “%s” imports differently", variants[i].what);
      else if (!bvh_check_against_reference (doc, variants[i].text, 1e-9))
        g_test_message ("(in variant “%s”)", variants[i].what);
      g_free (variants[i].text);
    }
}

static void
test_frame_counts (void)
{
  g_autofree char *head = g_strndup (base_text, strstr (base_text, "Frames:") - base_text);
  struct
  {
    const char *motion;
    guint frames;
    double duration, key_rate;
  } cases[] = {
    { "Frames: 0\nFrame Time: 0.04\n", 0, 0.04, 25 },
    { "Frames: 0\nFrame Time: 0\n", 0, 1.0 / 30, 30 },
    { "Frames: 1\nFrame Time: 0.5\n1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21\n", 1, 0.5,
      2 },
    { "Frames: 1\nFrame Time: 0\n1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21", 1,
      1.0 / 30, 30 },
    { "Frames:\t2\nFrame Time:\t0.25\n\n0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n\n"
      "1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1\n\n",
      2, 0.25, 4 },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_autofree char *text = g_strconcat (head, cases[i].motion, NULL);
      g_autoptr (BDocument) doc = bvh_check_import ("frames.bvh", text, strlen (text));
      const BClip *clip = b_document_clip (doc, 0);
      g_assert_cmpfloat_with_epsilon (clip->duration, cases[i].duration, 1e-15);
      g_assert_cmpfloat_with_epsilon (clip->key_rate, cases[i].key_rate, 1e-12);
      g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 0, B_TRACK_ROTATION)), ==,
                        cases[i].frames);
      g_assert_cmpuint (b_clip_n_keys (clip), ==, cases[i].frames * 7);
      if (!bvh_check_against_reference (doc, text, 1e-9))
        return;
    }
}

static void
test_names (void)
{
  static const char text[] = "HIERARCHY\n"
                             "ROOT Hand\n"
                             "{\n"
                             "\tOFFSET 0 0 0\n"
                             "\tJOINT Left  Index  Finger \t\n"
                             "\t{\n"
                             "\t\tOFFSET 1 0 0\n"
                             "\t\tEnd Site\n"
                             "\t\t{\n"
                             "\t\t\tOFFSET 1 0 0\n"
                             "\t\t}\n"
                             "\t\tEnd Site\n"
                             "\t\t{\n"
                             "\t\t\tOFFSET 0 1 0\n"
                             "\t\t}\n"
                             "\t}\n"
                             "\tJOINT Hand\n"
                             "\t{\n"
                             "\t\tOFFSET 0 1 0\n"
                             "\t}\n"
                             "\tJOINT Hand_end\n"
                             "\t{\n"
                             "\t\tOFFSET 0 2 0\n"
                             "\t}\n"
                             "\tEnd Site\n"
                             "\t{\n"
                             "\t\tOFFSET 0 3 0\n"
                             "\t}\n"
                             "}\n"
                             "MOTION\nFrames: 0\nFrame Time: 1\n";
  g_autoptr (BDocument) doc = bvh_check_import ("names.bvh", text, strlen (text));
  static const char *const expected[] = {
    "Hand",
    "Left  Index  Finger",
    "Left  Index  Finger_end",
    "Left  Index  Finger_end_2",
    "Hand_2",
    "Hand_end",
    "Hand_end_2",
  };
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, G_N_ELEMENTS (expected));
  for (guint i = 0; i < G_N_ELEMENTS (expected); i++)
    g_assert_cmpstr (b_skeleton_bone (doc->skeleton, i)->name, ==, expected[i]);
  g_assert_cmpint (b_skeleton_bone (doc->skeleton, 6)->parent, ==, 0);
  g_assert_cmpfloat (b_skeleton_bone (doc->skeleton, 6)->rest_translation.y, ==, 3);
}

/* The in-place scanner gives the correctly rounded double, as g_ascii_strtod does. */
static void
test_numbers (void)
{
  static const char *const fixed[] = {
    "0",
    "-0",
    "+3",
    "1.",
    ".5",
    "-.5",
    "1e5",
    "1E-5",
    "-2.5e+3",
    "0.0083333",
    ".03333",
    "123456789012345",
    "1234567890123456789012",
    "0.1234567890123456789",
    "1e-320",
    "9e22",
    "1e23",
    "4.9406564584124654e-324",
    "179.99999999999999",
    "00000.000010",
  };
  for (guint i = 0; i < G_N_ELEMENTS (fixed); i++)
    {
      const char *s = fixed[i], *end = s + strlen (s);
      double v = -1;
      g_assert_true (b_bvh_parse_number (s, end, &v) == end);
      double w = g_ascii_strtod (s, NULL);
      if (memcmp (&v, &w, sizeof v) != 0)
        g_test_fail_printf ("%s read as %.17g, strtod says %.17g", s, v, w);
    }
  static const char *const not_numbers[] = { "", "-", ".", "+.", "e5", "1e", "1e+", "nan" };
  for (guint i = 0; i < G_N_ELEMENTS (not_numbers); i++)
    {
      double v;
      const char *s = not_numbers[i];
      g_assert_null (b_bvh_parse_number (s, s + strlen (s), &v));
    }

  guint32 seed = g_test_rand_int ();
  g_test_message ("seed %u", seed);
  GRand *rand = g_rand_new_with_seed (seed);
  for (guint i = 0; i < 200000; i++)
    {
      double x = g_rand_double_range (rand, -400, 400) * pow (10, g_rand_int_range (rand, -8, 8));
      char text[64];
      g_snprintf (text, sizeof text, "%.*f", g_rand_int_range (rand, 0, 9), x);
      if (g_rand_boolean (rand))
        g_snprintf (text, sizeof text, "%.*g", g_rand_int_range (rand, 1, 18), x);
      double v, w = g_ascii_strtod (text, NULL);
      const char *end = text + strlen (text);
      if (b_bvh_parse_number (text, end, &v) != end || memcmp (&v, &w, sizeof v) != 0)
        {
          g_test_fail_printf ("seed %u: %s read as %.17g, strtod says %.17g", seed, text, v, w);
          break;
        }
    }
  g_rand_free (rand);
}

/* Two million numbers against strtod, bit for bit: mocap-style fixed decimals, and random
 * digit strings of 1 to 22 significant digits with exponents to +-30, which cross the fast
 * path's limits (15 digits, powers of ten to 22) both ways. */
static void
test_numbers_bulk (void)
{
  guint32 seed = g_test_rand_int ();
  g_test_message ("seed %u", seed);
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);
  char text[96];

  for (guint i = 0; i < 2000000; i++)
    {
      if (i % 2 == 0)
        g_snprintf (text, sizeof text, "%.*f", g_rand_int_range (rand, 0, 8),
                    g_rand_double_range (rand, -1000, 1000));
      else
        {
          guint n = 0, digits = g_rand_int_range (rand, 1, 23);
          int point = g_rand_int_range (rand, -1, digits + 1);
          if (g_rand_boolean (rand))
            text[n++] = g_rand_boolean (rand) ? '-' : '+';
          for (guint d = 0; d < digits; d++)
            {
              if ((int) d == point)
                text[n++] = '.';
              text[n++] = (char) ('0' + g_rand_int_range (rand, 0, 10));
            }
          if (g_rand_int_range (rand, 0, 3) == 0)
            n += g_snprintf (text + n, sizeof text - n, "e%d", g_rand_int_range (rand, -30, 31));
          text[n] = '\0';
        }
      const char *end = text + strlen (text);
      double v, w = g_ascii_strtod (text, NULL);
      if (b_bvh_parse_number (text, end, &v) != end || memcmp (&v, &w, sizeof v) != 0)
        {
          g_test_fail_printf ("seed %u: %s read as %.17g, strtod says %.17g", seed, text, v, w);
          return;
        }
    }
}

static void
test_locate (void)
{
  static const char text[] = "\xEF\xBB\xBF"
                             "ab\r\n\t\xC3\xA9\xE2\x82\xACx\nlast";
  BBvhScan scan = { "t.bvh", text, text, text + strlen (text), NULL };
  struct
  {
    gsize offset;
    guint line, column;
  } cases[] = {
    { 3, 1, 1 },                /* after the BOM */
    { 4, 1, 2 },                /* b */
    { 6, 1, 4 },                /* the LF after CR: the CR is a character */
    { 7, 2, 1 },                /* the tab */
    { 8, 2, 2 },                /* é, two bytes */
    { 10, 2, 3 },               /* €, three bytes */
    { 13, 2, 4 },               /* x */
    { 15, 3, 1 }, { 19, 3, 5 }, /* the end */
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      guint line, column;
      b_bvh_locate (&scan, text + cases[i].offset, &line, &column);
      g_assert_cmpuint (line, ==, cases[i].line);
      g_assert_cmpuint (column, ==, cases[i].column);
    }
}

static BIoError
code_from_name (const char *name)
{
  if (strcmp (name, "parse") == 0)
    return B_IO_ERROR_PARSE;
  if (strcmp (name, "invalid") == 0)
    return B_IO_ERROR_INVALID;
  if (strcmp (name, "limit") == 0)
    return B_IO_ERROR_LIMIT;
  g_assert_not_reached ();
}

static void
test_malformed_corpus (void)
{
  g_autofree char *dir = g_test_build_filename (G_TEST_DIST, "io", "data", "bvh-bad", NULL);
  g_autofree char *manifest_path = g_build_filename (dir, "MANIFEST", NULL);
  gsize length;
  g_autofree char *manifest = bvh_check_read (manifest_path, &length);
  g_auto (GStrv) lines = g_strsplit (manifest, "\n", -1);
  g_autoptr (GHashTable) listed = g_hash_table_new_full (g_str_hash, g_str_equal, g_free, NULL);
  for (guint i = 0; lines[i]; i++)
    {
      if (lines[i][0] == '#' || lines[i][0] == '\0')
        continue;
      g_auto (GStrv) f = g_strsplit (lines[i], "\t", 4);
      g_assert_cmpuint (g_strv_length (f), ==, 4);
      g_hash_table_add (listed, g_strdup (f[0]));
      g_autofree char *path = g_build_filename (dir, f[0], NULL);
      g_autofree char *text = bvh_check_read (path, &length);
      g_autoptr (GError) error = NULL;
      g_autoptr (BDocument) doc = b_bvh_load_data (path, text, length, &error);
      g_assert_null (doc);
      g_autofree char *expected = g_strdup_printf ("%s:%s: %s", path, f[1], f[3]);
      if (error == NULL)
        g_test_fail_printf ("%s: no error", f[0]);
      else if (!g_error_matches (error, B_IO_ERROR, code_from_name (f[2]))
               || strcmp (error->message, expected) != 0)
        g_test_fail_printf ("%s: got “%s” (code %d), expected “%s” (%s)", f[0], error->message,
                            error->code, expected, f[2]);
    }
  g_assert_cmpuint (g_hash_table_size (listed), >=, 20);
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  g_assert_nonnull (d);
  guint n_files = 0;
  const char *name;
  while ((name = g_dir_read_name (d)))
    if (g_str_has_suffix (name, ".bvh"))
      {
        n_files++;
        if (!g_hash_table_contains (listed, name))
          g_test_fail_printf ("%s is not in the MANIFEST", name);
      }
  g_assert_cmpuint (n_files, ==, g_hash_table_size (listed));
}

/* One bone more than B_IO_MAX_BONES: the error points at the keyword that breaks it. */
static void
test_bone_limit (void)
{
  GString *text = g_string_new ("HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n");
  guint line = 5, limit_line = 0;
  for (guint i = 1; i <= B_IO_MAX_BONES; i++, line++)
    {
      if (i == B_IO_MAX_BONES)
        limit_line = line;
      g_string_append (text, "  End Site { OFFSET 0 0 1 }\n");
    }
  g_string_append (text, "}\nMOTION\nFrames: 0\nFrame Time: 1\n");
  g_autoptr (GError) error = NULL;
  g_assert_null (b_bvh_load_data ("many.bvh", text->str, text->len, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT);
  g_autofree char *prefix = g_strdup_printf ("many.bvh:%u:3: ", limit_line);
  g_assert_true (g_str_has_prefix (error->message, prefix));
  g_string_free (text, TRUE);

  /* At the limit it loads. */
  text = g_string_new ("HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n");
  for (guint i = 1; i < B_IO_MAX_BONES; i++)
    g_string_append (text, "End Site{OFFSET 0 0 1}\n");
  g_string_append (text, "}\nMOTION\nFrames: 0\nFrame Time: 1\n");
  g_autoptr (BDocument) doc = bvh_check_import ("many.bvh", text->str, text->len);
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, B_IO_MAX_BONES);
  g_string_free (text, TRUE);
}

/* A Frames: count the data cannot hold is refused without reserving for it. */
static void
test_large_frame_count (void)
{
  g_autofree char *head = g_strndup (base_text, strstr (base_text, "Frames:") - base_text);
  g_autofree char *text
      = g_strconcat (head, "Frames: 1999999\nFrame Time: 0.01\n",
                     "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21\n", NULL);
  g_autoptr (GError) error = NULL;
  g_assert_null (b_bvh_load_data ("big.bvh", text, strlen (text), &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_INVALID);
  g_assert_nonnull (strstr (error->message, "data ends after 1 frame"));
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/io/bvh/import/shared-files", test_shared_files);
  g_test_add_func ("/io/bvh/import/variants", test_variants);
  g_test_add_func ("/io/bvh/import/frame-counts", test_frame_counts);
  g_test_add_func ("/io/bvh/import/names", test_names);
  g_test_add_func ("/io/bvh/import/numbers", test_numbers);
  g_test_add_func ("/io/bvh/import/numbers-bulk", test_numbers_bulk);
  g_test_add_func ("/io/bvh/import/locate", test_locate);
  g_test_add_func ("/io/bvh/errors/corpus", test_malformed_corpus);
  g_test_add_func ("/io/bvh/errors/bone-limit", test_bone_limit);
  g_test_add_func ("/io/bvh/errors/large-frame-count", test_large_frame_count);
  return g_test_run ();
}
