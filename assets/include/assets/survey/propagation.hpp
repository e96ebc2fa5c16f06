/// @brief Deterministic radio propagation over a campus: log-distance path loss plus wall and
/// indoor attenuation along the 2D ray through building footprints. The survey simulator adds
/// shadowing and fading on top of it; the planner's what-if predictions (analysis/) use it as is.
///
///   RSSI = P_tx − FSPL(1 m, f) − 10·n·log10(d / 1 m) − L_wall·(walls crossed) − L_in·(metres inside)
///
/// d is the 3D AP–receiver distance in metres (at least 1 m), FSPL(1 m, f) = 20·log10(f/MHz) − 27.55
/// dB, walls are footprint-edge crossings of the AP→receiver segment in the ENU plane, and the
/// indoor length is the part of that segment inside footprints. All positions ENU metres.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace wifixr::assets {

/// One building footprint: a simple polygon (either winding) in ENU metres, and its height.
struct CampusFootprint {
  std::vector<glm::dvec2> ring_m;
  double height_m = 10.0;
};

struct PropagationParams {
  double path_loss_exponent = 2.5;  ///< n
  double wall_loss_2g4_db = 5.0;    ///< per wall at 2.4 GHz
  double wall_loss_5g_db = 8.0;     ///< per wall at 5 and 6 GHz
  double indoor_loss_db_per_m = 0.15;
  double receiver_height_m = 1.2;  ///< ENU z of the receiver
};

/// A transmitter as the model sees it.
struct Transmitter {
  glm::dvec3 position_m{0.0};  ///< ENU
  double tx_power_dbm = 20.0;  ///< effective radiated power
  int frequency_mhz = 2437;
};

/// Walls of a campus with per-footprint bounding boxes for fast rejection. Keeps a copy of the
/// footprints; thread-safe for concurrent const calls.
class PropagationModel {
 public:
  PropagationModel(std::vector<CampusFootprint> buildings, PropagationParams params);
  [[nodiscard]] const PropagationParams& params() const { return params_; }
  [[nodiscard]] const std::vector<CampusFootprint>& buildings() const { return buildings_; }
  /// Noise-free RSSI (dBm) of `tx` at ENU (x, y) at the receiver height.
  [[nodiscard]] double rssi_dbm(const Transmitter& tx, double x_m, double y_m) const;
  /// Walls crossed and metres inside footprints along the 2D segment p→q.
  void walls_between(glm::dvec2 p, glm::dvec2 q, int& walls, double& inside_m) const;
  /// True when p lies inside some footprint.
  [[nodiscard]] bool indoors(glm::dvec2 p) const;

 private:
  struct Box {
    glm::dvec2 lo, hi;
  };
  std::vector<CampusFootprint> buildings_;
  std::vector<Box> boxes_;
  PropagationParams params_;
};

/// Even–odd point-in-polygon test.
bool inside_polygon(const std::vector<glm::dvec2>& ring, glm::dvec2 p);

}  // namespace wifixr::assets
