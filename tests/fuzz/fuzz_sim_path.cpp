// @brief libFuzzer: the simulator's scripted path file, and sampling it at a few times.
#include <vector>

#include "fuzz_util.hpp"
#include "path_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wifixr::sim;
  const auto path = wifixr::fuzz::as_file(data, size, "_path.txt");
  std::vector<PathSample> samples;
  std::string error;
  if (!load_path_script(path, TrackedState{}, samples, error) || samples.empty()) return 0;
  for (double t : {-1.0, 0.0, 0.5, 1e3}) (void)sample_by_time(samples, t);
  return 0;
}
