// @brief Desktop-window mode under a private Xvfb: two eyes shown, keys move the head, quit key.
// gtest before Xlib: Xlib's macros (None, Bool, ...) break gtest's headers.
// clang-format off
#include "sim_test_support.hpp"
#include "xvfb.hpp"

#include "x11_windows.hpp"
#include <X11/keysym.h>
// clang-format on
#include <cstring>
#include <filesystem>
#include <functional>

namespace wifixr::test {
namespace {

class WindowTest : public SimTest {
 protected:
  void SetUp() override {
    SimTest::SetUp();
    set_env("WIFIXR_SIM_MODE", "window");
    set_env("WIFIXR_SIM_EYE_WIDTH_PX", "160");
    set_env("WIFIXR_SIM_EYE_HEIGHT_PX", "120");
    set_env("WIFIXR_SIM_WINDOW_WIDTH_PX", "320");
    set_env("WIFIXR_SIM_WINDOW_HEIGHT_PX", "120");
    display_ = XOpenDisplay(nullptr);
    ASSERT_NE(display_, nullptr);
  }
  void TearDown() override {
    if (display_) XCloseDisplay(display_);
    SimTest::TearDown();
  }

  void send_key(Window w, KeySym sym, bool press) {
    wifixr::test::send_key_event(display_, w, sym, press);
    XSync(display_, 0);  // processed by the server before the next frame's poll
  }

  /// Mean RGB of a window region from an X screenshot.
  std::array<double, 3> mean_rgb(Window w, int x0, int x1, int h) {
    const auto rgb = window_rgb(display_, w, x0, 0, unsigned(x1 - x0), unsigned(h));
    std::array<double, 3> m{0, 0, 0};
    if (rgb.empty()) return {-1, -1, -1};
    for (std::size_t i = 0; i < rgb.size(); ++i) m[i % 3] += rgb[i];
    for (double& v : m) v /= double(rgb.size() / 3);
    return m;
  }

