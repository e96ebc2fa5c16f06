// @brief VkResult names and the VK_CHECK failure path.
#include "render/vk_check.hpp"

namespace wifixr::render {

std::string vk_result_name(VkResult result) {
  switch (result) {
#define WIFIXR_VK_RESULT(name) \
  case name:                   \
    return #name;
    WIFIXR_VK_RESULT(VK_SUCCESS)
    WIFIXR_VK_RESULT(VK_NOT_READY)
    WIFIXR_VK_RESULT(VK_TIMEOUT)
    WIFIXR_VK_RESULT(VK_INCOMPLETE)
    WIFIXR_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    WIFIXR_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    WIFIXR_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    WIFIXR_VK_RESULT(VK_ERROR_DEVICE_LOST)
    WIFIXR_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    WIFIXR_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    WIFIXR_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    WIFIXR_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    WIFIXR_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    WIFIXR_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    WIFIXR_VK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    WIFIXR_VK_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
    WIFIXR_VK_RESULT(VK_ERROR_SURFACE_LOST_KHR)
#undef WIFIXR_VK_RESULT
    default:
      return "VkResult(" + std::to_string(static_cast<int>(result)) + ")";
  }
}

void throw_vk_error(VkResult result, const char* call, const char* file, int line) {
  throw VulkanError(result, std::string(call) + " failed: " + vk_result_name(result) + " at " + file + ":" +
                                std::to_string(line));
}

}  // namespace wifixr::render
