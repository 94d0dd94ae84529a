/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeOutliner: the skeleton as a GtkTreeStore, selection both ways, rename and reparent. */

#include "config.h"

#include "broome-outliner.h"

struct _BroomeOutliner
{
  GtkBin parent_instance;

  /* template widgets */
  GtkTreeView *tree_view;
  GtkTreeStore *store;
  GtkTreeSelection *selection;
  GtkTreeViewColumn *name_column;
  GtkCellRenderer *name_renderer;

  /* owned */
  BroomeDocument *document;

  gulong changed_id;
  gulong selection_id;
  /* Set while the tree follows the document, so the echo is not sent back. */
  gboolean syncing;
  /* Set between drag-drop and its data: GtkTreeView also asks for the row's data while the
   * pointer merely moves over it, to decide whether a drop would be possible. */
  gboolean dropping;
};

G_DEFINE_FINAL_TYPE (BroomeOutliner, broome_outliner, GTK_TYPE_BIN)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  N_PROPS
};

enum
{
  MESSAGE,
  N_SIGNALS
};

static GParamSpec *properties[N_PROPS];
static guint signals[N_SIGNALS];

static const GtkTargetEntry row_targets[] = {
  { (char *)"GTK_TREE_MODEL_ROW", GTK_TARGET_SAME_WIDGET, 0 },
};

static void
add_children (BroomeOutliner *self, const BSkeleton *skeleton, int bone, GtkTreeIter *parent)
{
  g_autofree guint *children = g_new (guint, MAX (b_skeleton_n_bones (skeleton), 1));
  guint n = b_skeleton_children (skeleton, bone, children, b_skeleton_n_bones (skeleton));

  for (guint i = 0; i < n; i++)
    {
      GtkTreeIter iter;

      gtk_tree_store_insert_with_values (
          self->store, &iter, parent, -1, BROOME_OUTLINER_COLUMN_BONE, (int)children[i],
          BROOME_OUTLINER_COLUMN_NAME, b_skeleton_bone (skeleton, children[i])->name, -1);
      add_children (self, skeleton, (int)children[i], &iter);
    }
}

static gboolean
find_bone_cb (GtkTreeModel *model, GtkTreePath *path, GtkTreeIter *iter, gpointer data)
{
  gpointer *find = data;
  int bone;

  gtk_tree_model_get (model, iter, BROOME_OUTLINER_COLUMN_BONE, &bone, -1);
  if (bone != GPOINTER_TO_INT (find[0]))
    return FALSE;
  find[1] = gtk_tree_path_copy (path);
  return TRUE;
}

static GtkTreePath *
path_of_bone (BroomeOutliner *self, int bone)
{
  gpointer find[2] = { GINT_TO_POINTER (bone), NULL };

  gtk_tree_model_foreach (GTK_TREE_MODEL (self->store), find_bone_cb, find);
  return find[1];
}

static void
sync_selection (BroomeOutliner *self)
{
  int bone = self->document ? broome_document_get_selected_bone (self->document) : -1;
  g_autoptr (GtkTreePath) path = NULL;

  self->syncing = TRUE;
  if (bone < 0 || (path = path_of_bone (self, bone)) == NULL)
    gtk_tree_selection_unselect_all (self->selection);
  else
    {
      gtk_tree_view_expand_to_path (self->tree_view, path);
      /* The cursor too, so arrow keys go on from the bone picked in a view. */
      gtk_tree_view_set_cursor (self->tree_view, path, NULL, FALSE);
      gtk_tree_selection_select_path (self->selection, path);
      if (gtk_widget_get_realized (GTK_WIDGET (self->tree_view)))
        gtk_tree_view_scroll_to_cell (self->tree_view, path, NULL, FALSE, 0, 0);
    }
  self->syncing = FALSE;
}

static void
rebuild (BroomeOutliner *self)
{
  self->syncing = TRUE;
  gtk_tree_store_clear (self->store);
  if (self->document != NULL)
    add_children (self, broome_document_get_skeleton (self->document), -1, NULL);
  gtk_tree_view_expand_all (self->tree_view);
  self->syncing = FALSE;
  sync_selection (self);
}

static void
on_document_changed (BroomeDocument *document, guint changes, BroomeOutliner *self)
{
  if (changes & B_CHANGE_SKELETON)
    rebuild (self);
}

static void
on_selection_changed (GtkTreeSelection *selection, BroomeOutliner *self)
{
  GtkTreeModel *model;
  GtkTreeIter iter;
  int bone = -1;

  if (self->syncing || self->document == NULL)
    return;
  if (gtk_tree_selection_get_selected (selection, &model, &iter))
    gtk_tree_model_get (model, &iter, BROOME_OUTLINER_COLUMN_BONE, &bone, -1);
  broome_document_set_selected_bone (self->document, bone);
}

