// @brief Polygon cleaning, ear clipping with holes, and extrusion to closed, outward prisms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "assets/import/polygon.hpp"
#include "mesh_checks.hpp"

using namespace wifixr;
using namespace wifixr::assets;

namespace {

Ring2 square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

double triangles_area(const Polygon2& p, const std::vector<std::uint32_t>& t) {
  std::vector<glm::dvec2> v(p.outer);
  for (const auto& h : p.holes) v.insert(v.end(), h.begin(), h.end());
  double a = 0;
  for (std::size_t i = 0; i < t.size(); i += 3) {
    const glm::dvec2 p0 = v[t[i]], p1 = v[t[i + 1]], p2 = v[t[i + 2]];
    const double cross = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x);
    EXPECT_GE(cross, 0.0) << "triangle " << i / 3 << " is clockwise";
    a += cross / 2;
  }
  return a;
}

Polygon2 cleaned(Polygon2 p) {
  auto c = clean_polygon(std::move(p));
  EXPECT_TRUE(c.ok()) << c.error().message();
  return c.ok() ? c.value() : Polygon2{};
}

}  // namespace

TEST(Polygon, CleanDropsClosingDuplicateAndStraightVerticesAndOrients) {
  // Clockwise, closed (first point repeated), with a vertex in the middle of the south edge.
  Polygon2 p{{{0, 0}, {0, 10}, {10, 10}, {10, 0}, {5, 0}, {0, 0}}, {}};
  const Polygon2 c = cleaned(p);
  EXPECT_EQ(c.outer.size(), 4u);
  EXPECT_NEAR(signed_area(c.outer), 100.0, 1e-9);  // now counter-clockwise
}

TEST(Polygon, SquareWithHoleTriangulatesToEightTrianglesCoveringTheRing) {
  const Polygon2 p = cleaned({square(0, 0, 40), {square(10, 10, 20)}});
  EXPECT_LT(signed_area(p.holes[0]), 0.0);  // holes clockwise
  auto t = triangulate(p);
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->size() / 3, 8u);  // V + 2H − 2 = 8 + 2 − 2
  EXPECT_NEAR(triangles_area(p, *t), 1600.0 - 400.0, 1e-9);
}

TEST(Polygon, ConcaveAndTwoHoles) {
  const Polygon2 ell = cleaned({{{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 30}, {0, 30}}, {}});
  auto t1 = triangulate(ell);
  ASSERT_TRUE(t1.ok());
  EXPECT_EQ(t1->size() / 3, 4u);
  EXPECT_NEAR(triangles_area(ell, *t1), 500.0, 1e-9);

  const Polygon2 two = cleaned({square(0, 0, 50), {square(5, 5, 10), square(30, 30, 10)}});
  auto t2 = triangulate(two);
  ASSERT_TRUE(t2.ok()) << t2.error().message();
  EXPECT_EQ(t2->size() / 3, 12u + 4u - 2u);
  EXPECT_NEAR(triangles_area(two, *t2), 2500.0 - 200.0, 1e-9);
}

TEST(Polygon, HoleWhoseBridgeRayHitsAVertex) {
  // The hole's leftmost vertex is level with an outer vertex: the bridge must still be valid.
  const Polygon2 p =
      cleaned({{{0, 0}, {20, 0}, {20, 20}, {0, 20}, {-5, 10}}, {{{5, 10}, {10, 6}, {15, 10}, {10, 14}}}});
  auto t = triangulate(p);
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->size() / 3, 5u + 4u + 2u - 2u);
  EXPECT_NEAR(triangles_area(p, *t), 400.0 + 50.0 - 40.0, 1e-9);
}

TEST(Polygon, BadPolygonsAreRejectedWithAReason) {
  auto bowtie = clean_polygon({{{0, 0}, {10, 10}, {10, 0}, {0, 10}}, {}});
  ASSERT_FALSE(bowtie.ok());
  EXPECT_NE(bowtie.error().reason.find("self-intersecting"), std::string::npos) << bowtie.error().reason;

  auto line = clean_polygon({{{0, 0}, {5, 0}, {10, 0}}, {}});
  ASSERT_FALSE(line.ok());
  EXPECT_NE(line.error().reason.find("degenerate"), std::string::npos) << line.error().reason;

  auto tiny = clean_polygon({{{0, 0}, {0.5, 0}, {0.5, 0.5}}, {}});
  ASSERT_FALSE(tiny.ok());
  EXPECT_NE(tiny.error().reason.find("degenerate"), std::string::npos);

  auto outside = clean_polygon({square(0, 0, 10), {square(20, 20, 5)}});
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().reason.find("outside"), std::string::npos);

  auto crossing_hole = clean_polygon({square(0, 0, 10), {square(5, 5, 10)}});
  ASSERT_FALSE(crossing_hole.ok());
  EXPECT_NE(crossing_hole.error().reason.find("self-intersecting"), std::string::npos);

  // A needle (out and back along the same line) is cleaned away, not triangulated into slivers.
  auto spike = clean_polygon({{{0, 0}, {10, 0}, {20, 0.0000001}, {10, 0.0000002}, {10, 10}, {0, 10}}, {}});
  ASSERT_TRUE(spike.ok()) << spike.error().message();
  EXPECT_EQ(spike->outer.size(), 4u);
  EXPECT_NEAR(signed_area(spike->outer), 100.0, 1e-4);

  auto nan = clean_polygon({{{0, 0}, {NAN, 0}, {1, 1}}, {}});
  EXPECT_FALSE(nan.ok());
}

