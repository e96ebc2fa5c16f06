// @brief Tree inventories: column mapping, DBH-only heights (allometric rule), projected x/y,
// bounds filtering, bad rows and files.
#include <gtest/gtest.h>

#include <cmath>

#include "assets/import/campus_import.hpp"
#include "assets/import/tree_inventory.hpp"
#include "assets/scene/scene.hpp"
#include "import_test_util.hpp"

using namespace wifixr;
using namespace wifixr::assets;

TEST(TreeInventory, AllometricRuleValues) {
  // height = 1.3 + 25 (1 − e^(−0.04 d))^1.1, crown = min(1.5 + 0.2 d, height), d in cm.
  EXPECT_NEAR(height_from_dbh_m(30.0), 1.3 + 25.0 * std::pow(1.0 - std::exp(-1.2), 1.1), 1e-12);
  EXPECT_NEAR(height_from_dbh_m(30.0), 18.15, 0.01);
  EXPECT_NEAR(height_from_dbh_m(10.0), 8.68, 0.01);
  EXPECT_LT(height_from_dbh_m(200.0), 26.3);  // levels off for old trees
  EXPECT_GT(height_from_dbh_m(60.0), height_from_dbh_m(30.0));
  EXPECT_DOUBLE_EQ(crown_from_dbh_m(30.0, 18.0), 7.5);
  EXPECT_DOUBLE_EQ(crown_from_dbh_m(100.0, 20.0), 20.0);
}

TEST(TreeInventory, DbhOnlyInventoryWithCustomColumnsAndUnits) {
  const auto dir = test::scratch_dir();
  const auto csv = test::write_text(dir / "inventory.csv",
                                    "TreeID,Species,Latitude,Longitude,DBH_in,Notes\n"
                                    "1,Quercus rubra,38.9870,-76.9425,11.811,\"planted 1990, healthy\"\n"
                                    "2,Acer rubrum,38.9871,-76.9424,3.937,\n"
                                    "3,\"Pinus strobus\",38.9872,-76.9423,,no dbh\n"
                                    "4,Ulmus,38.9873,abc,10,\n"
                                    "5,Ulmus,38.9873,-76.9423,-2,\n");
  TreeInventoryOptions o;
  o.lat = "Latitude";
  o.lon = "Longitude";
  o.dbh = "DBH_in";
  o.dbh_unit = DbhUnit::kInch;
  o.species = "Species";
  auto inv = read_tree_inventory(csv, o);
  ASSERT_TRUE(inv.ok()) << inv.error().message();
  EXPECT_EQ(inv->rows_read, 5u);
  ASSERT_EQ(inv->trees.size(), 2u);
  EXPECT_EQ(inv->heights_estimated, 2u);
  EXPECT_EQ(inv->trees[0].species, "Quercus rubra");
  EXPECT_NEAR(inv->trees[0].height_m, height_from_dbh_m(30.0), 1e-3);  // 11.811 in ≈ 30 cm
  EXPECT_NEAR(inv->trees[0].crown_m, 7.5, 1e-4);
  EXPECT_NEAR(inv->trees[1].height_m, height_from_dbh_m(10.0), 1e-3);
  EXPECT_TRUE(inv->trees[0].height_from_dbh);
  ASSERT_EQ(inv->rejected.size(), 3u);
  EXPECT_EQ(inv->rejected[0].line, 4u);
  EXPECT_NE(inv->rejected[0].reason.find("neither a height nor a DBH"), std::string::npos);
  EXPECT_EQ(inv->rejected[1].line, 5u);
  EXPECT_NE(inv->rejected[1].reason.find("Longitude not a number: 'abc'"), std::string::npos)
      << inv->rejected[1].reason;
  EXPECT_EQ(inv->rejected[2].line, 6u);
  EXPECT_NE(inv->rejected[2].reason.find("must be positive"), std::string::npos);
}

