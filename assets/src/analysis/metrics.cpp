// @brief Coverage, dead zones, co-channel overlap, strongest network and confidence on the grid.
#include "assets/analysis/metrics.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "assets/bake/grid.hpp"
#include "common/parallel_for.hpp"

namespace wifixr::assets {

namespace {

// Largest 4-connected component of cells with `pick(index)` true; returns its cell count.
template <typename Pick>
std::size_t largest_component(const GridSpec& g, Pick pick) {
  std::vector<std::uint8_t> seen(g.count(), 0);
  std::vector<std::size_t> stack;
  std::size_t best = 0;
  for (std::size_t start = 0; start < g.count(); ++start) {
    if (seen[start] || !pick(start)) continue;
    std::size_t size = 0;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      ++size;
      const int i = static_cast<int>(c % static_cast<std::size_t>(g.nx)),
                j = static_cast<int>(c / static_cast<std::size_t>(g.nx));
      const int ni[4] = {i - 1, i + 1, i, i}, nj[4] = {j, j, j - 1, j + 1};
      for (int k = 0; k < 4; ++k) {
        if (ni[k] < 0 || nj[k] < 0 || ni[k] >= g.nx || nj[k] >= g.ny) continue;
        const std::size_t n = g.index(ni[k], nj[k]);
        if (!seen[n] && pick(n)) {
          seen[n] = 1;
          stack.push_back(n);
        }
      }
    }
    best = std::max(best, size);
  }
  return best;
}

}  // namespace

bool channels_contend(Band a, int ca, Band b, int cb) {
  if (a != b) return false;
  if (a == Band::k2g4) return std::abs(ca - cb) < 5;
  return ca == cb;
}

Result<RegionMask> region_mask(const BakedLayers& layers, const Requirements& req,
                               const PropagationModel& walls) {
  const GridSpec& g = layers.grid;
  RegionMask m;
  m.inside.assign(g.count(), 1);
  std::vector<glm::dvec2> poly;
  if (req.region == RegionKind::kPolygon) {
    const EnuFrame frame(layers.origin);
    for (const auto& p : req.polygon_lat_lon_deg) {
      const auto e = frame.to_enu({p.x, p.y, layers.origin.height_m});
      poly.push_back({e.x, e.y});
    }
  }
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const glm::dvec2 p{g.x_m(i), g.y_m(j)};
      bool in = true;
      switch (req.region) {
        case RegionKind::kAll:
          break;
        case RegionKind::kIndoors:
          in = walls.indoors(p);
          break;
        case RegionKind::kOutdoors:
          in = !walls.indoors(p);
          break;
        case RegionKind::kPolygon:
          in = inside_polygon(poly, p);
          break;
      }
      m.inside[g.index(i, j)] = in ? 1 : 0;
      m.cells += in ? 1 : 0;
    }
  }
  if (m.cells == 0) {
    if (req.region == RegionKind::kPolygon)
      return fail("requirements: region.polygon",
                  "covers no cell of the campus grid (the polygon lies outside the campus)");
    return fail("requirements: region",
                req.region == RegionKind::kIndoors
                    ? "no grid cell lies indoors (the scene has no building footprints)"
                    : "the region holds no grid cell");
  }
  return m;
}

