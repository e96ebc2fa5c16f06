// @brief default_scene_volume: layers (baked or analytic) and validated PTF settings.
#include "scene_volume.hpp"

#include "assets/bake/layers.hpp"
#include "ptf/analytic_layers.hpp"
#include "ptf/ptf_settings.hpp"
#include "render/baked_layers_input.hpp"

namespace wifixr::app {

Result<SceneVolume> default_scene_volume(const assets::Scene& scene) {
  SceneVolume v;
  if (scene.manifest.layers) {
    const std::string where = scene.manifest.layers->string();
    WIFIXR_TRY_ASSIGN(const auto baked, assets::read_layers(*scene.manifest.layers));
    WIFIXR_TRY(assets::check_layers_origin(baked, scene.manifest.origin, where));
    std::vector<std::string> select;
    for (std::size_t i = 0; i < baked.layers.size() && i < std::size_t(ptf::kMaxNetworks); ++i)
      select.push_back(std::to_string(i));
    WIFIXR_TRY_ASSIGN(v.layers, render::layers_from_bake(baked, select, where));
    v.source = "baked layers " + where;
  } else {
    v.layers = ptf::default_campus_networks();
    v.source = "analytic demo networks (the scene names no baked layers)";
  }
  v.params = ptf::default_params(v.layers);
  const std::string where = scene.manifest.file.filename().string() + ": ptf";
  WIFIXR_TRY(ptf::apply_settings_json(v.params, scene.manifest.ptf_json, where));
  WIFIXR_TRY(ptf::check_covers(v.layers, glm::vec2(scene.map.corners_enu_m[0]),
                               glm::vec2(scene.map.corners_enu_m[2]), v.layers.cell_m));
  WIFIXR_TRY(ptf::validate_params(v.params, v.layers));
  return v;
}

}  // namespace wifixr::app
