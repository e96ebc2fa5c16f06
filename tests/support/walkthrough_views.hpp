/// @brief The eyes of a captured simulator walkthrough, and the same eyes rendered offline with the
/// app's own passes, for the tests that compare the two (stereo walk, panel, PTF panel, planner).
///
/// Frames: a capture's view JSON (`frame_NNNNNN.json` → layers[0].views[eye]) gives the eye pose in
/// the stage frame (metres, OpenXR y-up) and its FOV (radians); the app's trace (`trace.jsonl`, one
/// line a frame) gives where the stage stood on the campus (ENU) at that frame.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/scene/scene.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/slice_renderer.hpp"
#include "render/view.hpp"
#include "render/volume_renderer.hpp"
#include "xr/stage_frame.hpp"

namespace wifixr::test {

/// One captured eye: pose in the stage frame and FOV.
struct CapturedEye {
  glm::vec3 pos_stage{0.0f};                    ///< metres
  glm::quat rot_stage{1.0f, 0.0f, 0.0f, 0.0f};  ///< view → stage
  render::Fov fov;                              ///< radians
};

inline CapturedEye captured_eye(const nlohmann::json& view) {
  const auto& p = view["pose"]["position_m"];
  const auto& q = view["pose"]["orientation_xyzw"];
  const auto& f = view["fov_rad"];
  CapturedEye e;
  e.pos_stage = {p[0].get<float>(), p[1].get<float>(), p[2].get<float>()};
  e.rot_stage = glm::quat(q[3].get<float>(), q[0].get<float>(), q[1].get<float>(), q[2].get<float>());
  e.fov = {f["left"].get<float>(), f["right"].get<float>(), f["up"].get<float>(), f["down"].get<float>()};
  return e;
}

/// The stage placement the app traced for `frame`, or nothing when the trace has no such line.
inline std::optional<app::StageFrame> traced_stage(const std::filesystem::path& trace_jsonl, int frame) {
  std::ifstream trace(trace_jsonl);
  std::optional<app::StageFrame> stage;
  for (std::string line; std::getline(trace, line);) {
    const nlohmann::json t = nlohmann::json::parse(line);
    if (t["frame"].get<int>() != frame) continue;
    app::StageFrame s;
    s.origin_enu_m = {t["origin_enu_m"][0].get<float>(), t["origin_enu_m"][1].get<float>(),
                      t["origin_enu_m"][2].get<float>()};
    s.yaw_rad = glm::radians(t["yaw_deg"].get<float>());
    s.scale = t["scale"].get<float>();
    stage = s;
  }
  return stage;
}

/// The view the app renders for an eye at `pos_stage` looking along `rot_stage` on `stage`
/// (near plane 5 cm of stage, as the app's).
inline render::View stage_eye_view(const app::StageFrame& stage, glm::vec3 pos_stage, glm::quat rot_stage,
                                   const render::Fov& fov) {
  return render::make_view(stage.to_enu(XrVector3f{pos_stage.x, pos_stage.y, pos_stage.z}),
                           stage.to_enu(XrQuaternionf{rot_stage.x, rot_stage.y, rot_stage.z, rot_stage.w}),
                           fov, 0.05f * stage.scale);
}

/// Square eyes of `eye_px` rendered offline with the app's passes (scene, then the height slice
/// when given, then volume in the march the app's default `--volume-resolution auto` picks: half
/// resolution while the eye is inside the volume box; no overlay). One volume renderer, whose layers are
/// swapped as the app swaps them (VolumeRenderer::set_layers). Holds `ctx`; the scene and layers must outlive
/// it.
class OfflineEyes {
 public:
  OfflineEyes(render::VulkanContext& ctx, const assets::Scene& scene, const ptf::WifiLayers& layers,
              int eye_px)
      : scene_pass_(ctx, scene),
        volume_(render::VolumeRenderer::create(ctx, layers)),
        slice_(ctx),
        target_(ctx, {std::uint32_t(eye_px), std::uint32_t(eye_px)}),
        frames_(ctx),
        shown_(&layers) {}

  /// RGBA8 pixels of `view` with `params`, drawing `layers` (default: those shown last); empty
  /// (and a test failure) when the volume renderer could not be made.
  std::vector<std::uint8_t> render(const render::View& view, const ptf::PtfParams& params,
                                   const ptf::WifiLayers* layers = nullptr,
                                   const render::SliceSettings* slice = nullptr) {
    EXPECT_TRUE(volume_.ok()) << (volume_.ok() ? "" : volume_.error().message());
    if (!volume_.ok()) return {};
    frames_.begin();
    if (layers && layers != shown_) {
      EXPECT_TRUE((*volume_)->set_layers(frames_, *layers).ok());
      shown_ = layers;
    }
    scene_pass_.record(frames_, view, target_.ref());
    if (slice) slice_.record(frames_, view, target_.ref(), **volume_, params, *slice);  // as the app's
    (*volume_)->record(frames_, view, target_.ref(), params,
                       render::walking_shells_mode(std::span(&view, 1), *shown_, params));
    frames_.submit();
    frames_.wait_all();
    return target_.read_color().pixels;
  }

 private:
  render::SceneRenderer scene_pass_;
  Result<std::unique_ptr<render::VolumeRenderer>> volume_;
  render::SliceRenderer slice_;
  render::OffscreenTarget target_;
  render::FrameRing frames_;
  const ptf::WifiLayers* shown_;
};

}  // namespace wifixr::test
