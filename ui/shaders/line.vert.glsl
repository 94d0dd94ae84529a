/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Screen-space lines with round caps: each instance is a segment widened into a quad in
 * window pixels, so lines are antialiased without GL_LINE_SMOOTH or multisampling. Compiled a
 * second time with B_DOT defined for segments of length zero (the trail's keys), one point
 * sprite each: under llvmpipe a frame's cost goes by primitives, and a quad is two. */
#version 330 core

#ifdef B_DOT
layout (location = 1) in vec3 i_a;
layout (location = 3) in vec4 i_color;
layout (location = 4) in float i_width;

uniform mat4 u_view_proj;
uniform float u_pixel_scale;

flat out float v_half_width;
flat out float v_size;
out vec4 v_color;

void
main ()
{
  v_half_width = 0.5 * i_width * u_pixel_scale;
  /* one more pixel each side for the antialiased edge, as the quads have */
  v_size = 2.0 * v_half_width + 2.0;
  v_color = i_color;
  gl_PointSize = v_size;
  gl_Position = u_view_proj * vec4 (i_a, 1.0);
}
#else

layout (location = 0) in vec2 a_corner; // x: 0 at a, 1 at b; y: -1 / +1 across
layout (location = 1) in vec3 i_a;
layout (location = 2) in vec3 i_b;
layout (location = 3) in vec4 i_color;
layout (location = 4) in float i_width;

uniform mat4 u_view_proj;
uniform vec2 u_viewport;
uniform float u_pixel_scale; // framebuffer pixels per window pixel: widths are in window pixels

noperspective out vec2 v_local; // pixels: along the segment from a, and across it
flat out float v_length;
flat out float v_half_width;
out vec4 v_color;

void
main ()
{
  vec4 ca = u_view_proj * vec4 (i_a, 1.0);
  vec4 cb = u_view_proj * vec4 (i_b, 1.0);
  const float near_w = 1e-5;

  // Clip the segment against the eye plane so a line passing behind the camera stays sane.
  if (ca.w < near_w && cb.w < near_w)
    {
      gl_Position = vec4 (2.0, 2.0, 2.0, 1.0);
      return;
    }
  if (ca.w < near_w)
    ca = mix (ca, cb, (near_w - ca.w) / (cb.w - ca.w));
  else if (cb.w < near_w)
    cb = mix (cb, ca, (near_w - cb.w) / (ca.w - cb.w));

  vec2 half_vp = u_viewport * 0.5;
  vec2 sa = ca.xy / ca.w * half_vp;
  vec2 sb = cb.xy / cb.w * half_vp;
  vec2 d = sb - sa;
  float len = length (d);
  vec2 dir = len > 1e-4 ? d / len : vec2 (1.0, 0.0);
  vec2 normal = vec2 (-dir.y, dir.x);
  float half_width = 0.5 * i_width * u_pixel_scale;
  float reach = half_width + 1.0; // one more pixel for the antialiased edge

  vec4 c = a_corner.x < 0.5 ? ca : cb;
  vec2 s = (a_corner.x < 0.5 ? sa : sb) + dir * reach * (a_corner.x < 0.5 ? -1.0 : 1.0)
           + normal * reach * a_corner.y;

  v_local = vec2 (a_corner.x < 0.5 ? -reach : len + reach, reach * a_corner.y);
  v_length = len;
  v_half_width = half_width;
  v_color = i_color;
  gl_Position = vec4 (s / half_vp * c.w, c.z, c.w);
}
#endif
