// @brief The panel's "PTF files" tab without a GPU: PanelUi driven by synthetic ImGui mouse events
// over a real PtfLibrary (real files, glslang compiles): the list switches PTFs, the widgets
// follow the @param declarations and set values (persisted), errors show with the user's line.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "../ptf/ptf_test_files.hpp"
#include "panel/panel_ui.hpp"
#include "panel_ui_driver.hpp"
#include "ptf/analytic_layers.hpp"
#include "ptf/ptf_library.hpp"
#include "render/volume_renderer.hpp"

using namespace wifixr;
using namespace wifixr::app;

namespace {

// Every @param type in one PTF.
const char* kAllTypes =
    "// Every parameter type.\n"
    "// @param float gain = 1 [0, 2]\n"
    "// @param int count = 2 [1, 8]\n"
    "// @param bool fade = true\n"
    "// @param color tint = (1, 0.5, 0.25)\n"
    "PtfOutput ptf_user(PtfSample s) {\n"
    "  int n = count;\n"
    "  return PtfOutput(tint, fade ? gain * 0.1 * float(n) : 0.0);\n"
    "}\n";

class PanelPtfTab : public ::testing::Test, protected test::PanelUiDriver {
 protected:
  PanelPtfTab() : dir_("panel-ptf-tab"), compiler_(render::volume_ptf_host(), {}) {
    test::write_text(dir_.path / "threshold.ptf.glsl",
                     test::read_text(test::examples_dir() / "threshold.ptf.glsl"));
    test::write_text(dir_.path / "strongest.ptf.glsl",
                     test::read_text(test::examples_dir() / "strongest.ptf.glsl"));
    test::write_text(dir_.path / "all_types.ptf.glsl", kAllTypes);
    std::string broken = test::read_text(test::examples_dir() / "strongest.ptf.glsl");
    broken.replace(broken.find("int best = ptf_strongest(s);"), 28, "int best = ptf_strongest(s)");  // line 5
    test::write_text(dir_.path / "broken.ptf.glsl", broken);
    test::write_text(dir_.path / "bad_param.ptf.glsl",
                     "// A default outside its range.\n// @param float gain = 3 [0, 2]\n"
                     "PtfOutput ptf_user(PtfSample s) { return PtfOutput(vec3(1.0), gain); }\n");
    lib_ = std::make_unique<ptf::PtfLibrary>(compiler_, values_file());
    lib_->add_file(dir_.path / "threshold.ptf.glsl");
    lib_->add_folder(dir_.path);
    lib_->poll();
    ui_.set_ptf_library(lib_.get());
    click(rect("tab_ptf_files").centre());
  }
  std::filesystem::path values_file() const { return dir_.path / "values.json"; }
  // Clicks the slider `id` at `share` of its width from the left (the value jumps there).
  void click_slider(const std::string& id, float share) {
    const WidgetRect r = rect(id);  // the slider's frame
    click({r.min.x + share * (r.max.x - r.min.x), r.centre().y});
  }

  ~PanelPtfTab() override { ui_.set_ptf_library(nullptr); }  // the UI (a base) outlives lib_

  test::TempFolder dir_;
  ptf::PtfCompiler compiler_;
  std::unique_ptr<ptf::PtfLibrary> lib_;
};

bool inside_panel(const WidgetRect& r) {
  return r.min.x >= 0.0f && r.min.y >= 0.0f && r.max.x <= float(kPanelPx.x) && r.max.y <= float(kPanelPx.y);
}

}  // namespace

TEST_F(PanelPtfTab, ListsTheLibraryAndSwitchesOnClick) {
  ASSERT_EQ(lib_->entries().size(), 5u);
  for (const auto& e : lib_->entries()) EXPECT_TRUE(inside_panel(rect("ptf_file_" + e.name))) << e.name;
  EXPECT_TRUE(inside_panel(rect("ptf_file_builtin")));
  EXPECT_EQ(ui_.widget_text("ptf_current").value_or(""), "current: threshold.ptf.glsl");
  click(rect("ptf_file_strongest").centre());
  ASSERT_NE(lib_->current(), nullptr);
  EXPECT_EQ(lib_->current()->name, "strongest");
  frame({});
  EXPECT_EQ(ui_.widget_text("ptf_current").value_or(""), "current: strongest.ptf.glsl");
  EXPECT_TRUE(rect("ptf_param_opacity_gain").max.x > 0.0f) << "the new PTF's parameters replace the old ones";
  EXPECT_FALSE(ui_.widget_rect("ptf_param_threshold_dbm"));
  click(rect("ptf_file_builtin").centre());
  EXPECT_EQ(lib_->current(), nullptr) << "the built-in PTF";
}

TEST_F(PanelPtfTab, ThresholdSliderSetsTheValueWhereClickedAndItPersists) {
  for (const char* id :
       {"ptf_param_threshold_dbm", "ptf_param_width_db", "ptf_param_opacity", "ptf_param_highlight"})
    EXPECT_TRUE(inside_panel(rect(id))) << id;
  click_slider("ptf_param_threshold_dbm", 0.0f);
  EXPECT_FLOAT_EQ(lib_->value("threshold_dbm")->v.x, -100.0f) << "the slider's left end is its minimum";
  click_slider("ptf_param_threshold_dbm", 0.25f);
  const float quarter = lib_->value("threshold_dbm")->v.x;
  EXPECT_GT(quarter, -90.0f);
  EXPECT_LT(quarter, -75.0f);
  lib_->flush_values();
  const auto j = nlohmann::json::parse(test::read_text(values_file()));
  EXPECT_FLOAT_EQ(j["threshold"]["threshold_dbm"].get<float>(), quarter);
  ptf::PtfParams p;
  lib_->write_params(p);
  EXPECT_FLOAT_EQ(p.user[0].x, quarter) << "the volume pass gets the new value";
}

