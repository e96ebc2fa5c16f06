// @brief Comfort: the user's comfort settings and the per-frame vignette and teleport fade.
//
// Pure logic (no Vulkan, no OpenXR); render::ComfortRenderer draws what this computes.
//   vignette: while walking, flying or smooth-turning, strength × min(1, max(speed / 3 m/s,
//             turn rate / 90°/s)) at the view's edge; exactly 0 at rest, under a world grab, on
//             the table, and for snap turns (an instant turn has no motion to feel);
//   fade:     a teleport's release is held back for kFadeS while the view fades to black (the
//             aim frozen as it was at the release), the jump lands on the black frame, then the
//             view fades back in over kFadeS. Off: the jump is immediate, as before.
#pragma once

#include "locomotion.hpp"
#include "render/comfort_renderer.hpp"

namespace wifixr::app {

/// The comfort part of the user's settings (user_settings.hpp persists it).
struct ComfortSettings {
  bool vignette = true;
  float vignette_strength = 0.7f;  ///< [0, 1]: the vignette's darkness at full speed
  bool teleport_fade = true;
  bool smooth_turn = false;     ///< false: snap turn, once per flick of the right stick
  float snap_turn_deg = 30.0f;  ///< [10, 90]
  bool operator==(const ComfortSettings&) const = default;
};

inline constexpr float kVignetteFullMps = 3.0f, kVignetteFullDps = 90.0f;
inline constexpr float kFadeS = 0.15f;

/// The vignette strength for one frame's motion (see the header comment).
float vignette_strength(const LocomotionMotion& motion, const ComfortSettings& settings);

/// The teleport fade's state machine, between the controllers and Locomotion.
class TeleportFade {
 public:
  /// Before Locomotion::update: holds a release back while fading out (rewrites `in`'s
  /// teleport_aiming and aim to the frozen release). `target_valid`: Locomotion has a landing
  /// spot now (from last frame's arc). `enabled`: the user's teleport_fade setting.
  void filter(LocomotionInput& in, bool target_valid, bool enabled);
  /// After Locomotion::update: starts the fade in when the jump landed.
  void after_update(const LocomotionMotion& motion);
  /// Black over the whole view, [0, 1], for this frame.
  [[nodiscard]] float fade() const;

 private:
  enum class Phase { kIdle, kOut, kIn };
  Phase phase_ = Phase::kIdle;
  float t_s_ = 0.0f;
  bool was_aiming_ = false;
  glm::vec3 aim_origin_{0.0f}, aim_direction_{0.0f, 0.0f, -1.0f};
};

/// The comfort pass's strengths for one frame.
inline render::ComfortShade comfort_shade(const LocomotionMotion& motion, const ComfortSettings& settings,
                                          const TeleportFade& fade) {
  return {vignette_strength(motion, settings), fade.fade()};
}

}  // namespace wifixr::app
