// @brief Tree inventory CSV → WGS84 trees with heights (given or from DBH) and crowns.
#include "assets/import/tree_inventory.hpp"

#include <algorithm>
#include <cmath>

#include "assets/csv/csv_reader.hpp"
#include "common/parse.hpp"
#include "common/read_file.hpp"
#include "import/import_util.hpp"

namespace wifixr::assets {

Result<DbhUnit> parse_dbh_unit(const std::string& text) {
  if (text == "cm") return DbhUnit::kCm;
  if (text == "mm") return DbhUnit::kMm;
  if (text == "m") return DbhUnit::kM;
  if (text == "in" || text == "inch") return DbhUnit::kInch;
  return fail("DBH unit '" + text + "'", "expected cm, mm, m or in");
}

double height_from_dbh_m(double dbh_cm) {
  return 1.3 + 25.0 * std::pow(1.0 - std::exp(-0.04 * dbh_cm), 1.1);
}

double crown_from_dbh_m(double dbh_cm, double height_m) {
  return std::min(1.5 + 0.2 * dbh_cm, height_m);
}

Result<TreeInventoryImport> read_tree_inventory(const std::filesystem::path& path,
                                                const TreeInventoryOptions& o) {
  // Regular files only, capped: a FIFO or /dev/zero as the trees file read forever.
  WIFIXR_TRY_ASSIGN(auto csv, read_csv_with_header(path, "tree inventory", kMaxLargeFileBytes));
  CsvReader& reader = csv.reader;
  const CsvRecord& head = csv.header;
  const std::string where_head = path.string() + ":" + std::to_string(head.line);
  const std::vector<int> col =
      find_columns(head, {o.lat, o.lon, o.x, o.y, o.height, o.crown, o.dbh, o.species});
  auto have = [&](std::size_t k, const std::string& name) { return !name.empty() && col[k] >= 0; };
  const bool geographic = have(0, o.lat) && have(1, o.lon);
  const bool projected = !geographic && have(2, o.x) && have(3, o.y);
  if (!geographic && !projected) {
    return fail(where_head, "no coordinate columns: the header needs '" + o.lat + "' and '" + o.lon +
                                "' (or '" + o.x + "' and '" + o.y + "' with a CRS)");
  }
  if (projected && !o.crs)
    return fail(where_head,
                "coordinates are in '" + o.x + "'/'" + o.y + "' columns but no CRS was given for them");
  const int c_a = geographic ? col[0] : col[2], c_b = geographic ? col[1] : col[3];
  const int c_h = have(4, o.height) ? col[4] : -1, c_crown = have(5, o.crown) ? col[5] : -1;
  const int c_dbh = have(6, o.dbh) ? col[6] : -1, c_sp = have(7, o.species) ? col[7] : -1;
  if (c_h < 0 && c_dbh < 0) {
    return fail(where_head,
                "neither a height column ('" + o.height + "') nor a DBH column ('" + o.dbh + "')");
  }
  const double dbh_to_cm = o.dbh_unit == DbhUnit::kMm     ? 0.1
                           : o.dbh_unit == DbhUnit::kM    ? 100.0
                           : o.dbh_unit == DbhUnit::kInch ? 2.54
                                                          : 1.0;

  TreeInventoryImport out;
  CsvRecord row;
  for (;;) {
    WIFIXR_TRY_ASSIGN(auto more, reader.next(row));
    if (!more) break;
    ++out.rows_read;
    auto reject = [&](const std::string& why) { out.rejected.push_back({row.line, why}); };
    if (row.fields.size() != head.fields.size()) {
      reject("has " + std::to_string(row.fields.size()) + " fields, the header has " +
             std::to_string(head.fields.size()));
      continue;
    }
    auto cell = [&](int c) -> const std::string& { return row.fields[std::size_t(c)]; };
    auto blank = [&](int c) { return c < 0 || cell(c).find_first_not_of(" \t") == std::string::npos; };
    const auto a = parse_number<double>(cell(c_a));
    if (!a) {
      reject(head.fields[std::size_t(c_a)] + " " + a.error().reason);
      continue;
    }
    const auto b = parse_number<double>(cell(c_b));
    if (!b) {
      reject(head.fields[std::size_t(c_b)] + " " + b.error().reason);
      continue;
    }
    ImportedTree t;
    t.line = row.line;
    if (geographic) {
      if (!(std::abs(*a) <= 90.0) || !(std::abs(*b) <= 180.0)) {
        reject("latitude/longitude out of range");
        continue;
      }
      t.position = {*a, *b, 0.0};
    } else {
      auto g = o.crs->to_geodetic(*a, *b, 0.0);
      if (!g) {
        reject(g.error().reason);
        continue;
      }
      t.position = *g;
    }
    // Column c as a positive number, nullopt when blank; a bad one rejects the row (`bad`).
    bool bad = false;
    auto positive = [&](int c, const std::string& name) -> std::optional<double> {
      if (blank(c)) return std::nullopt;
      const auto v = parse_number<double>(cell(c));
      if (!v || *v <= 0.0) {
        reject(name + " " + (v ? std::string("must be positive") : v.error().reason));
        bad = true;
        return std::nullopt;
      }
      return *v;
    };
    std::optional<double> dbh_cm = positive(c_dbh, o.dbh);
    if (bad) continue;
    if (dbh_cm) *dbh_cm *= dbh_to_cm;
    const std::optional<double> height = positive(c_h, o.height);
    if (bad) continue;
    if (height) {
      t.height_m = *height;
    } else if (dbh_cm) {
      t.height_m = height_from_dbh_m(*dbh_cm);
      t.height_from_dbh = true;
    } else {
      reject("neither a height nor a DBH");
      continue;
    }
    const std::optional<double> crown = positive(c_crown, o.crown);
    if (bad) continue;
    t.crown_m = crown ? *crown : dbh_cm ? crown_from_dbh_m(*dbh_cm, t.height_m) : 0.6 * t.height_m;
    if (c_sp >= 0) t.species = cell(c_sp);
    out.heights_estimated += t.height_from_dbh;
    out.trees.push_back(std::move(t));
  }
  return out;
}

}  // namespace wifixr::assets
