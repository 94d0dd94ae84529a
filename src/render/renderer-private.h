/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internals of the renderer: the unit shapes and how instances are laid out for the shaders. */
#pragma once

#include <epoxy/gl.h>

#include "renderer.h"

G_BEGIN_DECLS

/* Vertex of the unit shapes: position, normal, barycentric (for the edge outline). */
#define B_SHAPE_VERTEX_FLOATS 9
/* Mesh instance: head, tail, roll, colour, style. */
#define B_MESH_INSTANCE_FLOATS 14
/* Line instance: a, b, colour, width. */
#define B_LINE_INSTANCE_FLOATS 11

/* Values of the mesh shader's style attribute; wires are B_STYLE_WIRE + n for the n-th
 * nested outline. */
#define B_STYLE_SOLID 0.0f
#define B_STYLE_SPHERE 1.0f
#define B_STYLE_WIRE 2.0f

typedef struct
{
  GLint first_octahedron, n_octahedron;
  GLint first_sphere, n_sphere;
} BShapeRanges;

/* Appends the octahedron (head at the origin, tail at +Y 1) and the unit sphere, both
 * counter-clockwise seen from outside, and says where each starts. */
void b_shapes_build (GArray *vertices, BShapeRanges *ranges);

G_END_DECLS
