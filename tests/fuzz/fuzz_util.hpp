// @brief Shared bits of the libFuzzer targets: the input as text, or as a file for readers that
// only take a path (one per process, removed at exit).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace wifixr::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Writes the input to /tmp/wifixr_fuzz_<pid><suffix> and returns that path.
inline std::string as_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
  static const std::string path = [&] {
    std::string p = "/tmp/wifixr_fuzz_" + std::to_string(::getpid()) + suffix;
    static std::string keep;
    keep = p;
    std::atexit([] { std::remove(keep.c_str()); });
    return p;
  }();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  return path;
}

}  // namespace wifixr::fuzz
