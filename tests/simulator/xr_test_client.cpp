// @brief Test client implementation: loader-driven OpenXR session on a validated Vulkan device.
#include "xr_test_client.hpp"

#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace wifixr::test {

std::vector<std::string>& vk_validation_log() {
  static std::vector<std::string> log;
  return log;
}

std::vector<std::string>& xr_validation_log() {
  static std::vector<std::string> log;
  return log;
}

namespace {

std::string& layer_report_file() {
  static std::string path;
  return path;
}

// The manifest built next to the runtime; the environment may name another runtime instead.
// The core validation layer (1.0.20) writes its reports to a text file we then read: it does
// not deliver them to XR_EXT_debug_utils messengers created through the loader.
[[maybe_unused]] const bool runtime_selected = [] {
  ::setenv("XR_RUNTIME_JSON", WIFIXR_SIMULATOR_MANIFEST, 0);
  const char* layers = std::getenv("XR_ENABLE_API_LAYERS");
  if (layers && std::strstr(layers, "XR_APILAYER_LUNARG_core_validation") &&
      !std::getenv("XR_CORE_VALIDATION_FILE_NAME")) {
    std::filesystem::create_directories(WIFIXR_TEST_OUTPUT_DIR);
    layer_report_file() =
        std::string(WIFIXR_TEST_OUTPUT_DIR) + "/xr_core_validation_" + std::to_string(::getpid()) + ".txt";
    std::remove(layer_report_file().c_str());
    ::setenv("XR_CORE_VALIDATION_EXPORT_TYPE", "text", 1);
    ::setenv("XR_CORE_VALIDATION_FILE_NAME", layer_report_file().c_str(), 1);
  }
  return true;
}();

VKAPI_ATTR VkBool32 VKAPI_CALL vk_debug_cb(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                           VkDebugUtilsMessageTypeFlagsEXT,
                                           const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  auto* log = &vk_validation_log();
  log->push_back(data && data->pMessage ? data->pMessage : "(no message)");
  std::fprintf(stderr, "[vulkan validation] %s\n", log->back().c_str());
  return VK_FALSE;
}

XRAPI_ATTR XrBool32 XRAPI_CALL xr_debug_cb(XrDebugUtilsMessageSeverityFlagsEXT,
                                           XrDebugUtilsMessageTypeFlagsEXT,
                                           const XrDebugUtilsMessengerCallbackDataEXT* data, void*) {
  auto* log = &xr_validation_log();
  std::string m = data ? std::string(data->functionName ? data->functionName : "") + ": " +
                             (data->message ? data->message : "")
                       : "(no message)";
  log->push_back(m);
  std::fprintf(stderr, "[openxr validation] %s\n", m.c_str());
  return XR_FALSE;
}

template <class T>
T xr_fn(XrInstance inst, const char* name) {
  PFN_xrVoidFunction f = nullptr;
  if (xrGetInstanceProcAddr(inst, name, &f) != XR_SUCCESS) return nullptr;
  return reinterpret_cast<T>(f);
}

std::vector<std::string> split_spaces(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != '\0') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

#define TRY(call)         \
  do {                    \
    XrResult r_ = (call); \
    if (XR_FAILED(r_)) {  \
      failure = #call;    \
      return r_;          \
    }                     \
  } while (0)

}  // namespace

void collect_layer_reports() {
  static std::streamoff offset = 0;
  if (layer_report_file().empty()) return;
  std::ifstream in(layer_report_file());
  if (!in) return;
  in.seekg(offset);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("[VALID_", 0) == 0) {
      xr_validation_log().push_back(line);
      std::fprintf(stderr, "[openxr validation] %s\n", line.c_str());
    }
    if (in.tellg() >= 0) offset = in.tellg();
  }
}

std::string xr_result_name(XrInstance instance, XrResult r) {
  char buf[XR_MAX_RESULT_STRING_SIZE] = {};
  if (instance && xrResultToString(instance, r, buf) == XR_SUCCESS) return buf;
  return std::to_string(int(r));
}

