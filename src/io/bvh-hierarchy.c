/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BVH import, the HIERARCHY section: joints with unique names, offsets and channel lists,
 * every syntax error located. */
#include "config.h"

#include <glib/gi18n.h>
#include <string.h>

#include "bvh-private.h"

/* A name not yet taken: base, or base_2, base_3, ... Each base remembers the last suffix it
 * gave, so a thousand End Sites under one joint stay linear. */
static char *
unique_name (BBvhParser *P, const char *base)
{
  if (!g_hash_table_contains (P->names, base))
    return g_strdup (base);
  guint i = GPOINTER_TO_UINT (g_hash_table_lookup (P->suffixes, base));
  for (i = MAX (i, 1) + 1;; i++)
    {
      char *name = g_strdup_printf ("%s_%u", base, i);
      if (!g_hash_table_contains (P->names, name))
        {
          g_hash_table_replace (P->suffixes, g_strdup (base), GUINT_TO_POINTER (i));
          return name;
        }
      g_free (name);
    }
}


static gboolean
add_joint (BBvhParser *P, const char *where, int parent, gboolean end_site, const char *base)
{
  if (P->joints->len >= B_IO_MAX_BONES)
    return b_bvh_fail (&P->s, where, B_IO_ERROR_LIMIT, _ ("more than %u joints"), B_IO_MAX_BONES);
  BBvhJoint j = { 0 };
  j.name = unique_name (P, base);
  j.where = where;
  j.parent = parent;
  j.end_site = end_site;
  g_hash_table_add (P->names, j.name);
  g_array_append_val (P->joints, j);
  return TRUE;
}

/* After ROOT or JOINT: the name is the rest of the line, trimmed, without a trailing "{". */
static gboolean
read_joint_header (BBvhParser *P, const char *keyword, int parent)
{
  const char *p = P->s.p;
  while (p < P->s.end && b_bvh_is_blank (*p))
    p++;
  const char *start = p;
  while (p < P->s.end && *p != '\n')
    p++;
  const char *e = p;
  while (e > start && b_bvh_is_blank (e[-1]))
    e--;
  if (e > start && e[-1] == '{')
    {
      p = e - 1; /* the brace is read as the next token */
      e--;
      while (e > start && b_bvh_is_blank (e[-1]))
        e--;
    }
  if (e == start)
    return b_bvh_fail (&P->s, b_bvh_content_end (&P->s, start), B_IO_ERROR_PARSE,
                       _ ("missing joint name"));
  P->s.p = p;
  g_autofree char *name = g_utf8_make_valid (start, e - start);
  return add_joint (P, keyword, parent, FALSE, name);
}

static gboolean
expect_open_brace (BBvhParser *P)
{
  gsize len;
  const char *tok = b_bvh_next_token (&P->s, &len);
  if (len == 1 && *tok == '{')
    return TRUE;
  if (len == 0)
    return b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("file ends where “{” was expected"));
  g_autofree char *text = b_bvh_token_text (&P->s, tok);
  return b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("expected “{”, found “%s”"), text);
}

static gboolean
read_offset (BBvhParser *P, BBvhJoint *j, const char *keyword)
{
  if (j->has_offset)
    return b_bvh_fail (&P->s, keyword, B_IO_ERROR_PARSE, _ ("second OFFSET in “%s”"), j->name);
  double v[3];
  for (guint k = 0; k < 3; k++)
    {
      gsize len;
      const char *tok = b_bvh_next_token_on_line (&P->s, &len);
      if (len == 0)
        return b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("OFFSET needs 3 numbers, found %u"), k);
      const char *p = tok;
      if (!b_bvh_read_number (&P->s, &p, tok + len, &v[k]))
        return FALSE;
    }
  j->offset = b_vec3 (v[0], v[1], v[2]);
  j->has_offset = TRUE;
  return TRUE;
}

static int
channel_code (const char *tok, gsize len)
{
  static const char *const names[]
      = { "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation" };
  for (guint c = 0; c < G_N_ELEMENTS (names); c++)
    if (b_bvh_token_is (tok, len, names[c]))
      return (int) c;
  return -1;
}

