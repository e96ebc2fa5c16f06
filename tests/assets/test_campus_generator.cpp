// @brief Synthetic campus: determinism, plausibility read back from the files, and the default-campus cache.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <map>
#include <numeric>
#include <unordered_map>

#include "assets/generate/campus_generator.hpp"
#include "assets/generate/default_campus.hpp"
#include "assets/scene/scene.hpp"
#include "test_util.hpp"

namespace wifixr::assets {
namespace {

namespace fs = std::filesystem;
const char* kFiles[] = {"scene.json", "buildings.glb", "tree.glb", "map.png", "trees.csv"};

/// One building read back from the merged mesh: a connected set of triangles.
struct Component {
  Bounds3 bounds;
  std::vector<std::array<glm::vec2, 3>> roof;  // up-facing triangles, projected to the ground
  double roof_area_m2 = 0.0;

  [[nodiscard]] bool covers(glm::vec2 p) const {
    if (p.x < bounds.min.x || p.x > bounds.max.x || p.y < bounds.min.y || p.y > bounds.max.y) return false;
    for (const auto& t : roof) {
      auto side = [](glm::vec2 a, glm::vec2 b, glm::vec2 q) {
        return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
      };
      const float d0 = side(t[0], t[1], p), d1 = side(t[1], t[2], p), d2 = side(t[2], t[0], p);
      if (d0 >= 0 && d1 >= 0 && d2 >= 0) return true;
    }
    return false;
  }
};

/// Splits a mesh into connected components (vertices with identical positions are joined).
std::vector<Component> components(const Mesh& mesh) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); };
  std::map<std::array<float, 3>, std::uint32_t> by_pos;
  for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& p = mesh.vertices[i].position;
    auto [it, fresh] = by_pos.emplace(std::array<float, 3>{p.x, p.y, p.z}, i);
    if (!fresh) unite(i, it->second);
  }
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    unite(mesh.indices[t], mesh.indices[t + 1]);
    unite(mesh.indices[t], mesh.indices[t + 2]);
  }
  std::unordered_map<std::uint32_t, std::size_t> slot;
  std::vector<Component> out;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t root = find(mesh.indices[t]);
    auto [it, fresh] = slot.emplace(root, out.size());
    if (fresh) out.emplace_back();
    Component& c = out[it->second];
    const glm::vec3 a = mesh.vertices[mesh.indices[t]].position,
                    b = mesh.vertices[mesh.indices[t + 1]].position,
                    d = mesh.vertices[mesh.indices[t + 2]].position;
    c.bounds.extend(a);
    c.bounds.extend(b);
    c.bounds.extend(d);
    const glm::vec3 n = glm::cross(b - a, d - a);
    if (n.z > 0 && std::abs(n.z) > 0.999f * glm::length(n)) {
      c.roof.push_back({glm::vec2(a), glm::vec2(b), glm::vec2(d)});
      c.roof_area_m2 += 0.5 * n.z;
    }
  }
  return out;
}

class Campus : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(test::seed1_campus().empty());
    auto s = load_scene(test::seed1_campus());
    ASSERT_TRUE(s.ok()) << s.error().message();
    scene_ = std::make_unique<Scene>(std::move(s.value()));
    buildings_ = components(scene_->buildings);
  }
  std::unique_ptr<Scene> scene_;
  std::vector<Component> buildings_;
};

TEST(CampusGenerator, SameSeedGivesByteIdenticalFiles) {
  const fs::path dir = test::scratch_dir();
  ASSERT_TRUE(generate_campus(dir / "a", CampusOptions{}).ok());
  ASSERT_TRUE(generate_campus(dir / "b", CampusOptions{}).ok());
  for (const char* f : kFiles) {
    const std::string a = test::read_text(dir / "a" / f), b = test::read_text(dir / "b" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == b) << f << " differs between two runs with the same seed";
  }
  // And the same as the campus generated earlier in this process.
  EXPECT_TRUE(test::read_text(dir / "a" / "buildings.glb") ==
              test::read_text(test::seed1_campus().parent_path() / "buildings.glb"));
}

