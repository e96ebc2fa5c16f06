// @brief Scan-kriging bake: scans → offset-corrected detections → covariance fit → per-network
// field with censored non-detections → grid values and equivalent distances.
#include "assets/bake/scan_bake.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_set>

#include "common/parallel_for.hpp"

namespace wifixr::assets {

double estimate_detection_rate(const ScanModel& m) {
  // Neighbouring scans of one file (previous and next in time, within 15 m) around a strong
  // reading: how often do they hear that network too?
  std::vector<std::vector<std::uint32_t>> by_file;
  for (std::uint32_t s = 0; s < m.table.scans.size(); ++s) {
    const auto f = m.table.scans[s].file_index;
    if (by_file.size() <= f) by_file.resize(f + 1);
    by_file[f].push_back(s);
  }
  std::vector<std::uint32_t> prev(m.table.scans.size(), UINT32_MAX), next(m.table.scans.size(), UINT32_MAX);
  for (auto& list : by_file) {
    std::sort(list.begin(), list.end(), [&](std::uint32_t a, std::uint32_t b) {
      return m.table.scans[a].time_unix_s < m.table.scans[b].time_unix_s;
    });
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (k > 0) prev[list[k]] = list[k - 1];
      if (k + 1 < list.size()) next[list[k]] = list[k + 1];
    }
  }
  double heard = 0, tried = 0;
  std::vector<char> in_net(m.table.scans.size(), 0);
  for (std::size_t n = 0; n < m.table.heard.size(); ++n) {
    for (const ScanValue& v : m.table.heard[n]) in_net[v.scan] = 1;
    for (const ScanValue& v : m.table.heard[n]) {
      const Scan& s = m.table.scans[v.scan];
      if (v.dbm - m.device_offset_db[s.device] < m.device_sensitivity_dbm[s.device] + 15.0) continue;
      for (std::uint32_t o : {prev[v.scan], next[v.scan]}) {
        if (o == UINT32_MAX) continue;
        const Scan& t = m.table.scans[o];
        if (std::hypot(t.x_m - s.x_m, t.y_m - s.y_m) > 15.0) continue;
        tried += 1;
        heard += in_net[o];
      }
    }
    for (const ScanValue& v : m.table.heard[n]) in_net[v.scan] = 0;
  }
  return tried < 20 ? DetectionModel{}.p_max : std::clamp(heard / tried, 0.02, 0.98);
}

ScanModel fit_scan_model(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                         const NetworkSet& networks, const BakeOptions& opt) {
  ScanModel m;
  m.table = build_scans(samples, enu, networks, opt.file_devices);
  const std::size_t devices = m.table.devices.size();
  m.device_offset_db = opt.scan.device_offsets ? estimate_device_offsets(samples, enu, m.table, networks)
                                               : std::vector<double>(devices, 0.0);
  // Sensitivity per device: the 1st percentile of what it logged (offset-corrected).
  std::vector<std::vector<float>> logged(devices);
  for (const Sample& s : samples)
    logged[m.table.file_device[s.file_index]].push_back(static_cast<float>(s.rssi_dbm));
  std::vector<float> all;
  for (const auto& v : logged) all.insert(all.end(), v.begin(), v.end());
  auto percentile1 = [](std::vector<float> v) {
    const auto k = static_cast<std::ptrdiff_t>(v.size() / 100);
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return static_cast<double>(v[static_cast<std::size_t>(k)]);
  };
  const double global = all.size() >= 20 ? percentile1(all) : opt.scan.detection.sensitivity_dbm;
  m.device_sensitivity_dbm.resize(devices);
  for (std::size_t d = 0; d < devices; ++d) {
    m.device_sensitivity_dbm[d] =
        (logged[d].size() >= 20 ? percentile1(logged[d]) : global) - m.device_offset_db[d];
  }
  // The logging rate is measured once, on the scans as logged; the values then take the held rows.
  const bool measure = opt.scan.estimate_p_max || !opt.scan.hold;
  const double logging_rate = measure ? estimate_detection_rate(m) : 0.0;
  m.detection_p_max = opt.scan.estimate_p_max ? logging_rate : opt.scan.detection.p_max;
  if (opt.scan.hold) {
    m.hold = *opt.scan.hold;
  } else if (logging_rate < kChangesOnlyLoggingRate) {
    m.hold = kAutoReadingHold;
  }
  if (m.hold.on()) m.table = build_scans(samples, enu, networks, opt.file_devices, m.hold);
  m.detections.resize(networks.networks.size());
  for (std::size_t n = 0; n < networks.networks.size(); ++n) {
    for (const ScanValue& v : m.table.heard[n]) {
      const Scan& s = m.table.scans[v.scan];
      m.detections[n].push_back({s.x_m, s.y_m, v.dbm - m.device_offset_db[s.device], 0.0});
    }
  }
  m.covariance = opt.scan.covariance ? *opt.scan.covariance : fit_covariance(m.detections);
  for (auto& pts : m.detections) {
    for (auto& p : pts) p.noise_db2 = m.covariance.nugget_db2;
  }
  return m;
}

