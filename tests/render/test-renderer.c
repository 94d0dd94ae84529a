/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The GL renderer on an offscreen context (EGL, Mesa's surfaceless platform): a known pose
 * read back from an FBO shows bone pixels where the joints project and grid elsewhere, the
 * four views differ, ghosts blend in their tints, and a broken shader reports its info log.
 * Writes a PNG of each view to the build folder. Exits 77 (skipped) without a GL 3.3 context. */
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <gdk-pixbuf/gdk-pixbuf.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../common/egl-offscreen.h"
#include "render-fixture.h"
#include "renderer-private.h"
#include "renderer.h"

#define W 320
#define H 240
#define DEG (G_PI / 180.0)

static char *sources[B_N_SHADERS];
static GLuint fbo, color_rb, depth_rb;
static EGLDisplay egl_display;
static EGLContext egl_context;

static gboolean
make_context (char **why)
{
  return test_egl_offscreen_context (&egl_display, &egl_context, why);
}

static void
make_framebuffer (void)
{
  glGenFramebuffers (1, &fbo);
  glBindFramebuffer (GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers (1, &color_rb);
  glBindRenderbuffer (GL_RENDERBUFFER, color_rb);
  glRenderbufferStorage (GL_RENDERBUFFER, GL_RGBA8, W, H);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
  glGenRenderbuffers (1, &depth_rb);
  glBindRenderbuffer (GL_RENDERBUFFER, depth_rb);
  glRenderbufferStorage (GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, W, H);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
  g_assert_cmpint (glCheckFramebufferStatus (GL_FRAMEBUFFER), ==, GL_FRAMEBUFFER_COMPLETE);
}

static void
load_sources (void)
{
  for (int i = 0; i < B_N_SHADERS; i++)
    {
      g_autofree char *path = g_test_build_filename (G_TEST_DIST, "..", "ui", "shaders",
                                                     b_shader_file_name (i), NULL);
      g_autoptr (GError) error = NULL;

      if (!g_file_get_contents (path, &sources[i], NULL, &error))
        g_error ("%s", error->message);
    }
}

/* RGBA, top row first (window coordinates, y down). */
typedef struct
{
  guint8 px[W * H * 4];
} Image;

static void
read_image (Image *img)
{
  g_autofree guint8 *rows = g_malloc (W * H * 4);

  glPixelStorei (GL_PACK_ALIGNMENT, 1);
  glReadPixels (0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rows);
  for (int y = 0; y < H; y++)
    memcpy (img->px + y * W * 4, rows + (H - 1 - y) * W * 4, W * 4);
}

static void
write_png (const Image *img, const char *name)
{
  g_autofree char *file = g_strdup_printf ("render-%s.png", name);
  g_autofree char *path = g_test_build_filename (G_TEST_BUILT, file, NULL);
  g_autoptr (GdkPixbuf) pixbuf = gdk_pixbuf_new_from_data (img->px, GDK_COLORSPACE_RGB, TRUE, 8,
                                                           W, H, W * 4, NULL, NULL);
  g_autoptr (GError) error = NULL;

  if (!gdk_pixbuf_save (pixbuf, path, "png", &error, NULL))
    g_error ("%s: %s", path, error->message);
  g_test_message ("wrote %s", path);
}

typedef struct
{
  double r, g, b;
} Rgb;

static Rgb
pixel (const Image *img, double x, double y)
{
  int ix = CLAMP ((int) floor (x), 0, W - 1), iy = CLAMP ((int) floor (y), 0, H - 1);
  const guint8 *p = img->px + (iy * W + ix) * 4;

  return (Rgb){ p[0] / 255.0, p[1] / 255.0, p[2] / 255.0 };
}

static gboolean
is_neutral (Rgb c, double tolerance)
{
  return fabs (c.r - c.g) < tolerance && fabs (c.g - c.b) < tolerance;
}

static BCamera
view_camera (BView view)
{
  BCamera cam;

  b_camera_init (&cam, view);
  cam.target = b_vec3 (0, 1, 0);
  cam.ortho_half_height = 1.3;
  cam.distance = 5;
  return cam;
}

static BRenderer *
new_renderer (void)
{
  g_autoptr (GError) error = NULL;
  BRenderer *r = b_renderer_new ((const char *const *) sources, &error);

  g_assert_no_error (error);
  g_assert_nonnull (r);
  return r;
}

static void
render_ghosts (BRenderer *r, const BCamera *cam, const BScene *scene, gboolean ghosts, Image *img)
{
  BRenderOptions options;

  b_render_options_init (&options);
  options.ghosts = ghosts;
  glBindFramebuffer (GL_FRAMEBUFFER, fbo);
  b_renderer_draw (r, cam, W, H, scene, &options);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
  read_image (img);
}

static void
render (BRenderer *r, const BCamera *cam, const BScene *scene, Image *img)
{
  render_ghosts (r, cam, scene, TRUE, img);
}

static guint
color_distance (Rgb a, Rgb b)
{
  return (guint) (255 * MAX (fabs (a.r - b.r), MAX (fabs (a.g - b.g), fabs (a.b - b.b))) + 0.5);
}

static void
test_views (void)
{
  static const char *names[B_VIEW_N_VIEWS] = { "front", "side", "top", "perspective" };
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  g_autoptr (BSkeleton) nothing = b_skeleton_new ();
  g_autoptr (BPose) no_pose = b_pose_new (0);
  g_autoptr (BScene) scene = b_scene_new ();
  g_autoptr (BScene) empty = b_scene_new ();
  g_autofree Image *images = g_new (Image, B_VIEW_N_VIEWS);
  g_autofree Image *grid = g_new (Image, 1);
  BRenderer *r = new_renderer ();
  BColor bg = b_render_background_color ();
  BSceneSettings settings;
  BSceneInput in = { s, pose, NULL, 0, -1, &settings };
  BSceneInput in_empty = { nothing, no_pose, NULL, 0, -1, &settings };

  b_scene_settings_init (&settings);
  b_scene_build (scene, &in);
  b_scene_build (empty, &in_empty);

  for (int v = 0; v < B_VIEW_N_VIEWS; v++)
    {
      BCamera cam = view_camera (v);
      Image *img = &images[v];
      guint n_empty = 0, n_grid = 0;

      /* the same view without the figure: what grid pixels look like here */
      render (r, &cam, empty, grid);
      render (r, &cam, scene, img);
      write_png (img, names[v]);

      /* every joint falls on the figure: bone grey (its body, a joint, or a dark outline of
       * the bone in front of it), where the empty view has grid */
      for (guint b = 0; b < FIX_N_BONES; b++)
        {
          double x, y;
          Rgb c, g;

          g_assert_true (b_camera_project (&cam, W, H, fixture_joints[b], &x, &y, NULL));
          c = pixel (img, x, y);
          g = pixel (grid, x, y);
          if (!is_neutral (c, 0.06) || color_distance (c, g) < 25)
            g_error ("%s: joint %u at (%.1f, %.1f) is (%.3f, %.3f, %.3f) over grid (%.3f, %.3f, "
                     "%.3f): not bone colour",
                     names[v], b, x, y, c.r, c.g, c.b, g.r, g.g, g.b);
        }

      /* away from the figure (0.5 units from every joint), exactly the grid; and among it
       * grid lines lighter than the background */
      for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
          {
            gboolean near = FALSE;
            Rgb c, g;

            for (guint b = 0; b < FIX_N_BONES && !near; b++)
              {
                double jx, jy;

                b_camera_project (&cam, W, H, fixture_joints[b], &jx, &jy, NULL);
                near = hypot (jx - x, jy - y) < 0.5 / b_camera_pixel_size (&cam, H) + 10;
              }
            if (near)
              continue;
            c = pixel (img, x, y);
            g = pixel (grid, x, y);
            n_empty++;
            if (color_distance (c, g) > 1)
              g_error ("%s: (%d, %d) is (%.3f, %.3f, %.3f), the grid alone (%.3f, %.3f, %.3f)",
                       names[v], x, y, c.r, c.g, c.b, g.r, g.g, g.b);
            if (is_neutral (c, 0.02) && c.g > bg.g + 0.03)
              n_grid++;
          }
      g_test_message ("%s: %u of %u pixels away from the figure on grid lines", names[v], n_grid,
                      n_empty);
      g_assert_cmpuint (n_empty, >, W * H / 4);
      g_assert_cmpuint (n_grid, >, n_empty / 100);
    }

  /* the world axes in the plane each ortho view looks at */
  {
    BCamera front = view_camera (B_VIEW_FRONT), side = view_camera (B_VIEW_SIDE);
    BCamera top = view_camera (B_VIEW_TOP);
    double x, y;
    Rgb c;

    b_camera_project (&front, W, H, b_vec3 (1.2, 0, 0), &x, &y, NULL);
    c = pixel (&images[B_VIEW_FRONT], x, y);
    g_assert_cmpfloat (c.r, >, c.g + 0.2); /* X red */
    b_camera_project (&side, W, H, b_vec3 (0, 0, 1.2), &x, &y, NULL);
    c = pixel (&images[B_VIEW_SIDE], x, y);
    g_assert_cmpfloat (c.b, >, c.r + 0.2); /* Z blue */
    b_camera_project (&top, W, H, b_vec3 (0, 5, 1.0), &x, &y, NULL);
    c = pixel (&images[B_VIEW_TOP], x, y);
    g_assert_cmpfloat (c.b, >, c.r + 0.2);
    b_camera_project (&top, W, H, b_vec3 (1.3, 5, 0), &x, &y, NULL);
    c = pixel (&images[B_VIEW_TOP], x, y);
    g_assert_cmpfloat (c.r, >, c.g + 0.2);
  }

  /* the four views differ from one another */
  for (int a = 0; a < B_VIEW_N_VIEWS; a++)
    for (int b = a + 1; b < B_VIEW_N_VIEWS; b++)
      {
        guint differ = 0;

        for (int i = 0; i < W * H; i++)
          differ += abs (images[a].px[i * 4 + 1] - images[b].px[i * 4 + 1]) > 12;
        g_test_message ("%s vs %s: %u pixels differ", names[a], names[b], differ);
        g_assert_cmpuint (differ, >, W * H / 100);
      }
  b_renderer_free (r);
}

/* The spine bends about Z by 0, 20, 40, 60, 80 deg at 0, 0.5, 1, 1.5, 2 s. */
static BClip *
bend_clip (void)
{
  BClip *clip = b_clip_new ("bend", 2.0, 10, FIX_N_BONES);
  BTrack *track = b_clip_track (clip, FIX_SPINE, B_TRACK_ROTATION);

  for (int k = 0; k < 5; k++)
    {
      BKey key = b_key_rotation (b_quat_from_axis_angle (b_vec3 (0, 0, 1), 20 * k * DEG));

      b_track_set_key (track, 0.5 * k, &key);
    }
  return clip;
}

static void
test_selection_and_ghosts (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BClip) clip = bend_clip ();
  g_autoptr (BScene) scene = b_scene_new ();
  g_autofree Image *img = g_new (Image, 1);
  BRenderer *r = new_renderer ();
  BCamera cam = view_camera (B_VIEW_FRONT);
  BSceneSettings settings;
  BSceneInput in = { s, pose, clip, 1.0, FIX_SPINE, &settings };
  double x, y;
  Rgb c;

  b_scene_settings_init (&settings);
  settings.onion_keys_before = 2;
  settings.onion_keys_after = 1;
  settings.frame_rate = 10;
  b_sample_clip (s, clip, 1.0, -1, NULL, pose);
  b_scene_build (scene, &in);
  cam.ortho_half_height = 0.8;
  cam.target = b_vec3 (0, 1.5, 0);
  render (r, &cam, scene, img);
  write_png (img, "ghosts");

  /* the selected spine, orange, along its current 40 deg bend (a little off its centre line,
   * where its local Y axis is drawn) */
  b_camera_project (&cam, W, H,
                    b_vec3 (-0.15 * sin (40 * DEG) + 0.017 * cos (40 * DEG),
                            1.5 + 0.15 * cos (40 * DEG) + 0.017 * sin (40 * DEG), 0),
                    &x, &y, NULL);
  c = pixel (img, x, y);
  g_assert_cmpfloat (c.r, >, c.b + 0.3);
  g_assert_cmpfloat (c.r, >, c.g + 0.1);
  /* the key ghost at 0 s (before: blue) where the neck's leaf pointed straight up */
  b_camera_project (&cam, W, H, b_vec3 (0, 2.0, 0), &x, &y, NULL);
  c = pixel (img, x, y);
  g_assert_cmpfloat (c.b, >, c.r + 0.05);
  /* the key ghost at 1.5 s (after: green) at 60 deg */
  b_camera_project (&cam, W, H,
                    b_vec3 (-0.2 * sin (60 * DEG), 1.5 + 0.2 * cos (60 * DEG), 0), &x, &y, NULL);
  c = pixel (img, x, y);
  g_assert_cmpfloat (c.g, >, c.r + 0.05);
  g_assert_cmpfloat (c.g, >, c.b);

  b_renderer_free (r);
}

static void
test_gimbal (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BScene) scene = b_scene_new ();
  g_autofree Image *img = g_new (Image, 1);
  BRenderer *r = new_renderer ();
  BCamera cam = view_camera (B_VIEW_PERSPECTIVE);
  BColor warn = b_scene_layer_color (B_SCENE_LAYER_GIMBAL);
  BSceneSettings settings;
  BSceneInput in = { s, pose, NULL, 0, FIX_SPINE, &settings };
  guint n_warn[2] = { 0, 0 };

  /* The spine at XYZ (30, 84, 0), 6 deg from lock: its X ring lies nearly on its Z ring and is
   * drawn in the warning colour; at (30, 40, 0) it is not. */
  b_scene_settings_init (&settings);
  settings.gimbal = TRUE;
  cam.distance = 3.2;
  cam.target = b_vec3 (0, 1.5, 0);
  for (int k = 0; k < 2; k++)
    {
      b_pose_set_rest (pose, s);
      pose->local[FIX_SPINE].rotation
          = b_euler_to_quat (b_euler (30 * DEG, (k == 0 ? 84 : 40) * DEG, 0), B_EULER_XYZ);
      b_pose_compute_world (pose, s);
      b_scene_build (scene, &in);
      render (r, &cam, scene, img);
      if (k == 0)
        write_png (img, "gimbal");
      for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
          {
            Rgb c = pixel (img, x, y);

            n_warn[k] += fabs (c.r - warn.r) < 0.05 && fabs (c.g - warn.g) < 0.05
                         && fabs (c.b - warn.b) < 0.05;
          }
    }
  g_test_message ("warning-coloured pixels: %u near lock, %u away from it", n_warn[0], n_warn[1]);
  g_assert_cmpuint (n_warn[0], >, 100);
  g_assert_cmpuint (n_warn[1], <, n_warn[0] / 10);
  b_renderer_free (r);
}

