/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ui test programs' main-loop helpers, skip plan, application and demo document. */

#include "config.h"

#include "demo.h"
#include "test-ui-common.h"

gboolean
test_wait_for (gboolean (*cond) (gpointer), gpointer data)
{
  for (int i = 0; i < 30000; i++)
    {
      if (cond (data))
        return TRUE;
      while (gtk_events_pending ())
        gtk_main_iteration_do (FALSE);
      if (cond (data))
        return TRUE;
      g_usleep (1000);
    }
  return cond (data);
}

void
test_drain (int rounds)
{
  for (int i = 0; i < rounds; i++)
    {
      while (gtk_events_pending ())
        gtk_main_iteration_do (FALSE);
      g_usleep (2000);
    }
}

gboolean
test_gtk_init (int *argc, char ***argv)
{
  g_test_init (argc, argv, NULL);
  /* A display left with a stale accessibility bus address would make GTK warn (fatal here). */
  g_setenv ("NO_AT_BRIDGE", "1", TRUE);
  if (!gtk_init_check (argc, argv))
    {
      test_skip_all ("no X display");
      return FALSE;
    }
  return TRUE;
}

int
test_skip_all (const char *reason)
{
  g_print ("1..0 # SKIP %s\n", reason);
  return 0;
}

BroomeApplication *
test_application_new (void)
{
  BroomeApplication *app = broome_application_new ();

  g_application_set_flags (G_APPLICATION (app),
                           G_APPLICATION_HANDLES_OPEN | G_APPLICATION_NON_UNIQUE);
  g_assert_true (g_application_register (G_APPLICATION (app), NULL, NULL));
  return app;
}

BroomeWindow *
test_activate_window (BroomeApplication *app, int x, int y)
{
  BroomeWindow *window;

  g_application_activate (G_APPLICATION (app));
  window = BROOME_WINDOW (gtk_application_get_active_window (GTK_APPLICATION (app)));
  g_assert_nonnull (window);
  gtk_window_move (GTK_WINDOW (window), x, y);
  return window;
}

BDocument *
test_demo (void)
{
  g_autoptr (GError) error = NULL;
  BDocument *doc = b_demo_load (&error);

  g_assert_no_error (error);
  return doc;
}
