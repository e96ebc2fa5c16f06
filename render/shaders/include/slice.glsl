// @brief The height slice's uniforms; mirrors SliceUniforms in render/src/slice_renderer.cpp (std140).
#ifndef SLICE_GLSL
#define SLICE_GLSL
layout(set = 0, binding = 0, std140) uniform SliceView {
  mat4 view_proj[2];  // ENU m -> clip, per view of the pass
  vec4 grid;          // xy: ENU of node (0, 0), z: cell (m), w: the slice's ENU z
  vec4 area;          // xy: ENU of the last node, z: height above ground (m), w: opacity
  vec4 scale;         // x, y: dBm at the ramp's ends, z: contour dBm (NaN: none)
  ivec4 info;         // x, y: nodes; z: packed value layers; w: network (-1: strongest shown)
} sv;
#endif
