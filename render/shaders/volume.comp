#version 450
// Volume pass as a compute shader (8x8 pixels per workgroup, z = view) into a premultiplied
// RGBA16F array image, composited by volume_composite.frag; kept to compare with the fragment
// pass on lavapipe.
#extension GL_GOOGLE_include_directive : require
#include "volume_march.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 6, rgba16f) uniform writeonly image2DArray volume_out;
void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(vv.extent.x) || pixel.y >= int(vv.extent.y)) return;
  int view = int(gl_GlobalInvocationID.z);
  imageStore(volume_out, ivec3(pixel, view), march_pixel(vec2(pixel) + 0.5, view));
}
