#version 450
// The marked pixels' list area (volume_marked.glsl): instance s covers strip s, rows 4s .. 4s + 3,
// of an area vv.extent.zw pixels in size (the viewport); the draw's instance count is the strips
// the refinement mask began.
#extension GL_GOOGLE_include_directive : require
#include "volume_march.glsl"
layout(location = 0) out vec2 v_ndc;
const vec2 kCorners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));
void main() {
  vec2 c = kCorners[gl_VertexIndex];
  float y = (float(gl_InstanceIndex) + c.y) * 4.0;
  v_ndc = vec2(c.x * 2.0 - 1.0, y / vv.extent.w * 2.0 - 1.0);
  gl_Position = vec4(v_ndc, 0.0, 1.0);
}
