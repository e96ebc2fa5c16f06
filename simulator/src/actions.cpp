// @brief Actions: action sets, suggested bindings checked against the profile table, sync, state, haptics.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "api.hpp"
#include "api_util.hpp"
#include "interaction_profiles.hpp"
#include "pose_math.hpp"

namespace wifixr::sim {
namespace {

const char* kLeft = "/user/hand/left";
const char* kRight = "/user/hand/right";

// Splits "/user/hand/left/input/trigger/value" into hand index and component path.
bool split_binding(const std::string& path, int& hand, std::string& component) {
  std::string user;
  if (!split_user_path(path, user, component)) return false;
  if (user != kLeft && user != kRight) return false;
  hand = user == kLeft ? 0 : 1;
  return true;
}

enum class SourceKind { kBoolean, kFloating, kVector2, kPose, kHaptic };

struct SourceValue {
  SourceKind kind = SourceKind::kBoolean;
  bool b = false;
  float f = 0.0f;
  XrVector2f v{0, 0};
};

// Reads a component ("input/trigger/value") from one hand's inputs.
bool read_source(const HandInput& in, const std::string& component, XrActionType want, SourceValue& out) {
  std::string rest = component;
  if (rest.rfind("output/haptic", 0) == 0) {
    out.kind = SourceKind::kHaptic;
    return true;
  }
  if (rest.rfind("input/", 0) != 0) return false;
  rest = rest.substr(6);
  std::string name = rest.substr(0, rest.find('/'));
  std::string feature = rest.find('/') == std::string::npos ? "" : rest.substr(rest.find('/') + 1);
  if (feature.empty()) {
    // Parent path: choose the feature that fits the action type.
    if (name == "grip" || name == "aim")
      feature = "pose";
    else if (name == "thumbstick" || name == "trackpad")
      feature = want == XR_ACTION_TYPE_VECTOR2F_INPUT ? "" : "click";
    else if (want == XR_ACTION_TYPE_FLOAT_INPUT && (name == "trigger" || name == "squeeze"))
      feature = "value";
    else
      feature = "click";
  }
  auto set_b = [&](bool v) {
    out.kind = SourceKind::kBoolean;
    out.b = v;
    return true;
  };
  auto set_f = [&](float v) {
    out.kind = SourceKind::kFloating;
    out.f = v;
    return true;
  };
  if (feature == "pose") {
    out.kind = SourceKind::kPose;
    return name == "grip" || name == "aim";
  }
  if (name == "select") return set_b(in.select || in.trigger >= 0.5f);
  if (name == "trigger") {
    if (feature == "value") return set_f(in.trigger);
    if (feature == "touch") return set_b(in.trigger_touch || in.trigger > 0.0f);
    return set_b(in.trigger >= 0.5f || in.select);
  }
  if (name == "squeeze") {
    if (feature == "value" || feature == "force") return set_f(in.squeeze);
    return set_b(in.squeeze >= 0.5f);
  }
  if (name == "thumbstick" || name == "trackpad") {
    if (feature.empty()) {
      out.kind = SourceKind::kVector2;
      out.v = in.stick;
      return true;
    }
    if (feature == "x") return set_f(in.stick.x);
    if (feature == "y") return set_f(in.stick.y);
    if (feature == "click") return set_b(in.stick_click);
    if (feature == "force") return set_f(in.stick_click ? 1.0f : 0.0f);
    return set_b(in.stick_touch || in.stick.x != 0.0f || in.stick.y != 0.0f);
  }
  if (name == "thumbrest") return set_b(false);
  const bool* button = nullptr;
  if (name == "menu" || name == "back")  // back (Go): the simulated hands' menu button
    button = &in.menu;
  else if (name == "system")
    button = &in.system;
  else if (name == "a")
    button = &in.a;
  else if (name == "b")
    button = &in.b;
  else if (name == "x")
    button = &in.x;
  else if (name == "y")
    button = &in.y;
  if (!button) return false;
  return set_b(*button);
}

XrPath hand_path(int h) {
  return intern_path(h == 0 ? kLeft : kRight);
}

bool valid_top_level(const std::string& p) {
  return is_top_level_user_path(p);
}

const InteractionProfile* profile_of(XrPath p) {
  std::string s;
  return path_string(p, s) ? find_profile(s) : nullptr;
}

bool name_ok(const char* s) {
  if (!s || !*s) return false;
  for (const char* c = s; *c; ++c)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-' || *c == '_' || *c == '.'))
      return false;
  return true;
}

bool set_attached_to(const Session& s, const ActionSet* set) {
  return std::find(s.attached_sets.begin(), s.attached_sets.end(), set) != s.attached_sets.end();
}

// Each binding of `a` in the hands' current profiles that matches `subaction` (NULL: any hand),
// with the component it reads (a parent path resolved by the table); bindings of a type the action
// cannot read are skipped.
template <class F>
void for_each_bound(const Session& s, const Action& a, XrPath subaction, F&& f) {
  for (int h = 0; h < 2; ++h) {
    if (subaction != XR_NULL_PATH && subaction != hand_path(h)) continue;
    auto it = a.bindings.find(s.current_profile[h]);
    const InteractionProfile* prof = profile_of(s.current_profile[h]);
    if (it == a.bindings.end() || !prof) continue;
    for (XrPath bp : it->second) {
      std::string path, component;
      int hand = 0;
      if (!path_string(bp, path) || !split_binding(path, hand, component) || hand != h) continue;
      const ProfileComponent* c = prof->resolve(h == 0 ? kLeft : kRight, component, a.xr_type);
      if (c) f(h, bp, c->path);
    }
  }
}

XrResult check_state_query(Session& s, const XrActionStateGetInfo* info, XrActionType expect, Action*& a) {
  if (bad_struct(info, XR_TYPE_ACTION_STATE_GET_INFO)) return XR_ERROR_VALIDATION_FAILURE;
  a = lookup<Action>(raw(info->action), ObjType::kAction);
  if (!a) return XR_ERROR_HANDLE_INVALID;
  if (a->xr_type != expect) return XR_ERROR_ACTION_TYPE_MISMATCH;
  if (!set_attached_to(s, a->set)) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  if (info->subactionPath != XR_NULL_PATH) {
    std::string tmp;
    if (!path_string(info->subactionPath, tmp)) return XR_ERROR_PATH_INVALID;
    if (std::find(a->subaction_paths.begin(), a->subaction_paths.end(), info->subactionPath) ==
        a->subaction_paths.end())
      return XR_ERROR_PATH_UNSUPPORTED;
  }
  return XR_SUCCESS;
}

// XrHapticActionInfo::subactionPath: NULL (all), or one the action was created with (else
// PATH_UNSUPPORTED); a value xrStringToPath never returned is PATH_INVALID.
XrResult check_haptic_subaction(const Action& a, XrPath sub) {
  if (sub == XR_NULL_PATH) return XR_SUCCESS;
  std::string tmp;
  if (!path_string(sub, tmp)) return XR_ERROR_PATH_INVALID;
  if (std::find(a.subaction_paths.begin(), a.subaction_paths.end(), sub) == a.subaction_paths.end())
    return XR_ERROR_PATH_UNSUPPORTED;
  return XR_SUCCESS;
}

const ActionStateRecord& record_of(Session& s, Action* a, XrPath sub) {
  return s.action_states[{a, sub}];
}

// An action set's or action's names: both non-empty, the name well-formed.
XrResult check_names(const char* name, const char* localized) {
  if (name[0] == '\0') return XR_ERROR_NAME_INVALID;
  if (!name_ok(name)) return XR_ERROR_PATH_FORMAT_INVALID;
  if (localized[0] == '\0') return XR_ERROR_LOCALIZED_NAME_INVALID;
  return XR_SUCCESS;
}

// Neither name is taken by a sibling (the instance's action sets, or the set's actions).
template <class Siblings>
XrResult check_unique(const Siblings& siblings, const char* name, const char* localized) {
  for (const auto* sibling : siblings) {
    if (sibling->name == name) return XR_ERROR_NAME_DUPLICATED;
    if (sibling->localized_name == localized) return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
  }
  return XR_SUCCESS;
}

}  // namespace

void select_interaction_profiles(Session& s) {
  const std::string preferred = s.instance->config.interaction_profile;
  bool changed = false;
  for (int h = 0; h < 2; ++h) {
    const std::string hand = h == 0 ? kLeft : kRight;
    XrPath chosen = XR_NULL_PATH;
    auto suggested_for_hand = [&](const InteractionProfile& p) {
      if (!p.allows(hand)) return false;
      XrPath pp = intern_path(p.path);
      for (ActionSet* set : s.attached_sets)
        for (Action* a : set->actions) {
          auto it = a->bindings.find(pp);
          if (it == a->bindings.end()) continue;
          for (XrPath bp : it->second) {
            std::string path, component;
            int hand_index = 0;
            if (path_string(bp, path) && split_binding(path, hand_index, component) && hand_index == h)
              return true;
          }
        }
      return false;
    };
    if (const InteractionProfile* p = find_profile(preferred); p && suggested_for_hand(*p))
      chosen = intern_path(p->path);
    for (const auto& p : profile_table().profiles)
      if (chosen == XR_NULL_PATH && suggested_for_hand(p)) chosen = intern_path(p.path);
    changed = changed || s.current_profile[h] != chosen;
    s.current_profile[h] = chosen;
  }
  if (changed) {
    XrEventDataBuffer buf{XR_TYPE_EVENT_DATA_BUFFER};
    auto* ev = reinterpret_cast<XrEventDataInteractionProfileChanged*>(&buf);
    ev->type = XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED;
    ev->next = nullptr;
    ev->session = reinterpret_cast<XrSession>(&s);
    push_event(*s.instance, buf);
  }
}

void sync_session_actions(Session& s, const std::vector<XrActiveActionSet>& active, XrTime t) {
  const bool focused = s.state == XR_SESSION_STATE_FOCUSED;
  for (ActionSet* set : s.attached_sets) {
    std::vector<XrPath> filters;
    bool set_active = false;
    for (const auto& as : active)
      if (raw(as.actionSet) == raw(set)) {
        set_active = true;
        filters.push_back(as.subactionPath);
      }
    bool all_hands = std::find(filters.begin(), filters.end(), XR_NULL_PATH) != filters.end();
    for (Action* a : set->actions) {
      std::vector<XrPath> keys{XR_NULL_PATH};
      keys.insert(keys.end(), a->subaction_paths.begin(), a->subaction_paths.end());
      for (XrPath key : keys) {
        ActionStateRecord next{};
        bool any = false;
        float best_f = 0.0f;
        XrVector2f best_v{0, 0};
        bool b = false;
        if (focused && set_active) {
          for_each_bound(s, *a, key, [&](int h, XrPath, const std::string& component) {
            if (!all_hands && std::find(filters.begin(), filters.end(), hand_path(h)) == filters.end())
              return;
            SourceValue v;
            if (!read_source(s.tracked.hands[h], component, a->xr_type, v)) return;
            switch (a->xr_type) {
              case XR_ACTION_TYPE_BOOLEAN_INPUT:
                if (v.kind == SourceKind::kBoolean)
                  b = b || v.b;
                else if (v.kind == SourceKind::kFloating)
                  b = b || v.f > 0.5f;
                else
                  return;
                break;
              case XR_ACTION_TYPE_FLOAT_INPUT: {
                float f = v.kind == SourceKind::kFloating  ? v.f
                          : v.kind == SourceKind::kBoolean ? (v.b ? 1.0f : 0.0f)
                                                           : NAN;
                if (std::isnan(f)) return;
                if (!any || std::abs(f) > std::abs(best_f)) best_f = f;
                break;
              }
              case XR_ACTION_TYPE_VECTOR2F_INPUT:
                if (v.kind != SourceKind::kVector2) return;
                if (!any || std::hypot(v.v.x, v.v.y) > std::hypot(best_v.x, best_v.y)) best_v = v.v;
                break;
              case XR_ACTION_TYPE_POSE_INPUT:
                if (v.kind != SourceKind::kPose) return;
                break;
              default:
                if (v.kind != SourceKind::kHaptic) return;
                break;
            }
            any = true;
          });
        }
        ActionStateRecord& prev = s.action_states[{a, key}];
        next.active = any;
        next.b = b;
        next.f = best_f;
        next.v = best_v;
        bool differs = next.b != prev.b || next.f != prev.f || next.v.x != prev.v.x || next.v.y != prev.v.y;
        next.changed = next.active && prev.active && differs;
        next.last_change = (next.changed || (next.active && !prev.active)) ? t : prev.last_change;
        prev = next;
      }
    }
  }
}

bool action_pose(const Session& s, const Action& a, XrPath subaction, XrPosef& pose_stage) {
  auto it = s.action_states.find({const_cast<Action*>(&a), subaction});
  if (it == s.action_states.end() || !it->second.active) return false;
  bool found = false;
  for_each_bound(s, a, subaction, [&](int h, XrPath, const std::string& component) {
    if (found) return;
    const XrPosef& grip = s.tracked.hands[h].grip_pose_stage;
    if (component.rfind("input/grip", 0) == 0) {
      pose_stage = grip;
      found = true;
    } else if (component.rfind("input/aim", 0) == 0) {
      // Aim: a little ahead of the grip and pitched down 30 degrees, as handheld controllers are held.
      XrPosef aim_in_grip = pose_identity();
      aim_in_grip.position = {0.0f, 0.0f, -0.05f};
      aim_in_grip.orientation = quat_axis_angle({1, 0, 0}, -0.5235988f);
      pose_stage = pose_mul(grip, aim_in_grip);
      found = true;
    }
  });
  return found;
}

XrResult xrCreateActionSet(XrInstance instance, const XrActionSetCreateInfo* info, XrActionSet* out) {
  return SIM_GUARD("xrCreateActionSet") {
    Instance* inst = get_instance(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_ACTION_SET_CREATE_INFO) || !out) return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = check_names(info->actionSetName, info->localizedActionSetName); r != XR_SUCCESS)
      return r;
    if (XrResult r = check_unique(inst->action_sets, info->actionSetName, info->localizedActionSetName);
        r != XR_SUCCESS)
      return r;
    auto* set = new ActionSet();
    set->instance = inst;
    set->name = info->actionSetName;
    set->localized_name = info->localizedActionSetName;
    set->priority = info->priority;
    register_handle(set);
    inst->action_sets.insert(set);
    *out = reinterpret_cast<XrActionSet>(set);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrDestroyActionSet(XrActionSet action_set) {
  return destroy_handle<ActionSet>("xrDestroyActionSet", action_set, ObjType::kActionSet, destroy_action_set);
}

XrResult xrCreateAction(XrActionSet action_set, const XrActionCreateInfo* info, XrAction* out) {
  return SIM_GUARD("xrCreateAction") {
    ActionSet* set = lookup<ActionSet>(raw(action_set), ObjType::kActionSet);
    if (!set) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_ACTION_CREATE_INFO) || !out) return XR_ERROR_VALIDATION_FAILURE;
    if (set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
    if (XrResult r = check_names(info->actionName, info->localizedActionName); r != XR_SUCCESS) return r;
    switch (info->actionType) {
      case XR_ACTION_TYPE_BOOLEAN_INPUT:
      case XR_ACTION_TYPE_FLOAT_INPUT:
      case XR_ACTION_TYPE_VECTOR2F_INPUT:
      case XR_ACTION_TYPE_POSE_INPUT:
      case XR_ACTION_TYPE_VIBRATION_OUTPUT:
        break;
      default:
        return XR_ERROR_VALIDATION_FAILURE;
    }
    if (info->countSubactionPaths > 0 && !info->subactionPaths) return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = check_unique(set->actions, info->actionName, info->localizedActionName); r != XR_SUCCESS)
      return r;
    std::vector<XrPath> subs;
    for (uint32_t i = 0; i < info->countSubactionPaths; ++i) {
      std::string p;
      if (!path_string(info->subactionPaths[i], p)) return XR_ERROR_PATH_INVALID;
      if (!valid_top_level(p)) return XR_ERROR_PATH_UNSUPPORTED;
      if (std::find(subs.begin(), subs.end(), info->subactionPaths[i]) != subs.end())
        return XR_ERROR_PATH_UNSUPPORTED;
      subs.push_back(info->subactionPaths[i]);
    }
    auto* a = new Action();
    a->set = set;
    a->name = info->actionName;
    a->localized_name = info->localizedActionName;
    a->xr_type = info->actionType;
    a->subaction_paths = subs;
    register_handle(a);
    set->actions.push_back(a);
    *out = reinterpret_cast<XrAction>(a);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrDestroyAction(XrAction action) {
  return destroy_handle<Action>("xrDestroyAction", action, ObjType::kAction, destroy_action);
}

XrResult xrSuggestInteractionProfileBindings(XrInstance instance,
                                             const XrInteractionProfileSuggestedBinding* info) {
  return SIM_GUARD("xrSuggestInteractionProfileBindings") {
    Instance* inst = get_instance(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING) ||
        info->countSuggestedBindings == 0 || !info->suggestedBindings)
      return XR_ERROR_VALIDATION_FAILURE;
    std::string profile_path;
    if (!path_string(info->interactionProfile, profile_path)) return XR_ERROR_PATH_INVALID;
    const InteractionProfile* prof = find_profile(profile_path);
    if (!prof) return XR_ERROR_PATH_UNSUPPORTED;
    for (uint32_t i = 0; i < info->countSuggestedBindings; ++i) {
      const XrActionSuggestedBinding& b = info->suggestedBindings[i];
      Action* a = lookup<Action>(raw(b.action), ObjType::kAction);
      if (!a || a->set->instance != inst) return XR_ERROR_HANDLE_INVALID;
      if (a->set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
      std::string path, user, component;
      if (!path_string(b.binding, path)) return XR_ERROR_PATH_INVALID;
      if (!split_user_path(path, user, component) || !prof->allows(user) || !prof->accepts(user, component))
        return XR_ERROR_PATH_UNSUPPORTED;
    }
    // A new suggestion for a profile replaces the previous one.
    for (ActionSet* set : inst->action_sets)
      for (Action* a : set->actions) a->bindings.erase(info->interactionProfile);
    for (uint32_t i = 0; i < info->countSuggestedBindings; ++i) {
      const XrActionSuggestedBinding& b = info->suggestedBindings[i];
      lookup<Action>(raw(b.action), ObjType::kAction)
          ->bindings[info->interactionProfile]
          .push_back(b.binding);
    }
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrAttachSessionActionSets(XrSession session, const XrSessionActionSetsAttachInfo* info) {
  return SIM_GUARD("xrAttachSessionActionSets") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO) || info->countActionSets == 0 ||
        !info->actionSets)
      return XR_ERROR_VALIDATION_FAILURE;
    if (!s->attached_sets.empty()) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
    std::vector<ActionSet*> sets;
    for (uint32_t i = 0; i < info->countActionSets; ++i) {
      ActionSet* set = lookup<ActionSet>(raw(info->actionSets[i]), ObjType::kActionSet);
      if (!set) return XR_ERROR_HANDLE_INVALID;
      sets.push_back(set);
    }
    for (ActionSet* set : sets) set->attached = true;
    s->attached_sets = sets;
    // Current profiles stay XR_NULL_PATH until xrSyncActions picks them (and queues the event).
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrGetCurrentInteractionProfile(XrSession session, XrPath top_level,
                                        XrInteractionProfileState* state) {
  return SIM_GUARD("xrGetCurrentInteractionProfile") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(state, XR_TYPE_INTERACTION_PROFILE_STATE)) return XR_ERROR_VALIDATION_FAILURE;
    std::string p;
    if (!path_string(top_level, p)) return XR_ERROR_PATH_INVALID;
    if (!valid_top_level(p)) return XR_ERROR_PATH_UNSUPPORTED;
    if (s->attached_sets.empty()) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    state->interactionProfile = p == kLeft    ? s->current_profile[0]
                                : p == kRight ? s->current_profile[1]
                                              : XR_NULL_PATH;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrSyncActions(XrSession session, const XrActionsSyncInfo* info) {
  return SIM_GUARD("xrSyncActions") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_ACTIONS_SYNC_INFO) ||
        (info->countActiveActionSets > 0 && !info->activeActionSets))
      return XR_ERROR_VALIDATION_FAILURE;
    if (s->lost) return XR_ERROR_SESSION_LOST;
    std::vector<XrActiveActionSet> active;
    for (uint32_t i = 0; i < info->countActiveActionSets; ++i) {
      const XrActiveActionSet& as = info->activeActionSets[i];
      ActionSet* set = lookup<ActionSet>(raw(as.actionSet), ObjType::kActionSet);
      if (!set) return XR_ERROR_HANDLE_INVALID;
      if (!set_attached_to(*s, set)) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
      if (as.subactionPath != XR_NULL_PATH) {
        std::string p;
        if (!path_string(as.subactionPath, p)) return XR_ERROR_PATH_INVALID;
        if (!valid_top_level(p)) return XR_ERROR_PATH_UNSUPPORTED;
      }
      active.push_back(as);
    }
    // The only place the current interaction profiles change, and only for a running session.
    if (s->running) select_interaction_profiles(*s);
    sync_session_actions(*s, active, s->last_display_time ? s->last_display_time : now_ns());
    return s->state == XR_SESSION_STATE_FOCUSED ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
  }
  SIM_END;
}

