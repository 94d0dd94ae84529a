/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bones: soft studio shading and a darker antialiased outline along the octahedron's edges
 * (from barycentrics); the wire style keeps only the edges. With B_GHOST (the onion-skin
 * ghosts) the face colour comes lit from the vertex shader. */
#version 330 core

#ifdef B_GHOST
flat in vec4 v_face_color;
out vec4 frag_color;

void
main ()
{
  frag_color = v_face_color;
}
#else

uniform vec3 u_eye;
uniform bool u_ortho;
uniform vec4 u_outline;
uniform float u_pixel_scale;

in vec3 v_world;
flat in vec3 v_normal;
in vec3 v_bary;
flat in vec4 v_color;
flat in float v_style;
flat in float v_light; /* ortho views: the face's light, from the vertex shader */
out vec4 frag_color;

const float STYLE_WIRE = 2.0; /* and up: nested outlines; below: solid */

void
main ()
{
  float light = v_light;

  if (!u_ortho)
    {
      vec3 n = gl_FrontFacing ? v_normal : -v_normal;
      vec3 v = normalize (u_eye - v_world);

      /* A key light above and to the left of the viewer, and a soft ambient (face_light in
       * mesh.vert.glsl). */
      vec3 key = normalize (v + vec3 (0.0, 0.6, 0.0) - 0.35 * cross (v, vec3 (0, 1, 0)));
      light = 0.38 + 0.52 * max (dot (n, key), 0.0) + 0.12 * max (dot (n, v), 0.0);
    }
  vec3 color = v_color.rgb * light;
  float alpha = v_color.a;

  float edge = min (min (v_bary.x, v_bary.y), v_bary.z);
  float width = fwidth (edge) * u_pixel_scale;
  float wire = 1.0 - smoothstep (0.4 * width, 1.3 * width, edge);
  if (v_style >= STYLE_WIRE)
    {
      if (wire <= 0.01)
        discard;
      color = v_color.rgb;
      alpha *= wire;
    }
  else
    {
      /* A darker shade of the bone rather than black: thin faces seen edge-on are mostly
       * edge, and should read as shading, not as holes. */
      vec3 outline = mix (u_outline.rgb, v_color.rgb, alpha < 1.0 ? 0.55 : 0.3);
      color = mix (color, outline, wire * (alpha < 1.0 ? 0.6 : 0.9));
    }
  frag_color = vec4 (color, alpha);
}
#endif
