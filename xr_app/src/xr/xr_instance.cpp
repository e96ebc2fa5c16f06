// @brief create_xr_runtime: extensions, instance, system, view configuration.
#include "xr_instance.hpp"

#include <cstring>
#include <iostream>

#include "xr_check.hpp"

namespace wifixr::app {
namespace {

struct OfferedExtensions {
  bool vulkan_enable2 = false, vulkan_enable = false, depth_layer = false;
};

Result<OfferedExtensions> offered_extensions() {
  std::uint32_t n = 0;
  XR_TRY(xrEnumerateInstanceExtensionProperties(nullptr, 0, &n, nullptr));
  std::vector<XrExtensionProperties> exts(n, {XR_TYPE_EXTENSION_PROPERTIES});
  XR_TRY(xrEnumerateInstanceExtensionProperties(nullptr, n, &n, exts.data()));
  OfferedExtensions offered;
  for (auto& e : exts) {
    if (!std::strcmp(e.extensionName, XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME)) offered.vulkan_enable2 = true;
    if (!std::strcmp(e.extensionName, XR_KHR_VULKAN_ENABLE_EXTENSION_NAME)) offered.vulkan_enable = true;
    if (!std::strcmp(e.extensionName, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME))
      offered.depth_layer = true;
  }
  return offered;
}

Status create_instance(XrRuntime& rt) {
  std::vector<const char*> enabled = {rt.vulkan_enable2 ? XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME
                                                        : XR_KHR_VULKAN_ENABLE_EXTENSION_NAME};
  if (rt.depth_layer) enabled.push_back(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
  XrInstanceCreateInfo ci{XR_TYPE_INSTANCE_CREATE_INFO};
  std::strncpy(ci.applicationInfo.applicationName, "wifixr", XR_MAX_APPLICATION_NAME_SIZE - 1);
  std::strncpy(ci.applicationInfo.engineName, "wifixr", XR_MAX_ENGINE_NAME_SIZE - 1);
  ci.applicationInfo.applicationVersion = 1;
  ci.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
  ci.enabledExtensionCount = static_cast<std::uint32_t>(enabled.size());
  ci.enabledExtensionNames = enabled.data();
  XR_TRY(xrCreateInstance(&ci, rt.instance.receive()));
  return Ok{};
}

Status find_system(XrRuntime& rt) {
  XrInstanceProperties props{XR_TYPE_INSTANCE_PROPERTIES};
  XR_TRY(xrGetInstanceProperties(rt.instance.get(), &props));
  rt.name = props.runtimeName;
  XrSystemGetInfo si{XR_TYPE_SYSTEM_GET_INFO};
  si.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XR_TRY(xrGetSystem(rt.instance.get(), &si, &rt.system));
  constexpr auto stereo = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  std::uint32_t n = 0;
  XR_TRY(xrEnumerateViewConfigurationViews(rt.instance.get(), rt.system, stereo, 0, &n, nullptr));
  rt.views.assign(n, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
  XR_TRY(xrEnumerateViewConfigurationViews(rt.instance.get(), rt.system, stereo, n, &n, rt.views.data()));
  return Ok{};
}

}  // namespace

Result<XrRuntime> create_xr_runtime(bool print_progress) {
  auto offered = offered_extensions();
  WIFIXR_TRY(offered);
  if (!offered->vulkan_enable2 && !offered->vulkan_enable)
    return xr_fail("the OpenXR runtime supports neither XR_KHR_vulkan_enable2 nor XR_KHR_vulkan_enable");
  XrRuntime rt;
  rt.vulkan_enable2 = offered->vulkan_enable2;
  rt.depth_layer = offered->depth_layer;
  WIFIXR_TRY(create_instance(rt));
  WIFIXR_TRY(find_system(rt));
  if (print_progress)
    std::cout << "OpenXR runtime: " << rt.name << ", " << rt.views.size() << " views of "
              << rt.views[0].recommendedImageRectWidth << "x" << rt.views[0].recommendedImageRectHeight
              << (rt.vulkan_enable2 ? ", XR_KHR_vulkan_enable2" : ", XR_KHR_vulkan_enable") << "\n";
  return rt;
}

}  // namespace wifixr::app