TEST(Extrude, SquareWithHoleIsClosedOutwardWithExactCounts) {
  const Polygon2 p = cleaned({square(0, 0, 40), {square(10, 10, 20)}});
  Mesh m;
  ASSERT_TRUE(extrude_polygon(m, p, 0.0, 12.0).ok());
  // Roof 8 + floor 8 + walls 2 × 8 edges.
  EXPECT_EQ(m.triangle_count(), 8u + 8u + 16u);
  EXPECT_TRUE(test::is_watertight(m));
  EXPECT_TRUE(test::normals_follow_winding(m));
  EXPECT_NEAR(test::signed_volume(m), (1600.0 - 400.0) * 12.0, 1e-3);  // > 0: faces point outward
  EXPECT_EQ(m.bounds.min.z, 0.0f);
  EXPECT_EQ(m.bounds.max.z, 12.0f);
  // Courtyard walls face into the courtyard: the west hole wall (x = 10) looks towards +x.
  bool found = false;
  for (const auto& v : m.vertices) {
    if (v.position.x == 10.0f && v.position.y > 10.0f && v.position.y < 30.0f) continue;
    if (v.position.x == 10.0f && v.normal.z == 0.0f && v.normal.x > 0.99f) found = true;
  }
  EXPECT_TRUE(found);
}

TEST(Extrude, RaisedPartAndConcaveOutlineStayClosed) {
  const Polygon2 ell = cleaned({{{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 30}, {0, 30}}, {}});
  Mesh m;
  ASSERT_TRUE(extrude_polygon(m, ell, 6.0, 9.5).ok());
  EXPECT_EQ(m.triangle_count(), 4u + 4u + 12u);
  EXPECT_TRUE(test::is_watertight(m));
  EXPECT_TRUE(test::normals_follow_winding(m));
  EXPECT_NEAR(test::signed_volume(m), 500.0 * 3.5, 1e-3);
  EXPECT_EQ(m.bounds.min.z, 6.0f);
}

TEST(PlanarSurface, TriangulatesAWallWithAWindowFacingItsWinding) {
  // A vertical wall in the plane y = 0, wound counter-clockwise seen from −y (normal −y), with a window.
  const std::vector<std::vector<glm::dvec3>> rings = {{{0, 0, 0}, {10, 0, 0}, {10, 0, 6}, {0, 0, 6}},
                                                      {{2, 0, 2}, {2, 0, 4}, {4, 0, 4}, {4, 0, 2}}};
  Mesh m;
  ASSERT_TRUE(append_planar_surface(m, rings, glm::vec3(0.5f)).ok());
  EXPECT_EQ(m.triangle_count(), 8u);
  EXPECT_TRUE(test::normals_follow_winding(m));
  EXPECT_NEAR(m.vertices[0].normal.y, -1.0f, 1e-6f);
  double area = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    area += 0.5 * glm::length(
                      glm::cross(m.vertices[m.indices[t + 1]].position - m.vertices[m.indices[t]].position,
                                 m.vertices[m.indices[t + 2]].position - m.vertices[m.indices[t]].position));
  }
  EXPECT_NEAR(area, 60.0 - 4.0, 1e-4);
}

// Issue 22, item 13: dense outlines came out coarser (a 20k-vertex ellipse became a 47-vertex
// roof, 200k vertices a pentagon ~10 m off), because nearly-straight vertices were removed one at
// a time and the error added up. Now every input vertex stays within kSimplifyToleranceM of the
// cleaned outline, however dense the input.
TEST(Polygon, DenseEllipseIsSimplifiedWithinTheStatedTolerance) {
  for (int n : {20000, 200000}) {
    Ring2 ellipse;
    const double a = 40.0, b = 25.0;
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * M_PI * i / n;
      ellipse.emplace_back(a * std::cos(t), b * std::sin(t));
    }
    const Polygon2 c = cleaned({ellipse, {}});
    const Ring2& r = c.outer;
    ASSERT_GE(r.size(), 100u) << n << " vertices";
    EXPECT_LT(r.size(), std::size_t(n) / 10) << "straight-enough vertices are still dropped";
    // Every 97th input vertex against the result (all of them would be n x |r| distance tests).
    double worst = 0.0;
    for (int i = 0; i < n; i += 97) {
      double d = 1e9;
      for (std::size_t k = 0; k < r.size(); ++k) {
        const glm::dvec2 p = ellipse[std::size_t(i)], s0 = r[k], s1 = r[(k + 1) % r.size()];
        const glm::dvec2 e = s1 - s0;
        const double t = std::clamp(glm::dot(p - s0, e) / glm::dot(e, e), 0.0, 1.0);
        d = std::min(d, glm::length(p - (s0 + t * e)));
      }
      worst = std::max(worst, d);
    }
    EXPECT_LE(worst, kSimplifyToleranceM + 1e-9) << n << " vertices";
    EXPECT_NEAR(signed_area(r), M_PI * a * b, 0.01 * M_PI * a * b * 1e-2);
  }
}
