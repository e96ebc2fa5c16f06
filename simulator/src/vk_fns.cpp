// @brief Loading the Vulkan function table through the application's vkGetInstanceProcAddr.
#include "vk_fns.hpp"

#include <cstdint>

namespace wifixr::sim {

bool VkFns::load(PFN_vkGetInstanceProcAddr gipa, VkInstance inst, VkPhysicalDevice phys, VkDevice dev) {
  get_instance_proc_addr = gipa;
  instance = inst;
  physical_device = phys;
  device = dev;
  bool ok = gipa != nullptr;
#define WIFIXR_VK_LOAD_I(name)                                           \
  name = ok ? reinterpret_cast<PFN_##name>(gipa(inst, #name)) : nullptr; \
  ok = ok && name != nullptr;
  WIFIXR_VK_INSTANCE_FNS(WIFIXR_VK_LOAD_I)
  if (!ok || dev == VK_NULL_HANDLE) return ok;
#define WIFIXR_VK_LOAD_D(name)                                                         \
  name = ok ? reinterpret_cast<PFN_##name>(vkGetDeviceProcAddr(dev, #name)) : nullptr; \
  ok = ok && name != nullptr;
  WIFIXR_VK_DEVICE_FNS(WIFIXR_VK_LOAD_D)
  return ok;
}

bool VkFns::load_window() {
  PFN_vkGetInstanceProcAddr gipa = get_instance_proc_addr;
  VkInstance inst = instance;
  VkDevice dev = device;
  (void)dev;
  bool ok = gipa != nullptr;
  WIFIXR_VK_SURFACE_FNS(WIFIXR_VK_LOAD_I)
  if (!ok) return false;
  WIFIXR_VK_SWAPCHAIN_FNS(WIFIXR_VK_LOAD_D)
  return ok;
#undef WIFIXR_VK_LOAD_I
#undef WIFIXR_VK_LOAD_D
}

uint32_t find_memory_type(const VkFns& vk, uint32_t type_bits, VkMemoryPropertyFlags props) {
  VkPhysicalDeviceMemoryProperties mp{};
  vk.vkGetPhysicalDeviceMemoryProperties(vk.physical_device, &mp);
  for (uint32_t i = 0; i < mp.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & props) == props) return i;
  }
  return UINT32_MAX;
}

}  // namespace wifixr::sim
