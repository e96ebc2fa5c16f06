// @brief PanelController: the walkthrough's panel, laser pointer and probe behind three hooks.
//
// Per frame: filter_input() before locomotion (the trigger belongs to the panel while the ray
// is on it), update() after it (toggle, pointer, probe, one ImGui frame editing the PtfParams),
// record_atlas() once after FrameRing::begin(), record() per pass (per eye, or once for both
// eyes with multiview) after the volume pass.
//
// While the UI is off nothing is drawn and no ImGui frame runs. When toggled on, the panel is
// placed 0.8 m in front of the head (STAGE space) and stays there, moving with the stage when
// the user walks or teleports. The right aim ray shows as a beam; on the panel it is ImGui's
// mouse (trigger = left button), elsewhere it probes the ground/roofs and a label stands over
// the hit point. Geometry is kept in STAGE space and converted to ENU with the current
// StageFrame, so the panel keeps its size in tabletop mode.
//
// With a PlannerSession the panel has a Planner tab (panel_planner_tab.hpp), and while its "show
// access points" box is ticked every AP marker is drawn, UI shown or not: a pillar from the
// ground with a square head in the network's colour (at least the AP's height, and kept a few
// degrees tall at any distance) and a translucent ground disc of the position's 1σ radius
// (at least 1 m).
//
// The Slice tab (panel_slice_tab.hpp) is always there; its clip plane goes into the params in
// update() every frame, so it stays in force while the UI is hidden.
// With a Review tab (set_review), its pins and tape measure are drawn the same way, UI shown or
// not, and a trigger pulled while the ray is off the panel and meets the ground or a roof is the
// tab's tool's (a pin, a measure point) rather than nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "assets/scene/height_field.hpp"
#include "panel/panel_planner_tab.hpp"
#include "panel/panel_review_tab.hpp"
#include "panel/panel_slice_tab.hpp"
#include "panel/panel_ui.hpp"
#include "panel/planner_session.hpp"
#include "panel/pointer.hpp"
#include "panel/probe.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/overlay_renderer.hpp"
#include "xr/stage_frame.hpp"
#include "xr/xr_input.hpp"

namespace wifixr::app {

class PanelController {
 public:
  /// Observes `layers`, `buildings`, `frame` and `planner` (they must outlive this; `planner`
  /// may be null: no Planner tab, no markers).
  PanelController(render::VulkanContext& ctx, VkFormat color_format, VkFormat depth_format,
                  std::uint32_t frames_in_flight, const ptf::WifiLayers& layers,
                  const assets::HeightField& buildings, const assets::EnuFrame& frame,
                  PlannerSession* planner = nullptr);

  /// Drops the teleport button while last frame's ray was on the panel.
  void filter_input(InputFrame& in) const;
  /// Toggle, pointer, probe and the ImGui frame; edits `params` (they apply from this frame on).
  void update(const InputFrame& in, const StageFrame& stage, float dt_s, ptf::PtfParams& params);
  void record_atlas(render::FrameRing& frames);
  /// One pass: one view, or both eyes of a multiview target (views.size() == target.layers).
  void record(render::FrameRing& frames, std::span<const render::View> views,
              const render::RenderTargetRef& target);

  /// The scene's user PTF library for the panel's "PTF files" tab (observed; null: no tab).
  void set_ptf_library(ptf::PtfLibrary* library) { ui_.set_ptf_library(library); }
  /// The "Comfort" tab (panel_comfort_tab.hpp; observed; null: no tab).
  void set_comfort_tab(ComfortTab* tab) { ui_.set_comfort_tab(tab); }

  [[nodiscard]] bool shown() const { return shown_; }
  [[nodiscard]] const std::optional<ProbeReading>& probe() const { return probe_; }
  [[nodiscard]] PlannerTab& planner_tab() { return planner_tab_; }
  /// The Slice tab: the height slice's settings for the frame's passes, the clip plane that
  /// update() writes into the params every frame (UI shown or not).
  [[nodiscard]] SliceTab& slice_tab() { return slice_tab_; }
  /// Adds the "Review" tab over `context` (panel_review_tab.hpp); its pin and tape markers are
  /// drawn from then on, UI shown or not, and a trigger pulled off the panel on a surface goes
  /// to its tool.
  void set_review(const ReviewContext& context) {
    review_tab_.set_context(context);
    ui_.set_review_tab(&review_tab_);
  }
  [[nodiscard]] ReviewTab& review_tab() { return review_tab_; }

 private:
  const ptf::WifiLayers& layers_;
  const assets::HeightField& buildings_;
  const assets::EnuFrame& frame_;
  PanelUi ui_;
  PlannerSession* planner_;
  PlannerTab planner_tab_;
  SliceTab slice_tab_;
  ReviewTab review_tab_;
  render::OverlayRenderer overlay_;
  bool shown_ = false;
  bool on_panel_ = false;
  PanelPlacement placement_;
  PointerMemory pointer_memory_;
  std::optional<ProbeReading> probe_;
  ImDrawData* draw_ = nullptr;
  std::vector<render::OverlayQuad> quads_;

  void add_markers(glm::vec3 head_enu, float ground_z_m, const ptf::PtfParams& params);
};

}  // namespace wifixr::app
