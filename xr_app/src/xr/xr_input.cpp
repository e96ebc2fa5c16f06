// @brief XrInput: action creation, suggested bindings, per-frame state.
#include "xr_input.hpp"

#include <cstring>
#include <string>
#include <vector>

#include "xr_check.hpp"

namespace wifixr::app {

namespace {
XrAction make_action(XrActionSet set, const char* name, const char* localized, XrActionType type,
                     const XrPath* subactions = nullptr, std::uint32_t subaction_count = 0) {
  XrActionCreateInfo ci{XR_TYPE_ACTION_CREATE_INFO};
  std::strncpy(ci.actionName, name, XR_MAX_ACTION_NAME_SIZE - 1);
  std::strncpy(ci.localizedActionName, localized, XR_MAX_LOCALIZED_ACTION_NAME_SIZE - 1);
  ci.actionType = type;
  ci.subactionPaths = subactions;
  ci.countSubactionPaths = subaction_count;
  XrAction action = XR_NULL_HANDLE;
  XR_CHECK(xrCreateAction(set, &ci, &action));
  return action;
}
}  // namespace

XrPath XrInput::path(const char* p) const {
  XrPath out = XR_NULL_PATH;
  XR_CHECK(xrStringToPath(instance_, p, &out));
  return out;
}

XrInput::XrInput(XrInstance instance, XrSession session) : instance_(instance), session_(session) {
  XrActionSetCreateInfo si{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::strncpy(si.actionSetName, "walkthrough", XR_MAX_ACTION_SET_NAME_SIZE - 1);
  std::strncpy(si.localizedActionSetName, "Campus walkthrough", XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE - 1);
  XR_CHECK(xrCreateActionSet(instance, &si, &set_));
  hands_[0] = path("/user/hand/left");
  hands_[1] = path("/user/hand/right");
  move_ = make_action(set_, "move", "Walk", XR_ACTION_TYPE_VECTOR2F_INPUT);
  turn_ = make_action(set_, "turn", "Turn and fly", XR_ACTION_TYPE_VECTOR2F_INPUT);
  teleport_ = make_action(set_, "teleport", "Teleport", XR_ACTION_TYPE_BOOLEAN_INPUT);
  tabletop_ = make_action(set_, "tabletop", "Tabletop view", XR_ACTION_TYPE_BOOLEAN_INPUT);
  reset_ = make_action(set_, "reset", "Reset view", XR_ACTION_TYPE_BOOLEAN_INPUT);
  panel_ = make_action(set_, "panel", "Show or hide the panel", XR_ACTION_TYPE_BOOLEAN_INPUT);
  point_ = make_action(set_, "point", "Pointer click", XR_ACTION_TYPE_BOOLEAN_INPUT);
  aim_ = make_action(set_, "aim", "Aim", XR_ACTION_TYPE_POSE_INPUT, hands_, 2);

  struct Binding {
    XrAction action;
    const char* path;
  };
  auto suggest = [&](const char* profile, std::vector<Binding> bindings) {
    std::vector<XrActionSuggestedBinding> b;
    for (auto& x : bindings) b.push_back({x.action, path(x.path)});
    XrInteractionProfileSuggestedBinding sb{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
    sb.interactionProfile = path(profile);
    sb.suggestedBindings = b.data();
    sb.countSuggestedBindings = static_cast<std::uint32_t>(b.size());
    XR_CHECK(xrSuggestInteractionProfileBindings(instance, &sb));
  };
  const Binding aims[] = {{aim_, "/user/hand/left/input/aim/pose"}, {aim_, "/user/hand/right/input/aim/pose"}};
  suggest("/interaction_profiles/khr/simple_controller",
          {aims[0], aims[1], {teleport_, "/user/hand/right/input/select/click"},
           {tabletop_, "/user/hand/left/input/menu/click"}, {panel_, "/user/hand/left/input/select/click"},
           {point_, "/user/hand/right/input/select/click"}});
  suggest("/interaction_profiles/oculus/touch_controller",
          {aims[0], aims[1], {move_, "/user/hand/left/input/thumbstick"}, {turn_, "/user/hand/right/input/thumbstick"},
           {teleport_, "/user/hand/right/input/a/click"}, {tabletop_, "/user/hand/left/input/x/click"},
           {reset_, "/user/hand/left/input/y/click"}, {panel_, "/user/hand/left/input/menu/click"},
           {point_, "/user/hand/right/input/trigger/value"}});
  suggest("/interaction_profiles/valve/index_controller",
          {aims[0], aims[1], {move_, "/user/hand/left/input/thumbstick"}, {turn_, "/user/hand/right/input/thumbstick"},
           {teleport_, "/user/hand/right/input/a/click"}, {tabletop_, "/user/hand/left/input/a/click"},
           {reset_, "/user/hand/left/input/b/click"}, {panel_, "/user/hand/left/input/thumbstick/click"},
           {point_, "/user/hand/right/input/trigger/click"}});
  suggest("/interaction_profiles/htc/vive_controller",
          {aims[0], aims[1], {move_, "/user/hand/left/input/trackpad"}, {turn_, "/user/hand/right/input/trackpad"},
           {teleport_, "/user/hand/right/input/trackpad/click"}, {tabletop_, "/user/hand/left/input/menu/click"},
           {panel_, "/user/hand/left/input/squeeze/click"}, {point_, "/user/hand/right/input/trigger/click"}});
  suggest("/interaction_profiles/microsoft/motion_controller",
          {aims[0], aims[1], {move_, "/user/hand/left/input/thumbstick"}, {turn_, "/user/hand/right/input/thumbstick"},
           {teleport_, "/user/hand/right/input/trackpad/click"}, {tabletop_, "/user/hand/left/input/menu/click"},
           {panel_, "/user/hand/left/input/squeeze/click"}, {point_, "/user/hand/right/input/trigger/value"}});

  XrSessionActionSetsAttachInfo ai{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  ai.countActionSets = 1;
  ai.actionSets = &set_;
  XR_CHECK(xrAttachSessionActionSets(session, &ai));
  for (int h = 0; h < 2; ++h) {
    XrActionSpaceCreateInfo ci{XR_TYPE_ACTION_SPACE_CREATE_INFO};
    ci.action = aim_;
    ci.subactionPath = hands_[h];
    ci.poseInActionSpace.orientation.w = 1.0f;
    XR_CHECK(xrCreateActionSpace(session, &ci, &aim_space_[h]));
  }
}

XrInput::~XrInput() {
  for (XrSpace s : aim_space_)
    if (s) xrDestroySpace(s);
  if (set_) xrDestroyActionSet(set_);  // destroys its actions too
}

InputFrame XrInput::poll(XrSpace app_space, XrSpace view_space, XrTime time) {
  InputFrame f;
  XrActiveActionSet active{set_, XR_NULL_PATH};
  XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  XR_CHECK(xrSyncActions(session_, &sync));  // XR_SESSION_NOT_FOCUSED is a success code

  auto vec2 = [&](XrAction a) {
    XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
    gi.action = a;
    XrActionStateVector2f s{XR_TYPE_ACTION_STATE_VECTOR2F};
    XR_CHECK(xrGetActionStateVector2f(session_, &gi, &s));
    return s.isActive ? glm::vec2(s.currentState.x, s.currentState.y) : glm::vec2(0.0f);
  };
  auto boolean = [&](XrAction a) {
    XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
    gi.action = a;
    XrActionStateBoolean s{XR_TYPE_ACTION_STATE_BOOLEAN};
    XR_CHECK(xrGetActionStateBoolean(session_, &gi, &s));
    return s.isActive && s.currentState;
  };
  f.move = vec2(move_);
  f.turn = vec2(turn_);
  f.teleport = boolean(teleport_);
  const bool tabletop = boolean(tabletop_), reset = boolean(reset_);
  f.tabletop_pressed = tabletop && !tabletop_was_;
  f.reset_pressed = reset && !reset_was_;
  tabletop_was_ = tabletop;
  reset_was_ = reset;
  const bool panel = boolean(panel_);
  f.panel_pressed = panel && !panel_was_;
  panel_was_ = panel;
  f.point = boolean(point_);

  auto locate = [&](XrSpace space, bool& valid, glm::vec3& pos, glm::quat& rot) {
    XrSpaceLocation loc{XR_TYPE_SPACE_LOCATION};
    XR_CHECK(xrLocateSpace(space, app_space, time, &loc));
    valid = (loc.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT) &&
            (loc.locationFlags & XR_SPACE_LOCATION_ORIENTATION_VALID_BIT);
    if (!valid) return;
    pos = {loc.pose.position.x, loc.pose.position.y, loc.pose.position.z};
    rot = glm::quat(loc.pose.orientation.w, loc.pose.orientation.x, loc.pose.orientation.y, loc.pose.orientation.z);
  };
  for (int h = 0; h < 2; ++h) locate(aim_space_[h], f.aim_valid[h], f.aim_position[h], f.aim_orientation[h]);
  locate(view_space, f.head_valid, f.head_position, f.head_orientation);
  return f;
}

}  // namespace wifixr::app
