// @brief glTF 2.0 → flattened ENU Mesh (tinygltf parses; accessors are read and bounds-checked here).
#include "assets/scene/gltf_mesh.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/read_file.hpp"

namespace wifixr::assets {
namespace {

namespace fs = std::filesystem;

// Textures are irrelevant to wifixr's meshes; skipping decode keeps a bad texture from failing
// the geometry and avoids decoding megabytes for nothing.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                void*) {
  return true;
}

Result<std::string> read_all(const fs::path& path) {
  // Regular files only, at most 1 GiB (a manifest naming /dev/zero as its glTF read forever).
  return read_file(path, "glTF file", kMaxLargeFileBytes);
}

std::string trim_message(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s) {
    if (c == '\n') c = ';';
  }
  return s;
}

/// A typed, bounds-checked view of one accessor.
struct AccessorView {
  const unsigned char* base = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
  int components = 0;
  int component_type = 0;
  bool normalized = false;

  [[nodiscard]] double component(std::size_t i, int c) const {
    const unsigned char* p = base + i * stride;
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p + 4 * c, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        const double v = p[c];
        return normalized ? v / 255.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized ? v / 65535.0 : double(v);
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p + 4 * c, 4);
        return double(v);
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t v;
        std::memcpy(&v, p + c, 1);
        return normalized ? std::max(v / 127.0, -1.0) : double(v);
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : double(v);
      }
      default:
        return 0.0;
    }
  }
  [[nodiscard]] std::uint64_t index(std::size_t i) const {
    const unsigned char* p = base + i * stride;
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return p[0];
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
      }
      default: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
    }
  }
};

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;
  }
}

class Flattener {
 public:
  Flattener(const fs::path& path, const tinygltf::Model& model) : path_(path), model_(model) {}

  Status visit(int node_index, const glm::dmat4& parent, int depth);
  Mesh take() { return std::move(mesh_); }

 private:
  Error err(const std::string& where, const std::string& reason) const {
    return fail(path_.string() + ": " + where, reason);
  }
  Result<AccessorView> view(int accessor_index, const std::string& where, std::vector<int> allowed_types,
                            std::vector<int> allowed_counts) const;
  Status add_primitive(const tinygltf::Primitive& prim, const glm::dmat4& T_gltf_node,
                       const std::string& where);

  fs::path path_;
  const tinygltf::Model& model_;
  Mesh mesh_;
};

Result<AccessorView> Flattener::view(int accessor_index, const std::string& where,
                                     std::vector<int> allowed_types, std::vector<int> allowed_counts) const {
  if (accessor_index < 0 || std::size_t(accessor_index) >= model_.accessors.size()) {
    return err(where, "accessor index " + std::to_string(accessor_index) + " out of range");
  }
  const tinygltf::Accessor& acc = model_.accessors[std::size_t(accessor_index)];
  const std::string aw = where + " (accessor " + std::to_string(accessor_index) + ")";
  if (acc.sparse.isSparse) return err(aw, "sparse accessors are not supported");
  if (std::find(allowed_types.begin(), allowed_types.end(), acc.componentType) == allowed_types.end()) {
    return err(aw, "unsupported component type " + std::to_string(acc.componentType));
  }
  const int comps = component_count(acc.type);
  if (std::find(allowed_counts.begin(), allowed_counts.end(), comps) == allowed_counts.end()) {
    return err(aw, "unexpected accessor type (" + std::to_string(comps) + " components)");
  }
  if (acc.bufferView < 0 || std::size_t(acc.bufferView) >= model_.bufferViews.size()) {
    return err(aw, "has no valid bufferView");
  }
  const tinygltf::BufferView& bv = model_.bufferViews[std::size_t(acc.bufferView)];
  if (bv.buffer < 0 || std::size_t(bv.buffer) >= model_.buffers.size())
    return err(aw, "bufferView names no buffer");
  const tinygltf::Buffer& buf = model_.buffers[std::size_t(bv.buffer)];
  const std::size_t elem = std::size_t(component_size(acc.componentType)) * std::size_t(comps);
  const std::size_t stride = bv.byteStride ? bv.byteStride : elem;
  if (stride < elem) return err(aw, "byteStride smaller than one element");
  if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset) {
    return err(aw, "bufferView lies outside its buffer");
  }
  if (acc.count == 0) return err(aw, "accessor has count 0");
  // Everything read must lie inside the buffer view (overflow-safe order of checks).
  const std::size_t max_count = std::numeric_limits<std::size_t>::max() / stride;
  if (acc.count > max_count || acc.byteOffset > bv.byteLength ||
      (acc.count - 1) * stride + elem > bv.byteLength - acc.byteOffset) {
    return err(aw, "accessor reads past the end of its bufferView");
  }
  AccessorView v;
  v.base = buf.data.data() + bv.byteOffset + acc.byteOffset;
  v.stride = stride;
  v.count = acc.count;
  v.components = comps;
  v.component_type = acc.componentType;
  v.normalized = acc.normalized;
  return v;
}

