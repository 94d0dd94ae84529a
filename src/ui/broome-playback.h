/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomePlayback: the transport bar between the viewports and the timeline, and the playback
 * it drives. Play, pause, loop, the playback rate (10, 24, 30 or 60 fps, or every frame the
 * display draws), independent of the clip's key rate, and Lander's two options for the frames
 * between keys: compute in-betweens, or hold the last key.
 *
 * Time comes from the widget's frame clock: each frame sets the clip time to
 * t0 + (frame time - start), quantised down to the playback rate, so playback keeps real time
 * and never drifts (no per-frame increments are summed). Moving the playhead while playing
 * restarts the count from there.
 *
 * Properties (the window's actions win.play, win.loop, win.playback-sampling follow them):
 * "playing", "loop" (booleans), "rate" (double, frames per second, 0 = every display frame),
 * "sampling" (string: "inbetween" or "hold"). */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"

G_BEGIN_DECLS

#define BROOME_TYPE_PLAYBACK (broome_playback_get_type ())
G_DECLARE_FINAL_TYPE (BroomePlayback, broome_playback, BROOME, PLAYBACK, GtkBox)

GtkWidget *broome_playback_new (void);
void broome_playback_set_document (BroomePlayback *self, BroomeDocument *document);
/* The rate is written to and read from this settings object's "playback-rate" (the viewports'
 * in-between ghosts read it there too); NULL keeps it in the widget only. */
void broome_playback_set_settings (BroomePlayback *self, GSettings *settings);

void broome_playback_play (BroomePlayback *self);
void broome_playback_pause (BroomePlayback *self);
gboolean broome_playback_get_playing (BroomePlayback *self);
void broome_playback_set_playing (BroomePlayback *self, gboolean playing);
gboolean broome_playback_get_loop (BroomePlayback *self);
void broome_playback_set_loop (BroomePlayback *self, gboolean loop);
double broome_playback_get_rate (BroomePlayback *self);
void broome_playback_set_rate (BroomePlayback *self, double rate);
/* Hold: the shown pose repeats the last key (sampled with B_INTERP_HOLD); else in-betweens. */
gboolean broome_playback_get_hold (BroomePlayback *self);
void broome_playback_set_hold (BroomePlayback *self, gboolean hold);

/* Frame-clock time (microseconds) of the frame playback started counting from, 0 before the
 * first frame; for tests that compare with g_get_monotonic_time (). */
gint64 broome_playback_get_start_frame_time (BroomePlayback *self);
/* The clip time played, not wrapped by looping (for tests). */
double broome_playback_get_played_time (BroomePlayback *self);

G_END_DECLS
