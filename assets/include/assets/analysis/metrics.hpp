/// @brief Planner metrics over baked layers: coverage per network, dead zones, co-channel
/// overlap, the strongest network and confidence, on the layers' ENU grid (bake/grid.hpp).
///
/// A grid node stands for a square cell of side grid.cell_m, so areas are cell counts × cell_m².
/// Only cells in the region (requirements.hpp) count. A cell is *covered* by a network when its
/// RSSI ≥ Requirements::covered_dbm(); a *dead zone* cell is covered by no network; a network is
/// *audible* in a cell when its RSSI ≥ contention_dbm. Two networks *contend* when they share a
/// channel, or both are 2.4 GHz with channels less than 5 apart (20 MHz channels overlap unless
/// 25 MHz apart: 1, 6, 11 are clear of each other); 5/6 GHz networks contend on the same channel.
/// A cell is *untrusted* when every layer's distance to the nearest sample exceeds
/// max_confidence_distance_m (analytic or predicted layers carry distance 0: trusted).
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "assets/analysis/requirements.hpp"
#include "assets/bake/layers.hpp"
#include "assets/survey/propagation.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// Which grid cells the metrics consider (1) or ignore (0), row-major like the layers.
struct RegionMask {
  std::vector<std::uint8_t> inside;
  std::size_t cells = 0;  ///< how many are inside
};

/// Builds the mask for `requirements.region` over `layers.grid`. Indoors/outdoors use the
/// footprints of `walls`; a polygon is converted to the layers' ENU frame. Fails when a polygon
/// covers no grid cell ("outside the campus") or the region is empty.
Result<RegionMask> region_mask(const BakedLayers& layers, const Requirements& requirements,
                               const PropagationModel& walls);

/// True when two networks' channels contend (see the file comment).
bool channels_contend(Band band_a, int channel_a, Band band_b, int channel_b);

struct NetworkMetrics {
  std::string key, ssid;
  Band band = Band::kUnknown;
  int channel = 0;
  double covered_area_m2 = 0.0;
  double covered_share = 0.0;         ///< of the region's area, in [0, 1]
  double largest_hole_area_m2 = 0.0;  ///< largest 4-connected uncovered patch in the region
};

struct ChannelMetrics {
  Band band = Band::kUnknown;
  int channel = 0;
  std::vector<std::string> networks;  ///< networks on this very channel
  double overlap_area_m2 = 0.0;       ///< cells with ≥ 2 contending audible networks, one on this channel
  int worst_count = 0;                ///< most contending audible networks in one cell
  double over_target_area_m2 = 0.0;   ///< cells where that count exceeds max_aps_per_channel
};

struct Metrics {
  double cell_area_m2 = 0.0;
  double region_area_m2 = 0.0;
  std::vector<NetworkMetrics> networks;  ///< in layer order
  double dead_zone_area_m2 = 0.0;
  double dead_zone_share = 0.0;
  double largest_dead_zone_area_m2 = 0.0;
  std::vector<ChannelMetrics> channels;  ///< sorted by band, channel
  double untrusted_area_m2 = 0.0;
  double dead_zone_untrusted_area_m2 = 0.0;  ///< dead-zone cells that are also untrusted (flagged)

  // Per-cell maps (row-major over the grid, like the layers):
  std::vector<std::int16_t> strongest;  ///< index of the strongest layer; −1 outside region or no layers
  std::vector<float> best_dbm;          ///< the strongest layer's RSSI (clamp_min outside region)
  std::vector<std::uint8_t> dead;       ///< 1: region cell covered by no network
  std::vector<std::uint8_t> overlap;    ///< most contending audible networks in the cell (0 when < 2)
  std::vector<std::uint8_t> trusted;    ///< 1: some layer has a sample within the confidence distance
  std::vector<std::uint8_t> covered_count;  ///< networks covering the cell
};

/// Computes every metric. `threads` ≥ 1 splits the rows.
Metrics compute_metrics(const BakedLayers& layers, const Requirements& requirements, const RegionMask& region,
                        int threads = 2);

/// Metrics as JSON (areas m², shares 0..1) and as CSV (one row per metric: scope,name,metric,value,unit).
/// metrics_json_object() is the same document as a JSON value (for callers that embed it);
/// metrics_json() is its text, indented by 2.
nlohmann::ordered_json metrics_json_object(const Metrics& m);
std::string metrics_json(const Metrics& m);
std::string metrics_csv(const Metrics& m);

}  // namespace wifixr::assets
