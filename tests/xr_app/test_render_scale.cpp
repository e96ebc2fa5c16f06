// @brief The frame budget on the simulator: `--render-scale F` renders and submits F of each
// recommended side as the views' imageRect (swapchains stay full size), the picture in that
// rect is the full-size picture at a lower resolution (per view and multiview), and `auto`
// under a budget no frame can meet (a 1000 Hz display: 1 ms per frame) goes down to its floor,
// the submitted rects shrinking with it, its captures the same as a fixed render at that scale.
//
// Every run is the real `wifixr` through the real Khronos loader with the OpenXR core validation
// layer and Vulkan validation on (tests/support/xr_script_support.hpp); any report fails.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "assets/scene/map_image.hpp"
#include "golden_image.hpp"
#include "xr_script_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using wifixr::assets::Rgba8Image;

namespace {

constexpr int kEye = 128;        // recommended per-eye size of every run (square)
constexpr int kFrames = 6;       // fixed-scale runs
constexpr int kAutoFrames = 24;  // the auto run and its fixed-floor twin
constexpr float kFloor = 0.3f;   // FrameBudgetOptions::floor
constexpr int kFloorPx = 38;     // round(128 × 0.3)

struct WalkRun {
  wifixr::test::ScriptedResult result;
  fs::path dir;
};

Rgba8Image load_rgba(const fs::path& png) {
  auto img = wifixr::assets::load_image(png);
  return img.ok() ? std::move(img).value() : Rgba8Image{};
}

// 2×2 box filter (in the stored sRGB values): the full-size picture at the half-size grid.
Rgba8Image half_of(const Rgba8Image& full) {
  Rgba8Image out;
  out.width = full.width / 2;
  out.height = full.height / 2;
  out.pixels.resize(std::size_t(out.width) * out.height * 4);
  for (std::uint32_t y = 0; y < out.height; ++y)
    for (std::uint32_t x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx)
            sum += full.pixels[((std::size_t(2 * y + dy) * full.width) + 2 * x + dx) * 4 + c];
        out.pixels[(std::size_t(y) * out.width + x) * 4 + c] = std::uint8_t((sum + 2) / 4);
      }
  return out;
}

double mean_abs_difference(const Rgba8Image& a, const Rgba8Image& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.empty()) return 1e9;
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    if (i % 4 != 3) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
  return sum / (double(a.pixels.size()) * 0.75);
}

std::vector<json> read_trace(const fs::path& file) {
  std::vector<json> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(json::parse(line));
  return lines;
}

