// @brief Bake: checks, grid, ENU conversion, then scan kriging or per-AP interpolation (max over APs).
#include "assets/bake/bake.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "assets/bake/biharmonic.hpp"
#include "assets/bake/scan_bake.hpp"
#include "common/parallel_for.hpp"

namespace wifixr::assets {

std::optional<BakeMethod> parse_bake_method(std::string_view t) {
  if (t == "scan-kriging") return BakeMethod::kScanKriging;
  if (t == "bssid-kriging") return BakeMethod::kBssidKriging;
  if (t == "grid") return BakeMethod::kGrid;
  if (t == "exact") return BakeMethod::kExact;
  return std::nullopt;
}

LayerInfo layer_info_of(const Network& net, std::string method) {
  LayerInfo info;
  info.key = net.key;
  info.ssid = net.ssid;
  info.band = net.band;
  info.channel = net.channel;
  info.security = net.security;
  info.sample_count = net.sample_count;
  info.method = std::move(method);
  return info;
}

BakeArea area_around_samples(const std::vector<Sample>& samples, double margin_m) {
  double lat0 = 90, lat1 = -90, lon0 = 180, lon1 = -180;
  for (const auto& s : samples) {
    lat0 = std::min(lat0, s.lat_deg);
    lat1 = std::max(lat1, s.lat_deg);
    lon0 = std::min(lon0, s.lon_deg);
    lon1 = std::max(lon1, s.lon_deg);
  }
  BakeArea a;
  a.origin = {0.5 * (lat0 + lat1), 0.5 * (lon0 + lon1), 0.0};
  const EnuFrame f(a.origin);
  const auto sw = f.to_enu({lat0, lon0, 0.0}), ne = f.to_enu({lat1, lon1, 0.0});
  const auto nw = f.to_enu({lat1, lon0, 0.0}), se = f.to_enu({lat0, lon1, 0.0});
  a.min_x_m = std::min(sw.x, nw.x) - margin_m;
  a.max_x_m = std::max(ne.x, se.x) + margin_m;
  a.min_y_m = std::min(sw.y, se.y) - margin_m;
  a.max_y_m = std::max(ne.y, nw.y) + margin_m;
  return a;
}

std::vector<std::array<double, 2>> samples_to_enu(const std::vector<Sample>& samples, const EnuFrame& frame,
                                                  int threads) {
  std::vector<std::array<double, 2>> out(samples.size());
  parallel_for(samples.size(), threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const auto p = frame.to_enu({samples[i].lat_deg, samples[i].lon_deg, 0.0});
      out[i] = {p.x, p.y};
    }
  });
  return out;
}

double sample_grid(const GridSpec& g, const float* v, double x_m, double y_m) {
  const double fx = std::clamp((x_m - g.x0_m) / g.cell_m, 0.0, g.nx - 1.0);
  const double fy = std::clamp((y_m - g.y0_m) / g.cell_m, 0.0, g.ny - 1.0);
  const int i = std::min(static_cast<int>(fx), g.nx - 2), j = std::min(static_cast<int>(fy), g.ny - 2);
  const double tx = fx - i, ty = fy - j;
  return (1 - tx) * (1 - ty) * v[g.index(i, j)] + tx * (1 - ty) * v[g.index(i + 1, j)] +
         (1 - tx) * ty * v[g.index(i, j + 1)] + tx * ty * v[g.index(i + 1, j + 1)];
}

