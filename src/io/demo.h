/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The built-in demo scene (a small humanoid with walk, wave and gimbal clips), shipped as a
 * resource so the editor and the command line have it without any file. */
#pragma once

#include "io.h"

G_BEGIN_DECLS

/* The resource path of the scene's .broome text. */
#define B_DEMO_RESOURCE_PATH "/io/github/broome/Broome/demo/demo.broome"

/* A new document with the demo scene; NULL and an error only if the build is broken. */
BDocument *b_demo_load (GError **error);

G_END_DECLS
