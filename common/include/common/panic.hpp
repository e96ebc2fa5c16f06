/// @brief Broken contracts (bugs) fail fast with file:line; never used for user input.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace wifixr::detail {
[[noreturn]] inline void panic(const char* what, const char* file, int line) {
  std::fprintf(stderr, "wifixr: internal error: %s (%s:%d)\n", what, file, line);
  std::fflush(stderr);
  std::abort();
}
}  // namespace wifixr::detail

/// Abort with the failed condition's text and location when `cond` is false.
#define WIFIXR_ASSERT(cond) \
  ((cond) ? (void)0 : ::wifixr::detail::panic("assertion failed: " #cond, __FILE__, __LINE__))
/// Abort unconditionally with a message.
#define WIFIXR_PANIC(msg) ::wifixr::detail::panic(msg, __FILE__, __LINE__)
