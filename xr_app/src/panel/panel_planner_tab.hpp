// @brief The panel's Planner tab: what-if controls over a PlannerSession, its metrics, and the
// access-point markers' switch.
//
// Widgets (ids for PanelUi::widget_rect, panel pixels): "planner_markers" (show access points),
// "planner_network" (which network the next two act on), "planner_channel" (its new channel),
// "planner_set_channel", "planner_disable", "planner_ap" (which estimated AP), "planner_move_ap"
// (move it to the probe point), "planner_add_channel", "planner_add_power" (virtual AP's channel
// and power, dBm), "planner_add_ap" (add one at the probe point), "planner_reset" (undo all),
// "planner_message" (the last outcome), "planner_computing" (drawn while a job runs). The probe point is the
// last place the laser met the ground or a roof before it came onto the panel (set_probe_point each frame).
//
// A click starts a job (PlannerSession::apply); in the walkthrough it runs on the session's
// worker. While a job computes (the AP fit on first opening, or a what-if) the tab shows
// "computing: ..." in yellow above the last message, the metrics and markers stay the last
// accepted ones, and the what-if buttons are disabled (greyed, clicks do nothing: a change is
// always made on top of the state the user sees). The frame that polls the job's end shows its
// metrics, and the volume takes its layers before that frame's passes (apply_planner_frame).
#pragma once

#include <functional>
#include <glm/vec3.hpp>
#include <optional>

#include "panel/planner_session.hpp"

namespace wifixr::app {

class PlannerTab {
 public:
  /// Observes `session` (may be null: the tab says the scene has no planner); must outlive this.
  explicit PlannerTab(PlannerSession* session) : session_(session) {}

  /// Draws the tab's widgets into the current ImGui window (inside BeginTabItem); `track(id)`
  /// records the last item's rectangle under `id`.
  void draw(const std::function<void(const char*)>& track);

  void set_probe_point(std::optional<glm::vec3> point_enu_m) {
    if (point_enu_m) probe_ = point_enu_m;
  }
  [[nodiscard]] bool markers_shown() const { return markers_; }
  void show_markers(bool on) { markers_ = on; }

 private:
  PlannerSession* session_;
  std::optional<glm::vec3> probe_;
  bool markers_ = false;
  int network_ = 0;
  int channel_ = 11;
  int ap_ = 0;
  int add_channel_ = 6;
  float add_power_dbm_ = 20.0f;
};

}  // namespace wifixr::app