static void
refuse (BroomeOutliner *self, const char *message)
{
  g_signal_emit (self, signals[MESSAGE], 0, message);
}

gboolean
broome_outliner_rename (BroomeOutliner *self, guint bone, const char *name)
{
  g_autoptr (GError) error = NULL;

  g_return_val_if_fail (BROOME_IS_OUTLINER (self), FALSE);
  g_return_val_if_fail (self->document != NULL, FALSE);

  if (broome_document_rename_bone (self->document, bone, name, &error))
    return TRUE;
  refuse (self, error->message);
  return FALSE;
}

gboolean
broome_outliner_reparent (BroomeOutliner *self, guint bone, int parent)
{
  g_autoptr (GError) error = NULL;

  g_return_val_if_fail (BROOME_IS_OUTLINER (self), FALSE);
  g_return_val_if_fail (self->document != NULL, FALSE);

  if (broome_document_reparent_bone (self->document, bone, parent, &error))
    return TRUE;
  refuse (self, error->message);
  return FALSE;
}

/* Names are editable only while a rename runs, so a click on a selected row (or the start of a
 * drag) selects instead of opening the entry. */
static void
start_rename (BroomeOutliner *self, GtkTreePath *path)
{
  g_object_set (self->name_renderer, "editable", TRUE, NULL);
  gtk_tree_view_set_cursor (self->tree_view, path, self->name_column, TRUE);
}

static void
on_name_renderer_editing_done (BroomeOutliner *self)
{
  g_object_set (self->name_renderer, "editable", FALSE, NULL);
}

static void
on_name_renderer_edited (GtkCellRendererText *renderer, const char *path_string,
                         const char *new_text, BroomeOutliner *self)
{
  GtkTreeIter iter;
  int bone;

  on_name_renderer_editing_done (self);
  if (self->document == NULL
      || !gtk_tree_model_get_iter_from_string (GTK_TREE_MODEL (self->store), &iter, path_string))
    return;
  gtk_tree_model_get (GTK_TREE_MODEL (self->store), &iter, BROOME_OUTLINER_COLUMN_BONE, &bone, -1);
  broome_outliner_rename (self, (guint)bone, new_text);
}

static gboolean
on_tree_view_drag_drop (GtkTreeView *tree_view, GdkDragContext *context, int x, int y, guint time,
                        BroomeOutliner *self)
{
  self->dropping = TRUE;
  return FALSE; /* GtkTreeView's own handler asks for the data */
}

/* The store would move the row itself; the skeleton is the truth, so the drop becomes a
 * reparent command and the tree is rebuilt from the document. */
static void
on_tree_view_drag_data_received (GtkTreeView *tree_view, GdkDragContext *context, int x, int y,
                                 GtkSelectionData *data, guint info, guint time,
                                 BroomeOutliner *self)
{
  g_autoptr (GtkTreePath) source = NULL;
  g_autoptr (GtkTreePath) dest = NULL;
  GtkTreeModel *model = NULL;
  GtkTreeViewDropPosition position;
  GtkTreeIter iter;
  int bone, parent = -1;
  gboolean ok = FALSE;

  /* While hovering, GtkTreeView only works out the drag status (its store is not touched). */
  if (!self->dropping)
    return;
  self->dropping = FALSE;
  g_signal_stop_emission_by_name (tree_view, "drag-data-received");

  if (self->document == NULL || !gtk_tree_get_row_drag_data (data, &model, &source)
      || model != GTK_TREE_MODEL (self->store) || !gtk_tree_model_get_iter (model, &iter, source))
    {
      gtk_drag_finish (context, FALSE, FALSE, time);
      return;
    }
  gtk_tree_model_get (model, &iter, BROOME_OUTLINER_COLUMN_BONE, &bone, -1);

  if (gtk_tree_view_get_dest_row_at_pos (tree_view, x, y, &dest, &position))
    {
      GtkTreeIter dest_iter;

      gtk_tree_model_get_iter (model, &dest_iter, dest);
      gtk_tree_model_get (model, &dest_iter, BROOME_OUTLINER_COLUMN_BONE, &parent, -1);
      /* Dropping between rows makes a sibling of the row, onto a row a child of it. */
      if (position == GTK_TREE_VIEW_DROP_BEFORE || position == GTK_TREE_VIEW_DROP_AFTER)
        parent = b_skeleton_bone (broome_document_get_skeleton (self->document), parent)->parent;
    }
  ok = broome_outliner_reparent (self, (guint)bone, parent);
  gtk_drag_finish (context, ok, FALSE, time);
}

static gboolean
on_tree_view_key_press_event (GtkTreeView *tree_view, GdkEventKey *event, BroomeOutliner *self)
{
  g_autoptr (GtkTreePath) path = NULL;

  if (event->keyval != GDK_KEY_F2)
    return GDK_EVENT_PROPAGATE;
  gtk_tree_view_get_cursor (tree_view, &path, NULL);
  if (path != NULL)
    start_rename (self, path);
  return GDK_EVENT_STOP;
}

