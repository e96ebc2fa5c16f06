// @brief CI stereo frame checks: wifixr on the simulator, headless, scripted walk; captures checked.
//
// Runs the real executable through the real Khronos loader with the OpenXR core validation
// layer and the Vulkan validation layer on, then reads the simulator's per-frame captures.
#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "assets/scene/gltf_mesh.hpp"
#include "assets/scene/scene.hpp"
#include "golden_image.hpp"
#include "scene_volume.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"
#include "walkthrough_views.hpp"
#include "xr/stage_frame.hpp"
#include "xr_script_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kEye = 192;    // small eyes: lavapipe renders 2 × 192² quickly
constexpr int kFrames = 40;  // the walk's length in frames
// A thin red pole placed for the test, 0.1 m square, 3 m tall, at ENU (0.6, 4.0): the stage
// origin is the manifest's look-at point (0, 0), so in stage space it stands at x = 0.6, z = −4.
constexpr float kPoleEast = 0.6f, kPoleNorth = 4.0f, kPoleHalf = 0.05f, kPoleTop = 3.0f;

struct Image {
  int w = 0, h = 0, channels = 0;
  std::vector<std::uint16_t> px;  // 8-bit images widened, 16-bit kept
  [[nodiscard]] std::uint16_t at(int x, int y, int c = 0) const {
    return px[(std::size_t(y) * w + x) * channels + c];
  }
};

Image load(const fs::path& p) {
  Image img;
  if (stbi_is_16_bit(p.c_str())) {
    std::uint16_t* data = stbi_load_16(p.c_str(), &img.w, &img.h, &img.channels, 0);
    if (!data) return img;
    img.px.assign(data, data + std::size_t(img.w) * img.h * img.channels);
    stbi_image_free(data);
  } else {
    unsigned char* data = stbi_load(p.c_str(), &img.w, &img.h, &img.channels, 0);
    if (!data) return img;
    img.px.assign(data, data + std::size_t(img.w) * img.h * img.channels);
    stbi_image_free(data);
  }
  return img;
}

struct EyeView {
  glm::vec3 pos;
  glm::quat rot;     // view → stage
  float l, r, u, d;  // tangents of the FOV angles
  float near_m;
};

EyeView eye_view(const json& v) {
  EyeView e;
  const auto& p = v["pose"]["position_m"];
  const auto& q = v["pose"]["orientation_xyzw"];
  e.pos = {p[0].get<float>(), p[1].get<float>(), p[2].get<float>()};
  e.rot = glm::quat(q[3].get<float>(), q[0].get<float>(), q[1].get<float>(), q[2].get<float>());
  const auto& f = v["fov_rad"];
  e.l = std::tan(f["left"].get<float>());
  e.r = std::tan(f["right"].get<float>());
  e.u = std::tan(f["up"].get<float>());
  e.d = std::tan(f["down"].get<float>());
  e.near_m = v["depth"]["far_z"].get<float>();  // reversed Z: the near plane is farZ
  return e;
}

