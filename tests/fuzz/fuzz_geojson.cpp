// @brief libFuzzer: GeoJSON footprints, then the building tag rules and polygon clean-up.
#include "assets/import/building_tags.hpp"
#include "assets/import/footprints.hpp"
#include "assets/import/polygon.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wifixr::assets;
  auto src = parse_geojson("fuzz.geojson", wifixr::fuzz::text(data, size));
  if (!src.ok()) return 0;
  for (const auto& f : src->features) {
    (void)building_role(f.tags);
    (void)building_heights(f.tags, HeightRules{});
    for (const auto& poly : f.polygons) {
      Polygon2 p;
      for (std::size_t r = 0; r < poly.rings.size(); ++r) {
        Ring2 ring;
        for (const auto& v : poly.rings[r]) ring.emplace_back(v.x * 1e5, v.y * 1e5);
        (r == 0 ? p.outer : p.holes.emplace_back()) = std::move(ring);
      }
      (void)clean_polygon(std::move(p));
    }
  }
  return 0;
}