glm::dmat4 local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m(1.0);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[std::size_t(c * 4 + r)];
    }
    return m;
  }
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) {
    m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {
    // glTF stores quaternions as (x, y, z, w); glm's constructor takes (w, x, y, z).
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(q);
    if (len > 0.0) m = m * glm::mat4_cast(q / len);
  }
  if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

constexpr int kMaxDepth = 64;

Status Flattener::visit(int node_index, const glm::dmat4& parent, int depth) {
  const std::string where = "nodes[" + std::to_string(node_index) + "]";
  if (node_index < 0 || std::size_t(node_index) >= model_.nodes.size())
    return err(where, "node index out of range");
  if (depth > kMaxDepth) return err(where, "node hierarchy deeper than 64 levels (a cycle?)");
  const tinygltf::Node& node = model_.nodes[std::size_t(node_index)];
  const glm::dmat4 T = parent * local_transform(node);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (!std::isfinite(T[i][j])) return err(where, "transform is not finite");
    }
  }
  if (node.mesh >= 0) {
    if (std::size_t(node.mesh) >= model_.meshes.size()) return err(where, "mesh index out of range");
    const tinygltf::Mesh& m = model_.meshes[std::size_t(node.mesh)];
    for (std::size_t p = 0; p < m.primitives.size(); ++p) {
      const std::string pw =
          "meshes[" + std::to_string(node.mesh) + "].primitives[" + std::to_string(p) + "]";
      WIFIXR_TRY(add_primitive(m.primitives[p], T, pw));
    }
  }
  for (int child : node.children) {
    WIFIXR_TRY(visit(child, T, depth + 1));
  }
  return Ok{};
}

