// @brief Tape measure: distances from two surface points.
#include "review/tape_measure.hpp"

#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace wifixr::app {

TapeReading tape_reading(glm::vec3 a, glm::vec3 b, std::span<const MeasureAp> aps) {
  TapeReading r;
  r.distance_m = glm::length(b - a);
  r.horizontal_m = glm::length(glm::vec2(b) - glm::vec2(a));
  r.height_difference_m = b.z - a.z;
  for (const MeasureAp& ap : aps) {
    const float d = glm::length(ap.position_enu_m - a);
    if (!r.nearest_ap_m || d < *r.nearest_ap_m) {
      r.nearest_ap_m = d;
      r.nearest_ap_label = ap.label;
    }
  }
  return r;
}

std::string tape_text(const TapeReading& r) {
  char text[200];
  std::snprintf(text, sizeof text, "%.2f m (height %+.2f m, on the ground %.2f m); ", r.distance_m,
                r.height_difference_m, r.horizontal_m);
  std::string out = text;
  if (r.nearest_ap_m) {
    std::snprintf(text, sizeof text, "nearest AP %.1f m from A (%s)", *r.nearest_ap_m,
                  r.nearest_ap_label.c_str());
    out += text;
  } else {
    out += "nearest AP: no estimate";
  }
  return out;
}

void TapeMeasure::click(glm::vec3 p) {
  if (!a_ || b_) {
    a_ = p;
    b_.reset();
  } else {
    b_ = p;
  }
}

}  // namespace wifixr::app
