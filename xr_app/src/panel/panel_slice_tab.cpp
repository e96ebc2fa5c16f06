// @brief Slice tab widgets: the height slice's settings and the clip plane's placement.
#include "panel/panel_slice_tab.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <glm/geometric.hpp>

namespace wifixr::app {

namespace {
const ImVec4 kNote{0.75f, 0.85f, 1.0f, 1.0f};

// ImGui prints a slider's format as is: a name with '%' would be read as a conversion.
std::string literal_format(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}
}  // namespace

glm::vec4 clip_plane_facing(glm::vec3 point, glm::vec3 view_dir, bool flip) {
  glm::vec2 d(view_dir.x, view_dir.y);
  if (glm::length(d) < 1e-4f) return glm::vec4(0.0f);
  d = glm::normalize(d) * (flip ? -1.0f : 1.0f);
  return {d.x, d.y, 0.0f, d.x * point.x + d.y * point.y};
}

glm::vec4 SliceTab::clip_plane() const {
  if (!clip_on_ || !clip_point_) return glm::vec4(0.0f);
  return clip_plane_facing(*clip_point_, clip_dir_, flip_);
}

void SliceTab::place_clip_at_pointer() {
  if (!probe_) {
    message_ = "point the laser at the ground or a roof first";
    return;
  }
  clip_point_ = probe_;
  clip_dir_ = view_dir_;
  clip_on_ = true;
  message_.clear();
}

void SliceTab::place_clip_in_front() {
  glm::vec3 d(view_dir_.x, view_dir_.y, 0.0f);
  d = glm::length(d) > 1e-4f ? glm::normalize(d) : glm::vec3(0.0f, 1.0f, 0.0f);
  clip_point_ = head_ + clip_distance_m_ * stage_scale_ * d;
  clip_dir_ = d;
  clip_on_ = true;
  message_.clear();
}

void SliceTab::draw(const std::function<void(const char*)>& track, const ptf::PtfParams& params,
                    const ptf::WifiLayers& layers) {
  ImGui::PushItemWidth(220.0f);
  ImGui::Checkbox("height slice", &slice_.on);
  track("slice_on");
  ImGui::SliderFloat("height (m)", &slice_.height_m, 0.0f, render::kSliceMaxHeightM, "%.1f");
  track("slice_height");
  const int last = std::min(int(layers.networks.size()), ptf::kMaxNetworks) - 1;
  slice_.network = std::clamp(slice_.network, -1, last);
  std::string name = "strongest shown";
  if (slice_.network >= 0) {
    name = layers.networks[std::size_t(slice_.network)].name;
    if (!params.network_shown(slice_.network)) name += " (hidden)";
  }
  ImGui::SliderInt("network", &slice_.network, -1, last, literal_format(name).c_str());
  track("slice_network");
  ImGui::SliderFloat("opacity", &slice_.opacity, 0.1f, 1.0f, "%.2f");
  track("slice_opacity");

  ImGui::Separator();
  const bool was_on = clip_on_;
  ImGui::Checkbox("clip plane (hides the volume before it)", &clip_on_);
  track("slice_clip_on");
  if (clip_on_ && !was_on && !clip_point_) place_clip_in_front();
  if (ImGui::Button("clip at pointer")) place_clip_at_pointer();
  track("slice_clip_pointer");
  ImGui::SameLine();
  if (ImGui::Button("clip in front")) place_clip_in_front();
  track("slice_clip_head");
  ImGui::SameLine();
  if (ImGui::Button("flip side")) flip_clip();
  track("slice_clip_flip");
  ImGui::SliderFloat("in front (m)", &clip_distance_m_, 1.0f, 100.0f, "%.0f");
  track("slice_clip_distance");
  ImGui::PopItemWidth();

  ImGui::PushStyleColor(ImGuiCol_Text, kNote);
  if (!message_.empty()) {
    ImGui::TextWrapped("%s", message_.c_str());
  } else if (clip_point_) {
    const glm::vec4 pl = clip_plane_facing(*clip_point_, clip_dir_, flip_);
    ImGui::Text("plane through E %.1f N %.1f, keeps the side towards (%.2f, %.2f)%s", clip_point_->x,
                clip_point_->y, pl.x, pl.y, clip_on_ ? "" : " (off)");
  } else {
    ImGui::TextUnformatted("no clip plane placed");
  }
  ImGui::PopStyleColor();
  track("slice_message");
}

}  // namespace wifixr::app
