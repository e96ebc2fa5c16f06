// @brief Planner tab widgets: channel change, disable, move AP, virtual AP, metrics, markers.
#include "panel/panel_planner_tab.hpp"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "assets/survey/wigle_reader.hpp"

namespace wifixr::app {

namespace {
const ImVec4 kError{1.0f, 0.45f, 0.35f, 1.0f};
const ImVec4 kBusy{1.0f, 0.85f, 0.3f, 1.0f};

void computing_line(const PlannerSession& s, const std::function<void(const char*)>& track) {
  ImGui::PushStyleColor(ImGuiCol_Text, kBusy);
  ImGui::TextWrapped("computing: %s ... (the last result stays shown)", s.computing_what().c_str());
  ImGui::PopStyleColor();
  track("planner_computing");
}
}  // namespace

void PlannerTab::draw(const std::function<void(const char*)>& track) {
  ImGui::Checkbox("show access points", &markers_);
  track("planner_markers");
  if (!session_) {
    ImGui::TextUnformatted("this walkthrough has no planner");
    return;
  }
  if (!session_->ensure() || !session_->layers()) {
    if (session_->computing()) {
      computing_line(*session_, track);
      return;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, kError);
    ImGui::TextWrapped("%s", session_->message().c_str());
    ImGui::PopStyleColor();
    track("planner_message");
    return;
  }
  const assets::BakedLayers& L = *session_->layers();
  const auto& aps = session_->access_points();
  const bool busy = session_->computing();  // what-if buttons wait for the running job
  ImGui::PushItemWidth(220.0f);
  ImGui::Separator();
  const int last = std::max(0, int(L.layers.size()) - 1);
  network_ = std::clamp(network_, 0, last);
  ImGui::SliderInt("network", &network_, 0, last);
  track("planner_network");
  const auto& li = L.layers[std::size_t(network_)];
  ImGui::SameLine();
  ImGui::Text("%.28s", li.key.c_str());
  ImGui::SliderInt("new channel", &channel_, 1, 165);
  track("planner_channel");
  ImGui::SameLine();
  std::optional<assets::WhatIf> change;
  std::string refused;
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("set channel")) {
    assets::WhatIf w;
    w.kind = assets::WhatIf::Kind::kSetChannel;
    w.network = li.key;
    w.channel = channel_;
    change = w;
  }
  track("planner_set_channel");
  if (ImGui::Button("disable network")) {
    assets::WhatIf w;
    w.kind = assets::WhatIf::Kind::kDisable;
    w.network = li.key;
    change = w;
  }
  track("planner_disable");
  ImGui::EndDisabled();

  ImGui::Separator();
  if (probe_)
    ImGui::Text("probe point: E %.1f m  N %.1f m", probe_->x, probe_->y);
  else
    ImGui::TextUnformatted("probe point: none yet (point the laser at the ground)");
  const int last_ap = std::max(0, int(aps.size()) - 1);
  ap_ = std::clamp(ap_, 0, last_ap);
  ImGui::SliderInt("access point", &ap_, 0, last_ap);
  track("planner_ap");
  if (!aps.empty()) {
    ImGui::SameLine();
    ImGui::Text("%s", assets::format_bssid(aps[std::size_t(ap_)].bssid).c_str());
  }
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("move access point to probe")) {
    if (aps.empty()) {
      refused = "no access-point estimates: the scene names no survey";
    } else if (!probe_) {
      refused = "point the laser at the ground first (the AP moves to the probe point)";
    } else {
      assets::WhatIf w;
      w.kind = assets::WhatIf::Kind::kMoveAp;
      w.bssid = aps[std::size_t(ap_)].bssid;
      w.position_m = {probe_->x, probe_->y};
      change = w;
    }
  }
  track("planner_move_ap");
  ImGui::EndDisabled();
  ImGui::SliderInt("virtual AP channel", &add_channel_, 1, 165);
  track("planner_add_channel");
  ImGui::SliderFloat("power (dBm)", &add_power_dbm_, 0.0f, 30.0f, "%.0f");
  track("planner_add_power");
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("add virtual access point at probe")) {
    if (!probe_) {
      refused = "point the laser at the ground first (the virtual AP stands at the probe point)";
    } else {
      assets::WhatIf w;
      w.kind = assets::WhatIf::Kind::kAddAp;
      const auto& now = session_->changes();
      const auto added = std::count_if(now.begin(), now.end(), [](const assets::WhatIf& c) {
        return c.kind == assets::WhatIf::Kind::kAddAp;
      });
      w.ssid = "planned" + std::to_string(added + 1);
      w.channel = add_channel_;
      w.position_m = {probe_->x, probe_->y};
      w.tx_power_dbm = add_power_dbm_;
      change = w;
    }
  }
  track("planner_add_ap");
  ImGui::SameLine();
  if (ImGui::Button("undo all")) session_->reset();
  track("planner_reset");
  ImGui::EndDisabled();
  ImGui::PopItemWidth();

  if (change) {
    session_->apply(*change);
  } else if (!refused.empty()) {
    session_->refuse(refused);
  }

  ImGui::Separator();
  const assets::Metrics* m = session_->metrics();
  if (m) {
    ImGui::Text("covered by some network: %.1f %%", 100.0 * (1.0 - m->dead_zone_share));
    ImGui::Text("dead zones: %.0f m2 (%.1f %%)", m->dead_zone_area_m2, 100.0 * m->dead_zone_share);
    ImGui::Text("co-channel overlap: %.0f m2", assets::total_overlap_area_m2(*m));
  }
  ImGui::Text("%zu change(s); last update %.0f ms", session_->changes().size(), session_->last_update_ms());
  if (session_->computing()) computing_line(*session_, track);
  if (session_->last_failed()) ImGui::PushStyleColor(ImGuiCol_Text, kError);
  ImGui::TextWrapped("%s", session_->message().c_str());
  if (session_->last_failed()) ImGui::PopStyleColor();
  track("planner_message");
}

}  // namespace wifixr::app
