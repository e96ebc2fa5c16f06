/// @brief Splits a loop over [0, n) across threads: bakes, survey simulation and analysis grids.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace wifixr {

/// Runs fn(begin, end) over [0, n) split into min(threads, n) contiguous chunks of equal size
/// (the last may be shorter), one per thread; the calling thread takes the first chunk and
/// returns once all are done. threads ≤ 1 or n ≤ 1: one inline call fn(0, n). Threads are
/// started per call (cheap next to the row-sized work it is used for). `fn` must be safe to
/// call concurrently on disjoint ranges; it must not throw (a throw in a worker terminates).
template <typename Fn>
void parallel_for(std::size_t n, int threads, Fn&& fn) {
  const std::size_t t =
      std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), n));
  if (t <= 1) {
    fn(std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  const std::size_t chunk = (n + t - 1) / t;
  for (std::size_t k = 1; k < t; ++k) {
    const std::size_t b = k * chunk, e = std::min(n, b + chunk);
    if (b < e) pool.emplace_back([&fn, b, e] { fn(b, e); });
  }
  fn(std::size_t{0}, std::min(n, chunk));
  for (auto& th : pool) th.join();
}

}  // namespace wifixr
