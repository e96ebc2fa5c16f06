/// @brief How well a bake predicts scans it was not given: hold-out folds over survey files or
/// time blocks, the bake and simple baselines scored on the same held-out scans.
///
/// A fold trains on some of the survey and predicts the rest. Folds leave out one whole file
/// (a walk or a phone: rows of one walk are correlated, so random rows would flatter every
/// predictor) or one of N equal time blocks. The held-out *targets* are scans (bake/scans.hpp):
/// a network's value in a held-out scan is the strongest RSSI of its BSSIDs there, as logged.
/// Predictors, all given the same training rows:
///  - `bake`: the bake with the given options (the layers as written, bilinear at the scan's
///    place), plus the held-out device's gain offset where the training data measured it;
///  - `ap-max`: the per-AP thin-plate bake that was the default before scan kriging (optional:
///    slow, one grid solve per access point);
///  - `idw`: inverse-distance weighting of the training scan values (8 nearest, power 2);
///  - `nearest`: the nearest training scan's value;
///  - `mean`: the network's mean training scan value;
///  - `kriging`: local kriging of the raw training scan values with the fitted covariance, no
///    device offsets, no non-detections;
///  - `truth` (needs EvalOptions::truth, e.g. a simulated survey's truth.wfl): the simulator's
///    noiseless field of that network at the scan's place, an oracle: how close a perfect layer
///    comes to the logged scans, i.e. the floor that the readings' own noise sets.
/// With a truth file every predictor is also scored against the truth at the held-out scans'
/// places (its layer as it is, without the held-out phone's offset): what a planner reading the
/// layers is told against what is there, without the scan noise.
/// Errors are prediction − observation (dB): bias > 0 means the predictor promises more signal
/// than a phone measured. Scored only where every predictor has a value.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "assets/bake/pipeline.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// kInSample trains on everything and predicts the same scans: how far the layers are from the
/// data they were made from (compare with the readings' own noise), not a hold-out error.
enum class FoldKind { kFile, kTime, kInSample };

struct EvalOptions {
  FoldKind folds = FoldKind::kFile;
  int time_blocks = 4;  ///< FoldKind::kTime: N ≥ 2
  /// Reading, grouping, filtering and the bake under test (its `out` and `geotiff_dir` are ignored).
  PipelineOptions pipeline;
  std::vector<std::string> predictors = {"bake", "idw", "nearest", "mean", "kriging"};
  /// Ground-truth layers (same network keys; any origin, matched by latitude/longitude).
  std::optional<std::filesystem::path> truth;
};

/// Distance from a held-out scan to the nearest training scan of the same network.
constexpr std::array<double, 3> kEvalBandUpper_m = {10.0, 30.0, 1e300};  // 0–10, 10–30, > 30 m

/// Truth levels at the held-out scan (dBm) for EvalOptions::truth: < −85, −85 to −75, −75 to −65,
/// ≥ −65: where the signal is weak, a scan hears it only on a strong fade.
constexpr std::array<double, 4> kEvalTruthLevelUpper_dbm = {-85.0, -75.0, -65.0, 1e300};

struct ErrorStats {
  std::size_t n = 0;
  double rmse_db = 0.0, mae_db = 0.0, bias_db = 0.0;
};

struct PredictorScore {
  std::string name;
  ErrorStats pooled;
  std::array<ErrorStats, 3> by_distance;         ///< kEvalBandUpper_m bands
  std::map<std::string, ErrorStats> by_network;  ///< network key → stats
  /// Prediction − truth at the same held-out scans (EvalOptions::truth only; n = 0 otherwise).
  ErrorStats vs_truth;
  std::array<ErrorStats, 3> vs_truth_by_distance;         ///< the same, by kEvalBandUpper_m band
  std::map<std::string, ErrorStats> vs_truth_by_network;  ///< the same, per network
  std::array<ErrorStats, 4> vs_truth_by_level;            ///< the same, by kEvalTruthLevelUpper_dbm
};

struct FoldSummary {
  std::string held_out;  ///< file name, or "time block k/N"
  std::size_t training_rows = 0, held_out_scans = 0, scored = 0;
};

struct EvalReport {
  std::string folds;  ///< "file", "time:N" or "in-sample"
  std::vector<FoldSummary> fold_summaries;
  std::vector<PredictorScore> scores;  ///< in EvalOptions::predictors order
  std::vector<std::string> notes;
};

/// Runs every fold. Fails with a clear reason on: fewer than two files with `file` folds, fewer
/// than N distinct times with `time:N`, an unknown predictor, `truth` asked for without a truth
/// file, a truth file that does not read or shares no network key with the survey, or no
/// held-out scan of a network that the training data also heard (nothing to score).
Result<EvalReport> evaluate_bake(const std::vector<std::filesystem::path>& files, const EvalOptions& options);

/// The report as a table (pooled, by distance band, and per network for the first predictor).
std::string format_eval(const EvalReport& report);
/// The report as JSON: {"folds", "fold_summaries": [..], "predictors": [{"name", "pooled":
/// {n, rmse_db, mae_db, bias_db}, "by_distance": {"0-10m": .., "10-30m": .., ">30m": ..},
/// "by_network": {key: ..}, and with a truth file "vs_truth": {..}, "vs_truth_by_distance": {..},
/// "vs_truth_by_network": {key: ..}, "vs_truth_by_level": {"<-85dBm", "-85..-75dBm", "-75..-65dBm",
/// ">=-65dBm"}}]}.
std::string eval_json(const EvalReport& report);

}  // namespace wifixr::assets
