#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
layout(location = 0) in vec3 in_pos;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_color;
layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec3 v_color;
void main() {
  v_world = in_pos;
  v_normal = in_normal;
  v_color = in_color;
  gl_Position = VIEW.view_proj * vec4(in_pos, 1.0);
}
