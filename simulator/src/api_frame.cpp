// @brief Frame loop: xrWaitFrame pacing, xrBeginFrame, xrEndFrame (validation, then the compositors).
#include <algorithm>
#include <cmath>
#include <thread>

#include "api.hpp"
#include "api_util.hpp"
#include "compositor.hpp"
#include "frame_validation.hpp"
#include "pose_math.hpp"
#include "window.hpp"

namespace wifixr::sim {
namespace {

XrDuration period_ns(const Session& s) {
  return XrDuration(std::llround(1e9 / s.instance->config.refresh_hz));
}

// Applies the desktop window's keys and mouse to the head/controllers for one frame of `dt_s`.
void apply_window_input(Session& s, double dt_s) {
  WindowInput in = s.window->poll();
  WindowInputState& w = s.window_input;
  if (in.quit && s.running && !s.exit_requested) begin_exit(s);
  if (in.cycle_mouse_target) w.mouse_target = (w.mouse_target + 1) % 3;
  const float look = 0.004f;  // radians per pixel
  if (w.mouse_target == 0) {
    w.head_yaw_rad -= in.mouse_dx * look;
    w.head_pitch_rad = std::clamp(w.head_pitch_rad - in.mouse_dy * look, -1.5f, 1.5f);
  } else {
    int h = w.mouse_target - 1;
    w.hand_yaw_rad[h] -= in.mouse_dx * look;
    w.hand_pitch_rad[h] = std::clamp(w.hand_pitch_rad[h] - in.mouse_dy * look, -1.5f, 1.5f);
  }
  w.head_offset.orientation =
      quat_mul(quat_axis_angle({0, 1, 0}, w.head_yaw_rad), quat_axis_angle({1, 0, 0}, w.head_pitch_rad));
  // Move in the head's yaw frame (forward is -z).
  const float speed = 1.5f * float(dt_s);
  XrQuaternionf yaw = quat_axis_angle({0, 1, 0}, w.head_yaw_rad);
  XrVector3f step = quat_rotate(yaw, {in.move_right * speed, in.move_up * speed, in.move_back * speed});
  w.head_offset.position = vec_add(w.head_offset.position, step);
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
    grip.position = vec_add(quat_rotate(yaw, grip.position), w.head_offset.position);
    grip.orientation = quat_normalized(
        quat_mul(quat_mul(yaw, grip.orientation), quat_mul(quat_axis_angle({0, 1, 0}, w.hand_yaw_rad[h]),
                                                           quat_axis_angle({1, 0, 0}, w.hand_pitch_rad[h]))));
  }
}

}  // namespace

XrResult xrWaitFrame(XrSession session, const XrFrameWaitInfo* info, XrFrameState* state) {
  return SIM_GUARD("xrWaitFrame") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if ((info && info->type != XR_TYPE_FRAME_WAIT_INFO) || bad_struct(state, XR_TYPE_FRAME_STATE))
      return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = check_running(*s); r != XR_SUCCESS) return r;
    // A second wait blocks until the previous waited frame has begun (spec: xrWaitFrame).
    s->frame_cv.wait(lock, [&] { return s->waits_pending == 0 || !s->running; });
    if (!get_session(session) || !s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    const XrDuration period = period_ns(*s);
    const XrTime now = now_ns();
    XrTime display = s->last_display_time ? s->last_display_time + period : now + period;
    if (s->instance->config.pacing == Pacing::kClock) {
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
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (info && info->type != XR_TYPE_FRAME_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = check_running(*s); r != XR_SUCCESS) return r;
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
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_FRAME_END_INFO)) return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = check_running(*s); r != XR_SUCCESS) return r;
    if (!s->frame_begun) return XR_ERROR_CALL_ORDER_INVALID;
    if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
    if (info->environmentBlendMode != XR_ENVIRONMENT_BLEND_MODE_OPAQUE)
      return XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
    if (info->layerCount > XR_MIN_COMPOSITION_LAYERS_SUPPORTED) return XR_ERROR_LAYER_LIMIT_EXCEEDED;
    if (info->layerCount > 0 && !info->layers) return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = validate_frame_layers(*s, *info); r != XR_SUCCESS) return r;  // before acting on any

    const SimConfig& cfg = s->instance->config;
    const SessionPoses poses(*s);
    SubmittedFrame submitted;
    submitted.index = s->frames_ended;
    submitted.info = info;
    submitted.period_ns = period_ns(*s);
    submitted.poses = &poses;
    for (auto& compositor : s->compositors) compositor->compose(submitted);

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