static void
on_tree_view_row_activated (GtkTreeView *tree_view, GtkTreePath *path, GtkTreeViewColumn *column,
                            BroomeOutliner *self)
{
  start_rename (self, path);
}

static void
broome_outliner_dispose (GObject *object)
{
  BroomeOutliner *self = BROOME_OUTLINER (object);

  broome_outliner_set_document (self, NULL);
  G_OBJECT_CLASS (broome_outliner_parent_class)->dispose (object);
}

static void
broome_outliner_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  BroomeOutliner *self = BROOME_OUTLINER (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT:
      g_value_set_object (value, self->document);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_outliner_set_property (GObject *object, guint prop_id, const GValue *value,
                              GParamSpec *pspec)
{
  BroomeOutliner *self = BROOME_OUTLINER (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT:
      broome_outliner_set_document (self, g_value_get_object (value));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
broome_outliner_class_init (BroomeOutlinerClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = broome_outliner_dispose;
  object_class->get_property = broome_outliner_get_property;
  object_class->set_property = broome_outliner_set_property;

  properties[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, BROOME_TYPE_DOCUMENT,
                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, properties);

  /* message (string): an edit was refused; the window shows why. */
  signals[MESSAGE] = g_signal_new ("message", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL,
                                   NULL, NULL, G_TYPE_NONE, 1, G_TYPE_STRING);

  gtk_widget_class_set_template_from_resource (widget_class,
                                               "/io/github/broome/Broome/broome-outliner.ui");
  gtk_widget_class_bind_template_child (widget_class, BroomeOutliner, tree_view);
  gtk_widget_class_bind_template_child (widget_class, BroomeOutliner, store);
  gtk_widget_class_bind_template_child (widget_class, BroomeOutliner, selection);
  gtk_widget_class_bind_template_child (widget_class, BroomeOutliner, name_column);
  gtk_widget_class_bind_template_child (widget_class, BroomeOutliner, name_renderer);
  gtk_widget_class_bind_template_callback (widget_class, on_selection_changed);
  gtk_widget_class_bind_template_callback (widget_class, on_name_renderer_edited);
  gtk_widget_class_bind_template_callback (widget_class, on_tree_view_drag_drop);
  gtk_widget_class_bind_template_callback (widget_class, on_tree_view_drag_data_received);
  gtk_widget_class_bind_template_callback (widget_class, on_tree_view_key_press_event);
}

static void
broome_outliner_init (BroomeOutliner *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));

  g_signal_connect (self->tree_view, "row-activated", G_CALLBACK (on_tree_view_row_activated),
                    self);
  g_signal_connect_swapped (self->name_renderer, "editing-canceled",
                            G_CALLBACK (on_name_renderer_editing_done), self);

  gtk_tree_view_enable_model_drag_source (self->tree_view, GDK_BUTTON1_MASK, row_targets,
                                          G_N_ELEMENTS (row_targets), GDK_ACTION_MOVE);
  gtk_tree_view_enable_model_drag_dest (self->tree_view, row_targets, G_N_ELEMENTS (row_targets),
                                        GDK_ACTION_MOVE);
}

GtkWidget *
broome_outliner_new (void)
{
  return g_object_new (BROOME_TYPE_OUTLINER, NULL);
}

BroomeDocument *
broome_outliner_get_document (BroomeOutliner *self)
{
  g_return_val_if_fail (BROOME_IS_OUTLINER (self), NULL);
  return self->document;
}

GtkTreeView *
broome_outliner_get_tree_view (BroomeOutliner *self)
{
  g_return_val_if_fail (BROOME_IS_OUTLINER (self), NULL);
  return self->tree_view;
}

void
broome_outliner_set_document (BroomeOutliner *self, BroomeDocument *document)
{
  g_return_if_fail (BROOME_IS_OUTLINER (self));
  g_return_if_fail (document == NULL || BROOME_IS_DOCUMENT (document));

  if (self->document == document)
    return;
  if (self->document != NULL)
    {
      g_clear_signal_handler (&self->changed_id, self->document);
      g_clear_signal_handler (&self->selection_id, self->document);
      g_clear_object (&self->document);
    }
  if (document != NULL)
    {
      self->document = g_object_ref (document);
      self->changed_id
          = g_signal_connect (document, "changed", G_CALLBACK (on_document_changed), self);
      self->selection_id = g_signal_connect_swapped (document, "notify::selected-bone",
                                                     G_CALLBACK (sync_selection), self);
    }
  rebuild (self);
  g_object_notify_by_pspec (G_OBJECT (self), properties[PROP_DOCUMENT]);
}
