// @brief Scans from samples (file, time, fix), per-network scan maxima, device gain offsets.
#include "assets/bake/scans.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <tuple>
#include <unordered_map>

namespace wifixr::assets {

std::vector<std::string> device_names(const std::vector<std::string>& file_models,
                                      const std::vector<std::string>& file_names) {
  std::vector<std::string> out(std::max(file_models.size(), file_names.size()));
  for (std::size_t f = 0; f < out.size(); ++f) {
    const std::string model = f < file_models.size() ? file_models[f] : std::string();
    out[f] = !model.empty() ? model : "file " + (f < file_names.size() ? file_names[f] : std::to_string(f));
  }
  return out;
}

ScanTable build_scans(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                      const NetworkSet& networks, const std::vector<std::string>& device_of_file,
                      ReadingHold hold) {
  ScanTable t;
  std::uint32_t files = 0;
  for (const Sample& s : samples) files = std::max(files, s.file_index + 1);
  std::map<std::string, std::uint32_t> device_ids;
  for (std::uint32_t f = 0; f < files; ++f) {
    const std::string name = f < device_of_file.size() ? device_of_file[f] : "file " + std::to_string(f);
    auto [it, inserted] = device_ids.try_emplace(name, static_cast<std::uint32_t>(t.devices.size()));
    if (inserted) t.devices.push_back(name);
    t.file_device.push_back(it->second);
  }
  // A scan is (file, time, fix). Rows without a known time are grouped by fix alone.
  using Key = std::tuple<std::uint32_t, std::int64_t, double, double>;
  std::map<Key, std::uint32_t> ids;
  std::vector<std::uint32_t> scan_of(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    const Key k{s.file_index, s.time_known ? s.time_unix_s : 0, s.lat_deg, s.lon_deg};
    auto [it, inserted] = ids.try_emplace(k, static_cast<std::uint32_t>(t.scans.size()));
    if (inserted) {
      Scan sc;
      sc.file_index = s.file_index;
      sc.device = t.file_device[s.file_index];
      sc.time_unix_s = s.time_known ? s.time_unix_s : 0;
      sc.x_m = enu[i][0];
      sc.y_m = enu[i][1];
      sc.line = s.line;
      t.scans.push_back(sc);
    }
    scan_of[i] = it->second;
  }
  // Each file's timed scans in time order, for the hold.
  std::vector<std::vector<std::uint32_t>> file_scans(files);
  std::vector<std::uint32_t> rank(t.scans.size(), 0);
  if (hold.on()) {
    for (std::uint32_t s = 0; s < t.scans.size(); ++s) {
      if (t.scans[s].time_unix_s != 0) file_scans[t.scans[s].file_index].push_back(s);
    }
    for (auto& list : file_scans) {
      std::stable_sort(list.begin(), list.end(), [&](std::uint32_t a, std::uint32_t b) {
        return t.scans[a].time_unix_s < t.scans[b].time_unix_s;
      });
      for (std::uint32_t k = 0; k < list.size(); ++k) rank[list[k]] = k;
    }
  }
  t.heard.resize(networks.networks.size());
  for (std::size_t n = 0; n < networks.networks.size(); ++n) {
    std::unordered_map<std::uint32_t, float> best;
    auto offer = [&](std::uint32_t scan, float v) {
      auto [it, inserted] = best.try_emplace(scan, v);
      if (!inserted) it->second = std::max(it->second, v);
    };
    for (const auto& ap : networks.networks[n].access_points) {
      for (std::uint32_t i : ap.samples) offer(scan_of[i], static_cast<float>(samples[i].rssi_dbm));
      if (!hold.on()) continue;
      // The BSSID's rows of each file in time order; each row is held until the next one.
      std::vector<std::uint32_t> rows(ap.samples.begin(), ap.samples.end());
      std::erase_if(rows, [&](std::uint32_t i) { return !samples[i].time_known; });
      std::stable_sort(rows.begin(), rows.end(), [&](std::uint32_t a, std::uint32_t b) {
        return std::pair{samples[a].file_index, samples[a].time_unix_s} <
               std::pair{samples[b].file_index, samples[b].time_unix_s};
      });
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const Sample& row = samples[rows[r]];
        const std::int64_t until = r + 1 < rows.size() && samples[rows[r + 1]].file_index == row.file_index
                                       ? samples[rows[r + 1]].time_unix_s
                                       : std::numeric_limits<std::int64_t>::max();
        const auto& list = file_scans[row.file_index];
        for (std::size_t k = rank[scan_of[rows[r]]] + 1; k < list.size(); ++k) {
          const Scan& sc = t.scans[list[k]];
          if (sc.time_unix_s >= until || static_cast<double>(sc.time_unix_s - row.time_unix_s) > hold.seconds)
            break;
          const double dx = sc.x_m - enu[rows[r]][0], dy = sc.y_m - enu[rows[r]][1];
          if (dx * dx + dy * dy <= hold.metres * hold.metres)
            offer(list[k], static_cast<float>(row.rssi_dbm));
        }
      }
    }
    auto& h = t.heard[n];
    h.reserve(best.size());
    for (const auto& [scan, v] : best) h.push_back({scan, v});
    std::sort(h.begin(), h.end(), [](const ScanValue& a, const ScanValue& b) { return a.scan < b.scan; });
  }
  return t;
}

