// @brief CityJSON reading (transform, CRS, highest LoD) and surface triangulation into ENU.
#include "assets/import/cityjson.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "assets/import/polygon.hpp"
#include "common/parse.hpp"
#include "import/import_util.hpp"

namespace wifixr::assets {
namespace {

using nlohmann::json;

double lod_value(const json& lod) {
  if (lod.is_number()) return lod.get<double>();
  if (lod.is_string()) {
    const auto v = parse_leading_number<double>(lod.get<std::string>(), {},
                                                {.trim = false, .plus = false, .finite = false});
    if (v) return v->value;
  }
  return -1.0;
}

/// Reads rings of indices at `depth` levels of nesting above a surface (0: the boundaries are
/// surfaces already). Fails with the reason when an index is not a valid vertex.
Status collect_surfaces(const json& j, int depth, const std::vector<bool>& valid,
                        std::vector<CitySurface>& out) {
  if (!j.is_array()) return fail("", "boundaries are not nested arrays");
  if (depth > 0) {
    for (const json& sub : j) {
      WIFIXR_TRY(collect_surfaces(sub, depth - 1, valid, out));
    }
    return Ok{};
  }
  for (const json& surface : j) {
    if (!surface.is_array() || surface.empty()) return fail("", "a surface is not an array of rings");
    CitySurface cs;
    for (const json& ring : surface) {
      if (!ring.is_array()) return fail("", "a ring is not an array of vertex indices");
      auto& r = cs.emplace_back();
      for (const json& idx : ring) {
        if (!idx.is_number_integer() || idx.get<long long>() < 0) {
          return fail("", "vertex index " + idx.dump().substr(0, 20) + " is not a non-negative integer");
        }
        const auto i = idx.get<unsigned long long>();
        if (i >= valid.size()) {
          return fail("", "missing vertex: index " + std::to_string(i) + " is past the end (the file has " +
                              std::to_string(valid.size()) + " vertices)");
        }
        if (!valid[std::size_t(i)]) return fail("", "vertex " + std::to_string(i) + " is malformed");
        r.push_back(std::uint32_t(i));
      }
    }
    out.push_back(std::move(cs));
  }
  return Ok{};
}

int surface_depth(const std::string& type) {
  if (type == "MultiSurface" || type == "CompositeSurface") return 0;
  if (type == "Solid") return 1;
  if (type == "MultiSolid" || type == "CompositeSolid") return 2;
  return -1;
}

}  // namespace

Result<CityJsonModel> parse_cityjson(const std::string& name, const std::string& text,
                                     std::optional<Crs> crs_override) {
  WIFIXR_TRY_ASSIGN(auto root, import_detail::parse_json(name, text));
  const json& j = root;
  if (!j.is_object() || j.value("type", json()) != "CityJSON") {
    return fail(name, "not CityJSON: expected an object with \"type\": \"CityJSON\"");
  }
  CityJsonModel model;
  if (crs_override) {
    model.crs = *crs_override;
  } else {
    const json* rs = nullptr;
    const json* meta = nullptr;
    if (auto m = j.find("metadata"); m != j.end()) {
      // Some exporters write the metadata object inside a one-element array.
      if (m->is_array()) {
        if (m->size() != 1) {
          return fail(name + ": metadata",
                      "expected an object or an array of one object, found an array of " +
                          std::to_string(m->size()) + " elements");
        }
        if (!(*m)[0].is_object())
          return fail(name + ": metadata[0]", "not an object (" + std::string((*m)[0].type_name()) + ")");
        meta = &(*m)[0];
      } else if (m->is_object()) {
        meta = &*m;
      } else if (!m->is_null()) {
        return fail(name + ": metadata", "not an object (" + std::string(m->type_name()) + ")");
      }
    }
    if (meta) {
      if (auto it = meta->find("referenceSystem"); it != meta->end())
        rs = &*it;
      else if (auto it2 = meta->find("crs"); it2 != meta->end() && it2->is_object() && it2->contains("epsg"))
        rs = &(*it2)["epsg"];
    }
    if (!rs)
      return fail(name,
                  "metadata.referenceSystem is missing; give the CRS explicitly (--cityjson-crs EPSG:N)");
    auto crs = rs->is_number_integer() ? Crs::parse("EPSG:" + std::to_string(rs->get<int>()))
               : rs->is_string()       ? Crs::parse(rs->get<std::string>())
                                       : Result<Crs>(fail("", "metadata.referenceSystem is not a string"));
    if (!crs) return fail(name + ": metadata.referenceSystem", crs.error().message());
    model.crs = *crs;
  }
  glm::dvec3 scale(1.0), translate(0.0);
  if (auto t = j.find("transform"); t != j.end()) {
    auto vec3 = [&](const char* key, glm::dvec3& v) -> Status {
      const auto it = t->find(key);
      if (it == t->end() || !it->is_array() || it->size() != 3 || !(*it)[0].is_number() ||
          !(*it)[1].is_number() || !(*it)[2].is_number()) {
        return fail(name + ": transform." + key, "expected an array of 3 numbers");
      }
      v = {(*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>()};
      return Ok{};
    };
    if (!t->is_object()) return fail(name + ": transform", "expected an object");
    WIFIXR_TRY(vec3("scale", scale));
    WIFIXR_TRY(vec3("translate", translate));
  }
  const auto verts = j.find("vertices");
  if (verts == j.end() || !verts->is_array()) return fail(name, "no \"vertices\" array");
  std::vector<bool> valid(verts->size(), false);
  model.vertices.resize(verts->size());
  for (std::size_t i = 0; i < verts->size(); ++i) {
    const json& v = (*verts)[i];
    if (v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number()) {
      model.vertices[i] =
          glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>()) * scale + translate;
      valid[i] = true;
    }
  }
  const auto objects = j.find("CityObjects");
  if (objects == j.end() || !objects->is_object()) return fail(name, "no \"CityObjects\" object");
  for (const auto& [id, obj] : objects->items()) {
    ++model.objects_read;
    auto skip = [&, id = id](const std::string& category, const std::string& reason) {
      model.skipped.push_back({category, name + ": CityObject '" + id + "': " + reason});
    };
    const std::string type = obj.is_object() ? obj.value("type", std::string()) : std::string();
    if (type != "Building" && type != "BuildingPart") {
      skip("not a building", "type '" + type + "' is not Building or BuildingPart");
      continue;
    }
    const auto geoms = obj.find("geometry");
    const json* best = nullptr;
    if (geoms != obj.end() && geoms->is_array()) {
      for (const json& g : *geoms) {
        if (!g.is_object() || surface_depth(g.value("type", std::string())) < 0) continue;
        if (!best || lod_value(g.value("lod", json())) > lod_value(best->value("lod", json()))) best = &g;
      }
    }
    if (!best) {
      // A Building whose shape is all in its BuildingParts is fine; anything else is empty.
      const bool has_children =
          obj.contains("children") && obj["children"].is_array() && !obj["children"].empty();
      if (!has_children)
        skip("no geometry", "no Solid/MultiSurface geometry (GeometryInstance is not supported)");
      continue;
    }
    CityBuilding b{id, type == "BuildingPart", "", {}};
    const json lod = best->value("lod", json());
    b.lod = lod.is_string() ? lod.get<std::string>() : lod.dump();
    const auto bounds = best->find("boundaries");
    if (bounds == best->end()) {
      skip("invalid geometry", "geometry has no boundaries");
      continue;
    }
    if (Status s =
            collect_surfaces(*bounds, surface_depth(best->value("type", std::string())), valid, b.surfaces);
        !s) {
      skip(s.error().reason.rfind("missing vertex", 0) == 0 ? "missing vertices" : "invalid geometry",
           s.error().reason);
      continue;
    }
    model.buildings.push_back(std::move(b));
  }
  return model;
}

Result<CityJsonModel> read_cityjson(const std::filesystem::path& path, std::optional<Crs> crs_override) {
  WIFIXR_TRY_ASSIGN(auto text, read_file(path, "file", kMaxLargeFileBytes));
  return parse_cityjson(path.string(), text, crs_override);
}

double lowest_building_z(const CityJsonModel& model) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& b : model.buildings) {
    for (const auto& s : b.surfaces) {
      for (const auto& r : s) {
        for (std::uint32_t i : r) z = std::min(z, model.vertices[i].z);
      }
    }
  }
  return std::isfinite(z) ? z : std::numeric_limits<double>::quiet_NaN();
}

