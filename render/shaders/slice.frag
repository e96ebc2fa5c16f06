#version 450
// The height slice: per fragment the volume's field at the slice height (F_i - k h) of the
// strongest shown network (or the chosen one), masked as the volume masks, through the report's
// dBm ramp (a texture holding sRGB bytes), premultiplied at the slice's opacity.
#extension GL_GOOGLE_include_directive : require
#define PTF_SET 0
#define PTF_BINDING 1
#include "ptf.glsl"
#include "slice.glsl"
layout(set = 0, binding = 2) uniform sampler2DArray field_tex;  // linear: values, then confidence
layout(set = 0, binding = 3) uniform sampler2D ramp;
layout(location = 0) in vec2 v_xy;
layout(location = 0) out vec4 out_color;

vec3 srgb_to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
  vec2 uv = ((v_xy - sv.grid.xy) / sv.grid.z + 0.5) / vec2(sv.info.xy);
  float drop = ptf.falloff_db_per_m * sv.area.z;
  bool polygon_out = ptf_mask_mode() == PTF_MASK_POLYGON && !ptf_inside_polygon(v_xy);
  float best = -1e30;
  bool best_grey = false;
  for (int l = 0; l < sv.info.z; ++l) {
    vec4 f = texture(field_tex, vec3(uv, float(l)));
    vec4 c = ptf_mask_mode() == PTF_MASK_CONFIDENCE ? texture(field_tex, vec3(uv, float(sv.info.z + l))) : vec4(1.0);
    for (int k = 0; k < 4; ++k) {
      int i = 4 * l + k;
      if (sv.info.w >= 0 ? i != sv.info.w : !ptf_network_shown(i)) continue;
      bool visible = !polygon_out && c[k] >= (ptf_mask_mode() == PTF_MASK_CONFIDENCE ? ptf.mask_confidence_min : 0.0);
      if (!visible && ptf.mask_action == PTF_MASK_HIDE) continue;
      float v = f[k] - drop;
      if (v > best) {
        best = v;
        best_grey = !visible;
      }
    }
  }
  float v = max(best, sv.scale.x - 10.0);
  float line = fwidth(v);  // before any discard: derivatives need the whole quad
  if (best < -1e29) discard;
  float t = clamp((v - sv.scale.x) / (sv.scale.y - sv.scale.x), 0.0, 1.0);
  vec3 color = srgb_to_linear(texture(ramp, vec2((t * 256.0 + 0.5) / 257.0, 0.5)).rgb);
  float a = sv.area.w;
  if (abs(v - sv.scale.z) < 0.75 * line) color = vec3(0.02);  // NaN contour: never true
  if (best_grey) {
    color = vec3(dot(color, vec3(0.299, 0.587, 0.114)) * 0.6);
    a *= 0.5;
  }
  out_color = vec4(color * a, a);
}
