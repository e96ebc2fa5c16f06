#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
layout(location = 0) in vec3 in_pos;     // model: base at origin, unit height and crown
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_color;
layout(location = 3) in vec4 inst_base_height;  // xyz: base (ENU m), w: height (m)
layout(location = 4) in vec2 inst_crown_yaw;    // x: crown diameter (m), y: yaw (rad, CCW about +z)
layout(location = 5) in uint inst_view_mask;    // bit i: drawn in view i (near trees; far ones are cards)
layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec3 v_color;
void main() {
  if (((inst_view_mask >> gl_ViewIndex) & 1u) == 0u) {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);  // every vertex the same point: nothing drawn
    return;
  }
  float c = cos(inst_crown_yaw.y), s = sin(inst_crown_yaw.y);
  vec3 scale = vec3(inst_crown_yaw.x, inst_crown_yaw.x, inst_base_height.w);
  vec3 p = in_pos * scale;
  p = vec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
  vec3 n = in_normal / scale;  // inverse-transpose of the non-uniform scale
  n = normalize(vec3(c * n.x - s * n.y, s * n.x + c * n.y, n.z));
  v_world = p + inst_base_height.xyz;
  v_normal = n;
  v_color = in_color;
  gl_Position = VIEW.view_proj * vec4(v_world, 1.0);
}
