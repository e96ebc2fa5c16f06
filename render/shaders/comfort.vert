#version 450
// Two triangles exactly covering the target (no clipped primitive: lavapipe mis-renders those in
// multiview passes); v_ndc is the pixel's NDC position (x right, y down).
layout(location = 0) out vec2 v_ndc;
const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(1, -1));
void main() {
  v_ndc = kCorners[gl_VertexIndex];
  gl_Position = vec4(v_ndc, 0.0, 1.0);
}
