// @brief The OpenXR instance and system the walkthrough runs on, and what the runtime offers.
#pragma once

#include <string>
#include <vector>

#include "common/result.hpp"
#include "xr_handles.hpp"
#include "xr_includes.hpp"

namespace wifixr::app {

/// The instance (owned), its HMD system and the runtime's answers the rest of the program needs.
struct XrRuntime {
  InstanceOwner instance;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  std::string name;             ///< XrInstanceProperties::runtimeName
  bool vulkan_enable2 = false;  ///< XR_KHR_vulkan_enable2 is on; false: XR_KHR_vulkan_enable
  bool depth_layer = false;     ///< XR_KHR_composition_layer_depth is on
  /// PRIMARY_STEREO's views: recommended image sizes in pixels, one entry per eye.
  std::vector<XrViewConfigurationView> views;
};

/// Creates the instance with XR_KHR_vulkan_enable2 (else XR_KHR_vulkan_enable) and, when
/// offered, XR_KHR_composition_layer_depth; finds the HMD system and its stereo views. Errors:
/// no runtime (with how to get one), no Vulkan extension. `print_progress` prints one line.
Result<XrRuntime> create_xr_runtime(bool print_progress);

}  // namespace wifixr::app
