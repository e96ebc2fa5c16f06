// @brief The OpenXR side of wifixr: instance, Vulkan through the runtime, session, swapchains,
// frame loop; renders the campus per eye with render::SceneRenderer.
//
// Works with any conformant runtime (nothing here knows which one): XR_KHR_vulkan_enable2 is
// used when offered, else XR_KHR_vulkan_enable; XR_KHR_composition_layer_depth is submitted when
// offered; STAGE space when offered, else LOCAL. Session states are handled as the spec says:
// READY → begin, STOPPING → end, EXITING → clean exit, LOSS_PENDING → the session is recreated.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "assets/scene/scene.hpp"
#include "common/result.hpp"
#include "frame_budget.hpp"
#include "xr_includes.hpp"

namespace wifixr::app {

/// How the two eyes are drawn. `multiview`: one 2-layer array swapchain, both eyes in one pass
/// per scene/volume pipeline (VK_KHR_multiview); `per_view`: one swapchain and one pass per eye.
/// `automatic` takes multiview when the runtime's views share one size, else per view. Both
/// paths run the same shaders and give the same pixels.
enum class StereoPath { kAutomatic, kMultiview, kPerView };

/// Whether a desktop window mirrors the left eye (spectator_window.hpp). `kAuto`: when $DISPLAY is
/// set and the runtime is not the wifixr simulator (whose own window shows the eyes); `kMirror`:
/// whenever a window can be opened; a window that cannot be opened is a warning, never an error.
enum class SpectatorMode { kOff, kAuto, kMirror };

struct XrRunOptions {
  StereoPath stereo = StereoPath::kAutomatic;
  /// Stop (xrRequestExitSession) after this many rendered frames, counted across sessions
  /// recreated after a loss; 0: never.
  std::uint64_t max_frames = 0;
  /// A lost session (LOSS_PENDING) is recreated at most this many times in a run; the next loss
  /// ends the run with an Error ("session lost N times ... giving up").
  std::uint32_t max_session_recreations = 3;
  /// The render size: this share (linear, per axis) of the runtime's recommended per-eye size,
  /// fixed or automatic (dynamic resolution under the predicted display period, frame_budget.hpp).
  /// Swapchains are allocated at the recommended size either way; each view submits the rendered
  /// part from the image's top-left corner as its imageRect.
  RenderScaleChoice render_scale;
  /// False: the scene passes (and panel) only, no WiFi volume pass (benchmarks compare the two).
  bool volume = true;
  /// The volume's band-shell march: kHalf casts a ray per 2×2 pixels and upsamples along the scene
  /// depth (render::MarchMode::kShellsHalf), kFull one per pixel, kAuto half while an eye is
  /// inside the volume box (render::eye_inside_volume_box), else full.
  enum class VolumeResolution { kAuto, kHalf, kFull };
  VolumeResolution volume_resolution = VolumeResolution::kAuto;
  /// When set, a PTF mix list ("base", "specular", "silhouette", "intersection", "all",
  /// comma-separated) replaces the scene's PTF switches (ptf::apply_ptf_list).
  std::string ptf_mix;
  bool validation = false;  ///< Vulkan validation layer in the app's instance; errors fail the run
  bool print_progress = true;
  /// When set, one JSON line per frame is written here at the end of the run, atomically: head,
  /// stage origin, yaw and stage scale in ENU (tests read them to check locomotion), `frame_ms`
  /// (wall ms from xrWaitFrame's return to xrEndFrame's return on the app's thread: the app's own
  /// frame cost, including waits for earlier frames' GPU work), `period_ms` (the runtime's
  /// predicted display period), `rendered` (a projection layer was submitted), `render_scale` and
  /// `render_px` [w, h] (the submitted imageRect).
  std::string trace_path;
  /// The scene's user PTFs compile and build their pipelines inside the frame that needs them
  /// (as the CLI does) instead of on worker threads: frames wait, but a scripted run sees a PTF
  /// switch or reload at a known frame (tests compare captures by frame number).
  bool ptf_in_frame = false;
  /// The Planner tab's AP fit and what-ifs run inside the frame that asks for them instead of
  /// on the planner's worker thread: frames wait (seconds for the fit), but a scripted run sees
  /// a what-if's result at a known frame.
  bool planner_in_frame = false;
  SpectatorMode spectator = SpectatorMode::kOff;
};

/// What a finished run did (for tests and the CLI's summary).
struct XrRunReport {
  std::uint64_t frames_rendered = 0;  ///< frames with shouldRender true
  std::uint64_t frames_total = 0;     ///< xrWaitFrame calls
  std::uint32_t validation_errors = 0;
  std::uint32_t sessions_recreated = 0;  ///< sessions rebuilt after LOSS_PENDING
  std::string runtime_name;
  std::string stereo_path;                 ///< "multiview" or "per-view": what the run used
  double first_frame_ms = -1.0;            ///< process start → first frame recorded and submitted (ms)
  float render_scale = 1.0f;               ///< the render scale of the last frame
  std::uint32_t render_scale_changes = 0;  ///< times `auto` changed the scale
  std::vector<XrSessionState> states;      ///< every state change, in order
  std::uint64_t spectator_frames = 0;      ///< frames the spectator window presented
};

/// Runs the walkthrough until the runtime ends the session. Errors (no runtime, no Vulkan
/// support, a runtime that goes away) come back as an Error with a clear message; never throws.
Result<XrRunReport> run_xr_walkthrough(const assets::Scene& scene, const XrRunOptions& options);

}  // namespace wifixr::app
