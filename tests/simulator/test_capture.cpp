// @brief Headless capture: per-eye PNGs of what the client rendered, depth PNGs, JSON frame records.
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "sim_test_support.hpp"

namespace wifixr::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// Every pixel of an 8-bit RGB capture equals `rgb` within 1 (sRGB rounding).
void expect_uniform(const std::string& path, std::array<int, 3> rgb, uint32_t w, uint32_t h) {
  PngImage img;
  std::string err;
  ASSERT_TRUE(read_png(path, img, err)) << err;
  ASSERT_EQ(img.width, w);
  ASSERT_EQ(img.height, h);
  ASSERT_EQ(img.channels, 3);
  size_t bad = 0;
  for (size_t p = 0; p < size_t(w) * h; ++p)
    for (int k = 0; k < 3; ++k)
      if (std::abs(int(img.data8[p * 3 + k]) - rgb[k]) > 1) ++bad;
  EXPECT_EQ(bad, 0u) << path << " first pixel " << int(img.data8[0]) << "," << int(img.data8[1]) << ","
                     << int(img.data8[2]) << " expected " << rgb[0] << "," << rgb[1] << "," << rgb[2];
}

void expect_pose(const nlohmann::json& j, const XrPosef& p) {
  EXPECT_NEAR(j["position_m"][0].get<double>(), p.position.x, 1e-5);
  EXPECT_NEAR(j["position_m"][1].get<double>(), p.position.y, 1e-5);
  EXPECT_NEAR(j["position_m"][2].get<double>(), p.position.z, 1e-5);
  EXPECT_NEAR(j["orientation_xyzw"][0].get<double>(), p.orientation.x, 1e-5);
  EXPECT_NEAR(j["orientation_xyzw"][1].get<double>(), p.orientation.y, 1e-5);
  EXPECT_NEAR(j["orientation_xyzw"][2].get<double>(), p.orientation.z, 1e-5);
  EXPECT_NEAR(j["orientation_xyzw"][3].get<double>(), p.orientation.w, 1e-5);
}

void finish_session(XrClient& c) {
  ASSERT_EQ(xrRequestExitSession(c.session), XR_SUCCESS);
  c.poll_events();
  ASSERT_EQ(xrEndSession(c.session), XR_SUCCESS);  // drains pending capture writes
}

const std::array<std::array<float, 4>, 2> kEyeColours{{{0.8f, 0.1f, 0.2f, 1.0f}, {0.05f, 0.6f, 0.9f, 1.0f}}};

void run_capture_test(SimTest& t, std::unique_ptr<XrClient>& c, bool enable2, const std::string& name) {
  std::string dir = fresh_output_dir(name);
  set_env("WIFIXR_SIM_CAPTURE_DIR", dir);
  set_env("WIFIXR_SIM_CAPTURE_FRAMES", "2,3");
  // Per-frame script: the head moves 10 cm and turns each frame, so each record has its own poses.
  std::string path;
  for (int i = 0; i < 8; ++i)
    path += std::to_string(i * 0.1) + " head.pos=" + std::to_string(0.1 * i) +
            ",1.6,0 head.yaw_deg=" + std::to_string(5 * i) + "\n";
  std::ofstream(dir + "/path.txt") << path;
  set_env("WIFIXR_SIM_PATH_FILE", dir + "/path.txt");
  XrClient::Options o;
  o.use_vulkan_enable2 = enable2;
  ASSERT_EQ(c->create_instance(o), XR_SUCCESS) << c->failure;
  ASSERT_EQ(c->create_vulkan(), XR_SUCCESS) << c->failure;
  ASSERT_EQ(c->create_session(), XR_SUCCESS) << c->failure;
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;  // frame 0
  std::map<int, std::pair<XrFrameState, std::array<XrView, 2>>> frames;
  for (int f = 1; f <= 4; ++f) {
    XrFrameState st{XR_TYPE_FRAME_STATE};
    std::array<XrView, 2> views{};
    ASSERT_EQ(c->frame(kEyeColours, &st, &views), XR_SUCCESS) << c->failure;
    frames[f] = {st, views};
  }
  finish_session(*c);
  (void)t;
  for (int f : {2, 3}) {
    char file_name[32];
    std::snprintf(file_name, sizeof file_name, "/frame_%06d", f);
    const std::string base = dir + file_name;
    for (int e = 0; e < 2; ++e)
      expect_uniform(base + (e == 0 ? "_left.png" : "_right.png"),
                     {srgb8(kEyeColours[e][0]), srgb8(kEyeColours[e][1]), srgb8(kEyeColours[e][2])}, 64, 48);
    nlohmann::json j = read_json(base + ".json");
    EXPECT_EQ(j["frame"].get<int>(), f);
    EXPECT_EQ(j["display_time_ns"].get<int64_t>(), frames[f].first.predictedDisplayTime);
    ASSERT_EQ(j["layers"].size(), 1u);
    const auto& layer = j["layers"][0];
    EXPECT_EQ(layer["type"], "projection");
    EXPECT_EQ(layer["space"], "local");
    ASSERT_EQ(layer["views"].size(), 2u);
    for (int e = 0; e < 2; ++e) {
      const auto& v = layer["views"][e];
      const XrView& xv = frames[f].second[e];
      expect_pose(v["pose"], xv.pose);
      EXPECT_NEAR(v["fov_rad"]["left"].get<double>(), xv.fov.angleLeft, 1e-6);
      EXPECT_NEAR(v["fov_rad"]["down"].get<double>(), xv.fov.angleDown, 1e-6);
      EXPECT_EQ(v["image_rect"]["width"].get<int>(), 64);
      EXPECT_EQ(v["image_rect"]["height"].get<int>(), 48);
      EXPECT_EQ(v["png"], base.substr(dir.size() + 1) + (e == 0 ? "_left.png" : "_right.png"));
    }
  }
  // The two records differ because the head moved between them (they are not one frame twice).
  EXPECT_NE(frames[2].second[0].pose.position.x, frames[3].second[0].pose.position.x);
  EXPECT_FALSE(fs::exists(dir + "/frame_000001_left.png"));
  EXPECT_FALSE(fs::exists(dir + "/frame_000004.json"));
}