class StereoWalk : public wifixr::test::VulkanTest {
 protected:
  static void SetUpTestSuite() {
    dir_ = wifixr::test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "stereo-walk");
    const fs::path campus = dir_ / "campus";
    ASSERT_TRUE(wifixr::test::generate_campus(WIFIXR_EXE, campus, "--seed 5 --trees 400 --map-px 1024"));
    auto buildings = wifixr::assets::load_gltf_mesh(campus / "buildings.glb");
    ASSERT_TRUE(buildings.ok()) << buildings.error().message();
    wifixr::test::append_box(*buildings, {kPoleEast - kPoleHalf, kPoleNorth - kPoleHalf, 0.0f},
                             {kPoleEast + kPoleHalf, kPoleNorth + kPoleHalf, kPoleTop}, {0.9f, 0.02f, 0.02f});
    ASSERT_TRUE(wifixr::assets::write_glb(campus / "buildings.glb", *buildings).ok());
    // Walk 12 m forward (north) in 30 frames, then turn 60° left in 10 frames; one sample per frame.
    std::ofstream path(dir_ / "walk.txt");
    path << "# t_s fields (one sample per frame)\n";
    for (int f = 0; f < kFrames; ++f) {
      const double z = -12.0 * std::min(f, 30) / 30.0;
      const double yaw = f <= 30 ? 0.0 : 60.0 * (f - 30) / 10.0;
      path << f / 90.0 << " head.pos=0,1.65," << z << " head.yaw_deg=" << yaw << "\n";
    }
    path.close();
    const std::string env = "WIFIXR_SIMULATOR_MANIFEST=" + std::string(WIFIXR_SIMULATOR_MANIFEST) +
                            " WIFIXR_SIM_EYE_WIDTH_PX=" + std::to_string(kEye) +
                            " WIFIXR_SIM_EYE_HEIGHT_PX=" + std::to_string(kEye) +
                            " WIFIXR_SIM_PACING=fast XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation"
                            " XR_CORE_VALIDATION_EXPORT_TYPE=text XR_CORE_VALIDATION_FILE_NAME=" +
                            (dir_ / "core_validation.txt").string();
    const std::string cmd = env + " " + WIFIXR_EXE + " --scene " + (campus / "scene.json").string() +
                            " --simulator --headless --validation --frames " + std::to_string(kFrames) +
                            " --path " + (dir_ / "walk.txt").string() + " --trace " +
                            (dir_ / "trace.jsonl").string() + " --capture " + (dir_ / "captures").string() +
                            " > " + (dir_ / "run.log").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::stringstream log;
    log << std::ifstream(dir_ / "run.log").rdbuf();
    log_ = log.str();
  }

  static void TearDownTestSuite() { wifixr::test::remove_output_if_passed(dir_); }

  static std::vector<int> captured_frames() {
    std::vector<int> frames;
    for (int f = 0; f < kFrames + 2; ++f)
      if (!frame_json(f).is_null()) frames.push_back(f);
    return frames;
  }
  static json frame_json(int f) { return wifixr::test::capture_record(dir_ / "captures", f); }

  static fs::path dir_;
  static int exit_code_;
  static std::string log_;
};
fs::path StereoWalk::dir_;
int StereoWalk::exit_code_ = -1;
std::string StereoWalk::log_;

}  // namespace

TEST_F(StereoWalk, RunEndsCleanlyWithNoValidationReports) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_EQ(wifixr::test::validation_reports(dir_, log_), "");
}

TEST_F(StereoWalk, FramesAndSessionStatesMatchTheScript) {
  ASSERT_EQ(exit_code_, 0) << log_;
  // The simulator ends the session after kFrames frames; the app renders every frame it may.
  EXPECT_NE(log_.find("(" + std::to_string(kFrames) + " in all)"), std::string::npos) << log_;
  EXPECT_NE(
      log_.find("session states: XR_SESSION_STATE_IDLE XR_SESSION_STATE_READY XR_SESSION_STATE_SYNCHRONIZED "
                "XR_SESSION_STATE_VISIBLE XR_SESSION_STATE_FOCUSED XR_SESSION_STATE_VISIBLE "
                "XR_SESSION_STATE_SYNCHRONIZED XR_SESSION_STATE_STOPPING XR_SESSION_STATE_IDLE "
                "XR_SESSION_STATE_EXITING"),
      std::string::npos)
      << log_;
  const auto frames = captured_frames();
  ASSERT_GE(frames.size(), std::size_t(kFrames - 2));
  for (std::size_t i = 1; i < frames.size(); ++i)
    EXPECT_EQ(frames[i], frames[i - 1] + 1) << "frames are contiguous";
}