Metrics compute_metrics(const BakedLayers& L, const Requirements& req, const RegionMask& region,
                        int threads) {
  const GridSpec& g = L.grid;
  const std::size_t n = g.count(), nl = L.layers.size();
  Metrics m;
  m.cell_area_m2 = g.cell_m * g.cell_m;
  m.region_area_m2 = static_cast<double>(region.cells) * m.cell_area_m2;
  m.strongest.assign(n, -1);
  m.best_dbm.assign(n, L.clamp_min_dbm);
  m.dead.assign(n, 0);
  m.overlap.assign(n, 0);
  m.trusted.assign(n, 0);
  m.covered_count.assign(n, 0);

  // Channels present, and for each the layers that contend with it.
  std::map<std::pair<int, int>, ChannelMetrics> channels;
  for (const auto& li : L.layers) {
    auto& c = channels[{static_cast<int>(li.band), li.channel}];
    c.band = li.band;
    c.channel = li.channel;
    c.networks.push_back(li.key);
  }
  std::vector<ChannelMetrics> ch;
  for (auto& [k, c] : channels) ch.push_back(std::move(c));
  std::vector<std::vector<std::size_t>> contenders(ch.size());
  std::vector<std::vector<std::uint8_t>> on_channel(ch.size(), std::vector<std::uint8_t>(nl, 0));
  for (std::size_t c = 0; c < ch.size(); ++c) {
    for (std::size_t l = 0; l < nl; ++l) {
      if (channels_contend(ch[c].band, ch[c].channel, L.layers[l].band, L.layers[l].channel)) {
        contenders[c].push_back(l);
        on_channel[c][l] = L.layers[l].channel == ch[c].channel ? 1 : 0;
      }
    }
  }
  const float covered = static_cast<float>(req.covered_dbm());
  const float audible = static_cast<float>(req.contention_dbm);
  const float trust = static_cast<float>(req.max_confidence_distance_m);
  struct ChannelCount {
    std::size_t overlap = 0, over = 0;
    int worst = 0;
  };
  std::vector<std::vector<ChannelCount>> per_thread(static_cast<std::size_t>(std::max(1, threads)),
                                                    std::vector<ChannelCount>(ch.size()));
  std::vector<std::size_t> dead_cells(per_thread.size(), 0), untrusted(per_thread.size(), 0),
      dead_untrusted(per_thread.size(), 0);
  std::vector<std::vector<std::uint32_t>> cov(per_thread.size(), std::vector<std::uint32_t>(nl, 0));
  std::atomic<int> next_slot{0};
  parallel_for(static_cast<std::size_t>(g.ny), std::max(1, threads), [&](std::size_t j0, std::size_t j1) {
    const std::size_t slot = static_cast<std::size_t>(next_slot++) % per_thread.size();
    for (std::size_t c = j0 * static_cast<std::size_t>(g.nx); c < j1 * static_cast<std::size_t>(g.nx); ++c) {
      if (!region.inside[c]) continue;
      float best = -1e30f;
      int best_l = -1, covering = 0;
      bool trusted = nl == 0;
      for (std::size_t l = 0; l < nl; ++l) {
        const float v = L.values_dbm[l * n + c];
        if (v > best) best = v, best_l = static_cast<int>(l);
        if (v >= covered) {
          ++covering;
          ++cov[slot][l];
        }
        if (L.distance_m.empty() || L.distance_m[l * n + c] <= trust) trusted = true;
      }
      m.strongest[c] = static_cast<std::int16_t>(best_l);
      if (best_l >= 0) m.best_dbm[c] = best;
      m.covered_count[c] = static_cast<std::uint8_t>(std::min(covering, 255));
      m.trusted[c] = trusted ? 1 : 0;
      if (!trusted) ++untrusted[slot];
      if (covering == 0) {
        m.dead[c] = 1;
        ++dead_cells[slot];
        if (!trusted) ++dead_untrusted[slot];
      }
      int cell_worst = 0;
      for (std::size_t k = 0; k < ch.size(); ++k) {
        int count = 0;
        bool own = false;
        for (std::size_t l : contenders[k]) {
          if (L.values_dbm[l * n + c] >= audible) {
            ++count;
            own = own || on_channel[k][l];
          }
        }
        if (!own || count < 2) continue;
        ChannelCount& cc = per_thread[slot][k];
        ++cc.overlap;
        if (count > req.max_aps_per_channel) ++cc.over;
        cc.worst = std::max(cc.worst, count);
        cell_worst = std::max(cell_worst, count);
      }
      m.overlap[c] = static_cast<std::uint8_t>(std::min(cell_worst, 255));
    }
  });
  const double a = m.cell_area_m2;
  std::size_t dead_total = 0, untrusted_total = 0, dead_untrusted_total = 0;
  for (std::size_t s = 0; s < per_thread.size(); ++s) {
    dead_total += dead_cells[s];
    untrusted_total += untrusted[s];
    dead_untrusted_total += dead_untrusted[s];
    for (std::size_t k = 0; k < ch.size(); ++k) {
      ch[k].overlap_area_m2 += static_cast<double>(per_thread[s][k].overlap) * a;
      ch[k].over_target_area_m2 += static_cast<double>(per_thread[s][k].over) * a;
      ch[k].worst_count = std::max(ch[k].worst_count, per_thread[s][k].worst);
    }
  }
  m.dead_zone_area_m2 = static_cast<double>(dead_total) * a;
  m.dead_zone_share =
      region.cells ? static_cast<double>(dead_total) / static_cast<double>(region.cells) : 0.0;
  m.untrusted_area_m2 = static_cast<double>(untrusted_total) * a;
  m.dead_zone_untrusted_area_m2 = static_cast<double>(dead_untrusted_total) * a;
  m.largest_dead_zone_area_m2 =
      static_cast<double>(largest_component(g, [&](std::size_t c) { return m.dead[c] != 0; })) * a;
  for (std::size_t l = 0; l < nl; ++l) {
    NetworkMetrics nm;
    const LayerInfo& li = L.layers[l];
    nm.key = li.key;
    nm.ssid = li.ssid;
    nm.band = li.band;
    nm.channel = li.channel;
    std::size_t cells = 0;
    for (const auto& c : cov) cells += c[l];
    nm.covered_area_m2 = static_cast<double>(cells) * a;
    nm.covered_share = region.cells ? static_cast<double>(cells) / static_cast<double>(region.cells) : 0.0;
    const float* v = L.values(l);
    nm.largest_hole_area_m2 = static_cast<double>(largest_component(
                                  g, [&](std::size_t c) { return region.inside[c] && v[c] < covered; })) *
                              a;
    m.networks.push_back(std::move(nm));
  }
  m.channels = std::move(ch);
  return m;
}

