/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The unit meshes the renderer instances: Blender's octahedral bone and a joint sphere. */
#include "config.h"

#include <math.h>

#include "renderer-private.h"

#define SPHERE_SLICES 18
#define SPHERE_STACKS 10

static void
push_vertex (GArray *v, BVec3 p, BVec3 n, int corner)
{
  float f[B_SHAPE_VERTEX_FLOATS] = {
    (float) p.x, (float) p.y, (float) p.z, (float) n.x, (float) n.y, (float) n.z,
    corner == 0 ? 1.0f : 0.0f, corner == 1 ? 1.0f : 0.0f, corner == 2 ? 1.0f : 0.0f,
  };

  g_array_append_vals (v, f, B_SHAPE_VERTEX_FLOATS);
}

/* A flat triangle turned to face away from inside, so back faces can be culled. */
static void
push_face (GArray *v, BVec3 a, BVec3 b, BVec3 c, BVec3 inside)
{
  BVec3 n = b_vec3_normalize (b_vec3_cross (b_vec3_sub (b, a), b_vec3_sub (c, a)));
  BVec3 centroid = b_vec3_scale (b_vec3_add (a, b_vec3_add (b, c)), 1.0 / 3);

  if (b_vec3_dot (n, b_vec3_sub (centroid, inside)) < 0)
    {
      BVec3 t = b;

      b = c;
      c = t;
      n = b_vec3_scale (n, -1);
    }
  push_vertex (v, a, n, 0);
  push_vertex (v, b, n, 1);
  push_vertex (v, c, n, 2);
}

static void
push_sphere_face (GArray *v, BVec3 a, BVec3 b, BVec3 c)
{
  BVec3 n = b_vec3_cross (b_vec3_sub (b, a), b_vec3_sub (c, a));
  BVec3 centroid = b_vec3_add (a, b_vec3_add (b, c));

  if (b_vec3_dot (n, centroid) < 0)
    {
      BVec3 t = b;

      b = c;
      c = t;
    }
  /* Smooth normals; a barycentric of 1 everywhere keeps the edge outline off. */
  for (int i = 0; i < 3; i++)
    {
      BVec3 p = i == 0 ? a : i == 1 ? b : c;
      float f[B_SHAPE_VERTEX_FLOATS] = {
        (float) p.x, (float) p.y, (float) p.z, (float) p.x, (float) p.y, (float) p.z, 1, 1, 1,
      };

      g_array_append_vals (v, f, B_SHAPE_VERTEX_FLOATS);
    }
}

static BVec3
sphere_point (int stack, int slice)
{
  double theta = G_PI * stack / SPHERE_STACKS;
  double phi = 2 * G_PI * slice / SPHERE_SLICES;

  return b_vec3 (sin (theta) * cos (phi), cos (theta), sin (theta) * sin (phi));
}

void
b_shapes_build (GArray *vertices, BShapeRanges *ranges)
{
  /* Blender's proportions: the widest square a tenth of the way along, a tenth wide. */
  BVec3 head = b_vec3 (0, 0, 0), tail = b_vec3 (0, 1, 0), inside = b_vec3 (0, 0.15, 0);
  BVec3 ring[4] = {
    { 0.1, 0.1, 0.1 }, { 0.1, 0.1, -0.1 }, { -0.1, 0.1, -0.1 }, { -0.1, 0.1, 0.1 },
  };

  ranges->first_octahedron = vertices->len / B_SHAPE_VERTEX_FLOATS;
  for (int i = 0; i < 4; i++)
    {
      push_face (vertices, head, ring[i], ring[(i + 1) % 4], inside);
      push_face (vertices, tail, ring[(i + 1) % 4], ring[i], inside);
    }
  ranges->n_octahedron = vertices->len / B_SHAPE_VERTEX_FLOATS - ranges->first_octahedron;

  ranges->first_sphere = vertices->len / B_SHAPE_VERTEX_FLOATS;
  for (int st = 0; st < SPHERE_STACKS; st++)
    for (int sl = 0; sl < SPHERE_SLICES; sl++)
      {
        BVec3 a = sphere_point (st, sl), b = sphere_point (st + 1, sl);
        BVec3 c = sphere_point (st + 1, sl + 1), d = sphere_point (st, sl + 1);

        /* The poles' quads are triangles; skip their degenerate half. */
        if (st > 0)
          push_sphere_face (vertices, a, b, d);
        if (st < SPHERE_STACKS - 1)
          push_sphere_face (vertices, d, b, c);
      }
  ranges->n_sphere = vertices->len / B_SHAPE_VERTEX_FLOATS - ranges->first_sphere;
}
