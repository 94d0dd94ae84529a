/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ground grid: one triangle covering the viewport. Where each pixel's view ray meets the
 * grid plane is a projective function of the pixel, so its numerator and denominator are
 * computed here and interpolated linearly; the fragment shader only divides. */
#version 330 core

uniform vec3 u_eye;
uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform vec2 u_half;   /* ortho: half extents in world units; perspective: tan of half fov */
uniform bool u_ortho;
uniform vec3 u_normal; /* the grid plane through the origin */
uniform vec3 u_axis_u; /* the plane's first and second coordinate directions */
uniform vec3 u_axis_v;

noperspective out vec3 v_plane; /* (u * w, v * w, w): plane coordinates, homogeneous */
noperspective out vec3 v_dir;   /* the ray direction (perspective), for the grazing fade */
noperspective out float v_ahead; /* > 0 where the ray meets the plane in front of the eye */

void
main ()
{
  /* Vertices (-1,-1), (3,-1), (-1,3) cover the whole of clip space with one triangle. */
  vec2 p = vec2 (gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);

  if (u_ortho)
    {
      vec3 o = u_eye + u_right * p.x * u_half.x + u_up * p.y * u_half.y;
      float t = -dot (u_normal, o) / dot (u_normal, u_forward);
      vec3 hit = o + u_forward * t;

      v_plane = vec3 (dot (u_axis_u, hit), dot (u_axis_v, hit), 1.0);
      v_dir = u_forward;
      v_ahead = 1.0;
    }
  else
    {
      vec3 d = u_forward + u_right * p.x * u_half.x + u_up * p.y * u_half.y;
      float nd = dot (u_normal, d), ne = dot (u_normal, u_eye);

      /* hit = eye + d t with t = -ne / nd: a . hit = (a . eye nd - a . d ne) / nd */
      v_plane = vec3 (dot (u_axis_u, u_eye) * nd - dot (u_axis_u, d) * ne,
                      dot (u_axis_v, u_eye) * nd - dot (u_axis_v, d) * ne, nd);
      v_dir = d;
      v_ahead = -ne * nd;
    }
  gl_Position = vec4 (p, 0.0, 1.0);
}
