#version 450
// Volume pass as a full-screen fragment shader, blended premultiplied over the scene colour;
// one view, or both eyes at once with multiview (gl_ViewIndex picks the eye). At half resolution
// (vv.mode.x = 2) texel (i, j) marches the ray of full-resolution pixel (2i, 2j) into the
// offscreen volume image that volume_upsample.glsl spreads over the target. With MARKED_LIST the
// fragments are entries of the marked pixels' list (volume_marked.vert) and each stores its
// pixel's march into that image.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "volume_march.glsl"
#define MARKED_SET 0
#define MARKED_BINDING 8
#include "volume_marked.glsl"
layout(constant_id = 2) const bool MARKED_LIST = false;
layout(set = 0, binding = 6, rgba16f) uniform writeonly image2DArray marked_out;
layout(location = 0) in vec2 v_ndc;  // from the shared full-screen triangle (unused: gl_FragCoord is exact)
layout(location = 0) out vec4 out_color;
void main() {
  if (MARKED_LIST) {
    uint i = marked_area_index(ivec2(gl_FragCoord.xy));
    if (i >= min(marked.count, marked.capacity)) return;
    ivec3 p = marked_pixel(marked.pixel[i]);
    imageStore(marked_out, p, march_pixel(vec2(p.xy) + 0.5, p.z));
    return;
  }
  out_color = march_pixel(floor(gl_FragCoord.xy) * float(vv.mode.x) + 0.5, gl_ViewIndex);
}
