/// @brief A small OpenXR + Vulkan application used by the simulator tests and benchmark.
///
/// It talks to whatever runtime the Khronos loader picks (XR_RUNTIME_JSON), creates its Vulkan
/// instance with VK_LAYER_KHRONOS_validation and records every validation warning/error through a
/// debug messenger; when the OpenXR core validation layer is enabled (XR_ENABLE_API_LAYERS) it
/// also records that layer's reports through an XR_EXT_debug_utils messenger. Tests assert both
/// logs are empty. Handles are owned and destroyed in reverse creation order by the destructor.
#pragma once

// clang-format off
#define XR_USE_GRAPHICS_API_VULKAN
#include <vulkan/vulkan.h>
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>
// clang-format on

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wifixr::test {

/// Process-wide logs the debug messengers append to (they outlive any client, so messages
/// emitted while a client is destroyed are kept too). Tests clear them and assert them empty.
std::vector<std::string>& vk_validation_log();  ///< Vulkan validation warnings/errors
std::vector<std::string>& xr_validation_log();  ///< OpenXR core validation layer reports
/// Appends the core validation layer's new reports (from its text output file) to the log.
void collect_layer_reports();

/// Renders "<call> failed: XR_ERROR_..." for assertion messages.
std::string xr_result_name(XrInstance instance, XrResult r);

/// A swapchain with its images (the runtime owns the images; we observe them).
struct TestSwapchain {
  XrSwapchain handle = XR_NULL_HANDLE;
  int64_t format = 0;
  uint32_t width = 0, height = 0, array_size = 1;
  std::vector<VkImage> images;
  bool depth = false;
};

class XrClient {
 public:
  struct Options {
    bool use_vulkan_enable2 = true;  ///< false: XR_KHR_vulkan_enable (v1)
    bool depth_extension = false;    ///< enable XR_KHR_composition_layer_depth
    bool vulkan_validation = true;   ///< VK_LAYER_KHRONOS_validation (off only for benchmarks)
  };

  XrClient() = default;
  ~XrClient();
  XrClient(const XrClient&) = delete;
  XrClient& operator=(const XrClient&) = delete;

  // Each step returns the first failing XrResult (or XR_SUCCESS); `failure` says which call.
  XrResult create_instance(const Options& options);
  XrResult create_vulkan();  ///< graphics requirements, VkInstance, physical device, VkDevice
  XrResult create_session();
  XrResult create_reference_space(XrReferenceSpaceType type, XrSpace* out);
  /// Swapchain with 1 mip, 1 sample, 1 face.
  XrResult create_swapchain(int64_t format, uint32_t w, uint32_t h, XrSwapchainUsageFlags usage,
                            TestSwapchain& out, uint32_t array_size = 1);

  /// Polls all events; appends session states to `states` and returns how many events came.
  int poll_events();

  /// Acquire + wait, clear to `rgba` (values 0..1, written with vkCmdClearColorImage) or depth to
  /// `depth`, release. Waits for the GPU so the caller may inspect results right after.
  XrResult render_clear(TestSwapchain& sc, const std::array<float, 4>& rgba, float depth = 1.0f,
                        uint32_t layer = 0);

  /// Begins the session once READY, then runs frames with `clear` colours per eye until FOCUSED
  /// (or `max_frames`). Returns XR_SUCCESS when FOCUSED was reached.
  XrResult run_until_focused(int max_frames = 20);

  /// xrRequestExitSession, the events up to STOPPING (a failure unless that is the state reached),
  /// then xrEndSession and the events after it: the app's side of a clean exit.
  XrResult request_exit_and_end();

  /// xrLocateViews of both stereo views in `space` at `time`; `view_state`, when given, gets the view
  /// state (its validity flags).
  XrResult locate_views(XrSpace space, XrTime time, std::array<XrView, 2>& views,
                        XrViewState* view_state = nullptr);

  /// One frame: wait, begin, locate views in `space`, clear each eye, end with one projection layer
  /// (each view's whole image, or `submit_rect` when set).
  XrResult frame(const std::array<std::array<float, 4>, 2>& colours, XrFrameState* state_out = nullptr,
                 std::array<XrView, 2>* views_out = nullptr);

  // Extension entry points (loaded after instance creation).
  PFN_xrGetVulkanGraphicsRequirements2KHR get_requirements2 = nullptr;
  PFN_xrCreateVulkanInstanceKHR create_vk_instance = nullptr;
  PFN_xrCreateVulkanDeviceKHR create_vk_device = nullptr;
  PFN_xrGetVulkanGraphicsDevice2KHR get_vk_device2 = nullptr;
  PFN_xrGetVulkanGraphicsRequirementsKHR get_requirements1 = nullptr;
  PFN_xrGetVulkanInstanceExtensionsKHR get_instance_exts1 = nullptr;
  PFN_xrGetVulkanDeviceExtensionsKHR get_device_exts1 = nullptr;
  PFN_xrGetVulkanGraphicsDeviceKHR get_vk_device1 = nullptr;

  Options options;
  XrInstance instance = XR_NULL_HANDLE;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  XrSession session = XR_NULL_HANDLE;
  XrSpace local_space = XR_NULL_HANDLE;  ///< created by create_session, used by frame()
  std::array<TestSwapchain, 2> eyes{};   ///< created by create_session (recommended size, sRGB)
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  std::vector<XrSessionState> states;  ///< every state event seen, in order
  int profile_changed_events = 0;
  bool exiting = false;

  VkInstance vk_instance = VK_NULL_HANDLE;
  VkPhysicalDevice vk_physical = VK_NULL_HANDLE;
  VkDevice vk_device = VK_NULL_HANDLE;
  VkQueue vk_queue = VK_NULL_HANDLE;
  uint32_t vk_queue_family = 0;
  VkCommandPool vk_pool = VK_NULL_HANDLE;
  VkFence vk_fence = VK_NULL_HANDLE;

  /// When set, frame() paints each colour image's texels outside this rect with `outside_rgba8`
  /// (raw bytes, copied from a buffer) after clearing it to the eye's colour, and submits only
  /// the rect: whatever a runtime shows or captures of `outside_rgba8` came from outside the rect.
  std::optional<XrRect2Di> submit_rect;
  std::array<uint8_t, 4> outside_rgba8{255, 0, 255, 255};

  std::string failure;               ///< the call that failed last
  bool xr_validation_layer = false;  ///< the core validation layer is enabled (environment)
  std::vector<XrSwapchain> extra_swapchains;
  std::vector<XrSpace> extra_spaces;

 private:
  void retire(bool all);  ///< frees finished (or, with `all`, every) in-flight command buffer
  /// Records the copies of `outside_rgba8` around `rect` into `image` (TRANSFER_DST layout).
  XrResult paint_outside(VkCommandBuffer cmd, VkImage image, uint32_t w, uint32_t h, const XrRect2Di& rect,
                         uint32_t layer);
  VkBuffer outside_buffer_ = VK_NULL_HANDLE;  ///< `outside_rgba8` repeated, host-visible
  VkDeviceMemory outside_memory_ = VK_NULL_HANDLE;
  VkDeviceSize outside_bytes_ = 0;
  std::vector<std::pair<VkCommandBuffer, VkFence>> in_flight_;
  VkDebugUtilsMessengerEXT vk_messenger_ = VK_NULL_HANDLE;
  XrDebugUtilsMessengerEXT xr_messenger_ = XR_NULL_HANDLE;
};

/// A frame end submitted by hand: one projection layer over both eye swapchains of `client`
/// (identity poses, tangents ±0.5, `rect` of each eye) in its local space, opaque blending. Tests
/// change fields (a view's rect or `next` chain, the blend mode, the view count) and add layers
/// before `xrEndFrame(session, &end)`. It points into itself, so it is neither copied nor moved.
struct StereoFrameEnd {
  StereoFrameEnd(const XrClient& client, XrTime display_time, XrRect2Di rect);
  StereoFrameEnd(const StereoFrameEnd&) = delete;
  StereoFrameEnd& operator=(const StereoFrameEnd&) = delete;
  /// Appends `layer` (owned by the caller, alive until the frame ends) after the projection.
  void add_layer(const XrCompositionLayerBaseHeader* layer);

  std::array<XrCompositionLayerProjectionView, 2> views{
      {{XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}, {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}}};
  XrCompositionLayerProjection projection{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  std::vector<const XrCompositionLayerBaseHeader*> layers;
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
};

/// Decoded PNG: 8-bit RGB or 16-bit grey (samples in host order).
struct PngImage {
  uint32_t width = 0, height = 0;
  int channels = 0, bit_depth = 0;
  std::vector<uint8_t> data8;
  std::vector<uint16_t> data16;
};
/// Reads a PNG; false (with `error`) when the file is missing or not a PNG.
bool read_png(const std::string& path, PngImage& out, std::string& error);

/// Sets an environment variable for the runtime (read at xrCreateInstance).
void set_env(const char* name, const std::string& value);

/// A fresh, empty folder under WIFIXR_TEST_OUTPUT_DIR for one test.
std::string fresh_output_dir(const std::string& name);

}  // namespace wifixr::test