/* Is there a pixel of about that colour within radius pixels of (x, y)? */
static gboolean
color_near (const Image *img, double x, double y, int radius, BColor want)
{
  for (int dy = -radius; dy <= radius; dy++)
    for (int dx = -radius; dx <= radius; dx++)
      {
        Rgb c = pixel (img, x + dx, y + dy);

        if (fabs (c.r - want.r) < 0.12 && fabs (c.g - want.g) < 0.12 && fabs (c.b - want.b) < 0.12)
          return TRUE;
      }
  return FALSE;
}

static void
test_compare (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = b_pose_new (FIX_N_BONES);
  g_autoptr (BClip) clip = b_clip_new ("lander", 1.0, 30, FIX_N_BONES);
  g_autoptr (BScene) scene = b_scene_new ();
  g_autofree Image *img = g_new (Image, 1);
  BTrack *track = b_clip_track (clip, FIX_HIPS, B_TRACK_ROTATION);
  BKey k0 = b_key_rotation (b_quat_identity ());
  BKey k1 = b_key_rotation (b_euler_to_quat (b_euler (G_PI, 0, G_PI), B_EULER_XYZ));
  BRenderer *r = new_renderer ();
  BCamera cam = view_camera (B_VIEW_SIDE);
  BSceneSettings settings;
  BSceneInput in = { s, pose, clip, 0.5, FIX_HIPS, &settings };
  double x, y;

  /* Lander's (0, 0, 0) -> (180, 0, 180): halfway, Euler lerp lays the figure forward onto +Z,
   * slerp (and the cubic) keep it upright, hold has not moved. */
  k0.hint = b_euler (0, 0, 0);
  k0.has_hint = TRUE;
  k1.hint = b_euler (G_PI, 0, G_PI);
  k1.has_hint = TRUE;
  b_track_set_key (track, 0, &k0);
  b_track_set_key (track, 1, &k1);
  b_scene_settings_init (&settings);
  settings.compare = TRUE;
  settings.onion_scope = B_ONION_OFF;
  settings.trail = FALSE;
  b_sample_clip (s, clip, 0.5, -1, NULL, pose);
  b_scene_build (scene, &in);
  render (r, &cam, scene, img);
  write_png (img, "compare");

  /* the Euler-lerp wire around the hips bone laid along +Z (screen left in the side view) */
  b_camera_project (&cam, W, H, b_vec3 (0, 1, 0.25), &x, &y, NULL);
  g_assert_true (color_near (img, x, y, 6, b_scene_interp_color (B_INTERP_EULER)));
  /* and none of it where the upright poses are */
  b_camera_project (&cam, W, H, b_vec3 (0, 1.25, 0), &x, &y, NULL);
  g_assert_false (color_near (img, x, y, 3, b_scene_interp_color (B_INTERP_EULER)));
  g_assert_true (color_near (img, x, y, 10, b_scene_interp_color (B_INTERP_SLERP))
                 || color_near (img, x, y, 10, b_scene_interp_color (B_INTERP_CUBIC)));
  b_renderer_free (r);
}