LocalKriging network_field(const ScanModel& model, std::size_t n, const BakeOptions& opt) {
  const auto& det = model.detections[n];
  const double mean = mean_value_dbm(det);
  LocalKriging first(det, model.covariance, mean, opt.scan.neighbours);
  if (!opt.scan.non_detections) return first;
  std::vector<bool> heard(model.table.scans.size(), false);
  for (const ScanValue& v : model.table.heard[n]) heard[v.scan] = true;
  std::vector<KrigingPoint> pts = det;
  const double nugget = model.covariance.nugget_db2;
  // One miss per cell of a quarter range is enough to hold the field down, and bounds the cost
  // on dense surveys (every scan is a miss of most networks).
  const double thin_m = std::max(2.0, 0.25 * model.covariance.range_m);
  std::unordered_set<std::uint64_t> used;
  for (std::size_t s = 0; s < model.table.scans.size(); ++s) {
    if (heard[s]) continue;
    const Scan& sc = model.table.scans[s];
    const auto cx = static_cast<std::int64_t>(std::floor(sc.x_m / thin_m));
    const auto cy = static_cast<std::int64_t>(std::floor(sc.y_m / thin_m));
    if (!used.insert(static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(cy))
             .second)
      continue;
    const auto e = first.at(sc.x_m, sc.y_m);
    DetectionModel d = opt.scan.detection;
    d.p_max = model.detection_p_max;
    d.sensitivity_dbm = model.device_sensitivity_dbm[sc.device];
    auto site = censored_site(sc.x_m, sc.y_m, e.mean_dbm, e.var_db2 + nugget, d);
    if (!site) continue;
    site->noise_db2 += nugget;
    pts.push_back(*site);
  }
  return LocalKriging(std::move(pts), model.covariance, mean, opt.scan.neighbours);
}

