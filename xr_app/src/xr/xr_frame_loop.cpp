// @brief The walkthrough's frame loop: xrWaitFrame/BeginFrame/EndFrame, view location, the
// render passes into the eyes' swapchains, and each frame's record (trace, render-scale budget).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <span>
#include <sstream>
#include <thread>

#include "common/parse.hpp"
#include "walkthrough.hpp"
#include "xr_check.hpp"

namespace wifixr::app {
namespace {

constexpr float kNearM = 0.05f;

// Resident set size of this process (for the soak run's memory-growth check).
long resident_kib() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Milliseconds since this process started (the kernel's start time, 10 ms resolution), or −1.
double ms_since_process_start() {
  std::ifstream stat("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');  // the command name may hold spaces
  if (paren == std::string::npos) return -1.0;
  std::istringstream fields(text.substr(paren + 2));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
  }
  const auto ticks = parse_number<std::uint64_t>(field, "/proc/self/stat starttime");
  if (!ticks.ok()) return -1.0;
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  const double start_s = double(*ticks) / double(sysconf(_SC_CLK_TCK));
  return (double(now.tv_sec) + now.tv_nsec * 1e-9 - start_s) * 1e3;
}

}  // namespace

Status Walkthrough::frame_loop() {
  bool exit_requested = false;
  for (;;) {
    auto go_on = poll_events();
    WIFIXR_TRY(go_on);
    if (!*go_on) return Ok{};
    if (!running_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    if (options_.max_frames && report_.frames_rendered >= options_.max_frames && !exit_requested) {
      XR_TRY(xrRequestExitSession(live_->session.get()));
      exit_requested = true;
    }
    WIFIXR_TRY(render_frame());
  }
}

Status Walkthrough::render_frame() {
  const XrSession session = live_->session.get();
  XrFrameWaitInfo wi{XR_TYPE_FRAME_WAIT_INFO};
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  XR_TRY(xrWaitFrame(session, &wi, &fs));
  const auto frame_start = std::chrono::steady_clock::now();
  XrFrameBeginInfo bi{XR_TYPE_FRAME_BEGIN_INFO};
  XR_TRY(xrBeginFrame(session, &bi));
  ++report_.frames_total;
  WIFIXR_TRY(move_user(fs));

  std::vector<XrCompositionLayerProjectionView> proj_views;
  std::vector<XrCompositionLayerDepthInfoKHR> depth_infos;
  XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  std::vector<const XrCompositionLayerBaseHeader*> layers;
  if (fs.shouldRender) {
    XrViewLocateInfo li{XR_TYPE_VIEW_LOCATE_INFO};
    li.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    li.displayTime = fs.predictedDisplayTime;
    li.space = live_->app_space.get();
    XrViewState vs{XR_TYPE_VIEW_STATE};
    std::uint32_t n = static_cast<std::uint32_t>(runtime_->views.size());
    std::vector<XrView> views(n, {XR_TYPE_VIEW});
    XR_TRY(xrLocateViews(session, &li, &vs, n, &n, views.data()));
    const bool tracked = (vs.viewStateFlags & XR_VIEW_STATE_POSITION_VALID_BIT) &&
                         (vs.viewStateFlags & XR_VIEW_STATE_ORIENTATION_VALID_BIT);
    if (tracked) {
      WIFIXR_TRY(render_views(views, proj_views, depth_infos));
      layer.space = live_->app_space.get();
      layer.viewCount = static_cast<std::uint32_t>(proj_views.size());
      layer.views = proj_views.data();
      layers.push_back(reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer));
      ++report_.frames_rendered;
    }
  }
  XrFrameEndInfo ei{XR_TYPE_FRAME_END_INFO};
  ei.displayTime = fs.predictedDisplayTime;
  ei.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  ei.layerCount = static_cast<std::uint32_t>(layers.size());
  ei.layers = layers.data();
  XR_TRY(xrEndFrame(session, &ei));
  const double frame_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
  finish_frame_record(frame_ms, double(fs.predictedDisplayPeriod) * 1e-6, fs.shouldRender && !layers.empty());
  after_frame_progress(fs.shouldRender);
  return Ok{};
}

// Records every pass of one frame into the acquired swapchain images and submits them.
// The volume's march for these views (XrRunOptions::volume_resolution), kept for the trace.
render::MarchMode Walkthrough::volume_mode(std::span<const render::View> views) {
  using R = XrRunOptions::VolumeResolution;
  switch (options_.volume_resolution) {
    case R::kHalf:
      volume_mode_ = render::MarchMode::kShellsHalf;
      break;
    case R::kFull:
      volume_mode_ = render::MarchMode::kShells;
      break;
    case R::kAuto:
      volume_mode_ = render::walking_shells_mode(views, volume_.layers, volume_.params);
      break;
  }
  return volume_mode_;
}

Status Walkthrough::render_views(const std::vector<XrView>& views,
                                 std::vector<XrCompositionLayerProjectionView>& proj_views,
                                 std::vector<XrCompositionLayerDepthInfoKHR>& depth_infos) {
  LiveSession& live = *live_;
  EyeSwapchains& eyes = *live.swapchains;
  WIFIXR_TRY(eyes.acquire());
  std::vector<render::View> eye_views;
  for (const auto& v : views) {
    const render::Fov fov{v.fov.angleLeft, v.fov.angleRight, v.fov.angleUp, v.fov.angleDown};
    eye_views.push_back(render::make_view(stage_.to_enu(v.pose.position), stage_.to_enu(v.pose.orientation),
                                          fov, kNearM * stage_.scale));
  }
  auto& frame = live.frames->begin();
  take_planner_layers();
  live.panel->record_atlas(*live.frames);
  if (live.user_ptf)
    live.user_ptf->before_frame(*live.frames, *live.volume_renderer,
                                volume_.params);  // user PTF hook (issue 7)
  for (std::size_t s = 0; s < eyes.count(); ++s) {
    const render::RenderTargetRef target = eyes.target(s, render_scale_);
    // Multiview: both eyes in one pass; per view: this swapchain's eye. Either way each eye's
    // volume rays and view-dependent PTF terms (silhouette, specular) start at its own eye.
    const std::span<const render::View> pass_views = eyes.multiview()
                                                         ? std::span<const render::View>(eye_views)
                                                         : std::span<const render::View>(&eye_views[s], 1);
    live.renderer->record(*live.frames, pass_views, target);
    if (options_.volume) {  // the Slice tab's height slice first: the volume stops at it
      live.slice->record(*live.frames, pass_views, target, *live.volume_renderer, volume_.params,
                         live.panel->slice_tab().slice());
      live.volume_renderer->record(*live.frames, pass_views, target, volume_.params, volume_mode(pass_views));
    }
    live.panel->record(*live.frames, pass_views, target);            // panel, pointer beam, probe label
    live.comfort->record(*live.frames, pass_views, target, shade_);  // last: over the panel too
    if (screenshot_wanted_ && s == 0) screenshot_.record(*vulkan_->context, frame.cmd, target, 0);
    eyes.hand_back_depth(frame.cmd, target);
  }
  std::vector<VkSemaphoreSubmitInfo> waits, signals;
  const bool mirrored =
      record_spectator(frame.cmd, frame.slot, eyes.target(0, render_scale_), waits, signals);
  live.frames->submit(waits, signals);
  if (mirrored) spectator_->present();
  write_pending_screenshot();
  WIFIXR_TRY(eyes.release());
  eyes.projection_views(views, render_scale_, runtime_->depth_layer, kNearM * stage_.scale, proj_views,
                        depth_infos);
  return Ok{};
}

// After xrEndFrame: the frame's time goes to the trace and, with `--render-scale auto`, to the
// budget, whose new scale applies from the next frame.
void Walkthrough::finish_frame_record(double frame_ms, double period_ms, bool submitted) {
  const VkExtent2D px = scaled_extent(live_->swapchains->full_extent(), render_scale_);
  trace_.end_frame(submitted, frame_ms, period_ms, render_scale_, px.width, px.height,
                   options_.volume ? render::march_mode_name(volume_mode_) : "off");
  if (!options_.render_scale.automatic || !submitted) return;
  if (budget_.add_frame(frame_ms, period_ms)) {
    render_scale_ = budget_.scale();
    ++report_.render_scale_changes;
  }
  // Printed when it changed, at most once a second.
  const auto now = std::chrono::steady_clock::now();
  if (options_.print_progress && render_scale_ != printed_scale_ &&
      now - last_scale_print_ >= std::chrono::seconds(1)) {
    std::cout << "render scale " << render_scale_ << ": " << render_size_text() << " (median frame "
              << std::lround(budget_.last_decision_ms() * 10.0) / 10.0 << " ms, display period "
              << std::lround(period_ms * 10.0) / 10.0 << " ms)" << std::endl;
    printed_scale_ = render_scale_;
    last_scale_print_ = now;
  }
}

// The first frame's latency from process start (once), and the soak run's memory every 100 frames.
void Walkthrough::after_frame_progress(bool should_render) {
  if (report_.frames_rendered == 1 && report_.first_frame_ms < 0.0) {
    live_->frames->wait_all();  // once: the first frame's rendering has completed
    report_.first_frame_ms = ms_since_process_start();
    if (options_.print_progress)
      std::cout << "first frame rendered " << std::lround(report_.first_frame_ms) << " ms after process start"
                << std::endl;
  }
  if (options_.print_progress && report_.frames_rendered && report_.frames_rendered % 100 == 0 &&
      should_render)
    std::cout << "frame " << report_.frames_rendered << " rss_kib " << resident_kib() << std::endl;
}

// The spectator window opens once, with the first session: it outlives session re-creation.
void Walkthrough::open_spectator() {
  if (!spectator_wanted_ || spectator_) return;
  const VkExtent2D eye = live_->swapchains->full_extent();
  auto window =
      SpectatorWindow::open(*vulkan_->context, eye.width, eye.height, live_->frames->frames_in_flight());
  spectator_wanted_ = window.ok();  // one try: a display that refused once is not asked every frame
  if (!window.ok()) {
    std::cerr << "warning: " << window.error().message() << " (the session runs without it)\n";
    return;
  }
  spectator_ = std::move(window).value();
  if (options_.print_progress) std::cout << "spectator window: mirroring the left eye" << std::endl;
}

bool Walkthrough::record_spectator(VkCommandBuffer cmd, std::uint32_t slot,
                                   const render::RenderTargetRef& left_eye,
                                   std::vector<VkSemaphoreSubmitInfo>& waits,
                                   std::vector<VkSemaphoreSubmitInfo>& signals) {
  if (!spectator_ || !spectator_->begin_frame(slot)) {
    if (spectator_ && !spectator_->is_open()) {
      if (options_.print_progress) std::cout << "spectator window: " << spectator_->message() << std::endl;
      report_.spectator_frames = spectator_->frames_presented();
      spectator_.reset();
      spectator_wanted_ = false;  // closed by the user: not reopened with a recreated session
    }
    return false;
  }
  spectator_->record_mirror(cmd, left_eye.color, 0, left_eye.extent.width, left_eye.extent.height);
  if (spectator_->take_screenshot_request()) screenshot_wanted_ = true;  // F12: the next frame's left eye
  waits.push_back(spectator_->wait_info());
  signals.push_back(spectator_->signal_info());
  return true;
}

// "2x640x720 of 2x640x720": the rendered part of each view and its swapchain image.
std::string Walkthrough::render_size_text() const {
  std::ostringstream text;
  const VkExtent2D full = live_->swapchains->full_extent();
  const VkExtent2D part = scaled_extent(full, render_scale_);
  const std::size_t views = runtime_->views.size();
  text << views << "x" << part.width << "x" << part.height << " of " << views << "x" << full.width << "x"
       << full.height;
  return text.str();
}

}  // namespace wifixr::app
