/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "config.h"

#include "broome-file-chooser.h"

/* Well past the chooser's 150 ms, as that timeout restarts at each change of the name. */
#define RELEASE_DELAY_MS 1000

static gboolean
drop_chooser (gpointer chooser)
{
  g_object_unref (chooser);
  return G_SOURCE_REMOVE;
}

void
broome_file_chooser_release (GtkFileChooserNative **chooser)
{
  GtkFileChooserNative *held = g_steal_pointer (chooser);

  if (held == NULL)
    return;
  g_signal_handlers_disconnect_matched (held, G_SIGNAL_MATCH_ID,
                                        g_signal_lookup ("response", GTK_TYPE_NATIVE_DIALOG), 0,
                                        NULL, NULL, NULL);
  gtk_native_dialog_hide (GTK_NATIVE_DIALOG (held));
  g_timeout_add (RELEASE_DELAY_MS, drop_chooser, held);
}
