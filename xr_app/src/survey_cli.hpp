// @brief Shared pieces of the survey/bake subcommands: bake options on the command line, the
// terminal progress bar, and length parsing ("2m").
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "assets/bake/pipeline.hpp"

namespace wifixr::app {

/// Parses "2", "2.5", "2m", "2.5 m" as metres; nullopt otherwise (or when ≤ 0).
std::optional<double> parse_length_m(const std::string& text);

/// Bake settings as typed on the command line (strings where parsing gives a usage error).
struct BakeArgs {
  std::string key = "ssid+channel";
  std::string cell = "2m";
  std::string method = "bssid-kriging";
  bool no_device_offsets = false;
  bool no_non_detections = false;
  std::string hold = "auto";
  double smoothing_m2 = assets::BakeOptions{}.smoothing_m2;
  double bssid_reach_m = assets::ScanKrigingOptions{}.bssid_reach_m;
  bool trend = false;
  std::vector<std::string> ssid_globs;
  std::string band;
  std::vector<int> channels;
  std::size_t min_samples = 3;
  std::size_t top = 0;
  double max_accuracy_m = 25.0;
  double mask_m = 30.0;
  float clamp_min_dbm = -120.0f;
  float clamp_max_dbm = 0.0f;
  int threads = 2;
  double margin_m = 20.0;
};

/// A channel for listings: "6", or "?" when unknown (a sample's channel 0, from WiGLE's −1, 0 or
/// an empty Channel without a Frequency).
std::string channel_label(int channel);

/// Declares the bake options on `sub`, bound to `args`.
void add_bake_options(CLI::App& sub, BakeArgs& args);

/// Turns the typed settings into pipeline options; an Error here is a usage error (exit 2).
Result<assets::PipelineOptions> to_pipeline_options(const BakeArgs& args);

/// "networks 3/8 [######......] ETA 4 s" on stderr, redrawn in place; silent when stderr is
/// not a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  void update(std::size_t done, std::size_t total);
  void finish();

 private:
  std::string label_;
  bool tty_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

/// Runs the pipeline with a progress bar and prints the summary, notes and result.
/// Returns an ExitCode.
int run_and_report_bake(const std::vector<std::filesystem::path>& files, assets::PipelineOptions options);

}  // namespace wifixr::app
