/// @brief The one whole-file read: refuses special files and caps the size.
///
/// Reading `/dev/zero`, a FIFO or a character device with a plain ifstream never ends (or blocks
/// in open()), and a huge file exhausts memory. Every reader of a small text input (PTF source,
/// scene manifest, requirements, GeoJSON, ...) goes through read_file() instead: it opens
/// without blocking, refuses anything that is not a regular file, and stops at `max_bytes`.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <string>

#include "common/result.hpp"

namespace wifixr {

/// The default cap for small text inputs: 16 MiB (a campus manifest or PTF is a few kB).
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{16} << 20;
/// The cap for large inputs: import extracts (a city's OSM file), images, meshes: 1 GiB.
inline constexpr std::size_t kMaxLargeFileBytes = std::size_t{1} << 30;

/// Reads the whole of `path` (symlinks followed). `what` names the kind of file in messages
/// ("scene manifest", "PTF file"). Fails, with the path as Error::where, when the file does not
/// exist ("<what> does not exist"), is not a regular file ("not a regular file (a directory)"),
/// cannot be opened or read (the OS reason), or holds more than `max_bytes` bytes. Error::kind
/// is kNotFound, kInvalid (not a regular file), kIo (open/read refused) or kTooLarge.
/// The bytes are returned as they are (binary files too: glTF, PNG, layers).
inline Result<std::string> read_file(const std::filesystem::path& path, const std::string& what = "file",
                                     std::size_t max_bytes = kMaxTextFileBytes) {
  const std::string where = path.string();
  if (where.empty()) return fail(what, "no path given (empty file name)");
  // O_NONBLOCK: opening a FIFO with no writer would otherwise block before fstat() can refuse it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR) return fail(where, what + " does not exist", ErrorKind::kNotFound);
    return fail(where, "cannot open " + what + ": " + std::strerror(err), ErrorKind::kIo);
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    return fail(where, "cannot open " + what + ": " + std::strerror(errno), ErrorKind::kIo);
  }
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISDIR(st.st_mode)    ? "a directory"
                       : S_ISFIFO(st.st_mode) ? "a FIFO"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "a special file";
    return fail(where, std::string("not a regular file (") + kind + "); expected a " + what);
  }
  const auto too_large = [&] {
    return fail(where,
                what + " larger than " + std::to_string(max_bytes >> 20) + " MiB (" +
                    std::to_string(max_bytes) + " bytes), the limit for this input",
                ErrorKind::kTooLarge);
  };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) return too_large();
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(where, "cannot read " + what + ": " + std::strerror(errno), ErrorKind::kIo);
    }
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) return too_large();  // grew while reading
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace wifixr
