/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the skeleton, clips and document: index bookkeeping when bones come and go, cycle
 * refusal, the evaluation order, validation messages, copies and equality. */
#include <math.h>

#include "document.h"

#define ID b_quat (0, 0, 0, 1)
#define ORIGIN b_vec3 (0, 0, 0)

static guint
add (BSkeleton *s, const char *name, int parent)
{
  return b_skeleton_add_bone (s, name, parent, b_vec3 (0, 1, 0), ID, B_EULER_XYZ);
}

static int
parent_of (const BSkeleton *s, const char *name)
{
  int i = b_skeleton_find (s, name);
  g_assert_cmpint (i, >=, 0);
  int p = b_skeleton_bone (s, (guint) i)->parent;
  return p;
}

static const char *
name_of (const BSkeleton *s, int i)
{
  return i < 0 ? NULL : b_skeleton_bone (s, (guint) i)->name;
}

/* Every parent before its children, every bone exactly once. */
static void
assert_order_valid (const BSkeleton *s)
{
  guint n = b_skeleton_n_bones (s);
  g_autofree int *position = g_new (int, MAX (n, 1));

  g_assert_cmpuint (s->eval_order->len, ==, n);
  for (guint i = 0; i < n; i++)
    position[i] = -1;
  for (guint k = 0; k < n; k++)
    {
      guint b = g_array_index (s->eval_order, guint, k);
      g_assert_cmpuint (b, <, n);
      g_assert_cmpint (position[b], ==, -1);
      position[b] = (int) k;
    }
  for (guint i = 0; i < n; i++)
    {
      int p = b_skeleton_bone (s, i)->parent;
      if (p >= 0)
        g_assert_cmpint (position[p], <, position[i]);
    }
}

static void
test_add_find (void)
{
  g_autoptr (BSkeleton) s = b_skeleton_new ();

  g_assert_cmpuint (add (s, "hip", -1), ==, 0);
  g_assert_cmpuint (add (s, "spine", 0), ==, 1);
  g_assert_cmpuint (add (s, "head", 1), ==, 2);
  g_assert_cmpuint (add (s, "prop", -1), ==, 3);
  g_assert_cmpuint (b_skeleton_n_bones (s), ==, 4);

  const BBone *head = b_skeleton_bone (s, 2);
  g_assert_cmpfloat (head->rest_scale.x, ==, 1);
  g_assert_cmpfloat (head->rest_scale.y, ==, 1);
  g_assert_cmpfloat (head->rest_scale.z, ==, 1);
  g_assert_cmpfloat (head->rest_translation.y, ==, 1);
  g_assert_cmpint (head->order, ==, B_EULER_XYZ);

  g_assert_cmpint (b_skeleton_find (s, "head"), ==, 2);
  g_assert_cmpint (b_skeleton_find (s, "Head"), ==, -1);
  g_assert_true (b_skeleton_is_ancestor (s, 0, 2));
  g_assert_true (b_skeleton_is_ancestor (s, 1, 2));
  g_assert_false (b_skeleton_is_ancestor (s, 2, 0));
  g_assert_false (b_skeleton_is_ancestor (s, 3, 2));
  g_assert_false (b_skeleton_is_ancestor (s, 2, 2));

  guint roots[4];
  g_assert_cmpuint (b_skeleton_children (s, -1, roots, 4), ==, 2);
  g_assert_cmpuint (roots[0], ==, 0);
  g_assert_cmpuint (roots[1], ==, 3);
  guint one[1];
  g_assert_cmpuint (b_skeleton_children (s, 1, one, 1), ==, 1);
  g_assert_cmpuint (one[0], ==, 2);
  g_assert_cmpuint (b_skeleton_children (s, -1, NULL, 0), ==, 2);
  g_assert_true (b_skeleton_validate (s, NULL));
  assert_order_valid (s);
}

