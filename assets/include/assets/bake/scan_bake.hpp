/// @brief The scan-kriging bake's model of a survey: scans, device offsets, sensitivities and the
/// fitted covariance, and each network's kriging field (bake.hpp explains the method).
///
/// Split from bake_layers so that the evaluation (bake/evaluate.hpp) can ask the same model for
/// values at held-out places, and tests can check each step. Positions ENU metres, values dBm.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "assets/bake/bake.hpp"
#include "assets/bake/kriging.hpp"
#include "assets/bake/scans.hpp"

namespace wifixr::assets {

struct ScanModel {
  ScanTable table;
  std::vector<double> device_offset_db;        ///< per device (0 when not estimated)
  std::vector<double> device_sensitivity_dbm;  ///< per device, offset-corrected units
  CovarianceModel covariance;
  /// Chance that a scan logs a network heard well above the sensitivity (DetectionModel::p_max):
  /// estimated (estimate_detection_rate) or as configured.
  double detection_p_max = 1.0;
  /// The hold the scan values were built with (ScanKrigingOptions::hold, or the automatic one).
  ReadingHold hold;
  /// Detections per network, offset-corrected, noise = the nugget.
  std::vector<std::vector<KrigingPoint>> detections;
};

/// Builds the model from `samples` (ENU in `enu`) grouped as `networks`, with opt.scan's
/// switches and opt.file_devices.
ScanModel fit_scan_model(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                         const NetworkSet& networks, const BakeOptions& opt);

/// How often a scan logs a network that its neighbouring scans of the same file (previous or
/// next, within 15 m) heard at least 15 dB above the sensitivity: near 1 for a scanner that
/// logs all it hears, far lower for WiGLE files (a BSSID gets a row only when it changed).
/// Needs `model`'s table, offsets and sensitivities; 20 such neighbours at least, else the
/// DetectionModel default.
double estimate_detection_rate(const ScanModel& model);

/// Network `n`'s field: its detections, plus (opt.scan.non_detections) a censored site for the
/// scans that heard other networks but not this one (the first such scan in each square of a
/// quarter of the covariance range), placed by a first detections-only fit. The mean m is the detections'
/// mean. Requires at least one detection.
LocalKriging network_field(const ScanModel& model, std::size_t n, const BakeOptions& opt);

/// One BSSID's own field (BakeMethod::kBssidKriging): what that AP alone delivers at (x, y), its
/// mean over fading, estimated from its own scan values (its rows and, with a hold, their held
/// copies; offset-corrected) by local kriging with mean = their mean, plus censored sites for
/// the scans near its data that did not hear it. Not from scan maxima: the fading of each reading
/// is smoothed before the network's maximum is taken.
struct BssidField {
  Bssid bssid = 0;
  double x0_m = 0, y0_m = 0, x1_m = 0, y1_m = 0;  ///< bounding box of its scan values, ENU metres
  double mean_dbm = 0;                            ///< the kriging mean: its detections' mean
  LocalKriging field{{}, {}, 0.0};                ///< empty when the BSSID has no scan value
};

/// Every network's BSSID fields (by network, then in NetworkSet's BSSID order) and their shared
/// covariance, fitted to all BSSIDs' rows (without held copies, which would hide the noise).
struct BssidModel {
  CovarianceModel covariance;
  std::vector<std::vector<BssidField>> networks;
};
BssidModel fit_bssid_model(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                           const NetworkSet& networks, const ScanModel& model, const BakeOptions& opt);

/// Evaluations of BSSID fields a bake may spend (kBssidKriging): beyond it the lattice the fields
/// are evaluated on gets coarser than ScanKrigingOptions::bssid_step_m.
constexpr double kBssidLatticeBudget = 0.5e6;

/// The per-node maximum over `fields` on the grid `lat`, over the fields whose equivalent
/// distance (LocalKriging::equivalent_distance_m) at the node is within `reach_m`; NaN where none.
std::vector<float> bssid_maximum(const std::vector<BssidField>& fields, const GridSpec& lat, double reach_m,
                                 int threads);

/// Fills `out` (origin, grid, clamps already set) with one layer per network that has at least
/// opt.min_samples detections inside the grid; others get a line in `notes`. With
/// BakeMethod::kBssidKriging a node's value is the maximum over the network's BSSID fields that
/// reach it (ScanKrigingOptions::bssid_reach_m; on a lattice of bssid_step_m, interpolated), the
/// scan-kriging value where none does; the distance layer is the scan-kriging field's either way.
void bake_scan_kriging(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                       const NetworkSet& networks, const BakeOptions& opt, BakedLayers& out,
                       std::vector<std::string>* notes);

}  // namespace wifixr::assets