Status Flattener::add_primitive(const tinygltf::Primitive& prim, const glm::dmat4& T_gltf_node,
                                const std::string& where) {
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    return Ok{};  // points and lines carry no surface
  }
  const auto pos_it = prim.attributes.find("POSITION");
  if (pos_it == prim.attributes.end()) return err(where, "primitive has no POSITION attribute");
  WIFIXR_TRY_ASSIGN(auto pos,
                    view(pos_it->second, where + ".POSITION", {TINYGLTF_COMPONENT_TYPE_FLOAT}, {3}));
  const std::size_t n = pos.count;

  std::optional<AccessorView> nrm;
  if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    WIFIXR_TRY_ASSIGN(auto v, view(it->second, where + ".NORMAL", {TINYGLTF_COMPONENT_TYPE_FLOAT}, {3}));
    if (v.count != n) return err(where + ".NORMAL", "count differs from POSITION");
    nrm = v;
  }
  std::optional<AccessorView> col;
  if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
    WIFIXR_TRY_ASSIGN(auto v, view(it->second, where + ".COLOR_0",
                                   {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                   {3, 4}));
    if (v.count != n) return err(where + ".COLOR_0", "count differs from POSITION");
    if (v.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT) v.normalized = true;
    col = v;
  }
  glm::vec3 base_color(0.8f);
  if (prim.material >= 0) {
    if (std::size_t(prim.material) >= model_.materials.size())
      return err(where, "material index out of range");
    const auto& f = model_.materials[std::size_t(prim.material)].pbrMetallicRoughness.baseColorFactor;
    if (f.size() >= 3) base_color = glm::vec3(float(f[0]), float(f[1]), float(f[2]));
  }

  // Corner indices of the primitive's triangles (strips and fans unrolled).
  std::vector<std::uint64_t> seq;
  if (prim.indices >= 0) {
    WIFIXR_TRY_ASSIGN(const auto iv,
                      view(prim.indices, where + ".indices",
                           {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                           {1}));
    seq.resize(iv.count);
    for (std::size_t i = 0; i < iv.count; ++i) {
      seq[i] = iv.index(i);
      if (seq[i] >= n) {
        return err(where + ".indices", "index " + std::to_string(seq[i]) + " at position " +
                                           std::to_string(i) + " exceeds vertex count " + std::to_string(n));
      }
    }
  } else {
    seq.resize(n);
    for (std::size_t i = 0; i < n; ++i) seq[i] = i;
  }
  std::vector<std::uint64_t> tri;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (seq.size() % 3 != 0) return err(where, "triangle list length is not a multiple of 3");
    tri = std::move(seq);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 2; i < seq.size(); ++i) {
      if (i % 2 == 0) {
        tri.insert(tri.end(), {seq[i - 2], seq[i - 1], seq[i]});
      } else {
        tri.insert(tri.end(), {seq[i - 1], seq[i - 2], seq[i]});
      }
    }
  } else {
    for (std::size_t i = 2; i < seq.size(); ++i) tri.insert(tri.end(), {seq[0], seq[i - 1], seq[i]});
  }
  if (tri.empty()) return Ok{};

  // gltf (x, y, z) → enu (x, −z, y): a proper rotation, so winding is kept.
  const glm::dmat4 T_enu_gltf(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, -1, 0, 0),
                              glm::dvec4(0, 0, 0, 1));
  const glm::dmat4 T = T_enu_gltf * T_gltf_node;
  const glm::dmat3 N = glm::transpose(glm::inverse(glm::dmat3(T)));
  const bool mirrored = glm::determinant(glm::dmat3(T)) < 0.0;

  auto position = [&](std::uint64_t i) {
    const glm::dvec4 p(pos.component(i, 0), pos.component(i, 1), pos.component(i, 2), 1.0);
    return glm::dvec3(T * p);
  };
  auto color = [&](std::uint64_t i) {
    if (!col) return base_color;
    return glm::vec3(float(col->component(i, 0)), float(col->component(i, 1)), float(col->component(i, 2)));
  };

  if (mesh_.vertices.size() + (nrm ? n : tri.size()) >= std::numeric_limits<std::uint32_t>::max()) {
    return err(where, "mesh exceeds 2^32 vertices");
  }
  if (nrm) {
    const auto first = std::uint32_t(mesh_.vertices.size());
    for (std::size_t i = 0; i < n; ++i) {
      MeshVertex v;
      const glm::dvec3 p = position(i);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return err(where + ".POSITION", "vertex " + std::to_string(i) + " is not finite");
      }
      v.position = glm::vec3(p);
      glm::dvec3 nn = N * glm::dvec3(nrm->component(i, 0), nrm->component(i, 1), nrm->component(i, 2));
      const double len = glm::length(nn);
      v.normal = (len > 0.0 && std::isfinite(len)) ? glm::vec3(nn / len) : glm::vec3(0.0f, 0.0f, 1.0f);
      v.color = color(i);
      mesh_.vertices.push_back(v);
      mesh_.bounds.extend(v.position);
    }
    for (std::size_t t = 0; t < tri.size(); t += 3) {
      const std::uint32_t a = first + std::uint32_t(tri[t]);
      const std::uint32_t b = first + std::uint32_t(tri[t + 1]);
      const std::uint32_t c = first + std::uint32_t(tri[t + 2]);
      if (mirrored) {
        mesh_.indices.insert(mesh_.indices.end(), {a, c, b});
      } else {
        mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
      }
    }
  } else {
    // No normals: unshare corners so each face gets its own flat normal.
    for (std::size_t t = 0; t < tri.size(); t += 3) {
      std::uint64_t corner[3] = {tri[t], tri[t + 1], tri[t + 2]};
      if (mirrored) std::swap(corner[1], corner[2]);
      const glm::dvec3 p0 = position(corner[0]), p1 = position(corner[1]), p2 = position(corner[2]);
      glm::dvec3 fn = glm::cross(p1 - p0, p2 - p0);
      const double len = glm::length(fn);
      const glm::vec3 normal = (len > 0.0 && std::isfinite(len)) ? glm::vec3(fn / len) : glm::vec3(0, 0, 1);
      const glm::dvec3 ps[3] = {p0, p1, p2};
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(ps[k].x) || !std::isfinite(ps[k].y) || !std::isfinite(ps[k].z)) {
          return err(where + ".POSITION", "vertex " + std::to_string(corner[k]) + " is not finite");
        }
        MeshVertex v;
        v.position = glm::vec3(ps[k]);
        v.normal = normal;
        v.color = color(corner[k]);
        mesh_.indices.push_back(std::uint32_t(mesh_.vertices.size()));
        mesh_.vertices.push_back(v);
        mesh_.bounds.extend(v.position);
      }
    }
  }
  return Ok{};
}

}  // namespace

