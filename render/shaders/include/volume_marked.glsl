// @brief The marked pixels' list of the half-resolution path (VolumeRenderer::record_half_resolution).
// The refinement mask appends every pixel it cannot interpolate; the march then draws the list as
// a compact area, MARKED_AREA_WIDTH pixels wide and 4 tall per strip (one instance per strip),
// entry i at pixel i % 16 of the i / 16-th 4x4 block: lavapipe shades whole 4x4 blocks, so marked
// pixels scattered along edges no longer pay for their unmarked neighbours.
// Define MARKED_SET and MARKED_BINDING before including.
#ifndef VOLUME_MARKED_GLSL
#define VOLUME_MARKED_GLSL
const uint MARKED_AREA_WIDTH = 1024u;                       // VolumeRenderer kMarkedAreaWidth
const uint MARKED_PER_STRIP = MARKED_AREA_WIDTH * 4u;
layout(set = MARKED_SET, binding = MARKED_BINDING, std430) buffer MarkedPixels {
  uint draw[4];   // VkDrawIndirectCommand: 6 vertices, one instance per strip begun
  uint count;     // entries appended (may exceed capacity: those past it are dropped)
  uint capacity;  // entries the buffer holds
  uint pad[2];
  uint pixel[];   // x | y << 15 | view << 30 (pixel coordinates of the render area)
} marked;

// An entry: pixel p (of the render area) of view `view`, and back.
uint marked_entry(ivec2 p, int view) { return uint(p.x) | (uint(p.y) << 15u) | (uint(view) << 30u); }
ivec3 marked_pixel(uint e) { return ivec3(e & 0x7fffu, (e >> 15u) & 0x7fffu, e >> 30u); }

// The list entry drawn at pixel p of the area (entry i at pixel i % 16 of the i / 16-th block).
uint marked_area_index(ivec2 p) {
  uint per_row = MARKED_AREA_WIDTH / 4u;
  uint block = (uint(p.y) >> 2u) * per_row + (uint(p.x) >> 2u);
  return block * 16u + (uint(p.y) & 3u) * 4u + (uint(p.x) & 3u);
}
#endif
