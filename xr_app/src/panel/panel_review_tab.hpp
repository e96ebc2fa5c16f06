// @brief The panel's Review tab (issue 19): pins, the tape measure, viewpoints and the A/B toggle.
//
// Tools: "review_tool_none", "review_tool_pin", "review_tool_measure" (radio buttons). With pin
// or measure selected, the right trigger pulled while the laser is OFF the panel and meets the
// ground or a roof (PanelController calls surface_click() with the probe's reading there) drops a
// pin in the chosen category ("review_category_<i>", i in assets::kPinCategories order: dead zone,
// interference, AP candidate, other) or sets the measure's next point (A, B, then A again).
//
// Widgets (ids for PanelUi::widget_rect, panel pixels; texts for PanelUi::widget_text):
//   "review_pins_file"      text: the pins file and how many pins it holds
//   "review_pins_error"     text, only with a broken file: the load error (file, line or feature,
//                           reason); the pin tool and every pin button are disabled and the file
//                           is never written
//   "review_set_aside"      only with a broken file: renames it aside (PinStore::set_aside_broken_file)
//   "review_pin_<i>"        text of pin i (from 0): "#1 dead zone  alpha/ch6 -52.0 dBm (strongest)"
//   "review_pin_goto_<i>"   stand 3 m from it, facing it; "review_pin_delete_<i>" removes it
//   "review_measure"        text: the readout (tape_text) or what the next click sets
//   "review_measure_clear"  forgets A and B
//   "review_save_viewpoint" saves the current viewpoint (viewpoints.hpp; written to the list's
//                           file, viewpoints.json in the walkthrough); "review_viewpoints_error"
//                           (text only) why that file did not load
//   "review_viewpoint_<i>", "review_viewpoint_goto_<i>", "review_viewpoint_delete_<i>"
//   "review_ab"             the A/B toggle (disabled with "review_ab_reason" without a what-if)
//   "review_ab_label"       text: "A: as surveyed" or "B: what-if ..."
//   "review_message"        text: the last outcome (pin saved or refused, measure, viewpoint)
// The pin and viewpoint lists are scrolling boxes of fixed height, so widgets below them keep
// their places. Actions that move the user come back as requests (take_request) the walkthrough
// performs on Locomotion; each outcome is also queued as a log line (take_log: "review: ...").
#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/analysis/pins.hpp"
#include "assets/geo/enu_frame.hpp"
#include "panel/planner_session.hpp"
#include "panel/probe.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/overlay_renderer.hpp"
#include "review/ab_switch.hpp"
#include "review/tape_measure.hpp"
#include "review/viewpoints.hpp"

namespace wifixr::app {

enum class ReviewTool { kNone, kPin, kMeasure };

/// What the walkthrough does for the tab after the ImGui frame.
struct ReviewRequest {
  enum class Kind { kGoToPin, kSaveViewpoint, kJumpToViewpoint };
  Kind kind = Kind::kSaveViewpoint;
  std::size_t index = 0;         ///< the pin or viewpoint
  glm::vec3 target_enu_m{0.0f};  ///< kGoToPin: the pin's position
};

/// What the tab works on; every pointer is observed and may be null (that part is absent).
struct ReviewContext {
  assets::PinStore* pins = nullptr;
  Viewpoints* viewpoints = nullptr;
  AbSwitch* ab = nullptr;
  PlannerSession* planner = nullptr;  ///< AP markers (measure) and the what-if (pins)
  const assets::EnuFrame* frame = nullptr;
};

class ReviewTab {
 public:
  void set_context(const ReviewContext& context) { ctx_ = context; }

  /// Draws the tab into the current ImGui window; `track(id)` records the last item's rectangle,
  /// `text(id, s)` the text drawn for `id`.
  void draw(const std::function<void(const char*)>& track,
            const std::function<void(const char*, const std::string&)>& text);

  /// The trigger went down off the panel with the laser on a surface: drops a pin or sets a
  /// measure point per the tool (nothing with no tool). `layers` names the probe's networks.
  void surface_click(const ProbeReading& probe, const ptf::WifiLayers& layers);

  /// Pin and tape markers (review_markers.hpp), seen from `eye_enu_m`.
  void add_markers(std::vector<render::OverlayQuad>& out, glm::vec3 eye_enu_m) const;

  [[nodiscard]] ReviewTool tool() const { return tool_; }
  void set_tool(ReviewTool t) { tool_ = t; }
  void set_category(assets::PinCategory c) { category_ = c; }
  [[nodiscard]] const TapeMeasure& tape() const { return tape_; }
  /// The measure's reading (nullopt until A and B are set).
  [[nodiscard]] std::optional<TapeReading> reading() const;
  [[nodiscard]] const std::string& message() const { return message_; }

  std::optional<ReviewRequest> take_request();
  std::vector<std::string> take_log();
  /// Records an outcome the walkthrough produced (a request's), shown and logged.
  void report(std::string what);

 private:
  void tools(const std::function<void(const char*)>& track);
  void pin_list(const std::function<void(const char*)>& track,
                const std::function<void(const char*, const std::string&)>& text);
  void measure(const std::function<void(const char*)>& track,
               const std::function<void(const char*, const std::string&)>& text);
  void viewpoint_list(const std::function<void(const char*)>& track,
                      const std::function<void(const char*, const std::string&)>& text);
  void ab(const std::function<void(const char*)>& track,
          const std::function<void(const char*, const std::string&)>& text);
  void drop_pin(const ProbeReading& probe, const ptf::WifiLayers& layers);
  [[nodiscard]] std::vector<MeasureAp> access_points() const;

  ReviewContext ctx_;
  ReviewTool tool_ = ReviewTool::kNone;
  assets::PinCategory category_ = assets::PinCategory::kDeadZone;
  TapeMeasure tape_;
  std::string message_;
  std::optional<ReviewRequest> request_;
  std::vector<std::string> log_;
};

/// "#1 dead zone  alpha/ch6 -52.0 dBm (strongest of 2)" for pins()[index].
std::string pin_summary(const assets::Pin& pin, std::size_t index);

}  // namespace wifixr::app
