#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
layout(set = 0, binding = 2) uniform samplerCube sky_cube;
layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 out_color;

void main() {
  // Reversed Z: depth 1 is the near plane; any point on the ray gives its direction.
  vec4 p = VIEW.inv_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(p.xyz / p.w - VIEW.eye_enu.xyz);
  if (frame.params.x > 0.5) {
    out_color = vec4(texture(sky_cube, dir).rgb, 1.0);
    return;
  }
  float up = dir.z;
  vec3 sky = mix(frame.sky_horizon.rgb, frame.sky_zenith.rgb, pow(clamp(up, 0.0, 1.0), 0.5));
  vec3 below = mix(frame.sky_horizon.rgb, frame.ground_color.rgb, clamp(-up * 4.0, 0.0, 1.0));
  vec3 color = up >= 0.0 ? sky : below;
  float cos_sun = dot(dir, frame.sun_dir.xyz);
  color += frame.sun_color.rgb * (smoothstep(0.9994, 0.9997, cos_sun) * 8.0 + pow(max(cos_sun, 0.0), 64.0) * 0.25);
  out_color = vec4(color, 1.0);
}
