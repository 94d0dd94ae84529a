/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeQuadView: Blender's quad view. Four viewports (Top, Perspective, Front, Side) of one
 * shared scene in a 2x2 grid, any one of which can fill the area and go back, plus the
 * overlays that belong to all of them (comparison legend, Euler-display status). */
#pragma once

#include <gtk/gtk.h>

#include "broome-viewport.h"

G_BEGIN_DECLS

#define BROOME_TYPE_QUAD_VIEW (broome_quad_view_get_type ())
G_DECLARE_FINAL_TYPE (BroomeQuadView, broome_quad_view, BROOME, QUAD_VIEW, GtkOverlay)

#define BROOME_QUAD_VIEW_N_VIEWPORTS 4

GtkWidget *broome_quad_view_new (void);
void broome_quad_view_set_document (BroomeQuadView *self, BroomeDocument *document);
BroomeViewState *broome_quad_view_get_view_state (BroomeQuadView *self);

/* Viewports in grid order: 0 top left ... 3 bottom right. */
BroomeViewport *broome_quad_view_get_viewport (BroomeQuadView *self, guint index);
/* The viewport the artist used last (pointer or keyboard); Perspective at first. */
BroomeViewport *broome_quad_view_get_active_viewport (BroomeQuadView *self);
/* The maximised viewport, or NULL when all four show. */
BroomeViewport *broome_quad_view_get_maximized (BroomeQuadView *self);
/* Maximises the active viewport, or brings back all four. */
void broome_quad_view_toggle_maximized (BroomeQuadView *self);

void broome_quad_view_frame_all (BroomeQuadView *self);
void broome_quad_view_frame_selected (BroomeQuadView *self);

G_END_DECLS
