// @brief World grab: one- and two-handed stage-frame updates.
#include "world_grab.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace wifixr::app {

namespace {
glm::vec3 enu(const StageFrame& s, glm::vec3 p) {
  return s.to_enu(XrVector3f{p.x, p.y, p.z});
}
}  // namespace

float horizontal_yaw_rad(glm::vec3 v) {
  return std::atan2(-v.z, v.x);
}

StageFrame grab_one_hand(const StageFrame& start, glm::vec3 from_stage, glm::vec3 to_stage) {
  StageFrame out = start;
  out.origin_enu_m = enu(start, from_stage) - out.R_enu_stage() * (to_stage * out.scale);
  return out;
}

StageFrame grab_two_hands(const StageFrame& start, glm::vec3 a0, glm::vec3 b0, glm::vec3 a, glm::vec3 b,
                          float min_scale, float max_scale) {
  const glm::vec3 m0 = 0.5f * (a0 + b0), m = 0.5f * (a + b);
  const glm::vec3 d0 = b0 - a0, d = b - a;
  StageFrame out = start;
  const float len0 = glm::length(glm::vec2(d0.x, d0.z)), len = glm::length(glm::vec2(d.x, d.z));
  const float dist0 = glm::length(d0), dist = glm::length(d);
  if (dist0 > 0.01f && dist > 0.01f) {
    // Hands apart by k: the world looks k times bigger, so a stage metre holds 1/k campus metres.
    out.scale = std::clamp(start.scale * dist0 / dist, min_scale, max_scale);
    // The world turns with the hands: +Δ about STAGE +y is −Δ of the stage's yaw on the campus.
    if (len0 > 0.01f && len > 0.01f)
      out.yaw_rad = start.yaw_rad - (horizontal_yaw_rad(d) - horizontal_yaw_rad(d0));
  }
  out.origin_enu_m = enu(start, m0) - out.R_enu_stage() * (m * out.scale);
  return out;
}

bool WorldGrab::update(const GrabHands& hands, StageFrame& stage, float min_scale, float max_scale) {
  if (hands.held[0] != held_[0] || hands.held[1] != held_[1]) {  // re-anchor on any change
    held_[0] = hands.held[0];
    held_[1] = hands.held[1];
    anchor_stage_ = stage;
    anchor_[0] = hands.position_stage[0];
    anchor_[1] = hands.position_stage[1];
  }
  if (held_[0] && held_[1]) {
    stage = grab_two_hands(anchor_stage_, anchor_[0], anchor_[1], hands.position_stage[0],
                           hands.position_stage[1], min_scale, max_scale);
  } else if (held_[0] || held_[1]) {
    const int h = held_[0] ? 0 : 1;
    stage = grab_one_hand(anchor_stage_, anchor_[h], hands.position_stage[h]);
  }
  return active();
}

}  // namespace wifixr::app
