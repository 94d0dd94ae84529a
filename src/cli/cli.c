/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broome's command-line options, in the style of Inkscape's export flags, and the work they
 * ask for, done in the launching process without a display. */
#include "config.h"

#include "cli.h"

#include <glib/gi18n.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bvh.h"
#include "cli-print.h"
#include "demo.h"
#include "reduce.h"

#define MAX_FPS 100000.0

static const GOptionEntry entries[] = {
  { "export-filename", 'o', 0, G_OPTION_ARG_FILENAME, NULL,
    N_("Convert FILE (or the demo scene) to OUT and exit; the format follows the extension: "
       ".broome, .bvh, .gltf or .glb"),
    N_("OUT") },
  { "clip", 0, 0, G_OPTION_ARG_STRING, NULL,
    N_("The clip to export or sample (default: every clip, or the first where only one fits)"),
    N_("NAME") },
  { "print-pose", 0, 0, G_OPTION_ARG_STRING, NULL,
    N_("Print the pose at each time (in seconds) as JSON and exit"), N_("T[,T…]") },
  { "info", 0, 0, G_OPTION_ARG_NONE, NULL,
    N_("Print the bones and clips as JSON and exit (with the effect of --export-fps and "
       "--reduce)"),
    NULL },
  { "export-fps", 0, 0, G_OPTION_ARG_STRING, NULL,
    N_("Resample every track at N keys per second (BVH: write N frames per second)"), N_("N") },
  { "bake-fps", 0, 0, G_OPTION_ARG_STRING, NULL,
    N_("glTF: rate at which segments glTF cannot express are baked (default 30)"), N_("N") },
  { "reduce", 0, 0, G_OPTION_ARG_STRING, NULL,
    N_("Remove keys while every bone stays within DEG degrees of the original"), N_("DEG") },
  { "reduce-distance", 0, 0, G_OPTION_ARG_STRING, NULL,
    N_("Remove keys while every joint stays within D (file units) of the original"), N_("D") },
  { "scale", 0, 0, G_OPTION_ARG_STRING, NULL, N_("Multiply every length by S on export"),
    N_("S") },
  { "bvh-rotation-order", 0, 0, G_OPTION_ARG_STRING, NULL,
    N_("BVH: write every joint's rotation channels in this order, letters as listed in "
       "CHANNELS (ZXY is Zrotation Xrotation Yrotation)"),
    N_("XYZ") },
  { "gltf-skin", 0, 0, G_OPTION_ARG_NONE, NULL,
    N_("glTF: add a skin and a simple bone mesh, for viewers that only show meshes"), NULL },
  { "gltf-separate-bin", 0, 0, G_OPTION_ARG_NONE, NULL,
    N_("glTF: write the binary buffer to OUT.bin beside the .gltf"), NULL },
  { "version", 0, 0, G_OPTION_ARG_NONE, NULL, N_("Print the version and exit"), NULL },
  { G_OPTION_REMAINING, 0, 0, G_OPTION_ARG_FILENAME_ARRAY, NULL, NULL, N_("[FILE…]") },
  { NULL },
};

void
broome_cli_add_options (GApplication *app)
{
  g_return_if_fail (G_IS_APPLICATION (app));

  g_application_add_main_option_entries (app, entries);
  g_application_set_option_context_summary (
    app, _("Edit keyframe animation of skeletons. Without an option that does something, "
           "opens FILE (or the demo scene) in the editor."));
  g_application_set_option_context_description (
    app, _("Examples:\n"
           "  broome --export-filename=walk.glb walk.broome\n"
           "  broome --export-filename=walk.bvh --clip=walk --export-fps=30\n"
           "  broome --info --reduce=0.5 capture.bvh\n"
           "  broome --print-pose=0,0.5 walk.broome"));
}

typedef struct
{
  const char *export_filename;
  const char *clip;
  const char *print_pose;
  gboolean info;
  gboolean version;
  const char *bvh_order;
  const char **files;
  BExportOptions options;
} Request;

