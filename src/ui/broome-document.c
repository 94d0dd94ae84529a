/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeDocument: the core document, its undo stack and the shared editing state as a GObject. */

#include "config.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "broome-document.h"

struct _BroomeDocument
{
  GObject parent_instance;

  /* owned */
  BDocument *doc;
  BUndoStack *undo;
  BPose *pose;
  BSampleCursor *cursor;
  GFile *file;

  guint current_clip;
  double current_time;
  gboolean scrubbing; /* while broome_document_scrub_to signals its change */
  int selected_bone;
  gboolean modified;
  gboolean can_undo;
  gboolean can_redo;

  /* The editing preview (broome_document_set_preview), owned; NULL: the document's own. A
   * preview of a few tracks borrows the others from the document: borrowed[i * kinds + k]
   * is set for those (NULL for a clip that owns every track). */
  BSkeleton *preview_skeleton;
  BClip *preview_clip;
  guint8 *preview_borrowed;
  int interp_override; /* -1 or a BInterp for the shown pose */

  /* The idle that makes the cursor's tables ahead, a bone at a time (prepare_step) */
  guint prepare_id;
  guint prepare_bone;
};

G_DEFINE_FINAL_TYPE (BroomeDocument, broome_document, G_TYPE_OBJECT)

enum
{
  PROP_0,
  PROP_CURRENT_CLIP,
  PROP_CURRENT_TIME,
  PROP_SELECTED_BONE,
  PROP_MODIFIED,
  PROP_CAN_UNDO,
  PROP_CAN_REDO,
  PROP_FILE,
  N_PROPS
};

enum
{
  CHANGED,
  POSE_CHANGED,
  REPLACED,
  STEP_ENDED,
  N_SIGNALS
};

static GParamSpec *properties[N_PROPS];
static guint signals[N_SIGNALS];

/* The cursor's tables for the shown clip, made in idle time for a couple of milliseconds at a
 * time rather than by the first click back on the timeline (b_sample_cursor_prepare). */
static gboolean
prepare_step (gpointer data)
{
  BroomeDocument *self = data;
  const BClip *clip = broome_document_get_clip (self);
  guint n = clip != NULL ? clip->bones->len : 0;
  gint64 end = g_get_monotonic_time () + 2000;

  while (self->prepare_bone < n && g_get_monotonic_time () < end)
    b_sample_cursor_prepare (self->cursor, clip, self->prepare_bone++);
  if (self->prepare_bone < n)
    return G_SOURCE_CONTINUE;
  self->prepare_id = 0;
  return G_SOURCE_REMOVE;
}

/* The pose at the current time. The pose and cursor have one slot per bone, so they follow the
 * skeleton's size. */
static void
resample_pose (BroomeDocument *self)
{
  guint n_bones = b_skeleton_n_bones (self->doc->skeleton);

  if (self->pose == NULL || self->pose->n_bones != n_bones)
    {
      g_clear_pointer (&self->pose, b_pose_free);
      g_clear_pointer (&self->cursor, b_sample_cursor_free);
      self->pose = b_pose_new (n_bones);
      self->cursor = b_sample_cursor_new (n_bones);
    }

  if (self->current_clip < b_document_n_clips (self->doc))
    {
      const BClip *clip = broome_document_get_clip (self);
      b_sample_clip (broome_document_get_skeleton (self), clip,
                     b_clip_map_time (clip, self->current_time), self->interp_override,
                     self->cursor, self->pose);
    }
  else
    b_pose_set_rest (self->pose, self->doc->skeleton);

  g_signal_emit (self, signals[POSE_CHANGED], 0);
}

/* The pose again after the document, its current clip or its tracks changed, and the cursor's
 * tables made ahead for them, from the first bone again (a change of the time alone needs only
 * resample_pose). */
static void
broome_document_resample (BroomeDocument *self)
{
  resample_pose (self);
  if (self->current_clip >= b_document_n_clips (self->doc))
    return;
  self->prepare_bone = 0;
  if (self->prepare_id == 0)
    self->prepare_id = g_idle_add_full (G_PRIORITY_LOW, prepare_step, self, NULL);
}

