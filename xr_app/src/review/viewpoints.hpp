// @brief Saved viewpoints of the Review tab: where the user stood (the stage's pose on the
// campus, its scale and tabletop state), which networks were shown and every PTF parameter, so
// that "jump back" puts the review exactly where it was. Kept for the session (not on disk).
// Pure logic, no Vulkan (unit-tested directly).
//
// Frames: StageFrame (T_enu_stage: ENU metres, yaw about ENU +z, world units per stage metre).
// The head's own pose comes from tracking and is not saved: restoring the stage frame puts a head
// that stands where it stood at saving at the same ENU pose.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "xr/stage_frame.hpp"

namespace wifixr::app {

struct Viewpoint {
  StageFrame stage;                   ///< the stage's pose and scale at saving
  std::optional<StageFrame> walking;  ///< set in tabletop mode: the walking frame it returns to
  ptf::PtfParams params;              ///< every PTF parameter, shown networks included
  std::vector<std::string> networks;  ///< names of the layers `params` was bound to, in order
};

/// The viewpoint of the current state (`walking`: Locomotion's walking frame while in tabletop mode).
Viewpoint make_viewpoint(const StageFrame& stage, const std::optional<StageFrame>& walking,
                         const ptf::PtfParams& params, const ptf::WifiLayers& layers);

/// The params to restore from `vp` over the `layers` drawn now: all of `vp.params` when the layers
/// are the same networks (by name, in order); otherwise (an A/B toggle or a what-if since) every
/// parameter but the per-network ones, which stay `current`'s (they belong to other layers).
ptf::PtfParams restored_params(const Viewpoint& vp, const ptf::PtfParams& current,
                               const ptf::WifiLayers& layers);

/// "E 12.0 N -30.5, heading 45°, 1:1, 2 of 3 networks" (heading: the stage's yaw, clockwise from
/// north; "tabletop 1:500" in tabletop mode).
std::string viewpoint_summary(const Viewpoint& vp);

class Viewpoints {
 public:
  void add(Viewpoint vp) { list_.push_back(std::move(vp)); }
  /// False (nothing changes) for an index out of range.
  bool remove(std::size_t index);
  [[nodiscard]] const std::vector<Viewpoint>& list() const { return list_; }

 private:
  std::vector<Viewpoint> list_;
};

}  // namespace wifixr::app