static void
print_error (const char *message)
{
  g_autofree char *line = g_strdup (message);

  /* One line, whatever a loader wrote. */
  g_strdelimit (line, "\r\n", ' ');
  g_printerr ("%s: %s\n", g_get_prgname () ? g_get_prgname () : "broome", line);
}

static void G_GNUC_PRINTF (1, 0)
report_v (const char *format, va_list args)
{
  g_autofree char *message = g_strdup_vprintf (format, args);
  print_error (message);
}

/* Prints the message; returns the exit status 1. */
static int G_GNUC_PRINTF (1, 2)
fail (const char *format, ...)
{
  va_list args;

  va_start (args, format);
  report_v (format, args);
  va_end (args);
  return 1;
}

/* Prints the message; returns FALSE. */
static gboolean G_GNUC_PRINTF (1, 2)
reject (const char *format, ...)
{
  va_list args;

  va_start (args, format);
  report_v (format, args);
  va_end (args);
  return FALSE;
}

/* Numbers are read as strings: GApplication drops a double option that is 0, so
 * --export-fps=0 would look as if it had not been given. FALSE when absent; NaN when given
 * but not a number, which every range check below rejects. */
static gboolean
lookup_double (GVariantDict *options, const char *name, double *value)
{
  const char *text;
  char *end = NULL;

  if (!g_variant_dict_lookup (options, name, "&s", &text))
    return FALSE;
  *value = g_ascii_strtod (text, &end);
  if (*text == '\0' || g_ascii_isspace (*text) || end == NULL || *end != '\0')
    *value = NAN;
  return TRUE;
}

/* Reads the options; FALSE (after printing why) when one is out of range. */
static gboolean
read_request (GVariantDict *options, Request *r)
{
  double v;

  memset (r, 0, sizeof *r);
  b_export_options_init (&r->options);
  g_variant_dict_lookup (options, "export-filename", "^&ay", &r->export_filename);
  g_variant_dict_lookup (options, "clip", "&s", &r->clip);
  g_variant_dict_lookup (options, "print-pose", "&s", &r->print_pose);
  g_variant_dict_lookup (options, "info", "b", &r->info);
  g_variant_dict_lookup (options, "version", "b", &r->version);
  g_variant_dict_lookup (options, "bvh-rotation-order", "&s", &r->bvh_order);
  g_variant_dict_lookup (options, G_OPTION_REMAINING, "^a&ay", &r->files);
  g_variant_dict_lookup (options, "gltf-skin", "b", &r->options.gltf_skin);
  g_variant_dict_lookup (options, "gltf-separate-bin", "b", &r->options.gltf_separate_bin);
  r->options.clip = r->clip;

  if (lookup_double (options, "export-fps", &v))
    {
      if (!(v > 0 && v <= MAX_FPS))
        return reject (_("--export-fps: expected a rate above 0 and at most %g"), MAX_FPS);
      r->options.fps = v;
    }
  if (lookup_double (options, "bake-fps", &v))
    {
      if (!(v > 0 && v <= MAX_FPS))
        return reject (_("--bake-fps: expected a rate above 0 and at most %g"), MAX_FPS);
      r->options.bake_fps = v;
    }
  if (lookup_double (options, "reduce", &v))
    {
      if (!(v >= 0 && v <= 180))
        return reject (_("--reduce: expected an angle in degrees from 0 to 180"));
      r->options.reduce_angle = v * (G_PI / 180);
    }
  if (lookup_double (options, "reduce-distance", &v))
    {
      if (!(v >= 0 && isfinite (v)))
        return reject (_("--reduce-distance: expected a distance of 0 or more"));
      r->options.reduce_distance = v;
    }
  if (lookup_double (options, "scale", &v))
    {
      if (!(v > 0 && isfinite (v)))
        return reject (_("--scale: expected a factor above 0"));
      r->options.scale = v;
    }
  if (r->bvh_order != NULL)
    {
      /* BVH lists channels in the order they apply on the left: "ZXY" is R = Rz Rx Ry, which
       * applies Y first, so the static order is the letters reversed (YXZ). */
      static const char letters[] = "XYZ";
      int axes[3];
      BEulerOrder order;
      gboolean ok = strlen (r->bvh_order) == 3;
      for (int i = 0; ok && i < 3; i++)
        {
          const char *p = strchr (letters, g_ascii_toupper (r->bvh_order[i]));
          ok = p != NULL && *p != '\0';
          axes[i] = ok ? (int) (p - letters) : 0;
        }
      if (!ok || axes[0] == axes[2] || !b_euler_order_from_axes (axes[2], axes[1], axes[0], &order))
        return reject (_("--bvh-rotation-order: expected three different letters of X, Y and Z, "
                       "such as ZXY"));
      r->options.bvh_order = order;
    }
  return TRUE;
}

