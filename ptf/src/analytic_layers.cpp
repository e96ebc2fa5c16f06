// @brief Analytic layers: log-distance fields of a few access points per network.
#include "ptf/analytic_layers.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <limits>

namespace wifixr::ptf {

WifiLayers make_analytic_layers(const std::vector<AnalyticNetwork>& networks, glm::vec2 lo, glm::vec2 hi,
                                float cell_m) {
  WifiLayers l;
  l.origin_enu_m = lo;
  l.cell_m = cell_m;
  l.nx = std::uint32_t(std::lround((hi.x - lo.x) / cell_m)) + 1;
  l.ny = std::uint32_t(std::lround((hi.y - lo.y) / cell_m)) + 1;
  for (const auto& n : networks) {
    NetworkLayer layer;
    layer.name = n.name;
    layer.channel = n.channel;
    layer.color = n.color;
    layer.values_dbm.resize(std::size_t(l.nx) * l.ny);
    for (std::uint32_t j = 0; j < l.ny; ++j)
      for (std::uint32_t i = 0; i < l.nx; ++i) {
        const glm::vec2 p = lo + glm::vec2(float(i), float(j)) * cell_m;
        float best = -std::numeric_limits<float>::infinity();
        for (const auto& ap : n.aps) {
          const float d = std::max(glm::length(p - ap.pos_enu_m), 1.0f);
          best = std::max(best, ap.p1m_dbm - 10.0f * ap.exponent * std::log10(d));
        }
        layer.values_dbm[std::size_t(j) * l.nx + i] = best;
      }
    l.networks.push_back(std::move(layer));
  }
  return l;
}

WifiLayers default_campus_networks() {
  const int channels[5] = {1, 4, 6, 9, 11};
  const glm::vec3 colors[5] = {{0.95f, 0.35f, 0.1f},
                               {0.2f, 0.8f, 0.25f},
                               {0.15f, 0.45f, 0.95f},
                               {0.9f, 0.8f, 0.1f},
                               {0.75f, 0.25f, 0.9f}};
  std::uint32_t state = 12345u;
  const auto next = [&] {  // deterministic LCG in [0, 1)
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  std::vector<AnalyticNetwork> nets;
  for (int n = 0; n < 5; ++n) {
    AnalyticNetwork net;
    net.name = "campus-ch" + std::to_string(channels[n]);
    net.channel = channels[n];
    net.color = colors[n];
    for (int a = 0; a < 7; ++a)
      net.aps.push_back(
          {{-420.0f + 840.0f * next(), -420.0f + 840.0f * next()}, -22.0f - 6.0f * next(), 2.6f});
    nets.push_back(net);
  }
  return make_analytic_layers(nets, {-500.0f, -500.0f}, {500.0f, 500.0f}, 4.0f);
}

PtfParams default_params(const WifiLayers& layers) {
  PtfParams p;
  bind_networks(p, layers);
  set_default_channel_colors(p);
  p.iso_dbm = -78.0f;
  p.falloff_db_per_m = 0.8f;
  p.box_top_m = 80.0f;
  const float az = glm::radians(135.0f), el = glm::radians(45.0f);
  p.light_dir_enu = glm::vec4(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el), 0.35f);
  return p;
}

}  // namespace wifixr::ptf