namespace {

// The shared body of xrGetActionState{Boolean,Float,Vector2f}: `current` reads the state's value
// from the action's record for the queried subaction path.
template <class State, class Current>
XrResult get_action_state(const char* fn, XrSession session, const XrActionStateGetInfo* info, State* state,
                          XrStructureType state_type, XrActionType action_type, Current current) {
  return SIM_GUARD(fn) {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(state, state_type)) return XR_ERROR_VALIDATION_FAILURE;
    Action* a = nullptr;
    if (XrResult r = check_state_query(*s, info, action_type, a); r != XR_SUCCESS) return r;
    const ActionStateRecord& rec = record_of(*s, a, info->subactionPath);
    state->currentState = current(rec);
    state->changedSinceLastSync = rec.changed;
    state->lastChangeTime = rec.last_change;
    state->isActive = rec.active;
    return XR_SUCCESS;
  }
  SIM_END;
}

}  // namespace

XrResult xrGetActionStateBoolean(XrSession session, const XrActionStateGetInfo* info,
                                 XrActionStateBoolean* state) {
  return get_action_state("xrGetActionStateBoolean", session, info, state, XR_TYPE_ACTION_STATE_BOOLEAN,
                          XR_ACTION_TYPE_BOOLEAN_INPUT,
                          [](const ActionStateRecord& rec) -> XrBool32 { return rec.active && rec.b; });
}

