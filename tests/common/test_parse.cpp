// @brief parse_number: accepted spellings, the reasons of refusals, and agreement with from_chars.
#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <random>
#include <string>

#include "common/parse.hpp"

namespace wifixr {
namespace {

TEST(ParseNumber, AcceptsDecimalScientificPlusAndBlanks) {
  EXPECT_EQ(parse_number<double>("12").value(), 12.0);
  EXPECT_EQ(parse_number<double>(" -3.5\t").value(), -3.5);
  EXPECT_EQ(parse_number<double>("+1e-3").value(), 1e-3);
  EXPECT_EQ(parse_number<double>(".5").value(), 0.5);
  EXPECT_EQ(parse_number<float>("0.25").value(), 0.25f);
  EXPECT_EQ(parse_number<int>("+42").value(), 42);
  EXPECT_EQ(parse_number<long long>("-9000000000").value(), -9000000000LL);
  EXPECT_EQ(parse_number<unsigned>("1F", {}, {.base = 16}).value(), 31u);
}

TEST(ParseNumber, RefusalsNameTheFieldAndTheText) {
  const auto empty = parse_number<double>("  ", "trees.csv:3: height_m");
  EXPECT_EQ(empty.error().message(), "trees.csv:3: height_m: empty");
  EXPECT_EQ(empty.error().kind, ErrorKind::kInvalid);
  EXPECT_EQ(parse_number<double>(" 10m ").error().reason, "not a number: '10m'");
  EXPECT_EQ(parse_number<double>("1,5").error().reason, "not a number: '1,5'");
  EXPECT_EQ(parse_number<double>("inf").error().reason, "not a finite number");
  EXPECT_EQ(parse_number<double>("nan").error().reason, "not a finite number");
  EXPECT_EQ(parse_number<double>("infinity!").error().reason, "not a number: 'infinity!'");
  EXPECT_EQ(parse_number<double>("1e999").error().reason, "not a number: '1e999'");
  EXPECT_EQ(parse_number<int>("99999999999").error().reason, "not a number: '99999999999'");
  EXPECT_EQ(parse_number<int>("2.5").error().reason, "not a number: '2.5'");
  EXPECT_EQ(parse_number<double>("0x10").error().reason, "not a number: '0x10'");
  EXPECT_EQ(parse_number<double>(std::string(60, '7') + "x").error().reason,
            "not a number: '" + std::string(40, '7') + "'");
}

TEST(ParseNumber, SyntaxSwitchesAreHonoured) {
  const NumberSyntax strict{.trim = false, .plus = false};
  EXPECT_FALSE(parse_number<double>(" 1", {}, strict));
  EXPECT_FALSE(parse_number<double>("1 ", {}, strict));
  EXPECT_FALSE(parse_number<double>("+1", {}, strict));
  EXPECT_EQ(parse_number<double>(" ", {}, strict).error().reason, "not a number: ' '");
  EXPECT_TRUE(std::isinf(parse_number<double>("-inf", {}, {.finite = false}).value()));
  EXPECT_TRUE(std::isnan(parse_number<double>("nan", {}, {.finite = false}).value()));
}

TEST(ParseNumber, LeadingNumberHandsBackTheRest) {
  const auto r = parse_leading_number<double>(" 12.5 ft");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->value, 12.5);
  EXPECT_EQ(r->rest, " ft");
  EXPECT_FALSE(parse_leading_number<double>("ft"));
  EXPECT_EQ(parse_leading_number<double>("inf m").error().reason, "not a finite number");
}

// The fast decimal path must give from_chars's double bit for bit.
TEST(ParseNumber, FastPathEqualsFromChars) {
  std::mt19937_64 gen(20);
  for (int k = 0; k < 20000; ++k) {
    const std::uint64_t m = gen() % 1000000000000000ULL;
    const int frac = int(gen() % 16);
    std::string s = std::to_string(m);
    if (frac > 0) {
      if (s.size() <= std::size_t(frac)) s.insert(0, std::size_t(frac) + 1 - s.size(), '0');
      s.insert(s.size() - std::size_t(frac), ".");
    }
    if (gen() % 2) s.insert(0, "-");
    double want = 0;
    std::from_chars(s.data(), s.data() + s.size(), want);
    EXPECT_EQ(parse_number<double>(s).value(), want) << s;
  }
}

}  // namespace
}  // namespace wifixr
