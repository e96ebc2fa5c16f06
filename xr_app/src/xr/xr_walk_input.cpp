// @brief The walkthrough's per-frame input: controller actions → panel → locomotion → panel
// update and trace, and the planner's frame boundary.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "panel/planner_volume.hpp"
#include "walkthrough.hpp"
#include "xr_check.hpp"

namespace wifixr::app {

glm::vec3 Walkthrough::start_position_enu() const {
  const glm::vec3 look(scene_.manifest.view.look_at_enu_m);
  return {look.x, look.y, 0.0f};
}

Status Walkthrough::move_user(const XrFrameState& fs) {
  auto polled = live_->input->poll(live_->app_space.get(), live_->view_space.get(), fs.predictedDisplayTime);
  WIFIXR_TRY(polled);
  InputFrame& in = *polled;
  live_->panel->filter_input(in);
  LocomotionInput li;
  li.dt_s = std::min(0.1f, float(fs.predictedDisplayPeriod) * 1e-9f);
  li.move = in.move;
  li.turn = in.turn;
  li.teleport_aiming = in.teleport && in.aim_valid[1];
  li.aim_origin_stage = in.aim_position[1];
  li.aim_direction_stage = in.aim_orientation[1] * glm::vec3(0.0f, 0.0f, -1.0f);
  li.tabletop_pressed = in.tabletop_pressed;
  li.reset_pressed = in.reset_pressed;
  if (in.head_valid) {
    li.head_stage = in.head_position;
    li.head_yaw_stage_rad = in.head_yaw_rad();
  }
  for (int h = 0; h < 2; ++h) {
    li.grab.held[h] = in.grab[h] && in.aim_valid[h];
    li.grab.position_stage[h] = in.aim_position[h];
  }
  const ComfortSettings& comfort = comfort_tab_.settings();
  locomotion_->set_turning(comfort.smooth_turn, comfort.snap_turn_deg);
  fade_.filter(li, locomotion_->teleport_target().has_value(), comfort.teleport_fade);
  locomotion_->update(li);
  fade_.after_update(locomotion_->motion());
  stage_ = locomotion_->stage();
  live_->panel->update(in, stage_, li.dt_s, volume_.params);
  apply_review_requests(in);
  after_panel_update();
  shade_ = comfort_shade(locomotion_->motion(), comfort_tab_.settings(), fade_);
  head_enu_ = stage_.to_enu(XrVector3f{li.head_stage.x, li.head_stage.y, li.head_stage.z});
  if (trace_.enabled())
    trace_.begin_frame(report_.frames_total - 1, head_enu_, stage_, locomotion_->tabletop());
  return Ok{};
}

// The planner's frame boundary (after FrameRing::begin): a finished job's outcome is applied,
// and an accepted what-if's layers are drawn from this frame's passes on.
void Walkthrough::take_planner_layers() {
  const PlannerFrame pf =
      apply_planner_frame(*planner_, *live_->frames, *live_->volume_renderer, volume_.layers, volume_.params);
  const double upload_ms = pf.upload_ms;
  take_ab_layers(pf.swapped);  // the Review tab's A/B
  if (planner_->outcomes() == planner_outcomes_) return;
  planner_outcomes_ = planner_->outcomes();
  if (!options_.print_progress) return;
  if (planner_->last_failed())
    std::cout << "planner refused: " << planner_->message() << std::endl;
  else
    std::cout << "planner: " << planner_->message() << " (what-if " << std::lround(planner_->last_update_ms())
              << " ms, volume layers recorded in " << std::lround(upload_ms) << " ms)" << std::endl;
}

}  // namespace wifixr::app