XrResult xrGetActionStateFloat(XrSession session, const XrActionStateGetInfo* info,
                               XrActionStateFloat* state) {
  return get_action_state("xrGetActionStateFloat", session, info, state, XR_TYPE_ACTION_STATE_FLOAT,
                          XR_ACTION_TYPE_FLOAT_INPUT,
                          [](const ActionStateRecord& rec) { return rec.active ? rec.f : 0.0f; });
}

XrResult xrGetActionStateVector2f(XrSession session, const XrActionStateGetInfo* info,
                                  XrActionStateVector2f* state) {
  return get_action_state("xrGetActionStateVector2f", session, info, state, XR_TYPE_ACTION_STATE_VECTOR2F,
                          XR_ACTION_TYPE_VECTOR2F_INPUT, [](const ActionStateRecord& rec) {
                            return rec.active ? rec.v : XrVector2f{0, 0};
                          });
}

XrResult xrGetActionStatePose(XrSession session, const XrActionStateGetInfo* info, XrActionStatePose* state) {
  return SIM_GUARD("xrGetActionStatePose") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(state, XR_TYPE_ACTION_STATE_POSE)) return XR_ERROR_VALIDATION_FAILURE;
    Action* a = nullptr;
    if (XrResult r = check_state_query(*s, info, XR_ACTION_TYPE_POSE_INPUT, a); r != XR_SUCCESS) return r;
    state->isActive = record_of(*s, a, info->subactionPath).active;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrEnumerateBoundSourcesForAction(XrSession session, const XrBoundSourcesForActionEnumerateInfo* info,
                                          uint32_t capacity, uint32_t* count, XrPath* sources) {
  return SIM_GUARD("xrEnumerateBoundSourcesForAction") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO)) return XR_ERROR_VALIDATION_FAILURE;
    Action* a = lookup<Action>(raw(info->action), ObjType::kAction);
    if (!a) return XR_ERROR_HANDLE_INVALID;
    if (!set_attached_to(*s, a->set)) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    std::vector<XrPath> out;
    for_each_bound(*s, *a, XR_NULL_PATH, [&](int h, XrPath bp, const std::string& component) {
      SourceValue v;
      if (read_source(s->tracked.hands[h], component, a->xr_type, v) &&
          std::find(out.begin(), out.end(), bp) == out.end())
        out.push_back(bp);
    });
    return two_call(capacity, count, sources, out);
  }
  SIM_END;
}

