// @brief Review markers: seven-segment numbers, pins, the tape.
#include "review/review_markers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "assets/analysis/report.hpp"

namespace wifixr::app {

namespace {
// Per metre from the eye: pillar width, head size, least pillar height, number height.
constexpr float kWidth = 0.004f, kHead = 0.03f, kRise = 0.08f, kDigit = 0.035f;
const glm::vec3 kTapeColour{0.2f, 1.0f, 0.4f};
const glm::vec3 kNumberColour{1.0f, 1.0f, 1.0f};

// Segments a..g of each digit (bit 0 = a: top, b: top right, c: bottom right, d: bottom,
// e: bottom left, f: top left, g: middle).
constexpr unsigned char kDigits[10] = {0x3f, 0x06, 0x5b, 0x4f, 0x66, 0x6d, 0x7d, 0x07, 0x7f, 0x6f};

float at_distance(glm::vec3 p, glm::vec3 eye, float per_m, float floor_m) {
  return std::max(floor_m, per_m * std::max(1.0f, glm::length(p - eye)));
}
}  // namespace

glm::vec3 pin_marker_colour(assets::PinCategory c) {
  const assets::Rgba s = assets::pin_colour(c);
  auto lin = [](std::uint8_t v) { return std::pow(float(v) / 255.0f, 2.2f); };
  return {lin(s[0]), lin(s[1]), lin(s[2])};
}

void append_segment_text(std::vector<render::OverlayQuad>& out, std::string_view text, glm::vec3 centre,
                         float h, glm::vec3 eye, glm::vec3 colour) {
  glm::vec3 view = centre - eye;
  view.z = 0.0f;
  if (glm::length(view) < 1e-4f) view = {0.0f, 1.0f, 0.0f};
  const glm::vec3 right = glm::normalize(glm::cross(view, glm::vec3(0.0f, 0.0f, 1.0f)));
  const glm::vec3 up{0.0f, 0.0f, 1.0f};
  const float w = 0.55f * h, advance = 0.8f * h, stroke = 0.13f * h;
  const float total = advance * float(text.size());
  glm::vec3 origin = centre - right * (0.5f * total) - up * (0.5f * h);  // bottom-left of glyph 0
  auto seg = [&](glm::vec2 p, glm::vec2 q) {
    out.push_back(render::facing_ribbon(origin + right * p.x + up * p.y, origin + right * q.x + up * q.y,
                                        stroke, eye, colour));
  };
  for (char ch : text) {
    if (ch >= '0' && ch <= '9') {
      const unsigned bits = kDigits[ch - '0'];
      const glm::vec2 tl{0, h}, tr{w, h}, ml{0, 0.5f * h}, mr{w, 0.5f * h}, bl{0, 0}, br{w, 0};
      const glm::vec2 from[7] = {tl, tr, mr, bl, ml, tl, ml}, to[7] = {tr, mr, br, br, bl, ml, mr};
      for (int s = 0; s < 7; ++s)
        if (bits & (1u << s)) seg(from[s], to[s]);
    } else if (ch == '-') {
      seg({0, 0.5f * h}, {w, 0.5f * h});
    } else if (ch == '.') {
      out.push_back(render::facing_square(origin + right * (0.2f * w) + up * (0.5f * stroke), 1.5f * stroke,
                                          eye, colour));
    }
    origin += right * (ch == '.' ? 0.5f * advance : advance);
  }
}

void append_pin_marker(std::vector<render::OverlayQuad>& out, glm::vec3 p, int number, glm::vec3 colour,
                       glm::vec3 eye) {
  const glm::vec3 top = p + glm::vec3(0.0f, 0.0f, at_distance(p, eye, kRise, 2.5f));
  out.push_back(render::facing_ribbon(p, top, at_distance(p, eye, kWidth, 0.12f), eye, colour));
  const float head = at_distance(top, eye, kHead, 0.45f);
  out.push_back(render::facing_square(top, head, eye, colour));
  const float digit = at_distance(top, eye, kDigit, 0.5f);
  append_segment_text(out, std::to_string(number), top + glm::vec3(0.0f, 0.0f, 0.5f * head + 0.8f * digit),
                      digit, eye, kNumberColour);
}

void append_tape(std::vector<render::OverlayQuad>& out, glm::vec3 a, const std::optional<glm::vec3>& b,
                 glm::vec3 eye) {
  const glm::vec3 lift{0.0f, 0.0f, 0.05f};  // just above the surface, clear of its depth
  out.push_back(render::facing_square(a + lift, at_distance(a, eye, 0.02f, 0.25f), eye, kTapeColour));
  if (!b) return;
  out.push_back(render::facing_square(*b + lift, at_distance(*b, eye, 0.02f, 0.25f), eye, kTapeColour));
  const glm::vec3 mid = 0.5f * (a + *b);
  out.push_back(
      render::facing_ribbon(a + lift, *b + lift, at_distance(mid, eye, 0.006f, 0.06f), eye, kTapeColour));
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", glm::length(*b - a));
  const float digit = at_distance(mid, eye, kDigit, 0.4f);
  append_segment_text(out, text, mid + glm::vec3(0.0f, 0.0f, 0.8f * digit), digit, eye, kTapeColour);
}

}  // namespace wifixr::app