  Display* display_ = nullptr;
};

const std::array<std::array<float, 4>, 2> kColours{{{0.9f, 0.2f, 0.1f, 1.0f}, {0.1f, 0.3f, 0.8f, 1.0f}}};

TEST_F(WindowTest, ShowsBothEyesKeysMoveTheHeadAndEscapeQuits) {
  // Capture frame 3 too, to compare the window with the runtime's own record of the submission.
  std::string dir = fresh_output_dir("window");
  set_env("WIFIXR_SIM_CAPTURE_DIR", dir);
  set_env("WIFIXR_SIM_CAPTURE_FRAMES", "3");
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  std::array<XrView, 2> before{};
  for (int i = 0; i < 3; ++i) ASSERT_EQ(c->frame(kColours, nullptr, &before), XR_SUCCESS) << c->failure;
  Window w = find_window(display_, DefaultRootWindow(display_), "wifixr simulator");
  ASSERT_NE(w, 0u) << "the simulator window is not on the display";
  XWindowAttributes attrs{};
  ASSERT_TRUE(XGetWindowAttributes(display_, w, &attrs));
  EXPECT_EQ(attrs.map_state, IsViewable);
  // The screenshot shows what was submitted: left eye in the left half, right eye in the right.
  std::array<std::array<double, 3>, 2> shown{};
  for (int e = 0; e < 2; ++e) {
    shown[e] =
        mean_rgb(w, e == 0 ? 0 : attrs.width / 2, e == 0 ? attrs.width / 2 : attrs.width, attrs.height);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(shown[e][k], srgb8(kColours[e][k]), 2.0) << "eye " << e << " channel " << k;
  }
  // A synthetic W press moves the head forward (-z in LOCAL) in the following frames.
  send_key(w, XK_w, true);
  std::array<XrView, 2> after{};
  for (int i = 0; i < 3; ++i) ASSERT_EQ(c->frame(kColours, nullptr, &after), XR_SUCCESS) << c->failure;
  send_key(w, XK_w, false);
  EXPECT_LT(after[0].pose.position.z, before[0].pose.position.z - 0.01);
  EXPECT_NEAR(after[0].pose.position.x, before[0].pose.position.x, 1e-4);
  // Escape: the session goes to STOPPING, then EXITING after xrEndSession.
  send_key(w, XK_Escape, true);
  for (int i = 0; i < 5 && c->state != XR_SESSION_STATE_STOPPING; ++i) {
    ASSERT_EQ(c->frame(kColours), XR_SUCCESS) << c->failure;
    c->poll_events();
  }
  ASSERT_EQ(c->state, XR_SESSION_STATE_STOPPING);
  ASSERT_EQ(xrEndSession(c->session), XR_SUCCESS);
  c->poll_events();
  EXPECT_EQ(c->state, XR_SESSION_STATE_EXITING);
  // Window halves against the captured submission of the frame on screen.
  for (int e = 0; e < 2; ++e) {
    PngImage img;
    std::string err;
    ASSERT_TRUE(read_png(dir + (e == 0 ? "/frame_000003_left.png" : "/frame_000003_right.png"), img, err))
        << err;
    for (int k = 0; k < 3; ++k) {
      double sum = 0;
      for (size_t p = 0; p < size_t(img.width) * img.height; ++p) sum += img.data8[p * 3 + size_t(k)];
      EXPECT_NEAR(shown[e][k], sum / double(size_t(img.width) * img.height), 2.0)
          << "eye " << e << " channel " << k;
    }
  }
}

TEST_F(WindowTest, F12WritesTheWindowsImageWithTheHeadPoseInItsName) {
  const std::string dir = fresh_output_dir("window-screenshot");
  set_env("WIFIXR_SIM_SCREENSHOT_DIR", dir);
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  for (int i = 0; i < 2; ++i) ASSERT_EQ(c->frame(kColours), XR_SUCCESS) << c->failure;
  Window w = find_window(display_, DefaultRootWindow(display_), "wifixr simulator");
  ASSERT_NE(w, 0u);
  send_key(w, XK_F12, true);
  send_key(w, XK_F12, false);
  for (int i = 0; i < 2; ++i) ASSERT_EQ(c->frame(kColours), XR_SUCCESS) << c->failure;
  std::vector<std::string> shots;
  for (const auto& e : std::filesystem::directory_iterator(dir)) shots.push_back(e.path().string());
  ASSERT_EQ(shots.size(), 1u) << "one F12 press, one screenshot";
  const std::string name = std::filesystem::path(shots[0]).filename().string();
  EXPECT_EQ(name.rfind("wifixr-sim-", 0), 0u) << name;
  EXPECT_NE(name.find("-yaw0.png"), std::string::npos) << name << ": the head faces forward";
  PngImage img;
  std::string err;
  ASSERT_TRUE(read_png(shots[0], img, err)) << err;
  EXPECT_EQ(img.width, 320u);
  EXPECT_EQ(img.height, 120u);
  // The window's two halves: the left eye's colour, then the right eye's.
  for (int e = 0; e < 2; ++e) {
    std::array<double, 3> sum{};
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = e * img.width / 2; x < (e + 1) * img.width / 2; ++x)
        for (int k = 0; k < 3; ++k) sum[k] += img.data8[(size_t(y) * img.width + x) * 3 + size_t(k)];
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(sum[k] / double(img.width / 2 * img.height), srgb8(kColours[e][k]), 2.0)
          << "eye " << e << " channel " << k;
  }
}

TEST_F(WindowTest, ShowsOnlyEachEyesSubmittedRectScaledToItsHalf) {
  // 160×120 images, each eye's colour only inside {40, 30, 80, 60}, magenta around it: the
  // window's halves (160×120 each) must show the rect's colour alone, stretched 2×.
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  c->submit_rect = XrRect2Di{{40, 30}, {80, 60}};
  for (int i = 0; i < 3; ++i) ASSERT_EQ(c->frame(kColours), XR_SUCCESS) << c->failure;
  Window w = find_window(display_, DefaultRootWindow(display_), "wifixr simulator");
  ASSERT_NE(w, 0u);
  XWindowAttributes attrs{};
  ASSERT_TRUE(XGetWindowAttributes(display_, w, &attrs));
  for (int e = 0; e < 2; ++e) {
    const auto shown =
        mean_rgb(w, e == 0 ? 0 : attrs.width / 2, e == 0 ? attrs.width / 2 : attrs.width, attrs.height);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(shown[k], srgb8(kColours[e][k]), 2.0) << "eye " << e << " channel " << k;
  }
}

TEST_F(WindowTest, DraggingTheMouseTurnsTheHead) {
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  std::array<XrView, 2> before{}, after{};
  ASSERT_EQ(c->frame(kColours, nullptr, &before), XR_SUCCESS) << c->failure;
  Window w = find_window(display_, DefaultRootWindow(display_), "wifixr simulator");
  ASSERT_NE(w, 0u);
  XEvent ev{};
  ev.xbutton.type = ButtonPress;
  ev.xbutton.display = display_;
  ev.xbutton.window = w;
  ev.xbutton.button = Button1;
  ev.xbutton.x = 100;
  ev.xbutton.y = 60;
  XSendEvent(display_, w, 1, ButtonPressMask, &ev);
  XEvent mv{};
  mv.xmotion.type = MotionNotify;
  mv.xmotion.display = display_;
  mv.xmotion.window = w;
  mv.xmotion.x = 150;  // 50 px to the right: turn right (yaw decreases)
  mv.xmotion.y = 60;
  XSendEvent(display_, w, 1, PointerMotionMask, &mv);
  XSync(display_, 0);
  for (int i = 0; i < 2; ++i) ASSERT_EQ(c->frame(kColours, nullptr, &after), XR_SUCCESS) << c->failure;
  // Yaw about +y: q = (0, sin(a/2), 0, cos(a/2)).
  const double yaw_before = 2 * std::atan2(before[0].pose.orientation.y, before[0].pose.orientation.w);
  const double yaw_after = 2 * std::atan2(after[0].pose.orientation.y, after[0].pose.orientation.w);
  EXPECT_LT(yaw_after, yaw_before - 0.05);
  // Turning in place moves the eyes around the head centre, not the head.
  const double cx_before = (before[0].pose.position.x + before[1].pose.position.x) / 2;
  const double cx_after = (after[0].pose.position.x + after[1].pose.position.x) / 2;
  EXPECT_NEAR(cx_after, cx_before, 1e-4);
}

TEST_F(WindowTest, KeysDriveControllerInputsAndTabSwitchesTheMouseToAController) {
  make_session();
  auto path = [&](const char* p) {
    XrPath x = XR_NULL_PATH;
    EXPECT_EQ(xrStringToPath(c->instance, p, &x), XR_SUCCESS);
    return x;
  };
  XrActionSetCreateInfo sci{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::snprintf(sci.actionSetName, sizeof sci.actionSetName, "play");
  std::snprintf(sci.localizedActionSetName, sizeof sci.localizedActionSetName, "Play");
  XrActionSet set = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateActionSet(c->instance, &sci, &set), XR_SUCCESS);
  auto action = [&](const char* name, XrActionType type) {
    XrActionCreateInfo ci{XR_TYPE_ACTION_CREATE_INFO};
    std::snprintf(ci.actionName, sizeof ci.actionName, "%s", name);
    std::snprintf(ci.localizedActionName, sizeof ci.localizedActionName, "%s", name);
    ci.actionType = type;
    XrAction a = XR_NULL_HANDLE;
    EXPECT_EQ(xrCreateAction(set, &ci, &a), XR_SUCCESS);
    return a;
  };
  XrAction trigger = action("trigger", XR_ACTION_TYPE_FLOAT_INPUT);
  XrAction aim = action("aim", XR_ACTION_TYPE_POSE_INPUT);
  std::vector<XrActionSuggestedBinding> b = {{trigger, path("/user/hand/right/input/trigger/value")},
                                             {aim, path("/user/hand/left/input/aim/pose")}};
  XrInteractionProfileSuggestedBinding sb{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
  sb.interactionProfile = path("/interaction_profiles/oculus/touch_controller");
  sb.countSuggestedBindings = uint32_t(b.size());
  sb.suggestedBindings = b.data();
  ASSERT_EQ(xrSuggestInteractionProfileBindings(c->instance, &sb), XR_SUCCESS);
  XrSessionActionSetsAttachInfo ai{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  ai.countActionSets = 1;
  ai.actionSets = &set;
  ASSERT_EQ(xrAttachSessionActionSets(c->session, &ai), XR_SUCCESS);
  XrActionSpaceCreateInfo asi{XR_TYPE_ACTION_SPACE_CREATE_INFO};
  asi.action = aim;
  asi.poseInActionSpace.orientation.w = 1;
  XrSpace aim_space = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateActionSpace(c->session, &asi, &aim_space), XR_SUCCESS);
  c->extra_spaces.push_back(aim_space);
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  Window w = find_window(display_, DefaultRootWindow(display_), "wifixr simulator");
  ASSERT_NE(w, 0u);
  auto sync_frame = [&] {
    ASSERT_EQ(c->frame(kColours), XR_SUCCESS) << c->failure;
    XrActiveActionSet active{set, XR_NULL_PATH};
    XrActionsSyncInfo si{XR_TYPE_ACTIONS_SYNC_INFO};
    si.countActiveActionSets = 1;
    si.activeActionSets = &active;
    ASSERT_EQ(xrSyncActions(c->session, &si), XR_SUCCESS);
  };
  auto trigger_value = [&] {
    XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
    gi.action = trigger;
    XrActionStateFloat st{XR_TYPE_ACTION_STATE_FLOAT};
    EXPECT_EQ(xrGetActionStateFloat(c->session, &gi, &st), XR_SUCCESS);
    return st.currentState;
  };
  auto aim_yaw = [&] {
    XrSpaceLocation loc{XR_TYPE_SPACE_LOCATION};
    EXPECT_EQ(xrLocateSpace(aim_space, c->local_space, 1, &loc), XR_SUCCESS);
    EXPECT_TRUE(loc.locationFlags & XR_SPACE_LOCATION_ORIENTATION_VALID_BIT);
    XrQuaternionf q = loc.pose.orientation;  // forward (-z) direction's heading
    float fx = -2 * (q.x * q.z + q.w * q.y), fz = -(1 - 2 * (q.x * q.x + q.y * q.y));
    return std::atan2(-fx, -fz);
  };
  sync_frame();
  EXPECT_FLOAT_EQ(trigger_value(), 0.0f);
  const float yaw0 = aim_yaw();
  send_key(w, XK_space, true);  // right trigger
  sync_frame();
  EXPECT_FLOAT_EQ(trigger_value(), 1.0f);
  send_key(w, XK_space, false);
  sync_frame();
  EXPECT_FLOAT_EQ(trigger_value(), 0.0f);
  // Tab: the mouse now points the left controller; a drag turns its aim, not the head.
  std::array<XrView, 2> head_before{}, head_after{};
  ASSERT_EQ(c->frame(kColours, nullptr, &head_before), XR_SUCCESS);
  send_key(w, XK_Tab, true);
  send_key(w, XK_Tab, false);
  XEvent ev{};
  ev.xbutton.type = ButtonPress;
  ev.xbutton.window = w;
  ev.xbutton.button = Button1;
  ev.xbutton.x = 100;
  XSendEvent(display_, w, 1, ButtonPressMask, &ev);
  XEvent mv{};
  mv.xmotion.type = MotionNotify;
  mv.xmotion.window = w;
  mv.xmotion.x = 40;  // 60 px left: the controller turns left
  XSendEvent(display_, w, 1, PointerMotionMask, &mv);
  XSync(display_, 0);
  sync_frame();
  ASSERT_EQ(c->frame(kColours, nullptr, &head_after), XR_SUCCESS);
  EXPECT_GT(aim_yaw(), yaw0 + 0.1f);
  EXPECT_NEAR(head_after[0].pose.orientation.y, head_before[0].pose.orientation.y, 1e-5);
}

TEST_F(WindowTest, VulkanEnableV1AppGetsTheWsiExtensionsItNeeds) {
  set_env("WIFIXR_SIM_WINDOW_EYES", "left");
  XrClient::Options o;
  o.use_vulkan_enable2 = false;
  ASSERT_EQ(c->create_instance(o), XR_SUCCESS) << c->failure;
  uint32_t n = 0;
  ASSERT_EQ(c->get_instance_exts1(c->instance, c->system, 0, &n, nullptr), XR_SUCCESS);
  std::string s(n, '\0');
  ASSERT_EQ(c->get_instance_exts1(c->instance, c->system, n, &n, s.data()), XR_SUCCESS);
  EXPECT_STREQ(s.c_str(), "VK_KHR_surface VK_KHR_xlib_surface");
  ASSERT_EQ(c->get_device_exts1(c->instance, c->system, 0, &n, nullptr), XR_SUCCESS);
  s.assign(n, '\0');
  ASSERT_EQ(c->get_device_exts1(c->instance, c->system, n, &n, s.data()), XR_SUCCESS);
  EXPECT_STREQ(s.c_str(), "VK_KHR_swapchain");
  ASSERT_EQ(c->create_vulkan(), XR_SUCCESS) << c->failure;
  ASSERT_EQ(c->create_session(), XR_SUCCESS) << c->failure;
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  for (int i = 0; i < 2; ++i) ASSERT_EQ(c->frame(kColours), XR_SUCCESS) << c->failure;
  Window w = find_window(display_, DefaultRootWindow(display_), "wifixr simulator");
  ASSERT_NE(w, 0u);
  XWindowAttributes attrs{};
  ASSERT_TRUE(XGetWindowAttributes(display_, w, &attrs));
  // One eye (left) fills the whole window.
  auto m = mean_rgb(w, 0, attrs.width, attrs.height);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[k], srgb8(kColours[0][k]), 2.0) << "channel " << k;
}

}  // namespace
}  // namespace wifixr::test