Result<Mesh> load_gltf_mesh(const std::filesystem::path& path) {
  WIFIXR_TRY_ASSIGN(auto bytes, read_all(path));
  const std::string& data = bytes;
  if (data.empty()) return fail(path.string(), "file is empty");
  if (data.size() > std::numeric_limits<unsigned int>::max())
    return fail(path.string(), "file larger than 4 GiB");

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skip_image, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const std::string base_dir = path.has_parent_path() ? path.parent_path().string() : std::string(".");
  bool ok = false;
  try {
    if (data.size() >= 4 && data.compare(0, 4, "glTF") == 0) {
      ok = loader.LoadBinaryFromMemory(&model, &error, &warning,
                                       reinterpret_cast<const unsigned char*>(data.data()),
                                       static_cast<unsigned int>(data.size()), base_dir);
    } else {
      const auto first = data.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
      if (first == std::string::npos || data[first] != '{') {
        return fail(path.string(), "not a glTF file (neither the binary 'glTF' header nor a JSON object)");
      }
      ok = loader.LoadASCIIFromString(&model, &error, &warning, data.data(),
                                      static_cast<unsigned int>(data.size()), base_dir);
    }
  } catch (const std::exception& e) {
    // tinygltf's JSON layer may throw on malformed input; that is a bad file, not a crash.
    return fail(path.string(), std::string("not a valid glTF file: ") + e.what());
  }
  if (!ok) {
    return fail(path.string(), "not a valid glTF file: " +
                                   (error.empty() ? std::string("parse failed") : trim_message(error)));
  }

  Flattener flat(path, model);
  std::vector<int> roots;
  int scene = model.defaultScene;
  if (scene < 0 && !model.scenes.empty()) scene = 0;
  if (scene >= 0) {
    if (std::size_t(scene) >= model.scenes.size())
      return fail(path.string(), "default scene index out of range");
    roots = model.scenes[std::size_t(scene)].nodes;
  } else {
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const auto& node : model.nodes) {
      for (int c : node.children) {
        if (c >= 0 && std::size_t(c) < is_child.size()) is_child[std::size_t(c)] = true;
      }
    }
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
      if (!is_child[i]) roots.push_back(int(i));
    }
  }
  for (int r : roots) {
    WIFIXR_TRY(flat.visit(r, glm::dmat4(1.0), 0));
  }
  Mesh mesh = flat.take();
  if (mesh.indices.empty()) return fail(path.string(), "contains no triangles");
  return mesh;
}

namespace {

void append_floats(std::vector<std::uint8_t>& bin, const float* f, std::size_t n) {
  const std::size_t at = bin.size();
  bin.resize(at + n * 4);
  std::memcpy(bin.data() + at, f, n * 4);
}

void append_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xFFu));
}

}  // namespace

