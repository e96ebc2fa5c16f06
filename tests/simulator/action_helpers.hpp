/// @brief Small helpers the action tests share: paths, action sets, actions, suggestions, one synced frame.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <utility>
#include <vector>

#include "xr_test_client.hpp"

namespace wifixr::test {

/// xrStringToPath that fails the test when the string is refused.
inline XrPath path(XrClient& c, const char* s) {
  XrPath p = XR_NULL_PATH;
  EXPECT_EQ(xrStringToPath(c.instance, s, &p), XR_SUCCESS) << s;
  return p;
}

/// xrCreateAction with the name doubling as localized name; `result` receives the call's code.
inline XrAction make_action(XrActionSet set, const char* name, XrActionType type,
                            const std::vector<XrPath>& subs, XrResult* result = nullptr) {
  XrActionCreateInfo ci{XR_TYPE_ACTION_CREATE_INFO};
  std::snprintf(ci.actionName, sizeof ci.actionName, "%s", name);
  std::snprintf(ci.localizedActionName, sizeof ci.localizedActionName, "%s", name[0] ? name : "unnamed");
  ci.actionType = type;
  ci.countSubactionPaths = uint32_t(subs.size());
  ci.subactionPaths = subs.data();
  XrAction a = XR_NULL_HANDLE;
  XrResult r = xrCreateAction(set, &ci, &a);
  if (result)
    *result = r;
  else
    EXPECT_EQ(r, XR_SUCCESS) << name;
  return a;
}

/// The "gameplay" action set every action test uses.
inline XrActionSet make_set(XrClient& c) {
  XrActionSetCreateInfo ci{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::snprintf(ci.actionSetName, sizeof ci.actionSetName, "gameplay");
  std::snprintf(ci.localizedActionSetName, sizeof ci.localizedActionSetName, "Gameplay");
  XrActionSet s = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateActionSet(c.instance, &ci, &s), XR_SUCCESS);
  return s;
}

/// One xrSuggestInteractionProfileBindings call for `profile` with (action, binding path) pairs.
inline XrResult suggest(XrClient& c, const char* profile,
                        const std::vector<std::pair<XrAction, const char*>>& b) {
  std::vector<XrActionSuggestedBinding> v;
  for (auto& [a, p] : b) v.push_back({a, path(c, p)});
  XrInteractionProfileSuggestedBinding s{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
  s.interactionProfile = path(c, profile);
  s.countSuggestedBindings = uint32_t(v.size());
  s.suggestedBindings = v.data();
  return xrSuggestInteractionProfileBindings(c.instance, &s);
}

inline XrResult attach(XrClient& c, XrActionSet set) {
  XrSessionActionSetsAttachInfo ai{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  ai.countActionSets = 1;
  ai.actionSets = &set;
  return xrAttachSessionActionSets(c.session, &ai);
}

/// Waits a frame, syncs the set, and ends the frame; returns the sync result.
inline XrResult frame_and_sync(XrClient& c, XrActionSet set) {
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  XrResult r = xrWaitFrame(c.session, nullptr, &fs);
  if (r != XR_SUCCESS) return r;
  if ((r = xrBeginFrame(c.session, nullptr)) != XR_SUCCESS) return r;
  XrActiveActionSet active{set, XR_NULL_PATH};
  XrActionsSyncInfo si{XR_TYPE_ACTIONS_SYNC_INFO};
  si.countActiveActionSets = 1;
  si.activeActionSets = &active;
  XrResult sync = xrSyncActions(c.session, &si);
  XrFrameEndInfo ei{XR_TYPE_FRAME_END_INFO};
  ei.displayTime = fs.predictedDisplayTime;
  ei.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  if ((r = xrEndFrame(c.session, &ei)) != XR_SUCCESS) return r;
  return sync;
}

}  // namespace wifixr::test
