#version 450
// Volume pass as a full-screen fragment shader, blended premultiplied over the scene colour;
// one view, or both eyes at once with multiview (gl_ViewIndex picks the eye). At half resolution
// (vv.mode.x = 2) texel (i, j) marches the ray of full-resolution pixel (2i, 2j) into the
// offscreen volume image that volume_upsample.frag spreads over the target.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "volume_march.glsl"
layout(location = 0) in vec2 v_ndc;  // from the shared full-screen triangle (unused: gl_FragCoord is exact)
layout(location = 0) out vec4 out_color;
void main() { out_color = march_pixel(floor(gl_FragCoord.xy) * float(vv.mode.x) + 0.5, gl_ViewIndex); }
