/// @brief The Vulkan device every renderer uses: created standalone (headless) or adopted.
///
/// Two ways in:
///  - `create_standalone`: our own VkInstance + VkDevice, no surface or window; picks a device by
///    name substring (e.g. "llvmpipe") or the first that has a graphics queue. Owns everything.
///  - `adopt`: handles that someone else created (the OpenXR runtime's instance/device through
///    XR_KHR_vulkan_enable2). Observes them only: never destroys the instance or device.
/// Either way, the context owns a command pool on the chosen queue family for one-shot work.
///
/// Thread rules: one thread records and submits; the context is not internally synchronised.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/result.hpp"

namespace wifixr::render {

/// Messages reported by VK_LAYER_KHRONOS_validation through VK_EXT_debug_utils.
struct ValidationLog {
  std::uint32_t errors = 0;
  std::uint32_t warnings = 0;
  std::vector<std::string> messages;  ///< errors and warnings, first 64 kept
};

struct ContextOptions {
  /// Standalone: enable VK_LAYER_KHRONOS_validation and count what it reports (also on when the
  /// environment has WIFIXR_VALIDATION=1). Adopted: install a debug messenger that counts, which
  /// needs the instance to have been created with the layer and VK_EXT_debug_utils.
  bool validation = false;
  /// Prefer a physical device whose name contains this (empty: first suitable).
  std::string device_name_hint;
  /// Print validation messages to stderr as they arrive.
  bool print_validation = true;
};

/// The device features every wifixr renderer relies on (Vulkan 1.3 dynamic rendering and
/// synchronization2, 1.1 multiview, fragment stores and atomics), as a pNext chain for VkDeviceCreateInfo.
/// Whoever creates the device (us standalone, or an OpenXR runtime through XR_KHR_vulkan_enable2) must enable
/// them. Not copyable: the chain points into itself.
struct RendererDeviceFeatures {
  RendererDeviceFeatures();
  RendererDeviceFeatures(const RendererDeviceFeatures&) = delete;
  RendererDeviceFeatures& operator=(const RendererDeviceFeatures&) = delete;
  VkPhysicalDeviceVulkan13Features vulkan13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan11Features vulkan11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
};

/// Vulkan API version the renderer needs from instance and device.
inline constexpr std::uint32_t kRendererApiVersion = VK_API_VERSION_1_3;

/// Handles created elsewhere. None is destroyed by the context.
struct AdoptedDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;
  std::uint32_t queue_index = 0;
  /// Vulkan API version the device was created with (VK_MAKE_API_VERSION).
  std::uint32_t api_version = VK_API_VERSION_1_1;
};

class VulkanContext {
 public:
  static Result<std::unique_ptr<VulkanContext>> create_standalone(const ContextOptions& options);
  static Result<std::unique_ptr<VulkanContext>> adopt(const AdoptedDevice& handles,
                                                      const ContextOptions& options);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  [[nodiscard]] VkInstance instance() const { return instance_; }
  [[nodiscard]] VkPhysicalDevice physical_device() const { return physical_; }
  [[nodiscard]] VkDevice device() const { return device_; }
  [[nodiscard]] VkQueue queue() const { return queue_; }
  [[nodiscard]] std::uint32_t queue_family() const { return queue_family_; }
  [[nodiscard]] const VkPhysicalDeviceProperties& properties() const { return properties_; }
  [[nodiscard]] bool owns_device() const { return owns_device_; }

  /// Memory type index with all `flags` among `type_bits`; throws VulkanError when none.
  [[nodiscard]] std::uint32_t find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const;

  /// Records `record` into a fresh command buffer, submits it and waits for completion.
  /// For uploads and readbacks outside the frame loop.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

  [[nodiscard]] VkCommandPool command_pool() const { return pool_; }
  [[nodiscard]] const ValidationLog& validation() const { return *log_; }
  void wait_idle() const;

 private:
  VulkanContext() = default;
  void init_common(const ContextOptions& options);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  bool owns_device_ = false;
  std::unique_ptr<ValidationLog> log_ = std::make_unique<ValidationLog>();
  bool print_validation_ = true;

  friend VkBool32 validation_callback(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                      const VkDebugUtilsMessengerCallbackDataEXT*, void*);
};

/// False on drivers known to mis-render multiview passes: Mesa's lavapipe (22.3, Debian 12)
/// draws a whole draw call of view 1 into layer 0 as soon as one of its primitives must be
/// clipped, so any geometry crossing a screen edge or the near plane is lost in the right eye
/// (docs/STEREO.md). The walkthrough's automatic stereo path renders per view there.
bool multiview_reliable(const VulkanContext& ctx);

}  // namespace wifixr::render
