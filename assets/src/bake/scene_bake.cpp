// @brief Scene bake settings from the manifest, and the bake-once cache of a scene's layers.
#include "assets/bake/scene_bake.hpp"

#include <algorithm>
#include <system_error>

namespace wifixr::assets {

namespace fs = std::filesystem;

BakeArea scene_bake_area(const SceneManifest& m) {
  BakeArea a;
  a.origin = m.origin;
  const EnuFrame frame(m.origin);
  const GeoBounds& b = m.map_bounds;
  const auto sw = frame.to_enu({b.south_deg, b.west_deg, 0.0}),
             ne = frame.to_enu({b.north_deg, b.east_deg, 0.0});
  const auto nw = frame.to_enu({b.north_deg, b.west_deg, 0.0}),
             se = frame.to_enu({b.south_deg, b.east_deg, 0.0});
  a.min_x_m = std::min(sw.x, nw.x);
  a.max_x_m = std::max(ne.x, se.x);
  a.min_y_m = std::min(sw.y, se.y);
  a.max_y_m = std::max(ne.y, nw.y);
  return a;
}

Result<SceneBakeSettings> read_scene_bake_settings(const fs::path& path) {
  WIFIXR_TRY_ASSIGN(const auto m, load_manifest(path));
  SceneBakeSettings s;
  s.area = scene_bake_area(m);
  s.layers = m.layers;
  if (m.survey) {
    s.survey_files = m.survey->files;
    s.key = m.survey->key;
    s.cell_m = m.survey->cell_m;
    s.smoothing_m2 = m.survey->smoothing_m2;
    s.max_accuracy_m = m.survey->max_accuracy_m;
    s.mask_distance_m = m.survey->mask_distance_m;
    if (m.survey->min_samples) s.min_samples = static_cast<std::size_t>(*m.survey->min_samples);
  }
  return s;
}

Result<PipelineOptions> scene_pipeline_options(const SceneManifest& m) {
  const std::string where = m.file.string();
  if (!m.survey) return fail(where, "survey: the manifest names no survey files to bake");
  if (!m.layers)
    return fail(where, "layers: required when the manifest has a survey block (the bake's output)");
  PipelineOptions o;
  const SurveyBakeSettings& s = *m.survey;
  if (s.key) {
    auto key = parse_network_key(*s.key);
    if (!key) return fail(where + ": survey.key", "unknown network key '" + *s.key + "'");
    o.key = *key;
  }
  if (s.cell_m) o.bake.cell_m = *s.cell_m;
  if (s.smoothing_m2) o.bake.smoothing_m2 = *s.smoothing_m2;
  if (s.max_accuracy_m) o.read.max_accuracy_m = *s.max_accuracy_m;
  if (s.mask_distance_m) o.bake.mask_distance_m = *s.mask_distance_m;
  if (s.min_samples) o.bake.min_samples = static_cast<std::size_t>(*s.min_samples);
  o.area = scene_bake_area(m);
  o.out = *m.layers;
  return o;
}

Result<SceneLayersState> ensure_scene_layers(const SceneManifest& m, PipelineReport* report) {
  if (!m.survey) return SceneLayersState::kNoSurvey;
  WIFIXR_TRY_ASSIGN(const auto options, scene_pipeline_options(m));
  std::error_code ec;
  const fs::path& out = options.out;
  if (fs::is_regular_file(out, ec)) {
    const auto baked_at = fs::last_write_time(out, ec);
    bool fresh = !ec;
    std::vector<fs::path> inputs = m.survey->files;
    inputs.push_back(m.file);
    for (const auto& f : inputs) {
      std::error_code fe;
      const auto t = fs::last_write_time(f, fe);
      if (!fe && t > baked_at) fresh = false;
    }
    if (fresh) return SceneLayersState::kCached;
  }
  WIFIXR_TRY(run_bake_pipeline(m.survey->files, options, report));
  return SceneLayersState::kBaked;
}

}  // namespace wifixr::assets
