// @brief The graphics binding: the Vulkan instance and device the OpenXR runtime asks for, made
// through XR_KHR_vulkan_enable2 (the runtime creates them) or XR_KHR_vulkan_enable (we create
// them with the extensions it lists), adopted by the renderer's VulkanContext.
#pragma once

#include <memory>

#include "common/result.hpp"
#include "render/vk_context.hpp"
#include "xr_instance.hpp"

namespace wifixr::app {

/// The raw instance, physical device, device and queue family made for the runtime; owned (and
/// destroyed, device first) by XrVulkan. Defined in xr_vulkan.cpp: the renderer sees them only
/// through `context`, the session through session_binding().
struct VulkanHandles;

/// The handles and the context adopted over them; the context goes first on destruction.
struct XrVulkan {
  XrVulkan();
  ~XrVulkan();
  XrVulkan(XrVulkan&&) noexcept;
  XrVulkan& operator=(XrVulkan&&) noexcept;

  std::unique_ptr<VulkanHandles> handles;
  std::unique_ptr<render::VulkanContext> context;

  /// What xrCreateSession's `next` chain takes (the enable2 struct; enable v1's has its layout).
  [[nodiscard]] XrGraphicsBindingVulkan2KHR session_binding() const;
};

/// Makes Vulkan 1.3 through the runtime. `validation`: VK_LAYER_KHRONOS_validation and
/// VK_EXT_debug_utils in the instance, errors counted by the context (an Error when the layer is
/// missing). Errors: the runtime needs a newer Vulkan, no graphics queue, a failed create.
Result<XrVulkan> create_vulkan_through_runtime(const XrRuntime& runtime, bool validation,
                                               bool print_progress);

/// The Error of a failed Vulkan call: where "vulkan", reason "CALL failed: VK_ERROR_X at FILE:LINE"
/// (the text render::VulkanError carries).
Error vk_call_error(VkResult result, const char* call, const char* file, int line);

}  // namespace wifixr::app

/// Evaluate a Vulkan call inside a function that returns Result<T> or Status; on a negative
/// VkResult return its vk_call_error.
#define XR_VK_TRY(call)                                                                                   \
  do {                                                                                                    \
    const VkResult xr_vk_result_ = (call);                                                                \
    if (xr_vk_result_ < 0) return ::wifixr::app::vk_call_error(xr_vk_result_, #call, __FILE__, __LINE__); \
  } while (0)