Status write_glb(const std::filesystem::path& path, const Mesh& mesh) {
  if (mesh.vertices.empty() || mesh.indices.empty())
    return fail(path.string(), "refusing to write an empty mesh");
  if (mesh.indices.size() % 3 != 0) return fail(path.string(), "index count is not a multiple of 3");
  for (std::uint32_t i : mesh.indices) {
    if (i >= mesh.vertices.size()) return fail(path.string(), "mesh index out of range (bug in the caller)");
  }
  const std::size_t n = mesh.vertices.size();
  std::vector<float> pos, nrm, col;
  pos.reserve(n * 3);
  nrm.reserve(n * 3);
  col.reserve(n * 3);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const MeshVertex& v : mesh.vertices) {
    // enu (x, y, z) → gltf (x, z, −y), the inverse of the load mapping.
    const glm::vec3 p(v.position.x, v.position.z, -v.position.y);
    const glm::vec3 q(v.normal.x, v.normal.z, -v.normal.y);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
    pos.insert(pos.end(), {p.x, p.y, p.z});
    nrm.insert(nrm.end(), {q.x, q.y, q.z});
    col.insert(col.end(), {v.color.x, v.color.y, v.color.z});
  }
  std::vector<std::uint8_t> bin;
  append_floats(bin, pos.data(), pos.size());
  append_floats(bin, nrm.data(), nrm.size());
  append_floats(bin, col.data(), col.size());
  const std::size_t idx_at = bin.size();
  bin.resize(idx_at + mesh.indices.size() * 4);
  std::memcpy(bin.data() + idx_at, mesh.indices.data(), mesh.indices.size() * 4);
  const std::size_t vec_bytes = n * 12;

  using nlohmann::json;
  json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "wifixr"}};
  j["scene"] = 0;
  j["scenes"] = json::array({{{"nodes", {0}}}});
  j["nodes"] = json::array({{{"mesh", 0}}});
  j["meshes"] = json::array(
      {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"COLOR_0", 2}}},
                                     {"indices", 3},
                                     {"mode", 4}}})}}});
  j["buffers"] = json::array({{{"byteLength", bin.size()}}});
  json views = json::array();
  for (int k = 0; k < 3; ++k) {
    views.push_back({{"buffer", 0},
                     {"byteOffset", std::size_t(k) * vec_bytes},
                     {"byteLength", vec_bytes},
                     {"target", 34962}});
  }
  views.push_back(
      {{"buffer", 0}, {"byteOffset", idx_at}, {"byteLength", mesh.indices.size() * 4}, {"target", 34963}});
  j["bufferViews"] = views;
  json accessors = json::array();
  accessors.push_back({{"bufferView", 0},
                       {"componentType", 5126},
                       {"count", n},
                       {"type", "VEC3"},
                       {"min", {lo.x, lo.y, lo.z}},
                       {"max", {hi.x, hi.y, hi.z}}});
  accessors.push_back({{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}});
  accessors.push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}});
  accessors.push_back(
      {{"bufferView", 3}, {"componentType", 5125}, {"count", mesh.indices.size()}, {"type", "SCALAR"}});
  j["accessors"] = accessors;

  std::string json_chunk = j.dump();
  while (json_chunk.size() % 4 != 0) json_chunk.push_back(' ');
  while (bin.size() % 4 != 0) bin.push_back(0);
  const std::size_t total = 12 + 8 + json_chunk.size() + 8 + bin.size();
  if (total > std::numeric_limits<std::uint32_t>::max())
    return fail(path.string(), "mesh too large for one .glb");

  std::string out;
  out.reserve(total);
  out += "glTF";
  append_u32(out, 2);
  append_u32(out, std::uint32_t(total));
  append_u32(out, std::uint32_t(json_chunk.size()));
  out += "JSON";
  out += json_chunk;
  append_u32(out, std::uint32_t(bin.size()));
  out += std::string("BIN\0", 4);
  out.append(reinterpret_cast<const char*>(bin.data()), bin.size());
  return write_file_atomic(path, out);
}

}  // namespace wifixr::assets
