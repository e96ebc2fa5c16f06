// @brief The panel's Comfort tab: the user's comfort settings and the screenshot button.
//
// Widgets (ids for PanelUi::widget_rect, panel pixels): "comfort_vignette" (vignette during
// smooth motion on/off), "comfort_vignette_strength" (its darkness at full speed, 0..1),
// "comfort_fade" (fade to black on teleport), "comfort_turn_snap" / "comfort_turn_smooth" (the
// right stick's turning), "comfort_snap_deg" (snap angle, 10..90°), "comfort_screenshot" (a PNG
// of the left eye, xr/screenshot.hpp), "comfort_message" (the last screenshot's file, a save
// error, or the settings file's warning at start). Every change marks the settings changed; the
// walkthrough saves them (user_settings.hpp) and applies them from the next frame.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "comfort.hpp"

namespace wifixr::app {

class ComfortTab {
 public:
  explicit ComfortTab(ComfortSettings settings = {}) : settings_(settings) {}

  /// Draws the widgets into the current ImGui window (inside BeginTabItem); `track(id)` records
  /// the last item's rectangle under `id`.
  void draw(const std::function<void(const char*)>& track);

  [[nodiscard]] const ComfortSettings& settings() const { return settings_; }
  /// True once after a frame in which the user changed a setting.
  bool take_changed() { return std::exchange(changed_, false); }
  /// True once after a frame in which the screenshot button was clicked.
  bool take_screenshot_request() { return std::exchange(screenshot_, false); }
  void set_message(std::string text) { message_ = std::move(text); }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  ComfortSettings settings_;
  bool changed_ = false, screenshot_ = false;
  std::string message_;
};

}  // namespace wifixr::app