static void
test_insert_remove (void)
{
  g_autoptr (BSkeleton) s = b_skeleton_new ();
  add (s, "hip", -1);   /* 0 */
  add (s, "spine", 0);  /* 1 */
  add (s, "head", 1);   /* 2 */
  add (s, "arm.L", 1);  /* 3 */
  add (s, "hand.L", 3); /* 4 */

  /* Inserting before the spine shifts every reference to it and beyond. */
  BBone bone = { .name = "chest", .parent = 2, .rest_rotation = ID, .order = B_EULER_ZYX };
  b_skeleton_insert_bone (s, 1, &bone);
  g_assert_cmpstr (name_of (s, 1), ==, "chest");
  g_assert_cmpstr (name_of (s, parent_of (s, "chest")), ==, "spine");
  g_assert_cmpstr (name_of (s, parent_of (s, "head")), ==, "spine");
  g_assert_cmpstr (name_of (s, parent_of (s, "hand.L")), ==, "arm.L");
  g_assert_cmpstr (name_of (s, parent_of (s, "spine")), ==, "hip");
  assert_order_valid (s);
  g_assert_true (b_skeleton_validate (s, NULL));

  /* Removing the spine: its children take the hip. */
  b_skeleton_remove_bone (s, (guint) b_skeleton_find (s, "spine"));
  g_assert_cmpuint (b_skeleton_n_bones (s), ==, 5);
  g_assert_cmpint (b_skeleton_find (s, "spine"), ==, -1);
  g_assert_cmpstr (name_of (s, parent_of (s, "chest")), ==, "hip");
  g_assert_cmpstr (name_of (s, parent_of (s, "head")), ==, "hip");
  g_assert_cmpstr (name_of (s, parent_of (s, "arm.L")), ==, "hip");
  g_assert_cmpstr (name_of (s, parent_of (s, "hand.L")), ==, "arm.L");
  assert_order_valid (s);

  /* Removing a root makes its children roots. */
  b_skeleton_remove_bone (s, 0);
  g_assert_cmpint (parent_of (s, "chest"), ==, -1);
  g_assert_cmpint (parent_of (s, "head"), ==, -1);
  g_assert_cmpstr (name_of (s, parent_of (s, "hand.L")), ==, "arm.L");
  g_assert_true (b_skeleton_validate (s, NULL));

  b_skeleton_set_name (s, 0, "torso");
  g_assert_cmpint (b_skeleton_find (s, "torso"), ==, 0);
  g_assert_cmpint (b_skeleton_find (s, "chest"), ==, -1);
}

static void
test_set_parent_cycle (void)
{
  g_autoptr (BSkeleton) s = b_skeleton_new ();
  add (s, "a", -1); /* 0 */
  add (s, "b", 0);  /* 1 */
  add (s, "c", 1);  /* 2 */
  add (s, "d", -1); /* 3 */

  g_assert_false (b_skeleton_set_parent (s, 0, 2)); /* a under its grandchild */
  g_assert_false (b_skeleton_set_parent (s, 1, 1)); /* itself */
  g_assert_false (b_skeleton_set_parent (s, 0, 1));
  g_assert_cmpint (b_skeleton_bone (s, 0)->parent, ==, -1);
  g_assert_cmpint (b_skeleton_bone (s, 1)->parent, ==, 0);

  /* Under a bone with a higher index: the order still puts it first. */
  g_assert_true (b_skeleton_set_parent (s, 0, 3));
  g_assert_cmpint (b_skeleton_bone (s, 0)->parent, ==, 3);
  g_assert_cmpuint (g_array_index (s->eval_order, guint, 0), ==, 3);
  assert_order_valid (s);
  g_assert_true (b_skeleton_set_parent (s, 2, -1));
  assert_order_valid (s);
  g_assert_true (b_skeleton_validate (s, NULL));
}

