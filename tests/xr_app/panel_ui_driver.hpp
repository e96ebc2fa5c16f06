/// @brief Drives PanelUi as the walkthrough does, without a GPU: synthetic pointer frames (hover,
/// press, release at a widget's centre, in panel pixels) over the default campus's networks.
#pragma once

#include <gtest/gtest.h>

#include <glm/vec2.hpp>
#include <string>

#include "panel/panel_ui.hpp"
#include "panel/pointer.hpp"
#include "ptf/analytic_layers.hpp"

namespace wifixr::test {

/// A base for panel fixtures: owns the UI and the parameters it edits.
class PanelUiDriver {
 protected:
  PanelUiDriver() : layers_(ptf::default_campus_networks()), params_(ptf::default_params(layers_)) {}

  /// One UI frame at 90 Hz with pointer `p`.
  void frame(const app::PointerState& p) { ui_.frame(1.0f / 90.0f, p, true, params_, layers_, nullptr); }
  /// Where widget `id` is drawn now (a test failure, and an empty rectangle, when it is not).
  app::WidgetRect rect(const std::string& id) {
    frame({});  // twice: ImGui lays tab bars out a frame late
    frame({});
    auto r = ui_.widget_rect(id);
    EXPECT_TRUE(r) << id;
    return r.value_or(app::WidgetRect{});
  }
  /// Hover, press for two frames, release at `px`, then take the pointer away.
  void click(glm::vec2 px) {
    frame({true, px, false});
    frame({true, px, true});
    frame({true, px, true});
    frame({true, px, false});
    frame({false, {}, false});
  }

  ptf::WifiLayers layers_;
  ptf::PtfParams params_;
  app::PanelUi ui_;
};

}  // namespace wifixr::test