Result<BakedLayers> bake_layers(const std::vector<Sample>& samples, const NetworkSet& networks,
                                const BakeArea& area, const BakeOptions& opt,
                                std::vector<std::string>* notes) {
  auto note = [&](std::string s) {
    if (notes) notes->push_back(std::move(s));
  };
  if (!(opt.cell_m > 0.0) || !std::isfinite(opt.cell_m))
    return fail("bake", "cell size must be a positive number of metres");
  if (!(area.max_x_m > area.min_x_m) || !(area.max_y_m > area.min_y_m))
    return fail("bake", "bake area is empty");
  const double cells_est =
      (area.max_x_m - area.min_x_m) / opt.cell_m * (area.max_y_m - area.min_y_m) / opt.cell_m;
  if (cells_est > 64.0 * 1024 * 1024) {
    // %.3g, not a cast: 1e-9 m cells once printed a negative count (the cast overflowed).
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "grid of %.4g m cells would have %.3g cells (more than 64 Mi): use a larger --cell",
                  opt.cell_m, cells_est);
    return fail("bake", buf);
  }
  if (networks.networks.empty()) return fail("bake", "no networks to bake (all removed by the filters?)");

  BakedLayers out;
  out.origin = area.origin;
  out.grid = grid_covering(area.min_x_m, area.min_y_m, area.max_x_m, area.max_y_m, opt.cell_m);
  out.mask_distance_m = opt.mask_distance_m;
  out.clamp_min_dbm = opt.clamp_min_dbm;
  out.clamp_max_dbm = opt.clamp_max_dbm;
  set_geographic_bounds(out);
  const GridSpec& g = out.grid;
  const EnuFrame frame(area.origin);
  const auto enu = samples_to_enu(samples, frame, opt.threads);
  const double x1 = g.x_m(g.nx - 1), y1 = g.y_m(g.ny - 1);
  if (opt.method == BakeMethod::kScanKriging || opt.method == BakeMethod::kBssidKriging) {
    bake_scan_kriging(samples, enu, networks, opt, out, notes);
    if (out.layers.empty()) {
      return fail("bake", "no network could be baked (" + std::to_string(networks.networks.size()) +
                              " considered; see the notes above)");
    }
    return out;
  }
  auto inside = [&](std::uint32_t i) {
    return enu[i][0] >= g.x0_m && enu[i][0] <= x1 && enu[i][1] >= g.y0_m && enu[i][1] <= y1;
  };

  std::size_t done = 0;
  const std::size_t total = networks.networks.size();
  for (const Network& net : networks.networks) {
    std::size_t in_area = 0;
    for (const auto& ap : net.access_points) {
      for (std::uint32_t i : ap.samples) in_area += inside(i) ? 1 : 0;
    }
    if (net.sample_count < opt.min_samples || in_area < opt.min_samples) {
      note("skipped network '" + net.key + "': " + std::to_string(net.sample_count) + " sample(s), " +
           std::to_string(in_area) + " inside the area (needs at least " + std::to_string(opt.min_samples) +
           ")");
      if (opt.progress) opt.progress(++done, total);
      continue;
    }
    std::vector<float> best(g.count(), -std::numeric_limits<float>::infinity());
    std::vector<float> best_any(g.count(), -std::numeric_limits<float>::infinity());
    std::vector<float> nearest(g.count(), std::numeric_limits<float>::infinity());
    LayerInfo info = layer_info_of(net, opt.method == BakeMethod::kGrid
                                            ? "grid-thin-plate"
                                            : (opt.exact_linear_trend ? "exact-v4-trend" : "exact-v4"));
    info.smoothing_m2 = opt.smoothing_m2;
    bool failed = false;
    for (const auto& ap : net.access_points) {
      std::vector<ScatteredPoint> pts;
      pts.reserve(ap.samples.size());
      for (std::uint32_t i : ap.samples) {
        if (inside(i)) pts.push_back({enu[i][0], enu[i][1], samples[i].rssi_dbm});
      }
      if (pts.empty()) continue;
      std::vector<float> field;
      if (opt.method == BakeMethod::kExact) {
        if (pts.size() > opt.exact_max_samples) {
          note("skipped network '" + net.key + "': access point " + format_bssid(ap.bssid) + " has " +
               std::to_string(pts.size()) + " samples, more than the exact method's limit " +
               std::to_string(opt.exact_max_samples) + " (use --method grid)");
          failed = true;
          break;
        }
        auto s = BiharmonicSpline::fit(pts, opt.smoothing_m2, opt.exact_linear_trend);
        if (!s.ok()) {
          note("skipped network '" + net.key + "': " + s.error().message());
          failed = true;
          break;
        }
        field = s->evaluate_grid(g, opt.threads);
      } else {
        GridSolveOptions so;
        so.smoothing_m2 = opt.smoothing_m2;
        so.threads = opt.threads;
        auto r = solve_thin_plate_grid(pts, g, so);
        if (!r.ok()) {
          note("skipped network '" + net.key + "': " + r.error().message());
          failed = true;
          break;
        }
        field = std::move(r.value());
      }
      const auto dist = distance_to_nearest(pts, g);
      for (std::size_t c = 0; c < g.count(); ++c) {
        best_any[c] = std::max(best_any[c], field[c]);
        if (dist[c] <= opt.mask_distance_m) best[c] = std::max(best[c], field[c]);
        nearest[c] = std::min(nearest[c], dist[c]);
      }
      info.bssids.push_back(ap.bssid);
    }
    if (!failed && !info.bssids.empty()) {
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      const std::size_t base = out.values_dbm.size();
      out.values_dbm.resize(base + g.count());
      out.distance_m.resize(base + g.count());
      for (std::size_t c = 0; c < g.count(); ++c) {
        float v = std::isfinite(best[c]) ? best[c] : best_any[c];
        v = std::clamp(v, opt.clamp_min_dbm, opt.clamp_max_dbm);
        out.values_dbm[base + c] = v;
        out.distance_m[base + c] = nearest[c];
        if (nearest[c] <= opt.mask_distance_m) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
      info.min_dbm = std::isfinite(lo) ? lo : opt.clamp_min_dbm;
      info.max_dbm = std::isfinite(hi) ? hi : opt.clamp_min_dbm;
      out.layers.push_back(std::move(info));
    }
    if (opt.progress) opt.progress(++done, total);
  }
  if (out.layers.empty()) {
    return fail("bake",
                "no network could be baked (" + std::to_string(total) + " considered; see the notes above)");
  }
  return out;
}

}  // namespace wifixr::assets
