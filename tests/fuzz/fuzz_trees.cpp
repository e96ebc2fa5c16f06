// @brief libFuzzer: tree inventories (import) and the scene's trees CSV.
#include "assets/import/tree_inventory.hpp"
#include "assets/scene/trees.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wifixr::assets;
  const auto path = wifixr::fuzz::as_file(data, size, "_trees.csv");
  (void)read_tree_inventory(path, TreeInventoryOptions{});
  TreeInventoryOptions projected;
  projected.lat.clear();
  projected.lon.clear();
  if (auto crs = Crs::parse("EPSG:32618")) projected.crs = *crs;
  (void)read_tree_inventory(path, projected);
  (void)load_trees_csv(path, TreeColumns{}, EnuFrame(GeoPoint{38.9869, -76.9426, 0.0}));
  return 0;
}