static void
test_order_random (void)
{
  guint32 seed = 20240603;
  g_autoptr (GRand) rand = g_rand_new_with_seed (seed);

  g_test_message ("seed %u", seed);
  for (guint round = 0; round < 50; round++)
    {
      g_autoptr (BSkeleton) s = b_skeleton_new ();
      guint n = (guint) g_rand_int_range (rand, 1, 40);
      /* A random tree, then its indices shuffled so parents often come after children. */
      g_autofree guint *perm = g_new (guint, n);
      for (guint i = 0; i < n; i++)
        perm[i] = i;
      for (guint i = n; i > 1; i--)
        {
          guint j = (guint) g_rand_int_range (rand, 0, (gint32) i);
          guint tmp = perm[i - 1];
          perm[i - 1] = perm[j];
          perm[j] = tmp;
        }
      g_autofree int *parent = g_new (int, n);
      for (guint i = 0; i < n; i++)
        parent[perm[i]] = i == 0 || g_rand_int_range (rand, 0, 8) == 0
                              ? -1
                              : (int) perm[g_rand_int_range (rand, 0, (gint32) i)];
      for (guint i = 0; i < n; i++)
        {
          g_autofree char *name = g_strdup_printf ("b%u", i);
          add (s, name, parent[i]);
        }
      b_skeleton_update_order (s);
      assert_order_valid (s);
      g_assert_true (b_skeleton_validate (s, NULL));
    }
}

static void
assert_skeleton_invalid (const BSkeleton *s, const char *expected)
{
  g_autofree char *message = NULL;
  g_assert_false (b_skeleton_validate (s, &message));
  g_assert_cmpstr (message, ==, expected);
}

static BSkeleton *
four_bones (void)
{
  BSkeleton *s = b_skeleton_new ();
  add (s, "hip", -1);
  add (s, "spine", 0);
  add (s, "arm.L", 1);
  add (s, "hand.L", 2);
  return s;
}

static void
test_validate (void)
{
  {
    g_autoptr (BSkeleton) s = four_bones ();
    g_autofree char *message = NULL;
    g_assert_true (b_skeleton_validate (s, &message));
    g_assert_null (message);
  }
  {
    g_autoptr (BSkeleton) s = four_bones ();
    b_skeleton_bone (s, 3)->parent = 12;
    assert_skeleton_invalid (s, "bone 3 (\"hand.L\"): parent 12 does not exist");
    b_skeleton_bone (s, 3)->parent = -2;
    assert_skeleton_invalid (s, "bone 3 (\"hand.L\"): parent -2 does not exist");
  }
  {
    g_autoptr (BSkeleton) s = four_bones ();
    b_skeleton_set_name (s, 2, "hip");
    assert_skeleton_invalid (s, "bone 2 (\"hip\"): duplicate name (also bone 0)");
    b_skeleton_set_name (s, 2, "");
    assert_skeleton_invalid (s, "bone 2: empty name");
  }
  {
    g_autoptr (BSkeleton) s = four_bones ();
    b_skeleton_bone (s, 2)->parent = 2;
    assert_skeleton_invalid (s, "bone 2 (\"arm.L\"): is its own parent");
  }
  {
    /* Set directly: b_skeleton_set_parent would refuse. */
    g_autoptr (BSkeleton) s = four_bones ();
    b_skeleton_bone (s, 0)->parent = 3;
    b_skeleton_update_order (s);
    g_assert_cmpuint (s->eval_order->len, ==, 4);
    assert_skeleton_invalid (s, "bone 0 (\"hip\"): parent 3 (\"hand.L\") makes a cycle");
  }
  {
    g_autoptr (BSkeleton) s = four_bones ();
    b_skeleton_bone (s, 1)->rest_translation.x = NAN;
    assert_skeleton_invalid (s, "bone 1 (\"spine\"): rest translation is not finite");
  }
  {
    g_autoptr (BSkeleton) s = four_bones ();
    b_skeleton_bone (s, 1)->rest_rotation = b_quat (0, 0, 0, 0);
    assert_skeleton_invalid (s, "bone 1 (\"spine\"): rest rotation has zero length");
    b_skeleton_bone (s, 1)->rest_rotation = b_quat (0, INFINITY, 0, 1);
    assert_skeleton_invalid (s, "bone 1 (\"spine\"): rest rotation is not finite");
  }
  {
    g_autoptr (BSkeleton) s = four_bones ();
    b_skeleton_bone (s, 0)->rest_scale.z = NAN;
    assert_skeleton_invalid (s, "bone 0 (\"hip\"): rest scale is not finite");
  }
  {
    g_autoptr (BSkeleton) s = four_bones ();
    b_skeleton_bone (s, 0)->order = (BEulerOrder) 31;
    assert_skeleton_invalid (s, "bone 0 (\"hip\"): Euler order 31 does not exist");
  }
}

