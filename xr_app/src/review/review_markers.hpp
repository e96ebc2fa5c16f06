// @brief The Review tab's world markers as overlay quads (render/overlay_renderer.hpp): pins (a
// pillar from the point with a square head in the category's colour and the pin's number above
// it), the tape measure (A, B, the line between and its length over the middle), and the
// seven-segment numbers both use (the overlay draws solid quads, so numbers are built from
// ribbons and need no text atlas: they are drawn whether the panel is shown or not).
//
// Frames: ENU metres; every size is kept a constant angle from `eye_enu_m` (at least a floor in
// metres), as PanelController's AP markers are. Pure geometry: no Vulkan.
#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "assets/analysis/pins.hpp"
#include "render/overlay_renderer.hpp"

namespace wifixr::app {

/// A pin category's marker colour: report.hpp's pin_colour (sRGB) as the overlay's linear RGB.
glm::vec3 pin_marker_colour(assets::PinCategory c);

/// Appends `text` (digits, '.', '-', ' '; other characters are skipped) as seven-segment glyphs
/// `height_m` tall, centred on `centre`, upright (ENU +z) and turned to face `eye`.
void append_segment_text(std::vector<render::OverlayQuad>& out, std::string_view text, glm::vec3 centre,
                         float height_m, glm::vec3 eye, glm::vec3 colour);

/// Appends pin number `number` (from 1) standing at `point_enu_m`.
void append_pin_marker(std::vector<render::OverlayQuad>& out, glm::vec3 point_enu_m, int number,
                       glm::vec3 colour, glm::vec3 eye);

/// Appends the tape: a square at A, and with B a square there, the line A–B and its length in
/// metres ("12.3") over the line's middle.
void append_tape(std::vector<render::OverlayQuad>& out, glm::vec3 a, const std::optional<glm::vec3>& b,
                 glm::vec3 eye);

}  // namespace wifixr::app
