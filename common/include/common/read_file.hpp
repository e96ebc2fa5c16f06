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
#include <utility>

#include "common/result.hpp"

namespace wifixr {

/// The default cap for small text inputs: 16 MiB (a campus manifest or PTF is a few kB).
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{16} << 20;
/// The cap for large inputs: import extracts (a city's OSM file), images, meshes: 1 GiB.
inline constexpr std::size_t kMaxLargeFileBytes = std::size_t{1} << 30;

/// An open regular file, checked as read_file() checks it, for readers that take it in blocks
/// (a city's .osm extract need not be held whole). Move-only; closes the file when destroyed.
class InputFile {
 public:
  /// Opens `path` (symlinks followed) without blocking. Fails, with the path as Error::where,
  /// exactly as read_file() does: missing (kNotFound), not a regular file (kInvalid), open
  /// refused (kIo), or a size over `max_bytes` (kTooLarge).
  static Result<InputFile> open(const std::filesystem::path& path, const std::string& what = "file",
                                std::size_t max_bytes = kMaxTextFileBytes) {
    const std::string where = path.string();
    if (where.empty()) return fail(what, "no path given (empty file name)");
    // O_NONBLOCK: opening a FIFO with no writer would otherwise block before fstat() can refuse it.
    InputFile f(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC), where, what, max_bytes);
    if (f.fd_ < 0) {
      const int err = errno;
      if (err == ENOENT || err == ENOTDIR) return fail(where, what + " does not exist", ErrorKind::kNotFound);
      return fail(where, "cannot open " + what + ": " + std::strerror(err), ErrorKind::kIo);
    }
    struct stat st {};
    if (::fstat(f.fd_, &st) != 0) {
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
    f.size_ = static_cast<std::size_t>(st.st_size);
    if (static_cast<unsigned long long>(st.st_size) > max_bytes) return f.too_large();
    return f;
  }

  InputFile(InputFile&& o) noexcept
      : fd_(std::exchange(o.fd_, -1)),
        where_(std::move(o.where_)),
        what_(std::move(o.what_)),
        max_(o.max_),
        size_(o.size_),
        read_(o.read_) {}
  InputFile& operator=(InputFile&&) = delete;
  ~InputFile() {
    if (fd_ >= 0) ::close(fd_);
  }

  /// Reads up to `n` bytes into `buf`: how many (0 at the end). Fails (kIo) when the OS refuses,
  /// or (kTooLarge) when the file has grown past `max_bytes` since it was opened.
  Result<std::size_t> read(char* buf, std::size_t n) {
    for (;;) {
      const ssize_t got = ::read(fd_, buf, n);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) return fail(where_, "cannot read " + what_ + ": " + std::strerror(errno), ErrorKind::kIo);
      read_ += static_cast<std::size_t>(got);
      if (read_ > max_) return too_large();
      return static_cast<std::size_t>(got);
    }
  }
  /// The size when opened, bytes.
  [[nodiscard]] std::size_t size() const { return size_; }
  /// The path as given, for messages.
  [[nodiscard]] const std::string& where() const { return where_; }

 private:
  InputFile(int fd, std::string where, std::string what, std::size_t max)
      : fd_(fd), where_(std::move(where)), what_(std::move(what)), max_(max) {}
  Error too_large() const {
    return fail(where_,
                what_ + " larger than " + std::to_string(max_ >> 20) + " MiB (" + std::to_string(max_) +
                    " bytes), the limit for this input",
                ErrorKind::kTooLarge);
  }

  int fd_ = -1;
  std::string where_, what_;
  std::size_t max_ = 0, size_ = 0, read_ = 0;
};

/// Reads the whole of `path` (symlinks followed). `what` names the kind of file in messages
/// ("scene manifest", "PTF file"). Fails, with the path as Error::where, when the file does not
/// exist ("<what> does not exist"), is not a regular file ("not a regular file (a directory)"),
/// cannot be opened or read (the OS reason), or holds more than `max_bytes` bytes. Error::kind
/// is kNotFound, kInvalid (not a regular file), kIo (open/read refused) or kTooLarge.
/// The bytes are returned as they are (binary files too: glTF, PNG, layers).
inline Result<std::string> read_file(const std::filesystem::path& path, const std::string& what = "file",
                                     std::size_t max_bytes = kMaxTextFileBytes) {
  WIFIXR_TRY_ASSIGN(auto file, InputFile::open(path, what, max_bytes));
  std::string text;
  text.reserve(file.size());
  char buf[65536];
  for (;;) {
    WIFIXR_TRY_ASSIGN(const std::size_t n, file.read(buf, sizeof buf));
    if (n == 0) break;
    text.append(buf, n);
  }
  return text;
}

}  // namespace wifixr
