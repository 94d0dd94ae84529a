/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Instanced bones: the unit octahedron (head at the origin, tail at +Y 1) placed by each
 * instance's head and basis (built on the CPU, scaled to the bone's length). */
#version 330 core

layout (location = 0) in vec3 a_position;
layout (location = 1) in vec3 a_normal;
layout (location = 2) in vec3 a_bary;
layout (location = 3) in vec3 i_head;
layout (location = 4) in vec3 i_axis_x;
layout (location = 5) in vec3 i_axis_y;
layout (location = 6) in vec3 i_axis_z;
layout (location = 7) in vec4 i_color;
layout (location = 8) in float i_style;

uniform mat4 u_view_proj;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_bary;
out vec4 v_color;
flat out float v_style;

void
main ()
{
  mat3 basis = mat3 (i_axis_x, i_axis_y, i_axis_z);
  vec3 shape = a_position;

  /* Nested comparison wires: each one a little wider than the solid bone and the last. */
  if (i_style >= 2.0)
    shape.xz *= 1.25 + 0.3 * (i_style - 2.0);

  v_world = i_head + basis * shape;
  /* The basis is a rotation times the bone's length: normals need no inverse transpose. */
  v_normal = basis * a_normal;
  v_bary = a_bary;
  v_color = i_color;
  v_style = i_style;
  gl_Position = u_view_proj * vec4 (v_world, 1.0);
}
