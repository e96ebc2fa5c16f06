// @brief RAII owners for OpenXR handles: each destroys its handle once, with the matching
// xrDestroy* call, when reset, reassigned or destroyed. Move-only.
//
// Destruction order is the owner's declaration order reversed, so a struct that declares the
// session before its spaces and swapchains tears them down child first, as the spec requires.
#pragma once

#include <utility>

#include "xr_includes.hpp"

namespace wifixr::app {

template <typename Handle, XrResult(XRAPI_PTR* Destroy)(Handle)>
class XrOwner {
 public:
  XrOwner() = default;
  explicit XrOwner(Handle handle) : handle_(handle) {}
  ~XrOwner() { reset(); }
  XrOwner(XrOwner&& other) noexcept : handle_(std::exchange(other.handle_, XR_NULL_HANDLE)) {}
  XrOwner& operator=(XrOwner&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, XR_NULL_HANDLE);
    }
    return *this;
  }
  XrOwner(const XrOwner&) = delete;
  XrOwner& operator=(const XrOwner&) = delete;

  [[nodiscard]] Handle get() const { return handle_; }
  explicit operator bool() const { return handle_ != XR_NULL_HANDLE; }
  /// Destroys what is held and returns the slot for an xrCreate* call to fill.
  Handle* receive() {
    reset();
    return &handle_;
  }
  void reset() {
    if (handle_ != XR_NULL_HANDLE) Destroy(handle_);
    handle_ = XR_NULL_HANDLE;
  }

 private:
  Handle handle_ = XR_NULL_HANDLE;
};

using InstanceOwner = XrOwner<XrInstance, xrDestroyInstance>;
using SessionOwner = XrOwner<XrSession, xrDestroySession>;
using SpaceOwner = XrOwner<XrSpace, xrDestroySpace>;
using SwapchainOwner = XrOwner<XrSwapchain, xrDestroySwapchain>;
using ActionSetOwner = XrOwner<XrActionSet, xrDestroyActionSet>;  ///< destroys its actions too

}  // namespace wifixr::app
