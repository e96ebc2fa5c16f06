// @brief The Review tab's tape measure: two points on surfaces (where the pointer met the ground
// or a roof), their distance and height difference, and how far the first lies from the nearest
// estimated access point. Pure logic, no Vulkan (unit-tested directly).
//
// Frames and units: ENU metres of the scene (+x east, +y north, +z up).
#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>

namespace wifixr::app {

/// An access point the measure can refer to (PlannerSession's markers, estimated or virtual).
struct MeasureAp {
  glm::vec3 position_enu_m{0.0f};  ///< antenna position (z: ENU height)
  std::string label;               ///< BSSID or "virtual SSID"
};

struct TapeReading {
  float distance_m = 0.0f;           ///< |B − A|, straight (3D)
  float horizontal_m = 0.0f;         ///< the same on the ground plane (east/north only)
  float height_difference_m = 0.0f;  ///< B.z − A.z (positive: B is higher)
  /// 3D distance from A to the nearest AP; nullopt when there is no estimate (no planner, not
  /// fitted yet, or a scene without survey samples and no virtual AP).
  std::optional<float> nearest_ap_m;
  std::string nearest_ap_label;  ///< that AP's label ("" without one)
};

/// The reading of A → B against `aps` (may be empty: no estimate).
TapeReading tape_reading(glm::vec3 a_enu_m, glm::vec3 b_enu_m, std::span<const MeasureAp> aps);

/// "12.34 m (height +0.50 m); nearest AP 3.2 m from A (02:a1:...)" or "...; nearest AP: no
/// estimate" — the tab's readout and the walkthrough's log line.
std::string tape_text(const TapeReading& r);

/// The measure's clicks: the first sets A, the second B, a third starts a new measure (A again,
/// B cleared).
class TapeMeasure {
 public:
  void click(glm::vec3 point_enu_m);
  void clear() { a_.reset(), b_.reset(); }
  [[nodiscard]] const std::optional<glm::vec3>& a() const { return a_; }
  [[nodiscard]] const std::optional<glm::vec3>& b() const { return b_; }
  [[nodiscard]] bool complete() const { return a_ && b_; }

 private:
  std::optional<glm::vec3> a_, b_;
};

}  // namespace wifixr::app
