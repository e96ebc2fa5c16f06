// @brief World grab: the hands hold the campus and move, turn (yaw) and scale it, as review apps do.
//
// Pure logic over StageFrame (no OpenXR): hand positions are STAGE space (OpenXR y-up metres),
// the result is a new T_enu_stage. The world point under a grabbing hand (or, with both hands,
// under the point between them) when the grip went down stays under it:
//   one hand:   translation only (the world follows the hand in all three axes);
//   both hands: the ENU point under the start midpoint goes under the current midpoint, the
//               world turns about STAGE +y by the change of the hand-to-hand vector's yaw (its
//               horizontal direction), and its scale follows the change of the hands' distance
//               (hands apart → the world grows: StageFrame::scale, campus metres per stage metre,
//               shrinks), clamped to [min_scale, max_scale] (the walkthrough: 1:1 and the
//               tabletop factor). The midpoint stays fixed under any clamp.
// A change of which grips are held re-anchors at the current frame, so nothing jumps.
#pragma once

#include <glm/vec3.hpp>

#include "xr/stage_frame.hpp"

namespace wifixr::app {

/// The grab's input for one frame: which grips are held (0 left, 1 right) and where each hand
/// is (STAGE metres; ignored while its grip is up).
struct GrabHands {
  bool held[2] = {false, false};
  glm::vec3 position_stage[2]{};
};

/// One hand: the stage frame that keeps the ENU point under `from_stage` (in `start`) under
/// `to_stage` (scale and yaw unchanged).
StageFrame grab_one_hand(const StageFrame& start, glm::vec3 from_stage, glm::vec3 to_stage);

/// Both hands from (a0, b0) to (a, b), STAGE metres (see the header comment). When the hands
/// are closer than 1 cm (either time), the yaw and scale stay as in `start`.
StageFrame grab_two_hands(const StageFrame& start, glm::vec3 a0, glm::vec3 b0, glm::vec3 a, glm::vec3 b,
                          float min_scale, float max_scale);

/// The hand-to-hand vector's yaw about STAGE +y (radians, counter-clockwise seen from above:
/// +x is 0, −z (forward) is +π/2). This is also ENU yaw: StageFrame::yaw_rad turns the same way.
float horizontal_yaw_rad(glm::vec3 v);

class WorldGrab {
 public:
  /// Applies this frame's grips to `stage`; true while at least one grip is held (the caller
  /// then skips walking, turning and teleporting for the frame).
  bool update(const GrabHands& hands, StageFrame& stage, float min_scale, float max_scale);
  [[nodiscard]] bool active() const { return held_[0] || held_[1]; }

 private:
  bool held_[2] = {false, false};  ///< the grips held when anchored
  StageFrame anchor_stage_;
  glm::vec3 anchor_[2]{};
};

}  // namespace wifixr::app
