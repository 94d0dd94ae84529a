/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A small JSON tokenizer that walks the text cJSON parses, to check it strictly and to find
 * where a value sits, plus exact number and string output. */
#include "json-locate.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

/* cJSON copies a number into a 64-byte buffer; a longer one would be cut and misread. */
#define MAX_NUMBER_LENGTH 63

static gsize
bom_length (const char *text, gsize length)
{
  return length >= 3 && memcmp (text, "\xef\xbb\xbf", 3) == 0 ? 3 : 0;
}

void
b_json_position (const char *text, gsize length, gsize offset, guint *line, guint *column)
{
  gsize start = bom_length (text, length);
  guint l = 1, c = 1;

  offset = MIN (offset, length);
  for (gsize i = start; i < offset; i++)
    {
      guchar ch = (guchar) text[i];
      if (ch == '\n')
        {
          l++;
          c = 1;
        }
      else if ((ch & 0xc0) != 0x80) /* count characters, not continuation bytes */
        c++;
    }
  *line = l;
  *column = c;
}

/* The tokenizer. The same string reader serves the strict check and the lookup; on text that
 * passed the check it cannot fail. */
typedef struct
{
  const char *text;
  gsize length;
  gsize pos;
  guint max_depth;
  GString *pointer;
  BIoError code;
  gsize error_offset;
  char *error_message;
  guint n_values; /* counted against B_IO_MAX_JSON_VALUES */
} Scanner;

static gboolean G_GNUC_PRINTF (4, 5)
fail (Scanner *s, BIoError code, gsize offset, const char *format, ...)
{
  va_list args;

  if (s->error_message != NULL)
    return FALSE;
  va_start (args, format);
  s->error_message = g_strdup_vprintf (format, args);
  va_end (args);
  s->code = code;
  s->error_offset = offset;
  return FALSE;
}

static void
skip_ws (Scanner *s)
{
  while (s->pos < s->length)
    {
      char c = s->text[s->pos];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
        break;
      s->pos++;
    }
}

