// @brief create_vulkan_through_runtime: XR_KHR_vulkan_enable2 and XR_KHR_vulkan_enable paths.
#include "xr_vulkan.hpp"

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "render/vk_check.hpp"
#include "render/vk_layers.hpp"
#include "xr_check.hpp"

namespace wifixr::app {

struct VulkanHandles {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;  // the first graphics family; queue 0 is the one used
  VulkanHandles() = default;
  VulkanHandles(const VulkanHandles&) = delete;
  VulkanHandles& operator=(const VulkanHandles&) = delete;
  ~VulkanHandles() {
    if (device) vkDestroyDevice(device, nullptr);
    if (instance) vkDestroyInstance(instance, nullptr);
  }
};

namespace {

/// An instance function to load: its name and where its pointer goes.
struct XrFunctionSlot {
  const char* name;
  PFN_xrVoidFunction* slot;
};

template <typename Fn>
XrFunctionSlot xr_function(const char* name, Fn& out) {
  return {name, reinterpret_cast<PFN_xrVoidFunction*>(&out)};
}

Status load_xr_functions(XrInstance instance, std::initializer_list<XrFunctionSlot> functions) {
  for (const XrFunctionSlot& f : functions) XR_TRY(xrGetInstanceProcAddr(instance, f.name, f.slot));
  return Ok{};
}

Status check_api_version(XrVersion min_supported) {
  const auto major = XR_VERSION_MAJOR(min_supported), minor = XR_VERSION_MINOR(min_supported);
  if (major > 1 || (major == 1 && minor > 3))
    return xr_fail("the runtime needs Vulkan " + std::to_string(major) + "." + std::to_string(minor) +
                   "; wifixr renders with Vulkan 1.3");
  return Ok{};
}

// Both extensions' requirement structs share one layout; only their type tag differs.
template <typename GetRequirements>
Status check_requirements(const XrRuntime& rt, GetRequirements get, XrStructureType type) {
  XrGraphicsRequirementsVulkanKHR reqs{type};
  XR_TRY(get(rt.instance.get(), rt.system, &reqs));
  return check_api_version(reqs.minApiVersionSupported);
}

Result<std::uint32_t> graphics_queue_family(VkPhysicalDevice physical) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  for (std::uint32_t i = 0; i < count; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return i;
  return xr_fail("the runtime's Vulkan device has no graphics queue");
}

/// The create infos both paths fill in; pointers into this object, so it does not move.
struct VulkanCreateInfos {
  std::vector<const char*> layers;
  std::vector<const char*> instance_extensions;
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  VkInstanceCreateInfo instance{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  render::RendererDeviceFeatures features;
  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  VkDeviceCreateInfo device{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};

  explicit VulkanCreateInfos(bool validation) {
    if (validation) {
      layers.push_back("VK_LAYER_KHRONOS_validation");
      instance_extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    app.pApplicationName = "wifixr";
    app.apiVersion = render::kRendererApiVersion;
    instance.pApplicationInfo = &app;
    instance.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    instance.ppEnabledLayerNames = layers.data();
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    device.pNext = &features.features2;
    device.queueCreateInfoCount = 1;
    device.pQueueCreateInfos = &queue;
  }
  VulkanCreateInfos(const VulkanCreateInfos&) = delete;
  VulkanCreateInfos& operator=(const VulkanCreateInfos&) = delete;

  void use_instance_extensions() {
    instance.enabledExtensionCount = static_cast<std::uint32_t>(instance_extensions.size());
    instance.ppEnabledExtensionNames = instance_extensions.data();
  }
};

// The instance functions of both extensions' paths; each path loads its four.
struct RuntimeVulkanFunctions {
  PFN_xrGetVulkanGraphicsRequirements2KHR requirements2 = nullptr;  // XR_KHR_vulkan_enable2
  PFN_xrCreateVulkanInstanceKHR create_instance = nullptr;
  PFN_xrGetVulkanGraphicsDevice2KHR graphics_device2 = nullptr;
  PFN_xrCreateVulkanDeviceKHR create_device = nullptr;
  PFN_xrGetVulkanGraphicsRequirementsKHR requirements = nullptr;  // XR_KHR_vulkan_enable
  PFN_xrGetVulkanInstanceExtensionsKHR instance_extensions = nullptr;
  PFN_xrGetVulkanDeviceExtensionsKHR device_extensions = nullptr;
  PFN_xrGetVulkanGraphicsDeviceKHR graphics_device = nullptr;
};

Result<RuntimeVulkanFunctions> load_runtime_vulkan_functions(const XrRuntime& rt) {
  RuntimeVulkanFunctions fn;
  const XrInstance xr = rt.instance.get();
  if (rt.vulkan_enable2)
    WIFIXR_TRY(load_xr_functions(xr, {xr_function("xrGetVulkanGraphicsRequirements2KHR", fn.requirements2),
                                      xr_function("xrCreateVulkanInstanceKHR", fn.create_instance),
                                      xr_function("xrGetVulkanGraphicsDevice2KHR", fn.graphics_device2),
                                      xr_function("xrCreateVulkanDeviceKHR", fn.create_device)}));
  else
    WIFIXR_TRY(load_xr_functions(xr, {xr_function("xrGetVulkanGraphicsRequirementsKHR", fn.requirements),
                                      xr_function("xrGetVulkanInstanceExtensionsKHR", fn.instance_extensions),
                                      xr_function("xrGetVulkanDeviceExtensionsKHR", fn.device_extensions),
                                      xr_function("xrGetVulkanGraphicsDeviceKHR", fn.graphics_device)}));
  return fn;
}

// XR_KHR_vulkan_enable2: the runtime creates the instance and device from our create infos.
Status create_with_enable2(const XrRuntime& rt, const RuntimeVulkanFunctions& fn, VulkanCreateInfos& info,
                           VulkanHandles& vk) {
  const XrInstance xr = rt.instance.get();
  WIFIXR_TRY(check_requirements(rt, fn.requirements2, XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR));
  info.use_instance_extensions();
  XrVulkanInstanceCreateInfoKHR xci{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
  xci.systemId = rt.system;
  xci.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
  xci.vulkanCreateInfo = &info.instance;
  VkResult vr = VK_SUCCESS;
  XR_TRY(fn.create_instance(xr, &xci, &vk.instance, &vr));
  if (vr != VK_SUCCESS) return xr_fail("vkCreateInstance through the runtime: " + render::vk_result_name(vr));
  XrVulkanGraphicsDeviceGetInfoKHR gi{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
  gi.systemId = rt.system;
  gi.vulkanInstance = vk.instance;
  XR_TRY(fn.graphics_device2(xr, &gi, &vk.physical));
  auto family = graphics_queue_family(vk.physical);
  WIFIXR_TRY(family);
  vk.queue_family = info.queue.queueFamilyIndex = *family;
  XrVulkanDeviceCreateInfoKHR xdi{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
  xdi.systemId = rt.system;
  xdi.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
  xdi.vulkanPhysicalDevice = vk.physical;
  xdi.vulkanCreateInfo = &info.device;
  XR_TRY(fn.create_device(xr, &xdi, &vk.device, &vr));
  if (vr != VK_SUCCESS) return xr_fail("vkCreateDevice through the runtime: " + render::vk_result_name(vr));
  return Ok{};
}

// XR_KHR_vulkan_enable lists extensions as one space-separated string.
using GetExtensionsFn = PFN_xrGetVulkanInstanceExtensionsKHR;  // the device variant has this type too
Result<std::vector<std::string>> runtime_extension_list(const XrRuntime& rt, GetExtensionsFn get) {
  std::uint32_t len = 0;
  XR_TRY(get(rt.instance.get(), rt.system, 0, &len, nullptr));
  std::string text(len, '\0');
  XR_TRY(get(rt.instance.get(), rt.system, len, &len, text.data()));
  std::vector<std::string> words;
  std::istringstream in(text.c_str());
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

// XR_KHR_vulkan_enable: we create the instance and device with the extensions the runtime names.
Status create_with_enable1(const XrRuntime& rt, const RuntimeVulkanFunctions& fn, VulkanCreateInfos& info,
                           VulkanHandles& vk) {
  const XrInstance xr = rt.instance.get();
  WIFIXR_TRY(check_requirements(rt, fn.requirements, XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR));
  auto instance_exts = runtime_extension_list(rt, fn.instance_extensions);
  WIFIXR_TRY(instance_exts);
  for (auto& e : *instance_exts) info.instance_extensions.push_back(e.c_str());
  info.use_instance_extensions();
  XR_VK_TRY(vkCreateInstance(&info.instance, nullptr, &vk.instance));
  XR_TRY(fn.graphics_device(xr, rt.system, vk.instance, &vk.physical));
  auto device_exts = runtime_extension_list(rt, fn.device_extensions);
  WIFIXR_TRY(device_exts);
  std::vector<const char*> device_names;
  for (auto& e : *device_exts) device_names.push_back(e.c_str());
  info.device.enabledExtensionCount = static_cast<std::uint32_t>(device_names.size());
  info.device.ppEnabledExtensionNames = device_names.data();
  auto family = graphics_queue_family(vk.physical);
  WIFIXR_TRY(family);
  vk.queue_family = info.queue.queueFamilyIndex = *family;
  XR_VK_TRY(vkCreateDevice(vk.physical, &info.device, nullptr, &vk.device));
  return Ok{};
}

}  // namespace

Error vk_call_error(VkResult result, const char* call, const char* file, int line) {
  return fail("vulkan", std::string(call) + " failed: " + render::vk_result_name(result) + " at " + file +
                            ":" + std::to_string(line));
}

XrVulkan::XrVulkan() = default;
XrVulkan::~XrVulkan() = default;
XrVulkan::XrVulkan(XrVulkan&&) noexcept = default;
XrVulkan& XrVulkan::operator=(XrVulkan&&) noexcept = default;

XrGraphicsBindingVulkan2KHR XrVulkan::session_binding() const {
  XrGraphicsBindingVulkan2KHR binding{XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR};
  binding.instance = handles->instance;
  binding.physicalDevice = handles->physical;
  binding.device = handles->device;
  binding.queueFamilyIndex = handles->queue_family;
  binding.queueIndex = 0;
  return binding;
}

Result<XrVulkan> create_vulkan_through_runtime(const XrRuntime& runtime, bool validation,
                                               bool print_progress) {
  if (validation && !render::instance_layer_available("VK_LAYER_KHRONOS_validation"))
    return xr_fail("Vulkan validation requested but VK_LAYER_KHRONOS_validation is not installed");
  XrVulkan vulkan;
  vulkan.handles = std::make_unique<VulkanHandles>();
  VulkanHandles& vk = *vulkan.handles;
  VulkanCreateInfos info(validation);
  auto fn = load_runtime_vulkan_functions(runtime);
  WIFIXR_TRY(fn);
  WIFIXR_TRY(runtime.vulkan_enable2 ? create_with_enable2(runtime, *fn, info, vk)
                                    : create_with_enable1(runtime, *fn, info, vk));
  render::ContextOptions co;
  co.validation = validation;
  auto adopted = render::VulkanContext::adopt(
      {vk.instance, vk.physical, vk.device, vk.queue_family, 0, render::kRendererApiVersion}, co);
  if (!adopted.ok()) return xr_fail(adopted.error().message());
  vulkan.context = std::move(adopted).value();
  if (print_progress) std::cout << "Vulkan device: " << vulkan.context->properties().deviceName << "\n";
  return vulkan;
}

}  // namespace wifixr::app
