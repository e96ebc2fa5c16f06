/// @brief Checked Vulkan calls: a failing setup call throws VulkanError with its text and file:line.
///
/// Vulkan failures here are rare and unrecoverable for the current operation (device lost,
/// out of memory, missing feature); the caller at a module boundary turns them into a Result.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace wifixr::render {

/// A Vulkan call returned an error. `what()` is "vkCall(...) failed: VK_ERROR_X at file:line".
class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const std::string& message) : std::runtime_error(message), result_(result) {}
  [[nodiscard]] VkResult result() const { return result_; }

 private:
  VkResult result_;
};

/// Name of a VkResult ("VK_ERROR_DEVICE_LOST"), or its number when unknown.
std::string vk_result_name(VkResult result);

[[noreturn]] void throw_vk_error(VkResult result, const char* call, const char* file, int line);

}  // namespace wifixr::render

/// Evaluate a Vulkan call; on a negative VkResult throw VulkanError naming the call and location.
#define VK_CHECK(call)                                                                                       \
  do {                                                                                                       \
    VkResult vk_check_result_ = (call);                                                                      \
    if (vk_check_result_ < 0) ::wifixr::render::throw_vk_error(vk_check_result_, #call, __FILE__, __LINE__); \
  } while (0)
