/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The BVH reader's scanner (private to bvh-import.c): tokens and numbers read in place from
 * the buffer, and errors located as FILE:LINE:COLUMN. */
#pragma once

#include <string.h>

#include "io.h"

G_BEGIN_DECLS

typedef struct
{
  const char *path; /* for messages */
  const char *data; /* the whole buffer, for locating */
  const char *p;    /* the read position */
  const char *end;
  GError **error;
} BBvhScan;

static inline gboolean
b_bvh_is_blank (char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

static inline gboolean
b_bvh_is_space (char c)
{
  return b_bvh_is_blank (c) || c == '\n';
}

/* g_ascii_strtod on [start, end), which need not be NUL-terminated. */
double b_bvh_strtod (const char *start, const char *end);

/* A decimal number at p: [+-] digits [. digits] [(e|E) [+-] digits], at least one digit.
 * Returns the end, or NULL when p does not start one. With up to 15 significant digits and
 * a power of ten up to 22 (every mocap number) one correctly rounded multiply or divide gives
 * the correctly rounded result (Clinger's fast path); anything else goes to g_ascii_strtod.
 * Inline: this is the inner loop of the import. */
static inline const char *
b_bvh_parse_number (const char *p, const char *end, double *out)
{
  static const double pow10[] = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
  };
  const char *start = p;
  gboolean negative = FALSE;
  if (p < end && (*p == '-' || *p == '+'))
    negative = *p++ == '-';
  guint64 mantissa = 0;
  int digits = 0, exponent = 0;
  gboolean any = FALSE;
  for (; p < end && (guint) (*p - '0') < 10; p++)
    {
      any = TRUE;
      if (mantissa != 0 || *p != '0')
        {
          if (digits < 19)
            mantissa = mantissa * 10 + (guint) (*p - '0');
          digits++;
        }
    }
  if (p < end && *p == '.')
    for (p++; p < end && (guint) (*p - '0') < 10; p++)
      {
        any = TRUE;
        if (mantissa != 0 || *p != '0')
          {
            if (digits < 19)
              mantissa = mantissa * 10 + (guint) (*p - '0');
            digits++;
          }
        exponent--;
      }
  if (!any)
    return NULL;
  if (p < end && (*p == 'e' || *p == 'E'))
    {
      const char *q = p + 1;
      gboolean exp_negative = FALSE;
      if (q < end && (*q == '-' || *q == '+'))
        exp_negative = *q++ == '-';
      if (q >= end || (guint) (*q - '0') >= 10)
        return NULL;
      int e = 0;
      for (; q < end && (guint) (*q - '0') < 10; q++)
        if (e < 100000)
          e = e * 10 + (*q - '0');
      exponent += exp_negative ? -e : e;
      p = q;
    }
  if (mantissa == 0)
    *out = negative ? -0.0 : 0.0;
  else if (digits <= 15 && exponent >= -22 && exponent <= 22)
    {
      double v = (double) mantissa;
      v = exponent < 0 ? v / pow10[-exponent] : v * pow10[exponent];
      *out = negative ? -v : v;
    }
  else
    *out = b_bvh_strtod (start, p);
  return p;
}

/* Line and column (characters from 1, a tab is one; a BOM is not counted) of ptr. */
void b_bvh_locate (const BBvhScan *S, const char *ptr, guint *line, guint *column);
guint b_bvh_line_of (const BBvhScan *S, const char *ptr);
/* Sets S->error to "PATH:LINE:COLUMN: what" at ptr; returns FALSE. */
gboolean b_bvh_fail (BBvhScan *S, const char *ptr, BIoError code, const char *format, ...)
    G_GNUC_PRINTF (4, 5);
/* The token at ptr for a message: up to the next blank, at most 40 bytes, valid UTF-8. */
char *b_bvh_token_text (const BBvhScan *S, const char *ptr);

/* A finite number at *pp that must end at token_end (a token from b_bvh_next_token, which
 * also ends at braces) or, when that is NULL, at a blank, a newline or the end. Advances *pp
 * or fails with a located error. */
gboolean b_bvh_read_number (BBvhScan *S, const char **pp, const char *token_end, double *out);
/* The next token from S->p: "{", "}" or a run of other non-blank characters; len 0 at the
 * end. */
const char *b_bvh_next_token (BBvhScan *S, gsize *len);
/* Where the text of the line holding p ends, blanks (and a CR) before p skipped: the place
 * "something is missing at the end of the line" errors point at. */
const char *b_bvh_content_end (const BBvhScan *S, const char *p);
/* Like b_bvh_next_token, but len 0 at the end of the line (S->p then stays on it, and the
 * pointer returned is b_bvh_content_end there). */
const char *b_bvh_next_token_on_line (BBvhScan *S, gsize *len);
/* Skips blanks (and newlines when asked), then matches word case-insensitively. */
gboolean b_bvh_match_word (BBvhScan *S, const char *word, gboolean newlines);

static inline gboolean
b_bvh_token_is (const char *tok, gsize len, const char *word)
{
  return len == strlen (word) && g_ascii_strncasecmp (tok, word, len) == 0;
}

G_END_DECLS
