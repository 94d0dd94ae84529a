/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What every ui test program shares: running GTK's main loop until a condition holds, the TAP
 * skip plan, an application that never talks to another Broome, and the demo document. */
#pragma once

#include <gtk/gtk.h>

#include "broome-application.h"
#include "broome-window.h"
#include "document.h"

G_BEGIN_DECLS

/* Runs the main loop until cond (data) holds or about 30 s of iterations pass: GTK needs several
 * frames to map, allocate and draw, and llvmpipe on a loaded two-core machine can be that slow.
 * A condition that holds returns at once, so the bound only lengthens failures; it counts
 * iterations, not time. */
gboolean test_wait_for (gboolean (*cond) (gpointer), gpointer data);
/* Rounds of: every pending event handled, then 2 ms for the X server to send more. */
void test_drain (int rounds);

/* g_test_init, then GTK without the accessibility bridge; FALSE (after printing a TAP skip plan)
 * without an X display. */
gboolean test_gtk_init (int *argc, char ***argv);

/* Prints the TAP plan that skips the whole program and returns main's status for it: meson 1.0
 * counts exit status 77 of a TAP test as an error, not as a skip. */
int test_skip_all (const char *reason);

/* A registered application that handles open, with no session bus needed and never a
 * connection to a Broome the developer has open (non-unique). */
BroomeApplication *test_application_new (void);
/* Activates app (its demo window) and moves that window to x, y. */
BroomeWindow *test_activate_window (BroomeApplication *app, int x, int y);

/* A fresh copy of the demo scene (asserts that it loads). */
BDocument *test_demo (void);

G_END_DECLS
