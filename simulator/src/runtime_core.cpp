// @brief Shared runtime state: handle table, paths, events, session states, tracking, teardown.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "api_util.hpp"
#include "compositor.hpp"
#include "pose_math.hpp"
#include "window.hpp"

namespace wifixr::sim {
namespace {

std::unordered_map<uint64_t, Object*>& handles() {
  static std::unordered_map<uint64_t, Object*> table;
  return table;
}

struct PathTable {
  std::vector<std::string> names;  // XrPath value i+1 -> names[i]
  std::unordered_map<std::string, XrPath> ids;
};

PathTable& paths() {
  static PathTable t;
  return t;
}

}  // namespace

Session::~Session() = default;

void print_error(const char* fn, const std::string& what) {
  std::fprintf(stderr, "wifixr_simulator: %s: %s\n", fn, what.c_str());
}

std::recursive_mutex& big_lock() {
  static std::recursive_mutex m;
  return m;
}

void register_handle(Object* o) {
  handles()[raw(o)] = o;
}
void unregister_handle(Object* o) {
  handles().erase(raw(o));
}

Object* find_handle(uint64_t h, ObjType t) {
  auto it = handles().find(h);
  if (it == handles().end() || it->second->type != t) return nullptr;
  return it->second;
}

bool path_syntax_ok(const char* s) {
  // Well-formed path: '/'-separated non-empty components of [a-z0-9-_.], not "." or "..".
  if (!s || s[0] != '/') return false;
  size_t len = std::strlen(s);
  if (len >= XR_MAX_PATH_LENGTH || s[len - 1] == '/') return false;
  size_t comp_start = 1;
  for (size_t i = 1; i <= len; ++i) {
    char c = s[i];
    if (c == '/' || c == '\0') {
      size_t n = i - comp_start;
      if (n == 0) return false;
      if ((n == 1 && s[comp_start] == '.') || (n == 2 && s[comp_start] == '.' && s[comp_start + 1] == '.'))
        return false;
      comp_start = i + 1;
      continue;
    }
    bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
    if (!ok) return false;
  }
  return true;
}

XrPath intern_path(const std::string& s) {
  auto& t = paths();
  auto it = t.ids.find(s);
  if (it != t.ids.end()) return it->second;
  t.names.push_back(s);
  XrPath id = t.names.size();
  t.ids.emplace(s, id);
  return id;
}

bool path_string(XrPath p, std::string& out) {
  auto& t = paths();
  if (p == XR_NULL_PATH || p > t.names.size()) return false;
  out = t.names[p - 1];
  return true;
}

XrResult two_call_string(uint32_t capacity, uint32_t* count, char* out, const std::string& s) {
  if (!count) return XR_ERROR_VALIDATION_FAILURE;
  *count = static_cast<uint32_t>(s.size() + 1);
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < s.size() + 1) return XR_ERROR_SIZE_INSUFFICIENT;
  if (!out) return XR_ERROR_VALIDATION_FAILURE;
  std::memcpy(out, s.c_str(), s.size() + 1);
  return XR_SUCCESS;
}

