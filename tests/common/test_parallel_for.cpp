// @brief parallel_for: every index once, chunks contiguous, inline for one thread or tiny loops.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "common/parallel_for.hpp"

namespace wifixr {
namespace {

TEST(ParallelFor, CoversEveryIndexOnce) {
  for (const std::size_t n : {0u, 1u, 2u, 7u, 100u, 1001u}) {
    for (const int threads : {-1, 0, 1, 2, 3, 8, 64}) {
      std::vector<std::atomic<int>> seen(n);
      parallel_for(n, threads, [&](std::size_t b, std::size_t e) {
        ASSERT_LE(b, e);
        for (std::size_t i = b; i < e; ++i) seen[i]++;
      });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << "n " << n << " threads " << threads;
    }
  }
}

TEST(ParallelFor, OneThreadRunsInlineInOneCall) {
  int calls = 0;
  const auto self = std::this_thread::get_id();
  parallel_for(50, 1, [&](std::size_t b, std::size_t e) {
    ++calls;
    EXPECT_EQ(b, 0u);
    EXPECT_EQ(e, 50u);
    EXPECT_EQ(std::this_thread::get_id(), self);
  });
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace wifixr