/* "0,0.5,1" -> times; FALSE (after printing why) for anything else. */
static gboolean
parse_times (const char *text, GArray *times)
{
  g_auto (GStrv) parts = g_strsplit (text, ",", -1);

  for (guint i = 0; parts[i] != NULL; i++)
    {
      const char *s = g_strstrip (parts[i]);
      char *end = NULL;
      double t = g_ascii_strtod (s, &end);
      if (*s == '\0' || end == s || *end != '\0' || !isfinite (t))
        return reject (_("--print-pose: cannot read \"%s\" as a time in seconds"), s);
      g_array_append_val (times, t);
    }
  if (times->len == 0)
    return reject (_("--print-pose: expected one or more times in seconds, such as 0,0.5"));
  return TRUE;
}

static gboolean
write_stdout (GString *text)
{
  if (fwrite (text->str, 1, text->len, stdout) != text->len || fflush (stdout) != 0)
    return reject (_("cannot write to standard output"));
  return TRUE;
}

/* A copy of doc with only the given clip, so --info with --clip reports on that clip. */
static BDocument *
only_clip (const BDocument *doc, int clip)
{
  BDocument *copy = b_document_copy (doc);

  if (clip < 0)
    return copy;
  for (guint c = b_document_n_clips (copy); c-- > 0;)
    if (c != (guint) clip)
      b_clip_free (g_ptr_array_steal_index (copy->clips, c));
  return copy;
}

static BDocument *
load_input (const Request *r)
{
  g_autoptr (GString) warnings = g_string_new (NULL);
  g_autoptr (GError) error = NULL;
  BDocument *doc;

  if (r->files != NULL && r->files[0] != NULL && r->files[1] != NULL)
    {
      fail (_("only one input file can be converted or inspected at a time"));
      return NULL;
    }
  if (r->files != NULL && r->files[0] != NULL)
    doc = b_io_load_with_warnings (r->files[0], warnings, &error);
  else
    doc = b_demo_load (&error);
  if (doc == NULL)
    {
      print_error (error->message);
      return NULL;
    }
  g_auto (GStrv) lines = g_strsplit (warnings->str, "\n", -1);
  for (guint i = 0; lines[i] != NULL; i++)
    if (lines[i][0] != '\0')
      g_printerr (_("%s: warning: %s\n"), g_get_prgname (), lines[i]);
  return doc;
}

/* Batch conversion of a BVH file to glTF: straight from the text to the file, without the
 * document (b_bvh_convert_to_gltf writes what loading and saving would). */
static gboolean
is_bvh_to_gltf (const Request *r)
{
  BFormat out;

  if (r->info || r->print_pose != NULL || r->export_filename == NULL || r->clip != NULL
      || r->files == NULL || r->files[0] == NULL || r->files[1] != NULL)
    return FALSE;
  out = b_format_from_path (r->export_filename);
  return b_format_from_path (r->files[0]) == B_FORMAT_BVH
         && (out == B_FORMAT_GLB || out == B_FORMAT_GLTF);
}

