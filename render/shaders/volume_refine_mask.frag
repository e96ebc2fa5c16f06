#version 450
// Half-resolution volume, step 2: the full-resolution volume image, interpolated
// (volume_upsample.glsl) where it can be, else 0 with the pixel appended to the marked pixels'
// list (volume_marked.glsl), which the march then draws at full resolution into the same image.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "volume_upsample.glsl"
#define MARKED_SET 0
#define MARKED_BINDING 2
#include "volume_marked.glsl"
layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 out_color;
void main() {
  bool refine;
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c = upsample_volume(p, gl_ViewIndex, refine);
  out_color = refine ? vec4(0.0) : c;
  if (refine) {
    uint i = atomicAdd(marked.count, 1u);
    if (i < marked.capacity) {
      marked.pixel[i] = marked_entry(p, gl_ViewIndex);
      if (i % MARKED_PER_STRIP == 0u) atomicAdd(marked.draw[1], 1u);
    }
  }
}
