/// @brief The volume renderer's input: per-network signal grids (dBm) on one ENU grid, plus checks.
///
/// A node grid: value (i, j) of a network sits at ENU `origin_enu_m + (i, j) · cell_m`, i along
/// +x (east), j along +y (north), i < nx, j < ny, stored row-major (`values_dbm[j * nx + i]`).
/// Between nodes the field is bilinear; the covered rectangle is
/// `[origin, origin + ((nx − 1), (ny − 1)) · cell_m]`. The baked layers file (assets/bake) is
/// converted to this by render's adapter; tests build it from analytic fields.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "ptf/ptf_params.hpp"

namespace wifixr::ptf {

struct NetworkLayer {
  std::string name;               ///< SSID (or SSID/channel) as shown to the planner
  std::int32_t channel = 0;       ///< WiFi channel, 0 when unknown
  glm::vec3 color{1.0f};          ///< linear RGB
  std::vector<float> values_dbm;  ///< nx · ny, row-major, every value finite
  std::vector<float> confidence;  ///< empty (all 1) or nx · ny values in [0, 1]
};

struct WifiLayers {
  glm::vec2 origin_enu_m{0.0f};  ///< ENU x, y of node (0, 0)
  float cell_m = 1.0f;           ///< node spacing, metres
  std::uint32_t nx = 0;
  std::uint32_t ny = 0;
  std::vector<NetworkLayer> networks;

  [[nodiscard]] glm::vec2 max_enu_m() const {
    return origin_enu_m + glm::vec2(float(nx > 0 ? nx - 1 : 0), float(ny > 0 ? ny - 1 : 0)) * cell_m;
  }
  /// Bilinear F_i at ENU (x, y), clamped to the grid edge (as the GPU sampler does).
  [[nodiscard]] float sample(std::size_t network, glm::vec2 p_enu_m) const;
  [[nodiscard]] float sample_confidence(std::size_t network, glm::vec2 p_enu_m) const;
};

/// Checks the grid itself: nx, ny ≥ 2, cell > 0, 1..kMaxNetworks networks, sizes match, every
/// value finite (a NaN never becomes a silent zero), confidence in [0, 1].
Status validate_layers(const WifiLayers& layers);

/// Checks that the grid covers the ENU rectangle [min, max] (e.g. the scene's map), within
/// `slack_m`. The message names both rectangles.
Status check_covers(const WifiLayers& layers, glm::vec2 min_enu_m, glm::vec2 max_enu_m, float slack_m = 1.0f);

/// Checks PTF settings against the data: step > 0 and not so small a ray would take more than
/// ~200k samples, refinement in (0, step], box top above bottom, k > 0, width > 0, no more
/// networks than kMaxNetworks, enabled networks exist, and the iso value inside the range the
/// enabled networks' fields take within the box. Messages name the setting and the allowed range.
Status validate_params(const PtfParams& params, const WifiLayers& layers);

/// Fills params.networks (colour, channel, enabled) and network_count from the layers.
void bind_networks(PtfParams& params, const WifiLayers& layers);

}  // namespace wifixr::ptf
