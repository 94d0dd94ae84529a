/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Coverage of a round-capped segment of the given half width, one pixel of falloff; with
 * B_DOT, of the round dot a point sprite carries. Where depth is written (the trail, in the
 * background), a fragment covered less than half gives the far plane's depth, so that the
 * antialiased edge blends over what is there but hides no bone drawn later. */
#version 330 core

#ifdef B_DOT
flat in float v_half_width;
flat in float v_size;
in vec4 v_color;
out vec4 frag_color;

void
main ()
{
  float dist = length (gl_PointCoord - vec2 (0.5)) * v_size;
  float coverage = clamp (v_half_width + 0.5 - dist, 0.0, 1.0);
  if (coverage <= 0.0)
    discard;
  frag_color = vec4 (v_color.rgb, v_color.a * coverage);
  gl_FragDepth = coverage >= 0.5 ? gl_FragCoord.z : 1.0;
}
#else

noperspective in vec2 v_local;
flat in float v_length;
flat in float v_half_width;
in vec4 v_color;
out vec4 frag_color;

void
main ()
{
  float along = clamp (v_local.x, 0.0, v_length);
  float dist = length (vec2 (v_local.x - along, v_local.y));
  float coverage = clamp (v_half_width + 0.5 - dist, 0.0, 1.0);

  if (coverage <= 0.0)
    discard;
  frag_color = vec4 (v_color.rgb, v_color.a * coverage);
  gl_FragDepth = coverage >= 0.5 ? gl_FragCoord.z : 1.0;
}
#endif
