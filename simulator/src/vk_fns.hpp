/// @brief Vulkan entry points the runtime calls on the application's instance and device.
///
/// Loaded through the application's vkGetInstanceProcAddr (XR_KHR_vulkan_enable2) or the
/// system loader's (XR_KHR_vulkan_enable), so the runtime's calls pass through the same layers
/// (validation included) as the application's.
#pragma once

// clang-format off
#define VK_USE_PLATFORM_XLIB_KHR
#include <X11/Xlib.h>
#include <vulkan/vulkan.h>
// Xlib defines these as macros; they collide with C++ names used later.
#undef None
#undef Bool
#undef Status
#undef Success
#undef True
#undef False
#undef Always
// clang-format on

namespace wifixr::sim {

#define WIFIXR_VK_INSTANCE_FNS(X)             \
  X(vkEnumeratePhysicalDevices)               \
  X(vkGetPhysicalDeviceProperties)            \
  X(vkGetPhysicalDeviceMemoryProperties)      \
  X(vkGetPhysicalDeviceFormatProperties)      \
  X(vkGetPhysicalDeviceQueueFamilyProperties) \
  X(vkGetPhysicalDeviceImageFormatProperties) \
  X(vkGetDeviceProcAddr)

#define WIFIXR_VK_SURFACE_FNS(X)               \
  X(vkCreateXlibSurfaceKHR)                    \
  X(vkDestroySurfaceKHR)                       \
  X(vkGetPhysicalDeviceSurfaceSupportKHR)      \
  X(vkGetPhysicalDeviceSurfaceCapabilitiesKHR) \
  X(vkGetPhysicalDeviceSurfaceFormatsKHR)      \
  X(vkGetPhysicalDeviceSurfacePresentModesKHR)

#define WIFIXR_VK_DEVICE_FNS(X)     \
  X(vkGetDeviceQueue)               \
  X(vkCreateImage)                  \
  X(vkDestroyImage)                 \
  X(vkGetImageMemoryRequirements)   \
  X(vkBindImageMemory)              \
  X(vkCreateBuffer)                 \
  X(vkDestroyBuffer)                \
  X(vkGetBufferMemoryRequirements)  \
  X(vkBindBufferMemory)             \
  X(vkAllocateMemory)               \
  X(vkFreeMemory)                   \
  X(vkMapMemory)                    \
  X(vkUnmapMemory)                  \
  X(vkInvalidateMappedMemoryRanges) \
  X(vkCreateCommandPool)            \
  X(vkDestroyCommandPool)           \
  X(vkAllocateCommandBuffers)       \
  X(vkFreeCommandBuffers)           \
  X(vkBeginCommandBuffer)           \
  X(vkEndCommandBuffer)             \
  X(vkResetCommandBuffer)           \
  X(vkCmdPipelineBarrier)           \
  X(vkCmdCopyImageToBuffer)         \
  X(vkCmdBlitImage)                 \
  X(vkCmdClearColorImage)           \
  X(vkQueueSubmit)                  \
  X(vkQueueWaitIdle)                \
  X(vkCreateFence)                  \
  X(vkDestroyFence)                 \
  X(vkWaitForFences)                \
  X(vkResetFences)                  \
  X(vkGetFenceStatus)               \
  X(vkCreateSemaphore)              \
  X(vkDestroySemaphore)

#define WIFIXR_VK_SWAPCHAIN_FNS(X) \
  X(vkCreateSwapchainKHR)          \
  X(vkDestroySwapchainKHR)         \
  X(vkGetSwapchainImagesKHR)       \
  X(vkAcquireNextImageKHR)         \
  X(vkQueuePresentKHR)

#define WIFIXR_VK_DECLARE(name) PFN_##name name = nullptr;

/// Function table for one (instance, device) pair. Observes the handles; owns nothing.
struct VkFns {
  PFN_vkGetInstanceProcAddr get_instance_proc_addr = nullptr;
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  WIFIXR_VK_INSTANCE_FNS(WIFIXR_VK_DECLARE)
  WIFIXR_VK_SURFACE_FNS(WIFIXR_VK_DECLARE)
  WIFIXR_VK_DEVICE_FNS(WIFIXR_VK_DECLARE)
  WIFIXR_VK_SWAPCHAIN_FNS(WIFIXR_VK_DECLARE)

  /// Loads instance and device functions; false when a required one is missing.
  bool load(PFN_vkGetInstanceProcAddr gipa, VkInstance inst, VkPhysicalDevice phys, VkDevice dev);
  /// Loads the surface and swapchain functions (window mode); false when any is missing.
  bool load_window();
};

/// Memory type index with all `props` among `type_bits`, or UINT32_MAX.
uint32_t find_memory_type(const VkFns& vk, uint32_t type_bits, VkMemoryPropertyFlags props);

}  // namespace wifixr::sim
