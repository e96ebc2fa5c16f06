/// @brief Baking a scene's layers from its manifest: the bake area (origin + map bounds in ENU)
/// and the manifest's optional `survey` block (survey files + bake settings, parsed by
/// scene/manifest.hpp), so an app can bake the scene's `layers` on first run and reuse them after.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "assets/bake/bake.hpp"
#include "assets/bake/pipeline.hpp"
#include "assets/scene/manifest.hpp"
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

/// The ENU rectangle (in the manifest's origin frame) that covers the map bounds.
BakeArea scene_bake_area(const SceneManifest& manifest);

/// The bake settings of a manifest (load_manifest's errors: file and JSON field).
Result<SceneBakeSettings> read_scene_bake_settings(const std::filesystem::path& manifest);

/// Pipeline options for the manifest's survey block: defaults, then the block's settings, the
/// scene's area, and `layers` as the output. Fails when the manifest has no survey block or no
/// `layers` path.
Result<PipelineOptions> scene_pipeline_options(const SceneManifest& manifest);

/// What ensure_scene_layers did.
enum class SceneLayersState {
  kNoSurvey,  ///< the manifest names no survey: nothing to bake (layers may still be named)
  kCached,    ///< `layers` exists and is newer than every survey file and the manifest
  kBaked,     ///< baked now (atomically written)
};

/// Bakes the manifest's `layers` from its `survey` block when the layers file is missing or
/// older than a survey file or the manifest; otherwise leaves it alone. The layers file is
/// written atomically, so a concurrent or interrupted first run never leaves half a file.
/// `report`, when given, receives the pipeline's report of a bake.
Result<SceneLayersState> ensure_scene_layers(const SceneManifest& manifest, PipelineReport* report = nullptr);

}  // namespace wifixr::assets
