// @brief PanelController: input → pointer/probe → ImGui → overlay quads.
#include "panel/panel_controller.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

namespace wifixr::app {

namespace {
constexpr float kBeamLengthM = 40.0f;  ///< stage metres drawn when the ray meets nothing
constexpr float kBeamWidthM = 0.004f;
const glm::vec3 kBeamColor{1.0f, 0.25f, 0.1f};
const glm::vec3 kMarkerColor{1.0f, 0.95f, 0.2f};
// AP markers, per metre from the head: pillar width, head square size, least pillar height.
constexpr float kMarkerWidth = 0.004f, kMarkerHead = 0.03f, kMarkerRise = 0.06f;

glm::vec3 enu(const StageFrame& stage, glm::vec3 p) {
  return stage.to_enu(XrVector3f{p.x, p.y, p.z});
}
}  // namespace

PanelController::PanelController(render::VulkanContext& ctx, VkFormat color_format, VkFormat depth_format,
                                 std::uint32_t frames_in_flight, const ptf::WifiLayers& layers,
                                 const assets::HeightField& buildings, const assets::EnuFrame& frame,
                                 PlannerSession* planner)
    : layers_(layers),
      buildings_(buildings),
      frame_(frame),
      planner_(planner),
      planner_tab_(planner),
      overlay_(ctx, ui_.context(), {std::uint32_t(kAtlasPx.x), std::uint32_t(kAtlasPx.y)}, color_format,
               depth_format, frames_in_flight) {
  if (planner_) ui_.set_planner_tab(&planner_tab_);
  ui_.set_slice_tab(&slice_tab_);
}

void PanelController::add_markers(glm::vec3 head_enu, float ground_z_m, const ptf::PtfParams& params) {
  for (const ApMarker& m : planner_->markers()) {
    glm::vec3 color(0.8f);
    for (std::size_t i = 0; i < layers_.networks.size() && int(i) < params.network_count; ++i)
      if (layers_.networks[i].name == m.network) color = glm::vec3(params.networks[i].color);
    const glm::vec3 base(m.position_enu_m.x, m.position_enu_m.y, ground_z_m);
    const float distance = std::max(1.0f, glm::length(m.position_enu_m - head_enu));
    const glm::vec3 top(base.x, base.y, std::max(m.position_enu_m.z, ground_z_m + kMarkerRise * distance));
    quads_.push_back(
        render::facing_ribbon(base, top, std::max(0.15f, kMarkerWidth * distance), head_enu, color));
    quads_.push_back(render::facing_square(top, std::max(0.5f, kMarkerHead * distance), head_enu, color));
    const float r = std::max(1.0f, m.uncertainty_m);
    render::OverlayQuad disc;
    disc.corner_enu_m = base + glm::vec3(-r, r, 0.05f);
    disc.right_enu_m = {2.0f * r, 0.0f, 0.0f};
    disc.down_enu_m = {0.0f, -2.0f * r, 0.0f};
    disc.color = color;
    disc.alpha = 0.35f;
    disc.disc = true;
    quads_.push_back(disc);
  }
}

void PanelController::filter_input(InputFrame& in) const {
  if (shown_ && on_panel_) in.teleport = false;
}

void PanelController::update(const InputFrame& in, const StageFrame& stage, float dt_s,
                             ptf::PtfParams& params) {
  if (in.panel_pressed) {
    shown_ = !shown_;
    if (shown_)
      placement_ = place_in_front(in.head_position, in.head_orientation * glm::vec3(0.0f, 0.0f, -1.0f));
  }
  quads_.clear();
  draw_ = nullptr;
  probe_.reset();
  on_panel_ = false;
  const glm::vec3 head_enu = enu(stage, in.head_position);
  const glm::vec3 view_enu =
      enu(stage, in.head_position + in.head_orientation * glm::vec3(0.0f, 0.0f, -1.0f));
  slice_tab_.set_head(head_enu, view_enu - head_enu, stage.scale);
  params.clip_plane_enu = slice_tab_.clip_plane();
  if (planner_ && planner_tab_.markers_shown() && planner_->ready())
    add_markers(head_enu, params.ground_z_m, params);
  review_tab_.add_markers(quads_, head_enu);
  if (!shown_) return;

  const bool aim = in.aim_valid[1];
  const glm::vec3 origin = in.aim_position[1];
  const glm::vec3 dir = glm::normalize(in.aim_orientation[1] * glm::vec3(0.0f, 0.0f, -1.0f));
  const auto hit = aim ? hit_panel(placement_, glm::vec2(kPanelPx), origin, dir) : std::nullopt;
  const bool pulled_off_panel = aim && in.point && !pointer_memory_.trigger && !hit;  // a Review tool's click
  const PointerState pointer = pointer_state(hit, aim && in.point, pointer_memory_);
  on_panel_ = pointer.on_panel;

  std::optional<glm::vec3> end_enu;
  if (hit) {
    end_enu = enu(stage, origin + hit->distance_m * dir);
  } else if (aim) {
    const glm::vec3 o = enu(stage, origin);
    const glm::vec3 d = glm::normalize(enu(stage, origin + dir) - o);
    if (auto ground = ray_hit_ground(o, d, buildings_, params.ground_z_m)) {
      end_enu = *ground;
      probe_ = probe_at(*ground, layers_, params, frame_,
                        buildings_.height_at(ground->x, ground->y) > params.ground_z_m);
    }
  }
  if (probe_) {
    planner_tab_.set_probe_point(probe_->point_enu_m);
    slice_tab_.set_probe_point(probe_->point_enu_m);
    if (pulled_off_panel) review_tab_.surface_click(*probe_, layers_);
  }
  draw_ = ui_.frame(dt_s, pointer, true, params, layers_, probe_ ? &*probe_ : nullptr);
  params.clip_plane_enu = slice_tab_.clip_plane();  // a click this frame applies this frame

  // Panel quad (textured from the atlas's panel rectangle).
  const glm::vec3 tl = placement_.top_left();
  render::OverlayQuad& panel = quads_.emplace_back();
  panel.corner_enu_m = enu(stage, tl);
  panel.right_enu_m = enu(stage, tl + placement_.size_m.x * placement_.right) - panel.corner_enu_m;
  panel.down_enu_m = enu(stage, tl - placement_.size_m.y * placement_.up) - panel.corner_enu_m;
  panel.textured = true;
  panel.uv = {0.0f, 0.0f, float(kPanelPx.x) / float(kAtlasPx.x), float(kPanelPx.y) / float(kAtlasPx.y)};

  if (probe_) {
    // The label stands over the hit point, facing the head, a constant ~20° wide.
    const float distance = glm::length(probe_->point_enu_m - head_enu);
    const float width = 0.35f * distance, height = width * float(kLabelPx.y) / float(kLabelPx.x);
    const glm::vec3 centre = probe_->point_enu_m + glm::vec3(0.0f, 0.0f, 0.6f * height + 0.02f * distance);
    render::OverlayQuad& label = quads_.emplace_back();
    label = render::facing_square(centre, 1.0f, head_enu, glm::vec3(1.0f));
    label.corner_enu_m = centre - 0.5f * width * glm::normalize(label.right_enu_m) -
                         0.5f * height * glm::normalize(label.down_enu_m);
    label.right_enu_m = width * glm::normalize(label.right_enu_m);
    label.down_enu_m = height * glm::normalize(label.down_enu_m);
    label.textured = true;
    label.uv = {float(kLabelOriginPx.x) / float(kAtlasPx.x), float(kLabelOriginPx.y) / float(kAtlasPx.y),
                float(kLabelOriginPx.x + kLabelPx.x) / float(kAtlasPx.x),
                float(kLabelOriginPx.y + kLabelPx.y) / float(kAtlasPx.y)};
  }
  if (aim) {
    const glm::vec3 from = enu(stage, origin);
    const glm::vec3 to = end_enu ? *end_enu : enu(stage, origin + kBeamLengthM * dir);
    quads_.push_back(render::facing_ribbon(from, to, kBeamWidthM * stage.scale, head_enu, kBeamColor));
    if (end_enu) {
      const float size = std::max(0.01f * stage.scale, 0.012f * glm::length(*end_enu - head_enu));
      quads_.push_back(render::facing_square(*end_enu, size, head_enu, kMarkerColor));
    }
  }
}

void PanelController::record_atlas(render::FrameRing& frames) {
  // Markers alone (UI hidden) still need the atlas in its sampled layout: record a cleared one.
  if (draw_ || !quads_.empty()) overlay_.record_atlas(frames, draw_);
}

void PanelController::record(render::FrameRing& frames, std::span<const render::View> views,
                             const render::RenderTargetRef& target) {
  if (!quads_.empty()) overlay_.record(frames, views, target, quads_);
}

}  // namespace wifixr::app
