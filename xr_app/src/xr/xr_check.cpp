// @brief XrResult names and the XR_TRY failure path.
#include "xr_check.hpp"

namespace wifixr::app {

const char* xr_result_name(XrResult result) {
  switch (result) {
#define WIFIXR_XR_RESULT_CASE(name, value) \
  case name:                               \
    return #name;
    XR_LIST_ENUM_XrResult(WIFIXR_XR_RESULT_CASE)
#undef WIFIXR_XR_RESULT_CASE
        default : return "XR_UNKNOWN_RESULT";
  }
}

const char* xr_session_state_name(XrSessionState state) {
  switch (state) {
#define WIFIXR_XR_STATE_CASE(name, value) \
  case name:                              \
    return #name;
    XR_LIST_ENUM_XrSessionState(WIFIXR_XR_STATE_CASE)
#undef WIFIXR_XR_STATE_CASE
        default : return "XR_SESSION_STATE_UNKNOWN";
  }
}

Error xr_call_error(XrResult result, const char* call, const char* file, int line) {
  std::string reason =
      std::string(call) + " failed: " + xr_result_name(result) + " at " + file + ":" + std::to_string(line);
  if (result == XR_ERROR_RUNTIME_UNAVAILABLE || result == XR_ERROR_RUNTIME_FAILURE)
    reason +=
        "\n  No OpenXR runtime is active. Run with --simulator to use the bundled simulator, or "
        "install a headset runtime (e.g. Monado) and make it the active runtime.";
  return xr_fail(std::move(reason));
}

}  // namespace wifixr::app