TEST_F(PanelPtfTab, EveryParameterTypeHasItsWidget) {
  click(rect("ptf_file_all_types").centre());
  ASSERT_EQ(lib_->current()->name, "all_types");
  for (const char* id :
       {"ptf_param_gain", "ptf_param_count", "ptf_param_fade", "ptf_param_tint", "ptf_reset"})
    EXPECT_TRUE(inside_panel(rect(id))) << id;
  click(rect("ptf_param_fade").centre());
  EXPECT_EQ(lib_->value("fade")->v.x, 0.0f) << "the checkbox turns the bool off";
  click_slider("ptf_param_count", 0.999f);
  EXPECT_EQ(lib_->value("count")->v.x, 8.0f) << "the int slider's right end is its maximum";
  click_slider("ptf_param_gain", 0.5f);
  EXPECT_NEAR(lib_->value("gain")->v.x, 1.0f, 0.05f);
  // The colour edit's first field is red: held and dragged left, red goes down, green and blue stay.
  const WidgetRect tint = rect("ptf_param_tint");
  glm::vec2 px{tint.min.x + 10.0f, tint.centre().y};
  frame({true, px, false});
  frame({true, px, true});
  for (int i = 0; i < 8; ++i) {
    px.x -= 8.0f;
    frame({true, px, true});
  }
  frame({true, px, false});
  EXPECT_LT(lib_->value("tint")->v.x, 0.95f);
  EXPECT_GT(lib_->value("tint")->v.x, 0.0f);
  EXPECT_FLOAT_EQ(lib_->value("tint")->v.y, 0.5f);
  EXPECT_FLOAT_EQ(lib_->value("tint")->v.z, 0.25f);
  click(rect("ptf_reset").centre());
  EXPECT_FLOAT_EQ(lib_->value("tint")->v.x, 1.0f);
  EXPECT_EQ(lib_->value("fade")->v.x, 1.0f);
  EXPECT_EQ(lib_->value("count")->v.x, 2.0f);
}

TEST_F(PanelPtfTab, CompileErrorShowsInTheTabWithTheUserLine) {
  EXPECT_FALSE(ui_.widget_text("ptf_error")) << "threshold compiles: no error shown";
  click(rect("ptf_file_broken").centre());
  ASSERT_EQ(lib_->current()->name, "broken");
  frame({});
  const std::string shown = ui_.widget_text("ptf_error").value_or("");
  EXPECT_NE(shown.find((dir_.path / "broken.ptf.glsl").string() + ":6: "), std::string::npos) << shown;
  EXPECT_NE(shown.find("syntax error"), std::string::npos) << shown;
  EXPECT_TRUE(inside_panel(rect("ptf_error")));
}

TEST_F(PanelPtfTab, BadParameterDeclarationShowsItsMessage) {
  click(rect("ptf_file_bad_param").centre());
  ASSERT_EQ(lib_->current()->name, "bad_param");
  frame({});
  const std::string shown = ui_.widget_text("ptf_error").value_or("");
  EXPECT_NE(shown.find("bad_param.ptf.glsl:2: "), std::string::npos) << shown;
  EXPECT_NE(shown.find("`gain`: 3 is outside its range [0, 2]"), std::string::npos) << shown;
}

// A library of more files than the list box shows: the box keeps its height, files below it have
// no rectangle (they are not where a click would land), and clicking down the scrollbar with the
// laser brings the last file into the box, where a click selects it.
TEST_F(PanelPtfTab, ALongFileListScrollsAndItsLastFileCanBeClicked) {
  const std::string text = test::read_text(test::examples_dir() / "threshold.ptf.glsl");
  for (int i = 0; i < 30; ++i) {  // one content: one compile (the compiler's memory cache)
    char name[32];
    std::snprintf(name, sizeof name, "z%02d.ptf.glsl", i);
    test::write_text(dir_.path / name, text);
  }
  lib_->poll();
  ASSERT_EQ(lib_->entries().size(), 35u);
  const WidgetRect box = rect("ptf_file_list");
  EXPECT_TRUE(inside_panel(box));
  EXPECT_LT(box.max.y - box.min.y, 0.5f * float(kPanelPx.y)) << "the box does not grow with the library";
  EXPECT_TRUE(inside_panel(rect("ptf_param_threshold_dbm")))
      << "the current PTF's parameters stay on the panel";
  EXPECT_FALSE(ui_.widget_rect("ptf_file_z29")) << "the last file is below the box";
  const WidgetRect bar = rect("ptf_file_scrollbar");
  EXPECT_GE(bar.max.x - bar.min.x, 20.0f) << "a scrollbar wide enough for the laser";
  for (int i = 0; i < 12 && !ui_.widget_rect("ptf_file_z29"); ++i) {
    click({bar.centre().x, bar.max.y - 4.0f});  // the track's bottom: a page down
    frame({});
  }
  const auto last = ui_.widget_rect("ptf_file_z29");
  ASSERT_TRUE(last) << "the last file never scrolled into the box";
  EXPECT_GE(last->min.y, box.min.y);
  EXPECT_LE(last->max.y, box.max.y);
  EXPECT_FALSE(ui_.widget_rect("ptf_file_builtin")) << "the top of the list scrolled out";
  click(last->centre());
  ASSERT_NE(lib_->current(), nullptr);
  EXPECT_EQ(lib_->current()->name, "z29");
}
