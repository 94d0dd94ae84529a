/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the broome command line, run as a program without a display: --info and
 * --print-pose parsed back and checked against direct sampling, conversion, and exit status 1
 * with a one-line located error for every kind of bad input, the malformed corpus included. */
#include <cjson/cJSON.h>
#include <glib/gstdio.h>
#include <string.h>

#include "broome-file.h"
#include "demo.h"
#include "reduce.h"
#include "sample.h"

typedef struct
{
  int status;
  char *out;
  char *err;
} Run;

static void
run_clear (Run *r)
{
  g_free (r->out);
  g_free (r->err);
}

G_DEFINE_AUTO_CLEANUP_CLEAR_FUNC (Run, run_clear)

/* Runs broome with the arguments (NULL-terminated), with no display in the environment. */
static void
run_broome (Run *r, const char *first, ...)
{
  g_autofree char *program = g_test_build_filename (G_TEST_BUILT, "..", "src", "ui", "broome",
                                                    NULL);
  g_autoptr (GPtrArray) argv = g_ptr_array_new ();
  g_auto (GStrv) envp = g_get_environ ();
  g_autoptr (GError) error = NULL;
  va_list args;

  g_ptr_array_add (argv, program);
  va_start (args, first);
  for (const char *a = first; a != NULL; a = va_arg (args, const char *))
    g_ptr_array_add (argv, (gpointer) a);
  va_end (args);
  g_ptr_array_add (argv, NULL);
  envp = g_environ_unsetenv (envp, "DISPLAY");
  envp = g_environ_unsetenv (envp, "WAYLAND_DISPLAY");
  envp = g_environ_setenv (envp, "LC_ALL", "C.UTF-8", TRUE);

  run_clear (r);
  memset (r, 0, sizeof *r);
  g_spawn_sync (NULL, (char **) argv->pdata, envp, G_SPAWN_DEFAULT, NULL, NULL, &r->out, &r->err,
                &r->status, &error);
  g_assert_no_error (error);
  g_assert_true (WIFEXITED (r->status)); /* never a crash */
  r->status = WEXITSTATUS (r->status);
}

static BDocument *
demo (void)
{
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_demo_load (&error);
  g_assert_no_error (error);
  return doc;
}

static void
assert_failed_one_line (const Run *r, const char *fragment)
{
  if (r->status != 1 || strstr (r->err, fragment) == NULL)
    g_error ("expected exit 1 and \"%s\", got %d and stderr \"%s\"", fragment, r->status,
             r->err);
  /* Exactly one line. */
  g_assert_true (g_str_has_suffix (r->err, "\n"));
  g_assert_true (strchr (r->err, '\n') == r->err + strlen (r->err) - 1);
  g_assert_cmpstr (r->out, ==, "");
}

static void
assert_bits (double got, double expected)
{
  if (memcmp (&got, &expected, sizeof got) != 0)
    g_error ("printed %.17g, sampled %.17g", got, expected);
}

static void
assert_numbers (const cJSON *array, const double *expected, guint n)
{
  g_assert_true (cJSON_IsArray (array));
  g_assert_cmpint (cJSON_GetArraySize (array), ==, (int) n);
  for (guint i = 0; i < n; i++)
    assert_bits (cJSON_GetArrayItem (array, (int) i)->valuedouble, expected[i]);
}

static const char *
parent_name (const BSkeleton *s, guint b)
{
  int p = b_skeleton_bone (s, b)->parent;
  return p < 0 ? NULL : b_skeleton_bone (s, (guint) p)->name;
}

static void
assert_parent (const cJSON *item, const char *expected)
{
  const cJSON *parent = cJSON_GetObjectItemCaseSensitive (item, "parent");
  if (expected == NULL)
    g_assert_true (cJSON_IsNull (parent));
  else
    g_assert_cmpstr (cJSON_GetStringValue (parent), ==, expected);
}

