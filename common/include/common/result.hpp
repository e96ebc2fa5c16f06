/// @brief Expected failures as values: Result<T> holds a T or an Error with a human reason.
///
/// Use for anything a user can cause (missing file, bad row, bad manifest field, PTF that does
/// not compile). Broken contracts (bugs) use WIFIXR_PANIC from common/panic.hpp instead.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace wifixr {

/// One expected failure. `where` names the place (file, file:line, or file:field) and `reason`
/// says what is wrong in words a user can act on. `message()` joins them as "where: reason".
struct Error {
  std::string where;
  std::string reason;

  [[nodiscard]] std::string message() const { return where.empty() ? reason : where + ": " + reason; }
};

/// A value or an Error. Cheap to move; check `ok()` before `value()`.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  [[nodiscard]] bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }

  [[nodiscard]] const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

/// Result for operations that produce nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

/// Build an Error in one expression: `return fail(path, "not a glTF file");`
inline Error fail(std::string where, std::string reason) { return Error{std::move(where), std::move(reason)}; }

}  // namespace wifixr
