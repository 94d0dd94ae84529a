/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Not written yet. */
#include "io.h"
