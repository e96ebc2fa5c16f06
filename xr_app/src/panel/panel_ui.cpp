// @brief PanelUi widgets: networks, surface, shading, analytic PTFs; the probe label.
#include "panel/panel_ui.hpp"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "panel/panel_comfort_tab.hpp"
#include "panel/panel_planner_tab.hpp"
#include "panel/panel_review_tab.hpp"
#include "panel/panel_slice_tab.hpp"

namespace wifixr::app {

namespace {

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

ImVec4 display_color(const glm::vec4& linear) {
  auto enc = [](float c) { return std::pow(std::clamp(c, 0.0f, 1.0f), 1.0f / 2.2f); };
  return {enc(linear.r), enc(linear.g), enc(linear.b), 1.0f};
}

bool checkbox_int(const char* label, std::int32_t& value) {
  bool b = value != 0;
  const bool changed = ImGui::Checkbox(label, &b);
  if (changed) value = b ? 1 : 0;
  return changed;
}

// Makes `ctx` current for a scope (several contexts may live in one process, e.g. tests).
class CurrentContext {
 public:
  explicit CurrentContext(ImGuiContext* ctx) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(ctx);
  }
  ~CurrentContext() { ImGui::SetCurrentContext(previous_); }
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;

 private:
  ImGuiContext* previous_;
};

}  // namespace

PanelUi::PanelUi() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ctx_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(float(kAtlasPx.x), float(kAtlasPx.y));
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;  // opaque: the quad shows nothing through the panel
  style.WindowRounding = 0.0f;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the font atlas (the renderer uploads it)
  ImGui::SetCurrentContext(previous);
}

PanelUi::~PanelUi() {
  ImGui::DestroyContext(ctx_);
}

void PanelUi::track(const char* id) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects_[id] = WidgetRect{{a.x, a.y}, {b.x, b.y}};
}