static void
broome_document_update_state (BroomeDocument *self)
{
  gboolean modified = b_undo_stack_is_modified (self->undo);
  gboolean can_undo = b_undo_stack_can_undo (self->undo);
  gboolean can_redo = b_undo_stack_can_redo (self->undo);

  g_object_freeze_notify (G_OBJECT (self));
  if (modified != self->modified)
    {
      self->modified = modified;
      g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_MODIFIED]);
    }
  if (can_undo != self->can_undo)
    {
      self->can_undo = can_undo;
      g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_CAN_UNDO]);
    }
  if (can_redo != self->can_redo)
    {
      self->can_redo = can_redo;
      g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_CAN_REDO]);
    }
  g_object_thaw_notify (G_OBJECT (self));
}

/* Commands may remove bones or clips under the selection, so both are clamped before anyone
 * hears about the change. */
static void
broome_document_fix_state (BroomeDocument *self)
{
  guint n_clips = b_document_n_clips (self->doc);
  int n_bones = (int)b_skeleton_n_bones (self->doc->skeleton);

  if (n_clips > 0 && self->current_clip >= n_clips)
    {
      self->current_clip = n_clips - 1;
      g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_CURRENT_CLIP]);
    }
  if (self->selected_bone >= n_bones)
    {
      self->selected_bone = -1;
      g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_SELECTED_BONE]);
    }
}

/* Frees the preview; the tracks it borrowed stay the document's. */
static void
drop_preview (BroomeDocument *self)
{
  if (self->preview_clip != NULL && self->preview_borrowed != NULL)
    for (guint b = 0; b < self->preview_clip->bones->len; b++)
      for (guint k = 0; k < B_TRACK_N_KINDS; k++)
        if (self->preview_borrowed[b * B_TRACK_N_KINDS + k])
          g_array_index (self->preview_clip->bones, BBoneTracks, b).tracks[k] = NULL;
  g_clear_pointer (&self->preview_borrowed, g_free);
  g_clear_pointer (&self->preview_skeleton, b_skeleton_free);
  g_clear_pointer (&self->preview_clip, b_clip_free);
}

static void
undo_changed_cb (gpointer user_data, BChange changes)
{
  BroomeDocument *self = user_data;

  /* A preview shows an edit of the state before this change: it is stale now. */
  drop_preview (self);
  broome_document_fix_state (self);
  if (self->cursor != NULL)
    b_sample_cursor_reset (self->cursor);
  g_signal_emit (self, signals[CHANGED], 0, (guint)changes);
  broome_document_resample (self);
}

static void
undo_state_changed_cb (gpointer user_data)
{
  broome_document_update_state (user_data);
  g_signal_emit (user_data, signals[STEP_ENDED], 0);
}

static const BUndoCallbacks undo_callbacks = {
  .changed = undo_changed_cb,
  .state_changed = undo_state_changed_cb,
};

static void
broome_document_finalize (GObject *object)
{
  BroomeDocument *self = BROOME_DOCUMENT (object);

  g_clear_pointer (&self->undo, b_undo_stack_free);
  g_clear_pointer (&self->doc, b_document_free);
  g_clear_pointer (&self->pose, b_pose_free);
  g_clear_handle_id (&self->prepare_id, g_source_remove);
  g_clear_pointer (&self->cursor, b_sample_cursor_free);
  g_clear_object (&self->file);
  drop_preview (self);

  G_OBJECT_CLASS (broome_document_parent_class)->finalize (object);
}

