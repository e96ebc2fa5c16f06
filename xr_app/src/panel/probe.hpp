// @brief The probe: where the pointer's ray meets the ground or a roof, and the signal there.
//
// Frames: ENU metres (+z up); the ground is the plane z = params.ground_z_m, buildings are the
// assets::HeightField's roofs. Values are the layers' ground values F_i(x, y) in dBm (bilinear,
// as the volume renderer samples them), for every network the PTF currently shows.
#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

#include "assets/geo/enu_frame.hpp"
#include "assets/scene/height_field.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"

namespace wifixr::app {

/// First point where the ray (origin, unit direction, ENU) meets the ground plane at `ground_z_m`
/// or a building (roof or wall: the height field holds roof heights, ENU z), within `max_distance_m`;
/// found by 0.25 m steps then bisection (better than 1 cm). Nothing when it never comes down.
std::optional<glm::vec3> ray_hit_ground(glm::vec3 origin_enu_m, glm::vec3 direction,
                                        const assets::HeightField& buildings, float ground_z_m = 0.0f,
                                        float max_distance_m = 400.0f);

struct ProbeNetwork {
  int index = -1;    ///< into the layers / params.networks
  float dbm = 0.0f;  ///< F_i at the probe point
  std::int32_t channel = 0;
};

struct ProbeReading {
  glm::vec3 point_enu_m{0.0f};
  double lat_deg = 0.0, lon_deg = 0.0;
  bool on_roof = false;     ///< the ray met a building rather than the ground
  bool inside_grid = true;  ///< the point lies inside the layers' rectangle (outside: edge values)
  std::array<ProbeNetwork, ptf::kMaxNetworks> networks{};
  int count = 0;       ///< networks shown (enabled) at this point, in layer order
  int strongest = -1;  ///< position in `networks` of the highest dBm; −1 when none is shown
};

/// The reading at `point_enu_m` (networks shown by `params`, names from `layers`).
ProbeReading probe_at(glm::vec3 point_enu_m, const ptf::WifiLayers& layers, const ptf::PtfParams& params,
                      const assets::EnuFrame& frame, bool on_roof = false);

}  // namespace wifixr::app
