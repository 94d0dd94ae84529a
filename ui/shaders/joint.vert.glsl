/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Joint spheres as impostors: a square facing the eye per joint, the sphere itself found per
 * pixel, so a hundred joints cost two triangles each instead of a tessellated mesh. */
#version 330 core

layout (location = 0) in vec2 a_corner; /* -1..1 */
layout (location = 1) in vec3 i_center;
layout (location = 2) in float i_radius;
layout (location = 3) in vec4 i_color;

uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform vec3 u_up;
uniform vec3 u_right;
uniform vec3 u_view_dir; /* towards the viewer, for ortho views */
uniform bool u_ortho;

out vec2 v_uv;
flat out vec3 v_center;
flat out float v_radius;
flat out vec3 v_axis_x;
flat out vec3 v_axis_y;
flat out vec3 v_toward;
flat out vec4 v_color;

void
main ()
{
  vec3 toward = u_ortho ? u_view_dir : normalize (u_eye - i_center);
  vec3 x = cross (u_up, toward);
  x = length (x) > 1e-6 ? normalize (x) : u_right;
  vec3 y = cross (toward, x);
  /* In perspective a near sphere's outline is a little wider than its radius. */
  float grow = u_ortho ? 1.05 : 1.25;

  v_uv = a_corner * grow;
  v_center = i_center;
  v_radius = i_radius;
  v_axis_x = x;
  v_axis_y = y;
  v_toward = toward;
  v_color = i_color;
  gl_Position = u_view_proj * vec4 (i_center + (x * v_uv.x + y * v_uv.y) * i_radius, 1.0);
}
