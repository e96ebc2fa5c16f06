// @brief Instance, system, view configuration, path, event, string and Vulkan-enable entry points.
#include <openxr/openxr_reflection.h>

#include <cstring>
#include <string>

#include "api.hpp"
#include "api_util.hpp"

namespace wifixr::sim {
namespace {

constexpr XrSystemId kSystemId = 1;
constexpr const char* kVkInstanceExtsWindow[] = {"VK_KHR_surface", "VK_KHR_xlib_surface"};
constexpr const char* kVkDeviceExtsWindow[] = {"VK_KHR_swapchain"};

XrResult check_system(XrSystemId id) {
  return id == kSystemId ? XR_SUCCESS : XR_ERROR_SYSTEM_INVALID;
}

// `inst` := the instance behind `h`, when `system` is the simulated HMD (else null, and the error).
XrResult open_system(XrInstance h, XrSystemId system, Instance*& inst) {
  inst = get_instance(h);
  if (!inst) return XR_ERROR_HANDLE_INVALID;
  if (XrResult r = check_system(system); r != XR_SUCCESS) {
    inst = nullptr;
    return r;
  }
  return XR_SUCCESS;
}

// open_system, and `type` must be the one view configuration the HMD has (primary stereo).
XrResult open_stereo_system(XrInstance h, XrSystemId system, XrViewConfigurationType type, Instance*& inst) {
  if (XrResult r = open_system(h, system, inst); r != XR_SUCCESS) return r;
  if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) {
    inst = nullptr;
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  }
  return XR_SUCCESS;
}

std::string join(const char* const* names, size_t n) {
  std::string s;
  for (size_t i = 0; i < n; ++i) s += (i ? " " : "") + std::string(names[i]);
  return s;
}

// Picks the first physical device with a graphics queue, through `gipa` on `vk_instance`.
XrResult choose_physical_device(PFN_vkGetInstanceProcAddr gipa, VkInstance vk_instance,
                                VkPhysicalDevice* out) {
  auto enumerate =
      reinterpret_cast<PFN_vkEnumeratePhysicalDevices>(gipa(vk_instance, "vkEnumeratePhysicalDevices"));
  auto families = reinterpret_cast<PFN_vkGetPhysicalDeviceQueueFamilyProperties>(
      gipa(vk_instance, "vkGetPhysicalDeviceQueueFamilyProperties"));
  if (!enumerate || !families) return XR_ERROR_RUNTIME_FAILURE;
  uint32_t n = 0;
  if (enumerate(vk_instance, &n, nullptr) != VK_SUCCESS || n == 0) return XR_ERROR_RUNTIME_FAILURE;
  std::vector<VkPhysicalDevice> devs(n);
  if (enumerate(vk_instance, &n, devs.data()) < 0) return XR_ERROR_RUNTIME_FAILURE;
  for (VkPhysicalDevice d : devs) {
    uint32_t qn = 0;
    families(d, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> qf(qn);
    families(d, &qn, qf.data());
    for (const auto& q : qf)
      if (q.queueFlags & VK_QUEUE_GRAPHICS_BIT) {
        *out = d;
        return XR_SUCCESS;
      }
  }
  return XR_ERROR_RUNTIME_FAILURE;
}

void fill_requirements(XrGraphicsRequirementsVulkanKHR* r) {
  r->minApiVersionSupported = XR_MAKE_VERSION(1, 0, 0);
  r->maxApiVersionSupported = XR_MAKE_VERSION(1, 3, 0);
}

}  // namespace

const std::vector<ExtensionInfo>& supported_extensions() {
  static const std::vector<ExtensionInfo> list = {
      {XR_KHR_VULKAN_ENABLE_EXTENSION_NAME, XR_KHR_vulkan_enable_SPEC_VERSION},
      {XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME, XR_KHR_vulkan_enable2_SPEC_VERSION},
      {XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME, XR_KHR_composition_layer_depth_SPEC_VERSION},
      {XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME, XR_KHR_convert_timespec_time_SPEC_VERSION},
  };
  return list;
}

XrResult xrEnumerateApiLayerProperties(uint32_t capacity, uint32_t* count, XrApiLayerProperties* props) {
  return SIM_GUARD("xrEnumerateApiLayerProperties") {
    (void)props;
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    (void)capacity;
    *count = 0;  // layers are the loader's business
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrEnumerateInstanceExtensionProperties(const char* layer, uint32_t capacity, uint32_t* count,
                                                XrExtensionProperties* props) {
  return SIM_GUARD("xrEnumerateInstanceExtensionProperties") {
    if (layer && *layer) return XR_ERROR_API_LAYER_NOT_PRESENT;
    const auto& exts = supported_extensions();
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = uint32_t(exts.size());
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < exts.size()) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!props) return XR_ERROR_VALIDATION_FAILURE;
    for (size_t i = 0; i < exts.size(); ++i)
      if (props[i].type != XR_TYPE_EXTENSION_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
    for (size_t i = 0; i < exts.size(); ++i) {
      std::strncpy(props[i].extensionName, exts[i].name, XR_MAX_EXTENSION_NAME_SIZE - 1);
      props[i].extensionName[XR_MAX_EXTENSION_NAME_SIZE - 1] = '\0';
      props[i].extensionVersion = exts[i].version;
    }
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrCreateInstance(const XrInstanceCreateInfo* info, XrInstance* out) {
  return SIM_GUARD("xrCreateInstance") {
    if (bad_struct(info, XR_TYPE_INSTANCE_CREATE_INFO) || !out || info->createFlags != 0)
      return XR_ERROR_VALIDATION_FAILURE;
    if (info->applicationInfo.applicationName[0] == '\0') return XR_ERROR_NAME_INVALID;
    XrVersion v = info->applicationInfo.apiVersion;
    if (XR_VERSION_MAJOR(v) != 1 || XR_VERSION_MINOR(v) != 0) return XR_ERROR_API_VERSION_UNSUPPORTED;
    auto inst = std::make_unique<Instance>();
    for (uint32_t i = 0; i < info->enabledExtensionCount; ++i) {
      const char* e = info->enabledExtensionNames[i];
      if (!e) return XR_ERROR_VALIDATION_FAILURE;
      bool known = false;
      for (const auto& s : supported_extensions()) known = known || std::strcmp(s.name, e) == 0;
      // The loader implements XR_EXT_debug_utils itself; accept it if it is passed through.
      if (!known && std::strcmp(e, XR_EXT_DEBUG_UTILS_EXTENSION_NAME) != 0)
        return XR_ERROR_EXTENSION_NOT_PRESENT;
      inst->extensions.insert(e);
    }
    std::string error;
    if (!load_config(inst->config, error)) {
      print_error("xrCreateInstance", "configuration: " + error);
      return XR_ERROR_INITIALIZATION_FAILED;
    }
    if (!inst->config.path_file.empty()) {
      if (!load_path_script(inst->config.path_file, rest_state(inst->config), inst->script, error)) {
        print_error("xrCreateInstance", error);
        return XR_ERROR_INITIALIZATION_FAILED;
      }
    }
    inst->app_name = info->applicationInfo.applicationName;
    Instance* p = inst.release();
    register_handle(p);
    *out = reinterpret_cast<XrInstance>(p);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrDestroyInstance(XrInstance instance) {
  return SIM_GUARD("xrDestroyInstance") {
    Instance* inst = get_instance(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    while (!inst->sessions.empty()) destroy_session(*inst->sessions.begin());
    while (!inst->action_sets.empty()) destroy_action_set(*inst->action_sets.begin());
    unregister_handle(inst);
    delete inst;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrGetInstanceProperties(XrInstance instance, XrInstanceProperties* props) {
  return SIM_GUARD("xrGetInstanceProperties") {
    if (!get_instance(instance)) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(props, XR_TYPE_INSTANCE_PROPERTIES)) return XR_ERROR_VALIDATION_FAILURE;
    props->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
    std::strncpy(props->runtimeName, "wifixr simulator", XR_MAX_RUNTIME_NAME_SIZE - 1);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrPollEvent(XrInstance instance, XrEventDataBuffer* event) {
  return SIM_GUARD("xrPollEvent") {
    Instance* inst = get_instance(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(event, XR_TYPE_EVENT_DATA_BUFFER)) return XR_ERROR_VALIDATION_FAILURE;
    if (inst->events.empty()) return XR_EVENT_UNAVAILABLE;
    *event = inst->events.front();
    inst->events.pop_front();
    return XR_SUCCESS;
  }
  SIM_END;
}

namespace {

const char* result_name(XrResult value) {
  switch (value) {
#define SIM_RESULT_CASE(n, v) \
  case n:                     \
    return #n;
    XR_LIST_ENUM_XrResult(SIM_RESULT_CASE)
#undef SIM_RESULT_CASE
        default : return nullptr;
  }
}

const char* structure_type_name(XrStructureType value) {
  switch (value) {
#define SIM_STRUCT_CASE(n, v) \
  case n:                     \
    return #n;
    XR_LIST_ENUM_XrStructureType(SIM_STRUCT_CASE)
#undef SIM_STRUCT_CASE
        default : return nullptr;
  }
}

// The shared body of the xr*ToString calls: the enum's name, or `unknown_prefix` and its value.
template <class Enum>
XrResult enum_to_string(const char* call, XrInstance instance, Enum value, const char* (*name_of)(Enum),
                        const char* unknown_prefix, char* buffer, std::size_t size) {
  return SIM_GUARD(call) {
    if (!get_instance(instance)) return XR_ERROR_HANDLE_INVALID;
    if (!buffer) return XR_ERROR_VALIDATION_FAILURE;
    if (const char* name = name_of(value))
      std::snprintf(buffer, size, "%s", name);
    else
      std::snprintf(buffer, size, "%s%d", unknown_prefix, int(value));
    return XR_SUCCESS;
  }
  SIM_END;
}

}  // namespace

XrResult xrResultToString(XrInstance instance, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]) {
  return enum_to_string("xrResultToString", instance, value, &result_name,
                        value >= 0 ? "XR_UNKNOWN_SUCCESS_" : "XR_UNKNOWN_FAILURE_", buffer,
                        XR_MAX_RESULT_STRING_SIZE);
}

XrResult xrStructureTypeToString(XrInstance instance, XrStructureType value,
                                 char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
  return enum_to_string("xrStructureTypeToString", instance, value, &structure_type_name,
                        "XR_UNKNOWN_STRUCTURE_TYPE_", buffer, XR_MAX_STRUCTURE_NAME_SIZE);
}

XrResult xrGetSystem(XrInstance instance, const XrSystemGetInfo* info, XrSystemId* id) {
  return SIM_GUARD("xrGetSystem") {
    if (!get_instance(instance)) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_SYSTEM_GET_INFO) || !id) return XR_ERROR_VALIDATION_FAILURE;
    if (info->formFactor == XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY) {
      *id = kSystemId;
      return XR_SUCCESS;
    }
    // Handheld, and any value no specification defines: the spec's code for both is this one.
    return XR_ERROR_FORM_FACTOR_UNSUPPORTED;
  }
  SIM_END;
}

XrResult xrGetSystemProperties(XrInstance instance, XrSystemId system, XrSystemProperties* props) {
  return SIM_GUARD("xrGetSystemProperties") {
    Instance* inst = nullptr;
    if (XrResult r = open_system(instance, system, inst); r != XR_SUCCESS) return r;
    if (bad_struct(props, XR_TYPE_SYSTEM_PROPERTIES)) return XR_ERROR_VALIDATION_FAILURE;
    props->systemId = kSystemId;
    props->vendorId = 0x5746;  // "WF"
    std::snprintf(props->systemName, XR_MAX_SYSTEM_NAME_SIZE, "wifixr simulated HMD");
    props->graphicsProperties.maxSwapchainImageWidth = inst->config.max_eye_width_px;
    props->graphicsProperties.maxSwapchainImageHeight = inst->config.max_eye_height_px;
    props->graphicsProperties.maxLayerCount = XR_MIN_COMPOSITION_LAYERS_SUPPORTED;
    props->trackingProperties.orientationTracking = XR_TRUE;
    props->trackingProperties.positionTracking = XR_TRUE;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrEnumerateViewConfigurations(XrInstance instance, XrSystemId system, uint32_t capacity,
                                       uint32_t* count, XrViewConfigurationType* types) {
  return SIM_GUARD("xrEnumerateViewConfigurations") {
    Instance* inst = nullptr;
    if (XrResult r = open_system(instance, system, inst); r != XR_SUCCESS) return r;
    return two_call(capacity, count, types,
                    std::vector<XrViewConfigurationType>{XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO});
  }
  SIM_END;
}

XrResult xrGetViewConfigurationProperties(XrInstance instance, XrSystemId system,
                                          XrViewConfigurationType type,
                                          XrViewConfigurationProperties* props) {
  return SIM_GUARD("xrGetViewConfigurationProperties") {
    Instance* inst = nullptr;
    if (XrResult r = open_stereo_system(instance, system, type, inst); r != XR_SUCCESS) return r;
    if (bad_struct(props, XR_TYPE_VIEW_CONFIGURATION_PROPERTIES)) return XR_ERROR_VALIDATION_FAILURE;
    props->viewConfigurationType = type;
    props->fovMutable = XR_FALSE;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrEnumerateViewConfigurationViews(XrInstance instance, XrSystemId system,
                                           XrViewConfigurationType type, uint32_t capacity, uint32_t* count,
                                           XrViewConfigurationView* views) {
  return SIM_GUARD("xrEnumerateViewConfigurationViews") {
    Instance* inst = nullptr;
    if (XrResult r = open_stereo_system(instance, system, type, inst); r != XR_SUCCESS) return r;
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = 2;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!views || views[0].type != XR_TYPE_VIEW_CONFIGURATION_VIEW ||
        views[1].type != XR_TYPE_VIEW_CONFIGURATION_VIEW)
      return XR_ERROR_VALIDATION_FAILURE;
    const SimConfig& c = inst->config;
    for (int i = 0; i < 2; ++i) {
      views[i].recommendedImageRectWidth = c.eye_width_px;
      views[i].recommendedImageRectHeight = c.eye_height_px;
      views[i].maxImageRectWidth = c.max_eye_width_px;
      views[i].maxImageRectHeight = c.max_eye_height_px;
      views[i].recommendedSwapchainSampleCount = 1;
      views[i].maxSwapchainSampleCount = c.max_samples;
    }
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrEnumerateEnvironmentBlendModes(XrInstance instance, XrSystemId system,
                                          XrViewConfigurationType type, uint32_t capacity, uint32_t* count,
                                          XrEnvironmentBlendMode* modes) {
  return SIM_GUARD("xrEnumerateEnvironmentBlendModes") {
    Instance* inst = nullptr;
    if (XrResult r = open_stereo_system(instance, system, type, inst); r != XR_SUCCESS) return r;
    return two_call(capacity, count, modes,
                    std::vector<XrEnvironmentBlendMode>{XR_ENVIRONMENT_BLEND_MODE_OPAQUE});
  }
  SIM_END;
}

XrResult xrStringToPath(XrInstance instance, const char* str, XrPath* path) {
  return SIM_GUARD("xrStringToPath") {
    if (!get_instance(instance)) return XR_ERROR_HANDLE_INVALID;
    if (!str || !path) return XR_ERROR_VALIDATION_FAILURE;
    if (!path_syntax_ok(str)) return XR_ERROR_PATH_FORMAT_INVALID;
    *path = intern_path(str);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrPathToString(XrInstance instance, XrPath path, uint32_t capacity, uint32_t* count, char* buffer) {
  return SIM_GUARD("xrPathToString") {
    if (!get_instance(instance)) return XR_ERROR_HANDLE_INVALID;
    std::string s;
    if (!path_string(path, s)) return XR_ERROR_PATH_INVALID;
    return two_call_string(capacity, count, buffer, s);
  }
  SIM_END;
}

// --- XR_KHR_vulkan_enable ---

XrResult xrGetVulkanGraphicsRequirementsKHR(XrInstance instance, XrSystemId system,
                                            XrGraphicsRequirementsVulkanKHR* req) {
  return SIM_GUARD("xrGetVulkanGraphicsRequirementsKHR") {
    Instance* inst = nullptr;
    if (XrResult r = open_system(instance, system, inst); r != XR_SUCCESS) return r;
    if (bad_struct(req, XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR)) return XR_ERROR_VALIDATION_FAILURE;
    fill_requirements(req);
    inst->requirements_queried = true;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrGetVulkanInstanceExtensionsKHR(XrInstance instance, XrSystemId system, uint32_t capacity,
                                          uint32_t* count, char* buffer) {
  return SIM_GUARD("xrGetVulkanInstanceExtensionsKHR") {
    Instance* inst = nullptr;
    if (XrResult r = open_system(instance, system, inst); r != XR_SUCCESS) return r;
    // Only what the runtime itself uses: WSI for the desktop window, nothing headless.
    std::string list =
        inst->config.mode == DriveMode::kWindow ? join(kVkInstanceExtsWindow, 2) : std::string();
    return two_call_string(capacity, count, buffer, list);
  }
  SIM_END;
}

XrResult xrGetVulkanDeviceExtensionsKHR(XrInstance instance, XrSystemId system, uint32_t capacity,
                                        uint32_t* count, char* buffer) {
  return SIM_GUARD("xrGetVulkanDeviceExtensionsKHR") {
    Instance* inst = nullptr;
    if (XrResult r = open_system(instance, system, inst); r != XR_SUCCESS) return r;
    std::string list = inst->config.mode == DriveMode::kWindow ? join(kVkDeviceExtsWindow, 1) : std::string();
    return two_call_string(capacity, count, buffer, list);
  }
  SIM_END;
}

XrResult xrGetVulkanGraphicsDeviceKHR(XrInstance instance, XrSystemId system, VkInstance vk_instance,
                                      VkPhysicalDevice* device) {
  return SIM_GUARD("xrGetVulkanGraphicsDeviceKHR") {
    Instance* inst = nullptr;
    if (XrResult r = open_system(instance, system, inst); r != XR_SUCCESS) return r;
    if (vk_instance == VK_NULL_HANDLE || !device) return XR_ERROR_VALIDATION_FAILURE;
    XrResult r = choose_physical_device(vkGetInstanceProcAddr, vk_instance, device);
    if (r == XR_SUCCESS) {
      inst->chosen_physical_device = *device;
      inst->vk_instance_for_device = vk_instance;
    }
    return r;
  }
  SIM_END;
}

// --- XR_KHR_vulkan_enable2 ---

XrResult xrGetVulkanGraphicsRequirements2KHR(XrInstance instance, XrSystemId system,
                                             XrGraphicsRequirementsVulkanKHR* req) {
  return xrGetVulkanGraphicsRequirementsKHR(instance, system, req);
}

XrResult xrCreateVulkanInstanceKHR(XrInstance instance, const XrVulkanInstanceCreateInfoKHR* info,
                                   VkInstance* vk_instance, VkResult* vk_result) {
  return SIM_GUARD("xrCreateVulkanInstanceKHR") {
    Instance* inst = get_instance(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR) || !vk_instance || !vk_result ||
        !info->pfnGetInstanceProcAddr || !info->vulkanCreateInfo || info->createFlags != 0)
      return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = check_system(info->systemId); r != XR_SUCCESS) return r;
    VkInstanceCreateInfo ci = *info->vulkanCreateInfo;
    std::vector<const char*> exts(ci.ppEnabledExtensionNames,
                                  ci.ppEnabledExtensionNames + ci.enabledExtensionCount);
    if (inst->config.mode == DriveMode::kWindow) {
      for (const char* e : kVkInstanceExtsWindow) {
        bool present = false;
        for (const char* x : exts) present = present || std::strcmp(x, e) == 0;
        if (!present) exts.push_back(e);
      }
    }
    ci.enabledExtensionCount = uint32_t(exts.size());
    ci.ppEnabledExtensionNames = exts.data();
    auto create = reinterpret_cast<PFN_vkCreateInstance>(
        info->pfnGetInstanceProcAddr(VK_NULL_HANDLE, "vkCreateInstance"));
    if (!create) return XR_ERROR_RUNTIME_FAILURE;
    *vk_result = create(&ci, info->vulkanAllocator, vk_instance);
    if (*vk_result == VK_SUCCESS) inst->app_gipa = info->pfnGetInstanceProcAddr;
    return *vk_result == VK_SUCCESS ? XR_SUCCESS : XR_ERROR_RUNTIME_FAILURE;
  }
  SIM_END;
}

XrResult xrGetVulkanGraphicsDevice2KHR(XrInstance instance, const XrVulkanGraphicsDeviceGetInfoKHR* info,
                                       VkPhysicalDevice* device) {
  return SIM_GUARD("xrGetVulkanGraphicsDevice2KHR") {
    Instance* inst = get_instance(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR) || !device ||
        info->vulkanInstance == VK_NULL_HANDLE)
      return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = check_system(info->systemId); r != XR_SUCCESS) return r;
    PFN_vkGetInstanceProcAddr gipa = inst->app_gipa ? inst->app_gipa : vkGetInstanceProcAddr;
    XrResult r = choose_physical_device(gipa, info->vulkanInstance, device);
    if (r == XR_SUCCESS) {
      inst->chosen_physical_device = *device;
      inst->vk_instance_for_device = info->vulkanInstance;
    }
    return r;
  }
  SIM_END;
}

XrResult xrCreateVulkanDeviceKHR(XrInstance instance, const XrVulkanDeviceCreateInfoKHR* info,
                                 VkDevice* vk_device, VkResult* vk_result) {
  return SIM_GUARD("xrCreateVulkanDeviceKHR") {
    Instance* inst = get_instance(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR) || !vk_device || !vk_result ||
        !info->pfnGetInstanceProcAddr || !info->vulkanCreateInfo || info->createFlags != 0 ||
        info->vulkanPhysicalDevice == VK_NULL_HANDLE)
      return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = check_system(info->systemId); r != XR_SUCCESS) return r;
    if (inst->chosen_physical_device != VK_NULL_HANDLE &&
        info->vulkanPhysicalDevice != inst->chosen_physical_device)
      return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    VkDeviceCreateInfo ci = *info->vulkanCreateInfo;
    std::vector<const char*> exts(ci.ppEnabledExtensionNames,
                                  ci.ppEnabledExtensionNames + ci.enabledExtensionCount);
    if (inst->config.mode == DriveMode::kWindow) {
      bool present = false;
      for (const char* x : exts) present = present || std::strcmp(x, kVkDeviceExtsWindow[0]) == 0;
      if (!present) exts.push_back(kVkDeviceExtsWindow[0]);
    }
    ci.enabledExtensionCount = uint32_t(exts.size());
    ci.ppEnabledExtensionNames = exts.data();
    auto create = reinterpret_cast<PFN_vkCreateDevice>(
        info->pfnGetInstanceProcAddr(inst->vk_instance_for_device, "vkCreateDevice"));
    if (!create) return XR_ERROR_RUNTIME_FAILURE;
    *vk_result = create(info->vulkanPhysicalDevice, &ci, info->vulkanAllocator, vk_device);
    return *vk_result == VK_SUCCESS ? XR_SUCCESS : XR_ERROR_RUNTIME_FAILURE;
  }
  SIM_END;
}

// --- XR_KHR_convert_timespec_time ---

XrResult xrConvertTimespecTimeToTimeKHR(XrInstance instance, const struct timespec* ts, XrTime* time) {
  return SIM_GUARD("xrConvertTimespecTimeToTimeKHR") {
    if (!get_instance(instance)) return XR_ERROR_HANDLE_INVALID;
    if (!ts || !time) return XR_ERROR_VALIDATION_FAILURE;
    *time = XrTime(ts->tv_sec) * 1000000000 + ts->tv_nsec;  // XrTime is CLOCK_MONOTONIC nanoseconds
    return *time > 0 ? XR_SUCCESS : XR_ERROR_TIME_INVALID;
  }
  SIM_END;
}

XrResult xrConvertTimeToTimespecTimeKHR(XrInstance instance, XrTime time, struct timespec* ts) {
  return SIM_GUARD("xrConvertTimeToTimespecTimeKHR") {
    if (!get_instance(instance)) return XR_ERROR_HANDLE_INVALID;
    if (!ts) return XR_ERROR_VALIDATION_FAILURE;
    if (time <= 0) return XR_ERROR_TIME_INVALID;
    ts->tv_sec = time / 1000000000;
    ts->tv_nsec = time % 1000000000;
    return XR_SUCCESS;
  }
  SIM_END;
}

}  // namespace wifixr::sim
