/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An arcball drag on the selected bone: preview while dragging, one keyed undo step at the end. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>

#include "broome-rotate-drag.h"

#define DEG (G_PI / 180.0)

gboolean
broome_rotate_drag_begin (BroomeRotateDrag *drag, BroomeDocument *document, const BCamera *camera,
                          int width, int height, double x, double y)
{
  const BClip *clip;
  const BSkeleton *skeleton;
  const BPose *pose;
  int bone;
  double cx, cy, depth, time;

  g_return_val_if_fail (drag != NULL, FALSE);
  g_return_val_if_fail (BROOME_IS_DOCUMENT (document), FALSE);
  g_return_val_if_fail (camera != NULL, FALSE);

  drag->active = FALSE;
  bone = broome_document_get_selected_bone (document);
  clip = broome_document_get_clip (document);
  if (bone < 0 || clip == NULL)
    return FALSE;

  broome_document_clear_preview (document);
  time = CLAMP (b_clip_snap (clip, broome_document_get_current_time (document)), 0, clip->duration);
  broome_document_set_current_time (document, time);

  skeleton = broome_document_get_skeleton (document);
  pose = broome_document_get_pose (document);
  if (!b_camera_project (camera, width, height, b_pose_world_position (pose, (guint)bone), &cx, &cy,
                         &depth))
    {
      /* Behind the eye: turn about the view's centre instead. */
      cx = width / 2.0;
      cy = height / 2.0;
    }

  drag->document = document;
  drag->camera = *camera;
  b_arcball_begin (&drag->ball, cx, cy, MAX (60.0, 0.35 * MIN (width, height)), x, y);
  drag->start_local = pose->local[bone].rotation;
  {
    int parent = b_skeleton_bone (skeleton, (guint)bone)->parent;
    drag->parent_world
        = parent >= 0 ? b_pose_world_rotation (pose, (guint)parent) : b_quat_identity ();
  }
  drag->edit = broome_rotation_edit_at (document, (guint)bone, time);
  drag->start_euler = drag->edit.euler;
  drag->active = TRUE;
  drag->moved = FALSE;
  return TRUE;
}

void
broome_rotate_drag_update (BroomeRotateDrag *drag, double x, double y, gboolean snap)
{
  BQuat world, local;

  g_return_if_fail (drag != NULL);
  if (!drag->active)
    return;

  world = b_arcball_view_to_world (b_arcball_drag (&drag->ball, x, y), &drag->camera);
  if (snap)
    world = b_arcball_snap (world, BROOME_ROTATE_SNAP_DEGREES * DEG);
  local = b_arcball_rotate_local (drag->start_local, drag->parent_world, world);
  /* The same rotation in the numbers nearest those shown before: no jumps in the fields. */
  drag->edit.euler = b_euler_from_quat_hint (local, drag->edit.order, drag->start_euler);
  drag->moved = TRUE;
  broome_rotation_edit_preview (drag->document, &drag->edit);
}

void
broome_rotate_drag_end (BroomeRotateDrag *drag, gboolean commit)
{
  g_return_if_fail (drag != NULL);
  if (!drag->active)
    return;
  drag->active = FALSE;
  if (commit && drag->moved)
    broome_rotation_edit_commit (drag->document, &drag->edit, _ ("Rotate Bone"), 0);
  else
    broome_document_clear_preview (drag->document);
  drag->document = NULL;
}
