/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeTimeline: the strip under the viewports (cairo): a ruler in seconds and frames, the
 * key markers of the selected bone and a playhead that scrubs the document's time. */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"

G_BEGIN_DECLS

#define BROOME_TYPE_TIMELINE (broome_timeline_get_type ())
G_DECLARE_FINAL_TYPE (BroomeTimeline, broome_timeline, BROOME, TIMELINE, GtkDrawingArea)

GtkWidget *broome_timeline_new (void);
BroomeDocument *broome_timeline_get_document (BroomeTimeline *self);
void broome_timeline_set_document (BroomeTimeline *self, BroomeDocument *document);

/* The mapping between clip time and widget x (pixels), for pointer handling and tests. */
double broome_timeline_time_to_x (BroomeTimeline *self, double time);
double broome_timeline_x_to_time (BroomeTimeline *self, double x);

G_END_DECLS
