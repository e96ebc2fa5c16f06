/// @brief Floats in text files as a person would write them: the shortest decimal that reads
/// back as the same float (0.7, not 0.699999988079071), losing nothing.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace wifixr {

/// The double of the shortest decimal (6 to 9 significant digits) that parses back to exactly `v`;
/// JSON writers print that double in its shortest form. Non-finite values come back unchanged.
inline double shortest_decimal(float v) {
  if (!std::isfinite(v)) return double(v);
  char text[32];
  for (int digits = 6; digits < 9; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, double(v));
    const double d = std::strtod(text, nullptr);
    if (float(d) == v) return d;
  }
  std::snprintf(text, sizeof text, "%.9g", double(v));  // 9 digits always round-trip a float
  return std::strtod(text, nullptr);
}

}  // namespace wifixr
