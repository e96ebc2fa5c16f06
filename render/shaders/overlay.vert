#version 450
// One overlay quad: corner + s*right + t*down, two triangles, no vertex buffer. The eye's
// matrix is view_proj[gl_ViewIndex] (0 in a single-view pass, 0/1 in a multiview pass).
#extension GL_EXT_multiview : require
layout(set = 0, binding = 0, std140) uniform OverlayViews { mat4 view_proj[2]; } views;  // ENU -> clip
layout(push_constant) uniform Quad {
  vec4 corner;  // xyz: ENU corner; w: colour r
  vec4 right;   // xyz: edge; w: colour g
  vec4 down;    // xyz: edge; w: colour b
  vec4 uv;      // atlas rect (u0, v0, u1, v1); u0 < 0: solid colour, (-1, alpha, disc, 0)
} q;
layout(location = 0) out vec2 v_uv;
layout(location = 1) out vec2 v_st;
const vec2 kCorners[6] = vec2[](vec2(0, 0), vec2(0, 1), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(1, 0));
void main() {
  vec2 st = kCorners[gl_VertexIndex];
  v_uv = mix(q.uv.xy, q.uv.zw, st);
  v_st = st;
  gl_Position = views.view_proj[gl_ViewIndex] * vec4(q.corner.xyz + st.x * q.right.xyz + st.y * q.down.xyz, 1.0);
}
