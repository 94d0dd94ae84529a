/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The window's keyframe-editing side: its actions (win.insert-keyframe, win.edit-keyframe,
 * win.delete-keys, win.copy-keys, win.paste-keys, win.key-interpolation::MODE,
 * win.filter-euler::selected|all, win.play, win.loop, win.playback-sampling::inbetween|hold,
 * win.go-start, win.go-end, win.previous-key, win.next-key, win.rotate-tool, win.rotate-drag),
 * their shortcuts (I, Space, Ctrl+C, Ctrl+V, Delete, R, also while the bone list has the
 * keyboard) and the timeline keys that also work from the views (Left/Right a frame, Up/Down a
 * key, Enter edits), never from text fields. */
#pragma once

#include "broome-window.h"

G_BEGIN_DECLS

/* Called once by the window when it is constructed. */
void broome_window_editing_init (BroomeWindow *window);

/* Insert Keyframe: the selected bone's pose at the playhead, snapped to the key rate, as a
 * rotation key (one undo step); the timeline selects it. FALSE without a selected bone. */
gboolean broome_window_editing_insert_keyframe (BroomeWindow *window);

G_END_DECLS
