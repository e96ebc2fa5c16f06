// @brief Panel placement, ray-panel intersection, trigger-as-button.
#include "panel/pointer.hpp"

#include <cmath>
#include <glm/geometric.hpp>

namespace wifixr::app {

PanelPlacement place_in_front(glm::vec3 head, glm::vec3 head_forward, float distance_m, float drop_m,
                              glm::vec2 size_m) {
  glm::vec3 forward(head_forward.x, 0.0f, head_forward.z);
  forward = glm::length(forward) > 1e-4f ? glm::normalize(forward) : glm::vec3(0.0f, 0.0f, -1.0f);
  PanelPlacement p;
  p.centre_m = head + distance_m * forward - glm::vec3(0.0f, drop_m, 0.0f);
  p.up = {0.0f, 1.0f, 0.0f};
  p.right = glm::normalize(glm::cross(forward, p.up));
  p.size_m = size_m;
  return p;
}

std::optional<PanelHit> hit_panel(const PanelPlacement& panel, glm::vec2 pixels, glm::vec3 origin,
                                  glm::vec3 dir) {
  const glm::vec3 normal = glm::cross(panel.right, panel.up);
  const float denom = glm::dot(dir, normal);
  if (std::abs(denom) < 1e-6f) return std::nullopt;
  const float t = glm::dot(panel.centre_m - origin, normal) / denom;
  if (!(t > 0.0f)) return std::nullopt;
  const glm::vec3 local = origin + t * dir - panel.top_left();
  const float u = glm::dot(local, panel.right) / panel.size_m.x;
  const float v = -glm::dot(local, panel.up) / panel.size_m.y;
  if (u < 0.0f || u > 1.0f || v < 0.0f || v > 1.0f) return std::nullopt;
  return PanelHit{t, {u * pixels.x, v * pixels.y}};
}

PointerState pointer_state(const std::optional<PanelHit>& hit, bool trigger, PointerMemory& memory) {
  PointerState s;
  s.on_panel = hit.has_value();
  if (hit) s.pixel = hit->pixel;
  const bool pulled_now = trigger && !memory.trigger;
  s.button_down = trigger && (memory.button || (pulled_now && s.on_panel));
  memory = {trigger, s.button_down};
  return s;
}

}  // namespace wifixr::app