TEST(CampusGenerator, DifferentSeedGivesDifferentCampus) {
  const fs::path dir = test::scratch_dir();
  CampusOptions o;
  o.seed = 2;
  auto s = generate_campus(dir, o);
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_FALSE(test::read_text(dir / "buildings.glb") ==
               test::read_text(test::seed1_campus().parent_path() / "buildings.glb"));
  EXPECT_FALSE(test::read_text(dir / "trees.csv") ==
               test::read_text(test::seed1_campus().parent_path() / "trees.csv"));
  EXPECT_TRUE(load_scene(s->manifest).ok());
}

TEST(CampusGenerator, SeveralSeedsAllLoad) {
  const fs::path dir = test::scratch_dir();
  for (std::uint64_t seed : {3ull, 4ull, 12345ull}) {
    CampusOptions o;
    o.seed = seed;
    auto s = generate_campus(dir / std::to_string(seed), o);
    ASSERT_TRUE(s.ok()) << "seed " << seed << ": " << s.error().message();
    auto scene = load_scene(s->manifest);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    const auto parts = components(scene->buildings);
    EXPECT_GE(parts.size(), 40u) << "seed " << seed;
    EXPECT_LE(parts.size(), 80u) << "seed " << seed;
    EXPECT_EQ(scene->trees.size(), 2000u) << "seed " << seed;
  }
}

TEST(CampusGenerator, BadOptionsAreRefused) {
  const fs::path dir = test::scratch_dir();
  CampusOptions o;
  o.size_m = 50.0;
  EXPECT_FALSE(generate_campus(dir / "small", o).ok());
  o = CampusOptions{};
  o.map_pixels = 10;
  EXPECT_FALSE(generate_campus(dir / "tiny-map", o).ok());
  o = CampusOptions{};
  o.building_count = 900;  // cannot fit in 1 km²
  auto crowded = generate_campus(dir / "crowded", o);
  ASSERT_FALSE(crowded.ok());
  EXPECT_NE(crowded.error().message().find("could place only"), std::string::npos)
      << crowded.error().message();
  EXPECT_FALSE(fs::exists(dir / "crowded" / "scene.json"));
}

TEST_F(Campus, BuildingCountAndHeightsArePlausible) {
  EXPECT_GE(buildings_.size(), 40u);
  EXPECT_LE(buildings_.size(), 80u);
  for (const auto& b : buildings_) {
    EXPECT_NEAR(b.bounds.min.z, 0.0f, 1e-4f) << "buildings stand on the ground";
    EXPECT_GE(b.bounds.max.z, 8.0f);
    EXPECT_LE(b.bounds.max.z, 40.0f);
    EXPECT_GT(b.roof_area_m2, 100.0);
  }
}

TEST_F(Campus, FootprintsAreVaried) {
  int rectangles = 0, shaped = 0, courtyards = 0;
  for (const auto& b : buildings_) {
    const double box = double(b.bounds.max.x - b.bounds.min.x) * double(b.bounds.max.y - b.bounds.min.y);
    if (b.roof_area_m2 > 0.999 * box) {
      ++rectangles;
      continue;
    }
    ++shaped;
    // A courtyard: the middle of the box is open ground, yet walking out from it in each of the
    // four directions reaches the building.
    const glm::vec2 c((b.bounds.min.x + b.bounds.max.x) / 2, (b.bounds.min.y + b.bounds.max.y) / 2);
    if (b.covers(c)) continue;
    int enclosed = 0;
    for (glm::vec2 dir : {glm::vec2(1, 0), glm::vec2(-1, 0), glm::vec2(0, 1), glm::vec2(0, -1)}) {
      for (float t = 0.5f; t < 200.0f; t += 0.5f) {
        const glm::vec2 p = c + dir * t;
        if (b.covers(p)) {
          ++enclosed;
          break;
        }
        if (p.x < b.bounds.min.x || p.x > b.bounds.max.x || p.y < b.bounds.min.y || p.y > b.bounds.max.y)
          break;
      }
    }
    if (enclosed == 4) ++courtyards;
  }
  EXPECT_GE(rectangles, 5);
  EXPECT_GE(shaped, 10);
  EXPECT_GE(courtyards, 1);
}