std::vector<double> estimate_device_offsets(const std::vector<Sample>& samples,
                                            const std::vector<std::array<double, 2>>& enu,
                                            const ScanTable& table, const NetworkSet& networks,
                                            double radius_m) {
  const std::size_t d = table.devices.size();
  std::vector<double> offsets(d, 0.0);
  if (d < 2) return offsets;
  // Differences (device a − device b, a < b) of one BSSID's rows within radius_m.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<double>> diffs;
  const double r2 = radius_m * radius_m;
  constexpr std::size_t kMaxRowsPerAp = 300;  // bounds the pair search on dense simulated walks
  for (const Network& net : networks.networks) {
    for (const auto& ap : net.access_points) {
      std::vector<std::uint32_t> rows = ap.samples;
      if (rows.size() > kMaxRowsPerAp) {  // a fixed pseudo-random subset (no stride aliasing)
        std::mt19937 pick(static_cast<std::uint32_t>(ap.bssid));
        std::shuffle(rows.begin(), rows.end(), pick);
        rows.resize(kMaxRowsPerAp);
      }
      const std::size_t n = rows.size();
      for (std::size_t x = 0; x < n; ++x) {
        const std::uint32_t i = rows[x];
        const std::uint32_t di = table.file_device[samples[i].file_index];
        for (std::size_t y = x + 1; y < n; ++y) {
          const std::uint32_t j = rows[y];
          const std::uint32_t dj = table.file_device[samples[j].file_index];
          if (di == dj) continue;
          const double dx = enu[i][0] - enu[j][0], dy = enu[i][1] - enu[j][1];
          if (dx * dx + dy * dy > r2) continue;
          const double diff = samples[i].rssi_dbm - samples[j].rssi_dbm;
          if (di < dj) {
            diffs[{di, dj}].push_back(diff);
          } else {
            diffs[{dj, di}].push_back(-diff);
          }
        }
      }
    }
  }
  if (diffs.empty()) return offsets;
  // Least squares over the pairs' medians (weight √count), plus Σ offsets = 0 to fix the level.
  const Eigen::Index rows = static_cast<Eigen::Index>(diffs.size() + 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(d));
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
  std::vector<bool> seen(d, false);
  Eigen::Index r = 0;
  for (auto& [pair, v] : diffs) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    const double w = std::sqrt(static_cast<double>(v.size()));
    a(r, pair.first) = w;
    a(r, pair.second) = -w;
    b(r) = w * v[v.size() / 2];
    seen[pair.first] = seen[pair.second] = true;
    ++r;
  }
  for (std::size_t k = 0; k < d; ++k) {
    if (seen[k]) a(r, static_cast<Eigen::Index>(k)) = 1.0;
  }
  // Devices in no pair: pin them to 0 with their own row-free column (least-norm solve).
  const Eigen::VectorXd x = a.completeOrthogonalDecomposition().solve(b);
  for (std::size_t k = 0; k < d; ++k) offsets[k] = seen[k] ? x(static_cast<Eigen::Index>(k)) : 0.0;
  return offsets;
}

}  // namespace wifixr::assets