XrResult xrGetInputSourceLocalizedName(XrSession session, const XrInputSourceLocalizedNameGetInfo* info,
                                       uint32_t capacity, uint32_t* count, char* buffer) {
  return SIM_GUARD("xrGetInputSourceLocalizedName") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO)) return XR_ERROR_VALIDATION_FAILURE;
    const XrInputSourceLocalizedNameFlags known = XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT |
                                                  XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT |
                                                  XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT;
    if (info->whichComponents == 0 || (info->whichComponents & ~known)) return XR_ERROR_VALIDATION_FAILURE;
    if (s->attached_sets.empty()) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    std::string path, component;
    int hand = 0;
    if (!path_string(info->sourcePath, path)) return XR_ERROR_PATH_INVALID;
    if (!split_binding(path, hand, component)) return XR_ERROR_PATH_UNSUPPORTED;
    std::string name;
    auto add = [&](const std::string& part) { name += (name.empty() ? "" : " ") + part; };
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT)
      add(hand == 0 ? "Left Hand" : "Right Hand");
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT) {
      const InteractionProfile* p = profile_of(s->current_profile[hand]);
      add(p ? p->name : "Controller");
    }
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT) {
      // "input/trigger/value" -> "Trigger Value"
      std::string words = component.rfind("input/", 0) == 0 ? component.substr(6) : component;
      bool up = true;
      for (char& c : words) {
        if (c == '/' || c == '_') {
          c = ' ';
          up = true;
        } else if (up) {
          c = char(std::toupper(static_cast<unsigned char>(c)));
          up = false;
        }
      }
      add(words);
    }
    return two_call_string(capacity, count, buffer, name);
  }
  SIM_END;
}