TEST_F(Campus, BuildingsDoNotOverlap) {
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    for (std::size_t j = i + 1; j < buildings_.size(); ++j) {
      const auto &a = buildings_[i].bounds, &b = buildings_[j].bounds;
      const bool overlap = a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
      EXPECT_FALSE(overlap) << "buildings " << i << " and " << j;
    }
  }
}

TEST_F(Campus, MeshHasFlatOutwardNormalsAndRoofWallColours) {
  const Mesh& m = scene_->buildings;
  std::size_t roof_wall_differ = 0, roofs = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const auto &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]],
               &c = m.vertices[m.indices[t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
    ASSERT_GT(glm::dot(n, a.normal), 0.999f) << "triangle " << t / 3;
    ASSERT_EQ(a.normal, b.normal);
    ASSERT_EQ(a.normal, c.normal);
    EXPECT_NEAR(glm::length(a.normal), 1.0f, 1e-5f);
  }
  // Every roof vertex's colour differs from the walls right below it (same building).
  for (const auto& v : m.vertices) {
    if (v.normal.z < 0.999f) continue;
    ++roofs;
    for (const auto& w : m.vertices) {
      if (std::abs(w.normal.z) < 0.001f && w.position.x == v.position.x && w.position.y == v.position.y &&
          w.position.z == v.position.z) {
        roof_wall_differ += glm::length(w.color - v.color) > 0.05f;
        break;
      }
    }
    if (roofs > 200) break;
  }
  EXPECT_GT(roofs, 0u);
  EXPECT_GT(roof_wall_differ, roofs / 2);
}

TEST_F(Campus, MapIsLargeAndCoversAboutOneKilometre) {
  EXPECT_GE(scene_->map.image.width, 2048u);
  EXPECT_GE(scene_->map.image.height, 2048u);
  const auto& c = scene_->map.corners_enu_m;
  EXPECT_NEAR(glm::length(c[1] - c[0]), 1000.0f, 5.0f);
  EXPECT_NEAR(glm::length(c[3] - c[0]), 1000.0f, 5.0f);
  // Every building lies on the map.
  for (const auto& b : buildings_) {
    EXPECT_GT(b.bounds.min.x, c[0].x);
    EXPECT_LT(b.bounds.max.x, c[2].x);
    EXPECT_GT(b.bounds.min.y, c[0].y);
    EXPECT_LT(b.bounds.max.y, c[2].y);
  }
}

TEST_F(Campus, MapShowsNoLawnWhereBuildingsStand) {
  const auto& img = scene_->map.image;
  const auto& c = scene_->map.corners_enu_m;
  auto pixel = [&](glm::vec2 p) {
    const int i = int((p.x - c[0].x) / (c[1].x - c[0].x) * float(img.width));
    const int j = int((c[3].y - p.y) / (c[3].y - c[0].y) * float(img.height));
    return &img.pixels[(std::size_t(j) * img.width + std::size_t(i)) * 4];
  };
  for (const auto& b : buildings_) {
    // A point just inside the first roof triangle's centroid.
    const auto& t = b.roof.front();
    const std::uint8_t* px = pixel((t[0] + t[1] + t[2]) / 3.0f);
    const bool lawn_green = px[1] > px[0] + 20 && px[1] > px[2] + 20;
    EXPECT_FALSE(lawn_green) << "roof pixel " << int(px[0]) << "," << int(px[1]) << "," << int(px[2]);
  }
}

TEST_F(Campus, AboutTwoThousandTreesOnLawnNeverInsideBuildings) {
  const auto& trees = scene_->trees;
  EXPECT_GE(trees.size(), 1800u);
  EXPECT_LE(trees.size(), 2200u);
  const auto& img = scene_->map.image;
  const auto& c = scene_->map.corners_enu_m;
  std::size_t on_lawn = 0;
  for (const auto& t : trees) {
    const glm::vec2 p(t.base_enu_m);
    for (const auto& b : buildings_)
      ASSERT_FALSE(b.covers(p)) << "tree at " << p.x << "," << p.y << " inside a building";
    EXPECT_GE(t.height_m, 3.0f);
    EXPECT_LE(t.height_m, 40.0f);
    EXPECT_GT(t.crown_m, 1.0f);
    const int i = int((p.x - c[0].x) / (c[1].x - c[0].x) * float(img.width));
    const int j = int((c[3].y - p.y) / (c[3].y - c[0].y) * float(img.height));
    ASSERT_TRUE(i >= 0 && j >= 0 && i < int(img.width) && j < int(img.height));
    const std::uint8_t* px = &img.pixels[(std::size_t(j) * img.width + std::size_t(i)) * 4];
    on_lawn += (px[1] > px[0] + 20 && px[1] > px[2] + 20);  // green: not road, path, parking or roof
  }
  EXPECT_EQ(on_lawn, trees.size()) << "every trunk stands on lawn";
}