static void
test_copy_equal (void)
{
  g_autoptr (BSkeleton) s = four_bones ();
  g_autoptr (BSkeleton) copy = b_skeleton_copy (s);

  g_assert_true (b_skeleton_equal (s, copy));
  g_assert_true (b_skeleton_bone (copy, 1)->name != b_skeleton_bone (s, 1)->name);
  b_skeleton_set_name (copy, 1, "chest");
  g_assert_false (b_skeleton_equal (s, copy));
  g_assert_cmpstr (b_skeleton_bone (s, 1)->name, ==, "spine");
  b_skeleton_set_name (copy, 1, "spine");
  g_assert_true (b_skeleton_equal (s, copy));
  b_skeleton_bone (copy, 2)->rest_translation.y = nextafter (1, 2);
  g_assert_false (b_skeleton_equal (s, copy));
  b_skeleton_bone (copy, 2)->rest_translation.y = 1;
  b_skeleton_bone (copy, 2)->order = B_EULER_ZXZ;
  g_assert_false (b_skeleton_equal (s, copy));
}

/* Clips */

static BClip *
keyed_clip (const char *name, guint n_bones)
{
  BClip *clip = b_clip_new (name, 2, 10, n_bones);
  for (guint b = 0; b < n_bones; b++)
    for (guint i = 0; i <= b; i++)
      {
        BKey r = b_key_rotation (b_quat (0, sin (0.1 * i), 0, cos (0.1 * i)));
        BKey v = b_key_vector (b_vec3 (b, i, 0));
        b_track_set_key (b_clip_track (clip, b, B_TRACK_ROTATION), 0.5 * i, &r);
        b_track_set_key (b_clip_track (clip, b, B_TRACK_TRANSLATION), 0.1 * i, &v);
      }
  return clip;
}

static void
test_clip_basics (void)
{
  g_autoptr (BClip) clip = keyed_clip ("walk", 3);

  g_assert_cmpstr (clip->name, ==, "walk");
  g_assert_cmpuint (clip->bones->len, ==, 3);
  g_assert_false (clip->loop);
  /* Bone b has b + 1 keys in two tracks. */
  g_assert_cmpuint (b_clip_n_keys (clip), ==, 2 * (1 + 2 + 3));
  g_assert_cmpfloat (b_clip_last_key_time (clip), ==, 1.0);
  g_assert_true (b_clip_validate (clip, 3, NULL));

  g_autoptr (BClip) empty = b_clip_new ("idle", 1, 30, 2);
  g_assert_cmpuint (b_clip_n_keys (empty), ==, 0);
  g_assert_cmpfloat (b_clip_last_key_time (empty), ==, 0);
  for (guint k = 0; k < B_TRACK_N_KINDS; k++)
    g_assert_cmpint (b_clip_track (empty, 1, (BTrackKind) k)->kind, ==, k);
}

