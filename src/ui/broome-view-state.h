/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeViewState: what every viewport shows. It holds the display toggles (onion skin,
 * motion trail, interpolation comparison, gimbal rings, Euler-matrix display) as properties
 * for the window's actions, follows the document and the settings, and builds the frame's
 * BScene once, lazily, for all four views. */
#pragma once

#include <gio/gio.h>

#include "broome-document.h"
#include "scene.h"

G_BEGIN_DECLS

#define BROOME_TYPE_VIEW_STATE (broome_view_state_get_type ())
G_DECLARE_FINAL_TYPE (BroomeViewState, broome_view_state, BROOME, VIEW_STATE, GObject)

BroomeViewState *broome_view_state_new (void);
BroomeDocument *broome_view_state_get_document (BroomeViewState *self);
void broome_view_state_set_document (BroomeViewState *self, BroomeDocument *document);

/* The scene of the current frame, rebuilt here if anything changed since the last call. NULL
 * without a document. */
const BScene *broome_view_state_get_scene (BroomeViewState *self);
const BSceneSettings *broome_view_state_get_settings (BroomeViewState *self);
/* TRUE when the views should draw the last scene built without its ghosts: the time leapt
 * beyond the ghosts of the scene before (not during playback, see the "playing" property) less
 * than 60 ms ago; then "invalidated" asks for the frame with them. */
gboolean broome_view_state_get_ghosts_wait (BroomeViewState *self);

/* The settings object it reads onion-skin counts and the playback rate from, or NULL when the
 * io.github.broome.Broome schema is not installed (the defaults of BSceneSettings apply). */
GSettings *broome_view_state_get_gsettings (BroomeViewState *self);

G_END_DECLS
