/// @brief What the Vulkan loader offers before any instance exists.
#pragma once

namespace wifixr::render {

/// True when the Vulkan loader offers the instance layer `name` (e.g. "VK_LAYER_KHRONOS_validation").
bool instance_layer_available(const char* name);

}  // namespace wifixr::render
