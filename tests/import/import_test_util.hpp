// @brief Helpers for the import tests: scratch folders and GeoJSON/OSM text built from ENU metres.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "test_files.hpp"

namespace wifixr::test {

/// An empty folder under the test output's import/, named after the running test.
inline std::filesystem::path scratch_dir() {
  return scratch_dir("import");
}

/// The test campus origin (College Park, MD).
inline const assets::GeoPoint kOrigin{38.9869, -76.9426, 0.0};

/// A GeoJSON ring "[[lon, lat], ...]" (closed) from ENU metres around kOrigin.
inline std::string ring_json(const std::vector<glm::dvec2>& enu) {
  const assets::EnuFrame frame(kOrigin);
  std::string s = "[";
  for (std::size_t i = 0; i <= enu.size(); ++i) {
    const auto g = frame.to_geo({enu[i % enu.size()].x, enu[i % enu.size()].y, 0.0});
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s[%.10f, %.10f]", i ? ", " : "", g.lon_deg, g.lat_deg);
    s += buf;
  }
  return s + "]";
}

inline std::vector<glm::dvec2> square_enu(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

}  // namespace wifixr::test