void set_env(const char* name, const std::string& value) {
  ::setenv(name, value.c_str(), 1);
}

StereoFrameEnd::StereoFrameEnd(const XrClient& client, XrTime display_time, XrRect2Di rect) {
  for (int e = 0; e < 2; ++e) {
    views[e].pose.orientation.w = 1;
    views[e].fov = {-0.5f, 0.5f, 0.5f, -0.5f};
    views[e].subImage.swapchain = client.eyes[e].handle;
    views[e].subImage.imageRect = rect;
  }
  projection.space = client.local_space;
  projection.viewCount = 2;
  projection.views = views.data();
  end.displayTime = display_time;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  add_layer(reinterpret_cast<const XrCompositionLayerBaseHeader*>(&projection));
}

void StereoFrameEnd::add_layer(const XrCompositionLayerBaseHeader* layer) {
  layers.push_back(layer);
  end.layerCount = uint32_t(layers.size());
  end.layers = layers.data();
}

std::string fresh_output_dir(const std::string& name) {
  const char* layers = std::getenv("XR_ENABLE_API_LAYERS");
  std::string dir =
      std::string(WIFIXR_TEST_OUTPUT_DIR) + "/simulator/" + name + (layers && *layers ? "_layers" : "");
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir, ec);
  return dir;
}

void XrClient::retire(bool all) {
  for (auto it = in_flight_.begin(); it != in_flight_.end();) {
    if (all) vkWaitForFences(vk_device, 1, &it->second, VK_TRUE, UINT64_MAX);
    if (vkGetFenceStatus(vk_device, it->second) != VK_SUCCESS) {
      ++it;
      continue;
    }
    vkDestroyFence(vk_device, it->second, nullptr);
    vkFreeCommandBuffers(vk_device, vk_pool, 1, &it->first);
    it = in_flight_.erase(it);
  }
}