class RenderScale : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = wifixr::test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "render-scale");
    ASSERT_TRUE(
        wifixr::test::generate_campus(WIFIXR_EXE, dir_ / "campus", "--seed 5 --trees 300 --map-px 512"));
    // Standing on the campus looking north and a little down (buildings, trees, the volume,
    // sky), and 800 m above it looking down (nothing clipped, for lavapipe's multiview).
    std::ofstream walk(dir_ / "walk.txt");
    std::ofstream above(dir_ / "above.txt");
    for (int f = 0; f < kAutoFrames; ++f) {
      walk << f / 90.0 << " head.pos=0,1.65," << -0.05 * f << " head.rot=-0.0871557,0,0,0.9961947\n";
      above << f / 90.0 << " head.pos=0,800,0 head.rot=-0.707107,0,0,0.707107\n";
    }
    walk.close();
    above.close();
    full_ = run("full", "walk.txt", kFrames, {3, 5}, "--render-scale 1");
    half_ = run("half", "walk.txt", kFrames, {3, 5}, "--render-scale 0.5");
    full_mv_ = run("full-mv", "above.txt", kFrames, {3, 5}, "--stereo multiview --render-scale 1");
    half_mv_ = run("half-mv", "above.txt", kFrames, {3, 5}, "--stereo multiview --render-scale 0.5");
    // 1000 Hz: a 1 ms display period, which no frame on any CPU renderer meets.
    auto_ = run("auto", "walk.txt", kAutoFrames, {1, kAutoFrames - 1}, "--render-scale auto",
                "WIFIXR_SIM_REFRESH_HZ=1000");
    floor_ = run("floor", "walk.txt", kAutoFrames, {kAutoFrames - 1}, "--render-scale 0.3");
  }
  static void TearDownTestSuite() { wifixr::test::remove_output_if_passed(dir_); }

  static WalkRun run(const std::string& name, const std::string& path, int frames, std::vector<int> captures,
                     const std::string& args, const std::string& env = "") {
    wifixr::test::ScriptedRun r;
    r.dir = dir_ / name;
    fs::create_directories(r.dir);
    r.scene = dir_ / "campus" / "scene.json";
    r.path_file = dir_ / path;
    r.eye_px = kEye;
    r.frames = frames;
    r.capture_frames = std::move(captures);
    r.extra_env = env;
    r.extra_args = args;
    return {wifixr::test::run_scripted_walkthrough(r), r.dir};
  }

  static json frame_json(const WalkRun& r, int frame) {
    return wifixr::test::capture_record(r.dir / "captures", frame);
  }
  static Rgba8Image eye_png(const WalkRun& r, int frame, int eye) {
    const json j = frame_json(r, frame);
    if (j.is_null() || j["layers"].empty()) return {};
    return load_rgba(wifixr::test::capture_png(r.dir / "captures", j, eye));
  }
  static void expect_clean(const WalkRun& r) {
    ASSERT_EQ(r.result.exit_code, 0) << r.result.log;
    EXPECT_EQ(wifixr::test::validation_reports(r.dir, r.result.log), "") << r.result.log;
  }
  // Every view of the captured `frame` submits rect {0, 0, px, px} of a kEye² swapchain (colour
  // and depth), and its PNG is that rect.
  static void expect_rects(const WalkRun& r, int frame, int px) {
    const json j = frame_json(r, frame);
    ASSERT_FALSE(j.is_null()) << "no capture of frame " << frame << " in " << r.dir;
    ASSERT_EQ(j["layers"].size(), 1u) << j.dump();
    const auto& views = j["layers"][0]["views"];
    ASSERT_EQ(views.size(), 2u);
    for (int eye = 0; eye < 2; ++eye) {
      const json& v = views[eye];
      EXPECT_EQ(v["swapchain"]["width"].get<int>(), kEye) << v.dump();
      EXPECT_EQ(v["swapchain"]["height"].get<int>(), kEye) << v.dump();
      EXPECT_EQ(v["image_rect"], json({{"x", 0}, {"y", 0}, {"width", px}, {"height", px}})) << v.dump();
      ASSERT_TRUE(v.contains("depth")) << v.dump();
      EXPECT_EQ(v["depth"]["image_rect"], v["image_rect"]) << v.dump();
      const Rgba8Image png = eye_png(r, frame, eye);
      EXPECT_EQ(png.width, std::uint32_t(px));
      EXPECT_EQ(png.height, std::uint32_t(px));
    }
  }
  // The half-scale capture against the full-scale capture scaled down 2×2: the same picture.
  // Edges (building outlines, tree cards, band boundaries) land on different pixels at the two
  // resolutions, so single pixels may differ a lot; the share of them and the mean are bounded.
  static void expect_half_is_full_downscaled(const WalkRun& full, const WalkRun& half,
                                             const std::string& tag) {
    for (int frame : {3, 5})
      for (int eye = 0; eye < 2; ++eye) {
        const Rgba8Image f = eye_png(full, frame, eye), h = eye_png(half, frame, eye);
        ASSERT_EQ(f.width, std::uint32_t(kEye));
        ASSERT_EQ(h.width, std::uint32_t(kEye / 2));
        const Rgba8Image expected = half_of(f);
        const std::string name =
            "render_scale_" + tag + "_f" + std::to_string(frame) + (eye ? "_right" : "_left");
        const double mean = mean_abs_difference(h, expected);
        std::printf("%s: mean |difference| %.2f of 255\n", name.c_str(), mean);
        EXPECT_TRUE(wifixr::test::matches_image(h, expected, name, {48, 0.06}));
        EXPECT_LT(mean, 4.5) << name;  // about twice what lavapipe gives
      }
  }

  static fs::path dir_;
  static WalkRun full_, half_, full_mv_, half_mv_, auto_, floor_;
};
fs::path RenderScale::dir_;
WalkRun RenderScale::full_, RenderScale::half_, RenderScale::full_mv_, RenderScale::half_mv_,
    RenderScale::auto_, RenderScale::floor_;

}  // namespace

TEST_F(RenderScale, EveryRunEndsCleanlyWithNoValidationReports) {
  for (const WalkRun* r : {&full_, &half_, &full_mv_, &half_mv_, &auto_, &floor_}) {
    SCOPED_TRACE(r->dir.string());
    expect_clean(*r);
  }
  EXPECT_NE(full_mv_.result.log.find("(multiview stereo)"), std::string::npos) << full_mv_.result.log;
  EXPECT_NE(half_mv_.result.log.find("(multiview stereo)"), std::string::npos) << half_mv_.result.log;
}

