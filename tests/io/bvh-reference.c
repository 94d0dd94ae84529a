/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The tests' independent BVH evaluator: the text split at whitespace, parsed by recursive
 * descent, every frame evaluated with plain 3x3 matrices. Slow and simple on purpose. */
#include "bvh-reference.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct
{
  char **tokens;
  guint n, i;
  GArray *joints;
  guint n_channels;
  char *error;
} Reader;

static const char *
next (Reader *r)
{
  return r->i < r->n ? r->tokens[r->i++] : NULL;
}

static gboolean
is (const char *token, const char *word)
{
  return token != NULL && g_ascii_strcasecmp (token, word) == 0;
}

static gboolean
number (Reader *r, double *out)
{
  const char *t = next (r);
  char *end = NULL;
  if (t != NULL)
    *out = strtod (t, &end);
  if (t == NULL || end == t || *end != '\0' || !isfinite (*out))
    {
      r->error = g_strdup_printf ("token %u: expected a number, found %s", r->i, t ? t : "the end");
      return FALSE;
    }
  return TRUE;
}

static gboolean
joint (Reader *r, int parent, const char *name, gboolean end_site)
{
  BvhRefJoint j = { 0 };
  j.name = end_site ? NULL : g_strdup (name);
  j.parent = parent;
  j.end_site = end_site;
  int self = (int) r->joints->len;
  g_array_append_val (r->joints, j);
  if (!is (next (r), "{"))
    {
      r->error = g_strdup_printf ("token %u: expected {", r->i);
      return FALSE;
    }
  for (;;)
    {
      const char *t = next (r);
      BvhRefJoint *me = &g_array_index (r->joints, BvhRefJoint, self);
      if (t == NULL)
        {
          r->error = g_strdup ("unexpected end in the hierarchy");
          return FALSE;
        }
      if (is (t, "}"))
        return TRUE;
      if (is (t, "OFFSET"))
        {
          for (int k = 0; k < 3; k++)
            if (!number (r, &me->offset[k]))
              return FALSE;
        }
      else if (is (t, "CHANNELS"))
        {
          const char *count = next (r);
          me->n_channels = count ? atoi (count) : -1;
          if (me->n_channels < 0 || me->n_channels > 6)
            {
              r->error = g_strdup ("bad channel count");
              return FALSE;
            }
          for (int k = 0; k < me->n_channels; k++)
            {
              const char *c = next (r);
              if (c == NULL || strlen (c) != 9
                  || (g_ascii_strcasecmp (c + 1, "position") != 0
                      && g_ascii_strcasecmp (c + 1, "rotation") != 0))
                {
                  r->error = g_strdup_printf ("bad channel %s", c ? c : "(end)");
                  return FALSE;
                }
              me->kind[k] = g_ascii_tolower (c[1]) == 'p' ? 'p' : 'r';
              me->axis[k] = g_ascii_toupper (c[0]) - 'X';
              if (me->axis[k] < 0 || me->axis[k] > 2)
                {
                  r->error = g_strdup_printf ("bad channel %s", c);
                  return FALSE;
                }
            }
          r->n_channels += me->n_channels;
        }
      else if (is (t, "JOINT"))
        {
          const char *child = next (r);
          if (!joint (r, self, child, FALSE))
            return FALSE;
        }
      else if (is (t, "End"))
        {
          if (!is (next (r), "Site") || !joint (r, self, NULL, TRUE))
            return FALSE;
        }
      else
        {
          r->error = g_strdup_printf ("unexpected %s in the hierarchy", t);
          return FALSE;
        }
    }
}

static void
clear_joint (gpointer data)
{
  g_free (((BvhRefJoint *) data)->name);
}

