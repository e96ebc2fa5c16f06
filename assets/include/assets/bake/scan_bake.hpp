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

/// Fills `out` (origin, grid, clamps already set) with one layer per network that has at least
/// opt.min_samples detections inside the grid; others get a line in `notes`.
void bake_scan_kriging(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                       const NetworkSet& networks, const BakeOptions& opt, BakedLayers& out,
                       std::vector<std::string>* notes);

}  // namespace wifixr::assets
