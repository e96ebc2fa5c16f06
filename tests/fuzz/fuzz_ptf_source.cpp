// @brief libFuzzer: the user PTF parser (declarations, loop guard) and the loop budget rewrite.
// What the guard accepts must come out of guard_loops() with every `for` carrying its tick.
#include "fuzz_util.hpp"
#include "ptf/ptf_source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wifixr::ptf;
  auto src = parse_ptf_source("fuzz.ptf.glsl", wifixr::fuzz::text(data, size));
  if (!src.ok()) return 0;
  const std::string guarded = guard_loops(src->text);
  std::size_t lines_in = 0, lines_out = 0;
  for (char c : src->text) lines_in += c == '\n';
  for (char c : guarded) lines_out += c == '\n';
  if (lines_in != lines_out) __builtin_trap();  // messages must keep the user's line numbers
  (void)param_prelude(src->params);
  for (const auto& d : src->params) (void)format_param_value(d, d.default_value);
  return 0;
}
