/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ghosts' resolve (resolve.frag.glsl): one triangle covering the viewport, which the
 * scissor keeps to the pixels to resolve. */
#version 330 core

void
main ()
{
  gl_Position = vec4 (gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0, 0.0, 1.0);
}
