// @brief PanelUi's "PTF files" tab: the scene's user PTF library as a list to switch by clicking,
// the current PTF's @param declarations as widgets with their ranges, and its compile error.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "panel/panel_ui.hpp"
#include "ptf/ptf_library.hpp"

namespace wifixr::app {

namespace {

const ImVec4 kErrorColor{1.0f, 0.25f, 0.2f, 1.0f};
const ImVec4 kNoteColor{0.65f, 0.65f, 0.65f, 1.0f};
constexpr std::size_t kListRows = 8;       ///< file list rows shown at once (built-in included)
constexpr float kListScrollbarPx = 26.0f;  ///< wide enough to hit with the laser

void wrapped(const ImVec4& color, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

// One widget for one declaration; true (and `v` set) when the user changed it this frame.
bool param_widget(const ptf::ParamDecl& d, ptf::ParamValue& v) {
  switch (d.type) {
    case ptf::ParamType::kFloat:
      return ImGui::SliderFloat(d.name.c_str(), &v.v.x, d.min, d.max, "%.2f");
    case ptf::ParamType::kInt: {
      int i = int(v.v.x);
      if (!ImGui::SliderInt(d.name.c_str(), &i, int(d.min), int(d.max))) return false;
      v.v.x = float(i);
      return true;
    }
    case ptf::ParamType::kBool: {
      bool b = v.v.x != 0.0f;
      if (!ImGui::Checkbox(d.name.c_str(), &b)) return false;
      v.v.x = b ? 1.0f : 0.0f;
      return true;
    }
    case ptf::ParamType::kColor:
      return ImGui::ColorEdit3(d.name.c_str(), &v.v.x, ImGuiColorEditFlags_Float);
  }
  return false;
}

}  // namespace

void PanelUi::ptf_files_tab() {
  const bool open = ImGui::BeginTabItem("PTF files");
  track("tab_ptf_files");
  if (!open) return;
  ptf::PtfLibrary& lib = *ptf_library_;

  // The list: the built-in PTF, then every file of the library (sorted by name), in a box of at
  // most kListRows rows that scrolls (its wide scrollbar is dragged or clicked with the laser).
  const std::vector<ptf::PtfEntry>& entries = lib.entries();
  const float row = ImGui::GetTextLineHeightWithSpacing();
  const float rows = float(std::min<std::size_t>(entries.size() + 1, kListRows));
  ImGui::PushStyleVar(ImGuiStyleVar_ScrollbarSize, kListScrollbarPx);
  ImGui::BeginChild("ptf_file_list", ImVec2(0.0f, rows * row + 2.0f * ImGui::GetStyle().WindowPadding.y),
                    true);
  // An entry's rectangle is cut to the box; scrolled out of it, it has none (a click at its
  // place would land on whatever is drawn there).
  const float box_top = ImGui::GetWindowPos().y, box_bottom = box_top + ImGui::GetWindowSize().y;
  auto track_visible = [&](const std::string& id) {
    if (!ImGui::IsItemVisible()) return;
    track(id.c_str());
    WidgetRect& r = rects_[id];
    r.min.y = std::max(r.min.y, box_top);
    r.max.y = std::min(r.max.y, box_bottom);
  };
  if (ImGui::Selectable("built-in PTF (the other tabs)", lib.current() == nullptr)) (void)lib.select("");
  track_visible("ptf_file_builtin");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ptf::PtfEntry& e = entries[i];
    std::string label = e.path.filename().string();
    if (e.compiling) {
      label += "  (compiling...)";
    } else if (!e.error.empty()) {
      label += e.good ? "  (error; last good version drawn)" : "  (error)";
    }
    ImGui::PushID(int(i));
    if (ImGui::Selectable(label.c_str(), lib.current_index() == int(i))) (void)lib.select(e.name);
    ImGui::PopID();
    track_visible("ptf_file_" + e.name);
  }
  const float scroll_max = ImGui::GetScrollMaxY();
  ImGui::EndChild();
  ImGui::PopStyleVar();
  track("ptf_file_list");
  if (scroll_max > 0.0f) {  // the scrollbar: the box's right edge
    WidgetRect bar = rects_["ptf_file_list"];
    bar.min.x = bar.max.x - kListScrollbarPx;
    rects_["ptf_file_scrollbar"] = bar;
  }
  ImGui::Separator();

  const ptf::PtfEntry* cur = lib.current();
  if (!cur) {
    texts_["ptf_current"] = "current: built-in PTF";
    ImGui::TextUnformatted(texts_["ptf_current"].c_str());
    ImGui::EndTabItem();
    return;
  }
  texts_["ptf_current"] = "current: " + cur->path.filename().string();
  ImGui::TextUnformatted(texts_["ptf_current"].c_str());
  track("ptf_current");
  if (cur->good && !cur->good->source.doc.empty()) wrapped(kNoteColor, cur->good->source.doc);
  if (!cur->error.empty()) {
    texts_["ptf_error"] = cur->error;
    wrapped(kErrorColor, cur->error);
    track("ptf_error");
  }
  if (!ptf_value_error_.empty()) wrapped(kErrorColor, ptf_value_error_);

  const std::vector<ptf::ParamDecl>& decls = lib.params();
  if (!decls.empty()) {
    ImGui::Separator();
    ImGui::PushItemWidth(0.55f * ImGui::GetContentRegionAvail().x);
    for (const ptf::ParamDecl& d : decls) {
      ptf::ParamValue v = lib.value(d.name).value_or(d.default_value);
      if (param_widget(d, v)) {
        // set_value checks the range again (ImGui's ctrl-click input can go past a slider's ends).
        Status s = lib.set_value(d.name, v);
        ptf_value_error_ = s.ok() ? std::string() : s.error().message();
      }
      track(("ptf_param_" + d.name).c_str());
      if (d.type == ptf::ParamType::kFloat || d.type == ptf::ParamType::kInt) {
        WidgetRect& r = rects_["ptf_param_" + d.name];  // the slider's frame, without its label
        r.max.x = r.min.x + ImGui::CalcItemWidth();
      }
    }
    ImGui::PopItemWidth();
    if (ImGui::Button("defaults")) {
      for (const ptf::ParamDecl& d : decls) (void)lib.set_value(d.name, d.default_value);
      ptf_value_error_.clear();
    }
    track("ptf_reset");
  } else if (cur->good) {
    ImGui::TextUnformatted("(this PTF declares no @param)");
  }
  ImGui::EndTabItem();
}

}  // namespace wifixr::app