static void
broome_document_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  BroomeDocument *self = BROOME_DOCUMENT (object);

  switch (prop_id)
    {
    case PROP_CURRENT_CLIP:
      g_value_set_uint (value, self->current_clip);
      break;
    case PROP_CURRENT_TIME:
      g_value_set_double (value, self->current_time);
      break;
    case PROP_SELECTED_BONE:
      g_value_set_int (value, self->selected_bone);
      break;
    case PROP_MODIFIED:
      g_value_set_boolean (value, self->modified);
      break;
    case PROP_CAN_UNDO:
      g_value_set_boolean (value, self->can_undo);
      break;
    case PROP_CAN_REDO:
      g_value_set_boolean (value, self->can_redo);
      break;
    case PROP_FILE:
      g_value_set_object (value, self->file);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_document_set_property (GObject *object, guint prop_id, const GValue *value,
                              GParamSpec *pspec)
{
  BroomeDocument *self = BROOME_DOCUMENT (object);

  switch (prop_id)
    {
    case PROP_CURRENT_CLIP:
      broome_document_set_current_clip (self, g_value_get_uint (value));
      break;
    case PROP_CURRENT_TIME:
      broome_document_set_current_time (self, g_value_get_double (value));
      break;
    case PROP_SELECTED_BONE:
      broome_document_set_selected_bone (self, g_value_get_int (value));
      break;
    case PROP_FILE:
      broome_document_set_file (self, g_value_get_object (value));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_document_class_init (BroomeDocumentClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);

  object_class->finalize = broome_document_finalize;
  object_class->get_property = broome_document_get_property;
  object_class->set_property = broome_document_set_property;

  properties[PROP_CURRENT_CLIP]
      = g_param_spec_uint ("current-clip", NULL, NULL, 0, G_MAXUINT, 0,
                           G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  properties[PROP_CURRENT_TIME]
      = g_param_spec_double ("current-time", NULL, NULL, 0, G_MAXDOUBLE, 0,
                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  properties[PROP_SELECTED_BONE]
      = g_param_spec_int ("selected-bone", NULL, NULL, -1, G_MAXINT, -1,
                          G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  properties[PROP_MODIFIED] = g_param_spec_boolean ("modified", NULL, NULL, FALSE,
                                                    G_PARAM_READABLE | G_PARAM_STATIC_STRINGS);
  properties[PROP_CAN_UNDO] = g_param_spec_boolean ("can-undo", NULL, NULL, FALSE,
                                                    G_PARAM_READABLE | G_PARAM_STATIC_STRINGS);
  properties[PROP_CAN_REDO] = g_param_spec_boolean ("can-redo", NULL, NULL, FALSE,
                                                    G_PARAM_READABLE | G_PARAM_STATIC_STRINGS);
  properties[PROP_FILE]
      = g_param_spec_object ("file", NULL, NULL, G_TYPE_FILE,
                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, properties);

  /* changed (BChange flags): after a command, undo or redo, before the pose is re-sampled. */
  signals[CHANGED] = g_signal_new ("changed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL,
                                   NULL, NULL, G_TYPE_NONE, 1, G_TYPE_UINT);
  /* pose-changed: the sampled pose is new (time, clip or document changed). */
  signals[POSE_CHANGED] = g_signal_new ("pose-changed", G_TYPE_FROM_CLASS (klass),
                                        G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  /* replaced: another document was swapped in (views re-frame), after "changed". */
  signals[REPLACED] = g_signal_new ("replaced", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0,
                                    NULL, NULL, NULL, G_TYPE_NONE, 0);
  /* step-ended: the history moved by a whole step (a command outside a group, a group's end,
   * undo, redo, save, replace); autosave writes then, never halfway through a drag. */
  signals[STEP_ENDED] = g_signal_new ("step-ended", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST,
                                      0, NULL, NULL, NULL, G_TYPE_NONE, 0);
}

static void
broome_document_init (BroomeDocument *self)
{
  self->selected_bone = -1;
  self->interp_override = -1;
}

BroomeDocument *
broome_document_new (BDocument *doc, GFile *file)
{
  BroomeDocument *self;

  g_return_val_if_fail (doc != NULL, NULL);
  g_return_val_if_fail (file == NULL || G_IS_FILE (file), NULL);

  self = g_object_new (BROOME_TYPE_DOCUMENT, NULL);
  self->doc = doc;
  self->undo = b_undo_stack_new (doc, &undo_callbacks, self);
  g_set_object (&self->file, file);
  broome_document_update_state (self);
  broome_document_resample (self);
  return self;
}

void
broome_document_replace (BroomeDocument *self, BDocument *doc, GFile *file)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (doc != NULL);

  g_object_freeze_notify (G_OBJECT (self));
  b_undo_stack_reset (self->undo, doc);
  b_document_free (self->doc);
  self->doc = doc;
  self->current_clip = 0;
  self->current_time = 0;
  self->selected_bone = -1;
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_CURRENT_CLIP]);
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_CURRENT_TIME]);
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_SELECTED_BONE]);
  broome_document_set_file (self, file);
  broome_document_update_state (self);
  g_object_thaw_notify (G_OBJECT (self));

  g_signal_emit (self, signals[CHANGED], 0,
                 (guint)(B_CHANGE_SKELETON | B_CHANGE_CLIPS | B_CHANGE_KEYS));
  broome_document_resample (self);
  g_signal_emit (self, signals[REPLACED], 0);
}

