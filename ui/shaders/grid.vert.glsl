/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ground grid: one triangle covering the viewport; the fragment shader finds the plane. */
#version 330 core

out vec2 v_ndc;

void
main ()
{
  // Vertices (-1,-1), (3,-1), (-1,3) cover the whole of clip space with one triangle.
  vec2 p = vec2 (gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);

  v_ndc = p;
  gl_Position = vec4 (p, 0.0, 1.0);
}
