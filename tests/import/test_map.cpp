// @brief Map placement: world files (WGS84 and UTM), rejected rotations, the roof map, and a
// user's map image carried into the scene.
#include <gtest/gtest.h>

#include "assets/import/campus_import.hpp"
#include "assets/import/map_placement.hpp"
#include "assets/scene/scene.hpp"
#include "import_test_util.hpp"

using namespace wifixr;
using namespace wifixr::assets;

TEST(WorldFile, Wgs84AndUtmPlacement) {
  const auto dir = test::scratch_dir();
  // 200 × 100 px, 0.0001° per pixel, top-left pixel centre at (−76.94995, 38.99005).
  const auto wgs = test::write_text(dir / "map.pgw", "0.0001\n0\n0\n-0.0001\n-76.94995\n38.99005\n");
  auto p = read_world_file(wgs, 200, 100, Crs::wgs84());
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_NEAR(p->bounds.west_deg, -76.95, 1e-9);
  EXPECT_NEAR(p->bounds.north_deg, 38.9901, 1e-9);
  EXPECT_NEAR(p->bounds.east_deg, -76.93, 1e-9);
  EXPECT_NEAR(p->bounds.south_deg, 38.9801, 1e-9);
  EXPECT_EQ(p->corner_error_m, 0.0);

  // 1 m pixels in UTM 18N: a 1000 m square whose corners are off a north-up box by the grid
  // convergence (about 1.3° here, so over 10 m at 1 km), which the placement reports.
  const auto utm = test::write_text(dir / "ortho.jgw", "1.0\n0.0\n0.0\n-1.0\n332000.5\n4317999.5\n");
  auto q = read_world_file(utm, 1000, 1000, Crs::parse("EPSG:32618").value());
  ASSERT_TRUE(q.ok()) << q.error().message();
  EXPECT_NEAR(q->bounds.south_deg, 38.98, 0.02);
  EXPECT_GT(q->corner_error_m, 5.0);
  EXPECT_LT(q->corner_error_m, 40.0);

  const auto rotated = test::write_text(dir / "rot.wld", "1\n0.1\n0.1\n-1\n0\n0\n");
  auto r = read_world_file(rotated, 10, 10, Crs::wgs84());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("rotated"), std::string::npos);
  const auto garbage = test::write_text(dir / "bad.wld", "1\n0\nzero\n-1\n0\n0\n");
  auto g = read_world_file(garbage, 10, 10, Crs::wgs84());
  ASSERT_FALSE(g.ok());
  EXPECT_NE(g.error().message().find("bad.wld:3"), std::string::npos) << g.error().message();
}

TEST(RoofMap, RoofsAreDrawnWhereTheBuildingsAre) {
  Mesh m;
  // One upward quad (two triangles) over x ∈ [10, 30], y ∈ [−10, 10], 20 m up.
  const glm::vec3 up(0, 0, 1), c(0.5f);
  for (glm::vec3 p :
       {glm::vec3(10, -10, 20), glm::vec3(30, -10, 20), glm::vec3(30, 10, 20), glm::vec3(10, 10, 20)}) {
    m.vertices.push_back({p, up, c});
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  const Rgba8Image img = render_roof_map(m, EnuRect{{-50, -25}, {50, 25}}, 200);
  ASSERT_EQ(img.width, 200u);
  ASSERT_EQ(img.height, 100u);
  auto px = [&](double x, double y) {
    const auto i = std::size_t((x + 50) * 2), j = std::size_t((25 - y) * 2);
    const std::uint8_t* p = &img.pixels[(j * img.width + i) * 4];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const auto lawn = px(-40, 0), roof = px(20, 0), edge = px(10.1, 0);
  EXPECT_EQ(lawn, (std::array<int, 3>{106, 148, 76}));
  EXPECT_NE(roof, lawn);
  EXPECT_EQ(edge, (std::array<int, 3>{52, 52, 54}));
}

TEST(ImportMapImage, UserImageAndBoundsBecomeTheSceneMap) {
  const auto dir = test::scratch_dir();
  Rgba8Image img;
  img.width = 8;
  img.height = 4;
  img.pixels.assign(8 * 4 * 4, 200);
  ASSERT_TRUE(write_png(dir / "campus-map.png", img).ok());
  const EnuFrame frame(test::kOrigin);
  const auto sw = frame.to_geo({-200, -100, 0}), ne = frame.to_geo({200, 100, 0});
  CampusImportOptions o;
  o.origin = test::kOrigin;
  o.geojson = {test::write_text(dir / "b.geojson", R"({"type": "Polygon", "coordinates": [)" +
                                                       test::ring_json(test::square_enu(0, 0, 20)) + "]}")};
  o.map_image = dir / "campus-map.png";
  auto no_bounds = import_campus(dir / "scene", o);
  ASSERT_FALSE(no_bounds.ok());
  EXPECT_NE(no_bounds.error().message().find("needs its bounds"), std::string::npos);
  o.map_bounds = GeoBounds{sw.lat_deg, sw.lon_deg, ne.lat_deg, ne.lon_deg};
  auto r = import_campus(dir / "scene", o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->buildings, 1u);  // a bare Polygon file is one building
  auto scene = load_scene(r->manifest);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  EXPECT_EQ(scene->map.image.width, 8u);
  EXPECT_NEAR(scene->map.corners_enu_m[0].x, -200.0f, 0.1f);
  EXPECT_NEAR(scene->map.corners_enu_m[2].y, 100.0f, 0.1f);
}
