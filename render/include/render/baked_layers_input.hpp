/// @brief Adapter from the bake's baked layers file (assets/bake/layers.hpp) to the volume renderer's input.
///
/// Same ENU grid (node (i, j) at (x0 + i·cell, y0 + j·cell), row-major from the south edge), so
/// values are copied as they are. Confidence comes from the distance layer: 1 within the file's
/// `mask_distance_m` of data, falling linearly to 0 at twice that distance (all 1 when the file
/// gives no mask distance, e.g. a ground truth). Colours: a fixed palette by channel.
#pragma once

#include <string>
#include <vector>

#include "assets/bake/layers.hpp"
#include "common/result.hpp"
#include "ptf/wifi_layers.hpp"

namespace wifixr::render {

/// Converts `baked`. `select`: layer keys or 0-based indices to keep, in that order (empty: all).
/// Fails, naming the file (`where`) and the reason, when a selected layer does not exist or when
/// more than ptf::kMaxNetworks would be drawn (the message lists the keys to choose from).
Result<ptf::WifiLayers> layers_from_bake(const assets::BakedLayers& baked,
                                         const std::vector<std::string>& select, const std::string& where);

}  // namespace wifixr::render
