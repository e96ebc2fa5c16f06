#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "lighting.glsl"
// The captured albedo, normal and depth (weighted by coverage, so divided by it after filtering),
// alpha-tested, lit as the mesh is (mesh.frag: the same sun, ambient and haze) and written at the
// captured surface's depth, so that buildings and the ground cut the card where they cut the mesh.
layout(set = 0, binding = 3) uniform sampler2DArray impostor_albedo;  // sRGB
layout(set = 0, binding = 4) uniform sampler2DArray impostor_normal;  // UNORM: 0.5 + 0.5 n.xy, depth
layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_uv_layer;
layout(location = 2) flat in mat3 v_to_world;
layout(location = 5) flat in vec3 v_depth_axis;
layout(location = 0) out vec4 out_color;
void main() {
  if (any(greaterThan(abs(v_uv_layer.xy - 0.5), vec2(0.5)))) discard;  // beyond the capture
  vec4 a = textureLod(impostor_albedo, v_uv_layer, 0.0);
  if (a.a < 0.5) discard;
  vec4 nn = textureLod(impostor_normal, v_uv_layer, 0.0);
  vec3 e = nn.rgb / nn.a;
  vec2 nxy = e.xy * 2.0 - 1.0;
  vec3 n = normalize(v_to_world * vec3(nxy, sqrt(max(1.0 - dot(nxy, nxy), 0.0))));
  vec3 surface = v_world + v_depth_axis * (e.z * 2.0 - 1.0);
  vec4 clip = VIEW.view_proj * vec4(surface, 1.0);
  gl_FragDepth = clip.z / clip.w;
  out_color = vec4(shade_lambert(a.rgb / a.a, n, surface), 1.0);
}
