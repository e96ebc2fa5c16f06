// @brief glTF loading: the hand-made two-box .glb (counts, bounds, axes, winding, colours), bad files,
// write_glb.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "assets/scene/gltf_mesh.hpp"
#include "test_util.hpp"

namespace wifixr::assets {
namespace {

namespace fs = std::filesystem;
const fs::path kTwoBoxes = fs::path(WIFIXR_TEST_DATA_DIR) / "two_boxes.glb";

void expect_vec_near(glm::vec3 a, glm::vec3 b, float tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(Gltf, TwoBoxesCountsAndBounds) {
  auto mesh = load_gltf_mesh(kTwoBoxes);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  EXPECT_EQ(mesh->vertices.size(), 48u);
  EXPECT_EQ(mesh->indices.size(), 72u);
  EXPECT_EQ(mesh->triangle_count(), 24u);
  // See tests/data/make_two_boxes.py for how these follow from the node transforms.
  expect_vec_near(mesh->bounds.min, {-2, -1, 0}, 1e-5f, "bounds.min");
  expect_vec_near(mesh->bounds.max, {12, 23, 5}, 1e-5f, "bounds.max");
  for (std::uint32_t i : mesh->indices) ASSERT_LT(i, mesh->vertices.size());
}

TEST(Gltf, EachBoxLandsWhereItsTransformsPutIt) {
  auto mesh = load_gltf_mesh(kTwoBoxes);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  Bounds3 red, green;
  for (const auto& v : mesh->vertices) {
    if (v.color.x > 0.5f) {
      red.extend(v.position);
      expect_vec_near(v.color, {0.8f, 0.1f, 0.1f}, 1e-6f, "material baseColorFactor");
    } else {
      green.extend(v.position);
      expect_vec_near(v.color, {0.1f, 0.7f, 0.2f}, 1e-6f, "COLOR_0");
    }
  }
  // Rotation, scale and translation (TRS) plus gltf → enu (x, −z, y).
  expect_vec_near(red.min, {8, -1, 0}, 1e-5f, "red min");
  expect_vec_near(red.max, {12, 1, 2}, 1e-5f, "red max");
  // Parent translation times child matrix.
  expect_vec_near(green.min, {-2, 17, 0}, 1e-5f, "green min");
  expect_vec_near(green.max, {2, 23, 5}, 1e-5f, "green max");
}

TEST(Gltf, NormalsAreUnitOutwardAndAgreeWithWinding) {
  auto mesh = load_gltf_mesh(kTwoBoxes);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  for (const auto& v : mesh->vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
  int up_facing = 0;
  for (std::size_t t = 0; t < mesh->indices.size(); t += 3) {
    const auto& a = mesh->vertices[mesh->indices[t]];
    const auto& b = mesh->vertices[mesh->indices[t + 1]];
    const auto& c = mesh->vertices[mesh->indices[t + 2]];
    const glm::vec3 geometric = glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
    EXPECT_GT(glm::dot(geometric, a.normal), 0.999f)
        << "triangle " << t / 3 << " is wound against its normal";
    // Outward: the normal points away from its box's centre.
    const glm::vec3 centre = a.color.x > 0.5f ? glm::vec3(10, 0, 1) : glm::vec3(0, 20, 2.5f);
    EXPECT_GT(glm::dot(a.normal, (a.position + b.position + c.position) / 3.0f - centre), 0.0f);
    if (a.normal.z > 0.999f) ++up_facing;
  }
  EXPECT_EQ(up_facing, 4);  // two triangles on each box's roof: glTF +y became ENU +z
}

TEST(Gltf, MissingFileIsAnError) {
  const fs::path p = test::scratch_dir() / "missing.glb";
  auto mesh = load_gltf_mesh(p);
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().where, p.string());
  EXPECT_NE(mesh.error().reason.find("does not exist"), std::string::npos);
}

TEST(Gltf, GarbageFileIsAnError) {
  const fs::path p = test::scratch_dir() / "garbage.glb";
  test::write_text(p, "this is not a model\x01\x02\x03");
  auto mesh = load_gltf_mesh(p);
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().where, p.string());
  EXPECT_NE(mesh.error().reason.find("not a glTF file"), std::string::npos) << mesh.error().message();
}

TEST(Gltf, EmptyFileIsAnError) {
  const fs::path p = test::scratch_dir() / "empty.glb";
  test::write_text(p, "");
  auto mesh = load_gltf_mesh(p);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message().find("empty"), std::string::npos);
}

TEST(Gltf, TruncatedGlbIsAnErrorAtEveryLength) {
  const fs::path dir = test::scratch_dir();
  const std::string full = test::read_text(kTwoBoxes);
  ASSERT_GT(full.size(), 100u);
  for (std::size_t len :
       {std::size_t(4), std::size_t(12), std::size_t(30), full.size() / 2, full.size() - 4}) {
    const fs::path p = dir / ("cut_" + std::to_string(len) + ".glb");
    test::write_text(p, full.substr(0, len));
    auto mesh = load_gltf_mesh(p);
    ASSERT_FALSE(mesh.ok()) << "a .glb cut to " << len << " bytes was accepted";
    EXPECT_NE(mesh.error().message().find(p.string()), std::string::npos);
  }
}

TEST(Gltf, CorruptJsonChunkIsAnError) {
  const fs::path p = test::scratch_dir() / "corrupt.glb";
  std::string bytes = test::read_text(kTwoBoxes);
  bytes[20] = '#';  // the JSON chunk's opening brace
  test::write_text(p, bytes);
  auto mesh = load_gltf_mesh(p);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message().find(p.string()), std::string::npos);
}