static void
test_clip_snap (void)
{
  g_autoptr (BClip) clip = b_clip_new ("walk", 2, 10, 0);

  /* The double the artist means: 3 / 10, which is 0.3 but not 3 * 0.1. */
  g_assert_cmpfloat (b_clip_snap (clip, 0.33), ==, 0.3);
  g_assert_cmpfloat (b_clip_snap (clip, 0.27), ==, 0.3);
  g_assert_cmpfloat (b_clip_snap (clip, 0.349), ==, 0.3);
  g_assert_cmpfloat (b_clip_snap (clip, 0.351), ==, 0.4);
  g_assert_cmpfloat (b_clip_snap (clip, -0.06), ==, -0.1);
  g_assert_cmpfloat (b_clip_snap (clip, 0), ==, 0);
  clip->key_rate = 24;
  g_assert_cmpfloat (b_clip_snap (clip, 0.5), ==, 12.0 / 24);
  g_assert_cmpfloat (b_clip_snap (clip, 0.52), ==, 12.0 / 24);
  g_assert_cmpfloat (b_clip_snap (clip, 0.53), ==, 13.0 / 24);
}

static void
test_clip_bones (void)
{
  g_autoptr (BClip) clip = keyed_clip ("walk", 3);

  /* An inserted bone gets empty tracks; the others move up. */
  b_clip_insert_bone (clip, 1, NULL);
  g_assert_cmpuint (clip->bones->len, ==, 4);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 1, B_TRACK_ROTATION)), ==, 0);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 2, B_TRACK_ROTATION)), ==, 2);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 3, B_TRACK_ROTATION)), ==, 3);

  /* Stealing hands the tracks over; inserting them puts them back. */
  BBoneTracks stolen;
  BTrack *rotation = b_clip_track (clip, 3, B_TRACK_ROTATION);
  b_clip_steal_bone (clip, 3, &stolen);
  g_assert_cmpuint (clip->bones->len, ==, 3);
  g_assert_true (stolen.tracks[B_TRACK_ROTATION] == rotation);
  b_clip_insert_bone (clip, 0, &stolen);
  g_assert_true (b_clip_track (clip, 0, B_TRACK_ROTATION) == rotation);

  b_clip_remove_bone (clip, 0);
  g_assert_cmpuint (clip->bones->len, ==, 3);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 0, B_TRACK_ROTATION)), ==, 1);

  BTrack *replacement = b_track_new (B_TRACK_SCALE);
  b_clip_set_track (clip, 2, B_TRACK_SCALE, replacement);
  g_assert_true (b_clip_track (clip, 2, B_TRACK_SCALE) == replacement);
  BTrack *other = b_track_new (B_TRACK_SCALE);
  BTrack *old = b_clip_swap_track (clip, 2, B_TRACK_SCALE, other);
  g_assert_true (old == replacement);
  b_track_free (old);
}

static void
assert_clip_invalid (const BClip *clip, const BSkeleton *s, guint n, const char *expected)
{
  g_autofree char *message = NULL;
  g_assert_false (b_clip_validate_bones (clip, s, n, &message));
  g_assert_cmpstr (message, ==, expected);
}

static void
test_clip_validate (void)
{
  g_autoptr (BSkeleton) s = four_bones ();
  {
    g_autoptr (BClip) clip = keyed_clip ("walk", 4);
    g_assert_true (b_clip_validate_bones (clip, s, 0, NULL));
    g_array_index (b_clip_track (clip, 0, B_TRACK_ROTATION)->times, double, 0) = 0;
    g_array_index (b_clip_track (clip, 2, B_TRACK_ROTATION)->times, double, 2) = 0.5;
    assert_clip_invalid (
        clip, s, 0, "clip \"walk\": bone \"arm.L\": rotation key 2: time 0.5 is not after 0.5");
    assert_clip_invalid (clip, NULL, 4,
                         "clip \"walk\": bone 2: rotation key 2: time 0.5 is not after 0.5");
    g_autofree char *message = NULL;
    g_assert_false (b_clip_validate (clip, 4, &message));
    g_assert_cmpstr (message, ==,
                     "clip \"walk\": bone 2: rotation key 2: time 0.5 is not after 0.5");
  }
  {
    g_autoptr (BClip) clip = keyed_clip ("walk", 3);
    assert_clip_invalid (clip, s, 0, "clip \"walk\": tracks for 3 bones, the skeleton has 4");
  }
  {
    g_autoptr (BClip) clip = keyed_clip ("walk", 4);
    clip->duration = 0;
    assert_clip_invalid (clip, s, 0, "clip \"walk\": duration 0 is not a positive number");
    clip->duration = NAN;
    assert_clip_invalid (clip, s, 0, "clip \"walk\": duration nan is not a positive number");
    clip->duration = 1;
    clip->key_rate = -10;
    assert_clip_invalid (clip, s, 0, "clip \"walk\": key rate -10 is not a positive number");
    clip->key_rate = 10;
    b_clip_set_name (clip, "");
    assert_clip_invalid (clip, s, 0, "clip \"\": empty name");
  }
}

