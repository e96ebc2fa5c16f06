/// @brief Synthetic WiFi layers from analytic fields (log-distance path loss): tests, benchmarks, demos.
///
/// Stand-ins for baked survey layers where none exist (no survey yet, or a test that needs a
/// field whose answer is known). ENU metres, dBm.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"

namespace wifixr::ptf {

/// One access point: ENU position (m), transmit level at 1 m (dBm), path-loss exponent.
struct AccessPoint {
  glm::vec2 pos_enu_m{0.0f};
  float p1m_dbm = -25.0f;
  float exponent = 2.5f;
};

/// A network is the strongest of its access points at each node (design.md's decision).
struct AnalyticNetwork {
  std::string name;
  std::int32_t channel = 0;
  glm::vec3 color{1.0f};
  std::vector<AccessPoint> aps;
};

/// Layers on [min, max] (ENU m) with node spacing `cell_m`; F = max over APs of
/// p1m − 10 · n · log10(max(d, 1 m)).
ptf::WifiLayers make_analytic_layers(const std::vector<AnalyticNetwork>& networks, glm::vec2 min_enu_m,
                                     glm::vec2 max_enu_m, float cell_m);

/// Five 2.4 GHz networks (channels 1, 4, 6, 9, 11), seven APs each, placed deterministically
/// over the default 1 km campus (grid [−500, 500]² m, 4 m cells).
ptf::WifiLayers default_campus_networks();

/// Default PTF settings for the goldens and benchmark (iso −78 dBm, width 1 dB, k 0.8 dB/m,
/// box 0–80 m), networks bound from `layers`, sun from the south-east at 45°.
ptf::PtfParams default_params(const ptf::WifiLayers& layers);

}  // namespace wifixr::ptf
