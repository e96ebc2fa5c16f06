// @brief XrInput: action creation, suggested bindings, per-frame state.
#include "xr_input.hpp"

#include <cstring>
#include <string>
#include <vector>

#include "xr_check.hpp"

namespace wifixr::app {

namespace {
Status make_action(XrActionSet set, const char* name, const char* localized, XrActionType type,
                   XrAction& action, const XrPath* subactions = nullptr, std::uint32_t subaction_count = 0) {
  XrActionCreateInfo ci{XR_TYPE_ACTION_CREATE_INFO};
  std::strncpy(ci.actionName, name, XR_MAX_ACTION_NAME_SIZE - 1);
  std::strncpy(ci.localizedActionName, localized, XR_MAX_LOCALIZED_ACTION_NAME_SIZE - 1);
  ci.actionType = type;
  ci.subactionPaths = subactions;
  ci.countSubactionPaths = subaction_count;
  XR_TRY(xrCreateAction(set, &ci, &action));
  return Ok{};
}
}  // namespace

Status XrInput::path(const char* p, XrPath& out) const {
  XR_TRY(xrStringToPath(instance_, p, &out));
  return Ok{};
}

Result<std::unique_ptr<XrInput>> XrInput::create(XrInstance instance, XrSession session) {
  std::unique_ptr<XrInput> input(new XrInput(instance, session));
  WIFIXR_TRY(input->create_actions());
  WIFIXR_TRY(input->suggest_bindings());
  WIFIXR_TRY(input->attach());
  return input;
}

Status XrInput::create_actions() {
  XrActionSetCreateInfo si{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::strncpy(si.actionSetName, "walkthrough", XR_MAX_ACTION_SET_NAME_SIZE - 1);
  std::strncpy(si.localizedActionSetName, "Campus walkthrough", XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE - 1);
  XR_TRY(xrCreateActionSet(instance_, &si, set_.receive()));
  WIFIXR_TRY(path("/user/hand/left", hands_[0]));
  WIFIXR_TRY(path("/user/hand/right", hands_[1]));
  const XrActionSet set = set_.get();
  WIFIXR_TRY(make_action(set, "move", "Walk", XR_ACTION_TYPE_VECTOR2F_INPUT, move_));
  WIFIXR_TRY(make_action(set, "turn", "Turn and fly", XR_ACTION_TYPE_VECTOR2F_INPUT, turn_));
  WIFIXR_TRY(make_action(set, "teleport", "Teleport", XR_ACTION_TYPE_BOOLEAN_INPUT, teleport_));
  WIFIXR_TRY(make_action(set, "tabletop", "Tabletop view", XR_ACTION_TYPE_BOOLEAN_INPUT, tabletop_));
  WIFIXR_TRY(make_action(set, "reset", "Reset view", XR_ACTION_TYPE_BOOLEAN_INPUT, reset_));
  WIFIXR_TRY(make_action(set, "panel", "Show or hide the panel", XR_ACTION_TYPE_BOOLEAN_INPUT, panel_));
  WIFIXR_TRY(make_action(set, "point", "Pointer click", XR_ACTION_TYPE_BOOLEAN_INPUT, point_));
  WIFIXR_TRY(make_action(set, "aim", "Aim", XR_ACTION_TYPE_POSE_INPUT, aim_, hands_, 2));
  WIFIXR_TRY(make_action(set, "grab", "Grab the world", XR_ACTION_TYPE_FLOAT_INPUT, grab_, hands_, 2));
  return Ok{};
}

Status XrInput::suggest_bindings() {
  struct Binding {
    XrAction action;
    const char* path;
  };
  auto suggest = [&](const char* profile, std::vector<Binding> bindings) -> Status {
    std::vector<XrActionSuggestedBinding> b(bindings.size());
    for (std::size_t i = 0; i < bindings.size(); ++i) {
      b[i].action = bindings[i].action;
      WIFIXR_TRY(path(bindings[i].path, b[i].binding));
    }
    XrInteractionProfileSuggestedBinding sb{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
    WIFIXR_TRY(path(profile, sb.interactionProfile));
    sb.suggestedBindings = b.data();
    sb.countSuggestedBindings = static_cast<std::uint32_t>(b.size());
    XR_TRY(xrSuggestInteractionProfileBindings(instance_, &sb));
    return Ok{};
  };
  const Binding aims[] = {{aim_, "/user/hand/left/input/aim/pose"},
                          {aim_, "/user/hand/right/input/aim/pose"}};
  WIFIXR_TRY(suggest("/interaction_profiles/khr/simple_controller",
                     {aims[0],
                      aims[1],
                      {teleport_, "/user/hand/right/input/select/click"},
                      {tabletop_, "/user/hand/left/input/menu/click"},
                      {panel_, "/user/hand/left/input/select/click"},
                      {point_, "/user/hand/right/input/select/click"}}));
  WIFIXR_TRY(suggest("/interaction_profiles/oculus/touch_controller",
                     {aims[0],
                      aims[1],
                      {move_, "/user/hand/left/input/thumbstick"},
                      {turn_, "/user/hand/right/input/thumbstick"},
                      {teleport_, "/user/hand/right/input/a/click"},
                      {tabletop_, "/user/hand/left/input/x/click"},
                      {reset_, "/user/hand/left/input/y/click"},
                      {panel_, "/user/hand/left/input/menu/click"},
                      {point_, "/user/hand/right/input/trigger/value"},
                      {grab_, "/user/hand/left/input/squeeze/value"},
                      {grab_, "/user/hand/right/input/squeeze/value"}}));
  WIFIXR_TRY(suggest("/interaction_profiles/valve/index_controller",
                     {aims[0],
                      aims[1],
                      {move_, "/user/hand/left/input/thumbstick"},
                      {turn_, "/user/hand/right/input/thumbstick"},
                      {teleport_, "/user/hand/right/input/a/click"},
                      {tabletop_, "/user/hand/left/input/a/click"},
                      {reset_, "/user/hand/left/input/b/click"},
                      {panel_, "/user/hand/left/input/thumbstick/click"},
                      {point_, "/user/hand/right/input/trigger/click"},
                      {grab_, "/user/hand/left/input/squeeze/value"},
                      {grab_, "/user/hand/right/input/squeeze/value"}}));
  WIFIXR_TRY(suggest("/interaction_profiles/htc/vive_controller",
                     {aims[0],
                      aims[1],
                      {move_, "/user/hand/left/input/trackpad"},
                      {turn_, "/user/hand/right/input/trackpad"},
                      {teleport_, "/user/hand/right/input/trackpad/click"},
                      {tabletop_, "/user/hand/left/input/menu/click"},
                      {panel_, "/user/hand/left/input/squeeze/click"},
                      {point_, "/user/hand/right/input/trigger/click"},
                      {grab_, "/user/hand/right/input/squeeze/click"}}));
  WIFIXR_TRY(suggest("/interaction_profiles/microsoft/motion_controller",
                     {aims[0],
                      aims[1],
                      {move_, "/user/hand/left/input/thumbstick"},
                      {turn_, "/user/hand/right/input/thumbstick"},
                      {teleport_, "/user/hand/right/input/trackpad/click"},
                      {tabletop_, "/user/hand/left/input/menu/click"},
                      {panel_, "/user/hand/left/input/squeeze/click"},
                      {point_, "/user/hand/right/input/trigger/value"},
                      {grab_, "/user/hand/right/input/squeeze/click"}}));
  return Ok{};
}

Status XrInput::attach() {
  XrSessionActionSetsAttachInfo ai{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  const XrActionSet set = set_.get();
  ai.countActionSets = 1;
  ai.actionSets = &set;
  XR_TRY(xrAttachSessionActionSets(session_, &ai));
  for (int h = 0; h < 2; ++h) {
    XrActionSpaceCreateInfo ci{XR_TYPE_ACTION_SPACE_CREATE_INFO};
    ci.action = aim_;
    ci.subactionPath = hands_[h];
    ci.poseInActionSpace.orientation.w = 1.0f;
    XR_TRY(xrCreateActionSpace(session_, &ci, aim_space_[h].receive()));
  }
  return Ok{};
}

Status XrInput::read_buttons(InputFrame& f) {
  auto vec2 = [&](XrAction a, glm::vec2& out) -> Status {
    XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
    gi.action = a;
    XrActionStateVector2f s{XR_TYPE_ACTION_STATE_VECTOR2F};
    XR_TRY(xrGetActionStateVector2f(session_, &gi, &s));
    out = s.isActive ? glm::vec2(s.currentState.x, s.currentState.y) : glm::vec2(0.0f);
    return Ok{};
  };
  auto boolean = [&](XrAction a, bool& out) -> Status {
    XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
    gi.action = a;
    XrActionStateBoolean s{XR_TYPE_ACTION_STATE_BOOLEAN};
    XR_TRY(xrGetActionStateBoolean(session_, &gi, &s));
    out = s.isActive && s.currentState;
    return Ok{};
  };
  bool tabletop = false, reset = false, panel = false;
  WIFIXR_TRY(vec2(move_, f.move));
  WIFIXR_TRY(vec2(turn_, f.turn));
  WIFIXR_TRY(boolean(teleport_, f.teleport));
  WIFIXR_TRY(boolean(tabletop_, tabletop));
  WIFIXR_TRY(boolean(reset_, reset));
  WIFIXR_TRY(boolean(panel_, panel));
  WIFIXR_TRY(boolean(point_, f.point));
  for (int h = 0; h < 2; ++h) {
    XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
    gi.action = grab_;
    gi.subactionPath = hands_[h];
    XrActionStateFloat s{XR_TYPE_ACTION_STATE_FLOAT};
    XR_TRY(xrGetActionStateFloat(session_, &gi, &s));
    f.grab[h] = s.isActive && s.currentState >= 0.5f;
  }
  f.tabletop_pressed = tabletop && !tabletop_was_;
  f.reset_pressed = reset && !reset_was_;
  f.panel_pressed = panel && !panel_was_;
  tabletop_was_ = tabletop;
  reset_was_ = reset;
  panel_was_ = panel;
  return Ok{};
}

Result<InputFrame> XrInput::poll(XrSpace app_space, XrSpace view_space, XrTime time) {
  InputFrame f;
  XrActiveActionSet active{set_.get(), XR_NULL_PATH};
  XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  XR_TRY(xrSyncActions(session_, &sync));  // XR_SESSION_NOT_FOCUSED is a success code
  WIFIXR_TRY(read_buttons(f));

  auto locate = [&](XrSpace space, bool& valid, glm::vec3& pos, glm::quat& rot) -> Status {
    XrSpaceLocation loc{XR_TYPE_SPACE_LOCATION};
    XR_TRY(xrLocateSpace(space, app_space, time, &loc));
    valid = (loc.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT) &&
            (loc.locationFlags & XR_SPACE_LOCATION_ORIENTATION_VALID_BIT);
    if (!valid) return Ok{};
    pos = {loc.pose.position.x, loc.pose.position.y, loc.pose.position.z};
    rot = glm::quat(loc.pose.orientation.w, loc.pose.orientation.x, loc.pose.orientation.y,
                    loc.pose.orientation.z);
    return Ok{};
  };
  for (int h = 0; h < 2; ++h)
    WIFIXR_TRY(locate(aim_space_[h].get(), f.aim_valid[h], f.aim_position[h], f.aim_orientation[h]));
  WIFIXR_TRY(locate(view_space, f.head_valid, f.head_position, f.head_orientation));
  return f;
}

}  // namespace wifixr::app
