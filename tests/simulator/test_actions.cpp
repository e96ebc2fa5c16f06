// @brief Actions: suggested bindings per interaction profile, scripted input read through actions.
#include "action_helpers.hpp"
#include "sim_test_support.hpp"

namespace wifixr::test {
namespace {

bool get_bool(XrClient& c, XrAction a, XrPath sub, XrBool32* active = nullptr) {
  XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
  gi.action = a;
  gi.subactionPath = sub;
  XrActionStateBoolean st{XR_TYPE_ACTION_STATE_BOOLEAN};
  EXPECT_EQ(xrGetActionStateBoolean(c.session, &gi, &st), XR_SUCCESS);
  if (active) *active = st.isActive;
  return st.currentState;
}

float get_float(XrClient& c, XrAction a, XrPath sub) {
  XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
  gi.action = a;
  gi.subactionPath = sub;
  XrActionStateFloat st{XR_TYPE_ACTION_STATE_FLOAT};
  EXPECT_EQ(xrGetActionStateFloat(c.session, &gi, &st), XR_SUCCESS);
  EXPECT_TRUE(st.isActive);
  return st.currentState;
}

TEST_F(SimTest, SimpleControllerActionsReadTheScriptedValues) {
  std::string dir = fresh_output_dir("actions_simple");
  // One sample per frame; frame 0 is the run-up to FOCUSED.
  set_env("WIFIXR_SIM_PATH_FILE", write_text(dir + "/path.txt",
                                             "0 left.pos=-0.3,1.2,-0.4\n"
                                             "0.1 left.select=1\n"
                                             "0.2 left.select=0 right.select=1 right.menu=1\n"
                                             "0.3 left.select=1 right.select=1 left.pos=-0.1,1.0,-0.5\n"));
  make_session();
  XrPath left = path(*c, "/user/hand/left"), right = path(*c, "/user/hand/right");
  XrActionSet set = make_set(*c);
  XrAction select = make_action(set, "select", XR_ACTION_TYPE_BOOLEAN_INPUT, {left, right});
  XrAction select_f = make_action(set, "select_amount", XR_ACTION_TYPE_FLOAT_INPUT, {left, right});
  XrAction menu = make_action(set, "menu", XR_ACTION_TYPE_BOOLEAN_INPUT, {left, right});
  XrAction grip = make_action(set, "grip", XR_ACTION_TYPE_POSE_INPUT, {left, right});
  XrAction haptic = make_action(set, "buzz", XR_ACTION_TYPE_VIBRATION_OUTPUT, {left, right});
  ASSERT_EQ(suggest(*c, "/interaction_profiles/khr/simple_controller",
                    {{select, "/user/hand/left/input/select/click"},
                     {select, "/user/hand/right/input/select/click"},
                     {select_f, "/user/hand/left/input/select/click"},
                     {menu, "/user/hand/left/input/menu/click"},
                     {menu, "/user/hand/right/input/menu/click"},
                     {grip, "/user/hand/left/input/grip/pose"},
                     {grip, "/user/hand/right/input/grip/pose"},
                     {haptic, "/user/hand/left/output/haptic"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(*c, set), XR_SUCCESS);
  XrActionSpaceCreateInfo asi{XR_TYPE_ACTION_SPACE_CREATE_INFO};
  asi.action = grip;
  asi.subactionPath = left;
  asi.poseInActionSpace.orientation.w = 1;
  XrSpace left_grip = XR_NULL_HANDLE, stage = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateActionSpace(c->session, &asi, &left_grip), XR_SUCCESS);
  c->extra_spaces.push_back(left_grip);
  ASSERT_EQ(c->create_reference_space(XR_REFERENCE_SPACE_TYPE_STAGE, &stage), XR_SUCCESS);
  c->extra_spaces.push_back(stage);

  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;  // frame 0
  // Frame 1: left select pressed; the first sync picks the profile (and queues its event).
  ASSERT_EQ(frame_and_sync(*c, set), XR_SUCCESS);
  c->poll_events();
  EXPECT_EQ(c->profile_changed_events, 1);
  XrInteractionProfileState ps{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(c->session, left, &ps), XR_SUCCESS);
  EXPECT_EQ(ps.interactionProfile, path(*c, "/interaction_profiles/khr/simple_controller"));
  EXPECT_TRUE(get_bool(*c, select, left));
  EXPECT_FALSE(get_bool(*c, select, right));
  EXPECT_TRUE(get_bool(*c, select, XR_NULL_PATH));
  EXPECT_FLOAT_EQ(get_float(*c, select_f, left), 1.0f);
  XrSpaceLocation loc{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(left_grip, stage, 1, &loc), XR_SUCCESS);
  EXPECT_TRUE(loc.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT);
  EXPECT_NEAR(loc.pose.position.x, -0.3, 1e-5);
  EXPECT_NEAR(loc.pose.position.y, 1.2, 1e-5);
  // Frame 2: left released, right pressed, right menu.
  ASSERT_EQ(frame_and_sync(*c, set), XR_SUCCESS);
  EXPECT_FALSE(get_bool(*c, select, left));
  EXPECT_TRUE(get_bool(*c, select, right));
  EXPECT_TRUE(get_bool(*c, menu, right));
  EXPECT_FALSE(get_bool(*c, menu, left));
  // Frame 3: both pressed, left controller moved.
  ASSERT_EQ(frame_and_sync(*c, set), XR_SUCCESS);
  EXPECT_TRUE(get_bool(*c, select, left));
  ASSERT_EQ(xrLocateSpace(left_grip, stage, 1, &loc), XR_SUCCESS);
  EXPECT_NEAR(loc.pose.position.z, -0.5, 1e-5);

  // Bound sources, names and haptics.
  XrBoundSourcesForActionEnumerateInfo bi{XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO};
  bi.action = select;
  uint32_t n = 0;
  ASSERT_EQ(xrEnumerateBoundSourcesForAction(c->session, &bi, 0, &n, nullptr), XR_SUCCESS);
  EXPECT_EQ(n, 2u);
  XrInputSourceLocalizedNameGetInfo ni{XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO};
  ni.sourcePath = path(*c, "/user/hand/left/input/select/click");
  ni.whichComponents = XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT |
                       XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT |
                       XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT;
  ASSERT_EQ(xrGetInputSourceLocalizedName(c->session, &ni, 0, &n, nullptr), XR_SUCCESS);
  std::string name(n, '\0');
  ASSERT_EQ(xrGetInputSourceLocalizedName(c->session, &ni, n, &n, name.data()), XR_SUCCESS);
  EXPECT_STREQ(name.c_str(), "Left Hand Simple Controller Select Click");
  XrHapticVibration vib{XR_TYPE_HAPTIC_VIBRATION};
  vib.amplitude = 0.5f;
  vib.duration = XR_MIN_HAPTIC_DURATION;
  XrHapticActionInfo hi{XR_TYPE_HAPTIC_ACTION_INFO};
  hi.action = haptic;
  hi.subactionPath = left;
  EXPECT_EQ(xrApplyHapticFeedback(c->session, &hi, reinterpret_cast<XrHapticBaseHeader*>(&vib)), XR_SUCCESS);
  EXPECT_EQ(xrStopHapticFeedback(c->session, &hi), XR_SUCCESS);
}

TEST_F(SimTest, TouchControllerAnalogueInputsAndProfilePreference) {
  std::string dir = fresh_output_dir("actions_touch");
  set_env("WIFIXR_SIM_PATH_FILE", write_text(dir + "/path.txt",
                                             "0\n"
                                             "0.1 right.trigger=0.75 right.stick=0.5,-0.25 right.a=1\n"));
  make_session();
  XrPath right = path(*c, "/user/hand/right");
  XrActionSet set = make_set(*c);
  XrAction trigger = make_action(set, "trigger", XR_ACTION_TYPE_FLOAT_INPUT, {right});
  XrAction stick = make_action(set, "stick", XR_ACTION_TYPE_VECTOR2F_INPUT, {right});
  XrAction button = make_action(set, "confirm", XR_ACTION_TYPE_BOOLEAN_INPUT, {right});
  ASSERT_EQ(suggest(*c, "/interaction_profiles/khr/simple_controller",
                    {{button, "/user/hand/right/input/select/click"}}),
            XR_SUCCESS);
  ASSERT_EQ(suggest(*c, "/interaction_profiles/oculus/touch_controller",
                    {{trigger, "/user/hand/right/input/trigger/value"},
                     {stick, "/user/hand/right/input/thumbstick"},
                     {button, "/user/hand/right/input/a/click"}}),
            XR_SUCCESS);
  // The other profiles the issue names accept their own paths and refuse foreign ones.
  EXPECT_EQ(suggest(*c, "/interaction_profiles/valve/index_controller",
                    {{trigger, "/user/hand/right/input/trigger/value"},
                     {stick, "/user/hand/right/input/thumbstick"}}),
            XR_SUCCESS);
  EXPECT_EQ(suggest(*c, "/interaction_profiles/htc/vive_controller",
                    {{trigger, "/user/hand/right/input/trigger/value"},
                     {stick, "/user/hand/right/input/trackpad"}}),
            XR_SUCCESS);
  EXPECT_EQ(suggest(*c, "/interaction_profiles/microsoft/motion_controller",
                    {{trigger, "/user/hand/right/input/trigger/value"},
                     {stick, "/user/hand/right/input/thumbstick"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(*c, set), XR_SUCCESS);
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  ASSERT_EQ(frame_and_sync(*c, set), XR_SUCCESS);
  XrInteractionProfileState ps{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(c->session, right, &ps), XR_SUCCESS);
  EXPECT_EQ(ps.interactionProfile,
            path(*c, "/interaction_profiles/oculus/touch_controller"));  // the default device
  EXPECT_FLOAT_EQ(get_float(*c, trigger, right), 0.75f);
  EXPECT_TRUE(get_bool(*c, button, right));
  XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
  gi.action = stick;
  XrActionStateVector2f v{XR_TYPE_ACTION_STATE_VECTOR2F};
  ASSERT_EQ(xrGetActionStateVector2f(c->session, &gi, &v), XR_SUCCESS);
  EXPECT_TRUE(v.isActive);
  EXPECT_FLOAT_EQ(v.currentState.x, 0.5f);
  EXPECT_FLOAT_EQ(v.currentState.y, -0.25f);
}

TEST_F(SimTest, ActionErrorsFollowTheSpec) {
  expect_misuse();
  make_session();
  XrPath left = path(*c, "/user/hand/left");
  XrActionSet set = make_set(*c);
  XrAction a = make_action(set, "select", XR_ACTION_TYPE_BOOLEAN_INPUT, {left});
  EXPECT_EQ(suggest(*c, "/interaction_profiles/htc/vive_controller", {{a, "/user/hand/left/input/a/click"}}),
            XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(suggest(*c, "/interaction_profiles/nobody/controller", {{a, "/user/hand/left/input/a/click"}}),
            XR_ERROR_PATH_UNSUPPORTED);
  ASSERT_EQ(
      suggest(*c, "/interaction_profiles/khr/simple_controller", {{a, "/user/hand/left/input/select/click"}}),
      XR_SUCCESS);
  XrActionStateGetInfo gi{XR_TYPE_ACTION_STATE_GET_INFO};
  gi.action = a;
  XrActionStateBoolean st{XR_TYPE_ACTION_STATE_BOOLEAN};
  EXPECT_EQ(xrGetActionStateBoolean(c->session, &gi, &st), XR_ERROR_ACTIONSET_NOT_ATTACHED);
  ASSERT_EQ(attach(*c, set), XR_SUCCESS);
  EXPECT_EQ(attach(*c, set), XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  XrActionCreateInfo ci{XR_TYPE_ACTION_CREATE_INFO};
  std::snprintf(ci.actionName, sizeof ci.actionName, "late");
  std::snprintf(ci.localizedActionName, sizeof ci.localizedActionName, "Late");
  ci.actionType = XR_ACTION_TYPE_BOOLEAN_INPUT;
  XrAction late = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateAction(set, &ci, &late), XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  XrActionStateFloat fst{XR_TYPE_ACTION_STATE_FLOAT};
  EXPECT_EQ(xrGetActionStateFloat(c->session, &gi, &fst), XR_ERROR_ACTION_TYPE_MISMATCH);
  gi.subactionPath = path(*c, "/user/hand/right");
  EXPECT_EQ(xrGetActionStateBoolean(c->session, &gi, &st), XR_ERROR_PATH_UNSUPPORTED);
}

}  // namespace
}  // namespace wifixr::test
