#version 450
// Band shells' pre-pass: per pixel, the first entry into any shell box (MIN blend of x) and the
// last exit (MIN blend of y = -t), ray parameters in metres from the view's eye, padded outwards;
// a box around the eye starts the ray at the near plane (x = 0). Every covered pixel gets depth 1,
// so the shading pass's depth test skips the pixels no shell covers.
#extension GL_GOOGLE_include_directive : require
#include "volume_march.glsl"
layout(push_constant) uniform ShellPush { int view; } shell_push;
layout(location = 0) in vec3 v_pos;
layout(location = 1) flat in float v_inside;
layout(location = 0) out vec2 out_t;

void main() {
  float t = length(v_pos - vv.eyes[shell_push.view].eye_enu.xyz);
  float pad = 1e-3 * t + 0.02;
  if (gl_FrontFacing)
    out_t = vec2(t - pad, 1e30);
  else
    out_t = vec2(v_inside > 0.5 ? 0.0 : 1e30, -(t + pad));
  gl_FragDepth = 1.0;
}
