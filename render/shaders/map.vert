#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
layout(location = 0) in vec3 in_pos;
layout(location = 1) in vec2 in_uv;
layout(location = 0) out vec3 v_world;
layout(location = 1) out vec2 v_uv;
void main() {
  v_world = in_pos;
  v_uv = in_uv;
  gl_Position = VIEW.view_proj * vec4(in_pos, 1.0);
}
