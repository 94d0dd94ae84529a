/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ground grid: antialiased lines at three decades of spacing, each as strong as its lines
 * are far apart on screen, so zooming fades one decade into the next without a jump. */
#version 330 core

uniform bool u_ortho;
uniform vec3 u_normal;
uniform vec2 u_center;         /* plane coordinates below the camera's target */
uniform float u_fade_distance; /* perspective: lines vanish this far from the target */
uniform vec4 u_line_color;
uniform vec4 u_axis_u_color;   /* the axis along the first plane coordinate (v = 0) */
uniform vec4 u_axis_v_color;   /* the axis along the second plane coordinate (u = 0) */
uniform bool u_axes;
uniform float u_pixel_scale;

noperspective in vec3 v_plane;
noperspective in vec3 v_dir;
noperspective in float v_ahead;
out vec4 frag_color;

/* A decade's lines vanish when they come closer than this many (framebuffer) pixels. */
const float MIN_SPACING = 6.0;

float
coverage (vec2 coord, vec2 deriv, float spacing, float width)
{
  vec2 d = abs (fract (coord / spacing - 0.5) - 0.5) * spacing / deriv;
  return clamp (width * 0.5 + 0.5 - min (d.x, d.y), 0.0, 1.0);
}

void
main ()
{
  if (v_ahead <= 0.0)
    discard;
  vec2 coord = v_plane.xy / v_plane.z;
  vec2 deriv = max (fwidth (coord), vec2 (1e-20));
  float w = u_pixel_scale;

  /* lod 0 puts the finest decade MIN_SPACING pixels apart, lod 1 ten times that. */
  float lod = log2 (max (deriv.x, deriv.y) * MIN_SPACING * w) * 0.30103;
  float level = ceil (lod);
  float blend = level - lod; /* 0..1: how far the finest decade is from vanishing */
  float s0 = exp2 (level * 3.3219281);

  float a0 = coverage (coord, deriv, s0, w) * sqrt (blend) * 0.5;
  float a1 = coverage (coord, deriv, s0 * 10.0, w) * (0.5 + 0.5 * blend);
  float a2 = coverage (coord, deriv, s0 * 100.0, w);
  vec4 color = vec4 (u_line_color.rgb, u_line_color.a * max (a0, max (a1, a2)));

  if (u_axes)
    {
      float au = clamp (0.75 * w + 0.5 - abs (coord.y) / deriv.y, 0.0, 1.0) * u_axis_u_color.a;
      float av = clamp (0.75 * w + 0.5 - abs (coord.x) / deriv.x, 0.0, 1.0) * u_axis_v_color.a;
      color = mix (color, vec4 (u_axis_u_color.rgb, 1.0), au);
      color = mix (color, vec4 (u_axis_v_color.rgb, 1.0), av);
    }

  if (!u_ortho)
    {
      /* Far away and at grazing angles the lines would turn into noise: fade them out. */
      float dist = length (coord - u_center);
      color.a *= 1.0 - smoothstep (0.3 * u_fade_distance, u_fade_distance, dist);
      color.a *= smoothstep (0.02, 0.15, abs (dot (u_normal, v_dir)) / length (v_dir));
    }
  if (color.a <= 0.002)
    discard;
  frag_color = color;
}
