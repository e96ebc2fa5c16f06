// @brief generate_campus: plan → raster → trees → meshes/map → files (manifest written last).
#include "assets/generate/campus_generator.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "assets/scene/gltf_mesh.hpp"
#include "assets/scene/manifest.hpp"
#include "assets/scene/map_image.hpp"
#include "common/atomic_file.hpp"
#include "generate/campus_layout.hpp"

namespace wifixr::assets {

namespace {

Status check_options(const CampusOptions& o) {
  auto bad = [](const std::string& field, const std::string& why) {
    return fail("generate-campus: " + field, why);
  };
  if (!(std::abs(o.origin.lat_deg) <= 80.0)) return bad("origin latitude", "must lie within ±80°");
  if (!(std::abs(o.origin.lon_deg) <= 180.0)) return bad("origin longitude", "must lie within ±180°");
  if (!std::isfinite(o.origin.height_m)) return bad("origin height", "must be finite");
  if (!(o.size_m >= 300.0 && o.size_m <= 4000.0)) return bad("size", "must lie within [300, 4000] m");
  if (o.map_pixels < 256 || o.map_pixels > 8192) return bad("map size", "must lie within [256, 8192] pixels");
  if (o.building_count < 1 || o.building_count > 1000)
    return bad("building count", "must lie within [1, 1000]");
  if (o.tree_count < 0 || o.tree_count > 100000) return bad("tree count", "must lie within [0, 100000]");
  return Ok{};
}

std::string trees_csv(const campus::Layout& layout, const EnuFrame& frame) {
  std::string out = "id,species,lat,lon,height_m,crown_m,rotation_deg\n";
  char line[160];
  int id = 1;
  for (const auto& t : layout.trees) {
    const GeoPoint g = frame.to_geo({t.pos.x, t.pos.y, 0.0});
    std::snprintf(line, sizeof line, "%d,%s,%.8f,%.8f,%.1f,%.1f,%.0f\n", id++, t.species.c_str(), g.lat_deg,
                  g.lon_deg, t.height_m, t.crown_m, t.rotation_deg);
    out += line;
  }
  return out;
}

}  // namespace

SimulationOptions realistic_campus_survey(std::uint64_t seed) {
  SimulationOptions o = SimulationOptions::realistic();
  o.seed = seed;
  o.outdoor_ap_share = 0.4;
  o.entrance_ap_share = 0.3;
  o.sessions = 16;  // eight routes of 15 min, each walked by both phones
  o.session_s = 900.0;
  return o;
}

CampusOptions default_campus_options() {
  CampusOptions o;
  o.survey = true;
  return o;
}

Result<CampusSummary> generate_campus(const std::filesystem::path& out_dir, const CampusOptions& options) {
  WIFIXR_TRY(check_options(options));
  WIFIXR_TRY_ASSIGN(auto layout, campus::plan_campus(options.seed, options.size_m, options.building_count));
  WIFIXR_TRY(campus::plant_trees(options.seed, layout, options.tree_count));
  const campus::GroundRaster ground = campus::rasterize(layout, options.map_pixels);

  const EnuFrame frame(options.origin);
  const double half = layout.half_m;
  SceneManifest m;
  const CampusOptions defaults;
  if (options.origin.lat_deg == defaults.origin.lat_deg &&
      options.origin.lon_deg == defaults.origin.lon_deg) {
    m.name = "College Park campus (generated, seed " + std::to_string(options.seed) + ")";
  } else {
    char where[64];
    std::snprintf(where, sizeof where, "%.4f, %.4f", options.origin.lat_deg, options.origin.lon_deg);
    m.name = std::string("Synthetic campus at ") + where + " (generated, seed " +
             std::to_string(options.seed) + ")";
  }
  m.origin = options.origin;
  m.buildings_gltf = out_dir / "buildings.glb";
  m.map_image = out_dir / "map.png";
  m.trees_csv = out_dir / "trees.csv";
  m.tree_model = out_dir / "tree.glb";
  m.map_bounds.south_deg = frame.to_geo({0.0, -half, 0.0}).lat_deg;
  m.map_bounds.north_deg = frame.to_geo({0.0, half, 0.0}).lat_deg;
  m.map_bounds.west_deg = frame.to_geo({-half, 0.0, 0.0}).lon_deg;
  m.map_bounds.east_deg = frame.to_geo({half, 0.0, 0.0}).lon_deg;
  m.sky.sun_azimuth_deg = 200.0;  // early afternoon sun from the south-south-west
  m.sky.sun_elevation_deg = 40.0;
  // An elevated overview from the south-south-west, the whole campus in frame.
  m.view.eye_enu_m = {-0.5 * half, -1.7 * half, 0.95 * half};
  m.view.look_at_enu_m = {0.0, 0.0, 0.0};
  m.view.fov_y_deg = 55.0;

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail(out_dir.string(), "cannot create output folder: " + ec.message());
  WIFIXR_TRY(write_glb(m.buildings_gltf, campus::building_mesh(layout)));
  WIFIXR_TRY(write_glb(m.tree_model, campus::tree_model_mesh()));
  WIFIXR_TRY(write_png(m.map_image, campus::paint_map(layout, ground)));
  WIFIXR_TRY(write_file_atomic(m.trees_csv, trees_csv(layout, frame)));
  if (options.survey) {
    WIFIXR_TRY_ASSIGN(const auto geometry, generated_survey_campus(options));
    SimulationOptions so;
    so.seed = options.seed;
    if (options.realistic_survey) so = realistic_campus_survey(options.seed);
    WIFIXR_TRY_ASSIGN(const auto sim, simulate_survey(geometry, so, out_dir / "survey"));
    SurveyBakeSettings survey;
    survey.files = sim.csv_files;
    if (options.realistic_survey) survey.cell_m = kRealisticSurveyCellM;
    m.survey = survey;
    m.layers = out_dir / "wifi.layers";
  }
  const auto manifest_path = out_dir / "scene.json";
  WIFIXR_TRY(write_manifest(manifest_path, m));

  CampusSummary summary;
  summary.buildings = int(layout.buildings.size());
  summary.trees = int(layout.trees.size());
  summary.manifest = manifest_path;
  return summary;
}

}  // namespace wifixr::assets
