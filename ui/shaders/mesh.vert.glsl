/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Instanced bones and joints: a unit shape (octahedron along +Y, or sphere) placed on the
 * instance's head, tail and roll. */
#version 330 core

layout (location = 0) in vec3 a_position;
layout (location = 1) in vec3 a_normal;
layout (location = 2) in vec3 a_bary;
layout (location = 3) in vec3 i_head;
layout (location = 4) in vec3 i_tail;
layout (location = 5) in vec3 i_roll;
layout (location = 6) in vec4 i_color;
layout (location = 7) in float i_style;

uniform mat4 u_view_proj;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_bary;
out vec4 v_color;
flat out float v_style;

void
main ()
{
  vec3 axis = i_tail - i_head;
  float len = length (axis);
  vec3 y = len > 0.0 ? axis / len : vec3 (0, 1, 0);
  vec3 x = i_roll - y * dot (i_roll, y);
  x = length (x) > 1e-6 ? normalize (x) : (abs (y.x) < 0.9 ? normalize (cross (y, vec3 (1, 0, 0)))
                                                          : normalize (cross (y, vec3 (0, 0, 1))));
  vec3 z = cross (x, y);
  mat3 basis = mat3 (x, y, z);

  /* Nested comparison wires: each one a little wider than the solid bone and the last. */
  vec3 shape = a_position;
  if (i_style >= 2.0)
    shape.xz *= 1.25 + 0.3 * (i_style - 2.0);

  v_world = i_head + basis * shape * len;
  v_normal = basis * a_normal;
  v_bary = a_bary;
  v_color = i_color;
  v_style = i_style;
  gl_Position = u_view_proj * vec4 (v_world, 1.0);
}
