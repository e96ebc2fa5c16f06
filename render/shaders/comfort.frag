#version 450
// Premultiplied black: alpha = max(fade, vignette * smoothstep(inner, outer, r)), r the NDC
// distance from the view's centre with x scaled by the aspect (render/comfort_renderer.hpp).
#extension GL_EXT_multiview : require
layout(push_constant) uniform Comfort {
  vec4 centres;  // view 0 (xy), view 1 (zw), NDC
  vec4 shade;    // vignette, fade, aspect, 0
} c;
layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 out_color;
const float kInner = 0.45, kOuter = 1.1;
void main() {
  vec2 centre = gl_ViewIndex == 0 ? c.centres.xy : c.centres.zw;
  vec2 d = v_ndc - centre;
  d.x *= max(c.shade.z, 1e-3);
  float ring = smoothstep(kInner, kOuter, length(d) / max(c.shade.z, 1.0));
  float a = max(c.shade.y, c.shade.x * ring);
  out_color = vec4(0.0, 0.0, 0.0, a);
}