TEST_F(Campus, TreeModelIsUnitSizedTrunkAndCrown) {
  const Mesh& t = scene_->tree_model;
  EXPECT_NEAR(t.bounds.min.z, 0.0f, 1e-4f);
  EXPECT_NEAR(t.bounds.max.z, 1.0f, 1e-4f);
  EXPECT_NEAR(t.bounds.max.x - t.bounds.min.x, 1.0f, 1e-3f);
  EXPECT_NEAR(t.bounds.max.y - t.bounds.min.y, 1.0f, 1e-3f);
  EXPECT_LE(t.triangle_count(), 500u);
  EXPECT_GE(t.triangle_count(), 50u);
  for (const auto& v : t.vertices) {
    if (v.position.z < 0.2f) {
      EXPECT_GT(v.color.x, v.color.y) << "trunk is brown";
    }
    if (v.position.z > 0.9f) {
      EXPECT_GT(v.color.y, v.color.x) << "crown is green";
    }
  }
  for (std::size_t k = 0; k < t.indices.size(); k += 3) {
    const auto &a = t.vertices[t.indices[k]], &b = t.vertices[t.indices[k + 1]],
               &c = t.vertices[t.indices[k + 2]];
    const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
    EXPECT_GT(glm::dot(n, a.normal + b.normal + c.normal), 0.0f) << "triangle " << k / 3 << " faces inward";
  }
}

TEST_F(Campus, DefaultViewLooksDownOnTheCampus) {
  const auto& v = scene_->manifest.view;
  EXPECT_GT(v.eye_enu_m.z, 100.0);
  EXPECT_LT(v.look_at_enu_m.z, v.eye_enu_m.z);
  EXPECT_GT(v.fov_y_deg, 20.0);
  EXPECT_LT(v.fov_y_deg, 100.0);
}

TEST(DefaultCampus, FolderWithOtherContentIsNotOverwritten) {
  const fs::path dir = test::scratch_dir() / "taken";
  fs::create_directories(dir);
  test::write_text(dir / "notes.txt", "mine");
  ASSERT_EQ(::setenv("WIFIXR_CAMPUS_DIR", dir.c_str(), 1), 0);
  auto r = ensure_default_campus();
  ::unsetenv("WIFIXR_CAMPUS_DIR");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("no scene.json"), std::string::npos);
  EXPECT_EQ(test::read_text(dir / "notes.txt"), "mine");
}

TEST(DefaultCampus, DirectoryFollowsXdgCacheHome) {
  const char* home = std::getenv("HOME");
  const std::string saved_home = home ? home : "";
  ::unsetenv("WIFIXR_CAMPUS_DIR");
  ASSERT_EQ(::setenv("XDG_CACHE_HOME", "/tmp/xdg-test", 1), 0);
  EXPECT_EQ(default_campus_dir(),
            fs::path("/tmp/xdg-test/wifixr/default-campus-v" + std::to_string(kCampusGeneratorVersion)));
  ::unsetenv("XDG_CACHE_HOME");
  ASSERT_EQ(::setenv("HOME", "/home/someone", 1), 0);
  EXPECT_EQ(default_campus_dir(), fs::path("/home/someone/.cache/wifixr/default-campus-v" +
                                           std::to_string(kCampusGeneratorVersion)));
  if (home) {
    ::setenv("HOME", saved_home.c_str(), 1);
  } else {
    ::unsetenv("HOME");
  }
}

}  // namespace
}  // namespace wifixr::assets
