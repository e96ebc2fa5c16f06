/// @brief The list of OpenXR functions the runtime implements, and their declarations.
///
/// Each X(name) is defined in namespace wifixr::sim with the exact signature of PFN_name; the
/// proc-address table (entry.cpp) hands them to the loader. Extension functions are only found
/// when their extension was enabled at xrCreateInstance.
#pragma once

#include <type_traits>

#include "runtime.hpp"

// clang-format off
#define SIM_CORE_FUNCTIONS(X)               \
  X(xrGetInstanceProcAddr)                  \
  X(xrEnumerateApiLayerProperties)          \
  X(xrEnumerateInstanceExtensionProperties) \
  X(xrCreateInstance)                       \
  X(xrDestroyInstance)                      \
  X(xrGetInstanceProperties)                \
  X(xrPollEvent)                            \
  X(xrResultToString)                       \
  X(xrStructureTypeToString)                \
  X(xrGetSystem)                            \
  X(xrGetSystemProperties)                  \
  X(xrEnumerateEnvironmentBlendModes)       \
  X(xrCreateSession)                        \
  X(xrDestroySession)                       \
  X(xrEnumerateReferenceSpaces)             \
  X(xrCreateReferenceSpace)                 \
  X(xrGetReferenceSpaceBoundsRect)          \
  X(xrCreateActionSpace)                    \
  X(xrLocateSpace)                          \
  X(xrDestroySpace)                         \
  X(xrEnumerateViewConfigurations)          \
  X(xrGetViewConfigurationProperties)       \
  X(xrEnumerateViewConfigurationViews)      \
  X(xrEnumerateSwapchainFormats)            \
  X(xrCreateSwapchain)                      \
  X(xrDestroySwapchain)                     \
  X(xrEnumerateSwapchainImages)             \
  X(xrAcquireSwapchainImage)                \
  X(xrWaitSwapchainImage)                   \
  X(xrReleaseSwapchainImage)                \
  X(xrBeginSession)                         \
  X(xrEndSession)                           \
  X(xrRequestExitSession)                   \
  X(xrWaitFrame)                            \
  X(xrBeginFrame)                           \
  X(xrEndFrame)                             \
  X(xrLocateViews)                          \
  X(xrStringToPath)                         \
  X(xrPathToString)                         \
  X(xrCreateActionSet)                      \
  X(xrDestroyActionSet)                     \
  X(xrCreateAction)                         \
  X(xrDestroyAction)                        \
  X(xrSuggestInteractionProfileBindings)    \
  X(xrAttachSessionActionSets)              \
  X(xrGetCurrentInteractionProfile)         \
  X(xrGetActionStateBoolean)                \
  X(xrGetActionStateFloat)                  \
  X(xrGetActionStateVector2f)               \
  X(xrGetActionStatePose)                   \
  X(xrSyncActions)                          \
  X(xrEnumerateBoundSourcesForAction)       \
  X(xrGetInputSourceLocalizedName)          \
  X(xrApplyHapticFeedback)                  \
  X(xrStopHapticFeedback)

#define SIM_VULKAN_ENABLE_FUNCTIONS(X)  \
  X(xrGetVulkanInstanceExtensionsKHR)   \
  X(xrGetVulkanDeviceExtensionsKHR)     \
  X(xrGetVulkanGraphicsDeviceKHR)       \
  X(xrGetVulkanGraphicsRequirementsKHR)

#define SIM_VULKAN_ENABLE2_FUNCTIONS(X)  \
  X(xrCreateVulkanInstanceKHR)           \
  X(xrCreateVulkanDeviceKHR)             \
  X(xrGetVulkanGraphicsDevice2KHR)       \
  X(xrGetVulkanGraphicsRequirements2KHR)

#define SIM_TIMESPEC_FUNCTIONS(X)   \
  X(xrConvertTimespecTimeToTimeKHR) \
  X(xrConvertTimeToTimespecTimeKHR)
// clang-format on

namespace wifixr::sim {

#define SIM_DECLARE_FN(name) std::remove_pointer_t<PFN_##name> name;
SIM_CORE_FUNCTIONS(SIM_DECLARE_FN)
SIM_VULKAN_ENABLE_FUNCTIONS(SIM_DECLARE_FN)
SIM_VULKAN_ENABLE2_FUNCTIONS(SIM_DECLARE_FN)
SIM_TIMESPEC_FUNCTIONS(SIM_DECLARE_FN)
#undef SIM_DECLARE_FN

/// Extensions this runtime offers, with their spec versions.
struct ExtensionInfo {
  const char* name;
  uint32_t version;
};
const std::vector<ExtensionInfo>& supported_extensions();

}  // namespace wifixr::sim
