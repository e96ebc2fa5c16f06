// @brief libFuzzer: the simulator's JSON configuration file (WIFIXR_SIM_CONFIG).
#include <cstdlib>

#include "config.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = wifixr::fuzz::as_file(data, size, "_sim.json");
  ::setenv("WIFIXR_SIM_CONFIG", path.c_str(), 1);
  wifixr::sim::SimConfig config;
  std::string error;
  (void)wifixr::sim::load_config(config, error);
  return 0;
}
