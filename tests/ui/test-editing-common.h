/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the editing tests share: an editor window on the demo under X (Xvfb), synthetic pointer
 * and key events delivered through GTK as the X server's would be, and comparisons of documents
 * and poses bit for bit. */
#pragma once

#include <gtk/gtk.h>

#include "broome-window.h"
#include "test-ui-common.h"

G_BEGIN_DECLS

#define DEG (G_PI / 180.0)

extern BroomeApplication *test_app;
extern BroomeWindow *test_window;

/* Initialises GTK and opens the demo window; FALSE (after printing a TAP skip plan) without an
 * X display. */
gboolean test_editing_init (int *argc, char ***argv);
void test_editing_finish (void);

/* A fresh copy of the demo in the window, clip clip, nothing selected, time 0, no history. */
void test_reset_document (guint clip);
BroomeDocument *test_document (void);

/* Pointer events at widget coordinates (y down), with modifier state. */
void test_press (GtkWidget *widget, double x, double y, guint button, guint state);
void test_double_click (GtkWidget *widget, double x, double y);
void test_motion (GtkWidget *widget, double x, double y, guint state);
void test_release (GtkWidget *widget, double x, double y, guint button, guint state);
/* A key press and release sent to the window (focus, accelerators and all). */
void test_key (guint keyval, guint state);

/* Types text into an entry or spin button as the keyboard would end up (the text replaced),
 * then commits it (activate) when commit. */
void test_type (GtkWidget *entry, const char *text, gboolean commit);

/* The pose's local and world transforms compared byte for byte. */
gboolean test_pose_equal (const BPose *a, const BPose *b);
BPose *test_pose_copy (const BPose *pose);

/* The first Edit Keyframe dialog among the toplevels, or NULL. */
GtkWidget *test_find_dialog (void);

G_END_DECLS
