// @brief BakedLayers → ptf::WifiLayers (copy values, confidence from distance, palette by channel).
#include "render/baked_layers_input.hpp"

#include <algorithm>

#include "common/parse.hpp"

namespace wifixr::render {
namespace {

glm::vec3 channel_color(int channel, std::size_t index) {
  static const glm::vec3 palette[] = {{0.95f, 0.35f, 0.1f}, {0.2f, 0.8f, 0.25f},  {0.15f, 0.45f, 0.95f},
                                      {0.9f, 0.8f, 0.1f},   {0.75f, 0.25f, 0.9f}, {0.1f, 0.8f, 0.8f},
                                      {0.95f, 0.5f, 0.7f},  {0.6f, 0.6f, 0.6f}};
  const std::size_t k = channel > 0 ? std::size_t(channel) : index;
  return palette[k % std::size(palette)];
}

}  // namespace

Result<ptf::WifiLayers> layers_from_bake(const assets::BakedLayers& baked,
                                         const std::vector<std::string>& select, const std::string& where) {
  std::vector<std::size_t> chosen;
  if (select.empty()) {
    for (std::size_t i = 0; i < baked.layers.size(); ++i) chosen.push_back(i);
  } else {
    for (const auto& s : select) {
      std::size_t found = baked.layers.size();
      for (std::size_t i = 0; i < baked.layers.size(); ++i)
        if (baked.layers[i].key == s) found = i;
      if (found == baked.layers.size()) {
        const auto index = parse_number<std::size_t>(s, {}, {.trim = false, .plus = false});
        if (index && *index < baked.layers.size()) found = *index;
      }
      if (found == baked.layers.size()) return fail(where, "no network '" + s + "' in the layers file");
      chosen.push_back(found);
    }
  }
  if (chosen.size() > std::size_t(ptf::kMaxNetworks)) {
    std::string keys;
    for (std::size_t i = 0; i < baked.layers.size(); ++i) keys += (i ? ", " : "") + baked.layers[i].key;
    return fail(where, std::to_string(chosen.size()) + " networks, but at most " +
                           std::to_string(ptf::kMaxNetworks) +
                           " can be drawn at once; choose some of: " + keys);
  }
  ptf::WifiLayers out;
  out.origin_enu_m = {float(baked.grid.x0_m), float(baked.grid.y0_m)};
  out.cell_m = float(baked.grid.cell_m);
  out.nx = std::uint32_t(std::max(baked.grid.nx, 0));
  out.ny = std::uint32_t(std::max(baked.grid.ny, 0));
  const std::size_t n = baked.layer_size();
  const float mask = float(baked.mask_distance_m);
  for (std::size_t idx : chosen) {
    const auto& info = baked.layers[idx];
    ptf::NetworkLayer layer;
    layer.name = info.key;
    layer.channel = info.channel;
    layer.color = channel_color(info.channel, idx);
    layer.values_dbm.assign(baked.values(idx), baked.values(idx) + n);
    if (mask > 0.0f && baked.distance_m.size() >= (idx + 1) * n) {
      layer.confidence.resize(n);
      const float* d = baked.distances(idx);
      for (std::size_t k = 0; k < n; ++k) layer.confidence[k] = std::clamp(2.0f - d[k] / mask, 0.0f, 1.0f);
    }
    out.networks.push_back(std::move(layer));
  }
  if (auto s = ptf::validate_layers(out); !s.ok()) return fail(where, s.error().reason);
  return out;
}

}  // namespace wifixr::render