const BDocument *
broome_document_get_model (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), NULL);
  return self->doc;
}

const BSkeleton *
broome_document_get_skeleton (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), NULL);
  if (self->preview_skeleton != NULL)
    return self->preview_skeleton;
  return self->doc->skeleton;
}

const BClip *
broome_document_get_clip (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), NULL);
  if (self->current_clip >= b_document_n_clips (self->doc))
    return NULL;
  if (self->preview_clip != NULL)
    return self->preview_clip;
  return b_document_clip (self->doc, self->current_clip);
}

const BPose *
broome_document_get_pose (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), NULL);
  return self->pose;
}

void
broome_document_sample (BroomeDocument *self, double t, int interp_override, BPose *pose)
{
  const BClip *clip;

  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (pose != NULL && pose->n_bones == b_skeleton_n_bones (self->doc->skeleton));

  clip = broome_document_get_clip (self);
  if (clip == NULL)
    b_pose_set_rest (pose, broome_document_get_skeleton (self));
  else
    b_sample_clip (broome_document_get_skeleton (self), clip, b_clip_map_time (clip, t),
                   interp_override, NULL, pose);
}

GFile *
broome_document_get_file (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), NULL);
  return self->file;
}

void
broome_document_set_file (BroomeDocument *self, GFile *file)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (file == NULL || G_IS_FILE (file));

  if (g_set_object (&self->file, file))
    g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_FILE]);
}

char *
broome_document_dup_title (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), NULL);

  if (self->file == NULL)
    return g_strdup (_ ("Untitled"));
  return g_file_get_basename (self->file);
}

guint
broome_document_get_current_clip (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), 0);
  return self->current_clip;
}

void
broome_document_set_current_clip (BroomeDocument *self, guint clip)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (clip < b_document_n_clips (self->doc));

  if (clip == self->current_clip)
    return;
  self->current_clip = clip;
  b_sample_cursor_reset (self->cursor);
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_CURRENT_CLIP]);
  /* A shorter clip may not reach the old time. */
  broome_document_set_current_time (self, self->current_time);
  broome_document_resample (self);
}

double
broome_document_get_current_time (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), 0);
  return self->current_time;
}

void
broome_document_set_current_time (BroomeDocument *self, double time)
{
  const BClip *clip;

  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (isfinite (time));

  clip = broome_document_get_clip (self);
  time = CLAMP (time, 0.0, clip != NULL ? clip->duration : 0.0);
  if (time == self->current_time)
    return;
  self->current_time = time;
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_CURRENT_TIME]);
  resample_pose (self);
}

void
broome_document_scrub_to (BroomeDocument *self, double time)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));

  self->scrubbing = TRUE;
  broome_document_set_current_time (self, time);
  self->scrubbing = FALSE;
}