TEST_F(StereoWalk, BothEyesRenderedEveryCapturedFrameNotBlankNotIdentical) {
  ASSERT_EQ(exit_code_, 0) << log_;
  int with_layers = 0;
  for (int f : captured_frames()) {
    const json j = frame_json(f);
    if (j["layers"].empty()) continue;  // the first frame may not be rendered (shouldRender)
    ++with_layers;
    const auto& views = j["layers"][0]["views"];
    ASSERT_EQ(views.size(), 2u);
    const Image left = load(dir_ / "captures" / views[0]["png"].get<std::string>());
    const Image right = load(dir_ / "captures" / views[1]["png"].get<std::string>());
    ASSERT_EQ(left.w, kEye);
    ASSERT_EQ(right.w, kEye);
    std::set<std::uint32_t> colours;
    std::size_t differing = 0;
    for (int y = 0; y < kEye; ++y)
      for (int x = 0; x < kEye; ++x) {
        colours.insert(left.at(x, y, 0) << 16 | left.at(x, y, 1) << 8 | left.at(x, y, 2));
        if (left.at(x, y, 0) != right.at(x, y, 0) || left.at(x, y, 1) != right.at(x, y, 1)) ++differing;
      }
    EXPECT_GT(colours.size(), 40u) << "frame " << f << ": the left eye looks blank";
    EXPECT_GT(differing, std::size_t(kEye * kEye / 100))
        << "frame " << f << ": both eyes show the same image";
  }
  EXPECT_GE(with_layers, kFrames - 2);
}

namespace {
// Projects a stage-space point into an eye's image: pixel coordinates (x right, y down, pixel
// centres at +0.5) and the distance along the view axis.
glm::vec3 project(const EyeView& e, glm::vec3 p_stage) {
  const glm::vec3 p = glm::inverse(e.rot) * (p_stage - e.pos);
  const float tx = p.x / -p.z, ty = p.y / -p.z;
  return {(tx - e.l) / (e.r - e.l) * kEye, (e.u - ty) / (e.u - e.d) * kEye, -p.z};
}
bool is_pole_red(const Image& img, int x, int y) {
  return img.at(x, y, 0) > 90 && img.at(x, y, 1) < img.at(x, y, 0) / 3 &&
         img.at(x, y, 2) < img.at(x, y, 0) / 3;
}
}  // namespace

// The test's pole, seen by each eye: its centre column where the submitted pose and FOV put it
// (horizontal disparity = IPD / distance), its top at the same row in both eyes (no vertical
// disparity), and the depth buffer holding its distance.
TEST_F(StereoWalk, LandmarkDisparityMatchesIpdAndDepth) {
  ASSERT_EQ(exit_code_, 0) << log_;
  for (int f : {3, 5, 7}) {
    const json j = frame_json(f);
    ASSERT_FALSE(j["layers"].empty());
    const auto& views = j["layers"][0]["views"];
    float top_row[2] = {0, 0};
    float measured_x[2] = {0, 0};
    for (int eye = 0; eye < 2; ++eye) {
      const EyeView e = eye_view(views[eye]);
      const Image color = load(dir_ / "captures" / views[eye]["png"].get<std::string>());
      const Image depth = load(dir_ / "captures" / views[eye]["depth"]["png"].get<std::string>());
      const glm::vec3 axis = project(e, {kPoleEast, 1.65f, -kPoleNorth});  // at eye height
      const int row = int(axis.y);
      ASSERT_TRUE(row >= 0 && row < kEye && axis.x > 0 && axis.x < kEye)
          << "frame " << f << ": pole out of view";
      // The red run on that row nearest the predicted column.
      int best_first = -1, best_last = -1;
      for (int x = 0; x < kEye; ++x) {
        if (!is_pole_red(color, x, row)) continue;
        int last = x;
        while (last + 1 < kEye && is_pole_red(color, last + 1, row)) ++last;
        if (best_first < 0 ||
            std::abs((x + last) / 2.0 - axis.x) < std::abs((best_first + best_last) / 2.0 - axis.x)) {
          best_first = x;
          best_last = last;
        }
        x = last;
      }
      ASSERT_GE(best_first, 0) << "frame " << f << " eye " << eye << ": no pole on row " << row;
      measured_x[eye] = (best_first + best_last + 1) / 2.0f;
      // Seen obliquely, a square pole shows one side face too: allow a pixel.
      EXPECT_NEAR(measured_x[eye], axis.x, 1.0f) << "frame " << f << " eye " << eye;
      const int cx = int(measured_x[eye]);
      const float dist = e.near_m / (depth.at(cx, row) / 65535.0f);
      EXPECT_NEAR(dist, axis.z, 0.03f * axis.z + 0.05f) << "frame " << f << " eye " << eye << ": depth";
      int top = row;
      while (top > 0 && is_pole_red(color, cx, top - 1)) --top;
      top_row[eye] = float(top);
      const glm::vec3 tip = project(e, {kPoleEast, kPoleTop, -kPoleNorth + kPoleHalf});
      if (tip.y >= 1.0f) {
        EXPECT_NEAR(top_row[eye], tip.y, 1.5f) << "frame " << f << " eye " << eye << ": pole top";
      }
    }
    EXPECT_LE(std::abs(top_row[0] - top_row[1]), 1.0f)
        << "frame " << f << ": vertical disparity (or both out of view)";
    EXPECT_GT(measured_x[0] - measured_x[1], 1.0f)
        << "frame " << f << ": a near pole sits further right in the left eye";
  }
}

