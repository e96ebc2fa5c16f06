/// @brief The bake: survey samples → per-network dBm grids (BakedLayers) in the local ENU frame.
///
/// For each network, each access point (BSSID) is interpolated on its own, then the network's
/// value per node is the strongest access point whose own data lie within mask_distance_m
/// (design decision: a client hears its best AP; averaging different APs draws false dead
/// zones). Where no AP's data are that close, the strongest extrapolated value is kept and the
/// distance layer says how far the data are. Values are clamped to [clamp_min, clamp_max] dBm.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "assets/bake/layers.hpp"
#include "assets/geo/enu_frame.hpp"
#include "assets/survey/networks.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

enum class BakeMethod {
  kGrid,   ///< scalable thin-plate grid solver (default; any N)
  kExact,  ///< the paper's biharmonic spline (MATLAB 'v4'), dense O(N³): N ≤ exact_max_samples per AP
};

struct BakeOptions {
  BakeMethod method = BakeMethod::kGrid;
  double cell_m = 2.0;  ///< grid spacing, metres
  /// λ in m² (see bake/biharmonic.hpp). Default chosen by k-fold hold-out RMSE on the simulated
  /// campus survey (tests/bench/bench_survey.cpp; figures in docs/LAYERS_FORMAT.md).
  double smoothing_m2 = 100.0;
  bool exact_linear_trend = false;  ///< exact method: add the plane (thin-plate) or not ('v4')
  float clamp_min_dbm = -120.0f;
  float clamp_max_dbm = 0.0f;
  double mask_distance_m = 30.0;
  std::size_t min_samples = 3;  ///< networks with fewer samples are skipped (with a note)
  std::size_t exact_max_samples = 5000;
  int threads = 2;
  /// Called after each network with (done, total); may be empty. Runs on the calling thread.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// The ENU frame and the rectangle (ENU metres) the grid must cover.
struct BakeArea {
  GeoPoint origin;
  double min_x_m = 0.0, min_y_m = 0.0, max_x_m = 0.0, max_y_m = 0.0;
};

/// The samples' bounding rectangle plus `margin_m`, around an origin at their centre (used when
/// no scene gives the campus bounds). Requires at least one sample.
BakeArea area_around_samples(const std::vector<Sample>& samples, double margin_m);

/// ENU position (x east, y north; metres) of every sample in `frame`.
std::vector<std::array<double, 2>> samples_to_enu(const std::vector<Sample>& samples, const EnuFrame& frame,
                                                  int threads);

/// Bakes every network of `networks` (indices refer to `samples`). Networks that cannot be
/// baked (too few samples, no sample inside the area, or too many for the exact method) are
/// skipped with a line in `notes`; if none remains the result is an Error saying why.
Result<BakedLayers> bake_layers(const std::vector<Sample>& samples, const NetworkSet& networks,
                                const BakeArea& area, const BakeOptions& options,
                                std::vector<std::string>* notes = nullptr);

/// Bilinear value of a row-major grid at ENU (x, y); clamps to the edge outside.
double sample_grid(const GridSpec& grid, const float* values, double x_m, double y_m);

}  // namespace wifixr::assets