BssidModel fit_bssid_model(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                           const NetworkSet& networks, const ScanModel& model, const BakeOptions& opt) {
  BssidModel out;
  struct Job {
    std::size_t net, ap;
  };
  std::vector<Job> jobs;
  out.networks.resize(networks.networks.size());
  NetworkSet single;  // one network per BSSID: build_scans then gives each BSSID's scan values
  for (std::size_t n = 0; n < networks.networks.size(); ++n) {
    const auto& aps = networks.networks[n].access_points;
    out.networks[n].resize(aps.size());
    for (std::size_t a = 0; a < aps.size(); ++a) {
      jobs.push_back({n, a});
      single.networks.emplace_back().access_points.push_back(aps[a]);
    }
  }
  const ScanTable held = build_scans(samples, enu, single, opt.file_devices, model.hold);
  // The covariance from the rows alone: a held copy repeats its row, so pairs of copies would
  // make the readings look noiseless at short lags.
  const ScanTable rows = model.hold.on() ? build_scans(samples, enu, single, opt.file_devices) : ScanTable{};
  const ScanTable& own = model.hold.on() ? rows : held;
  std::vector<std::vector<KrigingPoint>> obs(jobs.size()), own_obs(jobs.size());
  auto points = [&](const ScanTable& t, std::size_t j) {
    std::vector<KrigingPoint> v;
    for (const ScanValue& h : t.heard[j]) {
      const Scan& sc = t.scans[h.scan];
      v.push_back({sc.x_m, sc.y_m, h.dbm - model.device_offset_db[sc.device], 0.0});
    }
    return v;
  };
  constexpr std::size_t kMaxCovariancePoints = 300;  // per BSSID: the fit's pairs grow as the square
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    obs[j] = points(held, j);
    own_obs[j] = points(own, j);
    auto& o = own_obs[j];
    if (o.size() > kMaxCovariancePoints) {  // an even subset, in scan order
      const std::size_t n = o.size();
      for (std::size_t k = 0; k < kMaxCovariancePoints; ++k) o[k] = o[k * n / kMaxCovariancePoints];
      o.resize(kMaxCovariancePoints);
    }
  }
  out.covariance = fit_covariance(own_obs);
  const CovarianceModel& cov = out.covariance;
  const double reach = opt.scan.bssid_reach_m;
  const auto& scans = model.table.scans;  // the same scans as `held`'s (one set of samples)
  parallel_for(jobs.size(), opt.threads, [&](std::size_t j0, std::size_t j1) {
    std::vector<char> heard(scans.size(), 0);
    for (std::size_t j = j0; j < j1; ++j) {
      BssidField& f = out.networks[jobs[j].net][jobs[j].ap];
      f.bssid = networks.networks[jobs[j].net].access_points[jobs[j].ap].bssid;
      std::vector<KrigingPoint>& pts = obs[j];
      if (pts.empty()) continue;
      f.x0_m = f.x1_m = pts[0].x_m;
      f.y0_m = f.y1_m = pts[0].y_m;
      for (auto& p : pts) {
        f.x0_m = std::min(f.x0_m, p.x_m);
        f.x1_m = std::max(f.x1_m, p.x_m);
        f.y0_m = std::min(f.y0_m, p.y_m);
        f.y1_m = std::max(f.y1_m, p.y_m);
        p.noise_db2 = cov.nugget_db2;
      }
      f.mean_dbm = mean_value_dbm(pts);
      if (opt.scan.non_detections) {
        // The scans near its data that neither heard nor held it: censored sites placed by a
        // first fit of its detections, one per cell of a quarter range (as network_field), cells
        // widened so that there are at most as many sites as detections, and 500 (a bounded cost).
        const LocalKriging first(pts, cov, f.mean_dbm, opt.scan.neighbours);
        const std::size_t n_det = pts.size();
        const double area = (f.x1_m - f.x0_m + 2 * reach) * (f.y1_m - f.y0_m + 2 * reach);
        const double thin_m =
            std::max({2.0, 0.25 * cov.range_m,
                      std::sqrt(area / static_cast<double>(std::min<std::size_t>(n_det, 500)))});
        for (const ScanValue& h : held.heard[j]) heard[h.scan] = 1;
        std::unordered_set<std::uint64_t> used;
        for (std::size_t k = 0; k < scans.size(); ++k) {
          const Scan& sc = scans[k];
          if (heard[k] || sc.x_m < f.x0_m - reach || sc.x_m > f.x1_m + reach || sc.y_m < f.y0_m - reach ||
              sc.y_m > f.y1_m + reach)
            continue;
          const auto cx = static_cast<std::int64_t>(std::floor(sc.x_m / thin_m));
          const auto cy = static_cast<std::int64_t>(std::floor(sc.y_m / thin_m));
          if (!used.insert(static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull ^
                           static_cast<std::uint64_t>(cy))
                   .second)
            continue;
          const auto e = first.at(sc.x_m, sc.y_m);
          if (first.equivalent_distance_m(e.var_db2) > reach) continue;
          DetectionModel d = opt.scan.detection;
          d.p_max = model.detection_p_max;
          d.sensitivity_dbm = model.device_sensitivity_dbm[sc.device];
          auto site = censored_site(sc.x_m, sc.y_m, e.mean_dbm, e.var_db2 + cov.nugget_db2, d);
          if (!site) continue;
          site->noise_db2 += cov.nugget_db2;
          pts.push_back(*site);
        }
        for (const ScanValue& h : held.heard[j]) heard[h.scan] = 0;
      }
      f.field = LocalKriging(std::move(pts), cov, f.mean_dbm, opt.scan.neighbours);
    }
  });
  return out;
}