static void
test_clip_copy_equal (void)
{
  g_autoptr (BClip) clip = keyed_clip ("walk", 3);
  g_autoptr (BClip) copy = b_clip_copy (clip);

  g_assert_true (b_clip_equal (clip, copy));
  g_assert_true (b_clip_track (copy, 2, B_TRACK_ROTATION)
                 != b_clip_track (clip, 2, B_TRACK_ROTATION));
  b_track_remove_key (b_clip_track (copy, 2, B_TRACK_ROTATION), 0);
  g_assert_false (b_clip_equal (clip, copy));
  g_assert_cmpuint (b_track_n_keys (b_clip_track (clip, 2, B_TRACK_ROTATION)), ==, 3);

  g_autoptr (BClip) other = b_clip_copy (clip);
  other->loop = TRUE;
  g_assert_false (b_clip_equal (clip, other));
  other->loop = FALSE;
  other->key_rate = 30;
  g_assert_false (b_clip_equal (clip, other));
  other->key_rate = clip->key_rate;
  b_clip_set_name (other, "run");
  g_assert_false (b_clip_equal (clip, other));
}

/* Document */

static BDocument *
small_document (void)
{
  BDocument *doc = b_document_new ();
  b_document_add_bone (doc, "hip", -1, ORIGIN, ID, B_EULER_XYZ);
  b_document_add_bone (doc, "spine", 0, b_vec3 (0, 1, 0), ID, B_EULER_XYZ);
  b_document_add_clip (doc, keyed_clip ("walk", 2));
  b_document_add_clip (doc, keyed_clip ("wave", 2));
  return doc;
}

static void
test_document (void)
{
  g_autoptr (BDocument) doc = small_document ();

  g_assert_cmpuint (b_document_n_clips (doc), ==, 2);
  g_assert_cmpint (b_document_find_clip (doc, "wave"), ==, 1);
  g_assert_cmpint (b_document_find_clip (doc, "run"), ==, -1);
  g_assert_true (b_document_validate (doc, NULL));

  /* Bones added to the document get tracks in every clip. */
  g_assert_cmpuint (b_document_add_bone (doc, "head", 1, b_vec3 (0, 1, 0), ID, B_EULER_ZXY), ==, 2);
  for (guint c = 0; c < 2; c++)
    g_assert_cmpuint (b_document_clip (doc, c)->bones->len, ==, 3);
  g_assert_true (b_document_validate (doc, NULL));

  BBone bone = { .name = "pelvis", .parent = -1, .rest_rotation = ID, .rest_scale = { 1, 1, 1 } };
  b_document_insert_bone (doc, 0, &bone);
  g_assert_cmpuint (b_document_clip (doc, 1)->bones->len, ==, 4);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (b_document_clip (doc, 1), 0, B_TRACK_ROTATION)),
                    ==, 0);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (b_document_clip (doc, 1), 2, B_TRACK_ROTATION)),
                    ==, 2);
  g_assert_true (b_document_validate (doc, NULL));

  b_document_remove_bone (doc, 1);
  g_assert_cmpuint (b_skeleton_n_bones (doc->skeleton), ==, 3);
  g_assert_cmpuint (b_document_clip (doc, 0)->bones->len, ==, 3);
  g_assert_cmpuint (b_track_n_keys (b_clip_track (b_document_clip (doc, 0), 1, B_TRACK_ROTATION)),
                    ==, 2);
  g_assert_cmpint (b_skeleton_bone (doc->skeleton, 1)->parent, ==, -1);
  g_assert_true (b_document_validate (doc, NULL));
}

