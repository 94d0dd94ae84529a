/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The renderer alone (figure 4 without the toolkit): the editor's four views at 640x480 on an
 * offscreen EGL context (Mesa's surfaceless platform), during 60 Hz playback of a BVH file
 * with the benchmark's onion skin (8 keys each side of the whole skeleton; --inbetweens adds
 * their in-betweens) and the trail of a selected bone. Prints the median and 95th percentile of the process CPU
 * time (the rasterizer's threads included) and wall time of the four draws per frame, each
 * ended by glFinish, and of the scene build. Exits 77 without a GL 3.3 context. */
#include "config.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "../common/egl-offscreen.h"
#include "bench-common.h"
#include "camera.h"
#include "io.h"
#include "renderer.h"
#include "scene.h"

#define W 640
#define H 480

static double
process_cpu_seconds (void)
{
  struct timespec t;

  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

/* A colour and depth target per view, as each viewport has. */
static GLuint
make_framebuffer (void)
{
  GLuint fbo, rb[2];

  glGenFramebuffers (1, &fbo);
  glBindFramebuffer (GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers (2, rb);
  glBindRenderbuffer (GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorage (GL_RENDERBUFFER, GL_RGBA8, W, H);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glBindRenderbuffer (GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorage (GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, W, H);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  return fbo;
}

static BRenderer *
make_renderer (void)
{
  char *sources[B_N_SHADERS];
  g_autoptr (GError) error = NULL;
  BRenderer *r;

  for (int i = 0; i < B_N_SHADERS; i++)
    {
      g_autofree char *path = g_build_filename (BENCH_SHADER_DIR, b_shader_file_name (i), NULL);

      if (!g_file_get_contents (path, &sources[i], NULL, &error))
        g_error ("%s", error->message);
    }
  r = b_renderer_new ((const char *const *) sources, &error);
  if (r == NULL)
    g_error ("%s", error->message);
  for (int i = 0; i < B_N_SHADERS; i++)
    g_free (sources[i]);
  return r;
}

static void
report (const char *what, double *values, guint n)
{
  double median = bench_median (values, n);

  printf ("%-28s median %8.3f ms  p95 %8.3f ms\n", what, median * 1e3,
          bench_percentile (values, n, 0.95) * 1e3);
}

int
main (int argc, char **argv)
{
  static const BView views[B_VIEW_N_VIEWS] = { B_VIEW_TOP, B_VIEW_PERSPECTIVE, B_VIEW_FRONT, B_VIEW_SIDE };
  g_autoptr (GError) error = NULL;
  g_autoptr (BScene) scene = b_scene_new ();
  g_autoptr (BPose) pose = NULL;
  g_autoptr (BSampleCursor) cursor = NULL;
  BDocument *doc;
  const BClip *clip;
  BSceneSettings settings;
  BSceneInput input = { 0 };
  BRenderOptions options;
  BCamera cameras[4];
  GLuint fbos[4];
  BRenderer *renderers[4];
  gboolean inbetweens = FALSE, seek = FALSE;
  int frames = 240, bones = 100, keys = 8;
  g_autofree char *file = NULL, *why = NULL;
  EGLDisplay display;
  EGLContext context;
  GOptionEntry entries[] = {
    { "frames", 0, 0, G_OPTION_ARG_INT, &frames, "Frames to time (240)", "N" },
    { "bones", 0, 0, G_OPTION_ARG_INT, &bones,
      "Without a file: bones of the generated clip (100)", "N" },
    { "ghosts", 0, 0, G_OPTION_ARG_INT, &keys, "Key ghosts each side (8)", "N" },
    { "inbetweens", 0, 0, G_OPTION_ARG_NONE, &inbetweens,
      "Also the ghosts' in-betweens at 60 Hz (the editor's default)", NULL },
    { "seek", 0, 0, G_OPTION_ARG_NONE, &seek,
      "Jump about the clip at every frame (clicks on the timeline) instead of playing", NULL },
    { NULL },
  };
  g_autoptr (GOptionContext) options_parser = g_option_context_new ("[FILE.bvh]");
  guint n = 0;
  double *cpu, *wall, *build;
  BVec3 min, max;

  /* as the editor's start-up does */
  b_renderer_keep_freed_memory ();
  g_option_context_add_main_entries (options_parser, entries, NULL);
  if (!g_option_context_parse (options_parser, &argc, &argv, &error) || argc > 2 || frames < 1
      || bones < 1)
    {
      fprintf (stderr, "%s\n", error ? error->message : "usage: bench-draw [OPTION...] [FILE.bvh]");
      return 2;
    }
  file = g_strdup (argc > 1 ? argv[1] : NULL);
  if (!test_egl_offscreen_context (&display, &context, &why))
    {
      fprintf (stderr, "%s\n", why);
      return 77;
    }
  /* Mocap-like: keys at 30 fps for 20 s, as the editor benchmark's generated files. */
  doc = file ? b_io_load (file, &error)
             : bench_mocap_document ((guint) bones, 20.0, 30.0, B_INTERP_SLERP, 400 + bones);
  if (doc == NULL)
    g_error ("%s", error->message);
  clip = b_document_clip (doc, 0);
  pose = b_pose_new (doc->skeleton->bones->len);
  cursor = b_sample_cursor_new (doc->skeleton->bones->len);

  /* The benchmark's settings (build-aux/bench/run.py writes them for the editor). */
  b_scene_settings_init (&settings);
  settings.onion_scope = B_ONION_SKELETON;
  settings.onion_keys_before = settings.onion_keys_after = (guint) MAX (keys, 0);
  settings.frame_rate = 60.0;
  settings.onion_inbetweens = inbetweens;
  input.skeleton = doc->skeleton;
  input.pose = pose;
  input.clip = clip;
  input.selected = MIN (5, (int) doc->skeleton->bones->len - 1);
  input.settings = &settings;

  /* One renderer per view, as each viewport has (its own cached background). */
  renderers[0] = make_renderer ();
  for (int v = 1; v < 4; v++)
    renderers[v] = b_renderer_new_sharing (renderers[0]);
  b_render_options_init (&options);
  b_sample_clip (doc->skeleton, clip, 0, -1, cursor, pose);
  b_scene_pose_bounds (doc->skeleton, pose, -1, &min, &max);
  for (int v = 0; v < 4; v++)
    {
      b_camera_init (&cameras[v], views[v]);
      b_camera_frame_box (&cameras[v], W, H, min, max);
      fbos[v] = make_framebuffer ();
    }

  cpu = g_new (double, (guint) frames);
  wall = g_new (double, (guint) frames);
  build = g_new (double, (guint) frames);
  /* The first frames compile the shaders' variants: not counted. */
  for (guint i = 0; i < (guint) frames + 10; i++)
    {
      /* The display's frames fall anywhere between keys, not on them as i / 60 would. */
      double t = b_clip_map_time (clip, seek ? fmod (i * 7.37, clip->duration) : (i + 0.3) / 60.0);
      double c0, w0, b0 = process_cpu_seconds ();

      b_sample_clip (doc->skeleton, clip, t, -1, cursor, pose);
      input.time = t;
      b_scene_build (scene, &input);
      c0 = process_cpu_seconds ();
      w0 = bench_wall_seconds ();
      for (int v = 0; v < 4; v++)
        {
          glBindFramebuffer (GL_FRAMEBUFFER, fbos[v]);
          b_renderer_draw (renderers[v], &cameras[v], W, H, scene, &options);
          glFinish ();
        }
      if (i >= 10)
        {
          cpu[n] = process_cpu_seconds () - c0;
          wall[n] = bench_wall_seconds () - w0;
          build[n] = c0 - b0;
          n++;
        }
    }
  printf ("%s: %u bones, %u frames, four views %dx%d, %u ghosts; drawn: %u bones, %u joints, "
          "%u lines\n",
          file ? file : "generated", doc->skeleton->bones->len, n, W, H, scene->ghosts->len, scene->bones->len,
          scene->joints->len, scene->lines->len);
  report ("scene build (CPU)", build, n);
  report ("four draws (process CPU)", cpu, n);
  report ("four draws (wall)", wall, n);
  g_free (cpu);
  g_free (wall);
  g_free (build);
  for (int v = 3; v >= 0; v--)
    b_renderer_free (renderers[v]);
  b_document_free (doc);
  return 0;
}