/* One pose object against b_sample_clip at the same time, bit for bit. */
static void
assert_pose (const cJSON *pose, const BDocument *doc, const BClip *clip, double t)
{
  guint n = b_skeleton_n_bones (doc->skeleton);
  g_autoptr (BPose) p = b_pose_new (n);
  const cJSON *bones = cJSON_GetObjectItemCaseSensitive (pose, "bones");

  assert_bits (cJSON_GetObjectItemCaseSensitive (pose, "time")->valuedouble, t);
  b_sample_clip (doc->skeleton, clip, b_clip_map_time (clip, t), -1, NULL, p);
  g_assert_cmpint (cJSON_GetArraySize (bones), ==, (int) n);
  for (guint b = 0; b < n; b++)
    {
      const cJSON *item = cJSON_GetArrayItem (bones, (int) b);
      BQuat r = p->local[b].rotation, wr = b_pose_world_rotation (p, b);
      BVec3 tr = p->local[b].translation, wp = b_pose_world_position (p, b);
      double rot[4] = { r.x, r.y, r.z, r.w }, wrot[4] = { wr.x, wr.y, wr.z, wr.w };
      double tra[3] = { tr.x, tr.y, tr.z }, wpos[3] = { wp.x, wp.y, wp.z };

      g_assert_cmpstr (cJSON_GetStringValue (cJSON_GetObjectItemCaseSensitive (item, "name")),
                       ==, b_skeleton_bone (doc->skeleton, b)->name);
      assert_parent (item, parent_name (doc->skeleton, b));
      assert_numbers (cJSON_GetObjectItemCaseSensitive (item, "rotation"), rot, 4);
      assert_numbers (cJSON_GetObjectItemCaseSensitive (item, "translation"), tra, 3);
      assert_numbers (cJSON_GetObjectItemCaseSensitive (item, "world_position"), wpos, 3);
      assert_numbers (cJSON_GetObjectItemCaseSensitive (item, "world_rotation"), wrot, 4);
    }
}

static void
test_version (void)
{
  g_auto (Run) r = { 0 };

  run_broome (&r, "--version", NULL);
  g_assert_cmpint (r.status, ==, 0);
  g_assert_true (g_str_has_prefix (r.out, "broome "));
}

static void
test_info (void)
{
  g_autoptr (BDocument) doc = demo ();
  g_auto (Run) r = { 0 };

  run_broome (&r, "--info", NULL);
  g_assert_cmpint (r.status, ==, 0);
  g_assert_cmpstr (r.err, ==, "");
  cJSON *root = cJSON_Parse (r.out);
  g_assert_nonnull (root);
  const cJSON *bones = cJSON_GetObjectItemCaseSensitive (root, "bones");
  const cJSON *clips = cJSON_GetObjectItemCaseSensitive (root, "clips");
  g_assert_cmpint (cJSON_GetArraySize (bones), ==, (int) b_skeleton_n_bones (doc->skeleton));
  for (guint b = 0; b < b_skeleton_n_bones (doc->skeleton); b++)
    {
      const cJSON *item = cJSON_GetArrayItem (bones, (int) b);
      g_assert_cmpstr (cJSON_GetStringValue (cJSON_GetObjectItemCaseSensitive (item, "name")),
                       ==, b_skeleton_bone (doc->skeleton, b)->name);
      assert_parent (item, parent_name (doc->skeleton, b));
    }
  g_assert_cmpint (cJSON_GetArraySize (clips), ==, (int) b_document_n_clips (doc));
  for (guint c = 0; c < b_document_n_clips (doc); c++)
    {
      const cJSON *item = cJSON_GetArrayItem (clips, (int) c);
      const BClip *clip = b_document_clip (doc, c);
      g_assert_cmpstr (cJSON_GetStringValue (cJSON_GetObjectItemCaseSensitive (item, "name")),
                       ==, clip->name);
      assert_bits (cJSON_GetObjectItemCaseSensitive (item, "duration")->valuedouble,
                   clip->duration);
      assert_bits (cJSON_GetObjectItemCaseSensitive (item, "key_rate")->valuedouble,
                   clip->key_rate);
      g_assert_cmpint (cJSON_GetObjectItemCaseSensitive (item, "keys")->valueint,
                       ==, (int) b_clip_n_keys (clip));
    }
  g_assert_null (cJSON_GetObjectItemCaseSensitive (root, "keys_before"));
  cJSON_Delete (root);
}