/* r draws scene as a fresh renderer draws it, and not as before. */
static void
assert_drawn_fresh (BRenderer *r, BRenderer *fresh, const BCamera *cam, const BScene *scene,
                    const Image *before)
{
  g_autofree Image *img = g_new (Image, 2);
  guint differ = 0;

  render (r, cam, scene, &img[0]);
  render (fresh, cam, scene, &img[1]);
  g_assert_cmpmem (img[0].px, sizeof img[0].px, img[1].px, sizeof img[1].px);
  for (int i = 0; i < W * H * 4; i++)
    differ += img[0].px[i] != before->px[i];
  g_assert_cmpuint (differ, >, 100);
}

/* The packed shapes are shared by every renderer and cached per scene build, and each
 * renderer keeps the layer under the pose (background, grid, ghosts): a rebuilt, re-posed or
 * hand-changed scene draws exactly as a fresh renderer draws it, never as the stale one; the
 * caches are made only for what a frame draws again. */
static void
test_cache (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  g_autoptr (BClip) clip = bend_clip ();
  g_autoptr (BScene) scene = b_scene_new ();
  g_autofree Image *img = g_new (Image, 2);
  BRenderer *r = new_renderer (), *fresh;
  BCamera cam = view_camera (B_VIEW_FRONT);
  BSceneSettings settings;
  BSceneInput in = { s, pose, NULL, 0, -1, &settings };

  b_scene_settings_init (&settings);
  b_scene_build (scene, &in);
  render (r, &cam, scene, &img[0]);

  /* rebuilt with a bent spine, its ghosts and a trail */
  in.clip = clip;
  in.time = 1.0;
  in.selected = FIX_SPINE;
  b_sample_clip (s, clip, 1.0, -1, NULL, pose);
  b_scene_build (scene, &in);
  fresh = new_renderer ();
  assert_drawn_fresh (r, fresh, &cam, scene, &img[0]);
  /* drawn again from what it keeps */
  render (r, &cam, scene, &img[1]);

  /* another pose at the same time: the same ghosts (drawn from the layer kept under the pose),
   * a new pose over them */
  b_sample_clip (s, clip, 0.4, -1, NULL, pose);
  b_scene_build (scene, &in);
  assert_drawn_fresh (r, fresh, &cam, scene, &img[1]);

  /* changed by hand: every bone red */
  for (guint i = 0; i < scene->bones->len; i++)
    g_array_index (scene->bones, BSceneBone, i).color = (BColor){ 1, 0, 0, 1 };
  b_scene_changed (scene);
  assert_drawn_fresh (r, fresh, &cam, scene, &img[1]);
  b_renderer_free (fresh);

  /* The caches are made for what a second frame draws again, not before: a camera that moves
   * at every frame draws its grid and ghosts directly; once it stops, the next frame keeps
   * them, and the one after draws from them, each as a renderer drawing it for the first
   * time. */
  for (int frame = 0; frame < 4; frame++)
    {
      BCamera moved = cam;

      moved.yaw += 0.01 * (frame + 1);
      render (r, &moved, scene, &img[0]);
      g_assert_false (r->bg_valid);
      g_assert_false (r->layer_valid);
    }
  for (int frame = 0; frame < 3; frame++)
    {
      render (r, &cam, scene, &img[0]);
      fresh = new_renderer ();
      render (fresh, &cam, scene, &img[1]);
      b_renderer_free (fresh);
      g_assert_cmpmem (img[0].px, sizeof img[0].px, img[1].px, sizeof img[1].px);
      g_assert_true (r->bg_valid == (frame > 0));
      g_assert_true (r->layer_valid == (frame > 0));
    }

  /* Playing on: the trail's boundary between before and after moves, so the background kept
   * (grid and trail) is drawn again around it only, and the view is as a fresh renderer draws
   * it; with nothing changed, the background is copied as kept. */
  for (int frame = 0; frame < 3; frame++)
    {
      double t = 1.0 + (frame + 1) / settings.frame_rate;

      b_sample_clip (s, clip, t, -1, NULL, pose);
      in.time = t;
      b_scene_build (scene, &in);
      render (r, &cam, scene, &img[0]);
      g_test_message ("frame at %.3f s: %u pixels of the background drawn", t,
                      r->bg_drawn_pixels);
      g_assert_true (r->bg_valid);
      g_assert_cmpuint (r->bg_drawn_pixels, >, 0);
      g_assert_cmpuint (r->bg_drawn_pixels, <, W * H / 20);
      fresh = new_renderer ();
      render (fresh, &cam, scene, &img[1]);
      g_assert_cmpuint (fresh->bg_drawn_pixels, ==, W * H);
      b_renderer_free (fresh);
      g_assert_cmpmem (img[0].px, sizeof img[0].px, img[1].px, sizeof img[1].px);
      render (r, &cam, scene, &img[0]);
      g_assert_cmpuint (r->bg_drawn_pixels, ==, 0);
      g_assert_cmpmem (img[0].px, sizeof img[0].px, img[1].px, sizeof img[1].px);
    }
  b_renderer_free (r);
}

