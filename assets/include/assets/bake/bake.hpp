/// @brief The bake: survey samples → per-network dBm grids (BakedLayers) in the local ENU frame.
///
/// A network's value at a place is that of its strongest access point there (design decision:
/// a client hears its best AP). Three ways to estimate it:
///  - **per-BSSID kriging** (default, `kBssidKriging`, bake/scan_bake.hpp): each BSSID's own
///    scan values (held, offset-corrected) kriged on their own, its misses as censored sites,
///    and the network per node the maximum over the BSSID fields that reach the node (scan
///    kriging where none does): the fading is smoothed before the maximum, and a BSSID counts
///    between its rows whether or not a scan logged it. Chosen against the simulator's ground
///    truth (`wifixr eval-bake --truth`, docs/SURVEY.md); distance layer as scan kriging's.
///  - **scan kriging** (`kScanKriging`, bake/scan_bake.hpp): the per-scan strongest value of the
///    network (bake/scans.hpp; with held readings on files that log a BSSID only when it
///    changed), corrected for each phone's gain offset, interpolated by local
///    kriging whose covariance is fitted to the survey, with the scans that did not hear the
///    network as censored observations (bake/kriging.hpp). Chosen by hold-out error against
///    IDW, nearest neighbour, the mean and plain kriging, on held-out scans and against the
///    simulator's ground truth (`wifixr eval-bake --truth`, docs/SURVEY.md).
///    The distance layer holds the *equivalent distance* of the estimate's variance (how far
///    from one reading a place effectively is), so the renderer's mask hides what is a guess.
///  - **per-AP maximum** (`kGrid`, `kExact`): each access point (BSSID) interpolated on its own
///    by a thin-plate/biharmonic spline, the value per node the strongest AP whose own data lie
///    within mask_distance_m (else the strongest extrapolation); the distance layer is the
///    distance to the nearest sample. `kExact` is the paper's MATLAB 'v4' method, kept for the
///    paper's comparison; both are biased high on real walks (the maximum of extrapolations).
/// Values are clamped to [clamp_min, clamp_max] dBm.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "assets/bake/kriging.hpp"
#include "assets/bake/layers.hpp"
#include "assets/bake/scans.hpp"
#include "assets/geo/enu_frame.hpp"
#include "assets/survey/networks.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

enum class BakeMethod {
  kScanKriging,  ///< per-scan network values, device offsets, non-detections, local kriging
  /// per-BSSID fields (each BSSID's held scan values kriged on their own, with its misses as
  /// censored sites), the network the per-node maximum of those near their data; scan kriging
  /// elsewhere (default)
  kBssidKriging,
  kGrid,   ///< per-AP thin-plate grid solver, maximum over APs (any N)
  kExact,  ///< per-AP biharmonic spline (MATLAB 'v4'), dense O(N³): N ≤ exact_max_samples per AP
};

/// "scan-kriging", "bssid-kriging", "grid", "exact" → method; nullopt otherwise.
std::optional<BakeMethod> parse_bake_method(std::string_view text);

/// Settings of the scan-kriging bake (ignored by the per-AP methods).
struct ScanKrigingOptions {
  bool device_offsets = true;  ///< estimate and remove each device's gain offset
  bool non_detections = true;  ///< use scans that did not hear a network as censored readings
  int neighbours = 16;         ///< observations per local kriging solve
  /// Estimate the detection model's p_max from the survey (estimate_detection_rate) instead of
  /// taking detection.p_max.
  bool estimate_p_max = true;
  /// Detection model of the scanners; its sensitivity is replaced per device by the 1st
  /// percentile of what that device logged (with at least 20 readings).
  DetectionModel detection;
  /// Covariance; absent: fitted to the survey's pooled semivariogram (fit_covariance).
  std::optional<CovarianceModel> covariance;
  /// Held readings (bake/scans.hpp): a BSSID's last row counts in the next scans of its file.
  /// Absent: automatic — kAutoReadingHold when the survey looks logged by changes only (the
  /// measured rate at which scans log a strong network, ScanModel::detection_p_max, is below
  /// kChangesOnlyLoggingRate), none for a scanner that logs what it hears.
  std::optional<ReadingHold> hold;
  /// BakeMethod::kBssidKriging: a BSSID's field counts at a node only while the node is within
  /// this equivalent distance (LocalKriging::equivalent_distance_m, metres) of its own data;
  /// where no BSSID does, the node takes the network's scan-kriging value.
  double bssid_reach_m = 50.0;
  /// kBssidKriging: spacing (metres) of the lattice the BSSID fields are evaluated on before
  /// they are interpolated to the grid (at least one cell; coarser beyond kBssidLatticeBudget).
  double bssid_step_m = 8.0;
};

/// The automatic hold: 60 s and 50 m. Chosen against the simulator's ground truth on
/// WiGLE-like surveys (docs/SURVEY.md "Held readings"): shorter holds leave the layers several
/// dB below the signal there, longer ones gain nothing.
constexpr ReadingHold kAutoReadingHold{60.0, 50.0};
constexpr double kChangesOnlyLoggingRate = 0.7;

struct BakeOptions {
  BakeMethod method = BakeMethod::kBssidKriging;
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
  ScanKrigingOptions scan;
  /// Device (receiver) name of each input file, by file index (bake/scans.hpp device_names);
  /// files beyond it are each their own device. Used by the scan-kriging bake.
  std::vector<std::string> file_devices;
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

/// A layer's description from its network (key, SSID, band, channel, security, sample count)
/// and the method's name; BSSIDs, value range and smoothing are the caller's to fill.
LayerInfo layer_info_of(const Network& net, std::string method);

/// Bilinear value of a row-major grid at ENU (x, y); clamps to the edge outside.
double sample_grid(const GridSpec& grid, const float* values, double x_m, double y_m);

}  // namespace wifixr::assets
