// @brief The panel's Slice tab: the height slice (render/slice_renderer.hpp) and the volume's
// vertical clip plane (PtfParams::clip_plane_enu).
//
// Widgets (ids for PanelUi::widget_rect, panel pixels): "slice_on" (show the slice),
// "slice_height" (metres above the ground, 0–30), "slice_network" (−1 "strongest shown", else a
// network slot), "slice_opacity"; "slice_clip_on" (clip the volume), "slice_clip_pointer" (place
// the plane at the probe point), "slice_clip_head" (place it "slice_clip_distance" metres in
// front of the head), "slice_clip_distance", "slice_clip_flip" (hide the other side),
// "slice_message" (where the plane is, or why it was not moved).
//
// The clip plane is vertical, through a point, facing the head when placed: its normal is the
// head's horizontal view direction (ENU) at that moment, and the volume between the user and the
// plane is hidden (flip: the far side). It stays where it was placed (ENU) while the user walks
// round it. Ticking the clip with no plane placed yet places it in front of the head. Distances
// in front of the head are the user's metres: scaled by the stage scale in tabletop mode, so the
// plane lands where the user sees that distance.
#pragma once

#include <functional>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>

#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/slice_renderer.hpp"

namespace wifixr::app {

/// The plane through `point_enu_m` facing a viewer who looks along `view_dir_enu` (its
/// horizontal part): the PtfParams::clip_plane_enu that hides the viewer's side (the far side
/// when `flip`). Zero (no clip) when the view direction is vertical.
glm::vec4 clip_plane_facing(glm::vec3 point_enu_m, glm::vec3 view_dir_enu, bool flip);

class SliceTab {
 public:
  /// Draws the tab's widgets into the current ImGui window (inside BeginTabItem); `track(id)`
  /// records the last item's rectangle under `id`. `params`/`layers` name the networks.
  void draw(const std::function<void(const char*)>& track, const ptf::PtfParams& params,
            const ptf::WifiLayers& layers);

  /// The last place the laser met the ground or a roof (kept while the laser is on the panel).
  void set_probe_point(std::optional<glm::vec3> point_enu_m) {
    if (point_enu_m) probe_ = point_enu_m;
  }
  /// This frame's head (ENU position, view direction) and the stage scale (> 1: tabletop).
  void set_head(glm::vec3 head_enu_m, glm::vec3 view_dir_enu, float stage_scale) {
    head_ = head_enu_m;
    view_dir_ = view_dir_enu;
    stage_scale_ = stage_scale;
  }

  [[nodiscard]] const render::SliceSettings& slice() const { return slice_; }
  render::SliceSettings& slice() { return slice_; }
  /// What PtfParams::clip_plane_enu should hold this frame (zero while the clip is off).
  [[nodiscard]] glm::vec4 clip_plane() const;
  [[nodiscard]] bool clip_on() const { return clip_on_; }

  /// The controls' actions (the buttons call these; tests may too).
  void place_clip_at_pointer();
  void place_clip_in_front();
  void flip_clip() { flip_ = !flip_; }

 private:
  render::SliceSettings slice_;
  bool clip_on_ = false;
  bool flip_ = false;
  std::optional<glm::vec3> clip_point_;   ///< ENU; the plane's point
  glm::vec3 clip_dir_{0.0f, 1.0f, 0.0f};  ///< the head's view direction when it was placed
  float clip_distance_m_ = 10.0f;
  std::optional<glm::vec3> probe_;
  glm::vec3 head_{0.0f}, view_dir_{0.0f, 1.0f, 0.0f};
  float stage_scale_ = 1.0f;
  std::string message_;
};

}  // namespace wifixr::app
