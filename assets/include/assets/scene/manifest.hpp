/// @brief The scene manifest (JSON): what a campus is made of and where it is on Earth.
///
/// Format (all paths relative to the manifest's folder; documented in docs/SCENE_FORMAT.md):
/// ```json
/// { "format": "wifixr-scene", "version": 1,
///   "name": "College Park (generated)",
///   "origin": { "lat_deg": 38.9869, "lon_deg": -76.9426, "height_m": 0.0 },
///   "buildings": { "gltf": "buildings.glb" },
///   "map": { "image": "map.png",
///            "bounds": { "south_deg": .., "west_deg": .., "north_deg": .., "east_deg": .. } },
///   "trees": { "csv": "trees.csv", "model": "tree.glb",
///              "columns": { "lat": "lat", "lon": "lon", "height_m": "height_m",
///                           "crown_m": "crown_m", "rotation_deg": "rotation_deg" } },
///   "sky": { "sun_azimuth_deg": 135, "sun_elevation_deg": 45, "cubemap": null },
///   "layers": "wifi.layers",            // optional: baked WiFi layers (survey/bake issue)
///   "survey": { "files": ["survey/session1_receiverA.csv", ...],  // optional: what to bake
///               "key": "ssid+channel", "cell_m": 2.0, "smoothing_m2": 100.0,
///               "max_accuracy_m": 25.0, "mask_distance_m": 30.0, "min_samples": 3 },
///   "view": { "eye_enu_m": [x, y, z], "look_at_enu_m": [x, y, z], "fov_y_deg": 60 },
///   "ptf": { ... }                      // optional: default PTF settings, kept as raw JSON
/// }
/// ```
#pragma once

#include <array>
#include <filesystem>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// Geographic bounds of the map image: its top edge is north, left edge west.
struct GeoBounds {
  double south_deg = 0.0;
  double west_deg = 0.0;
  double north_deg = 0.0;
  double east_deg = 0.0;
};

/// Column names in the trees CSV. Empty optional columns are absent (defaults apply).
struct TreeColumns {
  std::string lat = "lat";
  std::string lon = "lon";
  std::string height_m = "height_m";          ///< required
  std::string crown_m = "crown_m";            ///< optional; default 0.6 × height
  std::string rotation_deg = "rotation_deg";  ///< optional; default 0 (about +z, from east toward north)
};

struct SkySettings {
  double sun_azimuth_deg = 135.0;  ///< clockwise from north, as a compass
  double sun_elevation_deg = 45.0;
  /// Six face images in Vulkan cube order (+x, −x, +y, −y, +z, −z) of the ENU frame; absent →
  /// procedural gradient with sun disc.
  std::optional<std::array<std::filesystem::path, 6>> cubemap;
};

struct ViewDefaults {
  glm::dvec3 eye_enu_m{0.0, -600.0, 300.0};
  glm::dvec3 look_at_enu_m{0.0, 0.0, 0.0};
  double fov_y_deg = 60.0;
};

/// The scene's user PTF (docs/PTF_GUIDE.md): a PTF file and/or a folder of *.ptf.glsl files,
/// watched for changes; `params_json` sets starting values ({"threshold_dbm": -67}).
struct UserPtfSettings {
  std::optional<std::filesystem::path> file;    ///< drawn first
  std::optional<std::filesystem::path> folder;  ///< listed in the panel
  std::string params_json = "{}";
};

/// The optional `survey` block: survey files (WiGLE/Kismet CSV) and bake settings, so an app can
/// bake the scene's `layers` on first run (assets/bake/scene_bake.hpp). Absent settings take the
/// bake's defaults.
struct SurveyBakeSettings {
  std::vector<std::filesystem::path> files;  ///< resolved against the manifest's folder; at least one
  std::optional<std::string> key;            ///< "ssid", "ssid+channel" or "bssid"
  std::optional<double> cell_m;              ///< grid cell side, metres, (0, 100]
  std::optional<double> smoothing_m2;        ///< spline smoothing, m², >= 0
  std::optional<double> max_accuracy_m;      ///< drop samples with worse GPS accuracy, metres
  std::optional<double> mask_distance_m;     ///< confidence mask distance, metres
  std::optional<int> min_samples;            ///< networks with fewer samples are skipped
};

/// A parsed manifest. Paths are already resolved against the manifest's folder.
struct SceneManifest {
  std::filesystem::path file;  ///< the manifest itself
  std::string name;
  GeoPoint origin;
  std::filesystem::path buildings_gltf;
  std::filesystem::path map_image;
  GeoBounds map_bounds;
  std::filesystem::path trees_csv;
  std::filesystem::path tree_model;
  TreeColumns tree_columns;
  SkySettings sky;
  std::optional<std::filesystem::path> layers;
  std::optional<SurveyBakeSettings> survey;
  ViewDefaults view;
  std::string ptf_json = "{}";  ///< raw JSON object of default PTF settings (ptf/ parses it)
  UserPtfSettings user_ptf;
};

/// Parses and validates a manifest. Every error names the file and the JSON field path
/// (e.g. `scene.json: map.bounds.north_deg: required field missing` or `...: expected a number,
/// got string`). Does not open the referenced files (load_scene does).
Result<SceneManifest> load_manifest(const std::filesystem::path& path);

/// Serialises a manifest (paths written relative to `path`'s folder), atomically.
Status write_manifest(const std::filesystem::path& path, const SceneManifest& manifest);

}  // namespace wifixr::assets
