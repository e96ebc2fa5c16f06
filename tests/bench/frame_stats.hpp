// @brief Shared by the frame-stall benchmarks (bench_ptf_reload, bench_planner_stall): wall time
// since a point, and the median of a list of frame times.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace wifixr::bench {

/// Wall ms from `t0` to now.
inline double wall_ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// Upper median of `v` (0 when empty).
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace wifixr::bench
