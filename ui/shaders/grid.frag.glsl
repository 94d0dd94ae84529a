/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ground grid: intersects each pixel's view ray with the grid plane through the origin and
 * draws antialiased lines at three decades of spacing, fading between them as the view zooms. */
#version 330 core

uniform vec3 u_eye;
uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform vec2 u_half;      // ortho: half extents in world units; perspective: tan of half fov
uniform bool u_ortho;
uniform int u_plane;      // 0: XY (front), 1: ZY (side), 2: XZ (top, perspective)
uniform float u_fade_distance; // perspective: lines vanish towards this distance from the eye
uniform vec4 u_line_color;
uniform vec4 u_axis_u_color;   // the axis along the first plane coordinate (v = 0)
uniform vec4 u_axis_v_color;   // the axis along the second plane coordinate (u = 0)
uniform bool u_axes;
uniform float u_pixel_scale;

in vec2 v_ndc;
out vec4 frag_color;

vec3
plane_normal ()
{
  return u_plane == 0 ? vec3 (0, 0, 1) : u_plane == 1 ? vec3 (1, 0, 0) : vec3 (0, 1, 0);
}

vec2
plane_coord (vec3 p)
{
  return u_plane == 0 ? p.xy : u_plane == 1 ? p.zy : p.xz;
}

// Coverage of the lines every `spacing` units, about `width` pixels wide.
float
lines (vec2 coord, vec2 deriv, float spacing, float width)
{
  vec2 d = abs (fract (coord / spacing - 0.5) - 0.5) * spacing / max (deriv, vec2 (1e-12));
  float dist = min (d.x, d.y);
  return clamp (width * 0.5 + 0.5 - dist, 0.0, 1.0);
}

float
axis_line (float c, float deriv, float width)
{
  return clamp (width * 0.5 + 0.5 - abs (c) / max (deriv, 1e-12), 0.0, 1.0);
}

void
main ()
{
  vec3 origin, dir;

  if (u_ortho)
    {
      origin = u_eye + u_right * v_ndc.x * u_half.x + u_up * v_ndc.y * u_half.y;
      dir = u_forward;
    }
  else
    {
      origin = u_eye;
      dir = normalize (u_forward + u_right * v_ndc.x * u_half.x + u_up * v_ndc.y * u_half.y);
    }

  vec3 n = plane_normal ();
  float denom = dot (n, dir);
  if (abs (denom) < 1e-6)
    discard;
  float t = -dot (n, origin) / denom;
  if (t <= 0.0)
    discard;
  vec3 hit = origin + dir * t;
  vec2 coord = plane_coord (hit);
  vec2 deriv = fwidth (coord);
  float px = max (deriv.x, deriv.y);

  // The finest decade whose lines stay at least 10 pixels apart, blended into the next one.
  float lod = log (px * 10.0 / u_pixel_scale) / log (10.0);
  float level = floor (lod);
  float blend = fract (lod);
  float s0 = pow (10.0, level);
  float w = u_pixel_scale;

  float minor = lines (coord, deriv, s0, w) * (1.0 - blend);
  float mid = lines (coord, deriv, s0 * 10.0, w);
  float major = lines (coord, deriv, s0 * 100.0, w * 1.5);
  float alpha = max (minor * 0.45, max (mid * (0.45 + 0.4 * blend), major * 0.9));
  vec4 color = vec4 (u_line_color.rgb, u_line_color.a * alpha);

  if (u_axes)
    {
      float au = axis_line (coord.y, deriv.y, 1.5 * w);
      float av = axis_line (coord.x, deriv.x, 1.5 * w);
      if (au > 0.0)
        color = mix (color, vec4 (u_axis_u_color.rgb, 1.0), au * u_axis_u_color.a);
      if (av > 0.0)
        color = mix (color, vec4 (u_axis_v_color.rgb, 1.0), av * u_axis_v_color.a);
    }

  if (!u_ortho)
    {
      // Far away and at grazing angles the lines would turn into noise: fade them out.
      float dist = length (hit - u_eye);
      color.a *= 1.0 - smoothstep (0.35 * u_fade_distance, u_fade_distance, dist);
      color.a *= smoothstep (0.0, 0.12, abs (denom));
    }
  if (color.a <= 0.002)
    discard;
  frag_color = color;
}