// Every left-eye pixel with depth is reprojected into the right eye with the submitted poses and
// FOVs; there the right eye's own depth must agree, at the same image row (no vertical disparity).
TEST_F(StereoWalk, DepthOfTheLeftEyeAgreesInTheRightEye) {
  ASSERT_EQ(exit_code_, 0) << log_;
  int checked_frames = 0;
  for (int f : {10, 25, 35}) {
    const json j = frame_json(f);
    ASSERT_FALSE(j["layers"].empty());
    const auto& views = j["layers"][0]["views"];
    const EyeView L = eye_view(views[0]), R = eye_view(views[1]);
    // The eyes are IPD apart along the head's x axis.
    const glm::vec3 head_x = glm::mat3_cast(L.rot) * glm::vec3(1, 0, 0);
    EXPECT_NEAR(glm::dot(R.pos - L.pos, head_x), 0.063f, 1e-4f);
    const Image ld = load(dir_ / "captures" / views[0]["depth"]["png"].get<std::string>());
    const Image rd = load(dir_ / "captures" / views[1]["depth"]["png"].get<std::string>());
    ASSERT_EQ(ld.w, kEye);
    int samples = 0, agree = 0;
    double worst_row_error = 0.0;
    for (int y = 4; y < kEye; y += 6)
      for (int x = 4; x < kEye; x += 6) {
        const float depth = ld.at(x, y) / 65535.0f;
        if (depth < 0.002f) continue;  // sky, or farther than ~25 m where 16 bits get coarse
        const float dist = L.near_m / depth;
        const float tx = L.l + (x + 0.5f) / kEye * (L.r - L.l);
        const float ty = L.u - (y + 0.5f) / kEye * (L.u - L.d);
        const glm::vec3 p_stage = L.pos + L.rot * glm::vec3(tx * dist, ty * dist, -dist);
        const glm::vec3 p_r = glm::inverse(R.rot) * (p_stage - R.pos);
        const float rx = ((-p_r.x / p_r.z) - R.l) / (R.r - R.l) * kEye - 0.5f;
        const float ry = (R.u - (-p_r.y / p_r.z)) / (R.u - R.d) * kEye - 0.5f;
        const int ix = int(std::lround(rx)), iy = int(std::lround(ry));
        if (ix < 0 || iy < 0 || ix >= kEye || iy >= kEye) continue;
        ++samples;
        worst_row_error = std::max(worst_row_error, std::abs(double(ry) - y));
        const float expected = R.near_m / -p_r.z;  // reversed-Z depth the right eye should hold
        const float got = rd.at(ix, iy) / 65535.0f;
        if (std::abs(got - expected) <= 0.03f * expected + 2.0f / 65535.0f) ++agree;
      }
    ASSERT_GT(samples, 100) << "frame " << f << ": too few depth samples";
    // Silhouette edges and disocclusions disagree legitimately; the bulk must match.
    EXPECT_GT(agree, samples * 9 / 10) << "frame " << f << ": " << agree << " of " << samples << " agree";
    EXPECT_LT(worst_row_error, 0.01) << "frame " << f << ": vertical disparity";
    ++checked_frames;
  }
  EXPECT_EQ(checked_frames, 3);
}

namespace {
std::size_t differing_pixels(const Image& capture, const std::vector<std::uint8_t>& rgba, int tolerance) {
  std::size_t n = 0;
  for (int y = 0; y < kEye; ++y)
    for (int x = 0; x < kEye; ++x)
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(capture.at(x, y, c)) - int(rgba[(std::size_t(y) * kEye + x) * 4 + c])) > tolerance) {
          ++n;
          break;
        }
  return n;
}
}  // namespace

