#version 450
// Textured quads: the atlas holds premultiplied sRGB-encoded ImGui colours; decode to linear
// (the target is sRGB). Solid quads: the push-constant colour at alpha uv.y (premultiplied),
// cut to the inscribed ellipse when uv.z > 0.5.
layout(push_constant) uniform Quad {
  vec4 corner;
  vec4 right;
  vec4 down;
  vec4 uv;
} q;
layout(set = 0, binding = 1) uniform sampler2D atlas;
layout(location = 0) in vec2 v_uv;
layout(location = 1) in vec2 v_st;
layout(location = 0) out vec4 out_color;
vec3 srgb_to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}
void main() {
  vec3 tint = vec3(q.corner.w, q.right.w, q.down.w);
  if (q.uv.x < 0.0) {
    if (q.uv.z > 0.5 && length(v_st * 2.0 - 1.0) > 1.0) discard;
    out_color = vec4(tint * q.uv.y, q.uv.y);
    return;
  }
  vec4 t = texture(atlas, v_uv);
  vec3 straight = t.a > 0.0 ? t.rgb / t.a : vec3(0.0);
  out_color = vec4(srgb_to_linear(straight) * tint * t.a, t.a);
}
