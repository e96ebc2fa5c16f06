/// @brief The runtime's object model: instance, session, spaces, swapchains, actions, handle table.
///
/// Every XR handle is the address of one of these objects, registered in a table so a stale or
/// forged handle is detected (XR_ERROR_HANDLE_INVALID) rather than dereferenced. One process-wide
/// recursive mutex guards all state; xrWaitFrame releases it while it sleeps, so other threads
/// can call in (the spec allows xrBeginFrame/xrEndFrame on another thread than xrWaitFrame).
#pragma once

// clang-format off
#include <openxr/openxr.h>
#include <time.h>  // before openxr_platform.h (XR_USE_TIMESPEC)

#include "vk_fns.hpp"  // before openxr_platform.h: defines the Vulkan types
// XR_USE_GRAPHICS_API_VULKAN and XR_USE_TIMESPEC come from the build (simulator/CMakeLists.txt).
#include <openxr/openxr_platform.h>
// clang-format on

#include <array>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "capture.hpp"
#include "config.hpp"
#include "frame_output.hpp"
#include "path_script.hpp"
#include "window.hpp"

namespace wifixr::sim {

enum class ObjType { kInstance, kSession, kSpace, kSwapchain, kActionSet, kAction };

struct Object {
  explicit Object(ObjType t) : type(t) {}
  virtual ~Object() = default;
  ObjType type;
};

struct Instance;
struct Session;

enum class ActionKind { kBoolean, kFloating, kVector2, kPose, kVibration };

struct ActionSet;

struct Action : Object {
  Action() : Object(ObjType::kAction) {}
  ActionSet* set = nullptr;  ///< parent, observed
  std::string name, localized_name;
  XrActionType xr_type = XR_ACTION_TYPE_BOOLEAN_INPUT;
  std::vector<XrPath> subaction_paths;
  /// Suggested bindings: interaction profile path -> binding paths.
  std::map<XrPath, std::vector<XrPath>> bindings;
};

struct ActionSet : Object {
  ActionSet() : Object(ObjType::kActionSet) {}
  Instance* instance = nullptr;  ///< parent, observed
  std::string name, localized_name;
  uint32_t priority = 0;
  std::vector<Action*> actions;  ///< owned through the handle table
  bool attached = false;         ///< attached to any session (no more actions or bindings)
};

/// Per-action state a session keeps between syncs, keyed by subaction path (XR_NULL_PATH: all).
struct ActionStateRecord {
  bool active = false;
  bool b = false;
  float f = 0.0f;
  XrVector2f v{0, 0};
  bool changed = false;
  XrTime last_change = 0;
};

struct Space : Object {
  Space() : Object(ObjType::kSpace) {}
  Session* session = nullptr;  ///< parent, observed
  bool is_action = false;
  XrReferenceSpaceType ref_type = XR_REFERENCE_SPACE_TYPE_STAGE;
  Action* action = nullptr;  ///< action spaces
  XrPath subaction = XR_NULL_PATH;
  XrPosef offset{};  ///< pose of this space in its base (reference space or action pose)
};

struct SwapchainImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  bool initialised = false;  ///< transitioned out of UNDEFINED
};

struct Swapchain : Object {
  Swapchain() : Object(ObjType::kSwapchain) {}
  Session* session = nullptr;  ///< parent, observed
  XrSwapchainCreateInfo info{};
  VkFormat format = VK_FORMAT_UNDEFINED;
  bool depth = false;
  std::vector<SwapchainImage> images;
  std::deque<uint32_t> acquired;  ///< acquired, in order (front is the oldest)
  bool waited = false;            ///< the front of `acquired` has been waited on
  uint32_t next_index = 0;
  int64_t last_released = -1;
  bool ever_acquired = false;
};

/// The device model's view of the current frame.
struct FrameTimes {
  XrTime predicted_display_time = 0;
  XrDuration period = 0;
};

/// The application's Vulkan objects a session works on (observed: the application owns the
/// instance, device and queue) and the runtime's own command pool on that queue's family.
struct SessionVulkan {
  VkFns vk;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  std::vector<VkFormat> formats;  ///< swapchain formats, preferred first
  VkCommandPool pool = VK_NULL_HANDLE;
  struct OneShot {
    VkCommandBuffer cmd;
    VkFence fence;
  };
  std::vector<OneShot> one_shots;  ///< layout transitions in flight
};

/// What the desktop window's keys and mouse have done to the head and controllers so far.
struct WindowInputState {
  XrPosef head_offset{};                                  ///< applied to the head pose in STAGE
  float head_yaw_rad = 0, head_pitch_rad = 0;             ///< mouse look (head)
  int mouse_target = 0;                                   ///< 0 head, 1 left controller, 2 right controller
  std::array<float, 2> hand_yaw_rad{}, hand_pitch_rad{};  ///< mouse pointing of each controller
};

struct Session : Object {
  Session() : Object(ObjType::kSession) {}
  ~Session() override;           // defined where DesktopWindow is complete
  Instance* instance = nullptr;  ///< parent, observed
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  bool running = false;
  bool exit_requested = false;
  bool lost = false;
  XrViewConfigurationType view_config = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;

  SessionVulkan gpu;  ///< the graphics binding

  std::set<Space*> spaces;
  std::set<Swapchain*> swapchains;
  // Outputs: frame capture and the desktop window, and the compositors that feed them from
  // xrEndFrame (observing them; see compositor.hpp).
  std::unique_ptr<CaptureWriter> capture;
  std::unique_ptr<DesktopWindow> window;
  std::vector<std::unique_ptr<Compositor>> compositors;

