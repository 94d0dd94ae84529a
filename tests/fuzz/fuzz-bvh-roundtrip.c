/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: a BVH file that loads is exported and imported again. BVH stores Euler
 * angles in decimal, so values are compared with a tolerance: the same hierarchy, frame count
 * and frame rate, every rotation key within 1e-6 rad and every translation within 1e-9
 * relative, and the exported frames hold only finite numbers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bvh.h"
#include "fuzz-common.h"

G_GNUC_NORETURN G_GNUC_PRINTF (2, 3) static void fail (const char *text, const char *format, ...)
{
  va_list args;

  va_start (args, format);
  fprintf (stderr, "fuzz: bvh-roundtrip: ");
  vfprintf (stderr, format, args);
  fprintf (stderr, "\n--- exported ---\n%.4000s\n", text);
  va_end (args);
  abort ();
}

/* After "Frame Time:" only numbers: no nan, inf or anything else a reader would choke on. */
static void
check_frames_text (const char *text)
{
  const char *p = strstr (text, "\nFrame Time:");

  if (p == NULL)
    fail (text, "no Frame Time line");
  p = strchr (p + 1, '\n');
  for (; p != NULL && *p; p++)
    if (strchr ("0123456789+-.eE \t\r\n", *p) == NULL)
      fail (text, "character '%c' in the frames", *p);
}

static double
vec_scale (BVec3 a, BVec3 b)
{
  return 1 + MAX (MAX (fabs (a.x), fabs (a.y)), fabs (a.z))
         + MAX (MAX (fabs (b.x), fabs (b.y)), fabs (b.z));
}

static void
compare_keys (const BDocument *a, const BDocument *b, const char *text)
{
  const BClip *ca = b_document_clip (a, 0), *cb = b_document_clip (b, 0);

  if (ca->key_rate != cb->key_rate)
    fail (text, "key rate %.17g became %.17g", ca->key_rate, cb->key_rate);
  for (guint bone = 0; bone < b_skeleton_n_bones (a->skeleton); bone++)
    {
      const BBone *ra = b_skeleton_bone (a->skeleton, bone);
      const BBone *rb = b_skeleton_bone (b->skeleton, bone);
      for (int k = 0; k < B_TRACK_N_KINDS; k++)
        {
          const BTrack *ta = b_clip_track (ca, bone, k), *tb = b_clip_track (cb, bone, k);
          guint n = b_track_n_keys (ta);
          if (n == 0)
            continue;
          if (n != b_track_n_keys (tb))
            fail (text, "bone %u %s: %u keys became %u", bone, b_track_kind_name (k), n,
                  b_track_n_keys (tb));
          for (guint i = 0; i < n; i++)
            {
              const BKey *x = b_track_key (ta, i), *y = b_track_key (tb, i);
              if (k == B_TRACK_ROTATION)
                {
                  double d = fabs (b_quat_dot (x->value.q, y->value.q));
                  double angle = 2 * acos (MIN (d, 1.0));
                  if (!(angle <= 1e-6))
                    fail (text, "bone %u key %u: rotation moved by %g rad", bone, i, angle);
                }
              else if (k == B_TRACK_TRANSLATION)
                {
                  /* Positions are written relative to the OFFSET and added back. */
                  double tol = 1e-9
                               * (vec_scale (x->value.v, y->value.v)
                                  + vec_scale (ra->rest_translation, rb->rest_translation));
                  BVec3 d = b_vec3_sub (x->value.v, y->value.v);
                  if (!(fabs (d.x) <= tol && fabs (d.y) <= tol && fabs (d.z) <= tol))
                    fail (text, "bone %u key %u: translation moved by (%g, %g, %g)", bone, i, d.x,
                          d.y, d.z);
                }
            }
        }
    }
}

int
LLVMFuzzerTestOneInput (const guint8 *data, size_t size)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) doc = NULL, again = NULL;
  g_autofree char *text = NULL;
  gsize length = 0;

  b_fuzz_init ();
  doc = b_bvh_load_data ("fuzz.bvh", (const char *)data, size, &error);
  if (doc == NULL)
    return 0;
  text = b_bvh_to_string (doc, NULL, &length, &error);
  if (text == NULL)
    {
      /* Only a limit may stop the export of what the importer accepted. */
      if (!g_error_matches (error, B_IO_ERROR, B_IO_ERROR_LIMIT))
        fail ("", "the export failed: %s", error->message);
      return 0;
    }
  if (length != strlen (text))
    fail (text, "length %zu but the text has %zu bytes", (size_t)length, strlen (text));
  check_frames_text (text);
  again = b_bvh_load_data ("fuzz.bvh", text, length, &error);
  if (again == NULL)
    fail (text, "the exported file does not load: %s", error->message);
  b_fuzz_check_same_structure (doc, again, FALSE, "bvh-roundtrip");
  compare_keys (doc, again, text);
  return 0;
}
