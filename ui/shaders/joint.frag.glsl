/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sphere under each pixel of a joint's square: its normal for the shading, its depth for
 * the depth buffer, a dark rim, and an antialiased outline. */
#version 330 core

uniform mat4 u_view_proj;
uniform vec4 u_outline;

in vec2 v_uv;
flat in vec3 v_center;
flat in float v_radius;
flat in vec3 v_axis_x;
flat in vec3 v_axis_y;
flat in vec3 v_toward;
flat in vec4 v_color;
out vec4 frag_color;

void
main ()
{
  float d = length (v_uv);
  float coverage = clamp ((1.0 - d) / max (fwidth (d), 1e-6) + 0.5, 0.0, 1.0);

  if (coverage <= 0.0)
    discard;
  float facing = sqrt (max (1.0 - d * d, 0.0));
  vec3 n = v_axis_x * v_uv.x + v_axis_y * v_uv.y + v_toward * facing;
  vec4 clip = u_view_proj * vec4 (v_center + n * v_radius, 1.0);
  gl_FragDepth = clamp (clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);

  /* The same key light as the bones (mesh.frag.glsl). */
  vec3 key = normalize (v_toward + vec3 (0.0, 0.6, 0.0) - 0.35 * cross (v_toward, vec3 (0, 1, 0)));
  float light = 0.38 + 0.52 * max (dot (n, key), 0.0) + 0.12 * facing;
  vec3 color = mix (u_outline.rgb, v_color.rgb * light, smoothstep (0.18, 0.42, facing));
  frag_color = vec4 (color, v_color.a * coverage);
}