gboolean
broome_document_is_scrubbing (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  return self->scrubbing;
}

int
broome_document_get_selected_bone (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), -1);
  return self->selected_bone;
}

void
broome_document_set_selected_bone (BroomeDocument *self, int bone)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (bone >= -1 && bone < (int)b_skeleton_n_bones (self->doc->skeleton));

  if (bone == self->selected_bone)
    return;
  self->selected_bone = bone;
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_SELECTED_BONE]);
}

void
broome_document_push (BroomeDocument *self, BCommand *cmd)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (cmd != NULL);
  b_undo_stack_push (self->undo, cmd);
}

void
broome_document_begin_group (BroomeDocument *self, const char *label)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  b_undo_stack_begin_group (self->undo, label);
}

void
broome_document_end_group (BroomeDocument *self)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  b_undo_stack_end_group (self->undo);
}

gboolean
broome_document_can_undo (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  return self->can_undo;
}

gboolean
broome_document_can_redo (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  return self->can_redo;
}

gboolean
broome_document_undo (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  return b_undo_stack_undo (self->undo);
}

gboolean
broome_document_redo (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  return b_undo_stack_redo (self->undo);
}

const char *
broome_document_get_undo_label (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), NULL);
  return b_undo_stack_undo_label (self->undo);
}

const char *
broome_document_get_redo_label (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), NULL);
  return b_undo_stack_redo_label (self->undo);
}

gboolean
broome_document_rename_bone (BroomeDocument *self, guint bone, const char *name, GError **error)
{
  const BSkeleton *skeleton;
  g_autofree char *stripped = NULL;
  int existing;

  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  g_return_val_if_fail (name != NULL, FALSE);
  skeleton = self->doc->skeleton;
  g_return_val_if_fail (bone < b_skeleton_n_bones (skeleton), FALSE);

  stripped = g_strstrip (g_strdup (name));
  if (g_strcmp0 (stripped, b_skeleton_bone (skeleton, bone)->name) == 0)
    return TRUE;
  if (*stripped == '\0')
    {
      g_set_error_literal (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA, _ ("A bone needs a name."));
      return FALSE;
    }
  existing = b_skeleton_find (skeleton, stripped);
  if (existing >= 0 && (guint)existing != bone)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                   _ ("There is already a bone called “%s”."), stripped);
      return FALSE;
    }
  broome_document_push (self, b_command_rename_bone (bone, stripped));
  return TRUE;
}

gboolean
broome_document_reparent_bone (BroomeDocument *self, guint bone, int parent, GError **error)
{
  const BSkeleton *skeleton;

  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  skeleton = self->doc->skeleton;
  g_return_val_if_fail (bone < b_skeleton_n_bones (skeleton), FALSE);
  g_return_val_if_fail (parent >= -1 && parent < (int)b_skeleton_n_bones (skeleton), FALSE);

  if (b_skeleton_bone (skeleton, bone)->parent == parent)
    return TRUE;
  if (parent >= 0 && ((guint)parent == bone || b_skeleton_is_ancestor (skeleton, bone, parent)))
    {
      if ((guint)parent == bone)
        g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                     _ ("“%s” cannot be its own parent."), b_skeleton_bone (skeleton, bone)->name);
      else
        g_set_error (error, G_IO_ERROR, G_IO_ERROR_INVALID_DATA,
                     _ ("“%s” cannot become a child of its own descendant “%s”."),
                     b_skeleton_bone (skeleton, bone)->name,
                     b_skeleton_bone (skeleton, parent)->name);
      return FALSE;
    }
  broome_document_push (self, b_command_reparent_bone (bone, parent));
  return TRUE;
}

gboolean
broome_document_get_modified (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  return self->modified;
}

void
broome_document_mark_saved (BroomeDocument *self)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  b_undo_stack_mark_saved (self->undo);
  broome_document_update_state (self);
}

void
broome_document_mark_unsaved (BroomeDocument *self)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  b_undo_stack_mark_unsaved (self->undo);
  broome_document_update_state (self);
}