/* The trail's colours of scene (its split between before and after) made those of `from`, a
 * scene of the same trail built at another time. */
static void
take_trail_colours (BScene *scene, const BScene *from)
{
  guint j = 0;

  for (guint i = 0; i < scene->lines->len; i++)
    {
      BSceneLine *l = &g_array_index (scene->lines, BSceneLine, i);

      if (l->layer != B_SCENE_LAYER_TRAIL)
        continue;
      while (g_array_index (from->lines, BSceneLine, j).layer != B_SCENE_LAYER_TRAIL)
        j++;
      l->color = g_array_index (from->lines, BSceneLine, j++).color;
    }
  b_scene_changed (scene);
}

/* A frame without the ghosts (options.ghosts off, as the editor draws the frames of a leap of
 * the time) looks as the same scene built without its onion skin, its trail split between
 * before and after where the kept background has it (the last frame with ghosts), none of it
 * drawn; the frames around it, with their ghosts, as a fresh renderer draws them: its caches
 * neither keep the ghosts that frame left out nor lose them, and the split follows. Played
 * (small steps, the caches in use) and jumped (the trail's colours changed all along: drawn
 * directly). */
static void
test_ghosts_off (void)
{
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  g_autoptr (BClip) clip = bend_clip ();
  g_autoptr (BScene) scene = b_scene_new ();
  g_autoptr (BScene) bare = b_scene_new ();
  g_autoptr (BScene) kept = b_scene_new ();
  g_autofree Image *img = g_new (Image, 2);
  BRenderer *r = new_renderer ();
  BCamera cam = view_camera (B_VIEW_FRONT);
  BSceneSettings settings, no_onion;
  BSceneInput in = { s, pose, clip, 0, FIX_NECK, &settings };
  /* the time of the trail's split in the background's pixels */
  double kept_time = 0;
  /* 1.45 off then on: the trail changed under ghosts that did not (the layer kept at 1.1 is
   * stale); 0.1: a jump, drawn directly, so that the leap to 1.9 after it shows the split of
   * 1.45 its background still has */
  static const double times[]
      = { 1.0, 1.0, 1.05, 1.05, 1.1, 1.45, 1.45, 0.1, 0.1, 1.9, 0.1, 0.1, 1.9, 1.9 };
  static const gboolean ghosts[] = { TRUE, TRUE,  TRUE, FALSE, TRUE,  FALSE, TRUE,
                                     FALSE, TRUE, FALSE, TRUE, TRUE,  FALSE, FALSE };

  b_scene_settings_init (&settings);
  settings.onion_scope = B_ONION_SKELETON;
  settings.onion_keys_before = settings.onion_keys_after = 2;
  /* key ghosts only: the in-betweens fade with the time, so they change at every frame */
  settings.onion_inbetweens = FALSE;
  settings.frame_rate = 10;
  no_onion = settings;
  no_onion.onion_scope = B_ONION_OFF;
  for (guint f = 0; f < G_N_ELEMENTS (times); f++)
    {
      BSceneInput bare_in;
      BRenderer *fresh = new_renderer ();
      guint differ = 0;

      in.time = times[f];
      b_sample_clip (s, clip, in.time, -1, NULL, pose);
      b_scene_build (scene, &in);
      g_assert_cmpuint (scene->ghosts->len, >, 0);
      render_ghosts (r, &cam, scene, ghosts[f], &img[0]);
      if (ghosts[f])
        {
          render (fresh, &cam, scene, &img[1]);
          /* not when drawn directly */
          if (!r->bg_stale)
            kept_time = in.time;
        }
      else
        {
          bare_in = in;
          bare_in.settings = &no_onion;
          b_scene_build (bare, &bare_in);
          bare_in.time = kept_time;
          b_scene_build (kept, &bare_in);
          take_trail_colours (bare, kept);
          render (fresh, &cam, bare, &img[1]);
          /* none of the background drawn when the trail's split moved */
          if (kept_time != in.time)
            g_assert_cmpuint (r->bg_drawn_pixels, ==, 0);
        }
      g_test_message ("frame %u at %.2f s, ghosts %s, the trail split at %.2f s", f, in.time,
                      ghosts[f] ? "on" : "off", ghosts[f] ? in.time : kept_time);
      g_assert_cmpmem (img[0].px, sizeof img[0].px, img[1].px, sizeof img[1].px);
      /* and the ghosts do show when on */
      render_ghosts (fresh, &cam, scene, !ghosts[f], &img[1]);
      for (int i = 0; i < W * H * 4; i++)
        differ += img[0].px[i] != img[1].px[i];
      g_assert_cmpuint (differ, >, 100);
      b_renderer_free (fresh);
    }
  b_renderer_free (r);
}

