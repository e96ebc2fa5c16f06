/// @brief The few scene-manifest fields the bake needs: origin, campus bounds, and the optional
/// `survey` block naming survey files and bake settings (so the app can bake on first run).
///
/// Reads only these fields and ignores the rest, so it works on any manifest version that has
/// them; scene/manifest.hpp remains the full parser. The `survey` block (all fields optional):
/// ```json
/// "survey": { "files": ["survey/session1_receiverA.csv", ...],   // relative to the manifest
///             "key": "ssid+channel", "cell_m": 2.0, "smoothing_m2": 100.0,
///             "max_accuracy_m": 25.0, "mask_distance_m": 30.0, "min_samples": 3 }
/// ```
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "assets/bake/bake.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

struct SceneBakeSettings {
  BakeArea area;                                    ///< origin + ENU rectangle of map.bounds
  std::vector<std::filesystem::path> survey_files;  ///< resolved against the manifest's folder
  std::optional<std::string> key;
  std::optional<double> cell_m, smoothing_m2, max_accuracy_m, mask_distance_m;
  std::optional<std::size_t> min_samples;
  std::optional<std::filesystem::path> layers;  ///< the manifest's "layers" (output default)
};

/// Errors name the file and the JSON field (e.g. "scene.json: origin.lat_deg: expected a number").
Result<SceneBakeSettings> read_scene_bake_settings(const std::filesystem::path& manifest);

}  // namespace wifixr::assets
