#version 450
// One pipeline for both captures (a push constant, not a specialization constant: one compile at
// start-up). Writes the capture's albedo (mode 0), or (mode 1) its normal's right and up components and its
// depth, into an sRGB target: (0.5 + 0.5 n.x, 0.5 + 0.5 n.y, depth), the depth as in
// tree_capture.vert (0.5 at the capture's centre plane, 1 nearest). Written pre-decoded, so the
// stored bytes are round(255 * value): the cards sample them from a UNORM texture.
layout(push_constant) uniform Capture {
  layout(offset = 32) int mode;  // after tree_capture.vert's two vec4s
} capture;
layout(location = 0) in vec3 v_normal;
layout(location = 1) in vec3 v_color;
layout(location = 0) out vec4 out_color;
vec3 srgb_to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}
void main() {
  if (capture.mode == 0) {
    out_color = vec4(v_color, 1.0);
    return;
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  out_color = vec4(srgb_to_linear(vec3(0.5 + 0.5 * n.xy, gl_FragCoord.z)), 1.0);
}
