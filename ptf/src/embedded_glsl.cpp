// @brief The ptf GLSL library as embedded at build time (generated ptf_glsl.cpp).
#include "ptf/embedded_text.hpp"

namespace wifixr::ptf {
namespace embedded {
extern const EmbeddedText ptf_glsl[];
extern const std::size_t ptf_glsl_count;
}  // namespace embedded

std::span<const EmbeddedText> builtin_glsl() {
  return {embedded::ptf_glsl, embedded::ptf_glsl_count};
}

}  // namespace wifixr::ptf
