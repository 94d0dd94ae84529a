/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The benchmark timing log and playback driver (broome-frame-log.h): a few lines of state so
 * that the editor's render handlers, paints and scrubs can be timed from outside. */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "broome-frame-log.h"

static FILE *log_file;
static gboolean log_checked;

static FILE *
log_stream (void)
{
  if (!log_checked)
    {
      const char *path = g_getenv ("BROOME_FRAME_LOG");
      log_checked = TRUE;
      if (path != NULL && *path != '\0')
        {
          log_file = fopen (path, "a");
          if (log_file == NULL)
            g_warning ("BROOME_FRAME_LOG: cannot write %s", path);
        }
    }
  return log_file;
}

gboolean
broome_frame_log_enabled (void)
{
  return log_stream () != NULL;
}

void
broome_frame_log (const char *event, const char *format, ...)
{
  FILE *f = log_stream ();
  va_list args;

  if (f == NULL)
    return;
  fprintf (f, "%" G_GINT64_FORMAT " %s ", g_get_monotonic_time (), event);
  va_start (args, format);
  vfprintf (f, format, args);
  va_end (args);
  fputc ('\n', f);
  /* Read while the editor runs; a line must not wait in a buffer. */
  fflush (f);
}

static void
on_after_paint (GdkFrameClock *clock, gpointer user_data)
{
  broome_frame_log ("paint", "%" G_GINT64_FORMAT, gdk_frame_clock_get_frame_counter (clock));
}

typedef struct
{
  BroomeDocument *document; /* weak */
  gint64 start;
} Play;

static gboolean
play_tick (GtkWidget *widget, GdkFrameClock *clock, gpointer user_data)
{
  Play *play = user_data;
  const BClip *clip;
  gint64 now = gdk_frame_clock_get_frame_time (clock);

  if (play->document == NULL)
    return G_SOURCE_REMOVE;
  clip = broome_document_get_clip (play->document);
  if (clip == NULL || !(clip->duration > 0))
    return G_SOURCE_CONTINUE;
  if (play->start == 0)
    play->start = now;
  broome_document_set_current_time (play->document,
                                    fmod ((now - play->start) * 1e-6, clip->duration));
  return G_SOURCE_CONTINUE;
}

static void
play_free (gpointer data)
{
  Play *play = data;

  g_clear_weak_pointer (&play->document);
  g_free (play);
}

void
broome_frame_log_watch (GtkWidget *widget, BroomeDocument *document)
{
  GtkWidget *toplevel = gtk_widget_get_toplevel (widget);
  GdkFrameClock *clock = gtk_widget_get_frame_clock (widget);
  const char *select = g_getenv ("BROOME_BENCH_SELECT");

  if (!broome_frame_log_enabled () || clock == NULL
      || g_object_get_data (G_OBJECT (toplevel), "broome-frame-log"))
    return;
  g_object_set_data (G_OBJECT (toplevel), "broome-frame-log", GINT_TO_POINTER (1));
  g_signal_connect (clock, "after-paint", G_CALLBACK (on_after_paint), NULL);
  if (document == NULL)
    return;
  if (select != NULL)
    broome_document_set_selected_bone (document, atoi (select));
  if (g_strcmp0 (g_getenv ("BROOME_BENCH_PLAY"), "1") == 0)
    {
      Play *play = g_new0 (Play, 1);
      g_set_weak_pointer (&play->document, document);
      gtk_widget_add_tick_callback (toplevel, play_tick, play, play_free);
    }
}
