/// @brief Guards for every JSON read: a nesting-depth bound checked before parsing, and short
/// excerpts of values for error messages.
///
/// nlohmann-json parses recursively, so 100k levels of `[` overflow the stack before any error
/// can be reported; json_nesting_ok() scans the text first (skipping strings) and refuses input
/// nested deeper than kMaxJsonDepth. Messages quote values through excerpt() so a hostile file
/// cannot make an error line tens of kilobytes long.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace wifixr {

/// Deepest nesting of arrays and objects any of our JSON inputs accepts (real files use < 10).
inline constexpr int kMaxJsonDepth = 256;

/// Ok when no array/object in `text` nests deeper than `max_depth`; else the Error
/// "<where>: JSON nested deeper than N levels". Brackets inside strings (escapes honoured) are
/// not counted. Malformed text that stays shallow passes: the parser reports it.
inline Status json_nesting_ok(const std::string& where, std::string_view text,
                              int max_depth = kMaxJsonDepth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth)
        return fail(where, "JSON nested deeper than " + std::to_string(max_depth) + " levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return Ok{};
}

/// At most `max_chars` bytes of `s` for a message, with "... (N bytes)" appended when cut.
/// Control characters are shown as '?', so a value cannot drive the user's terminal.
inline std::string excerpt(std::string_view s, std::size_t max_chars = 80) {
  std::string out;
  const std::size_t n = s.size() < max_chars ? s.size() : max_chars;
  out.reserve(n + 24);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    out += (c < 0x20 || c == 0x7f) ? '?' : static_cast<char>(c);
  }
  if (n < s.size()) out += "... (" + std::to_string(s.size()) + " bytes)";
  return out;
}

}  // namespace wifixr