BvhRef *
bvh_ref_parse (const char *text, char **error)
{
  Reader r = { 0 };
  /* Only whitespace separates tokens here (the importer also splits at braces). */
  GPtrArray *tokens = g_ptr_array_new ();
  g_auto (GStrv) pieces = g_strsplit_set (text, " \t\r\n", -1);
  for (guint i = 0; pieces[i]; i++)
    if (pieces[i][0] != '\0')
      g_ptr_array_add (tokens, pieces[i]);
  r.n = tokens->len;
  g_ptr_array_add (tokens, NULL);
  r.tokens = (char **) g_ptr_array_free (tokens, FALSE);
  r.joints = g_array_new (FALSE, TRUE, sizeof (BvhRefJoint));
  g_array_set_clear_func (r.joints, clear_joint);

  BvhRef *ref = NULL;
  /* A byte order mark sticks to the first token. */
  const char *first = next (&r);
  if (first && g_str_has_prefix (first, "\xEF\xBB\xBF"))
    first += 3;
  if (!is (first, "HIERARCHY"))
    r.error = g_strdup ("no HIERARCHY");
  while (!r.error)
    {
      const char *t = next (&r);
      if (is (t, "ROOT"))
        {
          const char *name = next (&r);
          joint (&r, -1, name, FALSE);
        }
      else if (is (t, "MOTION"))
        break;
      else
        r.error = g_strdup_printf ("unexpected %s", t ? t : "end");
    }
  double frames = 0, frame_time = 0;
  if (!r.error)
    {
      if (!is (next (&r), "Frames:") || !number (&r, &frames) || !is (next (&r), "Frame")
          || !is (next (&r), "Time:") || !number (&r, &frame_time))
        {
          if (!r.error)
            r.error = g_strdup ("bad MOTION header");
        }
    }
  if (!r.error)
    {
      ref = g_new0 (BvhRef, 1);
      ref->n_frames = (guint) frames;
      ref->frame_time = frame_time;
      ref->n_channels = r.n_channels;
      ref->values = g_new0 (double, (gsize) ref->n_frames * ref->n_channels + 1);
      for (gsize k = 0; k < (gsize) ref->n_frames * ref->n_channels && !r.error; k++)
        number (&r, &ref->values[k]);
      if (!r.error && r.i != r.n)
        r.error = g_strdup ("values after the last frame");
    }
  if (r.error)
    {
      if (ref)
        g_free (ref->values);
      g_clear_pointer (&ref, g_free);
      *error = r.error;
      g_array_unref (r.joints);
    }
  else
    {
      ref->n_joints = r.joints->len;
      g_array_set_clear_func (r.joints, NULL);
      ref->joints = (BvhRefJoint *) g_array_free (r.joints, FALSE);
    }
  g_free (r.tokens);
  return ref;
}

void
bvh_ref_free (BvhRef *ref)
{
  if (!ref)
    return;
  for (guint i = 0; i < ref->n_joints; i++)
    g_free (ref->joints[i].name);
  g_free (ref->joints);
  g_free (ref->values);
  g_free (ref);
}

static guint
first_channel (const BvhRef *ref, guint joint)
{
  guint c = 0;
  for (guint i = 0; i < joint; i++)
    c += ref->joints[i].n_channels;
  return c;
}

double
bvh_ref_value (const BvhRef *ref, guint frame, guint joint, int channel)
{
  return ref->values[(gsize) frame * ref->n_channels + first_channel (ref, joint) + channel];
}

static void
mat_mul (const double *a, const double *b, double *out)
{
  double m[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      m[i * 3 + j]
          = a[i * 3 + 0] * b[0 * 3 + j] + a[i * 3 + 1] * b[1 * 3 + j] + a[i * 3 + 2] * b[2 * 3 + j];
  memcpy (out, m, sizeof m);
}

static void
axis_matrix (int axis, double degrees, double *m)
{
  double a = degrees * M_PI / 180.0, c = cos (a), s = sin (a);
  static const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  memcpy (m, identity, sizeof identity);
  int u = (axis + 1) % 3, v = (axis + 2) % 3; /* X: (y, z), Y: (z, x), Z: (x, y) */
  m[u * 3 + u] = c;
  m[u * 3 + v] = -s;
  m[v * 3 + u] = s;
  m[v * 3 + v] = c;
}

void
bvh_ref_pose (const BvhRef *ref, guint frame, double *world_position, double *local_rotation,
              double *world_rotation)
{
  g_autofree double *world = g_new (double, ref->n_joints * 9);
  const double *values = ref->values + (gsize) frame * ref->n_channels;
  guint c = 0;
  for (guint i = 0; i < ref->n_joints; i++)
    {
      const BvhRefJoint *j = &ref->joints[i];
      double r[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
      double t[3] = { j->offset[0], j->offset[1], j->offset[2] };
      for (int k = 0; k < j->n_channels; k++, c++)
        {
          if (j->kind[k] == 'p')
            t[j->axis[k]] += values[c];
          else
            {
              double m[9];
              axis_matrix (j->axis[k], values[c], m);
              mat_mul (r, m, r); /* listed first is outermost */
            }
        }
      memcpy (local_rotation + i * 9, r, sizeof r);
      double *w = world + i * 9, *p = world_position + i * 3;
      if (j->parent < 0)
        {
          memcpy (w, r, sizeof r);
          memcpy (p, t, sizeof t);
        }
      else
        {
          const double *pw = world + j->parent * 9, *pp = world_position + j->parent * 3;
          mat_mul (pw, r, w);
          for (int a = 0; a < 3; a++)
            p[a] = pp[a] + pw[a * 3 + 0] * t[0] + pw[a * 3 + 1] * t[1] + pw[a * 3 + 2] * t[2];
        }
    }
  if (world_rotation)
    memcpy (world_rotation, world, sizeof (double) * ref->n_joints * 9);
}
