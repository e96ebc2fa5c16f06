/// @brief Expected failures as values: Result<T> holds a T or an Error with a human reason.
///
/// Use for anything a user can cause (missing file, bad row, bad manifest field, PTF that does
/// not compile). Broken contracts (bugs) use WIFIXR_PANIC from common/panic.hpp instead.
#pragma once

#include <string>
#include <utility>
#include <variant>

#include "common/panic.hpp"

namespace wifixr {

/// What kind of failure an Error is, for callers that react differently (retry, exit code,
/// "create it first" hints). The message stays the user-facing part; kinds never replace it.
enum class ErrorKind {
  kInvalid,   ///< the input is there but wrong: bad syntax, a number out of range, a missing field
  kNotFound,  ///< a named file, network or key does not exist
  kIo,        ///< the OS refused: cannot open, read or write
  kTooLarge,  ///< the input exceeds a size limit
};

/// One expected failure. `where` names the place (file, file:line, or file:field) and `reason`
/// says what is wrong in words a user can act on. `message()` joins them as "where: reason".
struct Error {
  std::string where;
  std::string reason;
  ErrorKind kind = ErrorKind::kInvalid;

  [[nodiscard]] std::string message() const { return where.empty() ? reason : where + ": " + reason; }
};

namespace detail {
[[noreturn]] inline void result_misuse(const char* what, const Error* e) {
  const std::string text = std::string(what) + (e ? " (the error: " + e->message() + ")" : std::string());
  panic(text.c_str(), __FILE__, __LINE__);
}
}  // namespace detail

/// A value or an Error. Cheap to move; check `ok()` before `value()`: value() on an error (and
/// error() on a value) is a bug and aborts with the error's message, never throws.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  [[nodiscard]] bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return *checked(); }
  const T& value() const& { return *checked(); }
  T&& value() && { return std::move(*checked()); }
  T* operator->() { return checked(); }
  const T* operator->() const { return checked(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  /// The value, or `fallback` when this is an error (the error is dropped).
  T value_or(T fallback) const& { return ok() ? std::get<0>(v_) : std::move(fallback); }

  [[nodiscard]] const Error& error() const {
    if (const Error* e = std::get_if<1>(&v_)) return *e;
    detail::result_misuse("Result::error() called on a value", nullptr);
  }

 private:
  T* checked() {
    if (T* v = std::get_if<0>(&v_)) return v;
    detail::result_misuse("Result::value() called on an error", std::get_if<1>(&v_));
  }
  const T* checked() const { return const_cast<Result*>(this)->checked(); }

  std::variant<T, Error> v_;
};

/// Result for operations that produce nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

/// Build an Error in one expression: `return fail(path, "not a glTF file");`
inline Error fail(std::string where, std::string reason, ErrorKind kind = ErrorKind::kInvalid) {
  return Error{std::move(where), std::move(reason), kind};
}

}  // namespace wifixr

#define WIFIXR_RESULT_CONCAT_(a, b) a##b
#define WIFIXR_RESULT_CONCAT(a, b) WIFIXR_RESULT_CONCAT_(a, b)

/// Passes an error up in one line: `WIFIXR_TRY(write_png(path, img));` returns the Error of a
/// failed Result/Status from the enclosing function (whose own Result type may differ).
#define WIFIXR_TRY(expr)                                                            \
  do {                                                                              \
    if (auto&& wifixr_try_ = (expr); !wifixr_try_.ok()) return wifixr_try_.error(); \
  } while (0)

/// Declares or assigns from a Result, or passes its error up: `WIFIXR_TRY_ASSIGN(auto mesh,
/// load_gltf(path));` then `mesh` is the value (moved out of the Result).
#define WIFIXR_TRY_ASSIGN(lhs, expr) \
  WIFIXR_TRY_ASSIGN_(WIFIXR_RESULT_CONCAT(wifixr_try_result_, __LINE__), lhs, expr)
#define WIFIXR_TRY_ASSIGN_(tmp, lhs, expr) \
  auto tmp = (expr);                       \
  if (!tmp.ok()) return tmp.error();       \
  lhs = std::move(tmp).value()
