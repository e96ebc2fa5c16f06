// @brief PtfLibrary: folder listing, last good PTF after a failed reload, values persisted across
// runs (debounced), background compiles.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "job_gate.hpp"
#include "ptf/ptf_library.hpp"
#include "ptf_test_files.hpp"
#include "render/volume_renderer.hpp"

using namespace wifixr;

namespace {

std::string ptf_text(const std::string& extra_param, const std::string& body_line) {
  return "// Library test PTF.\n"
         "// @param float gain = 1 [0, 2]\n" +
         extra_param +
         "PtfOutput ptf_user(PtfSample s) {\n"
         "  PtfOutput o = PtfOutput(vec3(1.0), 0.0);\n" +
         body_line +
         "\n  return o;\n"
         "}\n";
}

}  // namespace

TEST(PtfLibrary, ListsAFolderAndSelects) {
  test::TempFolder dir("ptf-lib-folder");
  test::write_text(dir.path / "b.ptf.glsl", ptf_text("", "  o.opacity = gain;"));
  test::write_text(dir.path / "a.ptf.glsl", ptf_text("", "  o.opacity = 0.5 * gain;"));
  test::write_text(dir.path / "notes.txt", "not a PTF");
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  ptf::PtfLibrary lib(compiler, {});
  lib.add_folder(dir.path);
  EXPECT_TRUE(lib.poll());
  ASSERT_EQ(lib.entries().size(), 2u);
  EXPECT_EQ(lib.entries()[0].name, "a");
  EXPECT_EQ(lib.entries()[1].name, "b");
  ASSERT_NE(lib.current(), nullptr);
  EXPECT_EQ(lib.current()->name, "a");
  EXPECT_FALSE(lib.poll()) << "nothing changed";
  ASSERT_TRUE(lib.select("b").ok());
  EXPECT_TRUE(lib.poll()) << "a new selection is a module change";
  EXPECT_FALSE(lib.select("zzz").ok());
  ASSERT_EQ(lib.params().size(), 1u);
  EXPECT_EQ(lib.params()[0].name, "gain");
}

TEST(PtfLibrary, FailedReloadKeepsTheLastGoodVersionAndReportsTheLine) {
  test::TempFolder dir("ptf-lib-reload");
  const auto file = dir.path / "live.ptf.glsl";
  test::write_text(file, ptf_text("", "  o.opacity = gain;"));
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  ptf::PtfLibrary lib(compiler, {});
  lib.add_file(file);
  ASSERT_TRUE(lib.poll());
  ASSERT_TRUE(lib.current() && lib.current()->good);
  const std::string good_key = lib.current()->good->key;
  // Line 6 of the new text is broken (one line longer, so the size differs even within one mtime tick).
  test::write_text(file, ptf_text("\n", "  o.opacity = gain +;"));
  EXPECT_FALSE(lib.poll()) << "a failed compile is not a module change";
  ASSERT_TRUE(lib.current()->good);
  EXPECT_EQ(lib.current()->good->key, good_key);
  EXPECT_NE(lib.last_error().find(file.string() + ":6:"), std::string::npos) << lib.last_error();
  EXPECT_NE(lib.messages().back().find("last good version stays in use"), std::string::npos);
  // Fixed again: a new module.
  test::write_text(file, ptf_text("", "  o.opacity = 0.25 * gain;"));
  EXPECT_TRUE(lib.poll());
  EXPECT_TRUE(lib.last_error().empty());
  EXPECT_NE(lib.current()->good->key, good_key);
}

TEST(PtfLibrary, ValuesPersistAcrossRunsAndReloads) {
  test::TempFolder dir("ptf-lib-values");
  const auto file = dir.path / "v.ptf.glsl";
  const auto values = dir.path / "state" / "ptf_values.json";
  test::write_text(
      file, ptf_text("// @param color tint = (1, 1, 1)\n// @param bool on = true\n", "  o.opacity = gain;"));
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  {
    ptf::PtfLibrary lib(compiler, values);
    lib.add_file(file);
    lib.poll();
    ASSERT_TRUE(lib.set_value_text("gain", "1.5").ok());
    ASSERT_TRUE(lib.set_value_text("tint", "(0.5, 0.25, 0)").ok());
    ASSERT_TRUE(lib.set_value("on", {glm::vec3(0.0f)}).ok());
    auto bad = lib.set_value_text("gain", "7");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().reason.find("outside its range [0, 2]"), std::string::npos)
        << bad.error().message();
    EXPECT_FALSE(lib.set_value_text("nope", "1").ok());
    // A reload of the edited file keeps the values.
    test::write_text(file, ptf_text("// @param color tint = (1, 1, 1)\n// @param bool on = true\n",
                                    "  o.opacity = 0.5 * gain;"));
    EXPECT_TRUE(lib.poll());
    EXPECT_FLOAT_EQ(lib.value("gain")->v.x, 1.5f);
  }
  ASSERT_TRUE(std::filesystem::exists(values));
  ptf::PtfLibrary again(compiler, values);  // the next run
  again.add_file(file);
  again.poll();
  ASSERT_TRUE(again.value("gain"));
  EXPECT_FLOAT_EQ(again.value("gain")->v.x, 1.5f);
  EXPECT_FLOAT_EQ(again.value("tint")->v.y, 0.25f);
  EXPECT_FLOAT_EQ(again.value("on")->v.x, 0.0f);
  ptf::PtfParams params;
  again.write_params(params);
  const int tint_slot = again.params()[1].slot;
  EXPECT_FLOAT_EQ(params.user[0].x, 1.5f);
  EXPECT_FLOAT_EQ((&params.user[0].x)[tint_slot + 1], 0.25f);
}