CityMeshStats append_cityjson_mesh(const CityJsonModel& model, const EnuFrame& frame, double ground_z,
                                   const std::string& name, Mesh& mesh, std::vector<Skipped>& skipped) {
  CityMeshStats stats;
  const ExtrudeColors colors;
  std::vector<std::optional<glm::dvec3>> enu(model.vertices.size());
  auto to_enu = [&](std::uint32_t i) -> Result<glm::dvec3> {
    if (enu[i]) return *enu[i];
    const glm::dvec3 v = model.vertices[i];
    WIFIXR_TRY_ASSIGN(auto g, model.crs.to_geodetic(v.x, v.y, 0.0));
    g.height_m = frame.origin().height_m + (v.z - ground_z);
    enu[i] = frame.to_enu(g);
    return *enu[i];
  };
  for (const auto& b : model.buildings) {
    const std::size_t before = mesh.indices.size();
    for (std::size_t k = 0; k < b.surfaces.size(); ++k) {
      std::vector<std::vector<glm::dvec3>> rings;
      std::optional<Error> err;
      for (const auto& r : b.surfaces[k]) {
        auto& ring = rings.emplace_back();
        for (std::uint32_t i : r) {
          auto p = to_enu(i);
          if (!p) {
            err = p.error();
            break;
          }
          ring.push_back(*p);
        }
        if (err) break;
      }
      Status s = err ? Status(*err) : Ok{};
      if (s) {
        // Roof-like surfaces (facing up) take the roof colour; walls and floors the wall colour.
        glm::dvec3 n(0.0);
        const auto& o = rings[0];
        for (std::size_t i = 0; i < o.size(); ++i) n += glm::cross(o[i], o[(i + 1) % o.size()]);
        const bool roof = glm::length(n) > 0 && n.z / glm::length(n) > 0.5;
        s = append_planar_surface(mesh, rings, roof ? colors.roof : colors.wall);
      }
      if (!s) {
        skipped.push_back({"invalid geometry", name + ": CityObject '" + b.id + "' surface " +
                                                   std::to_string(k) + ": " + s.error().reason});
        continue;
      }
      ++stats.surfaces;
    }
    if (mesh.indices.size() > before) ++(b.part ? stats.parts : stats.buildings);
    stats.triangles += (mesh.indices.size() - before) / 3;
  }
  return stats;
}

}  // namespace wifixr::assets
