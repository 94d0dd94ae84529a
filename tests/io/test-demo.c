/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The built-in demo scene: the build's blob reads back as exactly the document loading
 * demo.broome gives (what b_demo_load returns), any document survives the blob bit for bit,
 * and a damaged or foreign blob is refused rather than misread. */
#include <math.h>
#include <string.h>

#include "broome-file.h"
#include "demo-blob.h"
#include "demo-resources.h"
#include "demo.h"

static BDocument *
load_text (void)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (GBytes) bytes = g_resource_lookup_data (b_demo_get_resource (), B_DEMO_RESOURCE_PATH,
                                                     G_RESOURCE_LOOKUP_FLAGS_NONE, &error);
  g_assert_no_error (error);
  gsize length;
  const char *text = g_bytes_get_data (bytes, &length);
  BDocument *doc = b_broome_load_data ("demo.broome", text, length, NULL, &error);
  g_assert_no_error (error);
  return doc;
}

/* Bitwise on every field a document keeps; fails the test naming the first difference. */
static void
assert_same (const BDocument *a, const BDocument *b)
{
  g_assert_true (b_skeleton_equal (a->skeleton, b->skeleton));
  g_assert_cmpuint (b_document_n_clips (a), ==, b_document_n_clips (b));
  for (guint c = 0; c < b_document_n_clips (a); c++)
    {
      const BClip *x = b_document_clip (a, c), *y = b_document_clip (b, c);
      g_assert_cmpstr (x->name, ==, y->name);
      g_assert_true (memcmp (&x->duration, &y->duration, sizeof (double)) == 0);
      g_assert_true (memcmp (&x->key_rate, &y->key_rate, sizeof (double)) == 0);
      g_assert_cmpint (x->loop, ==, y->loop);
      for (guint bone = 0; bone < b_skeleton_n_bones (a->skeleton); bone++)
        for (int k = 0; k < B_TRACK_N_KINDS; k++)
          if (!b_track_equal (b_clip_track (x, bone, k), b_clip_track (y, bone, k)))
            g_error ("clip %s, bone %u, %s track differs", x->name, bone, b_track_kind_name (k));
    }
  g_autofree char *ta = b_broome_to_string (a);
  g_autofree char *tb = b_broome_to_string (b);
  g_assert_cmpstr (ta, ==, tb);
}

static void
test_built_in (void)
{
  g_autoptr (BDocument) text = load_text ();
  g_autoptr (BDocument) blob = b_demo_blob_read (b_demo_blob_data, b_demo_blob_length);
  g_autoptr (GError) error = NULL;
  g_autoptr (BDocument) demo = b_demo_load (&error);

  g_assert_nonnull (blob);
  g_assert_no_error (error);
  assert_same (text, blob);
  assert_same (text, demo);
}

/* Rest scales, rotations, hints, tangents, turns and loops: whatever a document holds. */
static void
test_round_trip (void)
{
  g_autoptr (BDocument) doc = load_text ();
  BBone *bone = b_skeleton_bone (doc->skeleton, 1);
  bone->rest_scale = b_vec3 (1.5, 0.25, 3);
  bone->rest_rotation = b_quat_normalize (b_quat (0.1, 0.2, 0.3, 0.9));
  BClip *clip = b_document_clip (doc, 0);
  BTrack *track = b_clip_track (clip, 2, B_TRACK_ROTATION);
  g_assert_cmpuint (b_track_n_keys (track), >, 1);
  BKey key = *b_track_key (track, 0);
  key.interp = B_INTERP_CUBIC;
  key.has_tangents = TRUE;
  key.in_tangent = b_quat (0.5, 0, 0, 0);
  key.out_tangent = b_quat (0, -0.5, 0, 0);
  b_track_set_key (track, b_track_time (track, 0), &key);
  clip->loop = !clip->loop;

  g_autoptr (GBytes) bytes = b_demo_blob_write (doc);
  gsize length;
  const guint8 *data = g_bytes_get_data (bytes, &length);
  g_autoptr (BDocument) back = b_demo_blob_read (data, length);
  g_assert_nonnull (back);
  assert_same (doc, back);
}

static void
test_damaged (void)
{
  gsize length = b_demo_blob_length;
  g_autofree guint8 *copy = g_memdup2 (b_demo_blob_data, length);
  guint32 seed = g_test_rand_int ();
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);

  g_test_message ("seed %u", seed);
  /* Every cut short is refused (a sample of the lengths, and the first bytes all). */
  for (guint i = 0; i < 300; i++)
    {
      gsize cut = i < 100 ? i : (gsize)g_rand_int_range (rand, 0, (gint32)length);
      BDocument *doc = b_demo_blob_read (copy, cut);
      if (doc != NULL)
        g_error ("seed %u: the blob cut to %zu of %zu bytes was read", seed, cut, length);
    }
  /* One byte more, another build's key size, another magic. */
  g_autofree guint8 *longer = g_malloc0 (length + 1);
  memcpy (longer, copy, length);
  g_assert_null (b_demo_blob_read (longer, length + 1));
  guint32 size;
  gsize size_at = strlen ("broome-demo-blob-1") + 1 + sizeof (guint32);
  memcpy (&size, copy + size_at, sizeof size);
  size += 8;
  memcpy (copy + size_at, &size, sizeof size);
  g_assert_null (b_demo_blob_read (copy, length));
  memcpy (copy, b_demo_blob_data, length);
  copy[3] ^= 1;
  g_assert_null (b_demo_blob_read (copy, length));
  /* A key time made NaN fails validation. */
  g_autoptr (BDocument) doc = load_text ();
  BTrack *track = b_clip_track (b_document_clip (doc, 0), 2, B_TRACK_ROTATION);
  g_array_index (track->times, double, 1) = NAN;
  b_track_touch (track);
  g_autoptr (GBytes) bytes = b_demo_blob_write (doc);
  g_assert_null (b_demo_blob_read (g_bytes_get_data (bytes, NULL), g_bytes_get_size (bytes)));
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/io/demo/built-in", test_built_in);
  g_test_add_func ("/io/demo/round-trip", test_round_trip);
  g_test_add_func ("/io/demo/damaged", test_damaged);
  return g_test_run ();
}
