// @brief XrResult names and the XR_CHECK failure path.
#include "xr_check.hpp"

namespace wifixr::app {

const char* xr_result_name(XrResult result) {
  switch (result) {
#define WIFIXR_XR_RESULT_CASE(name, value) \
  case name:                               \
    return #name;
    XR_LIST_ENUM_XrResult(WIFIXR_XR_RESULT_CASE)
#undef WIFIXR_XR_RESULT_CASE
    default:
      return "XR_UNKNOWN_RESULT";
  }
}

const char* xr_session_state_name(XrSessionState state) {
  switch (state) {
#define WIFIXR_XR_STATE_CASE(name, value) \
  case name:                              \
    return #name;
    XR_LIST_ENUM_XrSessionState(WIFIXR_XR_STATE_CASE)
#undef WIFIXR_XR_STATE_CASE
    default:
      return "XR_SESSION_STATE_UNKNOWN";
  }
}

void throw_xr_error(XrResult result, const char* call, const char* file, int line) {
  throw XrError(result, std::string(call) + " failed: " + xr_result_name(result) + " at " + file + ":" +
                            std::to_string(line));
}

}  // namespace wifixr::app
