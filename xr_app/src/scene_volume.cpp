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
    auto baked = assets::read_layers(*scene.manifest.layers);
    if (!baked.ok()) return baked.error();
    if (Status s = assets::check_layers_origin(*baked, scene.manifest.origin, where); !s.ok())
      return s.error();
    std::vector<std::string> select;
    for (std::size_t i = 0; i < baked->layers.size() && i < std::size_t(ptf::kMaxNetworks); ++i)
      select.push_back(std::to_string(i));
    auto converted = render::layers_from_bake(*baked, select, where);
    if (!converted.ok()) return converted.error();
    v.layers = std::move(converted).value();
    v.source = "baked layers " + where;
  } else {
    v.layers = ptf::default_campus_networks();
    v.source = "analytic demo networks (the scene names no baked layers)";
  }
  v.params = ptf::default_params(v.layers);
  const std::string where = scene.manifest.file.filename().string() + ": ptf";
  if (auto s = ptf::apply_settings_json(v.params, scene.manifest.ptf_json, where); !s.ok()) return s.error();
  if (auto s = ptf::check_covers(v.layers, glm::vec2(scene.map.corners_enu_m[0]),
                                 glm::vec2(scene.map.corners_enu_m[2]), v.layers.cell_m);
      !s.ok())
    return s.error();
  if (auto s = ptf::validate_params(v.params, v.layers); !s.ok()) return s.error();
  return v;
}

}  // namespace wifixr::app