/* --reduce and --export-fps report what b_document_prepare_export measured. */
static void
test_info_reduce (void)
{
  g_autoptr (BDocument) doc = demo ();
  g_auto (Run) r = { 0 };
  BExportOptions options;
  BExportReport report;

  run_broome (&r, "--info", "--clip=walk", "--reduce=2", NULL);
  g_assert_cmpint (r.status, ==, 0);
  cJSON *root = cJSON_Parse (r.out);
  g_assert_nonnull (root);
  int walk = b_document_find_clip (doc, "walk");
  guint walk_keys = b_clip_n_keys (b_document_clip (doc, (guint) walk));
  g_assert_cmpint (cJSON_GetObjectItemCaseSensitive (root, "keys_before")->valueint,
                   ==, (int) walk_keys);
  int after = cJSON_GetObjectItemCaseSensitive (root, "keys_after")->valueint;
  g_assert_cmpint (after, <, (int) walk_keys);
  double err = cJSON_GetObjectItemCaseSensitive (root, "max_angle_error_deg")->valuedouble;
  g_assert_cmpfloat (err, <=, 2 + 1e-9);
  g_assert_nonnull (cJSON_GetObjectItemCaseSensitive (root, "max_distance_error"));

  /* The same numbers as the library gives for the walk alone. */
  g_autoptr (BDocument) only = b_document_copy (doc);
  for (guint c = b_document_n_clips (only); c-- > 0;)
    if (c != (guint) walk)
      b_clip_free (g_ptr_array_steal_index (only->clips, c));
  b_export_options_init (&options);
  options.clip = "walk";
  options.reduce_angle = 2 * G_PI / 180;
  g_autoptr (BDocument) prepared = b_document_prepare_export (only, &options, &report);
  g_assert_cmpint (after, ==, (int) report.keys_after);
  assert_bits (err, report.max_angle_error * (180 / G_PI));
  cJSON_Delete (root);

  run_broome (&r, "--info", "--export-fps=30", NULL);
  g_assert_cmpint (r.status, ==, 0);
  root = cJSON_Parse (r.out);
  g_assert_cmpint (cJSON_GetObjectItemCaseSensitive (root, "keys_after")->valueint,
                   >, cJSON_GetObjectItemCaseSensitive (root, "keys_before")->valueint);
  cJSON_Delete (root);
}

static void
test_print_pose (void)
{
  g_autoptr (BDocument) doc = demo ();
  g_auto (Run) r = { 0 };

  /* One time: one object, the first clip by default. */
  run_broome (&r, "--print-pose=0.25", NULL);
  g_assert_cmpint (r.status, ==, 0);
  cJSON *root = cJSON_Parse (r.out);
  g_assert_true (cJSON_IsObject (root));
  assert_pose (root, doc, b_document_clip (doc, 0), 0.25);
  cJSON_Delete (root);

  /* Several: an array; 1.55 s of the looping walk plays 0.55 s. */
  run_broome (&r, "--clip=walk", "--print-pose=0, 0.05,1.55,-0.3", NULL);
  g_assert_cmpint (r.status, ==, 0);
  root = cJSON_Parse (r.out);
  g_assert_true (cJSON_IsArray (root));
  g_assert_cmpint (cJSON_GetArraySize (root), ==, 4);
  const double times[] = { 0, 0.05, 1.55, -0.3 };
  const BClip *walk = b_document_clip (doc, (guint) b_document_find_clip (doc, "walk"));
  for (guint i = 0; i < G_N_ELEMENTS (times); i++)
    assert_pose (cJSON_GetArrayItem (root, (int) i), doc, walk, times[i]);
  cJSON_Delete (root);

  /* The gimbal clip halfway through its Euler segment: (90, 0, 90). */
  run_broome (&r, "--clip=gimbal", "--print-pose=0.5", NULL);
  root = cJSON_Parse (r.out);
  assert_pose (root, doc, b_document_clip (doc, (guint) b_document_find_clip (doc, "gimbal")),
               0.5);
  cJSON_Delete (root);
}

static char *
make_folder (void)
{
  g_autoptr (GError) error = NULL;
  char *dir = g_dir_make_tmp ("broome-cli-XXXXXX", &error);
  g_assert_no_error (error);
  return dir;
}

static char *
read_text (const char *path)
{
  g_autoptr (GError) error = NULL;
  char *text = NULL;
  g_file_get_contents (path, &text, NULL, &error);
  g_assert_no_error (error);
  return text;
}

/* Conversion of the demo scene, and of a file, to .broome; a file given is what is read. */
static void
test_export (void)
{
  g_autoptr (BDocument) doc = demo ();
  g_autofree char *folder = make_folder ();
  g_autofree char *a = g_build_filename (folder, "a.broome", NULL);
  g_autofree char *b = g_build_filename (folder, "b.broome", NULL);
  g_autofree char *expected = b_broome_to_string (doc);
  g_autofree char *out_a = g_strconcat ("--export-filename=", a, NULL);
  g_auto (Run) r = { 0 };

  run_broome (&r, out_a, NULL);
  g_assert_cmpint (r.status, ==, 0);
  g_assert_cmpstr (r.err, ==, "");
  g_autofree char *text_a = read_text (a);
  g_assert_cmpstr (text_a, ==, expected);

  run_broome (&r, "-o", b, "--clip=wave", a, NULL);
  g_assert_cmpint (r.status, ==, 0);
  g_autofree char *text_b = read_text (b);
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) back = b_broome_load_data ("b.broome", text_b, strlen (text_b), NULL,
                                                   &error);
  g_assert_no_error (error);
  g_assert_cmpuint (b_document_n_clips (back), ==, 1);
  g_assert_cmpstr (b_document_clip (back, 0)->name, ==, "wave");
  g_remove (a);
  g_remove (b);
  g_rmdir (folder);
}

