// @brief Checked OpenXR calls as Result: a failing call becomes an Error that names the call, its
// XrResult and file:line; names of XrResult and XrSessionState values.
#pragma once

#include <string>

#include "common/result.hpp"
#include "xr_includes.hpp"

namespace wifixr::app {

/// "XR_ERROR_SESSION_LOST" etc. (from the header's reflection list; no instance needed).
const char* xr_result_name(XrResult result);
/// "XR_SESSION_STATE_FOCUSED" etc.
const char* xr_session_state_name(XrSessionState state);

/// The Error of a failed OpenXR call: where "openxr", reason "CALL failed: XR_ERROR_X at
/// FILE:LINE". XR_ERROR_RUNTIME_UNAVAILABLE and XR_ERROR_RUNTIME_FAILURE add how to get a runtime
/// (--simulator, or a headset runtime such as Monado).
Error xr_call_error(XrResult result, const char* call, const char* file, int line);

/// An Error of the OpenXR side that is not one call's result (where "openxr").
inline Error xr_fail(std::string reason) {
  return fail("openxr", std::move(reason));
}

}  // namespace wifixr::app

/// Evaluate an OpenXR call inside a function that returns Result<T> or Status; on a failure code
/// return its xr_call_error. Success codes (XR_SESSION_LOSS_PENDING, XR_EVENT_UNAVAILABLE, ...)
/// carry on.
#define XR_TRY(call)                                                                  \
  do {                                                                                \
    const XrResult xr_try_result_ = (call);                                           \
    if (XR_FAILED(xr_try_result_))                                                    \
      return ::wifixr::app::xr_call_error(xr_try_result_, #call, __FILE__, __LINE__); \
  } while (0)
