// @brief Session state machine, error codes, swapchains, view location and frame timing.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "sim_test_support.hpp"

namespace wifixr::test {
namespace {

const std::array<std::array<float, 4>, 2> kGrey{{{0.2f, 0.2f, 0.2f, 1}, {0.2f, 0.2f, 0.2f, 1}}};

XrResult end_empty_frame(XrSession s, XrTime t) {
  XrFrameEndInfo ei{XR_TYPE_FRAME_END_INFO};
  ei.displayTime = t;
  ei.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  return xrEndFrame(s, &ei);
}

TEST_F(SimTest, SessionStateSequenceIsTheSpecs) {
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  ASSERT_EQ(c->request_exit_and_end(), XR_SUCCESS) << c->failure;
  const std::vector<XrSessionState> expected = {XR_SESSION_STATE_IDLE,         XR_SESSION_STATE_READY,
                                                XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE,
                                                XR_SESSION_STATE_FOCUSED,      XR_SESSION_STATE_VISIBLE,
                                                XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING,
                                                XR_SESSION_STATE_IDLE,         XR_SESSION_STATE_EXITING};
  EXPECT_EQ(c->states, expected);
  XrSessionBeginInfo bi{XR_TYPE_SESSION_BEGIN_INFO};
  bi.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  EXPECT_EQ(xrBeginSession(c->session, &bi), XR_ERROR_SESSION_NOT_READY);  // EXITING is not READY
}

TEST_F(SimTest, ExitAfterSecondsCountsPredictedDisplayTime) {
  set_env("WIFIXR_SIM_REFRESH_HZ", "100");
  set_env("WIFIXR_SIM_EXIT_AFTER_S", "0.05");
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  int frames = 1;
  while (c->state != XR_SESSION_STATE_STOPPING && frames < 50) {
    ASSERT_EQ(c->frame(kGrey), XR_SUCCESS) << c->failure;
    ++frames;
    c->poll_events();
  }
  EXPECT_EQ(frames, 6);  // display times 0, 10, ..., 50 ms after the first frame's
}

TEST_F(SimTest, ExitAfterFramesSettingEndsTheSessionByItself) {
  set_env("WIFIXR_SIM_EXIT_AFTER_FRAMES", "6");
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  int frames = 1;  // run_until_focused ended one frame
  while (c->state != XR_SESSION_STATE_STOPPING && frames < 50) {
    ASSERT_EQ(c->frame(kGrey), XR_SUCCESS) << c->failure;
    ++frames;
    c->poll_events();
  }
  EXPECT_EQ(frames, 6);
  ASSERT_EQ(xrEndSession(c->session), XR_SUCCESS);
  c->poll_events();
  EXPECT_EQ(c->state, XR_SESSION_STATE_EXITING);
}

TEST_F(SimTest, LossPendingAfterConfiguredFrames) {
  set_env("WIFIXR_SIM_LOSE_AFTER_FRAMES", "3");
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  XrResult r = c->frame(kGrey);
  ASSERT_EQ(r, XR_SUCCESS);
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(c->session, nullptr, &fs), XR_SUCCESS);
  ASSERT_EQ(xrBeginFrame(c->session, nullptr), XR_SUCCESS);
  EXPECT_EQ(end_empty_frame(c->session, fs.predictedDisplayTime), XR_SESSION_LOSS_PENDING);
  c->poll_events();
  EXPECT_EQ(c->state, XR_SESSION_STATE_LOSS_PENDING);
  EXPECT_EQ(xrWaitFrame(c->session, nullptr, &fs), XR_ERROR_SESSION_LOST);
}

TEST_F(SimTest, BadHandlesGiveHandleInvalid) {
  expect_misuse();
  make_session();
  XrSpace space = XR_NULL_HANDLE;
  ASSERT_EQ(c->create_reference_space(XR_REFERENCE_SPACE_TYPE_STAGE, &space), XR_SUCCESS);
  ASSERT_EQ(xrDestroySpace(space), XR_SUCCESS);
  EXPECT_EQ(xrDestroySpace(space), XR_ERROR_HANDLE_INVALID);  // destroyed handle
  XrSession forged = reinterpret_cast<XrSession>(uintptr_t(0xbad0bad0));
  XrReferenceSpaceCreateInfo ci{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  ci.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
  ci.poseInReferenceSpace.orientation.w = 1;
  EXPECT_EQ(xrCreateReferenceSpace(forged, &ci, &space), XR_ERROR_HANDLE_INVALID);
  uint32_t idx = 0;
  EXPECT_EQ(xrAcquireSwapchainImage(reinterpret_cast<XrSwapchain>(c->session), nullptr, &idx),
            XR_ERROR_HANDLE_INVALID);  // a live handle of the wrong type
}

TEST_F(SimTest, WrongCallOrderGivesTheSpecsCodes) {
  expect_misuse();
  make_session();
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  EXPECT_EQ(xrWaitFrame(c->session, nullptr, &fs), XR_ERROR_SESSION_NOT_RUNNING);
  EXPECT_EQ(xrRequestExitSession(c->session), XR_ERROR_SESSION_NOT_RUNNING);
  EXPECT_EQ(xrEndSession(c->session), XR_ERROR_SESSION_NOT_RUNNING);
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  XrSessionBeginInfo bi{XR_TYPE_SESSION_BEGIN_INFO};
  bi.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  EXPECT_EQ(xrBeginSession(c->session, &bi), XR_ERROR_SESSION_RUNNING);
  EXPECT_EQ(xrEndSession(c->session), XR_ERROR_SESSION_NOT_STOPPING);
  EXPECT_EQ(xrBeginFrame(c->session, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // no xrWaitFrame
  EXPECT_EQ(end_empty_frame(c->session, 1), XR_ERROR_CALL_ORDER_INVALID);     // no xrBeginFrame
  ASSERT_EQ(xrWaitFrame(c->session, nullptr, &fs), XR_SUCCESS);
  EXPECT_EQ(end_empty_frame(c->session, fs.predictedDisplayTime), XR_ERROR_CALL_ORDER_INVALID);
  ASSERT_EQ(xrBeginFrame(c->session, nullptr), XR_SUCCESS);
  ASSERT_EQ(end_empty_frame(c->session, fs.predictedDisplayTime), XR_SUCCESS);
  // Swapchain image order: wait/release need an acquired image; no more acquires than images.
  XrSwapchain sc = c->eyes[0].handle;
  XrSwapchainImageWaitInfo wi{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
  wi.timeout = XR_INFINITE_DURATION;
  EXPECT_EQ(xrWaitSwapchainImage(sc, &wi), XR_ERROR_CALL_ORDER_INVALID);
  EXPECT_EQ(xrReleaseSwapchainImage(sc, nullptr), XR_ERROR_CALL_ORDER_INVALID);
  uint32_t idx = 0;
  for (size_t i = 0; i < c->eyes[0].images.size(); ++i)
    ASSERT_EQ(xrAcquireSwapchainImage(sc, nullptr, &idx), XR_SUCCESS);
  EXPECT_EQ(xrAcquireSwapchainImage(sc, nullptr, &idx), XR_ERROR_CALL_ORDER_INVALID);
  EXPECT_EQ(xrReleaseSwapchainImage(sc, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // not waited
  ASSERT_EQ(xrWaitSwapchainImage(sc, &wi), XR_SUCCESS);
  EXPECT_EQ(xrWaitSwapchainImage(sc, &wi), XR_ERROR_CALL_ORDER_INVALID);  // one waited image at a time
  ASSERT_EQ(xrReleaseSwapchainImage(sc, nullptr), XR_SUCCESS);
}

TEST_F(SimTest, SessionWithoutGraphicsRequirementsIsRefused) {
  expect_misuse();
  ASSERT_EQ(c->create_instance({}), XR_SUCCESS) << c->failure;
  XrGraphicsBindingVulkan2KHR binding{XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR};
  XrSessionCreateInfo ci{XR_TYPE_SESSION_CREATE_INFO};
  ci.next = &binding;
  ci.systemId = c->system;
  XrSession s = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateSession(c->instance, &ci, &s), XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING);
}

TEST_F(SimTest, WrongStructureTypesGiveValidationFailure) {
  expect_misuse();
  make_session();
  XrSystemGetInfo gi{XR_TYPE_SYSTEM_PROPERTIES};
  gi.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XrSystemId id = XR_NULL_SYSTEM_ID;
  EXPECT_EQ(xrGetSystem(c->instance, &gi, &id), XR_ERROR_VALIDATION_FAILURE);
  XrViewLocateInfo li{XR_TYPE_VIEW_LOCATE_INFO};
  li.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  li.displayTime = 1;
  li.space = c->local_space;
  XrViewState vs{XR_TYPE_VIEW_STATE};
  XrView views[2] = {{XR_TYPE_VIEW}, {XR_TYPE_SPACE_LOCATION}};
  uint32_t n = 0;
  EXPECT_EQ(xrLocateViews(c->session, &li, &vs, 2, &n, views), XR_ERROR_VALIDATION_FAILURE);
  XrSwapchainCreateInfo sci{XR_TYPE_SESSION_CREATE_INFO};
  XrSwapchain sc = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateSwapchain(c->session, &sci, &sc), XR_ERROR_VALIDATION_FAILURE);
}

TEST_F(SimTest, OutOfRangeRectsAndBadLayersAreRejected) {
  expect_misuse();
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(c->session, nullptr, &fs), XR_SUCCESS);
  ASSERT_EQ(xrBeginFrame(c->session, nullptr), XR_SUCCESS);
  for (auto& e : c->eyes) ASSERT_EQ(c->render_clear(e, {1, 1, 1, 1}), XR_SUCCESS) << c->failure;
  StereoFrameEnd submit(*c, fs.predictedDisplayTime, {{0, 0}, {64, 48}});
  auto& pv = submit.views;
  auto& layer = submit.projection;
  auto& ei = submit.end;
  auto with_rect = [&](XrRect2Di r) {
    pv[1].subImage.imageRect = r;
    XrResult res = xrEndFrame(c->session, &ei);
    pv[1].subImage.imageRect = {{0, 0}, {64, 48}};
    return res;
  };
  EXPECT_EQ(with_rect({{0, 0}, {65, 48}}), XR_ERROR_SWAPCHAIN_RECT_INVALID);
  EXPECT_EQ(with_rect({{10, 10}, {60, 40}}), XR_ERROR_SWAPCHAIN_RECT_INVALID);
  EXPECT_EQ(with_rect({{-1, 0}, {10, 10}}), XR_ERROR_SWAPCHAIN_RECT_INVALID);
  EXPECT_EQ(with_rect({{0, 0}, {0, 10}}), XR_ERROR_SWAPCHAIN_RECT_INVALID);
  pv[0].subImage.imageArrayIndex = 1;  // the swapchain has one layer
  EXPECT_EQ(xrEndFrame(c->session, &ei), XR_ERROR_VALIDATION_FAILURE);
  pv[0].subImage.imageArrayIndex = 0;
  layer.viewCount = 1;
  EXPECT_EQ(xrEndFrame(c->session, &ei), XR_ERROR_VALIDATION_FAILURE);
  layer.viewCount = 2;
  pv[0].pose.orientation = {0, 0, 0, 2};
  EXPECT_EQ(xrEndFrame(c->session, &ei), XR_ERROR_POSE_INVALID);
  pv[0].pose.orientation = {0, 0, 0, 1};
  ei.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_ADDITIVE;
  EXPECT_EQ(xrEndFrame(c->session, &ei), XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED);
  ei.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  EXPECT_EQ(xrEndFrame(c->session, &ei), XR_SUCCESS);  // the frame stayed open through the errors
}

TEST_F(SimTest, SwapchainFormatsCountsAndUsage) {
  make_session();
  uint32_t n = 0;
  ASSERT_EQ(xrEnumerateSwapchainFormats(c->session, 0, &n, nullptr), XR_SUCCESS);
  std::vector<int64_t> formats(n);
  ASSERT_EQ(xrEnumerateSwapchainFormats(c->session, n, &n, formats.data()), XR_SUCCESS);
  ASSERT_FALSE(formats.empty());
  EXPECT_EQ(formats[0], VK_FORMAT_R8G8B8A8_SRGB);  // preferred first
  for (int64_t f : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_UNORM,
                    VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM})
    EXPECT_NE(std::find(formats.begin(), formats.end(), f), formats.end()) << "format " << f;
  EXPECT_EQ(c->eyes[0].images.size(), 3u);

  TestSwapchain bad;
  EXPECT_EQ(c->create_swapchain(VK_FORMAT_R5G6B5_UNORM_PACK16, 16, 16,
                                XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT, bad),
            XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
  EXPECT_EQ(c->create_swapchain(VK_FORMAT_D32_SFLOAT, 16, 16, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT, bad),
            XR_ERROR_FEATURE_UNSUPPORTED);

  // Static image swapchains have one image, acquired once.
  XrSwapchainCreateInfo ci{XR_TYPE_SWAPCHAIN_CREATE_INFO};
  ci.createFlags = XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT;
  ci.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT;
  ci.format = VK_FORMAT_R8G8B8A8_SRGB;
  ci.sampleCount = ci.faceCount = ci.arraySize = ci.mipCount = 1;
  ci.width = ci.height = 8;
  XrSwapchain st = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateSwapchain(c->session, &ci, &st), XR_SUCCESS);
  c->extra_swapchains.push_back(st);
  ASSERT_EQ(xrEnumerateSwapchainImages(st, 0, &n, nullptr), XR_SUCCESS);
  EXPECT_EQ(n, 1u);

  // Usage: views and operations that need each requested usage bit; the Vulkan validation layer
  // reports any the runtime left out (TearDown fails on it).
  TestSwapchain sc;
  const XrSwapchainUsageFlags usage =
      XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT |
      XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT |
      XR_SWAPCHAIN_USAGE_MUTABLE_FORMAT_BIT;
  ASSERT_EQ(c->create_swapchain(VK_FORMAT_R8G8B8A8_UNORM, 32, 32, usage, sc), XR_SUCCESS) << c->failure;
  c->extra_swapchains.push_back(sc.handle);
  EXPECT_EQ(sc.images.size(), 3u);
  // A 2D view of `image` restricted to `view_usage`, made and destroyed at once.
  const auto make_view = [&](VkImage image, VkImageUsageFlags view_usage, VkFormat format) {
    VkImageViewUsageCreateInfo uci{VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO};
    uci.usage = view_usage;
    VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vci.pNext = &uci;
    vci.image = image;
    vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vci.format = format;
    vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    const VkResult r = vkCreateImageView(c->vk_device, &vci, nullptr, &view);
    if (r == VK_SUCCESS) vkDestroyImageView(c->vk_device, view, nullptr);
    return r;
  };
  for (VkImageUsageFlags u :
       {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_USAGE_SAMPLED_BIT, VK_IMAGE_USAGE_STORAGE_BIT}) {
    // MUTABLE_FORMAT lets an sRGB view alias the UNORM image (not for storage: sRGB has no storage).
    const VkFormat f = u == VK_IMAGE_USAGE_STORAGE_BIT ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB;
    ASSERT_EQ(make_view(sc.images[0], u, f), VK_SUCCESS);
  }
  EXPECT_TRUE(vk_validation_log().empty()) << vk_validation_log().front();
  // Control: a view usage the image was not asked for is reported, so the check above can fail.
  TestSwapchain plain;
  ASSERT_EQ(
      c->create_swapchain(VK_FORMAT_R8G8B8A8_UNORM, 32, 32, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT, plain),
      XR_SUCCESS);
  c->extra_swapchains.push_back(plain.handle);
  make_view(plain.images[0], VK_IMAGE_USAGE_STORAGE_BIT, VK_FORMAT_R8G8B8A8_UNORM);
  EXPECT_FALSE(vk_validation_log().empty());
  vk_validation_log().clear();
}

TEST_F(SimTest, LocateViewsGivesIpdApartEyesWithTheConfiguredFov) {
  set_env("WIFIXR_SIM_IPD_M", "0.07");
  set_env("WIFIXR_SIM_LEFT_FOV_DEG", "-50,40,45,-55");
  set_env("WIFIXR_SIM_RIGHT_FOV_DEG", "-40,50,45,-55");
  std::string dir = fresh_output_dir("locate_views");
  // Head turned 90 degrees left and raised, so "along the head's x axis" is not the space's x.
  set_env("WIFIXR_SIM_PATH_FILE", write_text(dir + "/path.txt", "0 head.pos=0.5,1.7,-1 head.yaw_deg=90\n"));
  make_session();
  XrSpace stage = XR_NULL_HANDLE;
  ASSERT_EQ(c->create_reference_space(XR_REFERENCE_SPACE_TYPE_STAGE, &stage), XR_SUCCESS);
  c->extra_spaces.push_back(stage);
  std::array<XrView, 2> v;
  XrViewState vs{XR_TYPE_VIEW_STATE};
  ASSERT_EQ(c->locate_views(stage, 1000, v, &vs), XR_SUCCESS) << c->failure;
  EXPECT_EQ(vs.viewStateFlags & (XR_VIEW_STATE_POSITION_VALID_BIT | XR_VIEW_STATE_ORIENTATION_VALID_BIT),
            XR_VIEW_STATE_POSITION_VALID_BIT | XR_VIEW_STATE_ORIENTATION_VALID_BIT);
  XrVector3f d{v[1].pose.position.x - v[0].pose.position.x, v[1].pose.position.y - v[0].pose.position.y,
               v[1].pose.position.z - v[0].pose.position.z};
  EXPECT_NEAR(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), 0.07, 1e-5);
  // Head x axis after a 90-degree left yaw is the stage's -z.
  EXPECT_NEAR(d.z, -0.07, 1e-5);
  EXPECT_NEAR((v[0].pose.position.y + v[1].pose.position.y) / 2, 1.7, 1e-5);
  const double d2r = M_PI / 180.0;
  EXPECT_NEAR(v[0].fov.angleLeft, -50 * d2r, 1e-6);
  EXPECT_NEAR(v[0].fov.angleRight, 40 * d2r, 1e-6);
  EXPECT_NEAR(v[0].fov.angleUp, 45 * d2r, 1e-6);
  EXPECT_NEAR(v[0].fov.angleDown, -55 * d2r, 1e-6);
  EXPECT_NEAR(v[1].fov.angleLeft, -40 * d2r, 1e-6);
  EXPECT_NEAR(v[1].fov.angleRight, 50 * d2r, 1e-6);
  // In VIEW space the eyes sit at -+IPD/2 on x.
  XrSpace view = XR_NULL_HANDLE;
  ASSERT_EQ(c->create_reference_space(XR_REFERENCE_SPACE_TYPE_VIEW, &view), XR_SUCCESS);
  c->extra_spaces.push_back(view);
  ASSERT_EQ(c->locate_views(view, 1000, v), XR_SUCCESS) << c->failure;
  EXPECT_NEAR(v[0].pose.position.x, -0.035, 1e-6);
  EXPECT_NEAR(v[1].pose.position.x, 0.035, 1e-6);
  EXPECT_NEAR(v[0].pose.position.z, 0.0, 1e-6);
  // Stage bounds and the VIEW space located in STAGE.
  XrExtent2Df bounds{};
  EXPECT_EQ(xrGetReferenceSpaceBoundsRect(c->session, XR_REFERENCE_SPACE_TYPE_STAGE, &bounds), XR_SUCCESS);
  EXPECT_GT(bounds.width, 0.0f);
  XrSpaceLocation loc{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(view, stage, 1000, &loc), XR_SUCCESS);
  EXPECT_NEAR(loc.pose.position.x, 0.5, 1e-5);
  EXPECT_NEAR(loc.pose.position.y, 1.7, 1e-5);
  EXPECT_NEAR(loc.pose.position.z, -1.0, 1e-5);
}

TEST_F(SimTest, PredictedDisplayTimesAdvanceByThePeriod) {
  set_env("WIFIXR_SIM_REFRESH_HZ", "72");
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  XrFrameState prev{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(c->frame(kGrey, &prev), XR_SUCCESS) << c->failure;
  EXPECT_EQ(prev.predictedDisplayPeriod, XrDuration(std::llround(1e9 / 72)));
  EXPECT_TRUE(prev.shouldRender);
  for (int i = 0; i < 8; ++i) {
    XrFrameState fs{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(c->frame(kGrey, &fs), XR_SUCCESS) << c->failure;
    EXPECT_EQ(fs.predictedDisplayTime - prev.predictedDisplayTime, fs.predictedDisplayPeriod);
    prev = fs;
  }
}

TEST_F(SimTest, ClockPacedTimesStayOnThePeriodGrid) {
  set_env("WIFIXR_SIM_PACING", "clock");
  set_env("WIFIXR_SIM_REFRESH_HZ", "240");
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  XrFrameState prev{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(c->frame(kGrey, &prev), XR_SUCCESS) << c->failure;
  for (int i = 0; i < 5; ++i) {
    XrFrameState fs{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(c->frame(kGrey, &fs), XR_SUCCESS) << c->failure;
    XrDuration dt = fs.predictedDisplayTime - prev.predictedDisplayTime;
    EXPECT_GT(dt, 0);
    EXPECT_EQ(dt % fs.predictedDisplayPeriod, 0);  // late frames skip whole periods
    prev = fs;
  }
}

TEST_F(SimTest, ByTimeScriptsInterpolateAtThePredictedDisplayTime) {
  std::string dir = fresh_output_dir("by_time");
  set_env("WIFIXR_SIM_PATH_FILE", write_text(dir + "/path.txt", "0 head.pos=0,1.6,0\n1 head.pos=1,1.6,0\n"));
  set_env("WIFIXR_SIM_SCRIPT_TIMING", "by_time");
  set_env("WIFIXR_SIM_REFRESH_HZ", "10");
  make_session();
  XrSpace stage = XR_NULL_HANDLE;
  ASSERT_EQ(c->create_reference_space(XR_REFERENCE_SPACE_TYPE_STAGE, &stage), XR_SUCCESS);
  c->extra_spaces.push_back(stage);
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;  // frame 0 at t = 0 s
  for (int k = 1; k <= 3; ++k) {
    ASSERT_EQ(c->frame(kGrey), XR_SUCCESS) << c->failure;  // frame k at t = 0.1 k s
    std::array<XrView, 2> v;
    ASSERT_EQ(c->locate_views(stage, 1, v), XR_SUCCESS) << c->failure;
    EXPECT_NEAR((v[0].pose.position.x + v[1].pose.position.x) / 2, 0.1 * k, 1e-4) << "frame " << k;
  }
}

TEST_F(SimTest, SecondWaitFrameBlocksUntilTheWaitedFrameBegins) {
  // The spec's frame-loop threading: xrWaitFrame on one thread, xrBeginFrame/xrEndFrame on another.
  make_session();
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  std::atomic<bool> begun{false}, first_wait_done{false}, begun_when_second_returned{false};
  std::atomic<XrTime> t1{0}, t2{0};
  XrSession session = c->session;
  std::thread waiter([&] {
    XrFrameState fs{XR_TYPE_FRAME_STATE};
    if (xrWaitFrame(session, nullptr, &fs) != XR_SUCCESS) return;
    t1 = fs.predictedDisplayTime;
    first_wait_done = true;
    XrFrameState fs2{XR_TYPE_FRAME_STATE};
    if (xrWaitFrame(session, nullptr, &fs2) != XR_SUCCESS) return;  // must block until xrBeginFrame
    begun_when_second_returned = begun.load();
    t2 = fs2.predictedDisplayTime;
  });
  while (!first_wait_done) std::this_thread::yield();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // give a wrong runtime time to return early
  begun = true;
  ASSERT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
  ASSERT_EQ(end_empty_frame(session, t1), XR_SUCCESS);
  waiter.join();
  EXPECT_TRUE(begun_when_second_returned);
  ASSERT_GT(t2.load(), t1.load());
  ASSERT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
  ASSERT_EQ(end_empty_frame(session, t2), XR_SUCCESS);
}

}  // namespace
}  // namespace wifixr::test
