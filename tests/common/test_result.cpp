// @brief Result: values and errors, the error kind, one-line propagation, misuse as a clear abort.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "common/result.hpp"

namespace wifixr {
namespace {

Result<int> half(int v) {
  if (v % 2) return fail("half", std::to_string(v) + " is odd");
  return v / 2;
}

Result<int> quarter(int v) {
  WIFIXR_TRY_ASSIGN(const int h, half(v));
  WIFIXR_TRY_ASSIGN(const int q, half(h));
  return q;
}

Status check_even(int v) {
  WIFIXR_TRY(half(v));
  return Ok{};
}

TEST(Result, HoldsAValueOrAnError) {
  const Result<int> ok = half(8);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok.value(), 4);
  const Result<int> bad = half(3);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message(), "half: 3 is odd");
  EXPECT_EQ(bad.error().kind, ErrorKind::kInvalid);
  EXPECT_EQ(fail("x.csv", "gone", ErrorKind::kNotFound).kind, ErrorKind::kNotFound);
}

TEST(Result, TryPassesTheFirstErrorUp) {
  EXPECT_EQ(quarter(12).value(), 3);
  EXPECT_EQ(quarter(6).error().reason, "3 is odd");
  EXPECT_EQ(quarter(5).error().reason, "5 is odd");
  EXPECT_TRUE(check_even(2).ok());
  EXPECT_EQ(check_even(1).error().where, "half");
}

TEST(Result, TryAssignMovesTheValueOut) {
  auto make = [](bool good) -> Result<std::unique_ptr<int>> {
    if (!good) return fail("make", "refused");
    return std::make_unique<int>(7);
  };
  auto use = [&](bool good) -> Result<int> {
    WIFIXR_TRY_ASSIGN(std::unique_ptr<int> p, make(good));
    return *p;
  };
  EXPECT_EQ(use(true).value(), 7);
  EXPECT_EQ(use(false).error().message(), "make: refused");
}

using ResultDeathTest = ::testing::Test;

TEST_F(ResultDeathTest, ValueOfAnErrorAbortsWithTheMessage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const Result<int> bad = half(3);
  EXPECT_DEATH((void)bad.value(), "value\\(\\) called on an error \\(the error: half: 3 is odd\\)");
  EXPECT_DEATH((void)half(4).error(), "error\\(\\) called on a value");
}

}  // namespace
}  // namespace wifixr