XrTime now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return XrTime(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void push_event(Instance& inst, const XrEventDataBuffer& ev) {
  inst.events.push_back(ev);
}

void set_session_state(Session& s, XrSessionState st) {
  s.state = st;
  XrEventDataBuffer buf{XR_TYPE_EVENT_DATA_BUFFER};
  auto* ev = reinterpret_cast<XrEventDataSessionStateChanged*>(&buf);
  ev->type = XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED;
  ev->next = nullptr;
  ev->session = reinterpret_cast<XrSession>(&s);
  ev->state = st;
  ev->time = now_ns();
  push_event(*s.instance, buf);
}

void begin_exit(Session& s) {
  s.exit_requested = true;
  if (s.state == XR_SESSION_STATE_FOCUSED) set_session_state(s, XR_SESSION_STATE_VISIBLE);
  if (s.state == XR_SESSION_STATE_VISIBLE) set_session_state(s, XR_SESSION_STATE_SYNCHRONIZED);
  // STOPPING only follows SYNCHRONIZED: a begun session still READY (no frame waited yet) passes
  // through SYNCHRONIZED first.
  if (s.state == XR_SESSION_STATE_READY && s.running) {
    set_session_state(s, XR_SESSION_STATE_SYNCHRONIZED);
    s.sync_sent = true;
  }
  if (s.state == XR_SESSION_STATE_SYNCHRONIZED) set_session_state(s, XR_SESSION_STATE_STOPPING);
}

XrPosef head_pose_stage(const Session& s) {
  XrPosef h = s.tracked.head_pose_stage;
  h.position = vec_add(h.position, s.window_input.head_offset.position);
  h.orientation = quat_normalized(quat_mul(s.window_input.head_offset.orientation, h.orientation));
  return h;
}

XrPosef eye_pose_stage(const Session& s, int eye) {
  XrPosef offset = pose_identity();
  float half = static_cast<float>(s.instance->config.ipd_m * 0.5);
  offset.position.x = eye == 0 ? -half : half;
  return pose_mul(head_pose_stage(s), offset);
}

XrPosef space_in_stage(const Session& s, const Space& sp, bool& valid) {
  valid = true;
  if (sp.is_action) {
    auto* a = lookup<Action>(raw(sp.action), ObjType::kAction);
    XrPosef base{};
    if (!a || !action_pose(s, *a, sp.subaction, base)) {
      valid = false;
      return pose_identity();
    }
    return pose_mul(base, sp.offset);
  }
  switch (sp.ref_type) {
    case XR_REFERENCE_SPACE_TYPE_VIEW:
      return pose_mul(head_pose_stage(s), sp.offset);
    case XR_REFERENCE_SPACE_TYPE_LOCAL:
      return pose_mul(s.local_in_stage, sp.offset);
    default:
      return sp.offset;
  }
}

void update_tracking(Session& s, XrTime t) {
  const Instance& inst = *s.instance;
  if (inst.script.empty()) {
    s.tracked = s.rest;
  } else {
    if (inst.config.script_timing == ScriptTiming::kPerFrame) {
      size_t i = std::min<uint64_t>(s.frames_waited, inst.script.size() - 1);
      s.tracked = inst.script[i].state;
    } else {
      double since = s.first_display_time ? double(t - s.first_display_time) * 1e-9 : 0.0;
      s.tracked = sample_by_time(inst.script, since);
    }
  }
}

TrackedState rest_state(const SimConfig& c) {
  TrackedState t{};
  t.head_pose_stage = pose_identity();
  t.head_pose_stage.position = {0.0f, float(c.eye_height_m), 0.0f};
  for (int h = 0; h < 2; ++h) {
    t.hands[h].grip_pose_stage = pose_identity();
    t.hands[h].grip_pose_stage.position = {h == 0 ? -0.2f : 0.2f, float(c.eye_height_m) - 0.4f, -0.35f};
  }
  return t;
}

void destroy_space(Space* sp) {
  if (sp->session) sp->session->spaces.erase(sp);
  unregister_handle(sp);
  delete sp;
}

void destroy_swapchain(Swapchain* sc) {
  Session& s = *sc->session;
  // Our own copies/presents may still read the images; the application's work is its own concern.
  if (s.capture) s.capture->drain();
  if (s.window) s.window->wait_idle();
  for (auto& o : s.gpu.one_shots) s.gpu.vk.vkWaitForFences(s.gpu.vk.device, 1, &o.fence, VK_TRUE, UINT64_MAX);
  for (auto& img : sc->images) {
    s.gpu.vk.vkDestroyImage(s.gpu.vk.device, img.image, nullptr);
    s.gpu.vk.vkFreeMemory(s.gpu.vk.device, img.memory, nullptr);
  }
  s.swapchains.erase(sc);
  unregister_handle(sc);
  delete sc;
}

void destroy_session(Session* s) {
  s->compositors.clear();  // they observe the capture writer and the window
  s->capture.reset();      // drains pending writes
  s->window.reset();
  while (!s->swapchains.empty()) destroy_swapchain(*s->swapchains.begin());
  while (!s->spaces.empty()) destroy_space(*s->spaces.begin());
  for (auto& o : s->gpu.one_shots) {
    s->gpu.vk.vkWaitForFences(s->gpu.vk.device, 1, &o.fence, VK_TRUE, UINT64_MAX);
    s->gpu.vk.vkDestroyFence(s->gpu.vk.device, o.fence, nullptr);
  }
  if (s->gpu.pool) s->gpu.vk.vkDestroyCommandPool(s->gpu.vk.device, s->gpu.pool, nullptr);
  s->instance->sessions.erase(s);
  // Drop queued events that name this session: the handle is about to dangle.
  auto& evs = s->instance->events;
  for (auto it = evs.begin(); it != evs.end();) {
    auto* st = reinterpret_cast<const XrEventDataSessionStateChanged*>(&*it);
    if (st->type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED &&
        st->session == reinterpret_cast<XrSession>(s)) {
      it = evs.erase(it);
    } else if (it->type == XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED &&
               reinterpret_cast<const XrEventDataInteractionProfileChanged*>(&*it)->session ==
                   reinterpret_cast<XrSession>(s)) {
      it = evs.erase(it);
    } else {
      ++it;
    }
  }
  unregister_handle(s);
  delete s;
}

void destroy_action(Action* a) {
  if (a->set) {
    auto& v = a->set->actions;
    v.erase(std::remove(v.begin(), v.end(), a), v.end());
  }
  if (a->set && a->set->instance)
    for (Session* s : a->set->instance->sessions)
      for (auto it = s->action_states.begin(); it != s->action_states.end();)
        it = it->first.first == a ? s->action_states.erase(it) : std::next(it);
  unregister_handle(a);
  delete a;
}

void destroy_action_set(ActionSet* as) {
  while (!as->actions.empty()) destroy_action(as->actions.back());
  if (as->instance)
    for (Session* s : as->instance->sessions) {
      auto& v = s->attached_sets;
      v.erase(std::remove(v.begin(), v.end(), as), v.end());
    }
  if (as->instance) as->instance->action_sets.erase(as);
  unregister_handle(as);
  delete as;
}

}  // namespace wifixr::sim