std::vector<float> bssid_maximum(const std::vector<BssidField>& fields, const GridSpec& lat, double reach_m,
                                 int threads) {
  std::vector<float> out(lat.count(), std::numeric_limits<float>::quiet_NaN());
  // By rows of the lattice; each BSSID over the nodes of a row near its box, one after another
  // (so that its kriging factorisation is reused along the row).
  parallel_for(static_cast<std::size_t>(lat.ny), threads, [&](std::size_t j0, std::size_t j1) {
    for (std::size_t j = j0; j < j1; ++j) {
      const double y = lat.y_m(static_cast<int>(j));
      for (const BssidField& f : fields) {
        if (f.field.size() == 0 || y < f.y0_m - reach_m || y > f.y1_m + reach_m) continue;
        const int i0 = std::max(0, static_cast<int>(std::floor((f.x0_m - reach_m - lat.x0_m) / lat.cell_m)));
        const int i1 =
            std::min(lat.nx - 1, static_cast<int>(std::ceil((f.x1_m + reach_m - lat.x0_m) / lat.cell_m)));
        for (int i = i0; i <= i1; ++i) {
          const auto e = f.field.at(lat.x_m(i), y);
          if (f.field.equivalent_distance_m(e.var_db2) > reach_m) continue;
          float& v = out[static_cast<std::size_t>(lat.index(i, static_cast<int>(j)))];
          if (std::isnan(v) || e.mean_dbm > v) v = static_cast<float>(e.mean_dbm);
        }
      }
    }
  });
  return out;
}