TEST_F(SimTest, CaptureWritesEachEyesClearedColourAndMatchingJson) {
  run_capture_test(*this, c, true, "capture2");
}

TEST_F(SimTest, VulkanEnableV1AppsRunAndCapture) {
  // Headless, the runtime needs no Vulkan extensions at all (lavapipe lacks external fd ones).
  ASSERT_EQ(c->create_instance({false, false}), XR_SUCCESS) << c->failure;
  uint32_t n = 0;
  ASSERT_EQ(c->get_instance_exts1(c->instance, c->system, 0, &n, nullptr), XR_SUCCESS);
  std::string s(n, '\0');
  ASSERT_EQ(c->get_instance_exts1(c->instance, c->system, n, &n, s.data()), XR_SUCCESS);
  EXPECT_STREQ(s.c_str(), "");
  ASSERT_EQ(c->get_device_exts1(c->instance, c->system, 0, &n, nullptr), XR_SUCCESS);
  EXPECT_EQ(n, 1u);
  c.reset();
  c = std::make_unique<XrClient>();
  run_capture_test(*this, c, false, "capture1");
}

TEST_F(SimTest, ACaptureHoldsOnlyTheSubmittedImageRect) {
  // 64×48 images; each eye's colour only inside {16, 8, 40, 30}, magenta around it.
  std::string dir = fresh_output_dir("capture_rect");
  set_env("WIFIXR_SIM_CAPTURE_DIR", dir);
  set_env("WIFIXR_SIM_CAPTURE_FRAMES", "2");
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  const XrRect2Di rect{{16, 8}, {40, 30}};
  c->submit_rect = rect;
  for (int f = 1; f <= 2; ++f) ASSERT_EQ(c->frame(kEyeColours), XR_SUCCESS) << c->failure;
  finish_session(*c);
  for (int e = 0; e < 2; ++e)
    expect_uniform(dir + (e == 0 ? "/frame_000002_left.png" : "/frame_000002_right.png"),
                   {srgb8(kEyeColours[e][0]), srgb8(kEyeColours[e][1]), srgb8(kEyeColours[e][2])}, 40, 30);
  nlohmann::json j = read_json(dir + "/frame_000002.json");
  for (int e = 0; e < 2; ++e) {
    const auto& r = j["layers"][0]["views"][e]["image_rect"];
    EXPECT_EQ(r, nlohmann::json({{"x", 16}, {"y", 8}, {"width", 40}, {"height", 30}})) << r.dump();
    EXPECT_EQ(j["layers"][0]["views"][e]["swapchain"]["width"].get<int>(), 64);
  }
}

