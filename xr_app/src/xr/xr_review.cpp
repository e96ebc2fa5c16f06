// @brief The walkthrough's Review tab hooks (issue 19): the scene's pin store, the tab's requests
// (go to a pin, save / jump back to a viewpoint) on Locomotion, and the A/B toggle's layer swaps.
#include <iostream>

#include "walkthrough.hpp"

namespace wifixr::app {

void Walkthrough::open_review() {
  // A broken file stays as it is: the store refuses to write and the tab shows why
  // (cmd_walkthrough also warns about it at start).
  pins_.emplace(assets::PinStore::open(assets::pins_path(scene_.manifest), scene_.frame));
  ab_ = std::make_unique<AbSwitch>(volume_.layers);
  viewpoints_ = Viewpoints::open(assets::pins_path(scene_.manifest).parent_path() / kViewpointsFileName);
  if (viewpoints_.load_error())
    std::cerr << "wifixr: warning: " << viewpoints_.load_error()->message()
              << " (the viewpoints file is left as it is; no viewpoint is saved to it)\n";
}

ReviewContext Walkthrough::review_context() {
  return ReviewContext{pins_ ? &*pins_ : nullptr, &viewpoints_, ab_.get(), planner_.get(), &scene_.frame};
}

// After the panel's frame: what the tab asked for that moves the user or reads the whole state.
void Walkthrough::apply_review_requests(const InputFrame& in) {
  ReviewTab& tab = live_->panel->review_tab();
  if (const auto r = tab.take_request()) {
    switch (r->kind) {
      case ReviewRequest::Kind::kGoToPin:
        locomotion_->jump_to(
            stage_facing(locomotion_->stage(), r->target_enu_m, in.head_position, in.head_yaw_rad()));
        tab.report("went to pin " + std::to_string(r->index + 1));
        break;
      case ReviewRequest::Kind::kSaveViewpoint:
        viewpoints_.add(make_viewpoint(locomotion_->stage(), locomotion_->walking_frame(), volume_.params,
                                       volume_.layers));
        tab.report("viewpoint " + std::to_string(viewpoints_.list().size()) +
                   " saved: " + viewpoint_summary(viewpoints_.list().back()));
        break;
      case ReviewRequest::Kind::kJumpToViewpoint:
        if (r->index < viewpoints_.list().size()) {
          const Viewpoint& vp = viewpoints_.list()[r->index];
          locomotion_->jump_to(vp.stage, vp.walking);
          const auto restored = restored_params(vp, volume_.params, volume_.layers);
          // A hand-edited file may hold settings the volume refuses: then only the place is restored.
          const Status valid =
              restored.ok() ? ptf::validate_params(*restored, volume_.layers) : restored.error();
          if (valid.ok()) volume_.params = *restored;
          tab.report("jumped to viewpoint " + std::to_string(r->index + 1) + ": " + viewpoint_summary(vp) +
                     (valid.ok() ? "" : " (PTF settings not restored: " + valid.error().message() + ")"));
        }
        break;
    }
    stage_ = locomotion_->stage();
  }
  print_review_log();
}

// The planner's frame boundary, after apply_planner_frame: B follows each accepted what-if, and a
// requested A/B toggle uploads the other layers before this frame's passes.
void Walkthrough::take_ab_layers(bool planner_swapped) {
  if (planner_swapped) ab_->planner_swapped(volume_.layers, what_if_text(planner_->changes()));
  const bool asked = ab_->toggle_pending();
  auto swapped = ab_->apply(*live_->frames, *live_->volume_renderer, volume_.layers, volume_.params);
  if (!asked) return;
  ReviewTab& tab = live_->panel->review_tab();
  tab.report(swapped.ok() ? "A/B shows " + ab_->label() : "A/B refused: " + swapped.error().message());
  print_review_log();
}

void Walkthrough::print_review_log() {
  for (const std::string& line : live_->panel->review_tab().take_log())
    if (options_.print_progress) std::cout << line << std::endl;
}

}  // namespace wifixr::app
