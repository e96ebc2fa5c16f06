// @brief VulkanContext: standalone instance/device creation, adoption, validation messenger.
#include "render/vk_context.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "render/vk_check.hpp"
#include "render/vk_layers.hpp"

namespace wifixr::render {

VkBool32 validation_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* ctx = static_cast<VulkanContext*>(user);
  const bool is_error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  if (is_error) {
    ++ctx->log_->errors;
  } else {
    ++ctx->log_->warnings;
  }
  const std::string text = std::string(is_error ? "validation error: " : "validation warning: ") +
                           (data && data->pMessage ? data->pMessage : "(no message)");
  if (ctx->log_->messages.size() < 64) ctx->log_->messages.push_back(text);
  if (ctx->print_validation_) std::fprintf(stderr, "%s\n", text.c_str());
  return VK_FALSE;
}

namespace {

bool has_instance_extension(const char* name) {
  std::uint32_t count = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> exts(count);
  vkEnumerateInstanceExtensionProperties(nullptr, &count, exts.data());
  for (auto& e : exts)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

int graphics_queue_family(VkPhysicalDevice pd) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &count, families.data());
  for (std::uint32_t i = 0; i < count; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return static_cast<int>(i);
  return -1;
}

constexpr VkDebugUtilsMessageSeverityFlagsEXT kSeverities =
    VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
constexpr VkDebugUtilsMessageTypeFlagsEXT kTypes = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                                   VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                                   VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;

}  // namespace

RendererDeviceFeatures::RendererDeviceFeatures() {
  features2.features.fragmentStoresAndAtomics = VK_TRUE;  // the half-resolution volume's marked-pixel list
  vulkan13.dynamicRendering = VK_TRUE;
  vulkan13.synchronization2 = VK_TRUE;
  vulkan11.multiview = VK_TRUE;
  vulkan11.pNext = &vulkan13;
  features2.pNext = &vulkan11;
}

Result<std::unique_ptr<VulkanContext>> VulkanContext::create_standalone(const ContextOptions& in_options) {
  ContextOptions options = in_options;
  if (const char* env = std::getenv("WIFIXR_VALIDATION"); env && std::strcmp(env, "1") == 0)
    options.validation = true;
  std::unique_ptr<VulkanContext> ctx(new VulkanContext());
  ctx->owns_device_ = true;
  ctx->print_validation_ = options.print_validation;

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (options.validation) {
    if (!instance_layer_available("VK_LAYER_KHRONOS_validation"))
      return fail("vulkan",
                  "validation requested but VK_LAYER_KHRONOS_validation is not installed "
                  "(Debian package vulkan-validationlayers)");
    layers.push_back("VK_LAYER_KHRONOS_validation");
  }
  const bool debug_utils = has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (debug_utils && options.validation) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "wifixr";
  app.pEngineName = "wifixr";
  app.apiVersion = kRendererApiVersion;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity = kSeverities;
  messenger_info.messageType = kTypes;
  messenger_info.pfnUserCallback = validation_callback;
  messenger_info.pUserData = ctx.get();

  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  if (options.validation && debug_utils) ici.pNext = &messenger_info;  // also covers create/destroy
  if (VkResult r = vkCreateInstance(&ici, nullptr, &ctx->instance_); r != VK_SUCCESS)
    return fail("vulkan", "vkCreateInstance failed: " + vk_result_name(r) +
                              " (is a Vulkan driver installed? "
                              "Debian package mesa-vulkan-drivers provides lavapipe)");
  if (options.validation && debug_utils) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx->instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create) VK_CHECK(create(ctx->instance_, &messenger_info, nullptr, &ctx->messenger_));
  }

  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(ctx->instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(ctx->instance_, &count, devices.data());
  VkPhysicalDevice chosen = VK_NULL_HANDLE;
  for (int pass = 0; pass < 2 && chosen == VK_NULL_HANDLE; ++pass) {
    for (VkPhysicalDevice pd : devices) {
      VkPhysicalDeviceProperties props;
      vkGetPhysicalDeviceProperties(pd, &props);
      if (props.apiVersion < kRendererApiVersion || graphics_queue_family(pd) < 0) continue;
      const bool name_ok = options.device_name_hint.empty() ||
                           std::strstr(props.deviceName, options.device_name_hint.c_str()) != nullptr;
      if (pass == 0 && !name_ok) continue;
      chosen = pd;
      break;
    }
  }
  if (chosen == VK_NULL_HANDLE) return fail("vulkan", "no Vulkan 1.3 device with a graphics queue was found");
  ctx->physical_ = chosen;
  ctx->queue_family_ = static_cast<std::uint32_t>(graphics_queue_family(chosen));

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = ctx->queue_family_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  RendererDeviceFeatures features;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.pNext = &features.features2;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  if (VkResult r = vkCreateDevice(chosen, &dci, nullptr, &ctx->device_); r != VK_SUCCESS)
    return fail("vulkan", "vkCreateDevice failed: " + vk_result_name(r));
  vkGetDeviceQueue(ctx->device_, ctx->queue_family_, 0, &ctx->queue_);
  ctx->init_common(options);
  return ctx;
}

