#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
// Gradient, sun disc and glow (or the cubemap) along the interpolated view ray. No pow(): on
// lavapipe each costs a log2 and an exp2 polynomial per pixel, most of this pass's time.
// Whether the scene names a cubemap: a specialization constant, so the gradient's pipeline has no
// texture path (lavapipe runs both sides of a branch it cannot prove uniform: ~40% of this pass).
layout(constant_id = 0) const bool kCubemap = false;
layout(set = 0, binding = 2) uniform samplerCube sky_cube;
layout(location = 0) in vec3 v_ray;
layout(location = 0) out vec4 out_color;

void main() {
  vec3 dir = normalize(v_ray);
  if (kCubemap) {
    out_color = vec4(texture(sky_cube, dir).rgb, 1.0);
    return;
  }
  float up = dir.z;
  vec3 sky = mix(frame.sky_horizon.rgb, frame.sky_zenith.rgb, sqrt(clamp(up, 0.0, 1.0)));
  vec3 below = mix(frame.sky_horizon.rgb, frame.ground_color.rgb, clamp(-up * 4.0, 0.0, 1.0));
  vec3 color = up >= 0.0 ? sky : below;
  float cos_sun = dot(dir, frame.sun_dir.xyz);
  float g = max(cos_sun, 0.0);
  g *= g, g *= g, g *= g, g *= g, g *= g, g *= g;  // cos^64
  color += frame.sun_color.rgb * (smoothstep(0.9994, 0.9997, cos_sun) * 8.0 + g * 0.25);
  out_color = vec4(color, 1.0);
}
