/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The unit shape the renderer instances for every bone: Blender's octahedral bone. */
#include "config.h"

#include "renderer-private.h"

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
}
