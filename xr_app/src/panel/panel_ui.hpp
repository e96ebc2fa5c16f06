// @brief PanelUi: the paper's Fig. 9 panel as Dear ImGui widgets over the walkthrough's PtfParams,
// plus the probe's label, laid out in one ImGui display (the overlay's atlas).
//
// The ImGui display is kAtlasPx: the panel window fills kPanelPx at the top-left, the probe
// label fills kLabelPx below it. Pointer pixels are panel pixels (= display pixels). Each call to
// frame() is one ImGui frame: the pointer becomes ImGui's mouse, widgets write straight into
// `params`, and the caller's next volume pass uses them. Widget ranges keep params valid
// (box top above bottom, refinement step within the march step).
//
// Owns its ImGuiContext (no ini file). Not thread-safe; one PanelUi per context.
#pragma once

#include <glm/vec2.hpp>
#include <map>
#include <optional>
#include <string>

#include "panel/pointer.hpp"
#include "panel/probe.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"

struct ImGuiContext;
struct ImDrawData;

namespace wifixr::ptf {
class PtfLibrary;
}

namespace wifixr::app {

class PlannerTab;
class SliceTab;
class ComfortTab;
class ReviewTab;

inline constexpr glm::ivec2 kPanelPx{512, 512};
inline constexpr glm::ivec2 kLabelPx{512, 192};
inline constexpr glm::ivec2 kLabelOriginPx{0, 512};
inline constexpr glm::ivec2 kAtlasPx{512, 704};

/// A widget's rectangle in panel pixels (after the frame that drew it).
struct WidgetRect {
  glm::vec2 min{0.0f}, max{0.0f};
  [[nodiscard]] glm::vec2 centre() const { return 0.5f * (min + max); }
};

class PanelUi {
 public:
  PanelUi();
  ~PanelUi();
  PanelUi(const PanelUi&) = delete;
  PanelUi& operator=(const PanelUi&) = delete;

  [[nodiscard]] ImGuiContext* context() const { return ctx_; }

  /// Adds the "Planner" tab (panel_planner_tab.hpp; its widget ids join widget_rect's); observed,
  /// must outlive this; null removes it.
  void set_planner_tab(PlannerTab* tab) { planner_tab_ = tab; }
  /// Adds the "Slice" tab (panel_slice_tab.hpp; ids "tab_slice" and "slice_*" join
  /// widget_rect's), after the Planner tab; observed, must outlive this; null removes it.
  void set_slice_tab(SliceTab* tab) { slice_tab_ = tab; }
  /// Adds the "Comfort" tab (panel_comfort_tab.hpp; widget ids "tab_comfort" and "comfort_*");
  /// observed, must outlive this; null removes it.
  void set_comfort_tab(ComfortTab* tab) { comfort_tab_ = tab; }
  /// Adds the "Review" tab after it (panel_review_tab.hpp: pins, tape measure, viewpoints, A/B;
  /// its ids "review_*" join widget_rect's and widget_text's); observed; null removes it.
  void set_review_tab(ReviewTab* tab) { review_tab_ = tab; }

  /// One ImGui frame. `show_panel`: draw the panel window; `probe`: draw its label (or not).
  /// Returns the frame's draw data (owned by ImGui, valid until the next frame()).
  ImDrawData* frame(float dt_s, const PointerState& pointer, bool show_panel, ptf::PtfParams& params,
                    const ptf::WifiLayers& layers, const ProbeReading* probe);

  /// The last frame's rectangle of widget `id`: "net_enable_<i>", "net_color_<i>", "tab_<name>"
  /// (networks, surface, shading, analytic), or a parameter name ("iso_dbm", "iso_width_db",
  /// "base_opacity", "step_m", "refine_step_m", "box_bottom_m", "box_top_m", "front_clip_m", "silhouette_on",
  /// "silhouette_band", "silhouette_alpha", "silhouette_term", "specular_on", "specular_term",
  /// "specular_shininess", "intersection_on", "intersection_same_channel", "intersection_opacity",
  /// "intersection_color", "analytic_mode", "threshold_dbm", "network_a", "network_b"), and with a
  /// Planner tab "tab_planner" and its widgets ("planner_*", panel_planner_tab.hpp), with a Review
  /// tab "tab_review" and its widgets ("review_*", panel_review_tab.hpp).
  [[nodiscard]] std::optional<WidgetRect> widget_rect(const std::string& id) const;

  /// Whether the pointer is over an ImGui window this frame (the panel consumes the trigger).
  [[nodiscard]] bool wants_pointer() const;

  /// Adds the "PTF files" tab (panel_ptf_tab.cpp) over the scene's user PTF library: observed,
  /// must outlive this (or be reset to null); edited from frame() on the caller's thread. Its
  /// widget ids: "tab_ptf_files", "ptf_file_list" (the file list's box: at most 8 rows, it
  /// scrolls), "ptf_file_scrollbar" (its scrollbar, only when the files do not fit),
  /// "ptf_file_builtin", "ptf_file_<name>" (one per library entry, only while scrolled into view),
  /// "ptf_param_<name>" (the current PTF's parameters; a slider's rectangle is its
  /// frame, from minimum to maximum, without the label), "ptf_reset", "ptf_current", "ptf_error".
  void set_ptf_library(ptf::PtfLibrary* library) { ptf_library_ = library; }
  /// The text the last frame drew for "ptf_current" or "ptf_error", or a Review tab text
  /// ("review_measure", "review_pin_<i>", ...: panel_review_tab.hpp) (nullopt: not drawn).
  [[nodiscard]] std::optional<std::string> widget_text(const std::string& id) const;

 private:
  void panel(ptf::PtfParams& params, const ptf::WifiLayers& layers);
  void label(const ProbeReading& probe, const ptf::PtfParams& params, const ptf::WifiLayers& layers);
  void ptf_files_tab();
  void track(const char* id);
  ImGuiContext* ctx_ = nullptr;
  PlannerTab* planner_tab_ = nullptr;
  SliceTab* slice_tab_ = nullptr;
  ComfortTab* comfort_tab_ = nullptr;
  ReviewTab* review_tab_ = nullptr;
  std::map<std::string, WidgetRect> rects_;
  ptf::PtfLibrary* ptf_library_ = nullptr;
  std::map<std::string, std::string> texts_;  ///< widget_text()
  std::string ptf_value_error_;               ///< the last refused parameter value
};

}  // namespace wifixr::app
