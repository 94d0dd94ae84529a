/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The command line: conversion (--export-filename), --info and --print-pose, handled in the
 * launching process before anything needs a display. GIO only: no GTK here. */
#pragma once

#include <gio/gio.h>

G_BEGIN_DECLS

/* Adds Broome's options and the [FILE…] arguments to the application. */
void broome_cli_add_options (GApplication *app);

/* The GApplication::handle-local-options handler. With an action option (--export-filename,
 * --info, --print-pose, --version) it does the work and returns the exit status: 0, or 1 with
 * one line on stderr. Without one it returns -1 so the editor starts on the demo scene
 * (GApplication::activate); with FILEs it registers the application and hands them to
 * g_application_open() (the primary or an already running instance opens them), then
 * returns 0: g_application_run() still runs while the editor has windows, and returning -1
 * here would make GLib also emit activate, since the files were taken out of argv. */
int broome_cli_handle_local_options (GApplication *app, GVariantDict *options);

G_END_DECLS
