// @brief The laser pointer's pure geometry: where the panel stands, where the right controller's
// aim ray meets it (a panel pixel: ImGui's mouse position), and the trigger as a mouse button.
//
// All positions here are in one frame chosen by the caller (the walkthrough uses STAGE space,
// OpenXR's y-up metres, so the panel keeps its size in tabletop mode). Panel pixels: x to the
// right, y down, (0, 0) at the panel's top-left corner, as ImGui counts them.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

namespace wifixr::app {

/// A flat rectangle facing its viewer: centre, unit right and up axes (orthogonal), size.
struct PanelPlacement {
  glm::vec3 centre_m{0.0f};
  glm::vec3 right{1.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  glm::vec2 size_m{0.6f, 0.6f};

  [[nodiscard]] glm::vec3 top_left() const {
    return centre_m - 0.5f * size_m.x * right + 0.5f * size_m.y * up;
  }
  /// The point of panel pixel `px` of a panel `pixels` wide/high (inverse of the hit mapping).
  [[nodiscard]] glm::vec3 point_at_pixel(glm::vec2 px, glm::vec2 pixels) const {
    return top_left() + (px.x / pixels.x) * size_m.x * right - (px.y / pixels.y) * size_m.y * up;
  }
};

/// The panel `distance_m` ahead of the head along its horizontal forward direction, `drop_m`
/// below eye height, upright and turned to face the head. y-up frame (OpenXR), forward = −z of
/// `head_forward` flattened; a head looking straight up/down uses −z.
PanelPlacement place_in_front(glm::vec3 head_m, glm::vec3 head_forward, float distance_m = 0.8f,
                              float drop_m = 0.15f, glm::vec2 size_m = {0.6f, 0.6f});

struct PanelHit {
  float distance_m = 0.0f;  ///< along the (unit) ray
  glm::vec2 pixel{0.0f};    ///< panel pixel, may be fractional
};

/// The aim ray (origin, unit direction) against the panel's front or back: the hit when the ray
/// meets the rectangle ahead of its origin, else nothing (parallel, behind, or outside).
std::optional<PanelHit> hit_panel(const PanelPlacement& panel, glm::vec2 pixels, glm::vec3 origin_m,
                                  glm::vec3 direction);

/// ImGui's mouse for one frame.
struct PointerState {
  bool on_panel = false;
  glm::vec2 pixel{0.0f};  ///< valid when on_panel
  bool button_down = false;
};

/// What the pointer remembers from the previous frame.
struct PointerMemory {
  bool trigger = false;  ///< the trigger was held
  bool button = false;   ///< ImGui's button was down
};

/// The pointer from a hit (or none) and the trigger, updating `memory`: the button goes down when
/// the trigger is pulled while on the panel and stays down while it is held (a slider drag may
/// leave the panel). A pull that begins off the panel never becomes a click when the ray then
/// sweeps onto it.
PointerState pointer_state(const std::optional<PanelHit>& hit, bool trigger, PointerMemory& memory);

}  // namespace wifixr::app
