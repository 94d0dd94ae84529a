/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Instanced bones: the unit octahedron (head at the origin, tail at +Y 1) placed by each
 * instance's head and basis (built on the CPU, scaled to the bone's length). Compiled a second
 * time with B_GHOST defined for the faint onion-skin ghosts: an indexed octahedron whose
 * faces are lit once per face here, so their (many, blended) pixels cost only a blend. */
#version 330 core

layout (location = 0) in vec3 a_position;
layout (location = 1) in vec3 a_normal; /* B_GHOST: the normal of the face this vertex ends */
#ifndef B_GHOST
layout (location = 2) in vec3 a_bary;
#endif
layout (location = 3) in vec3 i_head;
layout (location = 4) in vec3 i_axis_x;
layout (location = 5) in vec3 i_axis_y;
layout (location = 6) in vec3 i_axis_z;
layout (location = 7) in vec4 i_color;
layout (location = 8) in float i_style;

uniform mat4 u_view_proj;

#ifdef B_GHOST
uniform vec3 u_eye;
uniform vec3 u_view_dir; // towards the viewer, for ortho views
uniform bool u_ortho;

flat out vec4 v_face_color;
#else
out vec3 v_world;
out vec3 v_normal;
out vec3 v_bary;
out vec4 v_color;
flat out float v_style;
#endif

void
main ()
{
  mat3 basis = mat3 (i_axis_x, i_axis_y, i_axis_z);
  vec3 shape = a_position;

#ifdef B_GHOST
  vec3 world = i_head + basis * shape;
  vec3 n = basis * a_normal;
  /* The head vertex ends no face: its colour is never used. */
  n = dot (n, n) > 0.0 ? normalize (n) : vec3 (0.0, 1.0, 0.0);
  vec3 v = u_ortho ? u_view_dir : normalize (u_eye - world);

  /* The bones' light (mesh.frag.glsl), evaluated at the provoking vertex of each face. */
  vec3 key = normalize (v + vec3 (0.0, 0.6, 0.0) - 0.35 * cross (v, vec3 (0, 1, 0)));
  float light = 0.38 + 0.52 * max (dot (n, key), 0.0) + 0.12 * max (dot (n, v), 0.0);
  v_face_color = vec4 (i_color.rgb * light, i_color.a);
  gl_Position = u_view_proj * vec4 (world, 1.0);
#else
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
#endif
}
