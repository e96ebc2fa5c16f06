// @brief OpenXR 1.0 rules a conformance run checks (issue 21): state order, names, profiles, haptics, events,
// form factors.
#include <map>
#include <set>
#include <string>

#include "action_helpers.hpp"
#include "sim_test_support.hpp"

namespace wifixr::test {
namespace {

// The session state machine's allowed edges (spec "Session Lifecycle"); LOSS_PENDING may follow any
// state of a created session.
bool allowed_transition(XrSessionState from, XrSessionState to) {
  if (to == XR_SESSION_STATE_LOSS_PENDING) return true;
  static const std::set<std::pair<XrSessionState, XrSessionState>> edges = {
      {XR_SESSION_STATE_UNKNOWN, XR_SESSION_STATE_IDLE},
      {XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY},
      {XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING},
      {XR_SESSION_STATE_READY, XR_SESSION_STATE_SYNCHRONIZED},
      {XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE},
      {XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING},
      {XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_FOCUSED},
      {XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED},
      {XR_SESSION_STATE_FOCUSED, XR_SESSION_STATE_VISIBLE},
      {XR_SESSION_STATE_STOPPING, XR_SESSION_STATE_IDLE},
  };
  return edges.count({from, to}) != 0;
}

void expect_spec_order(const std::vector<XrSessionState>& states) {
  XrSessionState prev = XR_SESSION_STATE_UNKNOWN;
  for (size_t i = 0; i < states.size(); ++i) {
    EXPECT_TRUE(allowed_transition(prev, states[i])) << "state event " << i << ": " << int(prev) << " -> "
                                                     << int(states[i]) << " is not a spec transition";
    prev = states[i];
  }
}

XrResult begin(XrClient& c) {
  XrSessionBeginInfo bi{XR_TYPE_SESSION_BEGIN_INFO};
  bi.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  return xrBeginSession(c.session, &bi);
}

// Rule 1: an exit request while READY (begun, no frame waited yet) goes through SYNCHRONIZED.
TEST_F(SimTest, ExitBeforeTheFirstFrameGoesThroughSynchronized) {
  make_session();
  c->poll_events();
  ASSERT_EQ(c->state, XR_SESSION_STATE_READY);
  ASSERT_EQ(begin(*c), XR_SUCCESS);
  ASSERT_EQ(c->request_exit_and_end(), XR_SUCCESS) << c->failure;
  const std::vector<XrSessionState> expected = {XR_SESSION_STATE_IDLE,         XR_SESSION_STATE_READY,
                                                XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING,
                                                XR_SESSION_STATE_IDLE,         XR_SESSION_STATE_EXITING};
  EXPECT_EQ(c->states, expected);
  expect_spec_order(c->states);
}

// Rule 1 with the simulator's own exit: after one waited frame (SYNCHRONIZED) and from FOCUSED.
TEST_F(SimTest, ExitAfterFramesKeepsTheSpecOrderFromEveryState) {
  set_env("WIFIXR_SIM_EXIT_AFTER_FRAMES", "1");
  make_session();
  c->poll_events();
  ASSERT_EQ(begin(*c), XR_SUCCESS);
  // The first ended frame takes the session to FOCUSED and, being the last, straight on to STOPPING.
  ASSERT_EQ(c->frame({{{0, 0, 0, 1}, {0, 0, 0, 1}}}), XR_SUCCESS) << c->failure;
  c->poll_events();
  ASSERT_EQ(c->state, XR_SESSION_STATE_STOPPING);
  ASSERT_EQ(xrEndSession(c->session), XR_SUCCESS);
  c->poll_events();
  EXPECT_EQ(c->state, XR_SESSION_STATE_EXITING);
  expect_spec_order(c->states);
}

// Rule 2: empty names are XR_ERROR_NAME_INVALID; badly formed ones stay PATH_FORMAT_INVALID.
TEST_F(SimTest, EmptyActionAndActionSetNamesAreNameInvalid) {
  expect_misuse();
  make_session();
  XrActionSetCreateInfo ci{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::snprintf(ci.localizedActionSetName, sizeof ci.localizedActionSetName, "Nameless");
  XrActionSet bad = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateActionSet(c->instance, &ci, &bad), XR_ERROR_NAME_INVALID);
  std::snprintf(ci.actionSetName, sizeof ci.actionSetName, "Upper Case");
  EXPECT_EQ(xrCreateActionSet(c->instance, &ci, &bad), XR_ERROR_PATH_FORMAT_INVALID);
  XrActionSet set = make_set(*c);
  XrResult r = XR_SUCCESS;
  make_action(set, "", XR_ACTION_TYPE_BOOLEAN_INPUT, {}, &r);
  EXPECT_EQ(r, XR_ERROR_NAME_INVALID);
  make_action(set, "no/slash", XR_ACTION_TYPE_BOOLEAN_INPUT, {}, &r);
  EXPECT_EQ(r, XR_ERROR_PATH_FORMAT_INVALID);
}

// Rule 3: each core profile's documented binding paths (OpenXR 1.0 "Interaction Profile Paths"),
// written out here independently of the runtime's data file. Type letters: b boolean, f float,
// v vector2f, p pose, h haptic.
struct ProfileCase {
  const char* profile;
  std::vector<std::string> user_paths;
  std::vector<std::pair<std::string, char>> common;                       // on every user path
  std::map<std::string, std::vector<std::pair<std::string, char>>> only;  // on one user path
};

std::vector<std::pair<std::string, char>> stick(const std::string& base, bool click, bool touch,
                                                bool force = false) {
  std::vector<std::pair<std::string, char>> v{{base + "/x", 'f'}, {base + "/y", 'f'}, {base, 'v'}};
  if (click) v.push_back({base + "/click", 'b'});
  if (touch) v.push_back({base + "/touch", 'b'});
  if (force) v.push_back({base + "/force", 'f'});
  return v;
}

std::vector<std::pair<std::string, char>> join(std::vector<std::vector<std::pair<std::string, char>>> parts) {
  std::vector<std::pair<std::string, char>> out;
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

const std::vector<std::pair<std::string, char>> kHandPoses = {{"/input/grip/pose", 'p'},
                                                              {"/input/aim/pose", 'p'}};
const std::vector<std::string> kHands = {"/user/hand/left", "/user/hand/right"};

std::vector<ProfileCase> core_profiles() {
  return {
      {"/interaction_profiles/khr/simple_controller",
       kHands,
       join(
           {{{"/input/select/click", 'b'}, {"/input/menu/click", 'b'}, {"/output/haptic", 'h'}}, kHandPoses}),
       {}},
      {"/interaction_profiles/google/daydream_controller",
       kHands,
       join({{{"/input/select/click", 'b'}}, stick("/input/trackpad", true, true), kHandPoses}),
       {}},
      {"/interaction_profiles/htc/vive_controller",
       kHands,
       join({{{"/input/system/click", 'b'},
              {"/input/squeeze/click", 'b'},
              {"/input/menu/click", 'b'},
              {"/input/trigger/click", 'b'},
              {"/input/trigger/value", 'f'},
              {"/output/haptic", 'h'}},
             stick("/input/trackpad", true, true),
             kHandPoses}),
       {}},
      {"/interaction_profiles/htc/vive_pro",
       {"/user/head"},
       {{"/input/system/click", 'b'},
        {"/input/volume_up/click", 'b'},
        {"/input/volume_down/click", 'b'},
        {"/input/mute_mic/click", 'b'}},
       {}},
      {"/interaction_profiles/microsoft/motion_controller",
       kHands,
       join({{{"/input/menu/click", 'b'},
              {"/input/squeeze/click", 'b'},
              {"/input/trigger/value", 'f'},
              {"/output/haptic", 'h'}},
             stick("/input/thumbstick", true, false),
             stick("/input/trackpad", true, true),
             kHandPoses}),
       {}},
      {"/interaction_profiles/microsoft/xbox_controller",
       {"/user/gamepad"},
       join({{{"/input/menu/click", 'b'},
              {"/input/view/click", 'b'},
              {"/input/a/click", 'b'},
              {"/input/b/click", 'b'},
              {"/input/x/click", 'b'},
              {"/input/y/click", 'b'},
              {"/input/dpad_down/click", 'b'},
              {"/input/dpad_right/click", 'b'},
              {"/input/dpad_up/click", 'b'},
              {"/input/dpad_left/click", 'b'},
              {"/input/shoulder_left/click", 'b'},
              {"/input/shoulder_right/click", 'b'},
              {"/input/trigger_left/value", 'f'},
              {"/input/trigger_right/value", 'f'},
              {"/output/haptic_left", 'h'},
              {"/output/haptic_right", 'h'},
              {"/output/haptic_left_trigger", 'h'},
              {"/output/haptic_right_trigger", 'h'}},
             stick("/input/thumbstick_left", true, false),
             stick("/input/thumbstick_right", true, false)}),
       {}},
      {"/interaction_profiles/oculus/go_controller",
       kHands,
       join({{{"/input/system/click", 'b'}, {"/input/trigger/click", 'b'}, {"/input/back/click", 'b'}},
             stick("/input/trackpad", true, true),
             kHandPoses}),
       {}},
      {"/interaction_profiles/oculus/touch_controller",
       kHands,
       join({{{"/input/squeeze/value", 'f'},
              {"/input/trigger/value", 'f'},
              {"/input/trigger/touch", 'b'},
              {"/input/thumbrest/touch", 'b'},
              {"/output/haptic", 'h'}},
             stick("/input/thumbstick", true, true),
             kHandPoses}),
       {{"/user/hand/left",
         {{"/input/x/click", 'b'},
          {"/input/x/touch", 'b'},
          {"/input/y/click", 'b'},
          {"/input/y/touch", 'b'},
          {"/input/menu/click", 'b'}}},
        {"/user/hand/right",
         {{"/input/a/click", 'b'},
          {"/input/a/touch", 'b'},
          {"/input/b/click", 'b'},
          {"/input/b/touch", 'b'},
          {"/input/system/click", 'b'}}}}},
      {"/interaction_profiles/valve/index_controller",
       kHands,
       join({{{"/input/system/click", 'b'},
              {"/input/system/touch", 'b'},
              {"/input/a/click", 'b'},
              {"/input/a/touch", 'b'},
              {"/input/b/click", 'b'},
              {"/input/b/touch", 'b'},
              {"/input/squeeze/value", 'f'},
              {"/input/squeeze/force", 'f'},
              {"/input/trigger/click", 'b'},
              {"/input/trigger/value", 'f'},
              {"/input/trigger/touch", 'b'},
              {"/output/haptic", 'h'}},
             stick("/input/thumbstick", true, true),
             stick("/input/trackpad", false, true, true),
             kHandPoses}),
       {}},
  };
}

TEST_F(SimTest, EveryCoreInteractionProfileAcceptsItsDocumentedPaths) {
  make_session();
  XrActionSet set = make_set(*c);
  std::map<char, XrAction> by_type = {
      {'b', make_action(set, "button", XR_ACTION_TYPE_BOOLEAN_INPUT, {})},
      {'f', make_action(set, "analogue", XR_ACTION_TYPE_FLOAT_INPUT, {})},
      {'v', make_action(set, "stick", XR_ACTION_TYPE_VECTOR2F_INPUT, {})},
      {'p', make_action(set, "pose", XR_ACTION_TYPE_POSE_INPUT, {})},
      {'h', make_action(set, "buzz", XR_ACTION_TYPE_VIBRATION_OUTPUT, {})},
  };
  for (const ProfileCase& pc : core_profiles()) {
    std::vector<std::string> paths;  // owns the strings the suggestion points at
    std::vector<std::pair<XrAction, char>> types;
    for (const std::string& user : pc.user_paths) {
      for (auto& [comp, t] : pc.common) paths.push_back(user + comp), types.push_back({by_type[t], t});
      auto it = pc.only.find(user);
      if (it != pc.only.end())
        for (auto& [comp, t] : it->second) paths.push_back(user + comp), types.push_back({by_type[t], t});
    }
    // The whole documented list in one suggestion, then each path alone (a refusal names the path).
    std::vector<std::pair<XrAction, const char*>> all;
    for (size_t i = 0; i < paths.size(); ++i) all.push_back({types[i].first, paths[i].c_str()});
    EXPECT_EQ(suggest(*c, pc.profile, all), XR_SUCCESS)
        << pc.profile << " with its " << all.size() << " paths";
    for (size_t i = 0; i < paths.size(); ++i)
      EXPECT_EQ(suggest(*c, pc.profile, {all[i]}), XR_SUCCESS) << pc.profile << " " << paths[i];
  }
  // The example, and component parents (the runtime picks the sub-component).
  EXPECT_EQ(suggest(*c, "/interaction_profiles/google/daydream_controller",
                    {{by_type['b'], "/user/hand/left/input/select/click"}}),
            XR_SUCCESS);
  EXPECT_EQ(suggest(*c, "/interaction_profiles/oculus/touch_controller",
                    {{by_type['b'], "/user/hand/right/input/trigger"},
                     {by_type['f'], "/user/hand/right/input/squeeze"}}),
            XR_SUCCESS);
  EXPECT_EQ(suggest(*c, "/interaction_profiles/microsoft/xbox_controller",
                    {{by_type['f'], "/user/gamepad/input/trigger_left"}}),
            XR_SUCCESS);
}

TEST_F(SimTest, InteractionProfilesRefuseForeignPathsAndUserPaths) {
  expect_misuse();
  make_session();
  XrActionSet set = make_set(*c);
  XrAction b = make_action(set, "button", XR_ACTION_TYPE_BOOLEAN_INPUT, {});
  XrAction h = make_action(set, "buzz", XR_ACTION_TYPE_VIBRATION_OUTPUT, {});
  const std::vector<std::pair<const char*, std::pair<XrAction, const char*>>> refused = {
      {"/interaction_profiles/oculus/touch_controller", {b, "/user/hand/left/input/a/click"}},   // right only
      {"/interaction_profiles/oculus/touch_controller", {b, "/user/hand/right/input/x/click"}},  // left only
      {"/interaction_profiles/microsoft/xbox_controller", {b, "/user/hand/left/input/a/click"}},
      {"/interaction_profiles/htc/vive_pro", {b, "/user/hand/left/input/system/click"}},
      {"/interaction_profiles/htc/vive_controller", {b, "/user/head/input/system/click"}},
      {"/interaction_profiles/google/daydream_controller", {h, "/user/hand/left/output/haptic"}},
      {"/interaction_profiles/oculus/go_controller", {h, "/user/hand/right/output/haptic"}},
      {"/interaction_profiles/khr/simple_controller", {b, "/user/hand/left/input/trigger/value"}},
      {"/interaction_profiles/valve/index_controller", {b, "/user/hand/left/input/menu/click"}},
      {"/interaction_profiles/microsoft/motion_controller", {b, "/user/hand/left/input/thumbstick/touch"}},
      {"/interaction_profiles/microsoft/xbox_controller", {b, "/user/gamepad/input/select/click"}},
  };
  for (auto& [profile, binding] : refused)
    EXPECT_EQ(suggest(*c, profile, {binding}), XR_ERROR_PATH_UNSUPPORTED) << profile << " " << binding.second;
}

// Rule 4: a subaction path that is no path at all is PATH_INVALID; a real path the action was not
// created with is PATH_UNSUPPORTED; for xrApplyHapticFeedback and xrStopHapticFeedback alike.
TEST_F(SimTest, HapticSubactionPathsFollowTheSpec) {
  expect_misuse();
  make_session();
  XrPath left = path(*c, "/user/hand/left"), right = path(*c, "/user/hand/right");
  XrActionSet set = make_set(*c);
  XrAction buzz = make_action(set, "buzz", XR_ACTION_TYPE_VIBRATION_OUTPUT, {left});
  ASSERT_EQ(
      suggest(*c, "/interaction_profiles/khr/simple_controller", {{buzz, "/user/hand/left/output/haptic"}}),
      XR_SUCCESS);
  ASSERT_EQ(attach(*c, set), XR_SUCCESS);
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;
  ASSERT_EQ(frame_and_sync(*c, set), XR_SUCCESS);
  XrHapticVibration vib{XR_TYPE_HAPTIC_VIBRATION};
  vib.amplitude = 0.5f;
  vib.duration = XR_MIN_HAPTIC_DURATION;
  const auto* header = reinterpret_cast<const XrHapticBaseHeader*>(&vib);
  XrHapticActionInfo hi{XR_TYPE_HAPTIC_ACTION_INFO};
  hi.action = buzz;
  hi.subactionPath = left;
  EXPECT_EQ(xrApplyHapticFeedback(c->session, &hi, header), XR_SUCCESS);
  EXPECT_EQ(xrStopHapticFeedback(c->session, &hi), XR_SUCCESS);
  hi.subactionPath = XR_NULL_PATH;  // all of the action's subaction paths
  EXPECT_EQ(xrApplyHapticFeedback(c->session, &hi, header), XR_SUCCESS);
  EXPECT_EQ(xrStopHapticFeedback(c->session, &hi), XR_SUCCESS);
  hi.subactionPath = right;  // a real top-level path, not one the action was created with
  EXPECT_EQ(xrApplyHapticFeedback(c->session, &hi, header), XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(xrStopHapticFeedback(c->session, &hi), XR_ERROR_PATH_UNSUPPORTED);
  hi.subactionPath = XrPath(0xdead0000beefull);  // never handed out by xrStringToPath
  EXPECT_EQ(xrApplyHapticFeedback(c->session, &hi, header), XR_ERROR_PATH_INVALID);
  EXPECT_EQ(xrStopHapticFeedback(c->session, &hi), XR_ERROR_PATH_INVALID);
}

// Rule 5: the interaction-profile-changed event comes from xrSyncActions only.
TEST_F(SimTest, ProfileChangedEventIsQueuedOnlyBySyncActions) {
  make_session();
  XrPath left = path(*c, "/user/hand/left");
  XrActionSet set = make_set(*c);
  XrAction select = make_action(set, "select", XR_ACTION_TYPE_BOOLEAN_INPUT, {left});
  ASSERT_EQ(suggest(*c, "/interaction_profiles/khr/simple_controller",
                    {{select, "/user/hand/left/input/select/click"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(*c, set), XR_SUCCESS);
  c->poll_events();
  EXPECT_EQ(c->profile_changed_events, 0) << "queued by xrAttachSessionActionSets";
  XrInteractionProfileState ps{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(c->session, left, &ps), XR_SUCCESS);
  EXPECT_EQ(ps.interactionProfile, XR_NULL_PATH) << "profile changed before the first xrSyncActions";
  ASSERT_EQ(c->run_until_focused(), XR_SUCCESS) << c->failure;  // frames, no sync
  EXPECT_EQ(c->profile_changed_events, 0) << "queued by the frame loop";
  ASSERT_EQ(frame_and_sync(*c, set), XR_SUCCESS);
  c->poll_events();
  EXPECT_EQ(c->profile_changed_events, 1);
  ASSERT_EQ(xrGetCurrentInteractionProfile(c->session, left, &ps), XR_SUCCESS);
  EXPECT_EQ(ps.interactionProfile, path(*c, "/interaction_profiles/khr/simple_controller"));
  ASSERT_EQ(frame_and_sync(*c, set), XR_SUCCESS);
  c->poll_events();
  EXPECT_EQ(c->profile_changed_events, 1) << "no change, no event";
}

// Rule 6: a form factor the runtime lacks, or one no spec defines, is FORM_FACTOR_UNSUPPORTED. The
// core validation layer refuses an undefined enum value itself (VALIDATION_FAILURE) before the runtime
// sees it; that variant checks the layer's answer.
TEST_F(SimTest, UnsupportedFormFactorsAreFormFactorUnsupported) {
  expect_misuse();
  ASSERT_EQ(c->create_instance({}), XR_SUCCESS) << c->failure;
  XrSystemGetInfo gi{XR_TYPE_SYSTEM_GET_INFO};
  XrSystemId id = XR_NULL_SYSTEM_ID;
  gi.formFactor = XR_FORM_FACTOR_HANDHELD_DISPLAY;
  EXPECT_EQ(xrGetSystem(c->instance, &gi, &id), XR_ERROR_FORM_FACTOR_UNSUPPORTED);
  gi.formFactor = XrFormFactor(0x7fff0000);
  EXPECT_EQ(xrGetSystem(c->instance, &gi, &id),
            c->xr_validation_layer ? XR_ERROR_VALIDATION_FAILURE : XR_ERROR_FORM_FACTOR_UNSUPPORTED);
  gi.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  EXPECT_EQ(xrGetSystem(c->instance, &gi, &id), XR_SUCCESS);
}

}  // namespace
}  // namespace wifixr::test