std::optional<WidgetRect> PanelUi::widget_rect(const std::string& id) const {
  auto it = rects_.find(id);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::string> PanelUi::widget_text(const std::string& id) const {
  auto it = texts_.find(id);
  if (it == texts_.end()) return std::nullopt;
  return it->second;
}

bool PanelUi::wants_pointer() const {
  CurrentContext current(ctx_);
  return ImGui::GetIO().WantCaptureMouse;
}

ImDrawData* PanelUi::frame(float dt_s, const PointerState& pointer, bool show_panel, ptf::PtfParams& params,
                           const ptf::WifiLayers& layers, const ProbeReading* probe) {
  CurrentContext current(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = std::max(dt_s, 1e-4f);
  io.MousePos = pointer.on_panel ? ImVec2(pointer.pixel.x, pointer.pixel.y) : ImVec2(-FLT_MAX, -FLT_MAX);
  io.MouseDown[0] = pointer.button_down;
  rects_.clear();
  texts_.clear();
  ImGui::NewFrame();
  if (show_panel) panel(params, layers);
  if (probe) label(*probe, params, layers);
  ImGui::Render();
  return ImGui::GetDrawData();
}

void PanelUi::panel(ptf::PtfParams& p, const ptf::WifiLayers& layers) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(float(kPanelPx.x), float(kPanelPx.y)));
  ImGui::Begin("wifixr: transfer functions", nullptr, kFixed);
  if (ImGui::BeginTabBar("tabs")) {
    const bool networks = ImGui::BeginTabItem("Networks");
    track("tab_networks");
    if (networks) {
      ImGui::TextUnformatted("shown   colour  network (channel)");
      for (int i = 0; i < p.network_count && i < ptf::kMaxNetworks; ++i) {
        ImGui::PushID(i);
        auto& n = p.networks[i];
        checkbox_int("##enable", n.enabled);
        track(("net_enable_" + std::to_string(i)).c_str());
        ImGui::SameLine(64.0f);
        ImGui::ColorEdit3("##color", &n.color.x, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_Float);
        track(("net_color_" + std::to_string(i)).c_str());
        ImGui::SameLine(120.0f);
        const std::string name =
            std::size_t(i) < layers.networks.size() ? layers.networks[std::size_t(i)].name : "?";
        if (n.channel > 0) {
          ImGui::Text("%s (ch %d)", name.c_str(), int(n.channel));
        } else {
          ImGui::Text("%s (ch ?)", name.c_str());  // unknown channel (WiGLE's -1)
        }
        ImGui::PopID();
      }
      ImGui::Separator();
      bool by_channel = p.color_by_channel != 0;
      if (ImGui::Checkbox("colour by channel", &by_channel)) p.color_by_channel = by_channel ? 1 : 0;
      ImGui::EndTabItem();
    }
    const bool surface = ImGui::BeginTabItem("Surface");
    track("tab_surface");
    if (surface) {
      ImGui::SliderFloat("iso centre (dBm)", &p.iso_dbm, -100.0f, -20.0f, "%.1f");
      track("iso_dbm");
      ImGui::SliderFloat("iso width (dB)", &p.iso_width_db, 0.1f, 10.0f, "%.2f");
      track("iso_width_db");
      ImGui::SliderFloat("base opacity (/m)", &p.base_opacity, 0.0f, 1.0f, "%.2f");
      track("base_opacity");
      ImGui::SliderFloat("step (m)", &p.step_m, 0.25f, 4.0f, "%.2f");
      track("step_m");
      ImGui::SliderFloat("step refinement (m)", &p.refine_step_m, 0.125f, 2.0f, "%.3f");
      track("refine_step_m");
      p.refine_step_m = std::min(p.refine_step_m, p.step_m);
      ImGui::SliderFloat("box bottom (m)", &p.box_bottom_m, 0.0f, 100.0f, "%.1f");
      track("box_bottom_m");
      ImGui::SliderFloat("box top (m)", &p.box_top_m, 1.0f, 200.0f, "%.1f");
      track("box_top_m");
      p.box_top_m = std::max(p.box_top_m, p.box_bottom_m + 0.5f);
      ImGui::SliderFloat("front clip (m)", &p.front_clip_m, 0.0f, 100.0f, "%.1f");
      track("front_clip_m");
      ImGui::EndTabItem();
    }
    const bool shading = ImGui::BeginTabItem("Shading");
    track("tab_shading");
    if (shading) {
      checkbox_int("silhouette", p.silhouette_on);
      track("silhouette_on");
      ImGui::DragFloatRange2("band (mu)", &p.silhouette_band_bottom, &p.silhouette_band_top, 0.005f, 0.0f,
                             1.0f);
      track("silhouette_band");
      ImGui::DragFloatRange2("opacities", &p.silhouette_alpha_min, &p.silhouette_alpha_max, 0.005f, 0.0f,
                             1.0f);
      track("silhouette_alpha");
      ImGui::SliderFloat("silhouette term", &p.silhouette_term, 0.0f, 2.0f, "%.2f");
      track("silhouette_term");
      ImGui::Separator();
      checkbox_int("specular", p.specular_on);
      track("specular_on");
      ImGui::SliderFloat("specular term", &p.specular_term, 0.0f, 2.0f, "%.2f");
      track("specular_term");
      ImGui::SliderFloat("shininess", &p.specular_shininess, 1.0f, 128.0f, "%.0f");
      track("specular_shininess");
      ImGui::Separator();
      checkbox_int("intersection", p.intersection_on);
      track("intersection_on");
      ImGui::SameLine();
      checkbox_int("same channel only", p.intersection_same_channel);
      track("intersection_same_channel");
      ImGui::SliderFloat("intersection opacity", &p.intersection_opacity, 0.0f, 1.0f, "%.2f");
      track("intersection_opacity");
      ImGui::ColorEdit3("intersection colour", &p.intersection_color.x, ImGuiColorEditFlags_Float);
      track("intersection_color");
      ImGui::EndTabItem();
    }
    const bool analytic = ImGui::BeginTabItem("Analytic");
    track("tab_analytic");
    if (analytic) {
      const char* modes[] = {"none", "threshold", "strongest network", "not strongest", "difference A - B"};
      ImGui::Combo("analytic PTF", &p.analytic_mode, modes, IM_ARRAYSIZE(modes));
      track("analytic_mode");
      ImGui::SliderFloat("threshold (dBm)", &p.threshold_dbm, -100.0f, -20.0f, "%.1f");
      track("threshold_dbm");
      const int last = std::max(0, p.network_count - 1);
      ImGui::SliderInt("network A", &p.network_a, 0, last);
      track("network_a");
      ImGui::SliderInt("network B", &p.network_b, 0, last);
      track("network_b");
      ImGui::SliderFloat("difference range (dB)", &p.difference_range_db, 1.0f, 40.0f, "%.1f");
      ImGui::ColorEdit3("above / A stronger", &p.color_above.x, ImGuiColorEditFlags_Float);
      ImGui::ColorEdit3("below / B stronger", &p.color_below.x, ImGuiColorEditFlags_Float);
      ImGui::EndTabItem();
    }
    if (ptf_library_) ptf_files_tab();
    if (planner_tab_) {  // last: the other tabs keep their places
      const bool planner = ImGui::BeginTabItem("Planner");
      track("tab_planner");
      if (planner) {
        planner_tab_->draw([this](const char* id) { track(id); });
        ImGui::EndTabItem();
      }
    }
    if (review_tab_) {
      const bool review = ImGui::BeginTabItem("Review");
      track("tab_review");
      if (review) {
        review_tab_->draw([this](const char* id) { track(id); },
                          [this](const char* id, const std::string& s) { texts_[id] = s; });
        ImGui::EndTabItem();
      }
    }
    if (slice_tab_) {  // the review tools after the Planner tab: the tabs before keep their places
      const bool slice = ImGui::BeginTabItem("Slice");
      track("tab_slice");
      if (slice) {
        slice_tab_->draw([this](const char* id) { track(id); }, p, layers);
        ImGui::EndTabItem();
      }
    }
    if (comfort_tab_) {
      const bool comfort = ImGui::BeginTabItem("Comfort");
      track("tab_comfort");
      if (comfort) {
        comfort_tab_->draw([this](const char* id) { track(id); });
        ImGui::EndTabItem();
      }
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void PanelUi::label(const ProbeReading& r, const ptf::PtfParams& p, const ptf::WifiLayers& layers) {
  ImGui::SetNextWindowPos(ImVec2(float(kLabelOriginPx.x), float(kLabelOriginPx.y)));
  ImGui::SetNextWindowSize(ImVec2(float(kLabelPx.x), float(kLabelPx.y)));
  ImGui::Begin("probe", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoInputs);
  ImGui::Text("E %.1f m  N %.1f m  up %.1f m%s", r.point_enu_m.x, r.point_enu_m.y, r.point_enu_m.z,
              r.on_roof ? "  (roof)" : "");
  ImGui::Text("lat %.6f  lon %.6f%s", r.lat_deg, r.lon_deg,
              r.inside_grid ? "" : "  (outside the survey grid)");
  if (r.count == 0) ImGui::TextUnformatted("no network shown");
  for (int k = 0; k < r.count; ++k) {
    const ProbeNetwork& n = r.networks[std::size_t(k)];
    const std::string& name = layers.networks[std::size_t(n.index)].name;
    const std::string ch = n.channel > 0 ? std::to_string(n.channel) : "?";  // "?": unknown channel
    ImGui::TextColored(display_color(p.networks[n.index].color), "%-20.20s ch %2s  %6.1f dBm%s", name.c_str(),
                       ch.c_str(), n.dbm, k == r.strongest ? "  strongest" : "");
  }
  ImGui::End();
}

}  // namespace wifixr::app
