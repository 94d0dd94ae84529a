/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Builds the demo scene through the model API and writes it as .broome text: to stdout, or
 * to the file given. data/demo.broome is its output, regenerated with
 *   _build/tests/io/make-demo data/demo.broome
 * and test-broome-file checks the committed file is still what this program writes.
 *
 * A humanoid of 21 bones in metres, Y up, facing +Z (its left is +X), rest pose a T-pose,
 * plus a three-bone "gimbal" marker beside it; clips keyed at 10 fps:
 *   walk    1 s loop: legs and arms swing in opposition, knees bend in the swing phase,
 *           the hips bob twice a cycle and twist against the chest;
 *   wave    2 s: the right arm rises, the forearm waves twice a second, the arm comes down;
 *   gimbal  Lander's case on the marker: identity at 0 s, XYZ (180, 0, 180) at 1 s, an
 *           "euler" segment between, so Euler lerp passes (90, 0, 90) at 0.5 s where slerp
 *           passes (0, 90, 0). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "broome-file.h"

#define KEY_RATE 10.0

typedef struct
{
  const char *name;
  const char *parent;
  double x, y, z;
  BEulerOrder order;
} BoneSpec;

static const BoneSpec skeleton[] = {
  { "hips", NULL, 0, 0.95, 0, B_EULER_XYZ },
  { "spine", "hips", 0, 0.10, 0, B_EULER_XYZ },
  { "chest", "spine", 0, 0.20, 0, B_EULER_XYZ },
  { "neck", "chest", 0, 0.22, 0, B_EULER_XYZ },
  { "head", "neck", 0, 0.10, 0, B_EULER_XYZ },
  /* Arms: lowered about Z first, then swung about the parent's X, hence ZYX. */
  { "shoulder_L", "chest", 0.03, 0.17, 0, B_EULER_XYZ },
  { "upper_arm_L", "shoulder_L", 0.15, 0, 0, B_EULER_ZYX },
  { "forearm_L", "upper_arm_L", 0.28, 0, 0, B_EULER_XYZ },
  { "hand_L", "forearm_L", 0.25, 0, 0, B_EULER_XYZ },
  { "shoulder_R", "chest", -0.03, 0.17, 0, B_EULER_XYZ },
  { "upper_arm_R", "shoulder_R", -0.15, 0, 0, B_EULER_ZYX },
  { "forearm_R", "upper_arm_R", -0.28, 0, 0, B_EULER_XYZ },
  { "hand_R", "forearm_R", -0.25, 0, 0, B_EULER_XYZ },
  { "thigh_L", "hips", 0.09, -0.05, 0, B_EULER_XYZ },
  { "shin_L", "thigh_L", 0, -0.42, 0, B_EULER_XYZ },
  { "foot_L", "shin_L", 0, -0.42, 0, B_EULER_XYZ },
  { "toe_L", "foot_L", 0, -0.06, 0.13, B_EULER_XYZ },
  { "thigh_R", "hips", -0.09, -0.05, 0, B_EULER_XYZ },
  { "shin_R", "thigh_R", 0, -0.42, 0, B_EULER_XYZ },
  { "foot_R", "shin_R", 0, -0.42, 0, B_EULER_XYZ },
  { "toe_R", "foot_R", 0, -0.06, 0.13, B_EULER_XYZ },
  /* The marker: a nose along +Z and an up stick along +Y show heading and roll. */
  { "gimbal", NULL, 1.0, 1.0, 0, B_EULER_XYZ },
  { "gimbal_nose", "gimbal", 0, 0, 0.3, B_EULER_XYZ },
  { "gimbal_up", "gimbal", 0, 0.15, 0, B_EULER_XYZ },
};

/* Angles are rounded to 0.01 degree, lengths to 0.1 mm and quaternion components to 1e-12,
 * so that the file reads easily and does not change with the last bit of the C library's sin
 * and cos or of the Euler code (a quaternion 1e-12 off unit length is loaded as it is). */
static double
deg (double d)
{
  /* + 0.0 turns -0 into 0: the sign of a zero is the first thing to differ between
   * implementations. */
  return round (d * 100) / 100 * (G_PI / 180) + 0.0;
}