static int
hex_value (char c)
{
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

/* Reads \uXXXX at s->pos (pointing at the backslash). */
static gboolean
read_u_escape (Scanner *s, gunichar *out)
{
  gunichar v = 0;

  if (s->pos + 6 > s->length || s->text[s->pos + 1] != 'u')
    return FALSE;
  for (int i = 0; i < 4; i++)
    {
      int h = hex_value (s->text[s->pos + 2 + i]);
      if (h < 0)
        return FALSE;
      v = v * 16 + (gunichar) h;
    }
  *out = v;
  return TRUE;
}

/* s->pos at the opening quote; leaves it after the closing one. Appends the decoded string to
 * out when not NULL. */
static gboolean
scan_string (Scanner *s, GString *out)
{
  gsize start = s->pos;

  s->pos++;
  for (;;)
    {
      if (s->pos >= s->length)
        return fail (s, B_IO_ERROR_PARSE, start, _("unterminated string"));
      guchar c = (guchar) s->text[s->pos];
      if (c == '"')
        {
          s->pos++;
          return TRUE;
        }
      if (c < 0x20)
        return fail (s, B_IO_ERROR_PARSE, s->pos,
                     _("control character in a string (write it as an escape such as \\n)"));
      if (c != '\\')
        {
          if (out != NULL)
            g_string_append_c (out, (char) c);
          s->pos++;
          continue;
        }
      if (s->pos + 1 >= s->length)
        return fail (s, B_IO_ERROR_PARSE, start, _("unterminated string"));
      char e = s->text[s->pos + 1];
      const char *simple = strchr ("\"\\/bfnrt", e);
      if (e != '\0' && simple != NULL)
        {
          if (out != NULL)
            g_string_append_c (out, "\"\\/\b\f\n\r\t"[simple - "\"\\/bfnrt"]);
          s->pos += 2;
          continue;
        }
      gunichar u;
      if (!read_u_escape (s, &u))
        return fail (s, B_IO_ERROR_PARSE, s->pos,
                     _("invalid escape (expected one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t "
                       "\\uXXXX)"));
      gsize escape_at = s->pos;
      s->pos += 6;
      if (u == 0)
        return fail (s, B_IO_ERROR_PARSE, escape_at, _("\\u0000 is not allowed in a string"));
      if (u >= 0xdc00 && u <= 0xdfff)
        return fail (s, B_IO_ERROR_PARSE, escape_at, _("unpaired UTF-16 surrogate escape"));
      if (u >= 0xd800 && u <= 0xdbff)
        {
          gunichar low;
          if (s->pos >= s->length || s->text[s->pos] != '\\' || !read_u_escape (s, &low)
              || low < 0xdc00 || low > 0xdfff)
            return fail (s, B_IO_ERROR_PARSE, escape_at, _("unpaired UTF-16 surrogate escape"));
          s->pos += 6;
          u = 0x10000 + ((u - 0xd800) << 10) + (low - 0xdc00);
        }
      if (out != NULL)
        g_string_append_unichar (out, u);
    }
}

static gboolean
is_digit (Scanner *s)
{
  return s->pos < s->length && s->text[s->pos] >= '0' && s->text[s->pos] <= '9';
}

/* -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)? */
static gboolean
scan_number (Scanner *s)
{
  gsize start = s->pos;

  if (s->text[s->pos] == '-')
    s->pos++;
  if (!is_digit (s))
    return fail (s, B_IO_ERROR_PARSE, start, _("invalid number"));
  if (s->text[s->pos] == '0')
    {
      s->pos++;
      if (is_digit (s))
        return fail (s, B_IO_ERROR_PARSE, start, _("invalid number (leading zero)"));
    }
  else
    while (is_digit (s))
      s->pos++;
  if (s->pos < s->length && s->text[s->pos] == '.')
    {
      s->pos++;
      if (!is_digit (s))
        return fail (s, B_IO_ERROR_PARSE, start, _("invalid number (no digit after '.')"));
      while (is_digit (s))
        s->pos++;
    }
  if (s->pos < s->length && (s->text[s->pos] == 'e' || s->text[s->pos] == 'E'))
    {
      s->pos++;
      if (s->pos < s->length && (s->text[s->pos] == '+' || s->text[s->pos] == '-'))
        s->pos++;
      if (!is_digit (s))
        return fail (s, B_IO_ERROR_PARSE, start, _("invalid number (no digit in the exponent)"));
      while (is_digit (s))
        s->pos++;
    }
  if (s->pos - start > MAX_NUMBER_LENGTH)
    return fail (s, B_IO_ERROR_LIMIT, start, _("number longer than %d characters"),
                 MAX_NUMBER_LENGTH);
  return TRUE;
}

static gboolean
scan_literal (Scanner *s, const char *word)
{
  gsize n = strlen (word);

  if (s->pos + n > s->length || memcmp (s->text + s->pos, word, n) != 0)
    return fail (s, B_IO_ERROR_PARSE, s->pos, _("expected a value"));
  s->pos += n;
  return TRUE;
}

static gboolean scan_value (Scanner *s, guint depth);

static gboolean
scan_container (Scanner *s, guint depth)
{
  gboolean object = s->text[s->pos] == '{';
  char close = object ? '}' : ']';
  gsize start = s->pos;
  guint index = 0;

  if (depth + 1 > s->max_depth)
    return fail (s, B_IO_ERROR_LIMIT, start, _("nested deeper than %u arrays and objects"),
                 s->max_depth);
  s->pos++;
  skip_ws (s);
  if (s->pos < s->length && s->text[s->pos] == close)
    {
      s->pos++;
      return TRUE;
    }
  for (;; index++)
    {
      gsize mark = s->pointer->len;
      if (object)
        {
          g_autoptr (GString) key = g_string_new (NULL);
          if (s->pos >= s->length || s->text[s->pos] != '"')
            return fail (s, B_IO_ERROR_PARSE, s->pos,
                         index > 0 && s->pos < s->length && s->text[s->pos] == '}'
                           ? _("trailing comma before '}'")
                           : _("expected a member name in double quotes"));
          if (!scan_string (s, key))
            return FALSE;
          skip_ws (s);
          if (s->pos >= s->length || s->text[s->pos] != ':')
            return fail (s, B_IO_ERROR_PARSE, s->pos, _("expected ':' after the member name"));
          s->pos++;
          b_json_pointer_append_key (s->pointer, key->str);
        }
      else
        {
          if (index > 0 && s->pos < s->length && s->text[s->pos] == ']')
            return fail (s, B_IO_ERROR_PARSE, s->pos, _("trailing comma before ']'"));
          b_json_pointer_append_index (s->pointer, index);
        }
      if (!scan_value (s, depth + 1))
        return FALSE;
      g_string_truncate (s->pointer, mark);
      skip_ws (s);
      if (s->pos < s->length && s->text[s->pos] == ',')
        {
          s->pos++;
          skip_ws (s);
          continue;
        }
      if (s->pos < s->length && s->text[s->pos] == close)
        {
          s->pos++;
          return TRUE;
        }
      if (s->pos >= s->length)
        return fail (s, B_IO_ERROR_PARSE, start,
                     object ? _("unterminated object (no closing '}')")
                            : _("unterminated array (no closing ']')"));
      return fail (s, B_IO_ERROR_PARSE, s->pos,
                   object ? _("expected ',' or '}'") : _("expected ',' or ']'"));
    }
}

static gboolean
scan_value (Scanner *s, guint depth)
{
  skip_ws (s);
  if (s->pos >= s->length)
    return fail (s, B_IO_ERROR_PARSE, s->pos, _("expected a value, found the end of the file"));
  if (++s->n_values > B_IO_MAX_JSON_VALUES)
    return fail (s, B_IO_ERROR_LIMIT, s->pos, _("more than %u values in the file"),
                 B_IO_MAX_JSON_VALUES);
  switch (s->text[s->pos])
    {
    case '{':
    case '[':
      return scan_container (s, depth);
    case '"':
      return scan_string (s, NULL);
    case 't':
      return scan_literal (s, "true");
    case 'f':
      return scan_literal (s, "false");
    case 'n':
      return scan_literal (s, "null");
    case '-':
    case '0' ... '9':
      return scan_number (s);
    default:
      return fail (s, B_IO_ERROR_PARSE, s->pos, _("expected a value"));
    }
}

gboolean
b_json_check (const char *text, gsize length, guint max_depth, BIoError *error_code,
              gsize *error_offset, char **error_pointer, char **error_message)
{
  g_autoptr (GString) pointer = g_string_new (NULL);
  Scanner s = { text, length, bom_length (text, length), max_depth, pointer, 0, 0, NULL };
  const char *end;

  if (!g_utf8_validate_len (text, length, &end))
    fail (&s, B_IO_ERROR_PARSE, (gsize) (end - text),
          *end == '\0' ? _("NUL byte in the file") : _("invalid UTF-8"));
  else if (scan_value (&s, 0))
    {
      skip_ws (&s);
      if (s.pos == length)
        return TRUE;
      fail (&s, B_IO_ERROR_PARSE, s.pos, _("unexpected text after the end of the document"));
    }
  *error_code = s.code;
  *error_offset = s.error_offset;
  *error_pointer = g_strdup (pointer->str);
  *error_message = s.error_message;
  return FALSE;
}

/* Skips one value of text that passed b_json_check. Containers are skipped without recursion
 * by counting brackets outside strings. */
static void
skip_value (Scanner *s)
{
  guint open = 0;

  skip_ws (s);
  do
    {
      if (s->pos >= s->length)
        return;
      char c = s->text[s->pos];
      if (c == '"')
        scan_string (s, NULL);
      else if (c == '{' || c == '[')
        {
          open++;
          s->pos++;
        }
      else if (c == '}' || c == ']')
        {
          open--;
          s->pos++;
        }
      else if (open == 0)
        {
          while (s->pos < s->length && !strchr (",]} \t\r\n", s->text[s->pos]))
            s->pos++;
        }
      else
        s->pos++;
    }
  while (open > 0);
}

/* The next reference token of pointer (unescaped) into token; FALSE at the end. */
static gboolean
next_token (const char **pointer, GString *token)
{
  const char *p = *pointer;

  if (*p != '/')
    return FALSE;
  p++;
  g_string_truncate (token, 0);
  while (*p != '\0' && *p != '/')
    {
      if (p[0] == '~' && (p[1] == '0' || p[1] == '1'))
        {
          g_string_append_c (token, p[1] == '0' ? '~' : '/');
          p += 2;
        }
      else
        g_string_append_c (token, *p++);
    }
  *pointer = p;
  return TRUE;
}

static gboolean
parse_index (const char *token, guint *index)
{
  guint64 v;

  if (token[0] == '\0' || (token[0] == '0' && token[1] != '\0'))
    return FALSE;
  if (!g_ascii_string_to_unsigned (token, 10, 0, G_MAXUINT, &v, NULL))
    return FALSE;
  *index = (guint) v;
  return TRUE;
}

gsize
b_json_locate (const char *text, gsize length, const char *pointer)
{
  g_autoptr (GString) token = g_string_new (NULL);
  g_autoptr (GString) key = g_string_new (NULL);
  g_autoptr (GString) scratch = g_string_new (NULL);
  Scanner s = { text, length, bom_length (text, length), 0, scratch, 0, 0, NULL };

  skip_ws (&s);
  while (next_token (&pointer, token))
    {
      gsize here = s.pos;
      gboolean found = FALSE;
      guint want = 0, index = 0;

      if (s.pos >= length || (text[s.pos] != '{' && text[s.pos] != '['))
        break;
      gboolean object = text[s.pos] == '{';
      if (!object && !parse_index (token->str, &want))
        break;
      s.pos++;
      skip_ws (&s);
      while (s.pos < length && text[s.pos] != '}' && text[s.pos] != ']')
        {
          if (object)
            {
              g_string_truncate (key, 0);
              scan_string (&s, key);
              skip_ws (&s);
              s.pos++; /* ':' */
              skip_ws (&s);
              found = strcmp (key->str, token->str) == 0;
            }
          else
            found = index++ == want;
          if (found)
            break;
          skip_value (&s);
          skip_ws (&s);
          if (s.pos < length && text[s.pos] == ',')
            s.pos++;
          skip_ws (&s);
        }
      g_clear_pointer (&s.error_message, g_free);
      if (!found)
        {
          s.pos = here;
          break;
        }
    }
  return s.pos;
}

char *
b_json_format_location (const char *path, const char *text, gsize length, const char *pointer)
{
  guint line, column;

  b_json_position (text, length, b_json_locate (text, length, pointer), &line, &column);
  return g_strdup_printf ("%s:%u:%u: %s", path, line, column, pointer[0] ? pointer : "/");
}

void
b_json_set_error (GError **error, BIoError code, const char *path, const char *text,
                  gsize length, const char *pointer, const char *format, ...)
{
  g_autofree char *where = b_json_format_location (path, text, length, pointer);
  g_autofree char *message = NULL;
  va_list args;

  va_start (args, format);
  message = g_strdup_vprintf (format, args);
  va_end (args);
  g_set_error (error, B_IO_ERROR, code, "%s: %s", where, message);
}

cJSON *
b_json_parse (const char *path, const char *text, gsize length, GError **error)
{
  BIoError code;
  gsize offset, bom = bom_length (text, length);
  g_autofree char *pointer = NULL;
  g_autofree char *message = NULL;
  const char *end = NULL;
  guint line, column;

  if (length > B_IO_MAX_FILE_SIZE)
    {
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT,
                   _("%s: the file is larger than the limit of %u MiB"), path,
                   (guint) (B_IO_MAX_FILE_SIZE / (1024 * 1024)));
      return NULL;
    }
  if (!b_json_check (text, length, B_IO_MAX_JSON_DEPTH, &code, &offset, &pointer, &message))
    {
      b_json_position (text, length, offset, &line, &column);
      g_set_error (error, B_IO_ERROR, code, "%s:%u:%u: %s: %s", path, line, column,
                   pointer[0] ? pointer : "/", message);
      return NULL;
    }
  cJSON *root = cJSON_ParseWithLengthOpts (text + bom, length - bom, &end, FALSE);
  if (root == NULL)
    {
      /* The strict check passed, so this is cJSON running out of memory or disagreeing with
       * RFC 8259; say where it stopped. */
      offset = end != NULL && end >= text + bom ? (gsize) (end - text) : bom;
      b_json_position (text, length, offset, &line, &column);
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_PARSE, _("%s:%u:%u: cJSON could not parse this"),
                   path, line, column);
    }
  return root;
}

