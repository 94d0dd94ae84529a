/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The onion-skin ghosts, order-independent: each ghost face adds its weight w = -log2 (1 -
 * alpha) to a float target's alpha and its lit colour times w to its colour (mesh.vert.glsl),
 * so the sums do not depend on the order of the ghosts, and a ghost that goes is taken away by
 * drawing it again subtracted. Resolved here over the background: the faces' colours averaged by
 * weight, with the opacity of all of them over one another, 1 - 2^-(sum of w). A lone face
 * comes out as blending it over the background would. Premultiplied (blended with 1,
 * 1 - alpha). */
#version 330 core

uniform sampler2D u_sums;
out vec4 frag_color;

void
main ()
{
  vec4 sums = texelFetch (u_sums, ivec2 (gl_FragCoord.xy), 0);

  if (sums.a <= 0.0)
    discard;
  float alpha = 1.0 - exp2 (-sums.a);
  frag_color = vec4 (sums.rgb / sums.a * alpha, alpha);
}