/* A renderer of a second context in the share group (as the four viewports' renderers are)
 * draws with the first one's programs, pixel for pixel as the first, after that one is gone. */
static void
test_sharing (void)
{
  static const EGLint attribs[] = TEST_EGL_CONTEXT_ATTRIBS;
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  g_autoptr (BClip) clip = bend_clip ();
  g_autoptr (BScene) scene = b_scene_new ();
  g_autofree Image *img = g_new (Image, 2);
  BRenderer *r = new_renderer (), *second;
  BCamera cam = view_camera (B_VIEW_PERSPECTIVE);
  BSceneSettings settings;
  BSceneInput in = { s, pose, clip, 1.0, FIX_SPINE, &settings };
  EGLContext other;
  GLuint other_fbo;

  b_scene_settings_init (&settings);
  b_sample_clip (s, clip, 1.0, -1, NULL, pose);
  b_scene_build (scene, &in);
  render (r, &cam, scene, &img[0]);

  other = eglCreateContext (egl_display, EGL_NO_CONFIG_KHR, egl_context, attribs);
  g_assert_true (other != EGL_NO_CONTEXT);
  g_assert_true (eglMakeCurrent (egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, other));
  second = b_renderer_new_sharing (r);
  g_assert_true (eglMakeCurrent (egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context));
  b_renderer_free (r);
  glClearColor (0, 0, 0, 1);
  glClear (GL_COLOR_BUFFER_BIT);
  glFinish ();

  /* Framebuffer objects are the context's own; the renderbuffers are shared. */
  g_assert_true (eglMakeCurrent (egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, other));
  glGenFramebuffers (1, &other_fbo);
  glBindFramebuffer (GL_FRAMEBUFFER, other_fbo);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
  g_assert_cmpint (glCheckFramebufferStatus (GL_FRAMEBUFFER), ==, GL_FRAMEBUFFER_COMPLETE);
  b_renderer_draw (second, &cam, W, H, scene, NULL);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
  read_image (&img[1]);
  g_assert_cmpmem (img[0].px, sizeof img[0].px, img[1].px, sizeof img[1].px);
  b_renderer_free (second);
  glDeleteFramebuffers (1, &other_fbo);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);

  g_assert_true (eglMakeCurrent (egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context));
  eglDestroyContext (egl_display, other);
  glBindFramebuffer (GL_FRAMEBUFFER, fbo);
}

