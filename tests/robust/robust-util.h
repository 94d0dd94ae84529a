/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers the robustness tests share: scratch folders and what a folder holds, byte for byte,
 * so a test can prove that a failed or killed save changed nothing. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* A new empty folder under the temporary directory; robust_remove_folder removes it and
 * everything in it. */
char *robust_make_folder (void);
void robust_remove_folder (const char *folder);
/* File name -> contents (GBytes), every entry of folder. */
GHashTable *robust_snapshot (const char *folder);
/* Fails the test unless folder holds exactly the files of snapshot with the same bytes. */
void robust_assert_unchanged (const char *folder, GHashTable *snapshot);
/* The names in folder, sorted, joined by spaces. */
char *robust_list_folder (const char *folder);
/* The demo scene, and a copy that differs in a bone name and a key, so that a file written
 * from one is told apart from the other by its bytes. */
BDocument *robust_demo (void);
BDocument *robust_demo_changed (void);

G_END_DECLS
