/// @brief Atomic output: write to a temporary file beside the target, then rename over it.
///
/// A reader never sees a half-written file, and a failed write leaves the old file untouched.
///
/// What may be replaced (issue 22): a rename replaces whatever sits at the target, so a FIFO, a
/// device node or a folder named as an output would silently become a regular file. Every output
/// therefore goes through check_output_file() first:
///   - an empty path, or one ending in '/', is refused ("no output path given", "names a folder");
///   - nothing there, or a regular file: fine (a regular file keeps its permission bits);
///   - a symlink is followed on purpose: the file it points at is replaced and the link stays, so
///     a linked output keeps working; a dangling link is refused, as is a link to a non-file;
///   - anything else (folder, FIFO, socket, device) is refused, naming what it is.
/// The parent folders are created when missing, and removed again if the write then fails.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <system_error>
#include <vector>

#include "common/result.hpp"

namespace wifixr {

namespace detail {

inline const char* file_kind(mode_t m) {
  return S_ISREG(m)    ? "a file"
         : S_ISDIR(m)  ? "a directory"
         : S_ISFIFO(m) ? "a FIFO"
         : S_ISCHR(m)  ? "a character device"
         : S_ISBLK(m)  ? "a block device"
         : S_ISSOCK(m) ? "a socket"
         : S_ISLNK(m)  ? "a symlink"
                       : "a special file";
}

}  // namespace detail

/// Where an output file at `path` will really be written: `path` itself, or the target of the
/// symlink at `path`. Fails (Error::where = the path as given) when the path is empty, ends in a
/// separator, or names something that is not a regular file (see the header comment).
inline Result<std::filesystem::path> resolve_output_file(const std::filesystem::path& path,
                                                         const std::string& what = "output") {
  namespace fs = std::filesystem;
  const std::string where = path.string();
  if (where.empty()) return fail(what, "no output path given (empty file name)");
  if (!path.has_filename() || path.filename() == "." || path.filename() == "..")
    return fail(where, "names a folder, not a file (expected a file name for the " + what + ")");
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return path;
    if (errno == ENOTDIR) return fail(where, "a parent of the " + what + " is not a folder");
    return fail(where, std::string("cannot inspect the ") + what + ": " + std::strerror(errno));
  }
  fs::path target = path;
  if (S_ISLNK(st.st_mode)) {
    std::error_code ec;
    target = fs::canonical(path, ec);
    if (ec)
      return fail(where, "is a symlink to a missing file (refused; remove the link or its target's folder)");
    if (::stat(target.c_str(), &st) != 0)
      return fail(where, std::string("cannot inspect the symlink's target: ") + std::strerror(errno));
  }
  if (S_ISREG(st.st_mode)) return target;
  std::string msg = std::string("exists and is not a regular file (") + detail::file_kind(st.st_mode) + ")";
  if (target != path) msg += " behind a symlink (" + target.string() + ")";
  return fail(where, msg + "; refusing to replace it with the " + what);
}

/// Ok when `path` could be written by write_file_atomic(); checks only, writes nothing. Commands
/// that write several files call this for each before writing the first.
inline Status check_output_file(const std::filesystem::path& path, const std::string& what = "output") {
  WIFIXR_TRY(resolve_output_file(path, what));
  return Ok{};
}

/// Ok when `dir` is missing (it will be created) or is a folder (or a symlink to one).
inline Status check_output_dir(const std::filesystem::path& dir, const std::string& what = "output folder") {
  const std::string where = dir.string();
  if (where.empty()) return fail(what, "no folder given (empty path)");
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) {
      // A dangling symlink or a missing parent is fine only if the folder could be created.
      struct stat lst {};
      if (::lstat(dir.c_str(), &lst) == 0) return fail(where, "is a symlink to a missing folder");
      return Ok{};
    }
    if (errno == ENOTDIR) return fail(where, "a parent of the " + what + " is not a folder");
    return fail(where, std::string("cannot inspect the ") + what + ": " + std::strerror(errno));
  }
  if (!S_ISDIR(st.st_mode))
    return fail(where, std::string("exists and is not a folder (") + detail::file_kind(st.st_mode) +
                           "); expected the " + what);
  return Ok{};
}

/// Creates `dir` and its missing parents; on success `created` lists the folders made, deepest
/// last, so a failed write can remove them again with remove_created_dirs().
inline Status create_output_dirs(const std::filesystem::path& dir,
                                 std::vector<std::filesystem::path>& created) {
  namespace fs = std::filesystem;
  if (dir.empty()) return Ok{};
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec)
      return fail(it->string(), "cannot create folder: " + ec.message());
    created.push_back(*it);
  }
  if (!fs::is_directory(dir, ec)) return fail(dir.string(), "is not a folder");
  return Ok{};
}

/// Removes the folders create_output_dirs() made (only while they are empty), deepest first.
inline void remove_created_dirs(const std::vector<std::filesystem::path>& created) {
  std::error_code ec;
  for (auto it = created.rbegin(); it != created.rend(); ++it) std::filesystem::remove(*it, ec);
}

/// Write `bytes` to `path` atomically: a new temporary file beside the target (created
/// exclusively, never through a link), then rename over the target. Refuses targets that
/// check_output_file() refuses; follows a symlink to its regular file. No fsync.
inline Status write_file_atomic(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  namespace fs = std::filesystem;
  WIFIXR_TRY_ASSIGN(const fs::path target, resolve_output_file(path));
  const std::string where = path.string();
  std::vector<fs::path> created;
  if (target.has_parent_path()) {
    if (Status s = create_output_dirs(target.parent_path(), created); !s.ok()) return s;
  }
  mode_t mode = 0666;  // the umask applies, as for any new file
  struct stat old {};
  const bool replacing = ::stat(target.c_str(), &old) == 0;
  static std::atomic<unsigned> counter{0};
  fs::path tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = target;
    tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, mode);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int err = errno;
    remove_created_dirs(created);
    return fail(where, std::string("cannot open for writing: ") + std::strerror(err));
  }
  if (replacing) (void)::fchmod(fd, old.st_mode & 07777);
  const auto* p = reinterpret_cast<const char*>(bytes.data());
  std::size_t left = bytes.size();
  int err = 0;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  std::error_code ec;
  if (err != 0) {
    fs::remove(tmp, ec);
    remove_created_dirs(created);
    return fail(where, std::string("write failed: ") + std::strerror(err));
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    err = errno;
    fs::remove(tmp, ec);
    remove_created_dirs(created);
    return fail(where, std::string("cannot rename the temporary file into place: ") + std::strerror(err));
  }
  return Ok{};
}

inline Status write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  return write_file_atomic(path, std::as_bytes(std::span(text.data(), text.size())));
}

/// Keeps a file that did not load as it is, out of the way of a fresh one: renames `file` to
/// `file.broken-STAMP` (a caller's time stamp), or `...-2`, `-3`, ... when that name is taken; the
/// new path. Errors (kIo): the rename failed (the file is then where it was).
inline Result<std::filesystem::path> set_aside_broken_file(const std::filesystem::path& file,
                                                           const std::string& stamp) {
  std::error_code ec;
  std::filesystem::path aside = file;
  aside += ".broken-" + stamp;
  for (int n = 2; std::filesystem::exists(std::filesystem::symlink_status(aside, ec)); ++n) {
    aside = file;
    aside += ".broken-" + stamp + "-" + std::to_string(n);
  }
  std::filesystem::rename(file, aside, ec);
  if (ec) return fail(file.string(), "cannot set the broken file aside: " + ec.message(), ErrorKind::kIo);
  return aside;
}

}  // namespace wifixr
