/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The unit shape the renderer instances for every bone: Blender's octahedral bone. */
#include "config.h"

#include "renderer-private.h"

/* A vertex with the normal of the face it ends (its provoking vertex, GL's last-vertex
 * convention) and its barycentric corner. */
static guint
push_vertex (GArray *v, BVec3 p, BVec3 face_normal, int corner)
{
  float f[B_SHAPE_VERTEX_FLOATS] = {
    (float) p.x, (float) p.y, (float) p.z,
    (float) face_normal.x, (float) face_normal.y, (float) face_normal.z,
    corner == 0 ? 1.0f : 0.0f, corner == 1 ? 1.0f : 0.0f, corner == 2 ? 1.0f : 0.0f,
  };

  g_array_append_vals (v, f, B_SHAPE_VERTEX_FLOATS);
  return v->len / B_SHAPE_VERTEX_FLOATS - 1;
}

static BVec3
face_normal (BVec3 a, BVec3 b, BVec3 c, BVec3 inside, gboolean *flip)
{
  BVec3 n = b_vec3_normalize (b_vec3_cross (b_vec3_sub (b, a), b_vec3_sub (c, a)));
  BVec3 centroid = b_vec3_scale (b_vec3_add (a, b_vec3_add (b, c)), 1.0 / 3);

  *flip = b_vec3_dot (n, b_vec3_sub (centroid, inside)) < 0;
  return *flip ? b_vec3_scale (n, -1) : n;
}

/* Appends index (a, b, c) turned outwards and rotated so that `last` comes last. */
static void
push_face (GArray *indices, guint a, guint b, guint c, gboolean flip, guint last)
{
  guint t[3] = { a, flip ? c : b, flip ? b : c };
  int k = t[0] == last ? 0 : t[1] == last ? 1 : 2;
  guint16 out[3] = { t[(k + 1) % 3], t[(k + 2) % 3], t[k] };

  g_array_append_vals (indices, out, 3);
}

void
b_shapes_build (GArray *vertices, GArray *indices)
{
  /* Blender's proportions: the widest square a tenth of the way along, a tenth wide. */
  BVec3 head = b_vec3 (0, 0, 0), tail = b_vec3 (0, 1, 0), inside = b_vec3 (0, 0.15, 0);
  BVec3 ring[4] = {
    { 0.1, 0.1, 0.1 }, { 0.1, 0.1, -0.1 }, { -0.1, 0.1, -0.1 }, { -0.1, 0.1, 0.1 },
  };
  BVec3 head_n[4], tail_n[4];
  gboolean head_flip[4], tail_flip[4];
  guint h, r[4], t[4];

  /* 9 vertices instead of 24: ring vertex i + 1 ends head face i, and each tail face ends at
   * its own copy of the tail, so every face has a vertex of its own to carry its flat normal.
   * The barycentric corners need no copies: head and tail are corner 0 and the ring alternates
   * 1 and 2, so each face has one of each (the outline takes their minimum, whichever is
   * which). */
  for (int i = 0; i < 4; i++)
    {
      head_n[i] = face_normal (head, ring[i], ring[(i + 1) % 4], inside, &head_flip[i]);
      tail_n[i] = face_normal (tail, ring[(i + 1) % 4], ring[i], inside, &tail_flip[i]);
    }
  h = push_vertex (vertices, head, b_vec3 (0, 0, 0), 0);
  for (int i = 0; i < 4; i++)
    r[i] = push_vertex (vertices, ring[i], head_n[(i + 3) % 4], 1 + i % 2);
  for (int i = 0; i < 4; i++)
    t[i] = push_vertex (vertices, tail, tail_n[i], 0);
  for (int i = 0; i < 4; i++)
    {
      push_face (indices, h, r[i], r[(i + 1) % 4], head_flip[i], r[(i + 1) % 4]);
      push_face (indices, t[i], r[(i + 1) % 4], r[i], tail_flip[i], t[i]);
    }
}
