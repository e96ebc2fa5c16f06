/// @brief Image comparison figures for volume tests and benchmarks.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace wifixr::test {

/// PSNR (dB) between two RGBA8 images over RGB; +inf when identical.
inline double psnr_rgb(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double se = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      const double d = double(a[i + c]) - double(b[i + c]);
      se += d * d;
      ++n;
    }
  if (se == 0.0 || n == 0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / (se / double(n)));
}

}  // namespace wifixr::test
