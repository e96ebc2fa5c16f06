// @brief ComfortTab widgets.
#include "panel/panel_comfort_tab.hpp"

#include <imgui.h>

#include <utility>

namespace wifixr::app {

void ComfortTab::draw(const std::function<void(const char*)>& track) {
  ComfortSettings& s = settings_;
  bool changed = false;
  changed |= ImGui::Checkbox("vignette while moving", &s.vignette);
  track("comfort_vignette");
  changed |= ImGui::SliderFloat("vignette strength", &s.vignette_strength, 0.0f, 1.0f, "%.2f");
  track("comfort_vignette_strength");
  changed |= ImGui::Checkbox("fade on teleport", &s.teleport_fade);
  track("comfort_fade");
  ImGui::Separator();
  ImGui::TextUnformatted("turning (right stick)");
  if (ImGui::RadioButton("snap", !s.smooth_turn)) {
    changed |= s.smooth_turn;
    s.smooth_turn = false;
  }
  track("comfort_turn_snap");
  ImGui::SameLine();
  if (ImGui::RadioButton("smooth", s.smooth_turn)) {
    changed |= !s.smooth_turn;
    s.smooth_turn = true;
  }
  track("comfort_turn_smooth");
  changed |= ImGui::SliderFloat("snap angle (deg)", &s.snap_turn_deg, 10.0f, 90.0f, "%.0f");
  track("comfort_snap_deg");
  ImGui::Separator();
  if (ImGui::Button("screenshot (left eye)")) screenshot_ = true;
  track("comfort_screenshot");
  ImGui::TextWrapped("%s", message_.empty() ? " " : message_.c_str());
  track("comfort_message");
  changed_ = changed_ || changed;
}

}  // namespace wifixr::app
