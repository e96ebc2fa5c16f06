#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "lighting.glsl"
layout(set = 0, binding = 1) uniform sampler2D map_image;
layout(location = 0) in vec3 v_world;
layout(location = 1) in vec2 v_uv;
layout(location = 0) out vec4 out_color;
void main() {
  vec3 albedo = texture(map_image, v_uv).rgb;
  out_color = vec4(shade_lambert(albedo, vec3(0.0, 0.0, 1.0), v_world), 1.0);
}
