#version 450
// Half-resolution volume, last step: blends (premultiplied "over") the full-resolution volume
// over the scene: the refined march where the mask pass marked the pixel, else the upsampled
// half-resolution image.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "volume_upsample.glsl"
layout(set = 0, binding = 2) uniform sampler2DArray refined_volume;  // full resolution, marked pixels
layout(set = 0, binding = 3) uniform sampler2DArray refine_interval;  // x = 0 where marked
layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 out_color;
void main() {
  ivec3 p = ivec3(gl_FragCoord.xy, gl_ViewIndex);
  bool refine;
  if (texelFetch(refine_interval, p, 0).x == 0.0)
    out_color = texelFetch(refined_volume, p, 0);
  else
    out_color = upsample_volume(p.xy, p.z, refine);
}
