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

void bake_scan_kriging(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                       const NetworkSet& networks, const BakeOptions& opt, BakedLayers& out,
                       std::vector<std::string>* notes) {
  auto note = [&](std::string s) {
    if (notes) notes->push_back(std::move(s));
  };
  const ScanModel model = fit_scan_model(samples, enu, networks, opt);
  const GridSpec& g = out.grid;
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
    parallel_for(static_cast<std::size_t>(g.ny), opt.threads, [&](std::size_t j0, std::size_t j1) {
      for (std::size_t j = j0; j < j1; ++j) {
        for (int i = 0; i < g.nx; ++i) {
          const auto e = field.at(g.x_m(i), g.y_m(static_cast<int>(j)));
          const std::size_t c = base + g.index(i, static_cast<int>(j));
          out.values_dbm[c] =
              std::clamp(static_cast<float>(e.mean_dbm), opt.clamp_min_dbm, opt.clamp_max_dbm);
          out.distance_m[c] = static_cast<float>(field.equivalent_distance_m(e.var_db2));
        }
      }
    });
    LayerInfo info = layer_info_of(net, "scan-kriging");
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