TEST(Gltf, FlippedBytesNeverCrash) {
  // Every outcome is fine except a crash (or, under the sanitizers, a bad read).
  const fs::path dir = test::scratch_dir();
  const std::string full = test::read_text(kTwoBoxes);
  std::uint64_t state = 12345;
  int rejected = 0;
  for (int k = 0; k < 300; ++k) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    std::string bytes = full;
    const std::size_t at = std::size_t(state >> 33) % bytes.size();
    bytes[at] = char(bytes[at] ^ char(1 + (state >> 20) % 255));
    const fs::path p = dir / "flipped.glb";
    test::write_text(p, bytes);
    auto mesh = load_gltf_mesh(p);
    if (!mesh.ok()) {
      ++rejected;
      EXPECT_NE(mesh.error().message().find(p.string()), std::string::npos);
    } else {
      for (std::uint32_t i : mesh->indices) ASSERT_LT(i, mesh->vertices.size());
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(Gltf, OutOfRangeIndexIsNamed) {
  auto mesh = load_gltf_mesh(fs::path(WIFIXR_TEST_DATA_DIR) / "bad_index.glb");
  ASSERT_FALSE(mesh.ok());
  const std::string msg = mesh.error().message();
  EXPECT_NE(msg.find("meshes[0].primitives[0].indices"), std::string::npos) << msg;
  EXPECT_NE(msg.find("index 99"), std::string::npos) << msg;
}

TEST(Gltf, JsonGltfWithoutTrianglesIsAnError) {
  const fs::path p = test::scratch_dir() / "empty_scene.gltf";
  test::write_text(p, R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0})");
  auto mesh = load_gltf_mesh(p);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message().find("no triangles"), std::string::npos) << mesh.error().message();
}

TEST(Gltf, WriteGlbRoundTrips) {
  auto mesh = load_gltf_mesh(kTwoBoxes);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  const fs::path p = test::scratch_dir() / "copy.glb";
  ASSERT_TRUE(write_glb(p, *mesh).ok());
  auto again = load_gltf_mesh(p);
  ASSERT_TRUE(again.ok()) << again.error().message();
  ASSERT_EQ(again->vertices.size(), mesh->vertices.size());
  EXPECT_EQ(again->indices, mesh->indices);
  for (std::size_t i = 0; i < mesh->vertices.size(); ++i) {
    expect_vec_near(again->vertices[i].position, mesh->vertices[i].position, 1e-6f, "position");
    expect_vec_near(again->vertices[i].normal, mesh->vertices[i].normal, 1e-6f, "normal");
    expect_vec_near(again->vertices[i].color, mesh->vertices[i].color, 1e-6f, "color");
  }
  // No temporary file is left beside the output.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(p.parent_path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(Gltf, WriteGlbRefusesEmptyMesh) {
  const fs::path p = test::scratch_dir() / "empty.glb";
  EXPECT_FALSE(write_glb(p, Mesh{}).ok());
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
}  // namespace wifixr::assets
