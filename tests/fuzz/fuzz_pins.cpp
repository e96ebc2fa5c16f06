// @brief libFuzzer: the pins file (pins.geojson, a FeatureCollection of Points); what it accepts
// must write and read back the same.
#include "assets/analysis/pins.hpp"
#include "common/panic.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const wifixr::assets::EnuFrame frame(wifixr::assets::GeoPoint{38.9869, -76.9426, 20.0});
  auto pins = wifixr::assets::parse_pins("fuzz.geojson", wifixr::fuzz::text(data, size), frame);
  if (!pins.ok()) return 0;
  auto text = wifixr::assets::pins_geojson(*pins);
  if (!text.ok()) WIFIXR_PANIC("pins read but not writable");
  auto again = wifixr::assets::parse_pins("fuzz.geojson", *text, frame);
  if (!again.ok() || again->size() != pins->size()) WIFIXR_PANIC("pins written but not read back");
  return 0;
}