TEST(TreeInventory, ProjectedXYAndGivenHeights) {
  const auto dir = test::scratch_dir();
  // UTM 18N; the PROJ reference for (332012.345, 4317020.5) is 38.98607496433, -76.9395378187062.
  const auto csv =
      test::write_text(dir / "utm.csv", "easting,northing,height_m,crown_m\n332012.345,4317020.5,14.5,9\n");
  TreeInventoryOptions o;
  o.x = "easting";
  o.y = "northing";
  auto no_crs = read_tree_inventory(csv, o);
  ASSERT_FALSE(no_crs.ok());
  EXPECT_NE(no_crs.error().message().find("no CRS"), std::string::npos);
  o.crs = Crs::parse("EPSG:32618").value();
  auto inv = read_tree_inventory(csv, o);
  ASSERT_TRUE(inv.ok()) << inv.error().message();
  ASSERT_EQ(inv->trees.size(), 1u);
  EXPECT_NEAR(inv->trees[0].position.lat_deg, 38.98607496433, 1e-8);
  EXPECT_NEAR(inv->trees[0].position.lon_deg, -76.9395378187062, 1e-8);
  EXPECT_DOUBLE_EQ(inv->trees[0].height_m, 14.5);
  EXPECT_DOUBLE_EQ(inv->trees[0].crown_m, 9.0);
  EXPECT_FALSE(inv->trees[0].height_from_dbh);
}

TEST(TreeInventory, FileWithoutCoordinateColumnsIsAnErrorNamingTheHeaderLine) {
  const auto dir = test::scratch_dir();
  const auto csv = test::write_text(dir / "nocoords.csv", "id,species,dbh\n1,Oak,30\n");
  auto inv = read_tree_inventory(csv, TreeInventoryOptions{});
  ASSERT_FALSE(inv.ok());
  EXPECT_NE(inv.error().message().find("nocoords.csv:1: no coordinate columns"), std::string::npos)
      << inv.error().message();
  const auto no_size = test::write_text(dir / "nosize.csv", "lat,lon,species\n38.9,-76.9,Oak\n");
  auto inv2 = read_tree_inventory(no_size, TreeInventoryOptions{});
  ASSERT_FALSE(inv2.ok());
  EXPECT_NE(inv2.error().message().find("neither a height column"), std::string::npos);
  const auto empty = test::write_text(dir / "empty.csv", "");
  EXPECT_FALSE(read_tree_inventory(empty, TreeInventoryOptions{}).ok());
}

TEST(TreeInventory, ImportDropsTreesOutsideTheCampusAndWritesALoadableCsv) {
  const auto dir = test::scratch_dir();
  const std::string geojson = R"({"type": "FeatureCollection", "features": [{"type": "Feature", "id": "hall",
    "properties": {"building": "yes", "height": 10}, "geometry": {"type": "Polygon", "coordinates": [)" +
                              test::ring_json(test::square_enu(0, 0, 20)) + "]}}]}";
  const EnuFrame frame(test::kOrigin);
  const auto inside = frame.to_geo({40, 10, 0}), outside = frame.to_geo({500, 10, 0});
  char rows[512];
  std::snprintf(rows, sizeof rows,
                "lat,lon,dbh,species\n%.9f,%.9f,30,\"Oak, red\"\n%.9f,%.9f,20,Maple\n%.9f,%.9f,x,Elm\n",
                inside.lat_deg, inside.lon_deg, outside.lat_deg, outside.lon_deg, inside.lat_deg,
                inside.lon_deg);
  CampusImportOptions o;
  o.origin = test::kOrigin;
  o.map_pixels = 128;
  o.geojson = {test::write_text(dir / "b.geojson", geojson)};
  o.trees = test::write_text(dir / "trees.csv", rows);
  auto r = import_campus(dir / "scene", o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->trees, 1u);
  EXPECT_EQ(r->trees_estimated, 1u);
  EXPECT_EQ(r->trees_outside, 1u);
  ASSERT_EQ(r->tree_rows_rejected.size(), 1u);
  EXPECT_EQ(r->tree_rows_rejected[0].line, 4u);
  auto scene = load_scene(r->manifest);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  ASSERT_EQ(scene->trees.size(), 1u);
  EXPECT_NEAR(scene->trees[0].base_enu_m.x, 40.0f, 0.01f);
  EXPECT_NEAR(scene->trees[0].base_enu_m.y, 10.0f, 0.01f);
  EXPECT_NEAR(scene->trees[0].height_m, float(height_from_dbh_m(30.0)), 0.01f);
}
