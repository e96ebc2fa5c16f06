// @brief Private to the map figures: one pixel blended over an RGBA8 image.
#pragma once

#include <cstddef>
#include <cstdint>

#include "assets/analysis/map_plot.hpp"

namespace wifixr::assets::analysis_detail {

/// Blends `c` over pixel (x, y) with its alpha scaled by `coverage` (0–255, e.g. a glyph's
/// antialiased coverage); outside the image nothing happens. The pixel becomes opaque.
inline void blend(Rgba8Image& im, int x, int y, Rgba c, int coverage = 255) {
  if (x < 0 || y < 0 || x >= static_cast<int>(im.width) || y >= static_cast<int>(im.height)) return;
  const int a = c[3] * coverage / 255;
  if (a == 0) return;
  std::uint8_t* p = &im.pixels[(static_cast<std::size_t>(y) * im.width + static_cast<std::size_t>(x)) * 4];
  for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((c[k] * a + p[k] * (255 - a) + 127) / 255);
  p[3] = 255;
}

}  // namespace wifixr::assets::analysis_detail