/* "ZXY" names the BVH channels as listed: Zrotation Xrotation Yrotation. */
static void
test_bvh_rotation_order (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *out = g_build_filename (folder, "walk.bvh", NULL);
  g_auto (Run) r = { 0 };

  run_broome (&r, "--bvh-rotation-order=zxy", "--clip=walk", "-o", out, NULL);
  g_assert_cmpint (r.status, ==, 0);
  g_autofree char *text = read_text (out);
  g_assert_nonnull (strstr (text, "Zrotation Xrotation Yrotation"));
  g_assert_null (strstr (text, "Xrotation Yrotation Zrotation"));
  g_remove (out);
  g_rmdir (folder);
}

static void
test_bad_arguments (void)
{
  g_autofree char *folder = make_folder ();
  g_autofree char *txt = g_build_filename (folder, "walk.txt", NULL);
  g_autofree char *unwritable = g_build_filename (folder, "gone", "out.broome", NULL);
  g_autofree char *export_unwritable = g_strconcat ("--export-filename=", unwritable, NULL);
  g_auto (Run) r = { 0 };

  g_file_set_contents (txt, "{}", -1, NULL);
#define BAD(fragment, ...)                                                                      \
  do                                                                                            \
    {                                                                                           \
      run_broome (&r, __VA_ARGS__, NULL);                                                       \
      assert_failed_one_line (&r, fragment);                                                    \
    }                                                                                           \
  while (0)
  BAD ("no clip named \"run\"", "--info", "--clip=run");
  BAD ("no clip named \"run\"", "--print-pose=0", "--clip=run");
  BAD ("cannot read \"abc\"", "--print-pose=0,abc");
  BAD ("cannot read \"\"", "--print-pose=1,,2");
  BAD ("one or more times", "--print-pose=");
  BAD ("cannot read \"inf\"", "--print-pose=inf");
  BAD ("/nonexistent/walk.broome: ", "--info", "/nonexistent/walk.broome");
  BAD ("unknown file type", "--info", txt);
  BAD ("unknown file type", "--export-filename=out.txt");
  BAD ("--export-fps", "--info", "--export-fps=0");
  BAD ("--export-fps", "--info", "--export-fps=nan");
  BAD ("--scale", "--export-filename=x.broome", "--scale=-1");
  BAD ("--reduce", "--info", "--reduce=-1");
  BAD ("--bvh-rotation-order", "--export-filename=x.bvh", "--bvh-rotation-order=XXY");
  BAD ("--bvh-rotation-order", "--export-filename=x.bvh", "--bvh-rotation-order=XYZW");
  BAD ("need --export-filename", "--reduce=2");
  BAD ("need --export-filename", "--clip=walk", "some.broome");
  BAD ("only one input file", "--info", "a.broome", "b.broome");
  BAD (unwritable, export_unwritable);
  BAD ("--bogus", "--bogus");
#undef BAD
  g_remove (txt);
  g_rmdir (folder);
}

/* Every file of the malformed corpus: exit 1 and the loader's located message, one line. */
static void
test_bad_corpus (void)
{
  g_autofree char *dir = g_test_build_filename (G_TEST_DIST, "io", "data", "broome-bad", NULL);
  g_autofree char *manifest_path = g_build_filename (dir, "MANIFEST", NULL);
  g_autofree char *manifest = read_text (manifest_path);
  g_auto (GStrv) lines = g_strsplit (manifest, "\n", -1);
  guint n = 0;

  for (guint i = 0; lines[i] != NULL; i++)
    {
      if (lines[i][0] == '\0' || lines[i][0] == '#')
        continue;
      g_auto (GStrv) f = g_strsplit (lines[i], "\t", -1);
      g_autofree char *path = g_build_filename (dir, f[0], NULL);
      g_autofree char *expected = g_strdup_printf ("broome: %s:%s: ", path, f[1]);
      g_auto (Run) r = { 0 };
      run_broome (&r, "--info", path, NULL);
      assert_failed_one_line (&r, expected);
      g_assert_true (g_str_has_prefix (r.err, expected));
      n++;
    }
  g_assert_cmpuint (n, >=, 30);
}