static int
run_actions (const Request *r)
{
  g_autoptr (BDocument) doc = NULL;
  g_autoptr (GArray) times = g_array_new (FALSE, FALSE, sizeof (double));
  g_autoptr (GError) error = NULL;
  int clip = -1;

  if (r->print_pose != NULL && !parse_times (r->print_pose, times))
    return 1;
  if (is_bvh_to_gltf (r))
    {
      if (b_bvh_convert_to_gltf (r->files[0], r->export_filename, &r->options, &error))
        return 0;
      print_error (error->message);
      return 1;
    }
  if (!(doc = load_input (r)))
    return 1;
  if (r->clip != NULL && (clip = b_document_find_clip (doc, r->clip)) < 0)
    return fail (_("no clip named \"%s\""), r->clip);

  if (r->info)
    {
      g_autoptr (GString) out = g_string_new (NULL);
      g_autoptr (BDocument) subject = only_clip (doc, clip);
      g_autoptr (BDocument) prepared = NULL;
      BExportReport report = { 0 };
      if (r->options.fps > 0 || r->options.reduce_angle > 0 || r->options.reduce_distance > 0)
        prepared = b_document_prepare_export (subject, &r->options, &report);
      broome_cli_append_info (out, doc, prepared, &report);
      if (!write_stdout (out))
        return 1;
    }
  if (r->print_pose != NULL)
    {
      g_autoptr (GString) out = g_string_new (NULL);
      broome_cli_append_poses (out, doc, clip < 0 ? 0 : (guint) clip, (double *) times->data,
                               times->len);
      if (!write_stdout (out))
        return 1;
    }
  if (r->export_filename != NULL
      && !b_io_save (doc, r->export_filename, &r->options, NULL, &error))
    {
      print_error (error->message);
      return 1;
    }
  return 0;
}

static int
open_in_editor (GApplication *app, const char *const *files)
{
  g_autoptr (GError) error = NULL;
  guint n = g_strv_length ((char **) files);
  GFile **gfiles;

  if (!(g_application_get_flags (app) & G_APPLICATION_HANDLES_OPEN))
    return fail (_("this application cannot open files"));
  if (!g_application_register (app, NULL, &error))
    {
      print_error (error->message);
      return 1;
    }
  gfiles = g_new0 (GFile *, n);
  for (guint i = 0; i < n; i++)
    gfiles[i] = g_file_new_for_commandline_arg (files[i]);
  g_application_open (app, gfiles, (int) n, "");
  for (guint i = 0; i < n; i++)
    g_object_unref (gfiles[i]);
  g_free (gfiles);
  return 0;
}

int
broome_cli_handle_local_options (GApplication *app, GVariantDict *options)
{
  Request r;
  int status;

  g_return_val_if_fail (G_IS_APPLICATION (app), 1);

  if (!read_request (options, &r))
    status = 1;
  else if (r.version)
    {
      g_print ("broome %s\n", PACKAGE_VERSION);
      status = 0;
    }
  else if (r.export_filename != NULL || r.info || r.print_pose != NULL)
    status = run_actions (&r);
  else if (r.clip != NULL || g_variant_dict_contains (options, "export-fps")
           || g_variant_dict_contains (options, "bake-fps")
           || g_variant_dict_contains (options, "reduce")
           || g_variant_dict_contains (options, "reduce-distance")
           || g_variant_dict_contains (options, "scale") || r.bvh_order != NULL
           || r.options.gltf_skin || r.options.gltf_separate_bin)
    status = fail (_("these options need --export-filename, --info or --print-pose"));
  else if (r.files != NULL && r.files[0] != NULL)
    status = open_in_editor (app, r.files);
  else
    status = -1;
  g_free (r.files);
  return status;
}