XrResult xrApplyHapticFeedback(XrSession session, const XrHapticActionInfo* info,
                               const XrHapticBaseHeader* haptic) {
  return SIM_GUARD("xrApplyHapticFeedback") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_HAPTIC_ACTION_INFO) || bad_struct(haptic, XR_TYPE_HAPTIC_VIBRATION))
      return XR_ERROR_VALIDATION_FAILURE;
    Action* a = lookup<Action>(raw(info->action), ObjType::kAction);
    if (!a) return XR_ERROR_HANDLE_INVALID;
    if (a->xr_type != XR_ACTION_TYPE_VIBRATION_OUTPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
    if (!set_attached_to(*s, a->set)) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    if (XrResult r = check_haptic_subaction(*a, info->subactionPath); r != XR_SUCCESS) return r;
    return s->state == XR_SESSION_STATE_FOCUSED ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
  }
  SIM_END;
}

XrResult xrStopHapticFeedback(XrSession session, const XrHapticActionInfo* info) {
  return SIM_GUARD("xrStopHapticFeedback") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_HAPTIC_ACTION_INFO)) return XR_ERROR_VALIDATION_FAILURE;
    Action* a = lookup<Action>(raw(info->action), ObjType::kAction);
    if (!a) return XR_ERROR_HANDLE_INVALID;
    if (a->xr_type != XR_ACTION_TYPE_VIBRATION_OUTPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
    if (!set_attached_to(*s, a->set)) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    if (XrResult r = check_haptic_subaction(*a, info->subactionPath); r != XR_SUCCESS) return r;
    return s->state == XR_SESSION_STATE_FOCUSED ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
  }
  SIM_END;
}

}  // namespace wifixr::sim
