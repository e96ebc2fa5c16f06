// @brief libFuzzer: the OpenStreetMap XML (.osm) reader.
#include "assets/import/footprints.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)wifixr::assets::parse_osm_xml("fuzz.osm", wifixr::fuzz::text(data, size));
  return 0;
}
