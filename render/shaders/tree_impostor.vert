#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "tree_impostor.glsl"
layout(push_constant) uniform ImpostorParams {
  vec4 centre_radius;  // xyz: bounding cylinder's centre, w: its radius (model units)
  vec4 levels;         // x: capture count, y: elevation of capture 0 (rad), z: step (rad), w: half-height
} impostor;
// A distant tree as one card (two triangles, no vertex buffer) facing this view's eye, textured
// with the capture nearest to the eye's elevation in the instance's unscaled model frame.
layout(location = 3) in vec4 inst_base_height;  // xyz: base (ENU m), w: height (m)
layout(location = 4) in vec2 inst_crown_yaw;    // x: crown diameter (m), y: yaw (rad, CCW about +z)
layout(location = 5) in uint inst_view_mask;    // bit i: drawn in view i
layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_uv_layer;
layout(location = 2) flat out mat3 v_to_world;  // capture-frame normal -> ENU (unnormalized)
layout(location = 5) flat out vec3 v_depth_axis;  // ENU m from the card to the surface per unit of depth
const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
void main() {
  if (((inst_view_mask >> gl_ViewIndex) & 1u) == 0u) {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);  // every corner the same point: nothing drawn
    return;
  }
  float c = cos(inst_crown_yaw.y), s = sin(inst_crown_yaw.y);
  mat3 rot = mat3(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0);
  vec3 scale = vec3(inst_crown_yaw.x, inst_crown_yaw.x, inst_base_height.w);
  vec3 centre = impostor.centre_radius.xyz;
  vec3 centre_world = inst_base_height.xyz + rot * (centre * scale);
  vec3 f = normalize((transpose(rot) * (VIEW.eye_enu.xyz - centre_world)) / scale);
  vec3 right, up;
  impostor_basis(f, right, up);
  float level = clamp(round((asin(clamp(f.z, -1.0, 1.0)) - impostor.levels.y) / impostor.levels.z), 0.0,
                      impostor.levels.x - 1.0);
  // The card covers the bounds seen from this eye; the capture those seen from its elevation.
  float el = impostor.levels.y + level * impostor.levels.z;
  vec2 card = impostor_extent(f, impostor.centre_radius.w, impostor.levels.w);
  vec2 captured = impostor_extent(vec3(cos(el), 0.0, sin(el)), impostor.centre_radius.w, impostor.levels.w);
  vec2 k = kCorners[gl_VertexIndex] * card;
  vec3 p = centre + k.x * right + k.y * up;
  v_world = inst_base_height.xyz + rot * (p * scale);
  v_uv_layer = vec3(0.5 + 0.5 * k.x / captured.x, 0.5 - 0.5 * k.y / captured.y, level);
  v_to_world = rot * mat3(right / scale, up / scale, f / scale);
  v_depth_axis = rot * (f * scale) * length(vec2(impostor.centre_radius.w, impostor.levels.w));
  gl_Position = VIEW.view_proj * vec4(v_world, 1.0);
}
