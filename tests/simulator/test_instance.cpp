// @brief Loader negotiation, instance, proc addresses, strings, paths, system, configuration errors.
#include <dlfcn.h>

#include <cstring>
#include <set>

#include "loader_negotiation.hpp"
#include "sim_test_support.hpp"

namespace wifixr::test {
namespace {

TEST_F(SimTest, LoaderFindsRuntimeAndListsItsExtensions) {
  uint32_t n = 0;
  ASSERT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, 0, &n, nullptr), XR_SUCCESS);
  std::vector<XrExtensionProperties> props(n, {XR_TYPE_EXTENSION_PROPERTIES});
  ASSERT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, n, &n, props.data()), XR_SUCCESS);
  std::set<std::string> names;
  for (auto& p : props) names.insert(p.extensionName);
  for (const char* e : {"XR_KHR_vulkan_enable", "XR_KHR_vulkan_enable2", "XR_KHR_composition_layer_depth",
                        "XR_KHR_convert_timespec_time"})
    EXPECT_TRUE(names.count(e)) << e;
  ASSERT_EQ(c->create_instance({}), XR_SUCCESS) << c->failure;
  XrInstanceProperties ip{XR_TYPE_INSTANCE_PROPERTIES};
  ASSERT_EQ(xrGetInstanceProperties(c->instance, &ip), XR_SUCCESS);
  EXPECT_STREQ(ip.runtimeName, "wifixr simulator");
}