void bake_scan_kriging(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                       const NetworkSet& networks, const BakeOptions& opt, BakedLayers& out,
                       std::vector<std::string>* notes) {
  auto note = [&](std::string s) {
    if (notes) notes->push_back(std::move(s));
  };
  const ScanModel model = fit_scan_model(samples, enu, networks, opt);
  const bool per_bssid = opt.method == BakeMethod::kBssidKriging;
  const BssidModel bssids = per_bssid ? fit_bssid_model(samples, enu, networks, model, opt) : BssidModel{};
  const GridSpec& g = out.grid;
  // The BSSID fields are evaluated on a lattice of bssid_step_m (a multiple of the cell),
  // coarser where their boxes are so large that it would take more than kBssidLatticeBudget
  // evaluations, then interpolated to the grid.
  GridSpec lat = g;
  if (per_bssid) {
    double area = 0;
    for (const auto& list : bssids.networks) {
      for (const BssidField& f : list) {
        const double r = opt.scan.bssid_reach_m;
        area += std::min(f.x1_m - f.x0_m + 2 * r, g.cell_m * g.nx) *
                std::min(f.y1_m - f.y0_m + 2 * r, g.cell_m * g.ny);
      }
    }
    const double step = std::max(opt.scan.bssid_step_m, std::sqrt(area / kBssidLatticeBudget));
    const int stride = std::max(1, static_cast<int>(std::round(step / g.cell_m)));
    lat.cell_m = g.cell_m * stride;
    lat.nx = (g.nx - 1) / stride + 2;
    lat.ny = (g.ny - 1) / stride + 2;
  }
  {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "scan kriging: %zu scans, %zu device(s); covariance sill %.1f dB², range %.0f m, nugget %.1f dB²; "
        "a strong AP is logged by %.0f%% of scans",
        model.table.scans.size(), model.table.devices.size(), model.covariance.sill_db2,
        model.covariance.range_m, model.covariance.nugget_db2, 100.0 * model.detection_p_max);
    note(buf);
    if (model.hold.on()) {
      std::snprintf(
          buf, sizeof buf,
          "held readings: a BSSID's row also counts in its file's scans for %.0f s and %.0f m after "
          "it (%s)",
          model.hold.seconds, model.hold.metres,
          opt.scan.hold ? "as asked" : "the files log a BSSID only when its reading changes");
      note(buf);
    }
    if (per_bssid) {
      std::snprintf(
          buf, sizeof buf,
          "per-BSSID fields: covariance sill %.1f dB², range %.0f m, nugget %.1f dB²; reach %.0f m, "
          "lattice %.0f m",
          bssids.covariance.sill_db2, bssids.covariance.range_m, bssids.covariance.nugget_db2,
          opt.scan.bssid_reach_m, lat.cell_m);
      note(buf);
    }
    for (std::size_t d = 0; d < model.table.devices.size() && model.table.devices.size() > 1; ++d) {
      std::snprintf(buf, sizeof buf, "device '%s': gain offset %+.1f dB, sensitivity %.0f dBm",
                    model.table.devices[d].c_str(), model.device_offset_db[d],
                    model.device_sensitivity_dbm[d] + model.device_offset_db[d]);
      note(buf);
    }
  }
  const double x1 = g.x_m(g.nx - 1), y1 = g.y_m(g.ny - 1);
  std::size_t done = 0;
  const std::size_t total = networks.networks.size();
  for (std::size_t n = 0; n < total; ++n) {
    const Network& net = networks.networks[n];
    std::size_t in_area = 0;
    for (const auto& p : model.detections[n]) {
      in_area += (p.x_m >= g.x0_m && p.x_m <= x1 && p.y_m >= g.y0_m && p.y_m <= y1) ? 1 : 0;
    }
    if (net.sample_count < opt.min_samples || in_area < opt.min_samples) {
      note("skipped network '" + net.key + "': " + std::to_string(net.sample_count) + " sample(s) in " +
           std::to_string(model.detections[n].size()) + " scan(s), " + std::to_string(in_area) +
           " inside the area (needs at least " + std::to_string(opt.min_samples) + ")");
      if (opt.progress) opt.progress(++done, total);
      continue;
    }
    const LocalKriging field = network_field(model, n, opt);
    const std::size_t base = out.values_dbm.size();
    out.values_dbm.resize(base + g.count());
    out.distance_m.resize(base + g.count());
    std::vector<float> lattice;  // per_bssid: the maximum over BSSID fields, NaN where none reaches
    if (per_bssid) lattice = bssid_maximum(bssids.networks[n], lat, opt.scan.bssid_reach_m, opt.threads);
    parallel_for(static_cast<std::size_t>(g.ny), opt.threads, [&](std::size_t j0, std::size_t j1) {
      for (std::size_t j = j0; j < j1; ++j) {
        const double y = g.y_m(static_cast<int>(j));
        for (int i = 0; i < g.nx; ++i) {
          const auto e = field.at(g.x_m(i), y);
          const std::size_t c = base + g.index(i, static_cast<int>(j));
          double v = e.mean_dbm;
          if (per_bssid) {
            // Bilinear from the lattice nodes around, over those that some BSSID reaches.
            const double fx = (g.x_m(i) - lat.x0_m) / lat.cell_m, fy = (y - lat.y0_m) / lat.cell_m;
            const int li = std::min(std::max(static_cast<int>(fx), 0), lat.nx - 2);
            const int lj = std::min(std::max(static_cast<int>(fy), 0), lat.ny - 2);
            const double tx = std::clamp(fx - li, 0.0, 1.0), ty = std::clamp(fy - lj, 0.0, 1.0);
            double sw = 0, sv = 0;
            for (int q = 0; q < 4; ++q) {
              const int a = li + (q & 1), b = lj + (q >> 1);
              if (a >= lat.nx || b >= lat.ny) continue;
              const float lv = lattice[static_cast<std::size_t>(lat.index(a, b))];
              const double w = ((q & 1) ? tx : 1 - tx) * ((q >> 1) ? ty : 1 - ty);
              if (!std::isnan(lv) && w > 0) {
                sw += w;
                sv += w * lv;
              }
            }
            if (sw > 0) v = sv / sw;
          }
          out.values_dbm[c] = std::clamp(static_cast<float>(v), opt.clamp_min_dbm, opt.clamp_max_dbm);
          out.distance_m[c] = static_cast<float>(field.equivalent_distance_m(e.var_db2));
        }
      }
    });
    LayerInfo info = layer_info_of(net, per_bssid ? "bssid-kriging" : "scan-kriging");
    for (const auto& ap : net.access_points) info.bssids.push_back(ap.bssid);
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (std::size_t c = 0; c < g.count(); ++c) {
      if (out.distance_m[base + c] <= opt.mask_distance_m) {
        lo = std::min(lo, out.values_dbm[base + c]);
        hi = std::max(hi, out.values_dbm[base + c]);
      }
    }
    info.min_dbm = std::isfinite(lo) ? lo : opt.clamp_min_dbm;
    info.max_dbm = std::isfinite(hi) ? hi : opt.clamp_min_dbm;
    out.layers.push_back(std::move(info));
    if (opt.progress) opt.progress(++done, total);
  }
}

}  // namespace wifixr::assets
