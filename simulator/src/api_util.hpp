/// @brief Entry-point plumbing: the exception barrier every xr* function goes through.
#pragma once

#include <cstdio>
#include <exception>
#include <new>

#include "runtime.hpp"

namespace wifixr::sim {

/// Runs `body` under the runtime lock; no exception leaves (they become XR_ERROR_* codes).
template <class F>
XrResult guarded(const char* fn, F&& body) noexcept {
  try {
    std::unique_lock<std::recursive_mutex> lock(big_lock());
    return body(lock);
  } catch (const std::bad_alloc&) {
    return XR_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wifixr_simulator: %s: internal error: %s\n", fn, e.what());
    return XR_ERROR_RUNTIME_FAILURE;
  } catch (...) {
    std::fprintf(stderr, "wifixr_simulator: %s: internal error\n", fn);
    return XR_ERROR_RUNTIME_FAILURE;
  }
}

#define SIM_GUARD(name) guarded(name, [&]([[maybe_unused]] std::unique_lock<std::recursive_mutex> & lock) -> XrResult
#define SIM_END )

/// Common check for `const T* info` structs: non-null and of the expected type.
template <class T>
bool bad_struct(const T* p, XrStructureType t) {
  return p == nullptr || p->type != t;
}

void print_error(const char* fn, const std::string& what);

/// The body of xrDestroy{Session,Space,Swapchain,ActionSet,Action}: XR_ERROR_HANDLE_INVALID unless
/// `handle` is a live object of `type`, else `destroy(object)` (which frees it and its children).
template <class T, class Handle>
XrResult destroy_handle(const char* fn, Handle handle, ObjType type, void (*destroy)(T*)) {
  return SIM_GUARD(fn) {
    T* object = lookup<T>(raw(handle), type);
    if (!object) return XR_ERROR_HANDLE_INVALID;
    destroy(object);
    return XR_SUCCESS;
  }
  SIM_END;
}

}  // namespace wifixr::sim