TEST_F(SimTest, RuntimeExportsOnlyTheNegotiationFunctionAndChecksItsStructs) {
  void* lib = dlopen(WIFIXR_SIMULATOR_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(lib, nullptr) << dlerror();
  using Negotiate = XrResult (*)(const sim::XrNegotiateLoaderInfo*, sim::XrNegotiateRuntimeRequest*);
  auto negotiate = reinterpret_cast<Negotiate>(dlsym(lib, "xrNegotiateLoaderRuntimeInterface"));
  ASSERT_NE(negotiate, nullptr);
  for (const char* hidden : {"xrGetInstanceProcAddr", "xrCreateInstance", "xrEndFrame"})
    EXPECT_EQ(dlsym(lib, hidden), nullptr) << hidden << " must not be exported";
  sim::XrNegotiateLoaderInfo info{sim::XR_LOADER_INTERFACE_STRUCT_LOADER_INFO,
                                  1,
                                  sizeof(sim::XrNegotiateLoaderInfo),
                                  1,
                                  1,
                                  XR_MAKE_VERSION(1, 0, 0),
                                  XR_MAKE_VERSION(1, 0, 0xfff)};
  sim::XrNegotiateRuntimeRequest req{sim::XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST,
                                     1,
                                     sizeof(sim::XrNegotiateRuntimeRequest),
                                     0,
                                     0,
                                     nullptr};
  ASSERT_EQ(negotiate(&info, &req), XR_SUCCESS);
  EXPECT_EQ(req.runtimeInterfaceVersion, 1u);
  EXPECT_EQ(XR_VERSION_MAJOR(req.runtimeApiVersion), 1u);
  EXPECT_EQ(XR_VERSION_MINOR(req.runtimeApiVersion), 0u);
  EXPECT_NE(req.getInstanceProcAddr, nullptr);
  sim::XrNegotiateLoaderInfo bad = info;
  bad.structSize = 8;
  EXPECT_EQ(negotiate(&bad, &req), XR_ERROR_INITIALIZATION_FAILED);
  bad = info;
  bad.minInterfaceVersion = bad.maxInterfaceVersion = 2;  // an interface we do not speak
  EXPECT_EQ(negotiate(&bad, &req), XR_ERROR_INITIALIZATION_FAILED);
  bad = info;
  bad.minApiVersion = bad.maxApiVersion = XR_MAKE_VERSION(2, 0, 0);
  EXPECT_EQ(negotiate(&bad, &req), XR_ERROR_INITIALIZATION_FAILED);
  EXPECT_EQ(negotiate(&info, nullptr), XR_ERROR_INITIALIZATION_FAILED);
  dlclose(lib);
}

TEST_F(SimTest, EveryCoreAndEnabledExtensionFunctionIsFound) {
  ASSERT_EQ(c->create_instance({}), XR_SUCCESS) << c->failure;
  const char* names[] = {
      "xrGetInstanceProcAddr", "xrEnumerateApiLayerProperties", "xrEnumerateInstanceExtensionProperties",
      "xrCreateInstance", "xrDestroyInstance", "xrGetInstanceProperties", "xrPollEvent", "xrResultToString",
      "xrStructureTypeToString", "xrGetSystem", "xrGetSystemProperties", "xrEnumerateEnvironmentBlendModes",
      "xrCreateSession", "xrDestroySession", "xrEnumerateReferenceSpaces", "xrCreateReferenceSpace",
      "xrGetReferenceSpaceBoundsRect", "xrCreateActionSpace", "xrLocateSpace", "xrDestroySpace",
      "xrEnumerateViewConfigurations", "xrGetViewConfigurationProperties",
      "xrEnumerateViewConfigurationViews", "xrEnumerateSwapchainFormats", "xrCreateSwapchain",
      "xrDestroySwapchain", "xrEnumerateSwapchainImages", "xrAcquireSwapchainImage", "xrWaitSwapchainImage",
      "xrReleaseSwapchainImage", "xrBeginSession", "xrEndSession", "xrRequestExitSession", "xrWaitFrame",
      "xrBeginFrame", "xrEndFrame", "xrLocateViews", "xrStringToPath", "xrPathToString", "xrCreateActionSet",
      "xrDestroyActionSet", "xrCreateAction", "xrDestroyAction", "xrSuggestInteractionProfileBindings",
      "xrAttachSessionActionSets", "xrGetCurrentInteractionProfile", "xrGetActionStateBoolean",
      "xrGetActionStateFloat", "xrGetActionStateVector2f", "xrGetActionStatePose", "xrSyncActions",
      "xrEnumerateBoundSourcesForAction", "xrGetInputSourceLocalizedName", "xrApplyHapticFeedback",
      "xrStopHapticFeedback",
      // XR_KHR_vulkan_enable2 (enabled by the client)
      "xrCreateVulkanInstanceKHR", "xrCreateVulkanDeviceKHR", "xrGetVulkanGraphicsDevice2KHR",
      "xrGetVulkanGraphicsRequirements2KHR"};
  for (const char* n : names) {
    PFN_xrVoidFunction f = nullptr;
    EXPECT_EQ(xrGetInstanceProcAddr(c->instance, n, &f), XR_SUCCESS) << n;
    EXPECT_NE(f, nullptr) << n;
  }
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(c->instance, "xrNoSuchFunctionWIFIXR", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
  // XR_KHR_vulkan_enable was not enabled, so its functions must not be handed out. (The 1.0.20
  // core validation layer answers this name itself, so only the plain run can check the runtime.)
  if (!c->xr_validation_layer) {
    EXPECT_EQ(xrGetInstanceProcAddr(c->instance, "xrGetVulkanInstanceExtensionsKHR", &f),
              XR_ERROR_FUNCTION_UNSUPPORTED);
  }
}

TEST_F(SimTest, ResultAndStructureNamesAndPaths) {
  ASSERT_EQ(c->create_instance({}), XR_SUCCESS) << c->failure;
  char buf[XR_MAX_RESULT_STRING_SIZE];
  ASSERT_EQ(xrResultToString(c->instance, XR_ERROR_SWAPCHAIN_RECT_INVALID, buf), XR_SUCCESS);
  EXPECT_STREQ(buf, "XR_ERROR_SWAPCHAIN_RECT_INVALID");
  char sbuf[XR_MAX_STRUCTURE_NAME_SIZE];
  ASSERT_EQ(xrStructureTypeToString(c->instance, XR_TYPE_FRAME_END_INFO, sbuf), XR_SUCCESS);
  EXPECT_STREQ(sbuf, "XR_TYPE_FRAME_END_INFO");
  XrPath p = XR_NULL_PATH, q = XR_NULL_PATH;
  ASSERT_EQ(xrStringToPath(c->instance, "/user/hand/left/input/select/click", &p), XR_SUCCESS);
  ASSERT_EQ(xrStringToPath(c->instance, "/user/hand/left/input/select/click", &q), XR_SUCCESS);
  EXPECT_EQ(p, q);
  uint32_t n = 0;
  ASSERT_EQ(xrPathToString(c->instance, p, 0, &n, nullptr), XR_SUCCESS);
  std::string s(n, '\0');
  ASSERT_EQ(xrPathToString(c->instance, p, n, &n, s.data()), XR_SUCCESS);
  EXPECT_STREQ(s.c_str(), "/user/hand/left/input/select/click");
  for (const char* bad :
       {"user/hand", "/user//hand", "/user/Hand", "/user/hand/", "/user/../x", "/with space"})
    EXPECT_EQ(xrStringToPath(c->instance, bad, &p), XR_ERROR_PATH_FORMAT_INVALID) << bad;
}

TEST_F(SimTest, SystemIsAStereoHmdWithTheConfiguredViews) {
  set_env("WIFIXR_SIM_EYE_WIDTH_PX", "800");
  set_env("WIFIXR_SIM_EYE_HEIGHT_PX", "900");
  ASSERT_EQ(c->create_instance({}), XR_SUCCESS) << c->failure;
  XrSystemGetInfo gi{XR_TYPE_SYSTEM_GET_INFO};
  gi.formFactor = XR_FORM_FACTOR_HANDHELD_DISPLAY;
  XrSystemId id = XR_NULL_SYSTEM_ID;
  EXPECT_EQ(xrGetSystem(c->instance, &gi, &id), XR_ERROR_FORM_FACTOR_UNSUPPORTED);
  XrSystemProperties sp{XR_TYPE_SYSTEM_PROPERTIES};
  ASSERT_EQ(xrGetSystemProperties(c->instance, c->system, &sp), XR_SUCCESS);
  EXPECT_TRUE(sp.trackingProperties.positionTracking);
  EXPECT_GE(sp.graphicsProperties.maxLayerCount, uint32_t(XR_MIN_COMPOSITION_LAYERS_SUPPORTED));
  uint32_t n = 0;
  XrViewConfigurationType types[4];
  ASSERT_EQ(xrEnumerateViewConfigurations(c->instance, c->system, 4, &n, types), XR_SUCCESS);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(types[0], XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO);
  XrViewConfigurationView v[2] = {{XR_TYPE_VIEW_CONFIGURATION_VIEW}, {XR_TYPE_VIEW_CONFIGURATION_VIEW}};
  ASSERT_EQ(xrEnumerateViewConfigurationViews(c->instance, c->system,
                                              XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &n, v),
            XR_SUCCESS);
  ASSERT_EQ(n, 2u);
  for (auto& view : v) {
    EXPECT_EQ(view.recommendedImageRectWidth, 800u);
    EXPECT_EQ(view.recommendedImageRectHeight, 900u);
    EXPECT_GE(view.maxImageRectWidth, 800u);
    EXPECT_EQ(view.recommendedSwapchainSampleCount, 1u);
    EXPECT_GE(view.maxSwapchainSampleCount, 1u);
  }
  XrEnvironmentBlendMode modes[4];
  ASSERT_EQ(xrEnumerateEnvironmentBlendModes(c->instance, c->system,
                                             XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 4, &n, modes),
            XR_SUCCESS);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(modes[0], XR_ENVIRONMENT_BLEND_MODE_OPAQUE);
}

TEST_F(SimTest, BadConfigurationFailsInstanceCreationWithTheReason) {
  set_env("WIFIXR_SIM_IPD_M", "sixty");
  XrResult r = c->create_instance({});
  EXPECT_EQ(r, XR_ERROR_INITIALIZATION_FAILED) << xr_result_name(XR_NULL_HANDLE, r);
}

TEST_F(SimTest, BadPathFileFailsInstanceCreation) {
  std::string dir = fresh_output_dir("bad_path_file");
  set_env("WIFIXR_SIM_PATH_FILE",
          write_text(dir + "/path.txt", "0 head.pos=0,1.6,0\n0.1 head.pos=0,oops,0\n"));
  EXPECT_EQ(c->create_instance({}), XR_ERROR_INITIALIZATION_FAILED);
}

TEST_F(SimTest, CoreValidationLayerReportsMisuseExactlyWhenEnabled) {
  // Proves the OpenXR validation run is real: with the layer, a wrong struct type is reported;
  // without it, nothing is (the runtime itself still rejects the call).
  expect_misuse();
  make_session();
  XrReferenceSpaceCreateInfo ci{XR_TYPE_SESSION_CREATE_INFO};  // wrong type on purpose
  ci.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
  ci.poseInReferenceSpace.orientation.w = 1;
  XrSpace s = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateReferenceSpace(c->session, &ci, &s), XR_ERROR_VALIDATION_FAILURE);
  collect_layer_reports();
  if (c->xr_validation_layer) {
    EXPECT_FALSE(xr_validation_log().empty());
  } else {
    EXPECT_TRUE(xr_validation_log().empty());
  }
}

}  // namespace
}  // namespace wifixr::test
