/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Not written yet. */
int
main (void)
{
  return 0;
}
