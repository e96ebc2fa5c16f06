#version 450
// The height slice's quad over the layers' grid rectangle at the slice height (ENU), two
// triangles, no vertex buffer; the eye's matrix is view_proj[gl_ViewIndex].
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "slice.glsl"
layout(location = 0) out vec2 v_xy;  // ENU m
const vec2 kCorners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));
void main() {
  vec2 xy = mix(sv.grid.xy, sv.area.xy, kCorners[gl_VertexIndex]);
  v_xy = xy;
  gl_Position = sv.view_proj[gl_ViewIndex] * vec4(xy, sv.grid.w, 1.0);
}
