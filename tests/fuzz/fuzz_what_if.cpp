// @brief libFuzzer: the what-if syntax ("channel KEY N", "move BSSID E,N", ...).
#include "assets/analysis/what_if.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto w = wifixr::assets::parse_what_if(wifixr::fuzz::text(data, size));
  if (w.ok()) (void)wifixr::assets::describe(w.value());
  return 0;
}