static void
test_document_validate (void)
{
  {
    g_autoptr (BDocument) doc = b_document_new ();
    g_autofree char *message = NULL;
    g_assert_false (b_document_validate (doc, &message));
    g_assert_cmpstr (message, ==, "the document has no clips");
  }
  {
    g_autoptr (BDocument) doc = small_document ();
    g_autofree char *message = NULL;
    b_clip_set_name (b_document_clip (doc, 1), "walk");
    g_assert_false (b_document_validate (doc, &message));
    g_assert_cmpstr (message, ==, "clip \"walk\": duplicate name (also clip 0)");
  }
  {
    g_autoptr (BDocument) doc = small_document ();
    g_autofree char *message = NULL;
    BTrack *t = b_clip_track (b_document_clip (doc, 1), 1, B_TRACK_TRANSLATION);
    b_track_key (t, 1)->value.v.y = INFINITY;
    g_assert_false (b_document_validate (doc, &message));
    g_assert_cmpstr (message, ==,
                     "clip \"wave\": bone \"spine\": translation key 1: value is not finite");
  }
  {
    g_autoptr (BDocument) doc = small_document ();
    g_autofree char *message = NULL;
    b_skeleton_set_name (doc->skeleton, 1, "hip");
    g_assert_false (b_document_validate (doc, &message));
    g_assert_cmpstr (message, ==, "bone 1 (\"hip\"): duplicate name (also bone 0)");
  }
}

static void
test_document_copy_equal (void)
{
  g_autoptr (BDocument) doc = small_document ();
  g_autoptr (BDocument) copy = b_document_copy (doc);

  g_assert_true (b_document_equal (doc, copy));
  b_clip_set_name (b_document_clip (copy, 0), "run");
  g_assert_false (b_document_equal (doc, copy));
  g_assert_cmpstr (b_document_clip (doc, 0)->name, ==, "walk");
  b_clip_set_name (b_document_clip (copy, 0), "walk");
  g_assert_true (b_document_equal (doc, copy));

  b_skeleton_bone (copy->skeleton, 0)->rest_rotation.w = nextafter (1, 0);
  g_assert_false (b_document_equal (doc, copy));
  b_skeleton_bone (copy->skeleton, 0)->rest_rotation.w = 1;
  g_assert_true (b_document_equal (doc, copy));

  g_ptr_array_remove_index (copy->clips, 1);
  g_assert_false (b_document_equal (doc, copy));
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/core/skeleton/add-find", test_add_find);
  g_test_add_func ("/core/skeleton/insert-remove", test_insert_remove);
  g_test_add_func ("/core/skeleton/set-parent/cycle", test_set_parent_cycle);
  g_test_add_func ("/core/skeleton/order/random", test_order_random);
  g_test_add_func ("/core/skeleton/validate", test_validate);
  g_test_add_func ("/core/skeleton/copy-equal", test_copy_equal);
  g_test_add_func ("/core/clip/basics", test_clip_basics);
  g_test_add_func ("/core/clip/snap", test_clip_snap);
  g_test_add_func ("/core/clip/bones", test_clip_bones);
  g_test_add_func ("/core/clip/validate", test_clip_validate);
  g_test_add_func ("/core/clip/copy-equal", test_clip_copy_equal);
  g_test_add_func ("/core/document/bones", test_document);
  g_test_add_func ("/core/document/validate", test_document_validate);
  g_test_add_func ("/core/document/copy-equal", test_document_copy_equal);

  return g_test_run ();
}
