// @brief run_xr_walkthrough: the OpenXR lifecycle (runtime, Vulkan, session, session states)
// around the walkthrough's frame loop (xr_frame_loop.cpp) and input (xr_walk_input.cpp).
#include "xr_program.hpp"

#include <cstdlib>
#include <iostream>
#include <string>

#include "ptf/ptf_settings.hpp"
#include "render/vk_check.hpp"
#include "walkthrough.hpp"
#include "xr_check.hpp"

namespace wifixr::app {

Walkthrough::Walkthrough(const assets::Scene& scene, const XrRunOptions& options)
    : scene_(scene), options_(options), buildings_(scene.buildings), trace_(options.trace_path) {
  render_scale_ = options_.render_scale.automatic ? budget_.scale() : options_.render_scale.fixed;
  printed_scale_ = render_scale_;
  load_user_settings();
}

Walkthrough::~Walkthrough() {
  destroy_session();
  spectator_.reset();
  vulkan_.reset();  // the context, then the device and instance
  runtime_.reset();
}

Result<XrRunReport> Walkthrough::run() {
  WIFIXR_TRY(prepare_volume());
  auto runtime = create_xr_runtime(options_.print_progress);
  WIFIXR_TRY(runtime);
  runtime_.emplace(std::move(runtime).value());
  report_.runtime_name = runtime_->name;
  spectator_wanted_ = spectator_wanted(options_.spectator, std::getenv("DISPLAY"), runtime_->name);
  auto vulkan = create_vulkan_through_runtime(*runtime_, options_.validation, options_.print_progress,
                                              spectator_wanted_);
  WIFIXR_TRY(vulkan);
  vulkan_.emplace(std::move(vulkan).value());
  if (spectator_wanted_ && !vulkan_->window_system) {
    std::cerr << "warning: no spectator window: this Vulkan driver or device has no X11 window-system "
                 "extensions\n";
    spectator_wanted_ = false;
  }
  WIFIXR_TRY(create_session());
  WIFIXR_TRY(frame_loop());
  report_.validation_errors = vulkan_->context->validation().errors;
  report_.render_scale = render_scale_;
  if (spectator_) report_.spectator_frames = spectator_->frames_presented();
  if (auto written = trace_.write(); !written.ok()) return xr_fail(written.error().message());
  return report_;
}

Status Walkthrough::prepare_volume() {
  auto volume = default_scene_volume(scene_);
  if (!volume.ok()) return xr_fail(volume.error().message());
  volume_ = std::move(volume).value();
  if (!options_.ptf_mix.empty())
    if (auto mixed = ptf::apply_ptf_list(volume_.params, options_.ptf_mix); !mixed.ok())
      return xr_fail(mixed.error().message());
  PlannerSessionOptions po;
  po.background = !options_.planner_in_frame;
  planner_ = std::make_unique<PlannerSession>(scene_, volume_.layers, std::move(po));
  open_review();
  if (options_.print_progress)
    std::cout << "WiFi volume: " << volume_.layers.networks.size() << " networks, " << volume_.source << "\n";
  return Ok{};
}

Status Walkthrough::create_session() {
  live_ = std::make_unique<LiveSession>();
  LiveSession& live = *live_;
  const XrGraphicsBindingVulkan2KHR binding = vulkan_->session_binding();
  XrSessionCreateInfo sci{XR_TYPE_SESSION_CREATE_INFO};
  sci.next = &binding;
  sci.systemId = runtime_->system;
  XR_TRY(xrCreateSession(runtime_->instance.get(), &sci, live.session.receive()));
  XrReferenceSpaceType type = XR_REFERENCE_SPACE_TYPE_LOCAL;
  WIFIXR_TRY(create_spaces(live, type));
  if (!locomotion_) {
    // LOCAL's origin is at the head, STAGE's on the floor: lift LOCAL to a standing eye height.
    StageFrame start;
    start.origin_enu_m = start_position_enu();
    if (type == XR_REFERENCE_SPACE_TYPE_LOCAL) start.origin_enu_m.z += 1.7f;
    const glm::vec3 centre = 0.5f * (scene_.buildings.bounds.min + scene_.buildings.bounds.max);
    locomotion_ = std::make_unique<Locomotion>(start, &buildings_, glm::vec3(centre.x, centre.y, 0.0f));
  }
  stage_ = locomotion_->stage();
  auto input = XrInput::create(runtime_->instance.get(), live.session.get());
  WIFIXR_TRY(input);
  live.input = std::move(input).value();

  auto swapchains = EyeSwapchains::create(live.session.get(), *vulkan_->context, runtime_->views,
                                          options_.stereo, options_.print_progress);
  WIFIXR_TRY(swapchains);
  live.swapchains.emplace(std::move(swapchains).value());
  report_.stereo_path = live.swapchains->multiview() ? "multiview" : "per-view";
  if (options_.print_progress) {
    std::cout << "Render size: " << render_size_text();
    if (options_.render_scale.automatic)
      std::cout << " (render scale auto: from " << budget_.scale() << ", floor " << budget_.options().floor
                << ", held under the runtime's predicted display period)";
    else
      std::cout << " (render scale " << render_scale_ << ")";
    std::cout << std::endl;
  }
  return create_renderers(live);
}

Status Walkthrough::create_spaces(LiveSession& live, XrReferenceSpaceType& type) {
  std::uint32_t n = 0;
  XR_TRY(xrEnumerateReferenceSpaces(live.session.get(), 0, &n, nullptr));
  std::vector<XrReferenceSpaceType> spaces(n);
  XR_TRY(xrEnumerateReferenceSpaces(live.session.get(), n, &n, spaces.data()));
  type = XR_REFERENCE_SPACE_TYPE_LOCAL;
  for (auto s : spaces)
    if (s == XR_REFERENCE_SPACE_TYPE_STAGE) type = s;
  XrReferenceSpaceCreateInfo rci{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  rci.referenceSpaceType = type;
  rci.poseInReferenceSpace.orientation.w = 1.0f;
  XR_TRY(xrCreateReferenceSpace(live.session.get(), &rci, live.app_space.receive()));
  rci.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_VIEW;
  XR_TRY(xrCreateReferenceSpace(live.session.get(), &rci, live.view_space.receive()));
  return Ok{};
}

Status Walkthrough::create_renderers(LiveSession& live) {
  render::VulkanContext& ctx = *vulkan_->context;
  const VkFormat color_format = live.swapchains->color_format();
  live.renderer = std::make_unique<render::SceneRenderer>(ctx, scene_, color_format, VK_FORMAT_D32_SFLOAT);
  render::VolumeOptions vo;
  vo.color_format = color_format;
  auto volume_renderer = render::VolumeRenderer::create(ctx, volume_.layers, vo);
  if (!volume_renderer.ok()) return xr_fail(volume_renderer.error().message());
  live.volume_renderer = std::move(volume_renderer).value();
  live.slice = std::make_unique<render::SliceRenderer>(ctx, color_format, VK_FORMAT_D32_SFLOAT);
  live.frames = std::make_unique<render::FrameRing>(ctx, 2);
  live.panel = std::make_unique<PanelController>(ctx, color_format, VK_FORMAT_D32_SFLOAT,
                                                 live.frames->frames_in_flight(), volume_.layers, buildings_,
                                                 scene_.frame, planner_.get());
  live.user_ptf =
      SceneUserPtf::create(scene_.manifest.user_ptf, default_ptf_values_file(),  // user PTF hook (issue 7)
                           !options_.ptf_in_frame);
  if (live.user_ptf) live.panel->set_ptf_library(&live.user_ptf->library());  // its "PTF files" tab
  live.panel->set_review(review_context());                                   // the Review tab
  live.panel->set_comfort_tab(&comfort_tab_);
  live.comfort = std::make_unique<render::ComfortRenderer>(ctx, color_format);
  open_spectator();
  return Ok{};
}

void Walkthrough::destroy_session() {
  if (!live_) return;
  if (vulkan_ && vulkan_->context) vkDeviceWaitIdle(vulkan_->context->device());
  live_.reset();
}

Result<bool> Walkthrough::poll_events() {
  XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
  for (;;) {
    const XrResult polled = xrPollEvent(runtime_->instance.get(), &event);
    if (XR_FAILED(polled)) return xr_call_error(polled, "xrPollEvent", __FILE__, __LINE__);
    if (polled != XR_SUCCESS) return true;  // XR_EVENT_UNAVAILABLE: the queue is empty
    if (event.type == XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING)
      return xr_fail("the OpenXR runtime is going away (instance loss pending)");
    if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
      auto go_on = on_state_changed(reinterpret_cast<const XrEventDataSessionStateChanged&>(event).state);
      if (!go_on.ok() || !*go_on) return go_on;
    }
    event = {XR_TYPE_EVENT_DATA_BUFFER};
  }
}

Result<bool> Walkthrough::on_state_changed(XrSessionState state) {
  report_.states.push_back(state);
  switch (state) {
    case XR_SESSION_STATE_READY: {
      XrSessionBeginInfo bi{XR_TYPE_SESSION_BEGIN_INFO};
      bi.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
      XR_TRY(xrBeginSession(live_->session.get(), &bi));
      running_ = true;
      return true;
    }
    case XR_SESSION_STATE_STOPPING: {
      // A session lost while stopping ends with LOSS_PENDING, the next event: not an error.
      if (const XrResult r = xrEndSession(live_->session.get()); XR_FAILED(r) && r != XR_ERROR_SESSION_LOST)
        return xr_call_error(r, "xrEndSession", __FILE__, __LINE__);
      running_ = false;
      return true;
    }
    case XR_SESSION_STATE_EXITING:
      return false;
    case XR_SESSION_STATE_LOSS_PENDING:
      return on_session_lost();
    default:
      return true;
  }
}

// The runtime lost the device (headset unplugged): rebuild the session from scratch, a bounded
// number of times, so a runtime that keeps losing it cannot loop forever. Lost once --frames
// were rendered: the run is done.
Result<bool> Walkthrough::on_session_lost() {
  running_ = false;
  if (options_.max_frames && report_.frames_rendered >= options_.max_frames) {
    destroy_session();
    return false;
  }
  if (report_.sessions_recreated >= options_.max_session_recreations)
    return xr_fail("the OpenXR session was lost " + std::to_string(report_.sessions_recreated + 1) +
                   " times (after " + std::to_string(report_.frames_rendered) +
                   " rendered frames); giving up after " + std::to_string(options_.max_session_recreations) +
                   " recreations");
  ++report_.sessions_recreated;
  if (options_.print_progress) std::cout << "OpenXR session lost; recreating it\n";
  destroy_session();
  WIFIXR_TRY(create_session());
  return true;
}

Result<XrRunReport> run_xr_walkthrough(const assets::Scene& scene, const XrRunOptions& options) {
  // The renderers report Vulkan failures by throwing (render/vk_check.hpp); everything else
  // comes back as a Result.
  try {
    Walkthrough walkthrough(scene, options);
    return walkthrough.run();
  } catch (const render::VulkanError& e) {
    return fail("vulkan", e.what());
  } catch (const std::exception& e) {
    return fail("openxr", e.what());
  }
}

}  // namespace wifixr::app
