/// @brief The signal-strength colour scale of the report's "Strongest signal" map, shared with the
/// in-VR height slice (render/slice_renderer.hpp uploads rssi_ramp_texels as a texture): one
/// function, so a slice and a report map of the same field show the same colours.
///
/// dBm in [kRssiScaleLoDbm, kRssiScaleHiDbm] maps linearly onto scale_colour's t in [0, 1]
/// (dark blue → yellow), clamped outside. The coverage threshold (Requirements::covered_dbm, the
/// dead-zone limit) is the mark on the map's colour bar and the contour the slice draws.
#pragma once

#include <cstdint>
#include <vector>

#include "assets/analysis/map_plot.hpp"

namespace wifixr::assets {

inline constexpr double kRssiScaleLoDbm = -100.0;
inline constexpr double kRssiScaleHiDbm = -30.0;

/// scale_colour's t for `dbm` (unclamped: scale_colour clamps).
inline double rssi_scale_t(double dbm) {
  return (dbm - kRssiScaleLoDbm) / (kRssiScaleHiDbm - kRssiScaleLoDbm);
}

/// The report's colour for an RSSI of `dbm` (sRGB).
inline Rgba rssi_colour(double dbm, std::uint8_t alpha = 255) {
  return scale_colour(rssi_scale_t(dbm), alpha);
}

/// Texels of the scale for a GPU lookup: kRssiRampTexels sRGB bytes, texel i = scale_colour(i / 256).
/// scale_colour is piecewise linear with its stops at t = k / 4, which fall on texels 64 k, so a
/// linearly filtered lookup at u = (t · 256 + 0.5) / 257 reproduces it (to 8-bit rounding).
inline constexpr int kRssiRampTexels = 257;
inline std::vector<std::uint8_t> rssi_ramp_texels() {
  std::vector<std::uint8_t> out;
  out.reserve(4 * kRssiRampTexels);
  for (int i = 0; i < kRssiRampTexels; ++i) {
    const Rgba c = scale_colour(double(i) / double(kRssiRampTexels - 1));
    out.insert(out.end(), c.begin(), c.end());
  }
  return out;
}

}  // namespace wifixr::assets
