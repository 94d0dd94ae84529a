/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The depth-tested lines of one view: a connected run of segments of one width (the motion
 * trail, a point per frame of the clip) simplified in the view's pixels, so that a long trail
 * costs primitives in proportion to its visible detail, not to its length. Colour does not
 * break a run: the path is simplified as one, and a kept segment is cut where the colour of the
 * segments it stands for changes (the trail's before and after), so that moving that boundary
 * changes only the segment it lies in. */
#include "config.h"

#include <string.h>

#include "renderer-private.h"

/* How far, in framebuffer pixels, a dropped point may be from the simplified path: well under
 * the antialiased edge of the thinnest line. */
#define TOLERANCE 0.25

/* Projected points behind this w are not simplified (the line shader clips their segments). */
#define NEAR_W 1e-5

#define F B_LINE_INSTANCE_FLOATS

static gboolean
continues (const float *prev, const float *next)
{
  /* the start where the last one ended, in the same width */
  return memcmp (prev + 3, next, 3 * sizeof (float)) == 0 && prev[10] == next[10];
}

static gboolean
same_color (const float *a, const float *b)
{
  return memcmp (a + 6, b + 6, 4 * sizeof (float)) == 0;
}

static void
append_segment (GArray *out, const float *a, const float *b, const float *style)
{
  float f[F];

  memcpy (f, a, 3 * sizeof (float));
  memcpy (f + 3, b, 3 * sizeof (float));
  memcpy (f + 6, style, 5 * sizeof (float));
  g_array_append_vals (out, f, F);
}

/* The kept span from point lo to point hi of a run (segment k goes from point k to k + 1): one
 * segment, or one per stretch of segments of one colour. */
static void
append_span (GArray *out, const float *run, guint lo, guint hi)
{
  guint start = lo;

  for (guint k = lo + 1; k <= hi; k++)
    if (k == hi || !same_color (run + start * F, run + k * F))
      {
        append_segment (out, run + start * F, run + (k - 1) * F + 3, run + start * F + 6);
        start = k;
      }
}

/* Squared distance from p to the segment a-b, all in pixels. */
static double
segment_distance2 (const float *p, const float *a, const float *b)
{
  double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy, t = 0, ex, ey;

  if (len2 > 0)
    t = CLAMP (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0);
  ex = p[0] - (a[0] + t * dx);
  ey = p[1] - (a[1] + t * dy);
  return ex * ex + ey * ey;
}

/* Douglas-Peucker over the n + 1 points of a run of n segments, with an explicit stack (a run
 * has a point per frame of the clip). */
static void
simplify_run (BRenderer *r, const float *run, guint n, const BMat4 *m, int width, int height)
{
  float *pts;
  guint *stack;

  g_array_set_size (r->view_points, 3 * (n + 1));
  pts = (float *) r->view_points->data;
  for (guint k = 0; k <= n; k++)
    {
      const float *p = k == 0 ? run : run + (k - 1) * F + 3;
      double clip[4];

      for (int row = 0; row < 4; row++)
        clip[row] = m->m[row][0] * p[0] + m->m[row][1] * p[1] + m->m[row][2] * p[2] + m->m[row][3];
      if (!(clip[3] > NEAR_W))
        {
          /* Partly behind the eye: every segment as it is. */
          for (guint i = 0; i < n; i++)
            g_array_append_vals (r->view_lines, run + i * F, F);
          return;
        }
      pts[3 * k] = (float) (clip[0] / clip[3] * width * 0.5);
      pts[3 * k + 1] = (float) (clip[1] / clip[3] * height * 0.5);
      pts[3 * k + 2] = k == 0 || k == n;
    }

  g_array_set_size (r->view_stack, 0);
  {
    guint span[2] = { 0, n };

    g_array_append_vals (r->view_stack, span, 2);
  }
  while (r->view_stack->len > 0)
    {
      guint lo, hi, worst = 0;
      double worst_d = TOLERANCE * TOLERANCE;

      stack = (guint *) r->view_stack->data;
      lo = stack[r->view_stack->len - 2];
      hi = stack[r->view_stack->len - 1];
      g_array_set_size (r->view_stack, r->view_stack->len - 2);
      for (guint k = lo + 1; k < hi; k++)
        {
          double d = segment_distance2 (pts + 3 * k, pts + 3 * lo, pts + 3 * hi);

          if (d > worst_d)
            {
              worst_d = d;
              worst = k;
            }
        }
      if (worst != 0)
        {
          guint spans[4] = { lo, worst, worst, hi };

          pts[3 * worst + 2] = 1;
          g_array_append_vals (r->view_stack, spans, 4);
        }
    }

  {
    guint last = 0;

    for (guint k = 1; k <= n; k++)
      if (pts[3 * k + 2] != 0)
        {
          append_span (r->view_lines, run, last, k);
          last = k;
        }
  }
}

guint
b_renderer_simplify_lines (BRenderer *r, const float *lines, guint count,
                           const BMat4 *view_proj, int width, int height)
{
  g_array_set_size (r->view_lines, 0);
  for (guint i = 0; i < count;)
    {
      guint j = i + 1;

      while (j < count && continues (lines + (j - 1) * F, lines + j * F))
        j++;
      if (j - i == 1)
        g_array_append_vals (r->view_lines, lines + i * F, F);
      else
        simplify_run (r, lines + i * F, j - i, view_proj, width, height);
      i = j;
    }
  return r->view_lines->len / F;
}
