/* SPDX-License-Identifier: GPL-3.0-or-later */
/* BroomeOutliner: the bone hierarchy as a tree, in step with the document's selection; bones
 * are renamed in place and reparented by drag and drop, both through undoable commands. */
#pragma once

#include <gtk/gtk.h>

#include "broome-document.h"

G_BEGIN_DECLS

#define BROOME_TYPE_OUTLINER (broome_outliner_get_type ())
G_DECLARE_FINAL_TYPE (BroomeOutliner, broome_outliner, BROOME, OUTLINER, GtkBin)

/* Columns of the tree store, for tests and extensions. */
enum
{
  BROOME_OUTLINER_COLUMN_BONE, /* int: bone index */
  BROOME_OUTLINER_COLUMN_NAME, /* string */
  BROOME_OUTLINER_N_COLUMNS
};

GtkWidget *broome_outliner_new (void);
BroomeDocument *broome_outliner_get_document (BroomeOutliner *self);
void broome_outliner_set_document (BroomeOutliner *self, BroomeDocument *document);
GtkTreeView *broome_outliner_get_tree_view (BroomeOutliner *self);

/* What editing in the tree does; both refuse with the "message" signal (a translated string)
 * and return FALSE: a duplicate or empty name, a parent that would make a cycle. */
gboolean broome_outliner_rename (BroomeOutliner *self, guint bone, const char *name);
gboolean broome_outliner_reparent (BroomeOutliner *self, guint bone, int parent);

G_END_DECLS
