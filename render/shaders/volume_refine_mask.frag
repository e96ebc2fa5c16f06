#version 450
// Half-resolution volume, step 2: marks the full-resolution pixels the upsampling cannot
// interpolate (volume_upsample.glsl). A marked pixel gets the whole ray as its shell interval and
// coverage depth 1, so the shells march, drawn next at full resolution, runs there and only there.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "volume_upsample.glsl"
layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec2 out_interval;
void main() {
  bool refine;
  upsample_volume(ivec2(gl_FragCoord.xy), gl_ViewIndex, refine);
  if (!refine) discard;
  out_interval = vec2(0.0, -1e30);
  gl_FragDepth = 1.0;
}