static double
metres (double m)
{
  return round (m * 10000) / 10000 + 0.0;
}

static BQuat
rounded (BQuat q)
{
  return b_quat (round (q.x * 1e12) / 1e12 + 0.0, round (q.y * 1e12) / 1e12 + 0.0,
                 round (q.z * 1e12) / 1e12 + 0.0, round (q.w * 1e12) / 1e12 + 0.0);
}

static int
bone (const BDocument *doc, const char *name)
{
  int b = b_skeleton_find (doc->skeleton, name);
  g_assert (b >= 0);
  return b;
}

/* A rotation key typed as Euler degrees in the bone's order, kept as the key's hint. */
static void
key_euler (BDocument *doc, BClip *clip, const char *name, double t, double a, double b,
           double c, BInterp interp)
{
  int i = bone (doc, name);
  BEulerOrder order = b_skeleton_bone (doc->skeleton, (guint) i)->order;
  BEuler e = b_euler (deg (a), deg (b), deg (c));
  BKey key = b_key_rotation (b_euler_to_quat (e, order));

  key.hint = e;
  key.has_hint = TRUE;
  key.interp = (guint8) interp;
  BTrack *track = b_clip_track (clip, (guint) i, B_TRACK_ROTATION);
  guint k = b_track_set_key (track, t, &key);
  /* After b_track_set_key has normalized it and chosen its hemisphere. */
  b_track_key (track, k)->value.q = rounded (b_track_key (track, k)->value.q);
}

static void
key_translation (BDocument *doc, BClip *clip, const char *name, double t, double x, double y,
                 double z)
{
  BKey key = b_key_vector (b_vec3 (metres (x), metres (y), metres (z)));
  b_track_set_key (b_clip_track (clip, (guint) bone (doc, name), B_TRACK_TRANSLATION), t, &key);
}

static void
add_walk (BDocument *doc)
{
  BClip *clip = b_clip_new ("walk", 1.0, KEY_RATE, b_skeleton_n_bones (doc->skeleton));

  clip->loop = TRUE;
  /* The key at 1 s equals the one at 0 s, so the loop closes smoothly. */
  for (int i = 0; i <= 10; i++)
    {
      double t = i / KEY_RATE, p = 2 * G_PI * t;
      double s = sin (p), c = cos (p);
      /* Left leg forward at 0 s (negative X swings a hanging limb forward). */
      double thigh_l = -25 * c, thigh_r = 25 * c;
      /* Knees bend while the leg swings forward. */
      double knee_l = 5 + 35 * MAX (0, -s), knee_r = 5 + 35 * MAX (0, s);

      key_translation (doc, clip, "hips", t, 0.015 * s, 0.95 - 0.02 * cos (2 * p), 0);
      key_euler (doc, clip, "hips", t, 0, 6 * s, 0, B_INTERP_SLERP);
      key_euler (doc, clip, "chest", t, 0, -8 * s, 0, B_INTERP_SLERP);
      key_euler (doc, clip, "head", t, 3 * sin (2 * p), 2 * s, 0, B_INTERP_SLERP);
      key_euler (doc, clip, "thigh_L", t, thigh_l, 0, 0, B_INTERP_CUBIC);
      key_euler (doc, clip, "thigh_R", t, thigh_r, 0, 0, B_INTERP_CUBIC);
      key_euler (doc, clip, "shin_L", t, knee_l, 0, 0, B_INTERP_SLERP);
      key_euler (doc, clip, "shin_R", t, knee_r, 0, 0, B_INTERP_SLERP);
      key_euler (doc, clip, "foot_L", t, -0.8 * (thigh_l + knee_l), 0, 0, B_INTERP_SLERP);
      key_euler (doc, clip, "foot_R", t, -0.8 * (thigh_r + knee_r), 0, 0, B_INTERP_SLERP);
      /* Arms hang (lowered 75 degrees) and swing against the legs; elbows bend more when
       * the arm is forward. */
      key_euler (doc, clip, "upper_arm_L", t, -75, 0, 20 * c, B_INTERP_CUBIC);
      key_euler (doc, clip, "upper_arm_R", t, 75, 0, -20 * c, B_INTERP_CUBIC);
      key_euler (doc, clip, "forearm_L", t, 0, -(15 + 15 * MAX (0, -c)), 0, B_INTERP_SLERP);
      key_euler (doc, clip, "forearm_R", t, 0, 15 + 15 * MAX (0, c), 0, B_INTERP_SLERP);
    }
  b_document_add_clip (doc, clip);
}

