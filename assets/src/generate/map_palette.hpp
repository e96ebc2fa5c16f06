// @brief Private: the map colours shared by the generated campus map and the imported footprint
// map, so both read alike (sRGB 8-bit; roofs are shaded from a linear colour by height).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace wifixr::assets::campus {

struct Rgb {
  std::uint8_t r, g, b;
};

inline constexpr Rgb kMapLawn{106, 148, 76};
inline constexpr Rgb kMapBuildingOutline{52, 52, 54};

/// Linear [0, 1] → sRGB-encoded byte.
inline std::uint8_t to_srgb8(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return std::uint8_t(std::lround(s * 255.0f));
}

/// Roof brightness on the map for a roof `height_m` tall: taller roofs read lighter.
inline float roof_map_shade(double height_m) {
  return 1.1f + 0.4f * float(height_m / 40.0);
}

}  // namespace wifixr::assets::campus
