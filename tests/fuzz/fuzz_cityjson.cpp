// @brief libFuzzer: the CityJSON 1.0/1.1 reader (vertices, transforms, boundaries, CRS).
#include "assets/import/cityjson.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)wifixr::assets::parse_cityjson("fuzz.city.json", wifixr::fuzz::text(data, size));
  return 0;
}
