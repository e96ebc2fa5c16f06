/// @brief A text file compiled into the binary (cmake/EmbedText.cmake), e.g. the GLSL that user PTFs are
/// spliced into.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace wifixr::ptf {

struct EmbeddedText {
  const char* name;  ///< file name without folder ("ptf.glsl"), as written in `#include "..."`
  const char* text;  ///< whole file
};

/// ptf/glsl/*.glsl as embedded at build time (ptf.glsl, ptf_params.glsl).
std::span<const EmbeddedText> builtin_glsl();

}  // namespace wifixr::ptf
