// @brief The Review tab's A/B toggle: the volume draws either the layers as surveyed (A: the
// walkthrough's layers at start) or the current what-if's (B: the planner's layers after its
// accepted changes), at the same place, so a fix is compared where it matters.
//
// The planner's swaps reach the volume through apply_planner_frame (panel/planner_volume.hpp);
// the walkthrough tells the switch about each one (planner_swapped), so B is always the last
// accepted what-if and a new what-if shows B. A toggle asked for on the panel (request_toggle)
// is applied at the next frame boundary (apply(): render thread, after FrameRing::begin and
// apply_planner_frame, before the volume's passes): the other layer set is uploaded and the PTF
// params re-bound to it by network name (rebind_networks), as the planner's swaps do.
// Not thread-safe: the frame thread owns it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "assets/analysis/what_if.hpp"
#include "common/result.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/frame_ring.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::app {

/// The changes as one line, each as assets::describe writes it, joined by "; " ("" for none): the
/// form Pin::what_if holds.
std::string what_if_text(const std::vector<assets::WhatIf>& changes);

class AbSwitch {
 public:
  /// `surveyed`: A, the layers the volume draws at start (copied).
  explicit AbSwitch(ptf::WifiLayers surveyed) : a_(std::move(surveyed)) {}

  /// The planner's swap just put `now` into the volume, the layers of `what_if` (its changes'
  /// what_if_text; "" after "undo all": the base again, and B is gone).
  void planner_swapped(const ptf::WifiLayers& now, std::string what_if);

  /// Whether there is a what-if to compare with (else the toggle is disabled: reason()).
  [[nodiscard]] bool available() const { return b_.has_value(); }
  [[nodiscard]] bool showing_b() const { return b_ && showing_b_; }
  /// "A: as surveyed" or "B: what-if <text>".
  [[nodiscard]] std::string label() const;
  /// Why the toggle is disabled ("" when it is not).
  [[nodiscard]] std::string reason() const;
  /// The what-if behind what the volume draws ("" when A is drawn).
  [[nodiscard]] std::string shown_what_if() const { return showing_b() ? what_if_ : std::string(); }

  /// Asks for the other layer set from the next apply() on; ignored while unavailable.
  void request_toggle() {
    if (available()) toggle_ = true;
  }
  [[nodiscard]] bool toggle_pending() const { return toggle_; }
  /// Performs a requested toggle (see the file comment): `layers` and `params` become the other
  /// set's. True when it swapped; a failure (the upload refused) leaves all three as they were.
  Result<bool> apply(render::FrameRing& frames, render::VolumeRenderer& volume, ptf::WifiLayers& layers,
                     ptf::PtfParams& params);

 private:
  ptf::WifiLayers a_;
  std::optional<ptf::WifiLayers> b_;
  std::string what_if_;
  bool showing_b_ = false;
  bool toggle_ = false;
};

}  // namespace wifixr::app