// Per-eye PTF: each captured eye matches an offline render from that eye's own position (so its
// view-dependent terms used its own view direction) and differs from one rendered from the
// centre eye or the other eye.
TEST_F(StereoWalk, EachEyeUsesItsOwnViewForThePtf) {
  ASSERT_EQ(exit_code_, 0) << log_;
  auto scene = wifixr::assets::load_scene(dir_ / "campus" / "scene.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  auto volume = wifixr::app::default_scene_volume(*scene);
  ASSERT_TRUE(volume.ok()) << volume.error().message();
  const int f = 20;
  const auto stage = wifixr::test::traced_stage(dir_ / "trace.jsonl", f);
  ASSERT_TRUE(stage) << "no trace line for frame " << f;
  wifixr::test::OfflineEyes offline(ctx(), *scene, volume->layers, kEye);
  const json views = frame_json(f)["layers"][0]["views"];
  const EyeView L = eye_view(views[0]), R = eye_view(views[1]);
  const glm::vec3 centre = 0.5f * (L.pos + R.pos);
  const std::size_t pixels = std::size_t(kEye) * kEye;
  for (int eye = 0; eye < 2; ++eye) {
    const Image capture = load(dir_ / "captures" / views[eye]["png"].get<std::string>());
    const glm::vec3 own = eye == 0 ? L.pos : R.pos, other = eye == 0 ? R.pos : L.pos;
    // From a given eye position (its own, or another), with this eye's orientation and FOV.
    const wifixr::test::CapturedEye e = wifixr::test::captured_eye(views[eye]);
    const auto from = [&](glm::vec3 pos) {
      return offline.render(wifixr::test::stage_eye_view(*stage, pos, e.rot_stage, e.fov), volume->params);
    };
    const std::size_t vs_own = differing_pixels(capture, from(own), 2);
    const std::size_t vs_centre = differing_pixels(capture, from(centre), 2);
    const std::size_t vs_other = differing_pixels(capture, from(other), 2);
    // 3 cm of eye offset moves silhouette rims and highlights by a pixel or so on a 192² eye:
    // a few hundred pixels, against (almost) none for the eye's own view.
    EXPECT_LT(vs_own, pixels / 500) << "eye " << eye << " vs its own view";
    EXPECT_GT(vs_centre, 2 * vs_own + pixels / 400)
        << "eye " << eye << " vs the centre eye (own: " << vs_own << ")";
    EXPECT_GT(vs_other, 2 * vs_own + pixels / 200)
        << "eye " << eye << " vs the other eye (own: " << vs_own << ")";
  }
}

// Golden per-eye images at the start of the walk, inside the campus after 12 m, and after the turn.
TEST_F(StereoWalk, PerEyeCapturesMatchGoldens) {
  ASSERT_EQ(exit_code_, 0) << log_;
  for (int f : {10, 30, 39}) {
    const json views = frame_json(f)["layers"][0]["views"];
    for (int eye = 0; eye < 2; ++eye) {
      const Image capture = load(dir_ / "captures" / views[eye]["png"].get<std::string>());
      ASSERT_EQ(capture.w, kEye);
      wifixr::assets::Rgba8Image actual{
          std::uint32_t(capture.w), std::uint32_t(capture.h),
          std::vector<std::uint8_t>(std::size_t(capture.w) * capture.h * 4, 255)};
      for (std::size_t i = 0; i < std::size_t(capture.w) * capture.h; ++i)
        for (int c = 0; c < 3; ++c)
          actual.pixels[i * 4 + c] = std::uint8_t(capture.px[i * capture.channels + c]);
      char name[64];
      std::snprintf(name, sizeof name, "stereo_walk_f%02d_%s", f, eye == 0 ? "left" : "right");
      // Same tolerance as the scene goldens: lavapipe is deterministic, but leave room for
      // sub-texel filtering differences across Mesa builds.
      EXPECT_TRUE(wifixr::test::matches_golden(actual, name, {3, 0.003}));
    }
  }
}
