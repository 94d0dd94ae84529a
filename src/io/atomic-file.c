/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Atomic replacement of a file: a temporary "NAME.XXXXXX" beside the target (same folder, so
 * the rename cannot cross file systems), written, flushed to disk, renamed over the target. */
#include "config.h"

#include "atomic-file.h"

#include <errno.h>
#include <fcntl.h>
#include <glib/gi18n.h>
#include <glib/gstdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "io.h"

#if BROOME_FAULT_INJECTION
/* Test hook: BROOME_FAIL_AT=N makes the N-th step fail as if the disk had returned EIO, so
 * tests can prove the old file survives each step. Each file has three steps (1 write, 2 flush,
 * 3 rename), counted on across the files of one save (a .gltf's .bin, then the .gltf: 1 to 6);
 * the count starts over when a step sees a value other than the one it counted for. */
G_LOCK_DEFINE_STATIC (injection);

static gboolean
injected_failure (int step)
{
  static char *armed;
  static int count;
  const char *at = g_getenv ("BROOME_FAIL_AT");
  gboolean fail;

  G_LOCK (injection);
  if (g_strcmp0 (at, armed) != 0)
    {
      g_free (armed);
      armed = g_strdup (at);
      count = 0;
    }
  fail = at != NULL && ++count == atoi (at);
  G_UNLOCK (injection);
  if (fail)
    errno = EIO;
  return fail;
}
#define STEP(n, call) (injected_failure (n) ? -1 : (call))
#else
#define STEP(n, call) (call)
#endif

static int
write_all (int fd, const char *data, gsize length)
{
  while (length > 0)
    {
      ssize_t n = write (fd, data, MIN (length, (gsize) G_MAXSSIZE));
      if (n < 0 && errno == EINTR)
        continue;
      if (n < 0)
        return -1;
      data += n;
      length -= (gsize) n;
    }
  return 0;
}

static int
write_parts (int fd, const char *const *parts, const gsize *lengths, guint n_parts)
{
  for (guint i = 0; i < n_parts; i++)
    if (write_all (fd, parts[i], lengths[i]) != 0)
      return -1;
  return 0;
}

/* Makes the rename itself durable; a failure here loses nothing, so it is not reported. */
static void
sync_folder (const char *path)
{
  g_autofree char *folder = g_path_get_dirname (path);
  int fd = g_open (folder, O_RDONLY | O_DIRECTORY, 0);

  if (fd >= 0)
    {
      fsync (fd);
      close (fd);
    }
}

gboolean
b_atomic_write (const char *path, const char *data, gsize length, GError **error)
{
  g_return_val_if_fail (path != NULL && (data != NULL || length == 0), FALSE);

  return b_atomic_write_parts (path, &data, &length, 1, error);
}

gboolean
b_atomic_write_parts (const char *path, const char *const *parts, const gsize *lengths,
                      guint n_parts, GError **error)
{
  g_autofree char *tmp = NULL;
  const char *what;
  GStatBuf st;
  int fd, saved;

  g_return_val_if_fail (path != NULL && (n_parts == 0 || (parts != NULL && lengths != NULL)),
                        FALSE);

  tmp = g_strconcat (path, ".XXXXXX", NULL);
  fd = g_mkstemp_full (tmp, O_RDWR | O_CLOEXEC, 0666);
  if (fd < 0)
    {
      saved = errno;
      g_set_error (error, B_IO_ERROR, B_IO_ERROR_WRITE,
                   _("%s: cannot create a temporary file beside it: %s"), path,
                   g_strerror (saved));
      return FALSE;
    }
  /* Keep the permissions of the file being replaced. */
  if (g_stat (path, &st) == 0 && S_ISREG (st.st_mode))
    fchmod (fd, st.st_mode & 07777);

  if (STEP (1, write_parts (fd, parts, lengths, n_parts)) != 0)
    what = N_("cannot write");
  else if (STEP (2, fsync (fd)) != 0)
    what = N_("cannot flush to disk");
  else
    {
      int closed = close (fd);
      fd = -1;
      if (closed != 0)
        what = N_("cannot write");
      else if (STEP (3, g_rename (tmp, path)) != 0)
        what = N_("cannot replace the file");
      else
        {
          sync_folder (path);
          return TRUE;
        }
    }

  saved = errno;
  if (fd >= 0)
    close (fd);
  g_unlink (tmp);
  g_set_error (error, B_IO_ERROR, B_IO_ERROR_WRITE, "%s: %s: %s", path, _(what),
               g_strerror (saved));
  return FALSE;
}