TEST_F(RenderScale, StartUpPrintsTheRenderSize) {
  EXPECT_NE(full_.result.log.find("Render size: 2x128x128 of 2x128x128 (render scale 1)"), std::string::npos)
      << full_.result.log;
  EXPECT_NE(half_.result.log.find("Render size: 2x64x64 of 2x128x128 (render scale 0.5)"), std::string::npos)
      << half_.result.log;
  EXPECT_NE(auto_.result.log.find("Render size: 2x64x64 of 2x128x128 (render scale auto: from 0.5"),
            std::string::npos)
      << auto_.result.log;
}

TEST_F(RenderScale, FixedHalfScaleSubmitsExactlyHalfSizeRectsOfFullSizeSwapchains) {
  expect_clean(half_);
  expect_clean(half_mv_);
  for (int frame : {3, 5}) {
    expect_rects(full_, frame, kEye);
    expect_rects(half_, frame, kEye / 2);
    expect_rects(full_mv_, frame, kEye);
    expect_rects(half_mv_, frame, kEye / 2);
  }
  const auto trace = read_trace(half_.dir / "trace.jsonl");
  ASSERT_EQ(trace.size(), std::size_t(kFrames));
  for (const json& t : trace) {
    EXPECT_FLOAT_EQ(t["render_scale"].get<float>(), 0.5f) << t.dump();
    EXPECT_EQ(t["render_px"], json::array({kEye / 2, kEye / 2})) << t.dump();
    EXPECT_GT(t["frame_ms"].get<double>(), 0.0) << t.dump();
  }
}

TEST_F(RenderScale, AHalfScaleCaptureIsTheFullSizePictureAtHalfResolutionPerView) {
  expect_half_is_full_downscaled(full_, half_, "per_view");
}

TEST_F(RenderScale, AHalfScaleCaptureIsTheFullSizePictureAtHalfResolutionMultiview) {
  expect_half_is_full_downscaled(full_mv_, half_mv_, "multiview");
}

TEST_F(RenderScale, AutoUnderAnImpossibleBudgetLowersTheScaleToItsFloor) {
  expect_clean(auto_);
  const auto trace = read_trace(auto_.dir / "trace.jsonl");
  ASSERT_EQ(trace.size(), std::size_t(kAutoFrames)) << auto_.result.log;
  EXPECT_FLOAT_EQ(trace[1]["render_scale"].get<float>(), 0.5f);  // FrameBudgetOptions::start
  EXPECT_FLOAT_EQ(trace.back()["render_scale"].get<float>(), kFloor);
  EXPECT_EQ(trace.back()["render_px"], json::array({kFloorPx, kFloorPx}));
  float previous = 1.0f;
  for (const json& t : trace) {
    EXPECT_NEAR(t["period_ms"].get<double>(), 1.0, 1e-3) << t.dump();
    EXPECT_LE(t["render_scale"].get<float>(), previous)
        << "the scale rose under an impossible budget: " << t.dump();
    previous = t["render_scale"].get<float>();
  }
  // The submitted rects shrink with it: half size at the first rendered frame, the floor's at the end.
  expect_rects(auto_, 1, kEye / 2);
  expect_rects(auto_, kAutoFrames - 1, kFloorPx);
  EXPECT_NE(auto_.result.log.find("render scale 0.3: 2x38x38 of 2x128x128"), std::string::npos)
      << auto_.result.log;
}

TEST_F(RenderScale, AutoCapturesAtTheFloorMatchAFixedRenderAtThatScale) {
  expect_clean(auto_);
  expect_clean(floor_);
  expect_rects(floor_, kAutoFrames - 1, kFloorPx);
  for (int eye = 0; eye < 2; ++eye) {
    const Rgba8Image a = eye_png(auto_, kAutoFrames - 1, eye), f = eye_png(floor_, kAutoFrames - 1, eye);
    EXPECT_TRUE(wifixr::test::matches_image(
        a, f, std::string("render_scale_auto_floor") + (eye ? "_right" : "_left"), {3, 0.002}));
  }
}

TEST(RenderScaleOption, BadValuesAreUsageErrors) {
  for (const char* value : {"nan", "0", "-1", "1.5", "inf", "half", "0.5x", ""}) {
    const std::string log =
        (fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("render-scale-usage-" + std::to_string(::getpid()) + ".log"))
            .string();
    const std::string cmd = "WIFIXR_SIMULATOR_MANIFEST=" + std::string(WIFIXR_SIMULATOR_MANIFEST) + " " +
                            WIFIXR_EXE + " --simulator --headless --frames 1 --render-scale '" + value +
                            "' > " + log + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::stringstream out;
    out << std::ifstream(log).rdbuf();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2)
        << "--render-scale '" << value << "': " << out.str();
    EXPECT_NE(out.str().find("--render-scale: expected 'auto' or a number in (0, 1]"), std::string::npos)
        << value << ": " << out.str();
    fs::remove(log);
  }
}