  // Frame loop.
  uint64_t frames_waited = 0;  ///< xrWaitFrame calls returned
  uint64_t frames_ended = 0;   ///< xrEndFrame successes
  int waits_pending = 0;       ///< returned from xrWaitFrame, not yet begun (0 or 1)
  bool frame_begun = false;
  XrTime first_display_time = 0;
  XrTime last_display_time = 0;
  XrTime begin_clock = 0;
  bool sync_sent = false, visible_sent = false;
  std::condition_variable_any frame_cv;

  // Tracking.
  TrackedState rest;              ///< still pose/inputs when no path file is given
  TrackedState tracked;           ///< state of the current frame
  XrPosef local_in_stage{};       ///< T_stage_local, fixed at creation
  WindowInputState window_input;  ///< the desktop window's keys and mouse (window mode)

  // Actions.
  std::vector<ActionSet*> attached_sets;
  /// Left, right; XR_NULL_PATH until the first xrSyncActions of a running session picks them.
  std::array<XrPath, 2> current_profile{XR_NULL_PATH, XR_NULL_PATH};
  std::map<std::pair<Action*, XrPath>, ActionStateRecord> action_states;
};

struct Instance : Object {
  Instance() : Object(ObjType::kInstance) {}
  SimConfig config;
  std::vector<PathSample> script;
  std::set<std::string> extensions;
  std::string app_name;
  std::deque<XrEventDataBuffer> events;
  std::set<Session*> sessions;
  std::set<ActionSet*> action_sets;
  bool requirements_queried = false;
  VkPhysicalDevice chosen_physical_device = VK_NULL_HANDLE;
  VkInstance vk_instance_for_device = VK_NULL_HANDLE;
  PFN_vkGetInstanceProcAddr app_gipa = nullptr;  ///< from xrCreateVulkanInstanceKHR (enable2)
  bool has(const char* ext) const { return extensions.count(ext) != 0; }
};

// --- shared state and helpers (runtime_core.cpp) ---

std::recursive_mutex& big_lock();
void register_handle(Object* o);
void unregister_handle(Object* o);

/// Looks up a handle; nullptr when it is not a live object of `T`'s type.
Object* find_handle(uint64_t h, ObjType t);
template <class T>
T* lookup(uint64_t h, ObjType t) {
  return static_cast<T*>(find_handle(h, t));
}
template <class H>
uint64_t raw(H h) {
  return reinterpret_cast<uint64_t>(h);
}
/// The live instance behind `h`; nullptr when it is none.
inline Instance* get_instance(XrInstance h) {
  return lookup<Instance>(raw(h), ObjType::kInstance);
}
/// The live session behind `h`; nullptr when it is none.
inline Session* get_session(XrSession h) {
  return lookup<Session>(raw(h), ObjType::kSession);
}
/// For calls that need a running session: XR_ERROR_SESSION_LOST, then
/// XR_ERROR_SESSION_NOT_RUNNING, else XR_SUCCESS (the spec's order of the two).
inline XrResult check_running(const Session& s);

// Paths are process-wide (XrPath values stay valid for the instance's life; we never reuse them).
XrPath intern_path(const std::string& s);
bool path_string(XrPath p, std::string& out);
bool path_syntax_ok(const char* s);

XrTime now_ns();
void push_event(Instance& inst, const XrEventDataBuffer& ev);
void set_session_state(Session& s, XrSessionState st);
/// Sequence of state events down to STOPPING, as after xrRequestExitSession: only along the spec's
/// edges (FOCUSED → VISIBLE → SYNCHRONIZED → STOPPING; a running READY session goes via SYNCHRONIZED).
void begin_exit(Session& s);

/// Device model at rest: head at eye height above the STAGE origin, controllers in front.
TrackedState rest_state(const SimConfig& c);
/// Current head pose in STAGE (scripted or still, plus desktop window offset).
XrPosef head_pose_stage(const Session& s);
/// Eye pose in STAGE for eye 0 (left) or 1 (right).
XrPosef eye_pose_stage(const Session& s, int eye);
/// T_stage_space for a space at the current frame; `valid` false when an action space has no pose.
XrPosef space_in_stage(const Session& s, const Space& sp, bool& valid);
/// Advances `tracked` to the frame whose predicted display time is `t`.
void update_tracking(Session& s, XrTime t);

void destroy_session(Session* s);
void destroy_space(Space* sp);
void destroy_swapchain(Swapchain* sc);
void destroy_action_set(ActionSet* as);
void destroy_action(Action* a);

// Actions (actions.cpp).
void sync_session_actions(Session& s, const std::vector<XrActiveActionSet>& active, XrTime t);
bool action_pose(const Session& s, const Action& a, XrPath subaction, XrPosef& pose_stage);
/// Picks each hand's current profile from the attached sets' suggestions (called by xrSyncActions
/// only); queues XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED when either hand's changed.
void select_interaction_profiles(Session& s);

/// Writes the two-call idiom for a POD array. Returns the result to hand back.
template <class T>
XrResult two_call(uint32_t capacity, uint32_t* count, T* out, const std::vector<T>& values) {
  if (!count) return XR_ERROR_VALIDATION_FAILURE;
  *count = static_cast<uint32_t>(values.size());
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < values.size()) return XR_ERROR_SIZE_INSUFFICIENT;
  if (!out) return XR_ERROR_VALIDATION_FAILURE;
  for (size_t i = 0; i < values.size(); ++i) out[i] = values[i];
  return XR_SUCCESS;
}

/// Two-call idiom for a string (count includes the terminating NUL).
XrResult two_call_string(uint32_t capacity, uint32_t* count, char* out, const std::string& s);

inline XrResult check_running(const Session& s) {
  if (s.lost) return XR_ERROR_SESSION_LOST;
  return s.running ? XR_SUCCESS : XR_ERROR_SESSION_NOT_RUNNING;
}

}  // namespace wifixr::sim
