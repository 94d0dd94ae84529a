/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Instanced bones: the unit octahedron (head at the origin, tail at +Y 1, indexed, each face's
 * normal on the vertex that ends it) placed by each instance's head and basis (built on the
 * CPU, scaled to the bone's length). Compiled a second time with B_GHOST defined for the
 * onion-skin ghosts, whose faces are lit once per face here, so their (many, blended) pixels
 * cost only a blend. */
#version 330 core

layout (location = 0) in vec3 a_position;
layout (location = 1) in vec3 a_normal; /* the normal of the face this vertex ends */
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
uniform vec3 u_view_dir; // towards the viewer, for ortho views
uniform bool u_ortho;

#ifdef B_GHOST
uniform vec3 u_eye;

flat out vec4 v_face_color;
#else
/* Everything but the position and the barycentrics is the same over a face (the octahedron is
 * flat-shaded, the colour per instance): flat, so llvmpipe sets up two interpolants per
 * triangle instead of five. */
out vec3 v_world;
flat out vec3 v_normal;
out vec3 v_bary;
flat out vec4 v_color;
flat out float v_style;
/* Ortho views see every point of a face from the same direction: the face's light, once. */
flat out float v_light;
#endif

/* The bones' key light and ambient for a face of normal n seen from direction v (both unit),
 * shared by the fragment shader's perspective path (mesh.frag.glsl has the same lines). */
float
face_light (vec3 n, vec3 v)
{
  vec3 key = normalize (v + vec3 (0.0, 0.6, 0.0) - 0.35 * cross (v, vec3 (0, 1, 0)));
  return 0.38 + 0.52 * max (dot (n, key), 0.0) + 0.12 * max (dot (n, v), 0.0);
}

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

  /* The bones' light, evaluated at the provoking vertex of each face. */
  v_face_color = vec4 (i_color.rgb * face_light (n, v), i_color.a);
  gl_Position = u_view_proj * vec4 (world, 1.0);
#else
  /* Nested comparison wires: each one a little wider than the solid bone and the last. */
  if (i_style >= 2.0)
    shape.xz *= 1.25 + 0.3 * (i_style - 2.0);

  v_world = i_head + basis * shape;
  /* The basis is a rotation times the bone's length: normals need no inverse transpose. */
  /* The head vertex ends no face: its normal (zero) is never used. */
  v_normal = basis * a_normal;
  v_normal = dot (v_normal, v_normal) > 0.0 ? normalize (v_normal) : vec3 (0.0, 1.0, 0.0);
  v_bary = a_bary;
  /* A face turned away is lit from behind, as the fragment shader turns its normal (bones are
   * drawn with back faces culled, so this is for faces seen edge-on). */
  v_light = u_ortho ? face_light (dot (v_normal, u_view_dir) >= 0.0 ? v_normal : -v_normal,
                                  u_view_dir)
                    : 0.0;
  v_color = i_color;
  v_style = i_style;
  gl_Position = u_view_proj * vec4 (v_world, 1.0);
#endif
}
