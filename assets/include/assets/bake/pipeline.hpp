/// @brief The whole user pipeline in one call: survey files → samples → networks → bake →
/// layers file (+ GeoTIFFs). `wifixr bake` and `wifixr simulate-survey --bake` both use it, so
/// the shipped default layers are made exactly as a user's would be.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "assets/bake/bake.hpp"
#include "assets/survey/networks.hpp"
#include "assets/survey/wigle_reader.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

struct PipelineOptions {
  SurveyReadOptions read;
  NetworkKey key = NetworkKey::kSsidChannel;
  NetworkFilter filter;
  BakeOptions bake;
  /// Area to grid. Absent: the samples' bounding box plus `margin_m`, origin at its centre.
  std::optional<BakeArea> area;
  double margin_m = 20.0;
  std::filesystem::path out;  ///< layers file (.wfl)
  std::optional<std::filesystem::path> geotiff_dir;
};

struct PipelineReport {
  Survey survey;  ///< what was read (summary via format_summary)
  std::size_t duplicates_merged = 0;
  std::size_t networks_total = 0;  ///< before filters
  std::size_t networks_baked = 0;
  std::vector<std::string> notes;  ///< skipped networks and why
  std::vector<std::filesystem::path> geotiffs;
};

/// The device name of each file of `survey` (its model, else its file name): bake/scans.hpp.
std::vector<std::string> survey_devices(const Survey& survey);

/// Runs the pipeline. Nothing is written unless the bake produced at least one layer; the
/// layers file and each GeoTIFF are written atomically. On failure `report` (if given) still
/// holds what was learnt so far (e.g. the survey summary) for the caller to print.
Result<BakedLayers> run_bake_pipeline(const std::vector<std::filesystem::path>& files,
                                      const PipelineOptions& options, PipelineReport* report = nullptr);

}  // namespace wifixr::assets
