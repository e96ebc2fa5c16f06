// @brief Trees CSV: good rows kept with the right ENU placement, bad rows rejected with their line numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "assets/scene/trees.hpp"
#include "test_util.hpp"

namespace wifixr::assets {
namespace {

namespace fs = std::filesystem;
const GeoPoint kOrigin{38.9869, -76.9426, 10.0};

TEST(Trees, GoodRowsKeptBadRowsRejectedWithLineNumbers) {
  const fs::path p = test::scratch_dir() / "trees.csv";
  test::write_text(p,
                   "id,species,lat,lon,height_m,crown_m,rotation_deg\r\n"  // 1
                   "1,red maple,38.9869,-76.9426,12.5,8,90\r\n"            // 2 good, at the origin
                   "2,oak,abc,-76.9426,10,6,0\r\n"                         // 3 lat not a number
                   "\r\n"                                                  // 4 blank, skipped
                   "3,\"elm, american\",38.9879,-76.9426,+14,7.5,0\r\n"    // 5 good, quoted comma, '+'
                   "4,oak,38.9869,-76.9426,,6,0\r\n"                       // 6 height empty
                   "5,oak,95.0,-76.9426,10,6,0\r\n"                        // 7 lat out of range
                   "6,\"ginkgo\nbiloba\",38.9869,-76.9416,9,5,45\r\n"      // 8–9 good, newline in quotes
                   "7,oak,38.9869,-76.9426,-3,6,0\r\n"                     // 10 negative height
                   "8,oak,38.9869,-76.9426,10,6\r\n"                       // 11 too few fields
                   "9,oak,38.9869,-76.9426,10m,6,0\r\n"                    // 12 trailing garbage
                   "10,oak,38.9869,-76.9426,10,0,0\r\n"                    // 13 zero crown
                   "11,oak,38.9869,-76.9426,10,6,north\r\n");              // 14 rotation not a number
  auto inv = load_trees_csv(p, TreeColumns{}, EnuFrame(kOrigin));
  ASSERT_TRUE(inv.ok()) << inv.error().message();
  EXPECT_EQ(inv->rows_read, 11u);  // the header and the blank line are not rows
  ASSERT_EQ(inv->trees.size(), 3u);
  const std::vector<std::size_t> lines = {3, 6, 7, 10, 11, 12, 13, 14};
  const char* reasons[] = {"lat: not a number: 'abc'",       "height_m: empty",
                           "lat: 95.0 out of range",         "height_m: -3 out of range",
                           "has 6 fields, the header has 7", "height_m: not a number: '10m'",
                           "crown_m: 0 out of range",        "rotation_deg: not a number: 'north'"};
  std::vector<std::size_t> got_lines;
  for (const auto& r : inv->rejected) got_lines.push_back(r.line);
  ASSERT_EQ(got_lines, lines);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_NE(inv->rejected[i].reason.find(reasons[i]), std::string::npos) << inv->rejected[i].reason;
  }

  const TreeInstance& a = inv->trees[0];
  EXPECT_NEAR(a.base_enu_m.x, 0.0f, 0.01f);
  EXPECT_NEAR(a.base_enu_m.y, 0.0f, 0.01f);
  EXPECT_EQ(a.base_enu_m.z, 0.0f);  // trees stand on the ground plane
  EXPECT_FLOAT_EQ(a.height_m, 12.5f);
  EXPECT_FLOAT_EQ(a.crown_m, 8.0f);
  EXPECT_NEAR(a.yaw_rad, std::numbers::pi_v<float> / 2, 1e-6f);
  const TreeInstance& b = inv->trees[1];
  EXPECT_NEAR(b.base_enu_m.y, 111.0f, 0.5f);  // 0.001° north
  EXPECT_NEAR(b.base_enu_m.x, 0.0f, 0.01f);
  EXPECT_FLOAT_EQ(b.height_m, 14.0f);
  const TreeInstance& c = inv->trees[2];
  EXPECT_NEAR(c.base_enu_m.x, 86.7f, 0.5f);  // 0.001° east at 39° N
}

TEST(Trees, ColumnMappingAndDefaults) {
  const fs::path p = test::scratch_dir() / "inventory.csv";
  test::write_text(p, "Longitude,Height,Latitude,Notes\n-76.9426,20,38.9869,big one\n");
  TreeColumns cols;
  cols.lat = "Latitude";
  cols.lon = "Longitude";
  cols.height_m = "Height";
  cols.crown_m = "";       // not in this inventory: 0.6 × height
  cols.rotation_deg = "";  // not in this inventory: 0
  auto inv = load_trees_csv(p, cols, EnuFrame(kOrigin));
  ASSERT_TRUE(inv.ok()) << inv.error().message();
  ASSERT_EQ(inv->trees.size(), 1u);
  EXPECT_TRUE(inv->rejected.empty());
  EXPECT_FLOAT_EQ(inv->trees[0].height_m, 20.0f);
  EXPECT_FLOAT_EQ(inv->trees[0].crown_m, 12.0f);
  EXPECT_FLOAT_EQ(inv->trees[0].yaw_rad, 0.0f);
}

TEST(Trees, MissingRequiredColumnFailsTheFile) {
  const fs::path p = test::scratch_dir() / "trees.csv";
  test::write_text(p, "lat,lon,crown_m\n38.9869,-76.9426,5\n");
  auto inv = load_trees_csv(p, TreeColumns{}, EnuFrame(kOrigin));
  ASSERT_FALSE(inv.ok());
  EXPECT_EQ(inv.error().where, p.string() + ":1");
  EXPECT_NE(inv.error().reason.find("'height_m'"), std::string::npos) << inv.error().message();
}

TEST(Trees, EmptyFileAndMissingFileAreErrors) {
  const fs::path dir = test::scratch_dir();
  test::write_text(dir / "empty.csv", "");
  auto empty = load_trees_csv(dir / "empty.csv", TreeColumns{}, EnuFrame(kOrigin));
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message().find("empty"), std::string::npos);
  auto missing = load_trees_csv(dir / "missing.csv", TreeColumns{}, EnuFrame(kOrigin));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("missing.csv"), std::string::npos);
}

TEST(Trees, UnclosedQuoteIsAnErrorWithItsLine) {
  const fs::path p = test::scratch_dir() / "trees.csv";
  test::write_text(p, "lat,lon,height_m\n38.9869,-76.9426,5\n\"38.98,-76.94,5\n");
  auto inv = load_trees_csv(p, TreeColumns{}, EnuFrame(kOrigin));
  ASSERT_FALSE(inv.ok());
  EXPECT_EQ(inv.error().where, p.string() + ":3");
}

TEST(Trees, HeaderOnlyGivesNoTrees) {
  const fs::path p = test::scratch_dir() / "trees.csv";
  test::write_text(p, "lat,lon,height_m,crown_m,rotation_deg\n");
  auto inv = load_trees_csv(p, TreeColumns{}, EnuFrame(kOrigin));
  ASSERT_TRUE(inv.ok()) << inv.error().message();
  EXPECT_TRUE(inv->trees.empty());
  EXPECT_EQ(inv->rows_read, 0u);
}

}  // namespace
}  // namespace wifixr::assets
