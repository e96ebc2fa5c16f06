/// @brief `import-campus`: any mix of footprints (GeoJSON, .osm), CityJSON models, a tree
/// inventory and a map image → a ready scene folder (scene.json, buildings.glb, tree.glb,
/// trees.csv, map image) that load_scene, `wifixr render` and the walkthrough open.
#pragma once

#include <cstddef>
#include <filesystem>
#include <glm/vec2.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "assets/import/building_tags.hpp"
#include "assets/import/crs.hpp"
#include "assets/import/footprints.hpp"
#include "assets/import/map_placement.hpp"
#include "assets/import/tree_inventory.hpp"
#include "assets/scene/manifest.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// How far from the scene origin an imported building may reach, metres: the ENU frame is a
/// tangent plane, good for a campus, not for a country.
inline constexpr double kMaxImportReachM = 20000.0;

/// Largest --margin-m accepted, metres.
inline constexpr double kMaxImportMarginM = 10000.0;

struct CampusImportOptions {
  std::vector<std::filesystem::path> geojson;   ///< RFC 7946 files
  std::vector<std::filesystem::path> osm;       ///< OpenStreetMap XML files
  std::vector<std::filesystem::path> cityjson;  ///< CityJSON 1.0/1.1 files
  std::optional<Crs> cityjson_crs;              ///< overrides metadata.referenceSystem
  /// CityJSON z (file units) that becomes the scene's ground; default: the lowest building vertex.
  std::optional<double> cityjson_ground_z;
  std::optional<std::filesystem::path> trees;  ///< tree inventory CSV
  TreeInventoryOptions tree_options;
  std::optional<std::filesystem::path> map_image;  ///< PNG/JPEG; needs map_bounds or world_file
  std::optional<GeoBounds> map_bounds;
  std::optional<std::filesystem::path> world_file;
  Crs world_file_crs = Crs::wgs84();
  std::optional<GeoPoint> origin;  ///< default: centre of the buildings' lat/lon box, height 0
  HeightRules heights;
  double margin_m = 50.0;  ///< ground (and tree bounds) beyond the buildings, without a map image
  int map_pixels = 2048;   ///< longer side of a rendered map
  std::string name;        ///< manifest name; default "Imported campus (N buildings)"
};

/// Ok, or the option ("--margin-m", "--origin", "--storey-m", "--default-height-m") and why:
/// margin 0..kMaxImportMarginM, origin latitude -90..90 / longitude -180..180 / height within
/// ±10 km, storey 0..100 m, default height 0..kMaxBuildingHeightM (both exclusive of 0).
/// import_campus() calls it first; the CLI calls it to exit with a usage error.
Status check_import_options(const CampusImportOptions& o);

struct CampusImportSummary {
  std::size_t buildings = 0;  ///< footprint features tagged building (≥ 1 polygon imported)
  std::size_t parts = 0;      ///< footprint features tagged building:part
  std::size_t polygons = 0;   ///< footprint polygons extruded
  std::size_t city_buildings = 0, city_parts = 0;  ///< CityJSON objects with triangles
  std::size_t triangles = 0;                       ///< in buildings.glb
  std::size_t trees = 0, trees_estimated = 0, trees_outside = 0;
  std::vector<RowError> tree_rows_rejected;
  std::filesystem::path trees_file;  ///< the inventory the rows are in
  std::vector<Skipped> skipped;      ///< everything left out, with reasons
  std::vector<std::string> notes;    ///< warnings: tags ignored, map placement error
  GeoPoint origin;
  EnuRect ground;          ///< the map quad in ENU metres
  GeoBounds bounds;        ///< the same in lat/lon
  std::string map_source;  ///< "rendered from footprints" or the image path
  std::filesystem::path manifest;
};

/// Imports and writes `out_dir/{scene.json, buildings.glb, tree.glb, trees.csv, map.png|.jpg}`
/// (each atomically, the manifest last). Whole-file problems (unreadable file, not JSON/XML,
/// unsupported CRS, CSV without coordinate columns, no building imported at all) are an Error;
/// per-feature and per-row problems are skipped and listed in the summary.
Result<CampusImportSummary> import_campus(const std::filesystem::path& out_dir,
                                          const CampusImportOptions& options);

}  // namespace wifixr::assets
