// @brief Frame loop: xrWaitFrame pacing, xrBeginFrame/xrEndFrame with layer validation, capture, window.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstring>
#include <sstream>
#include <thread>

#include "api.hpp"
#include "api_util.hpp"
#include "pose_math.hpp"
#include "window.hpp"

namespace wifixr::sim {
namespace {

// nearZ/farZ may be +infinity (reversed, infinite-far depth); JSON has no infinity, so it is
// written as the string "inf" ("-inf", "nan").
std::string json_depth_z(float z) {
  if (std::isfinite(z)) {
    std::ostringstream o;
    o << z;
    return o.str();
  }
  return std::isnan(z) ? "\"nan\"" : (z > 0 ? "\"inf\"" : "\"-inf\"");
}

Session* get_session(XrSession h) {
  return lookup<Session>(raw(h), ObjType::session);
}

XrDuration period_ns(const Session& s) {
  return XrDuration(std::llround(1e9 / s.instance->config.refresh_hz));
}

// Applies the desktop window's keys and mouse to the head/controllers for one frame of `dt_s`.
void apply_window_input(Session& s, double dt_s) {
  WindowInput in = s.window->poll();
  if (in.quit && s.running && !s.exit_requested) begin_exit(s);
  if (in.cycle_mouse_target) s.mouse_target = (s.mouse_target + 1) % 3;
  const float look = 0.004f;  // radians per pixel
  if (s.mouse_target == 0) {
    s.window_yaw_rad -= in.mouse_dx * look;
    s.window_pitch_rad = std::clamp(s.window_pitch_rad - in.mouse_dy * look, -1.5f, 1.5f);
  } else {
    int h = s.mouse_target - 1;
    s.hand_yaw_rad[h] -= in.mouse_dx * look;
    s.hand_pitch_rad[h] = std::clamp(s.hand_pitch_rad[h] - in.mouse_dy * look, -1.5f, 1.5f);
  }
  s.window_offset.orientation =
      quat_mul(quat_axis_angle({0, 1, 0}, s.window_yaw_rad), quat_axis_angle({1, 0, 0}, s.window_pitch_rad));
  // Move in the head's yaw frame (forward is -z).
  const float speed = 1.5f * float(dt_s);
  XrQuaternionf yaw = quat_axis_angle({0, 1, 0}, s.window_yaw_rad);
  XrVector3f step = quat_rotate(yaw, {in.move_right * speed, in.move_up * speed, in.move_back * speed});
  s.window_offset.position = vec_add(s.window_offset.position, step);
  for (int h = 0; h < 2; ++h) {
    HandInput& dst = s.tracked.hands[h];
    const HandInput& k = in.hands[h];
    dst.trigger = std::max(dst.trigger, k.trigger);
    dst.squeeze = std::max(dst.squeeze, k.squeeze);
    if (k.stick.x != 0 || k.stick.y != 0) dst.stick = k.stick;
    dst.select |= k.select;
    dst.menu |= k.menu;
    dst.a |= k.a;
    dst.b |= k.b;
    dst.x |= k.x;
    dst.y |= k.y;
    // Controllers follow the head's window offset, then their own mouse pointing.
    XrPosef& grip = dst.grip_pose_stage;
    grip.position = vec_add(quat_rotate(yaw, grip.position), s.window_offset.position);
    grip.orientation = quat_normalized(
        quat_mul(quat_mul(yaw, grip.orientation), quat_mul(quat_axis_angle({0, 1, 0}, s.hand_yaw_rad[h]),
                                                           quat_axis_angle({1, 0, 0}, s.hand_pitch_rad[h]))));
  }
}

void json_pose(std::ostringstream& os, const XrPosef& p) {
  os << "{\"position_m\":[" << p.position.x << "," << p.position.y << "," << p.position.z
     << "],\"orientation_xyzw\":[" << p.orientation.x << "," << p.orientation.y << "," << p.orientation.z
     << "," << p.orientation.w << "]}";
}

void json_fov(std::ostringstream& os, const XrFovf& f) {
  os << "{\"left\":" << f.angleLeft << ",\"right\":" << f.angleRight << ",\"up\":" << f.angleUp
     << ",\"down\":" << f.angleDown << "}";
}

void json_rect(std::ostringstream& os, const XrRect2Di& r) {
  os << "{\"x\":" << r.offset.x << ",\"y\":" << r.offset.y << ",\"width\":" << r.extent.width
     << ",\"height\":" << r.extent.height << "}";
}

const char* space_name(const Space& sp) {
  if (sp.is_action) return "action";
  switch (sp.ref_type) {
    case XR_REFERENCE_SPACE_TYPE_VIEW:
      return "view";
    case XR_REFERENCE_SPACE_TYPE_LOCAL:
      return "local";
    default:
      return "stage";
  }
}

XrResult check_sub_image(const XrSwapchainSubImage& si, Swapchain*& sc) {
  sc = lookup<Swapchain>(raw(si.swapchain), ObjType::swapchain);
  if (!sc) return XR_ERROR_HANDLE_INVALID;
  if (sc->last_released < 0) return XR_ERROR_LAYER_INVALID;
  const XrRect2Di& r = si.imageRect;
  if (r.offset.x < 0 || r.offset.y < 0 || r.extent.width <= 0 || r.extent.height <= 0 ||
      int64_t(r.offset.x) + r.extent.width > int64_t(sc->info.width) ||
      int64_t(r.offset.y) + r.extent.height > int64_t(sc->info.height))
    return XR_ERROR_SWAPCHAIN_RECT_INVALID;
  if (si.imageArrayIndex >= sc->info.arraySize) return XR_ERROR_VALIDATION_FAILURE;
  return XR_SUCCESS;
}

std::string frame_file(const std::string& dir, uint64_t frame, const char* suffix) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06" PRIu64 "%s", frame, suffix);
  return dir + "/" + name;
}

bool capture_this_frame(const SimConfig& c, uint64_t frame) {
  if (c.capture_dir.empty()) return false;
  if (c.capture_every > 0 && frame % c.capture_every == 0) return true;
  for (uint64_t f : c.capture_frames)
    if (f == frame) return true;
  return false;
}

}  // namespace

