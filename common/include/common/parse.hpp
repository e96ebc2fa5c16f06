/// @brief One way to read a number from text: std::from_chars (locale-free, no exceptions),
/// whole-field by default, failing as a Result whose Error names the field and says why.
///
/// Every parser of user text (CSV cells, manifest fields, command-line values, script tokens)
/// reads numbers through parse_number() so that the accepted spellings and the messages agree:
///   - the reason is "empty", "not a number: '<text>'" (the trimmed text, first 40 characters),
///     or "not a finite number" (nan / inf where NumberSyntax::finite asks for a finite value);
///   - Error::where is the caller's context (a file:line, a field or option name), kind kInvalid.
/// Accepted: decimal and scientific notation ("12", "-3.5", "1e-3", ".5"), "inf"/"nan" only
/// when `finite` is off. Not accepted: hex floats, thousands separators, locale decimal commas.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "common/result.hpp"

namespace wifixr {

/// How lenient a field is; the defaults suit hand-edited CSV cells and command-line values.
struct NumberSyntax {
  bool trim = true;    ///< spaces and tabs around the number are ignored
  bool plus = true;    ///< a leading '+' is accepted ("+3.5"); from_chars alone refuses it
  bool finite = true;  ///< floating point only: nan and ±inf are refused
  int base = 10;       ///< integers only: 2..36 (16 reads "1F" / "1f"; no "0x" prefix)
};

/// Spaces and tabs removed from both ends (not newlines: callers split lines first).
inline std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// A number read from the front of a text, and what follows it (a unit, a separator, ...).
template <typename T>
struct LeadingNumber {
  T value{};
  std::string_view rest;  ///< a view into the parsed text, after the number (not trimmed)
};

namespace detail {

// Plain decimals of at most 15 digits: mantissa and 10^k are exact doubles, so one IEEE division
// rounds correctly and equals from_chars (Clinger's fast path). Returns the characters used, 0 if
// the text is not of that form (from_chars then decides).
inline std::size_t fast_decimal(std::string_view s, double& out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  std::size_t i = !s.empty() && s[0] == '-' ? 1 : 0;
  std::uint64_t m = 0;
  int digits = 0, frac = -1;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      m = m * 10 + static_cast<std::uint64_t>(c - '0');
      ++digits;
      if (frac >= 0) ++frac;
    } else if (c == '.' && frac < 0) {
      frac = 0;
    } else {
      return 0;  // an exponent, a letter or a second '.': the general parser decides
    }
  }
  if (digits == 0 || digits > 15 || frac == 0) return 0;
  double v = static_cast<double>(m);
  if (frac > 0) v /= kPow10[frac];
  out = s[0] == '-' ? -v : v;
  return s.size();
}

inline Error not_a_number(std::string_view where, std::string_view shown) {
  return fail(std::string(where), "not a number: '" + std::string(shown.substr(0, 40)) + "'");
}

}  // namespace detail

namespace detail {

// The number at the front of `text` with nan/inf allowed; `shown` is the text named in messages.
template <typename T>
Result<LeadingNumber<T>> leading_number(std::string_view text, std::string_view where,
                                        const NumberSyntax& syntax) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "parse_number reads numbers");
  const std::string_view shown = syntax.trim ? trim_blanks(text) : text;
  if (shown.empty()) return fail(std::string(where), "empty");
  std::string_view s = syntax.trim ? text.substr(static_cast<std::size_t>(shown.data() - text.data())) : text;
  if (syntax.plus && s.front() == '+') s.remove_prefix(1);
  T v{};
  const char* end = nullptr;
  if constexpr (std::is_same_v<T, double>) {
    if (fast_decimal(s, v) == s.size()) end = s.data() + s.size();
  }
  if (!end) {
    std::from_chars_result r{};
    if constexpr (std::is_floating_point_v<T>) {
      r = std::from_chars(s.data(), s.data() + s.size(), v);
    } else {
      r = std::from_chars(s.data(), s.data() + s.size(), v, syntax.base);
    }
    if (r.ec != std::errc()) return not_a_number(where, shown);
    end = r.ptr;
  }
  return LeadingNumber<T>{v, s.substr(static_cast<std::size_t>(end - s.data()))};
}

template <typename T>
bool refused_as_infinite(T v, const NumberSyntax& syntax) {
  if constexpr (std::is_floating_point_v<T>) return syntax.finite && !std::isfinite(v);
  return false;
}

}  // namespace detail

/// Reads a number of type T (an integer or floating-point type) from the start of `text`; the
/// rest is handed back untouched. Fails when no number starts there (after blanks and a '+', if
/// the syntax allows them), on overflow, or on nan/inf when `finite` is set.
template <typename T>
Result<LeadingNumber<T>> parse_leading_number(std::string_view text, std::string_view where = {},
                                              const NumberSyntax& syntax = {}) {
  auto r = detail::leading_number<T>(text, where, syntax);
  if (r && detail::refused_as_infinite(r->value, syntax))
    return fail(std::string(where), "not a finite number");
  return r;
}

/// Reads the whole of `text` (blanks around it allowed by default) as a number of type T.
/// `where` becomes Error::where: pass "file:line", "--option" or a field name.
template <typename T>
Result<T> parse_number(std::string_view text, std::string_view where = {}, const NumberSyntax& syntax = {}) {
  WIFIXR_TRY_ASSIGN(const LeadingNumber<T> n, detail::leading_number<T>(text, where, syntax));
  if (!(syntax.trim ? trim_blanks(n.rest) : n.rest).empty()) {
    return detail::not_a_number(where, syntax.trim ? trim_blanks(text) : text);
  }
  if (detail::refused_as_infinite(n.value, syntax)) return fail(std::string(where), "not a finite number");
  return n.value;
}

}  // namespace wifixr
