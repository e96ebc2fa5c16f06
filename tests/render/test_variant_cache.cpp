// @brief VariantCache: failed builds are kept (not retried), bounded and evicted like built ones.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "render/variant_cache.hpp"

namespace wifixr::render {
namespace {

using Cache = VariantCache<int, std::unique_ptr<int>>;
using State = Cache::State;

// Before the fix a failed background build left a null entry that eviction skipped: a PTF whose
// variants could not be built grew the map by one entry per feature set, forever.
TEST(VariantCache, FailedBuildsAreBoundedAndEvicted) {
  Cache cache(3);
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(cache.use(k), nullptr);
    EXPECT_FALSE(cache.start(k).has_value()) << k;
    cache.fail(k, "vkCreateGraphicsPipelines failed (" + std::to_string(k) + ")");
    EXPECT_LE(cache.size(), 3u) << k;
  }
  EXPECT_EQ(cache.count(State::kFailed), 3u);
  EXPECT_EQ(cache.use(0), nullptr);  // evicted: the next draw may try again
  const Cache::Entry* last = cache.use(9);
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->state, State::kFailed);  // kept: not rebuilt every frame
  EXPECT_EQ(last->error, "vkCreateGraphicsPipelines failed (9)");
}

TEST(VariantCache, BuiltEntriesGoLeastRecentlyUsedFirst) {
  Cache cache(2);
  (void)cache.start(1);
  cache.finish(1, std::make_unique<int>(10));
  (void)cache.start(2);
  cache.finish(2, std::make_unique<int>(20));
  ASSERT_NE(cache.use(1), nullptr);
  auto evicted = cache.start(3);
  ASSERT_TRUE(evicted.has_value());
  EXPECT_EQ(**evicted, 20);  // handed back for deferred destruction
  EXPECT_EQ(cache.use(2), nullptr);
  EXPECT_EQ(*cache.use(1)->value, 10);
  EXPECT_EQ(cache.use(3)->state, State::kBuilding);
}

TEST(VariantCache, BuildsInProgressAreNeverEvictedNorCounted) {
  Cache cache(1);
  (void)cache.start(1);
  EXPECT_FALSE(cache.start(2).has_value());
  EXPECT_EQ(cache.size(), 2u);
  cache.finish(1, std::make_unique<int>(1));
  cache.finish(1, std::make_unique<int>(99));  // not building any more: ignored
  EXPECT_EQ(*cache.use(1)->value, 1);
  EXPECT_TRUE(cache.start(3).has_value());  // 1 was the only finished entry
  EXPECT_EQ(cache.use(2)->state, State::kBuilding);
  cache.fail(7, "never started");  // ignored
  EXPECT_EQ(cache.find(7), nullptr);
}

}  // namespace
}  // namespace wifixr::render
