/// @brief The walkthrough's panel tabs as the app registers them, for scripted tests that aim the
/// simulated controller at widgets through an offline PanelUi.
///
/// ImGui shares the panel's width among every tab of the bar, so a tab's place (and the widgets
/// under it) depends on all the tabs there: an offline PanelUi with fewer tabs than the
/// walkthrough's puts its rectangles beside the app's. The walkthrough always has the Planner,
/// Review, Slice and Comfort tabs (PanelController, Walkthrough::create_renderers), and the PTF
/// files tab when the scene names user PTFs.
#pragma once

#include "panel/panel_comfort_tab.hpp"
#include "panel/panel_planner_tab.hpp"
#include "panel/panel_review_tab.hpp"
#include "panel/panel_slice_tab.hpp"
#include "panel/panel_ui.hpp"

namespace wifixr::test {

struct WalkthroughTabs {
  app::PlannerTab planner;
  app::ReviewTab review;
  app::SliceTab slice;
  app::ComfortTab comfort;

  /// `session` backs the Planner tab (null: a tab with nothing fitted); `review` the Review tab's
  /// pins, viewpoints and A/B (default: none, enough for the tab bar's layout).
  explicit WalkthroughTabs(app::PlannerSession* session = nullptr, const app::ReviewContext& context = {})
      : planner(session) {
    review.set_context(context);
  }
  WalkthroughTabs(const WalkthroughTabs&) = delete;
  WalkthroughTabs& operator=(const WalkthroughTabs&) = delete;

  /// Registers every tab on `ui` (it observes them: this outlives `ui`'s frames).
  void attach(app::PanelUi& ui) {
    ui.set_planner_tab(&planner);
    ui.set_review_tab(&review);
    ui.set_slice_tab(&slice);
    ui.set_comfort_tab(&comfort);
  }
};

}  // namespace wifixr::test
