/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of json-locate: line and column of byte offsets, the value a JSON pointer names, and
 * the strict check that runs before cJSON. */
#include <string.h>

#include "json-locate.h"

static void
assert_position (const char *text, gsize offset, guint line, guint column)
{
  guint l, c;

  b_json_position (text, strlen (text), offset, &l, &c);
  g_assert_cmpuint (l, ==, line);
  g_assert_cmpuint (c, ==, column);
}

static void
test_position (void)
{
  assert_position ("abc", 0, 1, 1);
  assert_position ("abc", 2, 1, 3);
  assert_position ("a\nbc", 3, 2, 2);
  assert_position ("a\r\nbc", 4, 2, 2);
  /* Columns count characters: "é" is two bytes, "✓" three. */
  assert_position ("\"é✓\"x", 7, 1, 5);
  /* A byte order mark takes no column. */
  assert_position ("\xef\xbb\xbf{}", 3, 1, 1);
  assert_position ("\xef\xbb\xbf{}", 4, 1, 2);
}

static void
assert_locate (const char *text, const char *pointer, const char *expected_at)
{
  gsize offset = b_json_locate (text, strlen (text), pointer);
  g_assert_true (g_str_has_prefix (text + offset, expected_at));
}

static void
test_locate (void)
{
  const char *text = "{\"a\": [10, {\"b/c\": 2, \"d~e\": [true, null]}, \"x\"],\n"
                     " \"\\u00e9\": {\"\": 5}, \"esc\\\"aped\": 7, \"a2\": {}}";

  assert_locate (text, "", "{\"a\"");
  assert_locate (text, "/a", "[10,");
  assert_locate (text, "/a/0", "10,");
  assert_locate (text, "/a/1/b~1c", "2,");
  assert_locate (text, "/a/1/d~0e/1", "null");
  assert_locate (text, "/a/2", "\"x\"");
  assert_locate (text, "/é//", "5}");
  assert_locate (text, "/esc\"aped", "7,");
  /* Missing parts: the deepest value that exists. */
  assert_locate (text, "/a/7", "[10,");
  assert_locate (text, "/a/01", "[10,");
  assert_locate (text, "/a2/z", "{}}");
  assert_locate (text, "/nope/0", "{\"a\"");
  assert_locate (text, "/a/0/deeper", "10,");
}

static void
assert_check (const char *text, gsize length, guint depth, gboolean ok, BIoError code,
              gsize offset, const char *pointer)
{
  BIoError c;
  gsize o;
  g_autofree char *p = NULL, *message = NULL;

  if (length == 0)
    length = strlen (text);
  g_assert_cmpint (b_json_check (text, length, depth, &c, &o, &p, &message), ==, ok);
  if (ok)
    return;
  g_assert_cmpint (c, ==, code);
  g_assert_cmpuint (o, ==, offset);
  g_assert_cmpstr (p, ==, pointer);
  g_assert_nonnull (message);
}

static void
test_check (void)
{
  assert_check ("{}", 0, 64, TRUE, 0, 0, NULL);
  assert_check (" [1, -0.5e+3, \"\\ud83d\\ude00\", true, false, null] ", 0, 64, TRUE, 0, 0,
                NULL);
  assert_check ("\xef\xbb\xbf{\"a\": 1}", 0, 64, TRUE, 0, 0, NULL);
  assert_check ("[1,]", 0, 64, FALSE, B_IO_ERROR_PARSE, 3, "");
  assert_check ("{\"a\": [1 2]}", 0, 64, FALSE, B_IO_ERROR_PARSE, 9, "/a");
  assert_check ("{\"a\": {\"b\": .5}}", 0, 64, FALSE, B_IO_ERROR_PARSE, 12, "/a/b");
  assert_check ("[1.]", 0, 64, FALSE, B_IO_ERROR_PARSE, 1, "/0");
  assert_check ("[1e]", 0, 64, FALSE, B_IO_ERROR_PARSE, 1, "/0");
  assert_check ("[tru]", 0, 64, FALSE, B_IO_ERROR_PARSE, 1, "/0");
  assert_check ("[\"\\udc00\"]", 0, 64, FALSE, B_IO_ERROR_PARSE, 2, "/0");
  assert_check ("[\"a\x01\"]", 0, 64, FALSE, B_IO_ERROR_PARSE, 3, "/0");
  assert_check ("[1] [2]", 0, 64, FALSE, B_IO_ERROR_PARSE, 4, "");
  assert_check ("[\"a\0\"]", 6, 64, FALSE, B_IO_ERROR_PARSE, 3, "");
  assert_check ("[\"a\xc3\"]", 0, 64, FALSE, B_IO_ERROR_PARSE, 3, "");
  assert_check ("", 0, 64, FALSE, B_IO_ERROR_PARSE, 0, "");
  /* Depth: exactly at the limit passes, one more is a limit error at the opening bracket. */
  assert_check ("[[[]]]", 0, 3, TRUE, 0, 0, NULL);
  assert_check ("[[[[]]]]", 0, 3, FALSE, B_IO_ERROR_LIMIT, 3, "/0/0/0");
  assert_check ("{\"k\": [{\"k\": []}]}", 0, 3, FALSE, B_IO_ERROR_LIMIT, 13, "/k/0/k");
}

/* Deep nesting is refused before cJSON, which would recurse once per level. */
static void
test_parse_depth (void)
{
  g_autoptr (GString) text = g_string_new (NULL);
  g_autoptr (GError) error = NULL;

  for (guint i = 0; i < 100000; i++)
    g_string_append_c (text, '[');
  g_assert_null (b_json_parse ("deep.json", text->str, text->len, &error));
  g_assert_error (error, B_IO_ERROR, B_IO_ERROR_LIMIT);
  g_assert_true (g_str_has_prefix (error->message, "deep.json:1:65: "));
}

static void
test_append_string (void)
{
  g_autoptr (GString) out = g_string_new (NULL);

  b_json_append_string (out, "a\"b\\c/\n\t\x01ü");
  g_assert_cmpstr (out->str, ==, "\"a\\\"b\\\\c/\\n\\t\\u0001ü\"");
  g_autoptr (GString) pointer = g_string_new (NULL);
  b_json_pointer_append_key (pointer, "a/b~c");
  b_json_pointer_append_index (pointer, 12);
  g_assert_cmpstr (pointer->str, ==, "/a~1b~0c/12");
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);

  g_test_add_func ("/io/json/position", test_position);
  g_test_add_func ("/io/json/locate", test_locate);
  g_test_add_func ("/io/json/check", test_check);
  g_test_add_func ("/io/json/parse-depth", test_parse_depth);
  g_test_add_func ("/io/json/append-string", test_append_string);
  return g_test_run ();
}
