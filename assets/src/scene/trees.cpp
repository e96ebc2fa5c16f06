// @brief Tree inventory CSV → TreeInstance list; each bad row is rejected with its line and reason.
#include "assets/scene/trees.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string_view>

#include "assets/csv/csv_reader.hpp"
#include "common/parse.hpp"
#include "common/read_file.hpp"

namespace wifixr::assets {

Result<TreeInventory> load_trees_csv(const std::filesystem::path& path, const TreeColumns& columns,
                                     const EnuFrame& frame) {
  // Regular files only, capped: a FIFO or /dev/zero as the trees file read forever.
  WIFIXR_TRY_ASSIGN(auto csv, read_csv_with_header(path, "trees CSV", kMaxLargeFileBytes));
  CsvReader& reader = csv.reader;
  const CsvRecord& head = csv.header;

  const std::vector<std::string_view> names = {columns.lat, columns.lon, columns.height_m, columns.crown_m,
                                               columns.rotation_deg};
  const std::vector<int> col = find_columns(head, names);
  const char* required_keys[] = {"lat", "lon", "height_m"};
  for (int k = 0; k < 3; ++k) {
    if (names[std::size_t(k)].empty() || col[std::size_t(k)] < 0) {
      return fail(path.string() + ":" + std::to_string(head.line),
                  "header has no '" + std::string(names[std::size_t(k)]) +
                      "' column (the manifest's trees.columns." + required_keys[k] + ")");
    }
  }
  // Empty optional column names never match, so they read as absent.
  const int crown_col = columns.crown_m.empty() ? -1 : col[3];
  const int rot_col = columns.rotation_deg.empty() ? -1 : col[4];

  TreeInventory inv;
  for (;;) {
    WIFIXR_TRY_ASSIGN(const auto rec, reader.next());
    if (!rec) break;
    const CsvRecord& row = *rec;
    ++inv.rows_read;
    if (row.fields.size() != head.fields.size()) {
      inv.rejected.push_back({row.line, "has " + std::to_string(row.fields.size()) +
                                            " fields, the header has " + std::to_string(head.fields.size())});
      continue;
    }
    std::string why;
    auto field = [&](int c, const std::string& name, double lo, double hi,
                     bool lo_open) -> std::optional<double> {
      auto v = parse_number<double>(row.fields[std::size_t(c)]);
      if (!v) {
        why = name + ": " + v.error().reason;
        return std::nullopt;
      }
      if ((lo_open ? *v <= lo : *v < lo) || *v > hi) {
        char range[64];
        std::snprintf(range, sizeof range, "%s%g, %g]", lo_open ? "(" : "[", lo, hi);
        why = name + ": " + std::string(trim_blanks(row.fields[std::size_t(c)])) + " out of range " + range;
        return std::nullopt;
      }
      return *v;
    };
    const auto lat = field(col[0], columns.lat, -90.0, 90.0, false);
    std::optional<double> lon, height, crown, rot;
    if (lat) lon = field(col[1], columns.lon, -180.0, 180.0, false);
    if (lon) height = field(col[2], columns.height_m, 0.0, 150.0, true);
    if (height) {
      if (crown_col >= 0) {
        crown = field(crown_col, columns.crown_m, 0.0, 100.0, true);
      } else {
        crown = 0.6 * *height;
      }
    }
    if (crown) {
      if (rot_col >= 0) {
        rot = field(rot_col, columns.rotation_deg, -360.0, 360.0, false);
      } else {
        rot = 0.0;
      }
    }
    if (!rot) {
      inv.rejected.push_back({row.line, why});
      continue;
    }
    // Trees stand on the ground, which wifixr takes as the ENU z = 0 plane (the map quad's plane).
    glm::dvec3 enu = frame.to_enu(GeoPoint{*lat, *lon, frame.origin().height_m});
    enu.z = 0.0;
    TreeInstance t;
    t.base_enu_m = glm::vec3(enu);
    t.height_m = float(*height);
    t.crown_m = float(*crown);
    t.yaw_rad = float(*rot * std::numbers::pi / 180.0);
    inv.trees.push_back(t);
  }
  return inv;
}

}  // namespace wifixr::assets