XrResult xrWaitFrame(XrSession session, const XrFrameWaitInfo* info, XrFrameState* state) {
  return SIM_GUARD("xrWaitFrame") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if ((info && info->type != XR_TYPE_FRAME_WAIT_INFO) || bad_struct(state, XR_TYPE_FRAME_STATE))
      return XR_ERROR_VALIDATION_FAILURE;
    if (s->lost) return XR_ERROR_SESSION_LOST;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    // A second wait blocks until the previous waited frame has begun (spec: xrWaitFrame).
    s->frame_cv.wait(lock, [&] { return s->waits_pending == 0 || !s->running; });
    if (!get_session(session) || !s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    const XrDuration period = period_ns(*s);
    const XrTime now = now_ns();
    XrTime display = s->last_display_time ? s->last_display_time + period : now + period;
    if (s->instance->config.pacing == Pacing::clock) {
      while (display <= now) display += period;  // skipped frames stay on the period grid
      XrTime wake = display - period;
      if (wake > now) {
        lock.unlock();
        std::this_thread::sleep_for(std::chrono::nanoseconds(wake - now));
        lock.lock();
        if (!get_session(session) || !s->running) return XR_ERROR_SESSION_NOT_RUNNING;
      }
    }
    if (s->first_display_time == 0) s->first_display_time = display;
    s->last_display_time = display;
    update_tracking(*s, display);
    if (s->window) apply_window_input(*s, double(period) * 1e-9);
    if (!s->sync_sent && s->state == XR_SESSION_STATE_READY && !s->exit_requested) {
      set_session_state(*s, XR_SESSION_STATE_SYNCHRONIZED);
      s->sync_sent = true;
    }
    state->predictedDisplayTime = display;
    state->predictedDisplayPeriod = period;
    state->shouldRender =
        (s->state == XR_SESSION_STATE_VISIBLE || s->state == XR_SESSION_STATE_FOCUSED) ? XR_TRUE : XR_FALSE;
    s->frames_waited++;
    s->waits_pending = 1;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrBeginFrame(XrSession session, const XrFrameBeginInfo* info) {
  return SIM_GUARD("xrBeginFrame") {
    (void)lock;
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (info && info->type != XR_TYPE_FRAME_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (s->lost) return XR_ERROR_SESSION_LOST;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    if (s->waits_pending == 0) return XR_ERROR_CALL_ORDER_INVALID;
    s->waits_pending = 0;
    s->frame_cv.notify_all();
    if (s->frame_begun) return XR_FRAME_DISCARDED;  // the previous begun frame is dropped
    s->frame_begun = true;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrEndFrame(XrSession session, const XrFrameEndInfo* info) {
  return SIM_GUARD("xrEndFrame") {
    (void)lock;
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_FRAME_END_INFO)) return XR_ERROR_VALIDATION_FAILURE;
    if (s->lost) return XR_ERROR_SESSION_LOST;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    if (!s->frame_begun) return XR_ERROR_CALL_ORDER_INVALID;
    if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
    if (info->environmentBlendMode != XR_ENVIRONMENT_BLEND_MODE_OPAQUE)
      return XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
    if (info->layerCount > XR_MIN_COMPOSITION_LAYERS_SUPPORTED) return XR_ERROR_LAYER_LIMIT_EXCEEDED;
    if (info->layerCount > 0 && !info->layers) return XR_ERROR_VALIDATION_FAILURE;
    const bool depth_ext = s->instance->has(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);

    // Validate every layer before acting on any.
    for (uint32_t i = 0; i < info->layerCount; ++i) {
      const XrCompositionLayerBaseHeader* l = info->layers[i];
      if (!l) return XR_ERROR_LAYER_INVALID;
      if (!lookup<Space>(raw(l->space), ObjType::space)) return XR_ERROR_HANDLE_INVALID;
      if (l->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION) {
        auto* p = reinterpret_cast<const XrCompositionLayerProjection*>(l);
        if (p->viewCount != 2 || !p->views) return XR_ERROR_VALIDATION_FAILURE;
        for (uint32_t v = 0; v < 2; ++v) {
          const XrCompositionLayerProjectionView& pv = p->views[v];
          if (pv.type != XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
          if (!quat_is_unit(pv.pose.orientation)) return XR_ERROR_POSE_INVALID;
          Swapchain* sc = nullptr;
          if (XrResult r = check_sub_image(pv.subImage, sc); r != XR_SUCCESS) return r;
          for (auto* n = static_cast<const XrBaseInStructure*>(pv.next); n; n = n->next) {
            if (n->type != XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR) continue;
            if (!depth_ext) return XR_ERROR_VALIDATION_FAILURE;
            auto* d = reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(n);
            Swapchain* dsc = nullptr;
            if (XrResult r = check_sub_image(d->subImage, dsc); r != XR_SUCCESS) return r;
            if (!dsc->depth) return XR_ERROR_VALIDATION_FAILURE;
            if (d->minDepth < 0 || d->maxDepth > 1 || d->minDepth > d->maxDepth)
              return XR_ERROR_VALIDATION_FAILURE;
          }
        }
      } else if (l->type == XR_TYPE_COMPOSITION_LAYER_QUAD) {
        auto* q = reinterpret_cast<const XrCompositionLayerQuad*>(l);
        if (!quat_is_unit(q->pose.orientation)) return XR_ERROR_POSE_INVALID;
        Swapchain* sc = nullptr;
        if (XrResult r = check_sub_image(q->subImage, sc); r != XR_SUCCESS) return r;
        if (q->eyeVisibility > XR_EYE_VISIBILITY_RIGHT) return XR_ERROR_VALIDATION_FAILURE;
      } else {
        return XR_ERROR_LAYER_INVALID;
      }
    }

    const uint64_t frame = s->frames_ended;
    const SimConfig& cfg = s->instance->config;
    std::array<EyeImage, 2> eyes{};
    std::vector<CaptureCopy> copies;
    const bool capture = s->capture && capture_this_frame(cfg, frame);
    std::ostringstream js;
    js.precision(9);
    js << "{\"frame\":" << frame << ",\"display_time_ns\":" << info->displayTime
       << ",\"display_period_ns\":" << period_ns(*s)
       << ",\"environment_blend_mode\":\"opaque\",\"head_pose_stage\":";
    json_pose(js, head_pose_stage(*s));
    js << ",\"runtime_eye_poses_stage\":[";
    for (int e = 0; e < 2; ++e) {
      js << (e ? "," : "");
      json_pose(js, eye_pose_stage(*s, e));
    }
    js << "],\"layers\":[";
    bool first_projection = true;
    for (uint32_t i = 0; i < info->layerCount; ++i) {
      const XrCompositionLayerBaseHeader* l = info->layers[i];
      const Space& sp = *lookup<Space>(raw(l->space), ObjType::space);
      js << (i ? "," : "") << "{\"space\":\"" << space_name(sp) << "\",\"layer_flags\":" << l->layerFlags;
      if (l->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION) {
        auto* p = reinterpret_cast<const XrCompositionLayerProjection*>(l);
        js << ",\"type\":\"projection\",\"views\":[";
        for (uint32_t v = 0; v < 2; ++v) {
          const XrCompositionLayerProjectionView& pv = p->views[v];
          Swapchain* sc = lookup<Swapchain>(raw(pv.subImage.swapchain), ObjType::swapchain);
          const char* eye = v == 0 ? "left" : "right";
          const uint32_t image_index = uint32_t(sc->last_released);
          js << (v ? "," : "") << "{\"eye\":\"" << eye << "\",\"pose\":";
          json_pose(js, pv.pose);
          js << ",\"fov_rad\":";
          json_fov(js, pv.fov);
          js << ",\"swapchain\":{\"format\":" << sc->info.format << ",\"width\":" << sc->info.width
             << ",\"height\":" << sc->info.height << ",\"array_size\":" << sc->info.arraySize
             << "},\"image_index\":" << image_index
             << ",\"image_array_index\":" << pv.subImage.imageArrayIndex << ",\"image_rect\":";
          json_rect(js, pv.subImage.imageRect);
          if (first_projection) {
            eyes[v] = {sc->images[image_index].image,      sc->format,
                       pv.subImage.imageArrayIndex,        pv.subImage.imageRect.offset.x,
                       pv.subImage.imageRect.offset.y,     pv.subImage.imageRect.extent.width,
                       pv.subImage.imageRect.extent.height};
          }
          if (capture && first_projection) {
            std::string png = frame_file(cfg.capture_dir, frame, v == 0 ? "_left.png" : "_right.png");
            copies.push_back({sc->images[image_index].image, sc->format,
                              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, pv.subImage.imageArrayIndex,
                              pv.subImage.imageRect, png});
            js << ",\"png\":\"" << png.substr(cfg.capture_dir.size() + 1) << "\"";
          }
          for (auto* n = static_cast<const XrBaseInStructure*>(pv.next); n; n = n->next) {
            if (n->type != XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR) continue;
            auto* d = reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(n);
            Swapchain* dsc = lookup<Swapchain>(raw(d->subImage.swapchain), ObjType::swapchain);
            js << ",\"depth\":{\"min_depth\":" << d->minDepth << ",\"max_depth\":" << d->maxDepth
               << ",\"near_z\":" << json_depth_z(d->nearZ) << ",\"far_z\":" << json_depth_z(d->farZ)
               << ",\"format\":" << dsc->info.format
               << ",\"image_rect\":";
            json_rect(js, d->subImage.imageRect);
            if (capture && first_projection && CaptureWriter::supports(dsc->format)) {
              std::string png =
                  frame_file(cfg.capture_dir, frame, v == 0 ? "_left_depth.png" : "_right_depth.png");
              copies.push_back({dsc->images[size_t(dsc->last_released)].image, dsc->format,
                                VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, d->subImage.imageArrayIndex,
                                d->subImage.imageRect, png});
              js << ",\"png\":\"" << png.substr(cfg.capture_dir.size() + 1) << "\"";
            }
            js << "}";
          }
          js << "}";
        }
        js << "]";
        first_projection = false;
      } else {
        auto* q = reinterpret_cast<const XrCompositionLayerQuad*>(l);
        static const char* vis[] = {"both", "left", "right"};
        js << ",\"type\":\"quad\",\"eye_visibility\":\"" << vis[q->eyeVisibility] << "\",\"pose\":";
        json_pose(js, q->pose);
        js << ",\"size_m\":[" << q->size.width << "," << q->size.height
           << "],\"image_array_index\":" << q->subImage.imageArrayIndex << ",\"image_rect\":";
        json_rect(js, q->subImage.imageRect);
        js << "}";
        continue;
      }
      js << "}";
    }
    js << "]}\n";

    if (capture) {
      std::string error;
      if (!s->capture->submit(std::move(copies), frame_file(cfg.capture_dir, frame, ".json"), js.str(),
                              error))
        print_error("xrEndFrame", "capture: " + error);
    }
    if (s->window) {
      std::string error;
      if (!s->window->present(eyes, error)) print_error("xrEndFrame", "window: " + error);
    }

    s->frame_begun = false;
    s->frames_ended++;
    if (s->state == XR_SESSION_STATE_SYNCHRONIZED && !s->visible_sent && !s->exit_requested) {
      set_session_state(*s, XR_SESSION_STATE_VISIBLE);
      set_session_state(*s, XR_SESSION_STATE_FOCUSED);
      s->visible_sent = true;
    }
    if (cfg.lose_after_frames && s->frames_ended >= cfg.lose_after_frames) {
      set_session_state(*s, XR_SESSION_STATE_LOSS_PENDING);
      s->lost = true;
      s->frame_cv.notify_all();
      return XR_SESSION_LOSS_PENDING;
    }
    const bool frames_done = cfg.exit_after_frames && s->frames_ended >= cfg.exit_after_frames;
    const bool time_done =
        cfg.exit_after_s > 0 && double(info->displayTime - s->first_display_time) * 1e-9 >= cfg.exit_after_s;
    if ((frames_done || time_done) && !s->exit_requested) begin_exit(*s);
    return XR_SUCCESS;
  }
  SIM_END;
}

}  // namespace wifixr::sim