void
b_json_pointer_append_key (GString *pointer, const char *key)
{
  g_string_append_c (pointer, '/');
  for (const char *p = key; *p != '\0'; p++)
    {
      if (*p == '~')
        g_string_append (pointer, "~0");
      else if (*p == '/')
        g_string_append (pointer, "~1");
      else
        g_string_append_c (pointer, *p);
    }
}

void
b_json_pointer_append_index (GString *pointer, guint index)
{
  /* The syntax check calls this for every array element: no printf. */
  char digits[16];
  int n = 0;

  do
    digits[n++] = (char) ('0' + index % 10);
  while ((index /= 10) > 0);
  g_string_append_c (pointer, '/');
  while (n > 0)
    g_string_append_c (pointer, digits[--n]);
}

void
b_json_append_double (GString *out, double value)
{
  static const char *const formats[] = { "%.15g", "%.16g", "%.17g" };
  char buf[G_ASCII_DTOSTR_BUF_SIZE];

  if (!isfinite (value))
    {
      g_string_append (out, "null");
      return;
    }
  for (guint i = 0; i < G_N_ELEMENTS (formats); i++)
    {
      g_ascii_formatd (buf, sizeof buf, formats[i], value);
      double back = g_ascii_strtod (buf, NULL);
      if (memcmp (&back, &value, sizeof value) == 0)
        break;
    }
  g_string_append (out, buf);
}

void
b_json_append_string (GString *out, const char *s)
{
  g_string_append_c (out, '"');
  for (const guchar *p = (const guchar *) s; *p != '\0'; p++)
    {
      switch (*p)
        {
        case '"':
          g_string_append (out, "\\\"");
          break;
        case '\\':
          g_string_append (out, "\\\\");
          break;
        case '\n':
          g_string_append (out, "\\n");
          break;
        case '\r':
          g_string_append (out, "\\r");
          break;
        case '\t':
          g_string_append (out, "\\t");
          break;
        case '\b':
          g_string_append (out, "\\b");
          break;
        case '\f':
          g_string_append (out, "\\f");
          break;
        default:
          if (*p < 0x20)
            g_string_append_printf (out, "\\u%04x", *p);
          else
            g_string_append_c (out, (char) *p);
        }
    }
  g_string_append_c (out, '"');
}