/* A normalized quaternion is reported, located, and the command still succeeds. */
static void
test_warning (void)
{
  g_autoptr (BDocument) doc = demo ();
  g_autofree char *folder = make_folder ();
  g_autofree char *path = g_build_filename (folder, "scaled.broome", NULL);
  g_autofree char *text = b_broome_to_string (doc);
  g_auto (Run) r = { 0 };

  /* The first rest rotation [0, 0, 0, 1] becomes [0, 0, 0, 2]. */
  char *at = strstr (text, "\"rest_rotation\": [0, 0, 0, 1]");
  g_assert_nonnull (at);
  at[strlen ("\"rest_rotation\": [0, 0, 0, ")] = '2';
  g_file_set_contents (path, text, -1, NULL);
  run_broome (&r, "--info", path, NULL);
  g_assert_cmpint (r.status, ==, 0);
  g_autofree char *expected = g_strdup_printf ("broome: warning: %s:5:", path);
  g_assert_true (g_str_has_prefix (r.err, expected));
  g_assert_nonnull (strstr (r.err, "/bones/0/rest_rotation: "));
  g_remove (path);
  g_rmdir (folder);
}

/* The launcher hands the editor (broome-editor beside it, here a script that prints what it
 * was given) its arguments and glibc's huge-page tunable, keeping the user's own tunables. */
static void
test_launcher (void)
{
  static const struct
  {
    const char *tunables, *expected;
  } cases[] = {
    { NULL, "glibc.malloc.hugetlb=1" },
    { "", "glibc.malloc.hugetlb=1" },
    { "glibc.malloc.arena_max=2", "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1" },
    { "glibc.malloc.hugetlb=0", "glibc.malloc.hugetlb=0" },
  };
  g_autofree char *built = g_test_build_filename (G_TEST_BUILT, "..", "src", "ui", "broome",
                                                  NULL);
  g_autofree char *folder = make_folder ();
  g_autofree char *launcher = g_build_filename (folder, "broome", NULL);
  g_autofree char *editor = g_build_filename (folder, "broome-editor", NULL);
  g_autofree char *bytes = NULL;
  gsize length;

  g_assert_true (g_file_get_contents (built, &bytes, &length, NULL));
  g_assert_true (g_file_set_contents (launcher, bytes, (gssize) length, NULL));
  g_assert_true (g_file_set_contents (
      editor, "#!/bin/sh\nprintf '%s|%s' \"$GLIBC_TUNABLES\" \"$*\"\n", -1, NULL));
  g_assert_cmpint (g_chmod (launcher, 0755), ==, 0);
  g_assert_cmpint (g_chmod (editor, 0755), ==, 0);
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      const char *argv[] = { launcher, "walk.bvh", "--no-such-option", NULL };
      g_auto (GStrv) envp = g_get_environ ();
      g_autoptr (GError) error = NULL;
      g_autofree char *out = NULL;
      g_autofree char *expected = NULL;
      int status;

      envp = cases[i].tunables != NULL
                 ? g_environ_setenv (envp, "GLIBC_TUNABLES", cases[i].tunables, TRUE)
                 : g_environ_unsetenv (envp, "GLIBC_TUNABLES");
      g_spawn_sync (NULL, (char **) argv, envp, G_SPAWN_DEFAULT, NULL, NULL, &out, NULL, &status,
                    &error);
      g_assert_no_error (error);
      g_assert_true (g_spawn_check_wait_status (status, NULL));
#ifdef __GLIBC__
      expected = g_strdup_printf ("%s|walk.bvh --no-such-option", cases[i].expected);
#else
      expected = g_strdup_printf ("%s|walk.bvh --no-such-option",
                                  cases[i].tunables ? cases[i].tunables : "");
#endif
      g_assert_cmpstr (out, ==, expected);
    }
  g_remove (launcher);
  g_remove (editor);
  g_rmdir (folder);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/cli/version", test_version);
  g_test_add_func ("/cli/info/demo", test_info);
  g_test_add_func ("/cli/info/reduce", test_info_reduce);
  g_test_add_func ("/cli/print-pose", test_print_pose);
  g_test_add_func ("/cli/export/broome", test_export);
  g_test_add_func ("/cli/export/bvh-rotation-order", test_bvh_rotation_order);
  g_test_add_func ("/cli/errors/arguments", test_bad_arguments);
  g_test_add_func ("/cli/errors/malformed-corpus", test_bad_corpus);
  g_test_add_func ("/cli/warning", test_warning);
  g_test_add_func ("/cli/launcher", test_launcher);
  return g_test_run ();
}