nlohmann::ordered_json metrics_json_object(const Metrics& m) {
  nlohmann::ordered_json j;
  j["cell_area_m2"] = m.cell_area_m2;
  j["region_area_m2"] = m.region_area_m2;
  j["dead_zones"] = {{"area_m2", m.dead_zone_area_m2},
                     {"share", m.dead_zone_share},
                     {"largest_area_m2", m.largest_dead_zone_area_m2},
                     {"untrusted_area_m2", m.dead_zone_untrusted_area_m2}};
  j["untrusted_area_m2"] = m.untrusted_area_m2;
  auto nets = nlohmann::ordered_json::array();
  for (const auto& n : m.networks) {
    nets.push_back({{"key", n.key},
                    {"ssid", n.ssid},
                    {"band", std::string(band_name(n.band))},
                    {"channel", n.channel},
                    {"covered_area_m2", n.covered_area_m2},
                    {"covered_share", n.covered_share},
                    {"largest_hole_area_m2", n.largest_hole_area_m2}});
  }
  j["networks"] = nets;
  auto chans = nlohmann::ordered_json::array();
  for (const auto& c : m.channels) {
    chans.push_back({{"band", std::string(band_name(c.band))},
                     {"channel", c.channel},
                     {"networks", c.networks},
                     {"overlap_area_m2", c.overlap_area_m2},
                     {"worst_count", c.worst_count},
                     {"over_target_area_m2", c.over_target_area_m2}});
  }
  j["channels"] = chans;
  return j;
}

std::string metrics_json(const Metrics& m) {
  return metrics_json_object(m).dump(2);
}

std::string metrics_csv(const Metrics& m) {
  std::string out = "scope,name,metric,value,unit\n";
  auto row = [&](const std::string& scope, std::string name, const char* metric, double v, const char* unit) {
    if (name.find_first_of(",\"\n") != std::string::npos) {
      std::string q = "\"";
      for (char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      name = q + "\"";
    }
    char num[64];
    std::snprintf(num, sizeof num, "%.6g", v);
    out += scope + "," + name + "," + metric + "," + num + "," + unit + "\n";
  };
  row("campus", "region", "area", m.region_area_m2, "m2");
  row("campus", "dead_zones", "area", m.dead_zone_area_m2, "m2");
  row("campus", "dead_zones", "share", m.dead_zone_share, "1");
  row("campus", "dead_zones", "largest_area", m.largest_dead_zone_area_m2, "m2");
  row("campus", "dead_zones", "untrusted_area", m.dead_zone_untrusted_area_m2, "m2");
  row("campus", "confidence", "untrusted_area", m.untrusted_area_m2, "m2");
  for (const auto& n : m.networks) {
    row("network", n.key, "covered_area", n.covered_area_m2, "m2");
    row("network", n.key, "covered_share", n.covered_share, "1");
    row("network", n.key, "largest_hole_area", n.largest_hole_area_m2, "m2");
  }
  for (const auto& c : m.channels) {
    const std::string name = std::string(band_name(c.band)) + " ch" + std::to_string(c.channel);
    row("channel", name, "overlap_area", c.overlap_area_m2, "m2");
    row("channel", name, "worst_count", c.worst_count, "1");
    row("channel", name, "over_target_area", c.over_target_area_m2, "m2");
  }
  return out;
}

}  // namespace wifixr::assets
