// @brief OpenXR actions for the walkthrough: one action set, bindings for the common controllers.
//
// Actions (suggested for khr/simple_controller, oculus/touch_controller, valve/index_controller,
// htc/vive_controller, microsoft/motion_controller):
//   move      vector2f  left thumbstick (trackpad on Vive/WMR)       walk
//   turn      vector2f  right thumbstick                              snap turn (x), fly (y)
//   teleport  boolean   right A (Vive: right trackpad click; simple: right select)
//   tabletop  boolean   left X (Index: left A; Vive/simple/WMR: left menu)
//   reset     boolean   left Y (Index: left B)
//   aim       pose      both hands' aim poses (teleport arc, the panel's laser pointer, the
//                       hands' positions for world grab)
//   grab      float     world grab, per hand (held at ≥ 0.5): squeeze value (Touch, Index),
//                       right squeeze click only (Vive, WMR: the left grip is the panel's
//                       button there, so one-handed grab only); none on the simple controller
//   panel     boolean   show/hide the panel, pointer and probe: left menu (Touch), left thumbstick
//                       click (Index), left grip (Vive, WMR), left select (simple)
//   point     boolean   the pointer's "click": right trigger (Touch, Index, Vive, WMR), right
//                       select (simple, where it is also teleport: the panel takes it while the
//                       ray is on the panel)
// docs/PANEL.md lists the panel's controls per profile.
#pragma once

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>

#include "common/result.hpp"
#include "xr_handles.hpp"
#include "xr_includes.hpp"

namespace wifixr::app {

/// The state of every action for one frame (stage space for poses).
struct InputFrame {
  glm::vec2 move{0.0f}, turn{0.0f};
  bool teleport = false, tabletop_pressed = false, reset_pressed = false;
  bool panel_pressed = false;     ///< the panel button went down this frame
  bool point = false;             ///< the pointer's click (trigger) is held
  bool grab[2] = {false, false};  ///< each hand's grip is held (world grab; 0 left, 1 right)
  bool aim_valid[2] = {false, false};
  glm::vec3 aim_position[2]{};
  glm::quat aim_orientation[2]{glm::quat(1.0f, 0.0f, 0.0f, 0.0f), glm::quat(1.0f, 0.0f, 0.0f, 0.0f)};
  bool head_valid = false;
  glm::vec3 head_position{0.0f, 1.65f, 0.0f};
  glm::quat head_orientation{1.0f, 0.0f, 0.0f, 0.0f};

  /// The head's yaw about STAGE +y (radians, 0 facing −z, counter-clockwise positive).
  [[nodiscard]] float head_yaw_rad() const {
    const glm::vec3 forward = head_orientation * glm::vec3(0.0f, 0.0f, -1.0f);
    return std::atan2(-forward.x, -forward.z);
  }
};

/// Owns the action set, actions and action spaces of one session (destroyed with it).
class XrInput {
 public:
  /// Creates the actions, suggests the bindings and attaches the set to `session`.
  static Result<std::unique_ptr<XrInput>> create(XrInstance instance, XrSession session);
  XrInput(const XrInput&) = delete;
  XrInput& operator=(const XrInput&) = delete;

  /// Syncs actions (harmless when not focused: states read as inactive) and reads everything.
  Result<InputFrame> poll(XrSpace app_space, XrSpace view_space, XrTime time);

 private:
  XrInput(XrInstance instance, XrSession session) : instance_(instance), session_(session) {}
  Status create_actions();
  Status suggest_bindings();
  Status attach();
  Status path(const char* p, XrPath& out) const;
  Status read_buttons(InputFrame& f);
  XrInstance instance_;
  XrSession session_;
  ActionSetOwner set_;  ///< its actions die with it
  XrAction move_ = XR_NULL_HANDLE, turn_ = XR_NULL_HANDLE, teleport_ = XR_NULL_HANDLE,
           tabletop_ = XR_NULL_HANDLE, reset_ = XR_NULL_HANDLE, aim_ = XR_NULL_HANDLE,
           panel_ = XR_NULL_HANDLE, point_ = XR_NULL_HANDLE, grab_ = XR_NULL_HANDLE;
  XrPath hands_[2]{};
  SpaceOwner aim_space_[2];
  bool tabletop_was_ = false, reset_was_ = false, panel_was_ = false;
};

}  // namespace wifixr::app
