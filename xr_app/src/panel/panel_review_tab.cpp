// @brief Review tab widgets: tools, pins, tape measure, viewpoints, A/B.
#include "panel/panel_review_tab.hpp"

#include <imgui.h>

#include <cstdio>

#include "review/review_markers.hpp"

namespace wifixr::app {

namespace {
const ImVec4 kError{1.0f, 0.45f, 0.35f, 1.0f};
constexpr float kListRows = 3.0f;  // rows of the pin and viewpoint boxes

std::string format(const char* fmt, double a, double b, double c) {
  char text[160];
  std::snprintf(text, sizeof text, fmt, a, b, c);
  return text;
}

float list_height() {
  return kListRows * ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().WindowPadding.y;
}
}  // namespace

std::string pin_summary(const assets::Pin& pin, std::size_t index) {
  std::string out =
      "#" + std::to_string(index + 1) + " " + std::string(assets::pin_category_label(pin.category));
  const std::pair<const std::string, double>* best = nullptr;
  for (const auto& kv : pin.dbm)
    if (!best || kv.second > best->second) best = &kv;
  if (best) {
    char text[96];
    std::snprintf(text, sizeof text, "  %.24s %.1f dBm", best->first.c_str(), best->second);
    out += text;
    if (pin.dbm.size() > 1) out += " (strongest of " + std::to_string(pin.dbm.size()) + ")";
  } else {
    out += "  no network";
  }
  return out;
}

void ReviewTab::report(std::string what) {
  message_ = what;
  log_.push_back("review: " + std::move(what));
}

std::optional<ReviewRequest> ReviewTab::take_request() {
  auto r = request_;
  request_.reset();
  return r;
}

std::vector<std::string> ReviewTab::take_log() {
  std::vector<std::string> out;
  out.swap(log_);
  return out;
}

std::vector<MeasureAp> ReviewTab::access_points() const {
  std::vector<MeasureAp> aps;
  if (!ctx_.planner || !ctx_.planner->ready()) return aps;  // not fitted: no estimate (never fit here)
  for (const ApMarker& m : ctx_.planner->markers()) aps.push_back({m.position_enu_m, m.label});
  return aps;
}

std::optional<TapeReading> ReviewTab::reading() const {
  if (!tape_.complete()) return std::nullopt;
  const auto aps = access_points();
  return tape_reading(*tape_.a(), *tape_.b(), aps);
}

void ReviewTab::surface_click(const ProbeReading& probe, const ptf::WifiLayers& layers) {
  if (tool_ == ReviewTool::kPin) {
    drop_pin(probe, layers);
  } else if (tool_ == ReviewTool::kMeasure) {
    tape_.click(probe.point_enu_m);
    if (const auto r = reading()) {
      report("measure " + tape_text(*r));
    } else {
      report(format("measure A at E %.2f N %.2f up %.2f (next: B)", probe.point_enu_m.x, probe.point_enu_m.y,
                    probe.point_enu_m.z));
    }
  }
}

void ReviewTab::drop_pin(const ProbeReading& probe, const ptf::WifiLayers& layers) {
  if (!ctx_.pins || !ctx_.frame) return report("refused: this walkthrough keeps no pins");
  if (!ctx_.pins->writable()) return report("refused: " + ctx_.pins->load_error()->message());
  std::map<std::string, double> dbm;
  std::string note = "no network shown";
  for (int k = 0; k < probe.count; ++k) {
    const ProbeNetwork& n = probe.networks[std::size_t(k)];
    const std::string& name = layers.networks[std::size_t(n.index)].name;
    dbm[name] = double(n.dbm);
    if (k == probe.strongest) {
      char text[96];
      std::snprintf(text, sizeof text, "strongest %s %.1f dBm", name.c_str(), double(n.dbm));
      note = text;
    }
  }
  if (probe.on_roof) note += " (roof)";
  const std::string what_if =
      ctx_.ab ? ctx_.ab->shown_what_if() : (ctx_.planner ? what_if_text(ctx_.planner->changes()) : "");
  auto pin =
      assets::make_pin(*ctx_.frame, glm::dvec3(probe.point_enu_m), category_, note, std::move(dbm), what_if);
  if (auto s = ctx_.pins->add(std::move(pin)); !s.ok()) return report("pin refused: " + s.error().message());
  const std::size_t n = ctx_.pins->pins().size();
  report("pin " + std::to_string(n) + " (" + std::string(assets::pin_category_label(category_)) + ") at " +
         format("E %.2f N %.2f up %.2f", probe.point_enu_m.x, probe.point_enu_m.y, probe.point_enu_m.z) +
         ": " + note + " -> " + ctx_.pins->file().string());
}

void ReviewTab::add_markers(std::vector<render::OverlayQuad>& out, glm::vec3 eye) const {
  if (ctx_.pins)
    for (std::size_t i = 0; i < ctx_.pins->pins().size(); ++i) {
      const assets::Pin& p = ctx_.pins->pins()[i];
      append_pin_marker(out, glm::vec3(p.position_enu_m), int(i + 1), pin_marker_colour(p.category), eye);
    }
  if (tape_.a()) append_tape(out, *tape_.a(), tape_.b(), eye);
}

void ReviewTab::tools(const std::function<void(const char*)>& track) {
  const bool pins_ok = ctx_.pins && ctx_.pins->writable();
  int tool = int(tool_);
  ImGui::TextUnformatted("tool:");
  ImGui::SameLine();
  ImGui::RadioButton("none", &tool, int(ReviewTool::kNone));
  track("review_tool_none");
  ImGui::SameLine();
  ImGui::BeginDisabled(!pins_ok);
  ImGui::RadioButton("pin", &tool, int(ReviewTool::kPin));
  track("review_tool_pin");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::RadioButton("measure", &tool, int(ReviewTool::kMeasure));
  track("review_tool_measure");
  tool_ = ReviewTool(tool);
  if (!pins_ok && tool_ == ReviewTool::kPin) tool_ = ReviewTool::kNone;
  int category = int(category_);
  for (std::size_t i = 0; i < assets::kPinCategories.size(); ++i) {
    if (i) ImGui::SameLine();
    const std::string label(assets::pin_category_label(assets::kPinCategories[i]));
    ImGui::RadioButton(label.c_str(), &category, int(assets::kPinCategories[i]));
    track(("review_category_" + std::to_string(i)).c_str());
  }
  category_ = assets::PinCategory(category);
}

void ReviewTab::pin_list(const std::function<void(const char*)>& track,
                         const std::function<void(const char*, const std::string&)>& text) {
  if (!ctx_.pins) {
    ImGui::TextUnformatted("this walkthrough keeps no pins");
    return;
  }
  assets::PinStore& store = *ctx_.pins;
  const std::string file =
      "pins: " + std::to_string(store.pins().size()) + " in " + store.file().filename().string();
  ImGui::TextUnformatted(file.c_str());
  text("review_pins_file", file);
  if (!store.writable()) {
    const std::string why = store.load_error()->message() + " (left as it is; no pin is saved)";
    ImGui::PushStyleColor(ImGuiCol_Text, kError);
    ImGui::TextWrapped("%s", why.c_str());
    ImGui::PopStyleColor();
    track("review_pins_error");
    text("review_pins_error", why);
    if (ImGui::Button("set aside broken file")) {
      auto aside = store.set_aside_broken_file();
      report(aside.ok() ? "broken pins file set aside as " + aside->string()
                        : "refused: " + aside.error().message());
    }
    track("review_set_aside");
    return;
  }
  std::optional<std::size_t> remove;
  ImGui::BeginChild("pins", ImVec2(0.0f, list_height()), true);
  for (std::size_t i = 0; i < store.pins().size(); ++i) {
    ImGui::PushID(int(i));
    const std::string n = std::to_string(i);
    if (ImGui::SmallButton("go to"))
      request_ = ReviewRequest{ReviewRequest::Kind::kGoToPin, i, glm::vec3(store.pins()[i].position_enu_m)};
    track(("review_pin_goto_" + n).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("delete")) remove = i;
    track(("review_pin_delete_" + n).c_str());
    ImGui::SameLine();
    const std::string line = pin_summary(store.pins()[i], i);
    ImGui::TextUnformatted(line.c_str());
    track(("review_pin_" + n).c_str());
    text(("review_pin_" + n).c_str(), line);
    ImGui::PopID();
  }
  ImGui::EndChild();
  if (remove) {
    const auto s = store.remove(*remove);
    report(s.ok() ? "pin " + std::to_string(*remove + 1) + " deleted" : "refused: " + s.error().message());
  }
}

void ReviewTab::measure(const std::function<void(const char*)>& track,
                        const std::function<void(const char*, const std::string&)>& text) {
  std::string line;
  if (const auto r = reading())
    line = "A-B " + tape_text(*r);
  else if (tape_.a())
    line = "A set; pull the trigger on a surface for B";
  else
    line = "measure: pull the trigger on a surface for A";
  // A box of three lines: the widgets below keep their places whatever the readout says.
  ImGui::BeginChild("measure", ImVec2(0.0f, 3.0f * ImGui::GetTextLineHeightWithSpacing()), false,
                    ImGuiWindowFlags_NoScrollbar);
  ImGui::TextWrapped("%s", line.c_str());
  ImGui::EndChild();
  track("review_measure");
  text("review_measure", line);
  if (ImGui::SmallButton("clear measure")) tape_.clear();
  track("review_measure_clear");
}

void ReviewTab::viewpoint_list(const std::function<void(const char*)>& track,
                               const std::function<void(const char*, const std::string&)>& text) {
  if (!ctx_.viewpoints) return;
  if (ImGui::Button("save viewpoint")) request_ = ReviewRequest{ReviewRequest::Kind::kSaveViewpoint, 0, {}};
  track("review_save_viewpoint");
  if (const auto& e = ctx_.viewpoints->load_error()) {
    ImGui::SameLine();
    const std::string why = e->message() + " (left as it is; viewpoints are kept for this session only)";
    ImGui::TextColored(kError, "%s", "viewpoints file not loaded");
    text("review_viewpoints_error", why);
  }
  std::optional<std::size_t> remove;
  ImGui::BeginChild("viewpoints", ImVec2(0.0f, list_height()), true);
  const auto& list = ctx_.viewpoints->list();
  for (std::size_t i = 0; i < list.size(); ++i) {
    ImGui::PushID(int(i));
    const std::string n = std::to_string(i);
    if (ImGui::SmallButton("jump")) request_ = ReviewRequest{ReviewRequest::Kind::kJumpToViewpoint, i, {}};
    track(("review_viewpoint_goto_" + n).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("delete")) remove = i;
    track(("review_viewpoint_delete_" + n).c_str());
    ImGui::SameLine();
    const std::string line = std::to_string(i + 1) + ": " + viewpoint_summary(list[i]);
    ImGui::TextUnformatted(line.c_str());
    text(("review_viewpoint_" + n).c_str(), line);
    ImGui::PopID();
  }
  ImGui::EndChild();
  if (remove && ctx_.viewpoints->remove(*remove))
    report("viewpoint " + std::to_string(*remove + 1) + " deleted");
}

void ReviewTab::ab(const std::function<void(const char*)>& track,
                   const std::function<void(const char*, const std::string&)>& text) {
  if (!ctx_.ab) return;
  AbSwitch& s = *ctx_.ab;
  ImGui::BeginDisabled(!s.available());
  if (ImGui::Button(s.showing_b() ? "show A (as surveyed)" : "show B (what-if)")) s.request_toggle();
  track("review_ab");
  ImGui::EndDisabled();
  ImGui::SameLine();
  const std::string label = s.label();
  ImGui::TextUnformatted(label.c_str());
  track("review_ab_label");
  text("review_ab_label", label);
  if (!s.available()) {
    ImGui::TextUnformatted(s.reason().c_str());
    track("review_ab_reason");
    text("review_ab_reason", s.reason());
  }
}

void ReviewTab::draw(const std::function<void(const char*)>& track,
                     const std::function<void(const char*, const std::string&)>& text) {
  tools(track);
  ImGui::Separator();
  pin_list(track, text);
  ImGui::Separator();
  measure(track, text);
  ImGui::Separator();
  viewpoint_list(track, text);
  ImGui::Separator();
  ab(track, text);
  ImGui::Separator();
  ImGui::TextWrapped("%s", message_.c_str());
  track("review_message");
  text("review_message", message_);
}

}  // namespace wifixr::app