XrClient::~XrClient() {
  // Like a real app: wait only for our own GPU work, not the whole device, before handing the
  // swapchains back; the runtime must itself wait for whatever of its work still uses them.
  if (vk_device) retire(true);
  for (XrSpace s : extra_spaces) xrDestroySpace(s);
  for (XrSwapchain s : extra_swapchains) xrDestroySwapchain(s);
  for (auto& e : eyes)
    if (e.handle) xrDestroySwapchain(e.handle);
  if (local_space) xrDestroySpace(local_space);
  if (session) xrDestroySession(session);
  if (vk_device) vkDeviceWaitIdle(vk_device);
  if (vk_fence) vkDestroyFence(vk_device, vk_fence, nullptr);
  if (outside_buffer_) vkDestroyBuffer(vk_device, outside_buffer_, nullptr);
  if (outside_memory_) vkFreeMemory(vk_device, outside_memory_, nullptr);
  if (vk_pool) vkDestroyCommandPool(vk_device, vk_pool, nullptr);
  if (vk_device) vkDestroyDevice(vk_device, nullptr);
  if (vk_messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(vk_instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(vk_instance, vk_messenger_, nullptr);
  }
  if (vk_instance) vkDestroyInstance(vk_instance, nullptr);
  if (xr_messenger_) {
    auto destroy = xr_fn<PFN_xrDestroyDebugUtilsMessengerEXT>(instance, "xrDestroyDebugUtilsMessengerEXT");
    if (destroy) destroy(xr_messenger_);
  }
  if (instance) xrDestroyInstance(instance);
}

XrResult XrClient::create_instance(const Options& opts) {
  options = opts;
  const char* layers = std::getenv("XR_ENABLE_API_LAYERS");
  xr_validation_layer = layers && std::strstr(layers, "XR_APILAYER_LUNARG_core_validation");
  std::vector<const char*> exts = {opts.use_vulkan_enable2 ? XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME
                                                           : XR_KHR_VULKAN_ENABLE_EXTENSION_NAME};
  if (opts.depth_extension) exts.push_back(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
  if (xr_validation_layer) exts.push_back(XR_EXT_DEBUG_UTILS_EXTENSION_NAME);
  XrInstanceCreateInfo ci{XR_TYPE_INSTANCE_CREATE_INFO};
  std::snprintf(ci.applicationInfo.applicationName, XR_MAX_APPLICATION_NAME_SIZE, "wifixr simulator test");
  ci.applicationInfo.applicationVersion = 1;
  ci.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
  ci.enabledExtensionCount = uint32_t(exts.size());
  ci.enabledExtensionNames = exts.data();
  // Reports from the core validation layer during xrCreateInstance come through this chained messenger.
  XrDebugUtilsMessengerCreateInfoEXT mi{XR_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mi.messageSeverities =
      XR_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | XR_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mi.messageTypes =
      XR_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | XR_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
      XR_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT | XR_DEBUG_UTILS_MESSAGE_TYPE_CONFORMANCE_BIT_EXT;
  mi.userCallback = xr_debug_cb;
  mi.userData = nullptr;
  if (xr_validation_layer) ci.next = &mi;
  TRY(xrCreateInstance(&ci, &instance));
  if (xr_validation_layer) {
    auto create = xr_fn<PFN_xrCreateDebugUtilsMessengerEXT>(instance, "xrCreateDebugUtilsMessengerEXT");
    if (!create) {
      failure = "xrCreateDebugUtilsMessengerEXT not found";
      return XR_ERROR_FUNCTION_UNSUPPORTED;
    }
    TRY(create(instance, &mi, &xr_messenger_));
  }
  XrSystemGetInfo gi{XR_TYPE_SYSTEM_GET_INFO};
  gi.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  TRY(xrGetSystem(instance, &gi, &system));
  if (opts.use_vulkan_enable2) {
    get_requirements2 =
        xr_fn<PFN_xrGetVulkanGraphicsRequirements2KHR>(instance, "xrGetVulkanGraphicsRequirements2KHR");
    create_vk_instance = xr_fn<PFN_xrCreateVulkanInstanceKHR>(instance, "xrCreateVulkanInstanceKHR");
    create_vk_device = xr_fn<PFN_xrCreateVulkanDeviceKHR>(instance, "xrCreateVulkanDeviceKHR");
    get_vk_device2 = xr_fn<PFN_xrGetVulkanGraphicsDevice2KHR>(instance, "xrGetVulkanGraphicsDevice2KHR");
    if (!get_requirements2 || !create_vk_instance || !create_vk_device || !get_vk_device2) {
      failure = "XR_KHR_vulkan_enable2 functions missing";
      return XR_ERROR_FUNCTION_UNSUPPORTED;
    }
  } else {
    get_requirements1 =
        xr_fn<PFN_xrGetVulkanGraphicsRequirementsKHR>(instance, "xrGetVulkanGraphicsRequirementsKHR");
    get_instance_exts1 =
        xr_fn<PFN_xrGetVulkanInstanceExtensionsKHR>(instance, "xrGetVulkanInstanceExtensionsKHR");
    get_device_exts1 = xr_fn<PFN_xrGetVulkanDeviceExtensionsKHR>(instance, "xrGetVulkanDeviceExtensionsKHR");
    get_vk_device1 = xr_fn<PFN_xrGetVulkanGraphicsDeviceKHR>(instance, "xrGetVulkanGraphicsDeviceKHR");
    if (!get_requirements1 || !get_instance_exts1 || !get_device_exts1 || !get_vk_device1) {
      failure = "XR_KHR_vulkan_enable functions missing";
      return XR_ERROR_FUNCTION_UNSUPPORTED;
    }
  }
  return XR_SUCCESS;
}

XrResult XrClient::create_vulkan() {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "wifixr simulator test";
  app.apiVersion = VK_API_VERSION_1_3;
  const char* layers[] = {"VK_LAYER_KHRONOS_validation"};
  std::vector<std::string> ext_names = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME,
                                        VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME};
  std::vector<std::string> dev_ext_names;
  if (!options.use_vulkan_enable2) {
    XrGraphicsRequirementsVulkanKHR req{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR};
    TRY(get_requirements1(instance, system, &req));
    uint32_t n = 0;
    TRY(get_instance_exts1(instance, system, 0, &n, nullptr));
    std::string buf(n, '\0');
    TRY(get_instance_exts1(instance, system, n, &n, buf.data()));
    for (auto& e : split_spaces(buf)) ext_names.push_back(e);
    TRY(get_device_exts1(instance, system, 0, &n, nullptr));
    buf.assign(n, '\0');
    TRY(get_device_exts1(instance, system, n, &n, buf.data()));
    dev_ext_names = split_spaces(buf);
  } else {
    XrGraphicsRequirementsVulkan2KHR req{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR};
    TRY(get_requirements2(instance, system, &req));
  }
  std::vector<const char*> exts;
  for (auto& e : ext_names) exts.push_back(e.c_str());
  VkDebugUtilsMessengerCreateInfoEXT dmi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  dmi.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  dmi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  dmi.pfnUserCallback = vk_debug_cb;
  dmi.pUserData = nullptr;
  // Synchronisation validation too: the runtime's copies and presents share the app's queue.
  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.pNext = &dmi;
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pNext = &features;
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = options.vulkan_validation ? 1 : 0;
  ici.ppEnabledLayerNames = layers;
  if (!options.vulkan_validation) {
    ici.pNext = nullptr;
    exts.erase(exts.begin(), exts.begin() + 2);  // the two debug/validation extensions
    ici.enabledExtensionCount = uint32_t(exts.size());
    ici.ppEnabledExtensionNames = exts.data();
  }
  ici.enabledExtensionCount = uint32_t(exts.size());
  ici.ppEnabledExtensionNames = exts.data();
  if (options.use_vulkan_enable2) {
    XrVulkanInstanceCreateInfoKHR xci{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
    xci.systemId = system;
    xci.pfnGetInstanceProcAddr = vkGetInstanceProcAddr;
    xci.vulkanCreateInfo = &ici;
    VkResult vr = VK_SUCCESS;
    TRY(create_vk_instance(instance, &xci, &vk_instance, &vr));
    if (vr != VK_SUCCESS) {
      failure = "vkCreateInstance (through the runtime)";
      return XR_ERROR_RUNTIME_FAILURE;
    }
    XrVulkanGraphicsDeviceGetInfoKHR gi{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
    gi.systemId = system;
    gi.vulkanInstance = vk_instance;
    TRY(get_vk_device2(instance, &gi, &vk_physical));
  } else {
    if (vkCreateInstance(&ici, nullptr, &vk_instance) != VK_SUCCESS) {
      failure = "vkCreateInstance";
      return XR_ERROR_RUNTIME_FAILURE;
    }
    TRY(get_vk_device1(instance, system, vk_instance, &vk_physical));
  }
  auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(vk_instance, "vkCreateDebugUtilsMessengerEXT"));
  if (options.vulkan_validation &&
      (!create_messenger || create_messenger(vk_instance, &dmi, nullptr, &vk_messenger_) != VK_SUCCESS)) {
    failure = "vkCreateDebugUtilsMessengerEXT";
    return XR_ERROR_RUNTIME_FAILURE;
  }
  uint32_t qn = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(vk_physical, &qn, nullptr);
  std::vector<VkQueueFamilyProperties> qf(qn);
  vkGetPhysicalDeviceQueueFamilyProperties(vk_physical, &qn, qf.data());
  for (uint32_t i = 0; i < qn; ++i)
    if (qf[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
      vk_queue_family = i;
      break;
    }
  float prio = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = vk_queue_family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &prio;
  std::vector<const char*> dev_exts;
  for (auto& e : dev_ext_names) dev_exts.push_back(e.c_str());
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = uint32_t(dev_exts.size());
  dci.ppEnabledExtensionNames = dev_exts.data();
  if (options.use_vulkan_enable2) {
    XrVulkanDeviceCreateInfoKHR xdi{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
    xdi.systemId = system;
    xdi.pfnGetInstanceProcAddr = vkGetInstanceProcAddr;
    xdi.vulkanPhysicalDevice = vk_physical;
    xdi.vulkanCreateInfo = &dci;
    VkResult vr = VK_SUCCESS;
    TRY(create_vk_device(instance, &xdi, &vk_device, &vr));
    if (vr != VK_SUCCESS) {
      failure = "vkCreateDevice (through the runtime)";
      return XR_ERROR_RUNTIME_FAILURE;
    }
  } else if (vkCreateDevice(vk_physical, &dci, nullptr, &vk_device) != VK_SUCCESS) {
    failure = "vkCreateDevice";
    return XR_ERROR_RUNTIME_FAILURE;
  }
  vkGetDeviceQueue(vk_device, vk_queue_family, 0, &vk_queue);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = vk_queue_family;
  vkCreateCommandPool(vk_device, &pci, nullptr, &vk_pool);
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  vkCreateFence(vk_device, &fci, nullptr, &vk_fence);
  return XR_SUCCESS;
}

XrResult XrClient::create_session() {
  XrGraphicsBindingVulkanKHR binding{XR_TYPE_GRAPHICS_BINDING_VULKAN_KHR};
  binding.instance = vk_instance;
  binding.physicalDevice = vk_physical;
  binding.device = vk_device;
  binding.queueFamilyIndex = vk_queue_family;
  binding.queueIndex = 0;
  XrSessionCreateInfo ci{XR_TYPE_SESSION_CREATE_INFO};
  ci.next = &binding;
  ci.systemId = system;
  TRY(xrCreateSession(instance, &ci, &session));
  TRY(create_reference_space(XR_REFERENCE_SPACE_TYPE_LOCAL, &local_space));
  XrViewConfigurationView views[2] = {{XR_TYPE_VIEW_CONFIGURATION_VIEW}, {XR_TYPE_VIEW_CONFIGURATION_VIEW}};
  uint32_t n = 0;
  TRY(xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &n,
                                        views));
  for (int e = 0; e < 2; ++e)
    TRY(create_swapchain(
        VK_FORMAT_R8G8B8A8_SRGB, views[e].recommendedImageRectWidth, views[e].recommendedImageRectHeight,
        XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT, eyes[e]));
  return XR_SUCCESS;
}

XrResult XrClient::create_reference_space(XrReferenceSpaceType type, XrSpace* out) {
  XrReferenceSpaceCreateInfo ci{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  ci.referenceSpaceType = type;
  ci.poseInReferenceSpace.orientation.w = 1.0f;
  return xrCreateReferenceSpace(session, &ci, out);
}

XrResult XrClient::create_swapchain(int64_t format, uint32_t w, uint32_t h, XrSwapchainUsageFlags usage,
                                    TestSwapchain& out, uint32_t array_size) {
  XrSwapchainCreateInfo ci{XR_TYPE_SWAPCHAIN_CREATE_INFO};
  ci.usageFlags = usage;
  ci.format = format;
  ci.sampleCount = 1;
  ci.width = w;
  ci.height = h;
  ci.faceCount = 1;
  ci.arraySize = array_size;
  ci.mipCount = 1;
  TRY(xrCreateSwapchain(session, &ci, &out.handle));
  out.format = format;
  out.width = w;
  out.height = h;
  out.array_size = array_size;
  out.depth = (usage & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT) != 0;
  uint32_t n = 0;
  TRY(xrEnumerateSwapchainImages(out.handle, 0, &n, nullptr));
  std::vector<XrSwapchainImageVulkanKHR> imgs(n, {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN_KHR});
  TRY(xrEnumerateSwapchainImages(out.handle, n, &n,
                                 reinterpret_cast<XrSwapchainImageBaseHeader*>(imgs.data())));
  out.images.clear();
  for (auto& i : imgs) out.images.push_back(i.image);
  return XR_SUCCESS;
}

int XrClient::poll_events() {
  int count = 0;
  for (;;) {
    XrEventDataBuffer ev{XR_TYPE_EVENT_DATA_BUFFER};
    XrResult r = xrPollEvent(instance, &ev);
    if (r != XR_SUCCESS) break;
    ++count;
    if (ev.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
      auto* s = reinterpret_cast<XrEventDataSessionStateChanged*>(&ev);
      state = s->state;
      states.push_back(s->state);
      if (s->state == XR_SESSION_STATE_EXITING) exiting = true;
    } else if (ev.type == XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED) {
      ++profile_changed_events;
    }
  }
  return count;
}

XrResult XrClient::render_clear(TestSwapchain& sc, const std::array<float, 4>& rgba, float depth,
                                uint32_t layer) {
  uint32_t index = 0;
  TRY(xrAcquireSwapchainImage(sc.handle, nullptr, &index));
  XrSwapchainImageWaitInfo wi{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
  wi.timeout = XR_INFINITE_DURATION;
  TRY(xrWaitSwapchainImage(sc.handle, &wi));
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = vk_pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  vkAllocateCommandBuffers(vk_device, &ai, &cmd);
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(cmd, &bi);
  const VkImageLayout attach =
      sc.depth ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkImageAspectFlags aspect = sc.depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.oldLayout = attach;  // the runtime hands images over attachment-optimal (XR_KHR_vulkan_enable)
  b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = sc.images[index];
  b.subresourceRange = {aspect, 0, 1, layer, 1};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr,
                       0, nullptr, 1, &b);
  VkImageSubresourceRange range{aspect, 0, 1, layer, 1};
  if (sc.depth) {
    VkClearDepthStencilValue v{depth, 0};
    vkCmdClearDepthStencilImage(cmd, b.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &v, 1, &range);
  } else {
    VkClearColorValue v{};
    for (int i = 0; i < 4; ++i) v.float32[i] = rgba[i];
    vkCmdClearColorImage(cmd, b.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &v, 1, &range);
    if (submit_rect) TRY(paint_outside(cmd, b.image, sc.width, sc.height, *submit_rect, layer));
  }
  // Back to the attachment layout with the narrow scope a renderer would use, so the runtime's
  // own barriers must make these writes visible to its copies (sync validation checks that).
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask =
      sc.depth ? VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT
               : VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  b.newLayout = attach;
  vkCmdPipelineBarrier(
      cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
      sc.depth ? VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT
               : VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
      0, 0, nullptr, 0, nullptr, 1, &b);
  vkEndCommandBuffer(cmd);
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  // No host wait: like a real application, the GPU work stays in flight while the runtime's own
  // copies/presents are queued behind it, so synchronisation validation sees the real ordering.
  VkFence fence = VK_NULL_HANDLE;
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  vkCreateFence(vk_device, &fci, nullptr, &fence);
  vkQueueSubmit(vk_queue, 1, &si, fence);
  in_flight_.push_back({cmd, fence});
  retire(false);
  TRY(xrReleaseSwapchainImage(sc.handle, nullptr));
  return XR_SUCCESS;
}

XrResult XrClient::paint_outside(VkCommandBuffer cmd, VkImage image, uint32_t w, uint32_t h,
                                 const XrRect2Di& rect, uint32_t layer) {
  const VkDeviceSize bytes = VkDeviceSize(w) * h * 4;
  if (outside_bytes_ < bytes) {
    if (outside_buffer_) vkDestroyBuffer(vk_device, outside_buffer_, nullptr);
    if (outside_memory_) vkFreeMemory(vk_device, outside_memory_, nullptr);
    outside_buffer_ = VK_NULL_HANDLE;
    outside_memory_ = VK_NULL_HANDLE;
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = bytes;
    bci.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    VkMemoryRequirements req{};
    VkPhysicalDeviceMemoryProperties mp{};
    vkGetPhysicalDeviceMemoryProperties(vk_physical, &mp);
    if (vkCreateBuffer(vk_device, &bci, nullptr, &outside_buffer_) != VK_SUCCESS) {
      failure = "vkCreateBuffer (outside colour)";
      return XR_ERROR_RUNTIME_FAILURE;
    }
    vkGetBufferMemoryRequirements(vk_device, outside_buffer_, &req);
    const VkMemoryPropertyFlags want =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = UINT32_MAX;
    for (uint32_t t = 0; t < mp.memoryTypeCount && ai.memoryTypeIndex == UINT32_MAX; ++t)
      if ((req.memoryTypeBits & (1u << t)) && (mp.memoryTypes[t].propertyFlags & want) == want)
        ai.memoryTypeIndex = t;
    void* mapped = nullptr;
    if (ai.memoryTypeIndex == UINT32_MAX ||
        vkAllocateMemory(vk_device, &ai, nullptr, &outside_memory_) != VK_SUCCESS ||
        vkBindBufferMemory(vk_device, outside_buffer_, outside_memory_, 0) != VK_SUCCESS ||
        vkMapMemory(vk_device, outside_memory_, 0, VK_WHOLE_SIZE, 0, &mapped) != VK_SUCCESS) {
      failure = "host-visible memory for the outside colour";
      return XR_ERROR_RUNTIME_FAILURE;
    }
    auto* p = static_cast<uint8_t*>(mapped);
    for (VkDeviceSize i = 0; i < bytes; ++i) p[i] = outside_rgba8[i % 4];
    vkUnmapMemory(vk_device, outside_memory_);
    outside_bytes_ = bytes;
  }
  // The clear before and these copies both write the image: order them.
  VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  mb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  mb.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &mb, 0,
                       nullptr, 0, nullptr);
  // Four bands around the rect: above, below, left of and right of it.
  const int32_t x0 = rect.offset.x, y0 = rect.offset.y, x1 = x0 + rect.extent.width,
                y1 = y0 + rect.extent.height;
  const int32_t W = int32_t(w), H = int32_t(h);
  const int32_t bands[4][4] = {{0, 0, W, y0}, {0, y1, W, H}, {0, y0, x0, y1}, {x1, y0, W, y1}};
  std::vector<VkBufferImageCopy> regions;
  for (const auto& b : bands) {
    if (b[2] <= b[0] || b[3] <= b[1]) continue;
    VkBufferImageCopy r{};
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
    r.imageOffset = {b[0], b[1], 0};
    r.imageExtent = {uint32_t(b[2] - b[0]), uint32_t(b[3] - b[1]), 1};
    regions.push_back(r);  // tightly packed from offset 0: every texel of the buffer is the colour
  }
  if (!regions.empty())
    vkCmdCopyBufferToImage(cmd, outside_buffer_, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
  return XR_SUCCESS;
}

XrResult XrClient::request_exit_and_end() {
  TRY(xrRequestExitSession(session));
  poll_events();
  if (state != XR_SESSION_STATE_STOPPING) {
    failure = "xrRequestExitSession did not lead to STOPPING";
    return XR_ERROR_RUNTIME_FAILURE;
  }
  TRY(xrEndSession(session));
  poll_events();
  return XR_SUCCESS;
}

XrResult XrClient::locate_views(XrSpace space, XrTime time, std::array<XrView, 2>& views,
                                XrViewState* view_state) {
  XrViewLocateInfo li{XR_TYPE_VIEW_LOCATE_INFO};
  li.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  li.displayTime = time;
  li.space = space;
  XrViewState vs{XR_TYPE_VIEW_STATE};
  views = {{{XR_TYPE_VIEW}, {XR_TYPE_VIEW}}};
  uint32_t n = 0;
  TRY(xrLocateViews(session, &li, &vs, 2, &n, views.data()));
  if (view_state) *view_state = vs;
  return n == 2 ? XR_SUCCESS : XR_ERROR_RUNTIME_FAILURE;
}

XrResult XrClient::frame(const std::array<std::array<float, 4>, 2>& colours, XrFrameState* state_out,
                         std::array<XrView, 2>* views_out) {
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  TRY(xrWaitFrame(session, nullptr, &fs));
  TRY(xrBeginFrame(session, nullptr));
  std::array<XrView, 2> views;
  TRY(locate_views(local_space, fs.predictedDisplayTime, views));
  std::array<XrCompositionLayerProjectionView, 2> pv{
      {{XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}, {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}}};
  XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  const XrCompositionLayerBaseHeader* layers[] = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&layer)};
  XrFrameEndInfo ei{XR_TYPE_FRAME_END_INFO};
  ei.displayTime = fs.predictedDisplayTime;
  ei.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  if (fs.shouldRender) {
    for (int e = 0; e < 2; ++e) {
      TRY(render_clear(eyes[e], colours[e]));
      pv[e].pose = views[e].pose;
      pv[e].fov = views[e].fov;
      pv[e].subImage.swapchain = eyes[e].handle;
      pv[e].subImage.imageRect =
          submit_rect ? *submit_rect : XrRect2Di{{0, 0}, {int32_t(eyes[e].width), int32_t(eyes[e].height)}};
    }
    layer.space = local_space;
    layer.viewCount = 2;
    layer.views = pv.data();
    ei.layerCount = 1;
    ei.layers = layers;
  }
  TRY(xrEndFrame(session, &ei));
  if (state_out) *state_out = fs;
  if (views_out) *views_out = views;
  return XR_SUCCESS;
}

XrResult XrClient::run_until_focused(int max_frames) {
  poll_events();
  if (state != XR_SESSION_STATE_READY) {
    failure = "session did not become READY";
    return XR_ERROR_RUNTIME_FAILURE;
  }
  XrSessionBeginInfo bi{XR_TYPE_SESSION_BEGIN_INFO};
  bi.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  TRY(xrBeginSession(session, &bi));
  for (int i = 0; i < max_frames && state != XR_SESSION_STATE_FOCUSED; ++i) {
    TRY(frame({{{0, 0, 0, 1}, {0, 0, 0, 1}}}));
    poll_events();
  }
  if (state != XR_SESSION_STATE_FOCUSED) {
    failure = "session did not become FOCUSED";
    return XR_ERROR_RUNTIME_FAILURE;
  }
  return XR_SUCCESS;
}

namespace {
// Low-level libpng read (exact samples, no gamma handling); POD locals only because of longjmp.
bool read_png_raw(FILE* f, PngImage* out, const char** why) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    *why = "not a readable PNG";
    return false;
  }
  png_init_io(png, f);
  png_read_png(png, info, PNG_TRANSFORM_SWAP_ENDIAN | PNG_TRANSFORM_STRIP_ALPHA, nullptr);
  out->width = png_get_image_width(png, info);
  out->height = png_get_image_height(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  out->channels = png_get_channels(png, info);
  png_bytepp rows = png_get_rows(png, info);
  const size_t row_samples = size_t(out->width) * size_t(out->channels);
  if (out->bit_depth == 16) {
    out->data16.resize(row_samples * out->height);
    for (uint32_t y = 0; y < out->height; ++y)
      std::memcpy(out->data16.data() + y * row_samples, rows[y], row_samples * 2);
  } else {
    out->data8.resize(row_samples * out->height);
    for (uint32_t y = 0; y < out->height; ++y)
      std::memcpy(out->data8.data() + y * row_samples, rows[y], row_samples);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}
}  // namespace

bool read_png(const std::string& path, PngImage& out, std::string& error) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    error = path + ": cannot open";
    return false;
  }
  const char* why = "";
  bool ok = read_png_raw(f, &out, &why);
  std::fclose(f);
  if (!ok) error = path + ": " + why;
  return ok;
}

}  // namespace wifixr::test
