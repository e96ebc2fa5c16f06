// @brief libFuzzer: the planner's requirements file (JSON).
#include "assets/analysis/requirements.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)wifixr::assets::parse_requirements("fuzz.json", wifixr::fuzz::text(data, size));
  return 0;
}