/* Added by the keyframe editing (issue 6). */
void
broome_document_set_preview (BroomeDocument *self, BSkeleton *skeleton, BClip *clip)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (skeleton == NULL
                    || b_skeleton_n_bones (skeleton) == b_skeleton_n_bones (self->doc->skeleton));
  g_return_if_fail (clip == NULL || clip->bones->len == b_skeleton_n_bones (self->doc->skeleton));

  if (skeleton == NULL && clip == NULL && self->preview_skeleton == NULL
      && self->preview_clip == NULL)
    return;
  drop_preview (self);
  self->preview_skeleton = skeleton;
  self->preview_clip = clip;
  /* The preview clip may end elsewhere in its segments: no cursor carries over. */
  if (self->cursor != NULL)
    b_sample_cursor_reset (self->cursor);
  broome_document_resample (self);
}

void
broome_document_set_preview_tracks (BroomeDocument *self, BSkeleton *skeleton, guint n_tracks,
                                    const guint *bones, const BTrackKind *kinds, BTrack **tracks)
{
  const BClip *clip;
  BClip *shadow;
  guint n_bones;

  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (n_tracks == 0 || (bones != NULL && kinds != NULL && tracks != NULL));
  g_return_if_fail (self->current_clip < b_document_n_clips (self->doc));

  drop_preview (self);
  clip = b_document_clip (self->doc, self->current_clip);
  n_bones = clip->bones->len;
  /* A clip of the document's own track pointers, but for the ones replaced. */
  shadow = b_clip_new (clip->name, clip->duration, clip->key_rate, 0);
  shadow->loop = clip->loop;
  g_array_set_size (shadow->bones, n_bones);
  self->preview_borrowed = g_new (guint8, n_bones * B_TRACK_N_KINDS);
  memset (self->preview_borrowed, 1, n_bones * B_TRACK_N_KINDS);
  for (guint b = 0; b < n_bones; b++)
    g_array_index (shadow->bones, BBoneTracks, b) = g_array_index (clip->bones, BBoneTracks, b);
  self->preview_clip = shadow;
  for (guint i = 0; i < n_tracks; i++)
    {
      guint slot = bones[i] * B_TRACK_N_KINDS + kinds[i];
      BBoneTracks *bt;
      if (bones[i] >= n_bones || (guint)kinds[i] >= B_TRACK_N_KINDS)
        {
          g_critical ("broome_document_set_preview_tracks: no track %u of bone %u", kinds[i],
                      bones[i]);
          b_track_free (tracks[i]);
          continue;
        }
      bt = &g_array_index (shadow->bones, BBoneTracks, bones[i]);
      if (!self->preview_borrowed[slot])
        b_track_free (bt->tracks[kinds[i]]);
      bt->tracks[kinds[i]] = tracks[i];
      self->preview_borrowed[slot] = 0;
    }
  self->preview_skeleton = skeleton;
  if (self->cursor != NULL)
    b_sample_cursor_reset (self->cursor);
  broome_document_resample (self);
}

void
broome_document_clear_preview (BroomeDocument *self)
{
  broome_document_set_preview (self, NULL, NULL);
}

gboolean
broome_document_has_preview (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), FALSE);
  return self->preview_skeleton != NULL || self->preview_clip != NULL;
}

void
broome_document_set_interp_override (BroomeDocument *self, int interp_override)
{
  g_return_if_fail (BROOME_IS_DOCUMENT (self));
  g_return_if_fail (interp_override >= -1 && interp_override < B_INTERP_N_MODES);

  if (interp_override == self->interp_override)
    return;
  self->interp_override = interp_override;
  if (self->cursor != NULL)
    b_sample_cursor_reset (self->cursor);
  resample_pose (self);
}

int
broome_document_get_interp_override (BroomeDocument *self)
{
  g_return_val_if_fail (BROOME_IS_DOCUMENT (self), -1);
  return self->interp_override;
}