/* Window pixel (y down) of a world point in a W x H view. */
static void
project (const BCamera *cam, BVec3 p, double *x, double *y)
{
  BMat4 m = b_camera_view_projection (cam, W, H);
  double c[4];

  for (int row = 0; row < 4; row++)
    c[row] = m.m[row][0] * p.x + m.m[row][1] * p.y + m.m[row][2] * p.z + m.m[row][3];
  *x = (c[0] / c[3] + 1) * 0.5 * W;
  *y = (1 - c[1] / c[3]) * 0.5 * H;
}

static void
add_line (BScene *scene, BVec3 a, BVec3 b, BColor color, float width, gboolean on_top)
{
  BSceneLine l = { a, b, color, width, B_SCENE_LAYER_TRAIL, on_top };

  g_array_append_val (scene->lines, l);
}

static BVec3
spiral (guint i, guint n)
{
  double t = i * 12.0 * G_PI / n, radius = 0.05 * t / G_PI;

  return b_vec3 (radius * cos (t), 1 + radius * sin (t), 0);
}

/* Distance in pixels from (x, y) to the segment (ax, ay)-(bx, by). */
static double
pixel_distance (double x, double y, double ax, double ay, double bx, double by)
{
  double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? CLAMP (((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0;

  return hypot (x - (ax + t * dx), y - (ay + t * dy));
}

/* A trail of a point per frame (here a spiral of 3000 points, a fraction of a pixel apart) is
 * drawn from far fewer segments in each view, none more than a quarter of a pixel from a point
 * of the trail, from its first point to its last; a run broken at every segment (a colour
 * changed in the last bit of alpha) is drawn as it is; a key dot is a round point sprite of
 * its width, under the other lines drawn on top. */
static void
test_trail (void)
{
  static const BColor yellow = { 1.0f, 0.85f, 0.2f, 0.95f };
  static const Rgb yellow_rgb = { 1.0, 0.85, 0.2 };
  static const BColor blue = { 0.2f, 0.4f, 1.0f, 1.0f };
  static const Rgb blue_rgb = { 0.2, 0.4, 1.0 };
  BCamera cam = view_camera (B_VIEW_FRONT);
  g_autoptr (BScene) scene = b_scene_new ();
  g_autofree Image *img = g_new (Image, 1);
  BRenderer *r = new_renderer ();
  guint n = 3000, kept = 0;
  BVec3 dot = b_vec3 (0.9, 1.9, 0);
  double dx, dy, worst = 0;
  g_autofree double *xy = NULL;

  for (int pass = 0; pass < 2; pass++)
    {
      g_array_set_size (scene->lines, 0);
      for (guint i = 0; i < n; i++)
        {
          BColor c = yellow;

          if (pass == 1 && i % 2 == 1)
            c.a = nextafterf (c.a, 0.0f);
          add_line (scene, spiral (i, n), spiral (i + 1, n), c, 2.0f, FALSE);
        }
      add_line (scene, dot, dot, yellow, 7.0f, TRUE);
      b_scene_changed (scene);
      render (r, &cam, scene, img);
      if (pass == 1)
        g_assert_cmpuint (r->view_lines->len / B_LINE_INSTANCE_FLOATS, ==, n);
      else
        {
          write_png (img, "trail");
          kept = r->view_lines->len / B_LINE_INSTANCE_FLOATS;
          g_test_message ("%u segments drawn from %u", kept, n);
          g_assert_cmpuint (kept, <, n / 4);
          g_assert_cmpuint (kept, >, 10);
          xy = g_new (double, 4 * kept);
          for (guint k = 0; k < kept; k++)
            {
              const float *f = (const float *) r->view_lines->data + k * B_LINE_INSTANCE_FLOATS;

              project (&cam, b_vec3 (f[0], f[1], f[2]), &xy[4 * k], &xy[4 * k + 1]);
              project (&cam, b_vec3 (f[3], f[4], f[5]), &xy[4 * k + 2], &xy[4 * k + 3]);
              /* connected, in the trail's colour and width */
              if (k > 0)
                g_assert_true (memcmp (f, f - B_LINE_INSTANCE_FLOATS + 3, 3 * sizeof *f) == 0);
              g_assert_cmpfloat (f[9], ==, yellow.a);
              g_assert_cmpfloat (f[10], ==, 2.0f);
            }
          for (guint i = 0; i <= n; i++)
            {
              double x, y, best = G_MAXDOUBLE;

              project (&cam, spiral (i, n), &x, &y);
              for (guint k = 0; k < kept; k++)
                best = MIN (best, pixel_distance (x, y, xy[4 * k], xy[4 * k + 1], xy[4 * k + 2],
                                                  xy[4 * k + 3]));
              worst = MAX (worst, best);
              /* and drawn there */
              g_assert_cmpuint (color_distance (pixel (img, x, y), yellow_rgb), <=, 80);
            }
          g_test_message ("farthest point of the trail from what is drawn: %.3f px", worst);
          g_assert_cmpfloat (worst, <=, 0.25 + 1e-3);
          project (&cam, spiral (0, n), &dx, &dy);
          g_assert_cmpfloat (hypot (dx - xy[0], dy - xy[1]), <, 1e-3);
          project (&cam, spiral (n, n), &dx, &dy);
          g_assert_cmpfloat (hypot (dx - xy[4 * kept - 2], dy - xy[4 * kept - 1]), <, 1e-3);
        }
    }

  /* the dot: its colour at its centre, round (its bounding square's corner is background) */
  project (&cam, dot, &dx, &dy);
  g_assert_cmpuint (color_distance (pixel (img, dx, dy), yellow_rgb), <=, 20);
  g_assert_cmpuint (color_distance (pixel (img, dx + 2.5, dy), yellow_rgb), <=, 40);
  g_assert_cmpuint (color_distance (pixel (img, dx + 3.4, dy + 3.4), yellow_rgb), >, 60);

  /* an on-top segment through the dot (a gimbal ring crossing a key) covers it there */
  add_line (scene, b_vec3 (dot.x - 0.2, dot.y, 0), b_vec3 (dot.x + 0.2, dot.y, 0), blue, 3.0f,
            TRUE);
  b_scene_changed (scene);
  render (r, &cam, scene, img);
  g_assert_cmpuint (color_distance (pixel (img, dx, dy), blue_rgb), <=, 40);
  g_assert_cmpuint (color_distance (pixel (img, dx, dy + 3), yellow_rgb), <=, 60);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);

  /* The boundary between two colours moving along the trail (before and after now) changes
   * the segment it lies in: the view keeps its background and draws again a small rectangle
   * around the change, there the ghosts over it too (a fan of them across the spiral), and is
   * as a fresh renderer draws it. */
  for (guint boundary = n / 2; boundary < n / 2 + 5 * 8; boundary += 8)
    {
      g_autofree Image *fresh_img = g_new (Image, 1);
      BRenderer *fresh = new_renderer ();
      guint drawn;

      g_array_set_size (scene->bones, 0);
      for (int k = 0; k < 12; k++)
        {
          double a = k * G_PI / 6;
          BSceneBone ghost = { b_vec3 (0, 1, 0), b_vec3 (0.6 * cos (a), 1 + 0.6 * sin (a), 0),
                               b_vec3 (0, 0, 1), { 0.4f, 0.6f, 1.0f, 0.35f }, 0,
                               B_SCENE_LAYER_GHOST_KEY_BEFORE, 0 };

          g_array_append_val (scene->bones, ghost);
        }
      g_array_set_size (scene->lines, 0);
      for (guint i = 0; i < n; i++)
        add_line (scene, spiral (i, n), spiral (i + 1, n), i < boundary ? blue : yellow, 2.0f,
                  FALSE);
      b_scene_changed (scene);
      render (r, &cam, scene, img);
      drawn = r->bg_drawn_pixels;
      render (fresh, &cam, scene, fresh_img);
      b_renderer_free (fresh);
      g_test_message ("boundary at %u: %u pixels of the background drawn", boundary, drawn);
      /* (the first two draw it whole: the ghosts and trail are new, then kept) */
      if (boundary > n / 2 + 8)
        {
          g_assert_cmpuint (drawn, >, 0);
          g_assert_cmpuint (drawn, <, W * H / 50);
        }
      g_assert_cmpmem (img->px, sizeof img->px, fresh_img->px, sizeof fresh_img->px);
      /* the colours on either side, where the spiral is */
      project (&cam, spiral (boundary - 20, n), &dx, &dy);
      g_assert_cmpuint (color_distance (pixel (img, dx, dy), blue_rgb), <=, 80);
      project (&cam, spiral (boundary + 20, n), &dx, &dy);
      g_assert_cmpuint (color_distance (pixel (img, dx, dy), yellow_rgb), <=, 80);
    }

  /* A jump of the boundary over most of a trail across the view (a click elsewhere on the
   * timeline) is drawn directly, the kept background given up; the next frame like it keeps it
   * again. */
  for (int frame = 0; frame < 4; frame++)
    {
      g_autofree Image *fresh_img = g_new (Image, 1);
      BRenderer *fresh = new_renderer ();
      guint boundary = frame < 2 ? 10 : 590;

      g_array_set_size (scene->bones, 0);
      g_array_set_size (scene->lines, 0);
      for (guint i = 0; i < 600; i++)
        {
          double a = i * 2 * G_PI / 600, b = (i + 1) * 2 * G_PI / 600;

          add_line (scene, b_vec3 (1.2 * cos (a), 1 + 1.2 * sin (a), 0),
                    b_vec3 (1.2 * cos (b), 1 + 1.2 * sin (b), 0), i < boundary ? blue : yellow,
                    2.0f, FALSE);
        }
      b_scene_changed (scene);
      render (r, &cam, scene, img);
      /* a new trail, then the jump: drawn directly, and kept again by the frame after */
      g_assert_true (r->bg_stale == (frame % 2 == 0));
      g_assert_cmpuint (r->bg_drawn_pixels, ==, W * H);
      render (fresh, &cam, scene, fresh_img);
      b_renderer_free (fresh);
      g_assert_cmpmem (img->px, sizeof img->px, fresh_img->px, sizeof fresh_img->px);
    }
  b_renderer_free (r);
}

/* The trail is depth-tested against the pose both ways, whether its background is drawn or
 * copied from what the view keeps: across a bone, the part in front of it shows, the part
 * behind it is hidden; beside the bone both show. */
static void
test_trail_depth (void)
{
  static const BColor near_color = { 1.0f, 0.2f, 0.9f, 1.0f }, far_color = { 0.1f, 1.0f, 0.9f, 1.0f };
  static const Rgb near_rgb = { 1.0, 0.2, 0.9 }, far_rgb = { 0.1, 1.0, 0.9 };
  g_autoptr (BSkeleton) s = fixture_skeleton ();
  g_autoptr (BPose) pose = fixture_pose (s);
  g_autoptr (BScene) scene = b_scene_new ();
  g_autofree Image *img = g_new (Image, 1);
  BRenderer *r = new_renderer ();
  BCamera cam = view_camera (B_VIEW_FRONT);
  BSceneSettings settings;
  BSceneInput in = { s, pose, NULL, 0, -1, &settings };
  /* across the hips bone, where it is widest, a little in front of it and a little behind */
  double toward = b_camera_eye (&cam).z > 0 ? 1 : -1, y_near = 1.05, y_far = 1.07;

  b_scene_settings_init (&settings);
  b_scene_build (scene, &in);
  add_line (scene, b_vec3 (-0.3, y_near, 0.2 * toward), b_vec3 (0.3, y_near, 0.2 * toward),
            near_color, 2.0f, FALSE);
  add_line (scene, b_vec3 (-0.3, y_far, -0.2 * toward), b_vec3 (0.3, y_far, -0.2 * toward),
            far_color, 2.0f, FALSE);
  b_scene_changed (scene);
  /* drawn whole, then kept, then copied from what is kept */
  for (int frame = 0; frame < 3; frame++)
    {
      double x, y;

      render (r, &cam, scene, img);
      g_assert_true (r->bg_valid == (frame > 0));
      project (&cam, b_vec3 (0, y_near, 0.2 * toward), &x, &y);
      g_assert_cmpuint (color_distance (pixel (img, x, y), near_rgb), <=, 40);
      project (&cam, b_vec3 (0, y_far, -0.2 * toward), &x, &y);
      g_assert_cmpuint (color_distance (pixel (img, x, y), far_rgb), >, 100);
      project (&cam, b_vec3 (0.25, y_far, -0.2 * toward), &x, &y);
      g_assert_cmpuint (color_distance (pixel (img, x, y), far_rgb), <=, 40);
    }
  if (g_test_verbose ())
    write_png (img, "trail-depth");
  b_renderer_free (r);
}

static void
test_broken_shader (void)
{
  const char *broken[B_N_SHADERS];
  g_autoptr (GError) error = NULL;
  BRenderer *r;

  memcpy (broken, sources, sizeof broken);
  broken[B_SHADER_MESH_FRAG] = "#version 330 core\nout vec4 c;\nvoid main () { c = vec4 (1) + ; }\n";
  r = b_renderer_new (broken, &error);
  g_assert_null (r);
  g_assert_error (error, B_RENDER_ERROR, B_RENDER_ERROR_COMPILE);
  g_test_message ("%s", error->message);
  g_assert_true (g_str_has_prefix (error->message, "mesh.frag.glsl: "));
  /* the driver's info log follows: it names the line */
  g_assert_nonnull (strstr (error->message, "3"));
  g_assert_cmpuint (strlen (error->message), >, strlen ("mesh.frag.glsl: ") + 10);
  g_clear_error (&error);

  /* compiles, but a fragment shader without main does not link */
  broken[B_SHADER_MESH_FRAG] = "#version 330 core\nout vec4 c;\n";
  r = b_renderer_new (broken, &error);
  g_assert_null (r);
  g_assert_error (error, B_RENDER_ERROR, B_RENDER_ERROR_LINK);
  g_test_message ("%s", error->message);
  g_assert_true (g_str_has_prefix (error->message, "mesh: "));
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
}

int
main (int argc, char **argv)
{
  g_autofree char *why = NULL;

  g_test_init (&argc, &argv, NULL);
  if (!make_context (&why))
    {
      g_printerr ("skipped: %s\n", why);
      return 77;
    }
  if (epoxy_gl_version () < 33)
    {
      g_printerr ("skipped: OpenGL %d.%d\n", epoxy_gl_version () / 10, epoxy_gl_version () % 10);
      return 77;
    }
  g_test_message ("GL_RENDERER %s, GL_VERSION %s", glGetString (GL_RENDERER),
                  glGetString (GL_VERSION));
  load_sources ();
  make_framebuffer ();
  g_test_add_func ("/render/gl/views", test_views);
  g_test_add_func ("/render/gl/selection-ghosts", test_selection_and_ghosts);
  g_test_add_func ("/render/gl/compare", test_compare);
  g_test_add_func ("/render/gl/gimbal", test_gimbal);
  g_test_add_func ("/render/gl/cache", test_cache);
  g_test_add_func ("/render/gl/ghosts-off", test_ghosts_off);
  g_test_add_func ("/render/gl/sharing", test_sharing);
  g_test_add_func ("/render/gl/trail", test_trail);
  g_test_add_func ("/render/gl/trail-depth", test_trail_depth);
  g_test_add_func ("/render/gl/broken-shader", test_broken_shader);
  return g_test_run ();
}