TEST_F(SimTest, DepthLayersAreCapturedAs16BitPng) {
  std::string dir = fresh_output_dir("capture_depth");
  set_env("WIFIXR_SIM_CAPTURE_DIR", dir);
  set_env("WIFIXR_SIM_CAPTURE_FRAMES", "1");
  XrClient::Options o;
  o.depth_extension = true;
  make_session(o);
  std::array<TestSwapchain, 2> depth;
  const int64_t fmt[2] = {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM};
  for (int e = 0; e < 2; ++e) {
    ASSERT_EQ(
        c->create_swapchain(
            fmt[e], 64, 48,
            XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT, depth[e]),
        XR_SUCCESS)
        << c->failure;
    c->extra_swapchains.push_back(depth[e].handle);
  }
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(c->session, nullptr, &fs), XR_SUCCESS);
  ASSERT_EQ(xrBeginFrame(c->session, nullptr), XR_SUCCESS);
  const float depth_value[2] = {0.25f, 0.75f};
  StereoFrameEnd submit(*c, fs.predictedDisplayTime, {{0, 0}, {64, 48}});
  std::array<XrCompositionLayerDepthInfoKHR, 2> di{
      {{XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR}, {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR}}};
  for (int e = 0; e < 2; ++e) {
    ASSERT_EQ(c->render_clear(c->eyes[e], kEyeColours[e]), XR_SUCCESS) << c->failure;
    ASSERT_EQ(c->render_clear(depth[e], {}, depth_value[e]), XR_SUCCESS) << c->failure;
    di[e].subImage.swapchain = depth[e].handle;
    di[e].subImage.imageRect = {{0, 0}, {64, 48}};
    di[e].minDepth = 0;
    di[e].maxDepth = 1;
    di[e].nearZ = 0.05f;
    di[e].farZ = 100.0f;
    submit.views[e].next = &di[e];
  }
  ASSERT_EQ(xrEndFrame(c->session, &submit.end), XR_SUCCESS);
  finish_session(*c);
  for (int e = 0; e < 2; ++e) {
    PngImage img;
    std::string err;
    ASSERT_TRUE(
        read_png(dir + (e == 0 ? "/frame_000001_left_depth.png" : "/frame_000001_right_depth.png"), img, err))
        << err;
    ASSERT_EQ(img.bit_depth, 16);
    ASSERT_EQ(img.channels, 1);
    const int expected = int(std::lround(depth_value[e] * 65535.0));
    for (uint16_t v : img.data16) ASSERT_NEAR(int(v), expected, 1);
  }
  nlohmann::json j = read_json(dir + "/frame_000001.json");
  EXPECT_NEAR(j["layers"][0]["views"][0]["depth"]["far_z"].get<double>(), 100.0, 1e-6);
}

TEST_F(SimTest, QuadLayersAreAcceptedAndRecorded) {
  std::string dir = fresh_output_dir("capture_quad");
  set_env("WIFIXR_SIM_CAPTURE_DIR", dir);
  set_env("WIFIXR_SIM_CAPTURE_FRAMES", "1");
  make_session();
  TestSwapchain panel;
  ASSERT_EQ(c->create_swapchain(VK_FORMAT_R8G8B8A8_SRGB, 32, 16,
                                XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT,
                                panel),
            XR_SUCCESS);
  c->extra_swapchains.push_back(panel.handle);
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(c->session, nullptr, &fs), XR_SUCCESS);
  ASSERT_EQ(xrBeginFrame(c->session, nullptr), XR_SUCCESS);
  for (int e = 0; e < 2; ++e)
    ASSERT_EQ(c->render_clear(c->eyes[e], kEyeColours[e]), XR_SUCCESS) << c->failure;
  ASSERT_EQ(c->render_clear(panel, {1, 1, 1, 1}), XR_SUCCESS);
  StereoFrameEnd submit(*c, fs.predictedDisplayTime, {{0, 0}, {64, 48}});
  XrCompositionLayerQuad quad{XR_TYPE_COMPOSITION_LAYER_QUAD};
  quad.space = c->local_space;
  quad.eyeVisibility = XR_EYE_VISIBILITY_BOTH;
  quad.subImage.swapchain = panel.handle;
  quad.subImage.imageRect = {{0, 0}, {32, 16}};
  quad.pose.orientation.w = 1;
  quad.pose.position = {0, 0, -1};
  quad.size = {0.4f, 0.2f};
  submit.add_layer(reinterpret_cast<const XrCompositionLayerBaseHeader*>(&quad));
  ASSERT_EQ(xrEndFrame(c->session, &submit.end), XR_SUCCESS);
  finish_session(*c);
  nlohmann::json j = read_json(dir + "/frame_000001.json");
  ASSERT_EQ(j["layers"].size(), 2u);
  EXPECT_EQ(j["layers"][1]["type"], "quad");
  EXPECT_NEAR(j["layers"][1]["size_m"][0].get<double>(), 0.4, 1e-6);
  EXPECT_NEAR(j["layers"][1]["pose"]["position_m"][2].get<double>(), -1.0, 1e-6);
}

}  // namespace
}  // namespace wifixr::test
