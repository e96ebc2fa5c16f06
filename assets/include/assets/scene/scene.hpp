/// @brief A loaded campus: everything the scene passes draw, in the ENU frame.
#pragma once

#include <array>
#include <filesystem>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "assets/scene/manifest.hpp"
#include "assets/scene/map_image.hpp"
#include "assets/scene/mesh.hpp"
#include "assets/scene/trees.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// The map quad on the ground (z = 0 in ENU): corners in the order south-west, south-east,
/// north-east, north-west, and the matching image uv (row 0 = north edge).
struct MapQuad {
  std::array<glm::vec3, 4> corners_enu_m{};
  Rgba8Image image;
};

/// Owns all CPU data of one campus. Built once by load_scene, read-only afterwards.
struct Scene {
  SceneManifest manifest;
  EnuFrame frame{GeoPoint{}};
  Mesh buildings;  ///< ENU metres
  MapQuad map;
  Mesh tree_model;  ///< model space: base at origin, unit height, unit crown diameter
  std::vector<TreeInstance> trees;
  std::optional<std::array<Rgba8Image, 6>> sky_cubemap;  ///< when the manifest names one
};

/// Loads the manifest and every file it names. Fails (naming the file and reason) on any
/// missing/corrupt file; a trees CSV with rejected rows fails too, listing the first rows by
/// line number, so a half-read inventory is never shown as the campus.
Result<Scene> load_scene(const std::filesystem::path& manifest_path);

}  // namespace wifixr::assets
