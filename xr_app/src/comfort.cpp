// @brief Comfort: vignette strength and the teleport fade's phases.
#include "comfort.hpp"

#include <algorithm>

namespace wifixr::app {

float vignette_strength(const LocomotionMotion& motion, const ComfortSettings& settings) {
  if (!settings.vignette) return 0.0f;
  const float amount = std::max(motion.linear_mps / kVignetteFullMps, motion.angular_dps / kVignetteFullDps);
  return std::clamp(settings.vignette_strength, 0.0f, 1.0f) * std::clamp(amount, 0.0f, 1.0f);
}

void TeleportFade::filter(LocomotionInput& in, bool target_valid, bool enabled) {
  const bool released = was_aiming_ && !in.teleport_aiming;
  was_aiming_ = in.teleport_aiming;
  if (phase_ == Phase::kIdle && released && target_valid && enabled) {
    phase_ = Phase::kOut;
    t_s_ = 0.0f;
    aim_origin_ = in.aim_origin_stage;
    aim_direction_ = in.aim_direction_stage;
  }
  if (phase_ == Phase::kIn) {
    t_s_ += in.dt_s;
    if (t_s_ >= kFadeS) phase_ = Phase::kIdle;
  }
  if (phase_ != Phase::kOut) return;
  t_s_ += in.dt_s;
  in.aim_origin_stage = aim_origin_;
  in.aim_direction_stage = aim_direction_;
  in.teleport_aiming = t_s_ < kFadeS;  // still aiming (frozen) until black: then Locomotion lands
}

void TeleportFade::after_update(const LocomotionMotion& motion) {
  if (phase_ == Phase::kOut && motion.teleported) {
    phase_ = Phase::kIn;
    t_s_ = 0.0f;
  } else if (phase_ == Phase::kOut && t_s_ >= kFadeS) {
    phase_ = Phase::kIdle;  // the target went away (a grab, or tabletop): no jump, no fade in
  }
}

float TeleportFade::fade() const {
  switch (phase_) {
    case Phase::kOut:
      return std::min(1.0f, t_s_ / kFadeS);
    case Phase::kIn:
      return std::max(0.0f, 1.0f - t_s_ / kFadeS);
    case Phase::kIdle:
      break;
  }
  return 0.0f;
}

}  // namespace wifixr::app
