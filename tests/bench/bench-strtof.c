/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The floor of figure 2: a whole process that reads a file and converts every number in it
 * with strtof, and nothing else; a BVH converter cannot be faster than reading its numbers.
 * Usage: bench-strtof FILE (prints the count and the sum, so the work is not optimised out). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
main (int argc, char **argv)
{
  FILE *f;
  long size;
  char *data, *p, *end;
  double sum = 0;
  long count = 0;

  if (argc != 2)
    {
      fprintf (stderr, "usage: %s FILE\n", argv[0]);
      return 2;
    }
  f = fopen (argv[1], "rb");
  if (f == NULL || fseek (f, 0, SEEK_END) != 0 || (size = ftell (f)) < 0
      || fseek (f, 0, SEEK_SET) != 0)
    {
      fprintf (stderr, "%s: cannot read\n", argv[1]);
      return 1;
    }
  data = malloc ((size_t) size + 1);
  if (data == NULL || fread (data, 1, (size_t) size, f) != (size_t) size)
    {
      fprintf (stderr, "%s: cannot read\n", argv[1]);
      return 1;
    }
  fclose (f);
  data[size] = '\0';

  /* Every token that starts like a number goes through strtof; words are skipped. */
  p = data;
  end = data + size;
  while (p < end)
    {
      char c = *p;
      if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.')
        {
          char *next;
          float v = strtof (p, &next);
          if (next > p)
            {
              sum += v;
              count++;
              p = next;
              continue;
            }
        }
      p++;
    }
  printf ("%ld numbers, sum %g\n", count, sum);
  free (data);
  return 0;
}
