// @brief Checked OpenXR calls: failures throw XrError with the call text, result name and file:line.
#pragma once

#include <stdexcept>
#include <string>

#include "xr_includes.hpp"

namespace wifixr::app {

class XrError : public std::runtime_error {
 public:
  XrError(XrResult result, const std::string& message) : std::runtime_error(message), result_(result) {}
  [[nodiscard]] XrResult result() const { return result_; }

 private:
  XrResult result_;
};

/// "XR_ERROR_SESSION_LOST" etc. (from the header's reflection list; no instance needed).
const char* xr_result_name(XrResult result);
/// "XR_SESSION_STATE_FOCUSED" etc.
const char* xr_session_state_name(XrSessionState state);

[[noreturn]] void throw_xr_error(XrResult result, const char* call, const char* file, int line);

}  // namespace wifixr::app

/// Evaluate an OpenXR call; throw XrError naming the call and location on failure. Success codes
/// such as XR_SESSION_LOSS_PENDING pass through as the expression's value.
#define XR_CHECK(call)                                                                                  \
  [&]() -> XrResult {                                                                                   \
    const XrResult xr_check_result_ = (call);                                                           \
    if (XR_FAILED(xr_check_result_)) ::wifixr::app::throw_xr_error(xr_check_result_, #call, __FILE__, __LINE__); \
    return xr_check_result_;                                                                            \
  }()
