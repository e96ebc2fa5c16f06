// @brief Walkthrough: run_xr_walkthrough's state, one run of the campus walkthrough over OpenXR.
//
// One class, its work in one file per job:
//   xr_program.cpp     lifecycle: runtime, Vulkan, session creation/teardown, session states
//   xr_frame_loop.cpp  the frame loop: wait/begin/end frame, views, render passes, frame records
//   xr_walk_input.cpp  input, locomotion and the panel/planner/user-PTF hooks of a frame
//   xr_comfort.cpp     comfort (vignette, teleport fade), user settings, screenshots
//   xr_review.cpp      the Review tab's hooks: its requests (go to a pin, viewpoints), A/B swaps
// The pieces it composes own their handles: XrRuntime (xr_instance.hpp), XrVulkan
// (xr_vulkan.hpp), EyeSwapchains (xr_swapchains.hpp), XrInput (xr_input.hpp), FrameTrace.
// Every OpenXR and Vulkan call made here returns its failure as a Result; the renderers (render/)
// throw render::VulkanError by their contract, which run_xr_walkthrough turns into an Error.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "assets/analysis/pins.hpp"
#include "assets/scene/scene.hpp"
#include "comfort.hpp"
#include "frame_budget.hpp"
#include "frame_trace.hpp"
#include "locomotion.hpp"
#include "panel/panel_comfort_tab.hpp"
#include "panel/panel_controller.hpp"
#include "panel/planner_session.hpp"
#include "render/comfort_renderer.hpp"
#include "render/frame_ring.hpp"
#include "render/scene_renderer.hpp"
#include "render/slice_renderer.hpp"
#include "render/volume_renderer.hpp"
#include "review/ab_switch.hpp"
#include "review/viewpoints.hpp"
#include "scene_volume.hpp"
#include "screenshot.hpp"
#include "spectator_window.hpp"
#include "stage_frame.hpp"
#include "user_ptf.hpp"
#include "user_settings.hpp"
#include "xr_handles.hpp"
#include "xr_input.hpp"
#include "xr_instance.hpp"
#include "xr_program.hpp"
#include "xr_swapchains.hpp"
#include "xr_vulkan.hpp"

namespace wifixr::app {

/// Everything that lives and dies with one XrSession. Members are destroyed bottom-up: the
/// panel and renderers first, then input, swapchains, spaces and last the session itself.
struct LiveSession {
  SessionOwner session;
  SpaceOwner view_space;  ///< VIEW: the head (input reads it)
  SpaceOwner app_space;   ///< STAGE when offered, else LOCAL: the space views are located in
  std::optional<EyeSwapchains> swapchains;
  std::unique_ptr<XrInput> input;
  std::unique_ptr<render::SceneRenderer> renderer;
  std::unique_ptr<render::VolumeRenderer> volume_renderer;
  std::unique_ptr<render::SliceRenderer> slice;  ///< the Slice tab's height slice (issue 19)
  std::unique_ptr<render::FrameRing> frames;
  std::unique_ptr<SceneUserPtf> user_ptf;  ///< user PTF hook (issue 7): null unless the scene names one
  std::unique_ptr<PanelController> panel;
  std::unique_ptr<render::ComfortRenderer> comfort;  ///< vignette and fade, last in each eye
};

class Walkthrough {
 public:
  Walkthrough(const assets::Scene& scene, const XrRunOptions& options);
  ~Walkthrough();
  Walkthrough(const Walkthrough&) = delete;
  Walkthrough& operator=(const Walkthrough&) = delete;

  Result<XrRunReport> run();

 private:
  // xr_program.cpp: lifecycle and session state.
  Status prepare_volume();
  Status create_session();
  Status create_spaces(LiveSession& live, XrReferenceSpaceType& type);
  Status create_renderers(LiveSession& live);
  void destroy_session();
  /// Drains the event queue; false when the loop should end (EXITING, or lost after --frames).
  Result<bool> poll_events();
  Result<bool> on_state_changed(XrSessionState state);
  Result<bool> on_session_lost();

  // xr_frame_loop.cpp: the frame loop.
  Status frame_loop();
  Status render_frame();
  Status render_views(const std::vector<XrView>& views,
                      std::vector<XrCompositionLayerProjectionView>& proj_views,
                      std::vector<XrCompositionLayerDepthInfoKHR>& depth_infos);
  void finish_frame_record(double frame_ms, double period_ms, bool submitted);
  render::MarchMode volume_mode(std::span<const render::View> views);
  void after_frame_progress(bool should_render);
  [[nodiscard]] std::string render_size_text() const;
  void open_spectator();
  /// The spectator's part of this frame's submission: its blit recorded into `cmd`, and the
  /// semaphores the submit waits for and signals (both empty when no window draws this frame).
  bool record_spectator(VkCommandBuffer cmd, std::uint32_t slot, const render::RenderTargetRef& left_eye,
                        std::vector<VkSemaphoreSubmitInfo>& waits,
                        std::vector<VkSemaphoreSubmitInfo>& signals);

  // xr_walk_input.cpp: input and the panel hooks.
  Status move_user(const XrFrameState& fs);
  void take_planner_layers();
  [[nodiscard]] glm::vec3 start_position_enu() const;

  // xr_comfort.cpp: comfort, user settings, screenshots.
  void load_user_settings();
  /// After the panel's frame: saves and applies changed settings, takes a screenshot request.
  void after_panel_update();
  /// After the frame's submission: waits for it and writes a pending screenshot.
  void write_pending_screenshot();

  // xr_review.cpp: the Review tab's hooks.
  void open_review();
  ReviewContext review_context();
  void apply_review_requests(const InputFrame& in);
  void take_ab_layers(bool planner_swapped);
  void print_review_log();

  const assets::Scene& scene_;
  XrRunOptions options_;
  XrRunReport report_;
  std::optional<XrRuntime> runtime_;
  std::optional<XrVulkan> vulkan_;
  std::unique_ptr<LiveSession> live_;
  bool spectator_wanted_ = false;               ///< options_.spectator decided for this runtime
  std::unique_ptr<SpectatorWindow> spectator_;  ///< lives across sessions (the device does)
  bool running_ = false;                        ///< between xrBeginSession and xrEndSession

  assets::HeightField buildings_;
  std::unique_ptr<Locomotion> locomotion_;  ///< lives across session re-creation
  StageFrame stage_;
  SceneVolume volume_;
  std::unique_ptr<PlannerSession> planner_;  ///< lives across session re-creation
  std::uint64_t planner_outcomes_ = 0;
  std::optional<assets::PinStore> pins_;  ///< the scene's pins.geojson (Review tab); across sessions
  Viewpoints viewpoints_;
  std::unique_ptr<AbSwitch> ab_;

  FrameTrace trace_;
  std::filesystem::path settings_path_;
  bool settings_may_save_ = true;
  ComfortTab comfort_tab_;  ///< lives across session re-creation
  TeleportFade fade_;
  render::ComfortShade shade_;  ///< this frame's vignette and fade
  bool screenshot_wanted_ = false;
  EyeScreenshot screenshot_;
  glm::vec3 head_enu_{0.0f};                                    ///< this frame's head (screenshot names)
  FrameBudget budget_;                                          ///< `--render-scale auto`
  float render_scale_ = 1.0f;                                   ///< the scale frames are drawn at now
  render::MarchMode volume_mode_ = render::MarchMode::kShells;  ///< the last frame's volume march
  float printed_scale_ = 1.0f;
  std::chrono::steady_clock::time_point last_scale_print_{};
};

}  // namespace wifixr::app
