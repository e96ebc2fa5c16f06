// @brief The half-resolution volume spread over the full-resolution render area.
// Texel (i, j) of `low_volume` holds the premultiplied march of full-resolution pixel (2i, 2j)
// (volume.frag with vv.mode.x = 2), so even pixels copy their texel and the others lie midway
// between two or four. VolumeRenderer's half-resolution path (MarchMode::kShellsHalf):
// volume_refine_mask.frag writes the full-resolution image where this can interpolate and marks
// the other pixels, the march fills those at full resolution, and volume_composite.frag blends
// the image over the scene.
#ifndef VOLUME_UPSAMPLE_GLSL
#define VOLUME_UPSAMPLE_GLSL
layout(set = 0, binding = 0) uniform sampler2DArray low_volume;   // premultiplied RGBA, layer = view
layout(set = 0, binding = 1) uniform sampler2DArray scene_depth;  // reversed-Z, full resolution
layout(push_constant) uniform Upsample {
  ivec2 extent;       // the render area (full-resolution pixels)
  float max_step;     // largest difference between the texels interpolated (any channel, 0..1)
  float max_depth_m;  // largest difference of scene depth (m) counted as the same surface
  float near_m;       // the views' near plane (reversed Z: depth d is near_m / d metres away)
} up;

// Whether reversed-Z depths d and reference lie within max_depth_m of each other (both 0: sky).
bool same_surface(float d, float reference) {
  if (d == 0.0 || reference == 0.0) return d == reference;
  return abs(up.near_m / d - up.near_m / reference) <= up.max_depth_m;
}

// The volume at full-resolution pixel p of `view`, interpolated from the texels whose rays stop
// where p's does: all of them where p's depth is their mean (reversed-Z depth is affine in screen
// space on a plane, so this holds across a tilted ground), else those within max_depth_m of p's.
// Rays that stop a metre apart integrate different lengths of a band near the ground. `refine`
// is set, and nothing returned, where no texel shares p's surface, where the texels differ by
// more than max_step (an edge of the volume itself), and at the right and bottom edges that have
// no texel beyond them.
vec4 upsample_volume(ivec2 p, int view, out bool refine) {
  refine = false;
  ivec2 lo = p >> 1, odd = p & 1;
  if (odd == ivec2(0)) return texelFetch(low_volume, ivec3(lo, view), 0);
  if (any(greaterThanEqual(lo + odd, (up.extent + 1) >> 1))) {
    refine = true;
    return vec4(0.0);
  }
  float own = texelFetch(scene_depth, ivec3(p, view), 0).r;
  float depth[4];
  float mean = 0.0;
  int taps = 0;
  for (int k = 0; k < 4; ++k) {
    ivec2 o = ivec2(k & 1, k >> 1);
    depth[k] = 0.0;
    if (any(greaterThan(o, odd))) continue;
    depth[k] = texelFetch(scene_depth, ivec3(2 * (lo + o), view), 0).r;
    mean += depth[k];
    ++taps;
  }
  bool one_surface = same_surface(mean / float(taps), own);
  vec4 sum = vec4(0.0), lowest = vec4(1e30), highest = vec4(-1e30);
  float used = 0.0;
  for (int k = 0; k < 4; ++k) {
    ivec2 o = ivec2(k & 1, k >> 1);
    if (any(greaterThan(o, odd)) || !(one_surface || same_surface(depth[k], own))) continue;
    vec4 c = texelFetch(low_volume, ivec3(lo + o, view), 0);
    sum += c;
    used += 1.0;
    lowest = min(lowest, c);
    highest = max(highest, c);
  }
  if (used == 0.0 || any(greaterThan(highest - lowest, vec4(up.max_step)))) {
    refine = true;
    return vec4(0.0);
  }
  return sum / used;
}
#endif
