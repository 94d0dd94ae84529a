/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The BVH scanner's out-of-line parts: locating errors, tokens, checked numbers. */
#include "config.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "bvh-scan.h"

double
b_bvh_strtod (const char *start, const char *end)
{
  char buffer[128];
  gsize n = end - start;
  g_autofree char *heap = n < sizeof buffer ? NULL : g_strndup (start, n);
  if (!heap)
    {
      memcpy (buffer, start, n);
      buffer[n] = '\0';
    }
  return g_ascii_strtod (heap ? heap : buffer, NULL);
}

/* Errors are rare: counting lines from the start when one happens keeps the read loop free
 * of line bookkeeping. */
void
b_bvh_locate (const BBvhScan *S, const char *ptr, guint *line, guint *column)
{
  const char *line_start = S->data;
  guint n = 1;
  for (const char *c = S->data; c < ptr; c++)
    if (*c == '\n')
      {
        n++;
        line_start = c + 1;
      }
  if (line_start == S->data && S->end - S->data >= 3 && memcmp (S->data, "\xEF\xBB\xBF", 3) == 0
      && ptr >= S->data + 3)
    line_start += 3;
  guint col = 1;
  for (const char *c = line_start; c < ptr; c++)
    if (((guchar) *c & 0xC0) != 0x80)
      col++;
  *line = n;
  *column = col;
}

guint
b_bvh_line_of (const BBvhScan *S, const char *ptr)
{
  guint line, column;
  b_bvh_locate (S, ptr, &line, &column);
  return line;
}

gboolean
b_bvh_fail (BBvhScan *S, const char *ptr, BIoError code, const char *format, ...)
{
  va_list args;
  va_start (args, format);
  g_autofree char *what = g_strdup_vprintf (format, args);
  va_end (args);
  guint line, column;
  b_bvh_locate (S, ptr, &line, &column);
  g_set_error (S->error, B_IO_ERROR, code, "%s:%u:%u: %s", S->path, line, column, what);
  return FALSE;
}

char *
b_bvh_token_text (const BBvhScan *S, const char *ptr)
{
  const char *e = ptr;
  while (e < S->end && !b_bvh_is_space (*e) && e - ptr < 40)
    e++;
  return g_utf8_make_valid (ptr, e - ptr);
}

/* "nan", "inf", "infinity" (any case, signed), "nan(...)" and MSVC's "1.#INF", "-1.#IND":
 * worth a clearer message than "expected a number". */
static gboolean
is_non_finite_word (const char *p, const char *end)
{
  if (p < end && (*p == '-' || *p == '+'))
    p++;
  const char *e = p;
  while (e < end && !b_bvh_is_space (*e))
    e++;
  gsize n = e - p;
  return (n == 3 && g_ascii_strncasecmp (p, "nan", 3) == 0)
         || (n == 3 && g_ascii_strncasecmp (p, "inf", 3) == 0)
         || (n == 8 && g_ascii_strncasecmp (p, "infinity", 8) == 0)
         || (n > 4 && g_ascii_strncasecmp (p, "nan(", 4) == 0)
         || (n > 2 && (guint) (p[0] - '0') < 10 && memchr (p, '#', n) != NULL);
}

gboolean
b_bvh_read_number (BBvhScan *S, const char **pp, const char *token_end, double *out)
{
  const char *p = *pp;
  const char *e = b_bvh_parse_number (p, S->end, out);
  gboolean whole = e != NULL && (token_end ? e == token_end : e == S->end || b_bvh_is_space (*e));
  if (G_LIKELY (whole && isfinite (*out)))
    {
      *pp = e;
      return TRUE;
    }
  g_autofree char *text = b_bvh_token_text (S, p);
  if (whole)
    return b_bvh_fail (S, p, B_IO_ERROR_INVALID, _ ("non-finite value “%s”"), text);
  if (is_non_finite_word (p, S->end))
    return b_bvh_fail (S, p, B_IO_ERROR_INVALID, _ ("non-finite value “%s”"), text);
  return b_bvh_fail (S, p, B_IO_ERROR_PARSE, _ ("expected a number, found “%s”"), text);
}

const char *
b_bvh_content_end (const BBvhScan *S, const char *p)
{
  while (p > S->data && b_bvh_is_blank (p[-1]))
    p--;
  return p;
}

const char *
b_bvh_next_token (BBvhScan *S, gsize *len)
{
  const char *p = S->p;
  while (p < S->end && b_bvh_is_space (*p))
    p++;
  const char *start = p;
  if (p < S->end && (*p == '{' || *p == '}'))
    p++;
  else
    while (p < S->end && !b_bvh_is_space (*p) && *p != '{' && *p != '}')
      p++;
  *len = p - start;
  S->p = p;
  return start;
}

const char *
b_bvh_next_token_on_line (BBvhScan *S, gsize *len)
{
  const char *p = S->p;
  while (p < S->end && b_bvh_is_blank (*p))
    p++;
  S->p = p;
  if (p == S->end || *p == '\n')
    {
      *len = 0;
      return b_bvh_content_end (S, p);
    }
  return b_bvh_next_token (S, len);
}

gboolean
b_bvh_match_word (BBvhScan *S, const char *word, gboolean newlines)
{
  const char *p = S->p;
  while (p < S->end && (newlines ? b_bvh_is_space (*p) : b_bvh_is_blank (*p)))
    p++;
  gsize n = strlen (word);
  if ((gsize) (S->end - p) < n || g_ascii_strncasecmp (p, word, n) != 0)
    {
      S->p = p;
      return FALSE;
    }
  S->p = p + n;
  return TRUE;
}