TEST(PtfLibrary, SavedValueOutsideTheNewRangeFallsBackToTheDefault) {
  test::TempFolder dir("ptf-lib-range");
  const auto file = dir.path / "r.ptf.glsl";
  const auto values = dir.path / "values.json";
  test::write_text(values, R"({"r": {"gain": 5.0}})");
  test::write_text(file, ptf_text("", "  o.opacity = gain;"));
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  ptf::PtfLibrary lib(compiler, values);
  lib.add_file(file);
  lib.poll();
  EXPECT_FLOAT_EQ(lib.value("gain")->v.x, 1.0f);
  bool logged = false;
  for (const auto& m : lib.messages())
    logged = logged || m.find("does not fit its declaration") != std::string::npos;
  EXPECT_TRUE(logged);
}

// In the background, update() returns while glslang works: the worker is held inside a compile,
// and meanwhile update() keeps answering with the last good module; once the compile finishes,
// the next update() reports the new module.
TEST(PtfLibrary, BackgroundCompileNeverHoldsUpUpdateAndKeepsTheLastGood) {
  test::TempFolder dir("ptf-lib-background");
  const auto file = dir.path / "bg.ptf.glsl";
  test::write_text(file, ptf_text("", "  o.opacity = gain;"));
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  test::JobGate gate;
  ptf::PtfLibraryOptions options;
  options.background = true;
  options.before_compile = [&](const std::filesystem::path&) { gate.pass(); };
  ptf::PtfLibrary lib(compiler, {}, options);
  lib.add_file(file);
  lib.poll();
  EXPECT_TRUE(lib.wait_for_compiles());
  ASSERT_TRUE(lib.current() && lib.current()->good);
  const std::string first = lib.current()->good->key;

  gate.set_open(false);
  test::write_text(file, ptf_text("\n", "  o.opacity = 0.5 * gain;"));
  EXPECT_FALSE(lib.poll()) << "the new version is still compiling";
  gate.wait_entered(2);  // the worker is inside the second compile now
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(lib.update(true));
  EXPECT_TRUE(lib.compiling());
  EXPECT_TRUE(lib.current()->compiling);
  EXPECT_EQ(lib.current()->good->key, first) << "the last good module stays current";

  gate.set_open(true);
  EXPECT_TRUE(lib.wait_for_compiles());
  EXPECT_FALSE(lib.compiling());
  EXPECT_FALSE(lib.current()->compiling);
  EXPECT_NE(lib.current()->good->key, first);
}

// A library destroyed while its worker is inside a compile (two more queued) waits for it and
// stops: no hang, and nothing touched after destruction (ASan/UBSan build).
TEST(PtfLibrary, BackgroundLibraryDestroyedMidCompileStopsCleanly) {
  test::TempFolder dir("ptf-lib-stop");
  for (const char* n : {"a", "b", "c"})
    test::write_text(dir.path / (std::string(n) + ".ptf.glsl"), ptf_text("", "  o.opacity = gain;"));
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  test::JobGate gate;
  gate.open = false;
  ptf::PtfLibraryOptions options;
  options.background = true;
  options.before_compile = [&](const std::filesystem::path&) { gate.pass(); };
  std::thread opener;
  {
    ptf::PtfLibrary lib(compiler, {}, options);
    lib.add_folder(dir.path);
    lib.poll();
    gate.wait_entered(1);
    EXPECT_EQ(lib.entries().size(), 3u) << "entries are listed before they compile";
    opener = std::thread([&] { gate.set_open(true); });
  }
  opener.join();
  EXPECT_GE(gate.entered, 1);
}

// Saves are debounced: the first change is written at once, later ones at most every
// save_interval (by update()), and the last one by the destructor.
TEST(PtfLibrary, ValueSavesAreDebouncedAndFlushedAtTheEnd) {
  test::TempFolder dir("ptf-lib-debounce");
  const auto file = dir.path / "d.ptf.glsl";
  const auto values = dir.path / "values.json";
  test::write_text(file, ptf_text("", "  o.opacity = gain;"));
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  auto t = std::chrono::steady_clock::time_point{} + std::chrono::hours(1);
  ptf::PtfLibraryOptions options;
  options.clock = [&] { return t; };
  const auto saved_gain = [&] {
    const auto j = nlohmann::json::parse(test::read_text(values));
    return j["d"]["gain"].get<float>();
  };
  {
    ptf::PtfLibrary lib(compiler, values, options);
    lib.add_file(file);
    lib.poll();
    ASSERT_TRUE(lib.set_value_text("gain", "1.25").ok());
    EXPECT_EQ(lib.values_writes(), 1u);
    EXPECT_FLOAT_EQ(saved_gain(), 1.25f);
    for (int i = 0; i < 40; ++i) {  // a slider dragged over 0.4 s, one change per 10 ms
      t += std::chrono::milliseconds(10);
      ASSERT_TRUE(lib.set_value("gain", {glm::vec3(1.0f + 0.02f * float(i), 0, 0)}).ok());
      lib.update(false);
    }
    EXPECT_EQ(lib.values_writes(), 1u) << "no write within 0.5 s of the previous one";
    t += std::chrono::milliseconds(100);
    lib.update(false);
    EXPECT_EQ(lib.values_writes(), 2u) << "written once due";
    EXPECT_FLOAT_EQ(saved_gain(), 1.78f);
    ASSERT_TRUE(lib.set_value_text("gain", "0.5").ok());
    EXPECT_EQ(lib.values_writes(), 2u);
  }
  EXPECT_FLOAT_EQ(saved_gain(), 0.5f) << "the destructor writes the unsaved value";
}
