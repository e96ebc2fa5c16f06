// @brief load_scene: the manifest plus every file it names, all-or-nothing.
#include "assets/scene/scene.hpp"

#include <string>

#include "assets/scene/gltf_mesh.hpp"

namespace wifixr::assets {

namespace {
constexpr std::size_t kListedRejects = 5;
}

Result<Scene> load_scene(const std::filesystem::path& manifest_path) {
  Scene scene;
  WIFIXR_TRY_ASSIGN(scene.manifest, load_manifest(manifest_path));
  const SceneManifest& m = scene.manifest;
  scene.frame = EnuFrame(m.origin);

  WIFIXR_TRY_ASSIGN(scene.buildings, load_gltf_mesh(m.buildings_gltf));

  WIFIXR_TRY_ASSIGN(scene.map.image, load_image(m.map_image));
  const GeoBounds& b = m.map_bounds;
  const double h = m.origin.height_m;
  const GeoPoint corners[4] = {{b.south_deg, b.west_deg, h},
                               {b.south_deg, b.east_deg, h},
                               {b.north_deg, b.east_deg, h},
                               {b.north_deg, b.west_deg, h}};
  for (int i = 0; i < 4; ++i) {
    glm::dvec3 p = scene.frame.to_enu(corners[i]);
    p.z = 0.0;  // the ground plane; Earth's curvature over a campus (< 8 cm) is ignored
    scene.map.corners_enu_m[std::size_t(i)] = glm::vec3(p);
  }

  WIFIXR_TRY_ASSIGN(scene.tree_model, load_gltf_mesh(m.tree_model));

  WIFIXR_TRY_ASSIGN(auto inventory, load_trees_csv(m.trees_csv, m.tree_columns, scene.frame));
  if (!inventory.rejected.empty()) {
    std::string reason = std::to_string(inventory.rejected.size()) + " of " +
                         std::to_string(inventory.rows_read) + " tree rows rejected: ";
    for (std::size_t i = 0; i < inventory.rejected.size() && i < kListedRejects; ++i) {
      if (i) reason += "; ";
      reason += "line " + std::to_string(inventory.rejected[i].line) + ": " + inventory.rejected[i].reason;
    }
    if (inventory.rejected.size() > kListedRejects) reason += "; ...";
    return fail(m.trees_csv.string(), reason);
  }
  scene.trees = std::move(inventory.trees);

  if (m.sky.cubemap) {
    std::array<Rgba8Image, 6> faces;
    for (std::size_t i = 0; i < 6; ++i) {
      const auto& face_path = (*m.sky.cubemap)[i];
      WIFIXR_TRY_ASSIGN(auto face, load_image(face_path));
      if (face.width != face.height) return fail(face_path.string(), "cubemap face is not square");
      if (i > 0 && face.width != faces[0].width) {
        return fail(face_path.string(), "cubemap face size differs from the first face");
      }
      faces[i] = std::move(face);
    }
    scene.sky_cubemap = std::move(faces);
  }
  return scene;
}

}  // namespace wifixr::assets