Result<std::unique_ptr<VulkanContext>> VulkanContext::adopt(const AdoptedDevice& handles,
                                                            const ContextOptions& options) {
  if (!handles.instance || !handles.physical_device || !handles.device)
    return fail("vulkan", "adopt: instance, physical device and device must all be given");
  std::unique_ptr<VulkanContext> ctx(new VulkanContext());
  ctx->owns_device_ = false;
  ctx->print_validation_ = options.print_validation;
  ctx->instance_ = handles.instance;
  ctx->physical_ = handles.physical_device;
  ctx->device_ = handles.device;
  ctx->queue_family_ = handles.queue_family;
  vkGetDeviceQueue(ctx->device_, handles.queue_family, handles.queue_index, &ctx->queue_);
  if (!ctx->queue_) return fail("vulkan", "adopt: the device has no queue at the given family/index");
  if (options.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx->instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!create)
      return fail("vulkan", "adopt: validation requested but the instance lacks VK_EXT_debug_utils");
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = kSeverities;
    info.messageType = kTypes;
    info.pfnUserCallback = validation_callback;
    info.pUserData = ctx.get();
    VK_CHECK(create(ctx->instance_, &info, nullptr, &ctx->messenger_));
  }
  ctx->init_common(options);
  return ctx;
}

void VulkanContext::init_common(const ContextOptions&) {
  vkGetPhysicalDeviceProperties(physical_, &properties_);
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = queue_family_;
  VK_CHECK(vkCreateCommandPool(device_, &pci, nullptr, &pool_));
}

VulkanContext::~VulkanContext() {
  if (device_) vkDeviceWaitIdle(device_);
  if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
  if (owns_device_ && device_) vkDestroyDevice(device_, nullptr);
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (owns_device_ && instance_) vkDestroyInstance(instance_, nullptr);
}

std::uint32_t VulkanContext::find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags) return i;
  throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "no Vulkan memory type with the requested properties");
}

void VulkanContext::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &ai, &cmd));
  VkFence fence = VK_NULL_HANDLE;
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  try {
    VK_CHECK(vkCreateFence(device_, &fci, nullptr, &fence));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
    record(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    VK_CHECK(vkQueueSubmit(queue_, 1, &si, fence));
    VK_CHECK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX));
  } catch (...) {
    if (fence) vkDestroyFence(device_, fence, nullptr);
    vkFreeCommandBuffers(device_, pool_, 1, &cmd);
    throw;
  }
  vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, pool_, 1, &cmd);
}

void VulkanContext::wait_idle() const {
  VK_CHECK(vkDeviceWaitIdle(device_));
}

bool instance_layer_available(const char* name) {
  std::uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

bool multiview_reliable(const VulkanContext& ctx) {
  VkPhysicalDeviceVulkan12Properties v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &v12;
  vkGetPhysicalDeviceProperties2(ctx.physical_device(), &props);
  return v12.driverID != VK_DRIVER_ID_MESA_LLVMPIPE;
}

}  // namespace wifixr::render
