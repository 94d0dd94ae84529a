/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomePreferences: the Preferences window, one widget for every key of the
 * io.github.broome.Broome settings; and the settings as the rest of the editor reads them
 * (defaults for new bones and clips, the playback rate, the saved window size). */
#pragma once

#include <gtk/gtk.h>

#include "euler.h"

G_BEGIN_DECLS

#define BROOME_TYPE_PREFERENCES (broome_preferences_get_type ())
G_DECLARE_FINAL_TYPE (BroomePreferences, broome_preferences, BROOME, PREFERENCES, GtkDialog)

/* A dialog on the shared settings, transient for parent (may be NULL). NULL when the schema
 * is not installed. */
GtkWidget *broome_preferences_new (GtkWindow *parent);
/* The widget that edits key (for tests), or NULL. */
GtkWidget *broome_preferences_get_widget (BroomePreferences *self, const char *key);

/* The process's settings (borrowed), or NULL when the io.github.broome.Broome schema is not
 * installed, e.g. an uninstalled build started without GSETTINGS_SCHEMA_DIR: then every
 * function below returns the schema's default. */
GSettings *broome_preferences_get_settings (void);
/* "default-euler-order": the order new bones get. */
BEulerOrder broome_preferences_get_default_order (void);
/* "key-rate": keys per second of new clips. */
double broome_preferences_get_key_rate (void);
/* "playback-rate": frames per second of playback, 0 for every frame the display draws. */
double broome_preferences_get_playback_rate (void);

/* Appends the choices of a BVH rotation order ("" for each bone's own, then the six static
 * Tait-Bryan orders BVH channels can express) to combo, ids being order names. */
void broome_preferences_fill_bvh_orders (GtkComboBoxText *combo);

/* Gives window the saved size and maximised state, and saves them when it changes. */
void broome_preferences_track_window (GtkWindow *window);

G_END_DECLS