static gboolean
read_channels (BBvhParser *P, BBvhJoint *j, const char *keyword)
{
  if (j->end_site)
    return b_bvh_fail (&P->s, keyword, B_IO_ERROR_PARSE, _ ("an End Site has no CHANNELS"));
  if (j->has_channels)
    return b_bvh_fail (&P->s, keyword, B_IO_ERROR_PARSE, _ ("second CHANNELS in “%s”"), j->name);
  gsize len;
  const char *tok = b_bvh_next_token_on_line (&P->s, &len);
  guint count = 0;
  gboolean ok = len > 0 && len <= 3;
  for (gsize i = 0; ok && i < len; i++)
    if ((guint) (tok[i] - '0') < 10)
      count = count * 10 + (guint) (tok[i] - '0');
    else
      ok = FALSE;
  if (!ok)
    {
      if (len == 0)
        return b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("CHANNELS needs a channel count"));
      g_autofree char *text = b_bvh_token_text (&P->s, tok);
      return b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("expected a channel count, found “%s”"),
                         text);
    }
  if (count != 0 && count != 3 && count != 6)
    return b_bvh_fail (&P->s, tok, B_IO_ERROR_INVALID,
                       _ ("bad channel count %u (expected 0, 3 or 6)"), count);
  guint seen = 0, n_rot = 0, n_pos = 0;
  for (guint k = 0; k < count; k++)
    {
      tok = b_bvh_next_token_on_line (&P->s, &len);
      if (len == 0)
        return b_bvh_fail (
            &P->s, tok, B_IO_ERROR_PARSE,
            ngettext ("CHANNELS %u lists only %u channel", "CHANNELS %u lists only %u channels", k),
            count, k);
      int c = channel_code (tok, len);
      g_autofree char *text = b_bvh_token_text (&P->s, tok);
      if (c < 0)
        return b_bvh_fail (&P->s, tok, B_IO_ERROR_INVALID, _ ("unknown channel “%s”"), text);
      if (seen & (1u << c))
        return b_bvh_fail (&P->s, tok, B_IO_ERROR_INVALID, _ ("channel “%s” listed twice"), text);
      seen |= 1u << c;
      j->channels[k] = (guint8) c;
      if (c >= B_BVH_CH_XROT)
        n_rot++;
      else
        n_pos++;
    }
  if ((n_rot != 0 && n_rot != 3) || (n_pos != 0 && n_pos != 3))
    return b_bvh_fail (
        &P->s, keyword, B_IO_ERROR_INVALID,
        _ ("CHANNELS must list all three rotations and all three positions, or none"));
  tok = b_bvh_next_token_on_line (&P->s, &len);
  if (len > 0)
    return b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("CHANNELS %u lists more than %u channels"),
                       count, count);
  j->n_channels = count;
  j->has_channels = TRUE;
  return TRUE;
}

const char *
b_bvh_read_hierarchy (BBvhParser *P)
{
  gsize len;
  const char *tok = b_bvh_next_token (&P->s, &len);
  if (!b_bvh_token_is (tok, len, "HIERARCHY"))
    {
      if (len == 0)
        b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("empty file: expected HIERARCHY"));
      else
        {
          g_autofree char *text = b_bvh_token_text (&P->s, tok);
          b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("expected HIERARCHY, found “%s”"), text);
        }
      return NULL;
    }
  g_autoptr (GArray) stack = g_array_new (FALSE, FALSE, sizeof (guint));
  for (;;)
    {
      tok = b_bvh_next_token (&P->s, &len);
      if (stack->len == 0)
        {
          if (b_bvh_token_is (tok, len, "ROOT"))
            {
              if (!read_joint_header (P, tok, -1) || !expect_open_brace (P))
                return NULL;
              guint index = P->joints->len - 1;
              g_array_append_val (stack, index);
              continue;
            }
          if (b_bvh_token_is (tok, len, "MOTION"))
            {
              if (P->joints->len == 0)
                {
                  b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("no ROOT before MOTION"));
                  return NULL;
                }
              return tok;
            }
          if (len == 0)
            b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("file ends before MOTION"));
          else if (len == 1 && *tok == '}')
            b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("unbalanced braces: “}” without “{”"));
          else
            {
              g_autofree char *text = b_bvh_token_text (&P->s, tok);
              b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("expected ROOT or MOTION, found “%s”"),
                          text);
            }
          return NULL;
        }

      guint current = g_array_index (stack, guint, stack->len - 1);
      BBvhJoint *j = b_bvh_joint_at (P, current);
      if (b_bvh_token_is (tok, len, "OFFSET"))
        {
          if (!read_offset (P, j, tok))
            return NULL;
          continue;
        }
      if (b_bvh_token_is (tok, len, "CHANNELS"))
        {
          if (!read_channels (P, j, tok))
            return NULL;
          continue;
        }
      if (len == 0 || b_bvh_token_is (tok, len, "MOTION") || b_bvh_token_is (tok, len, "ROOT"))
        {
          guint line = b_bvh_line_of (&P->s, j->where);
          b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE,
                      _ ("unbalanced braces: “%s” (line %u) is not closed with “}”"), j->name,
                      line);
          return NULL;
        }
      gboolean is_joint = b_bvh_token_is (tok, len, "JOINT");
      gboolean is_end = b_bvh_token_is (tok, len, "End");
      gboolean is_close = len == 1 && *tok == '}';
      if ((is_joint || is_end || is_close) && !j->has_offset)
        {
          b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("missing OFFSET in “%s”"), j->name);
          return NULL;
        }
      if (is_close)
        {
          g_array_set_size (stack, stack->len - 1);
          continue;
        }
      if ((is_joint || is_end) && j->end_site)
        {
          b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE, _ ("an End Site has no children"));
          return NULL;
        }
      if (is_joint)
        {
          if (!read_joint_header (P, tok, (int) current) || !expect_open_brace (P))
            return NULL;
        }
      else if (is_end)
        {
          gsize site_len;
          const char *site = b_bvh_next_token_on_line (&P->s, &site_len);
          if (!b_bvh_token_is (site, site_len, "Site"))
            {
              b_bvh_fail (&P->s, site, B_IO_ERROR_PARSE, _ ("expected “Site” after “End”"));
              return NULL;
            }
          g_autofree char *base = g_strconcat (j->name, "_end", NULL);
          if (!add_joint (P, tok, (int) current, TRUE, base) || !expect_open_brace (P))
            return NULL;
        }
      else
        {
          g_autofree char *text = b_bvh_token_text (&P->s, tok);
          b_bvh_fail (&P->s, tok, B_IO_ERROR_PARSE,
                      _ ("expected OFFSET, CHANNELS, JOINT, End Site or “}”, found “%s”"), text);
          return NULL;
        }
      guint index = P->joints->len - 1;
      g_array_append_val (stack, index);
    }
}
