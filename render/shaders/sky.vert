#version 450
// Full-screen quad (two triangles inside the viewport, 6 vertices, no vertex buffer); the
// fragment shader reconstructs the view ray. A quad rather than one oversized triangle: no
// vertex leaves the clip volume, so no driver clips it (lavapipe's clipper loses the view of
// clipped primitives under multiview, see docs/STEREO.md).
layout(location = 0) out vec2 v_ndc;
const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
void main() {
  v_ndc = kCorners[gl_VertexIndex];
  gl_Position = vec4(v_ndc, 0.0, 1.0);
}
