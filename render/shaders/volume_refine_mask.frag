#version 450
// Half-resolution volume, step 2: the full-resolution volume image, interpolated
// (volume_upsample.glsl) where it can be, else 0 with coverage depth 1, so the march drawn next at
// full resolution over the same image runs there and only there.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "volume_upsample.glsl"
layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 out_color;
void main() {
  bool refine;
  vec4 c = upsample_volume(ivec2(gl_FragCoord.xy), gl_ViewIndex, refine);
  out_color = refine ? vec4(0.0) : c;
  gl_FragDepth = refine ? 1.0 : 0.0;
}
