/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Turning the selected bone in a viewport with Shoemake's arcball: the ball sits on the bone's
 * joint, the drag previews the new rotation (broome_document_set_preview) and the end keys it at
 * the playhead, snapped to the key rate, as one undo step through the same edit as the Edit
 * Keyframe dialog. The viewport feeds it pointer positions; this holds the drag's state. */
#pragma once

#include "arcball.h"
#include "broome-key-edit.h"

G_BEGIN_DECLS

typedef struct
{
  BroomeDocument *document; /* borrowed, while active */
  BCamera camera;
  BArcball ball;
  BQuat start_local;  /* the bone's local rotation when the drag began */
  BQuat parent_world; /* its parent's world rotation */
  BroomeRotationEdit edit;
  BEuler start_euler; /* the numbers shown at the start: the new ones stay near them */
  gboolean active;
  gboolean moved;
} BroomeRotateDrag;

/* Ctrl-drag snaps the turn to this step. */
#define BROOME_ROTATE_SNAP_DEGREES 5.0

/* Starts on the selected bone, the ball on its joint as camera shows it in a width x height
 * view, from window pixel (x, y); FALSE (nothing started) without a selected bone or clip. The
 * playhead moves to the key-rate frame the key will be on. */
gboolean broome_rotate_drag_begin (BroomeRotateDrag *drag, BroomeDocument *document,
                                   const BCamera *camera, int width, int height, double x,
                                   double y);
/* The pointer is at (x, y): previews the turn, snapped to 5 deg steps when snap. */
void broome_rotate_drag_update (BroomeRotateDrag *drag, double x, double y, gboolean snap);
/* Ends the drag: commit keys the result (when it moved), else the preview is dropped and the
 * document is exactly as before. */
void broome_rotate_drag_end (BroomeRotateDrag *drag, gboolean commit);

G_END_DECLS