/* 0 -> 1 over [a, b], smoothly. */
static double
smooth (double t, double a, double b)
{
  double x = CLAMP ((t - a) / (b - a), 0, 1);
  return x * x * (3 - 2 * x);
}

static void
add_wave (BDocument *doc)
{
  BClip *clip = b_clip_new ("wave", 2.0, KEY_RATE, b_skeleton_n_bones (doc->skeleton));

  key_translation (doc, clip, "hips", 0, 0, 0.95, 0);
  key_euler (doc, clip, "upper_arm_L", 0, -75, 0, 0, B_INTERP_SLERP);
  key_euler (doc, clip, "forearm_L", 0, 0, -10, 0, B_INTERP_SLERP);
  for (int i = 0; i <= 20; i++)
    {
      double t = i / KEY_RATE;
      double up = smooth (t, 0, 0.5) - smooth (t, 1.5, 2.0);
      /* Two waves a second while the arm is up. */
      double waving = smooth (t, 0.3, 0.6) - smooth (t, 1.4, 1.7);
      double wave = 25 * sin (2 * G_PI * 2 * (t - 0.5)) * waving;

      /* From hanging (75 down) to 30 degrees above the horizontal. */
      key_euler (doc, clip, "upper_arm_R", t, 75 - 105 * up, 0, -10 * up, B_INTERP_SLERP);
      key_euler (doc, clip, "forearm_R", t, 0, 0, -80 * up + wave, B_INTERP_SLERP);
      key_euler (doc, clip, "hand_R", t, 0, 0, 0.5 * wave, B_INTERP_SLERP);
      key_euler (doc, clip, "head", t, 0, 10 * up, -5 * up, B_INTERP_SLERP);
    }
  b_document_add_clip (doc, clip);
}

static void
add_gimbal (BDocument *doc)
{
  BClip *clip = b_clip_new ("gimbal", 1.0, KEY_RATE, b_skeleton_n_bones (doc->skeleton));

  key_euler (doc, clip, "gimbal", 0, 0, 0, 0, B_INTERP_EULER);
  key_euler (doc, clip, "gimbal", 1, 180, 0, 180, B_INTERP_SLERP);
  b_document_add_clip (doc, clip);
}

static BDocument *
make_demo (void)
{
  BDocument *doc = b_document_new ();

  for (guint i = 0; i < G_N_ELEMENTS (skeleton); i++)
    {
      const BoneSpec *s = &skeleton[i];
      int parent = s->parent != NULL ? bone (doc, s->parent) : -1;
      b_document_add_bone (doc, s->name, parent, b_vec3 (s->x, s->y, s->z), b_quat_identity (),
                           s->order);
    }
  add_walk (doc);
  add_wave (doc);
  add_gimbal (doc);
  return doc;
}

int
main (int argc, char **argv)
{
  g_autoptr (BDocument) doc = make_demo ();
  g_autoptr (GError) error = NULL;
  g_autofree char *message = NULL;

  if (argc > 2)
    {
      fprintf (stderr, "usage: %s [OUT.broome]\n", argv[0]);
      return 2;
    }
  if (!b_document_validate (doc, &message))
    {
      fprintf (stderr, "%s: the demo scene is invalid: %s\n", argv[0], message);
      return 1;
    }
  if (argc == 2)
    {
      if (!b_broome_save (doc, argv[1], &error))
        {
          fprintf (stderr, "%s: %s\n", argv[0], error->message);
          return 1;
        }
      return 0;
    }
  g_autofree char *text = b_broome_to_string (doc);
  return fputs (text, stdout) >= 0 && fflush (stdout) == 0 ? 0 : 1;
}
