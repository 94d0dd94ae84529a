/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the glTF test program's files share: its temporary folder and the import tests. */
#pragma once

#include "document.h"

G_BEGIN_DECLS

/* A fresh temporary folder for one test (removed with its files by test_tmp_remove). */
char *test_tmp_dir (void);
void test_tmp_remove (const char *dir);
/* Registers the /io/gltf/import/... tests (test-gltf-import.c). */
void test_gltf_import_register (void);

G_END_DECLS
