// @brief The WiFi volume a scene shows by default in the walkthrough (and its offline checks).
#pragma once

#include <string>

#include "assets/scene/scene.hpp"
#include "common/result.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"

namespace wifixr::app {

struct SceneVolume {
  ptf::WifiLayers layers;
  ptf::PtfParams params;  ///< defaults, then the manifest's "ptf" object; validated
  std::string source;     ///< "baked layers FILE" or "analytic demo networks"
};

/// The scene's baked layers (its first ptf::kMaxNetworks networks) or, when the manifest names
/// none, the analytic demo networks of the default campus. Fails with the file and reason on a
/// bad layers file, bad PTF settings, or a grid that does not cover the map.
Result<SceneVolume> default_scene_volume(const assets::Scene& scene);

}  // namespace wifixr::app
