// @brief AbSwitch: surveyed vs what-if layers at the frame boundary.
#include "review/ab_switch.hpp"

#include "panel/planner_session.hpp"

namespace wifixr::app {

std::string what_if_text(const std::vector<assets::WhatIf>& changes) {
  std::string out;
  for (const auto& c : changes) out += (out.empty() ? "" : "; ") + assets::describe(c);
  return out;
}

void AbSwitch::planner_swapped(const ptf::WifiLayers& now, std::string what_if) {
  toggle_ = false;
  if (what_if.empty()) {
    b_.reset();
    what_if_.clear();
    showing_b_ = false;
    return;
  }
  b_ = now;
  what_if_ = std::move(what_if);
  showing_b_ = true;
}

std::string AbSwitch::label() const {
  return showing_b() ? "B: what-if " + what_if_ : std::string("A: as surveyed");
}

std::string AbSwitch::reason() const {
  return available() ? std::string() : std::string("no what-if to compare: make one on the Planner tab");
}

Result<bool> AbSwitch::apply(render::FrameRing& frames, render::VolumeRenderer& volume,
                             ptf::WifiLayers& layers, ptf::PtfParams& params) {
  if (!toggle_) return false;
  toggle_ = false;
  if (!b_) return false;
  const ptf::WifiLayers& next = showing_b_ ? a_ : *b_;
  ptf::PtfParams bound = params;
  rebind_networks(bound, layers, next);
  WIFIXR_TRY(ptf::validate_params(bound, next));
  WIFIXR_TRY(volume.set_layers(frames, next));
  layers = next;
  params = bound;
  showing_b_ = !showing_b_;
  return true;
}

}  // namespace wifixr::app
