// @brief OpenStreetMap XML → polygon features: a small XML tokenizer plus way/relation assembly.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "assets/import/footprints.hpp"
#include "common/parse.hpp"
#include "import/import_util.hpp"

namespace wifixr::assets {
namespace {

/// One start (or empty) tag, or an end tag, with its attributes decoded.
struct XmlTag {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attrs;
  bool closing = false;       // </name>
  bool self_closing = false;  // <name ... />
  std::size_t line = 0;
  [[nodiscard]] const std::string* attr(std::string_view key) const {
    for (const auto& [k, v] : attrs) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

/// Reads the tags of an XML document in order, skipping text, comments, declarations and CDATA.
class XmlTokenizer {
 public:
  XmlTokenizer(std::string name, const std::string& text) : name_(std::move(name)), s_(text) {}

  /// Next tag; false at end of input. A syntax error is an Error naming the line.
  Result<bool> next(XmlTag& tag) {
    for (;;) {
      const std::size_t lt = s_.find('<', pos_);
      if (lt == std::string_view::npos) {
        count_lines(s_.size());
        return false;
      }
      count_lines(lt);
      pos_ = lt;
      if (starts("<!--")) {
        if (!skip_past("-->")) return error("comment is not closed");
      } else if (starts("<![CDATA[")) {
        if (!skip_past("]]>")) return error("CDATA section is not closed");
      } else if (starts("<?") || starts("<!")) {
        if (!skip_past(">")) return error("declaration is not closed");
      } else {
        return read_tag(tag);
      }
    }
  }
  [[nodiscard]] std::size_t line() const { return line_; }

 private:
  bool starts(std::string_view p) const { return s_.substr(pos_, p.size()) == p; }
  bool skip_past(std::string_view end) {
    const std::size_t e = s_.find(end, pos_);
    if (e == std::string_view::npos) return false;
    count_lines(e + end.size());
    pos_ = e + end.size();
    return true;
  }
  void count_lines(std::size_t to) {
    for (std::size_t i = counted_; i < to; ++i) line_ += s_[i] == '\n';
    counted_ = std::max(counted_, to);
  }
  Error error(const std::string& why) const {
    return fail(name_ + ":" + std::to_string(line_), "malformed XML: " + why);
  }
  static bool name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.';
  }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  std::string read_name() {
    const std::size_t b = pos_;
    while (pos_ < s_.size() && name_char(s_[pos_])) ++pos_;
    return std::string(s_.substr(b, pos_ - b));
  }
  Result<std::string> decode(std::string_view raw) const {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const std::size_t semi = raw.find(';', i);
      if (semi == std::string_view::npos) return error("unterminated entity in an attribute");
      const std::string_view ent = raw.substr(i + 1, semi - i - 1);
      if (ent == "amp")
        out += '&';
      else if (ent == "lt")
        out += '<';
      else if (ent == "gt")
        out += '>';
      else if (ent == "quot")
        out += '"';
      else if (ent == "apos")
        out += '\'';
      else if (!ent.empty() && ent[0] == '#') {
        const bool hex = ent.size() > 1 && (ent[1] == 'x' || ent[1] == 'X');
        const auto parsed = parse_number<unsigned>(ent.substr(hex ? 2 : 1), {},
                                                   {.trim = false, .plus = false, .base = hex ? 16 : 10});
        const unsigned cp = parsed.value_or(0x110000);
        if (cp > 0x10FFFF) return error("bad character reference &" + std::string(ent) + ";");
        // UTF-8 encode.
        if (cp < 0x80) {
          out += char(cp);
        } else if (cp < 0x800) {
          out += char(0xC0 | (cp >> 6));
          out += char(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
          out += char(0xE0 | (cp >> 12));
          out += char(0x80 | ((cp >> 6) & 0x3F));
          out += char(0x80 | (cp & 0x3F));
        } else {
          out += char(0xF0 | (cp >> 18));
          out += char(0x80 | ((cp >> 12) & 0x3F));
          out += char(0x80 | ((cp >> 6) & 0x3F));
          out += char(0x80 | (cp & 0x3F));
        }
      } else {
        return error("unknown entity &" + std::string(ent) + ";");
      }
      i = semi;
    }
    return out;
  }
  Result<bool> read_tag(XmlTag& tag) {
    tag = XmlTag{};
    tag.line = line_;
    ++pos_;  // '<'
    if (pos_ < s_.size() && s_[pos_] == '/') {
      tag.closing = true;
      ++pos_;
    }
    tag.name = read_name();
    if (tag.name.empty()) return error("expected an element name after '<'");
    for (;;) {
      skip_space();
      count_lines(pos_);
      if (pos_ >= s_.size()) return error("element <" + tag.name + "> is not closed");
      const char c = s_[pos_];
      if (c == '>') {
        ++pos_;
        return true;
      }
      if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '>' && !tag.closing) {
        tag.self_closing = true;
        pos_ += 2;
        return true;
      }
      if (tag.closing) return error("unexpected text in </" + tag.name + ">");
      std::string key = read_name();
      if (key.empty()) return error(std::string("unexpected '") + c + "' in <" + tag.name + ">");
      skip_space();
      if (pos_ >= s_.size() || s_[pos_] != '=') return error("attribute '" + key + "' has no value");
      ++pos_;
      skip_space();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\'')) {
        return error("attribute '" + key + "' value is not quoted");
      }
      const char q = s_[pos_++];
      const std::size_t end = s_.find(q, pos_);
      if (end == std::string_view::npos) return error("attribute '" + key + "' value is not closed");
      WIFIXR_TRY_ASSIGN(auto value, decode(s_.substr(pos_, end - pos_)));
      pos_ = end + 1;
      tag.attrs.emplace_back(std::move(key), std::move(value));
    }
  }

  std::string name_;
  std::string_view s_;
  std::size_t pos_ = 0, counted_ = 0, line_ = 1;
};

struct OsmWay {
  long long id = 0;
  std::vector<long long> nodes;
  std::map<std::string, std::string> tags;
};
struct OsmMember {
  std::string type, role;
  long long ref = 0;
};
struct OsmRelation {
  long long id = 0;
  std::vector<OsmMember> members;
  std::map<std::string, std::string> tags;
};

// An attribute's whole text as a number (no blanks, no '+', finite), nullopt when absent or not one.
template <typename T>
std::optional<T> attribute_number(const std::string* s) {
  if (!s) return std::nullopt;
  const auto v = parse_number<T>(*s, {}, {.trim = false, .plus = false});
  if (!v) return std::nullopt;
  return *v;
}
std::optional<long long> to_id(const std::string* s) {
  return attribute_number<long long>(s);
}
std::optional<double> to_double(const std::string* s) {
  return attribute_number<double>(s);
}

/// Joins member ways into closed rings of node ids (end to end, reversing where needed).
Result<std::vector<std::vector<long long>>> join_rings(std::vector<std::vector<long long>> ways) {
  std::vector<std::vector<long long>> rings;
  while (!ways.empty()) {
    std::vector<long long> ring = std::move(ways.back());
    ways.pop_back();
    while (ring.size() < 2 || ring.front() != ring.back()) {
      bool joined = false;
      for (std::size_t i = 0; i < ways.size() && !joined; ++i) {
        auto& w = ways[i];
        if (w.empty()) continue;
        if (w.front() == ring.back()) {
          ring.insert(ring.end(), w.begin() + 1, w.end());
        } else if (w.back() == ring.back()) {
          ring.insert(ring.end(), w.rbegin() + 1, w.rend());
        } else {
          continue;
        }
        ways.erase(ways.begin() + std::ptrdiff_t(i));
        joined = true;
      }
      if (!joined) return fail("", "member ways do not join into a closed ring");
    }
    rings.push_back(std::move(ring));
  }
  return rings;
}

}  // namespace

Result<FootprintSource> parse_osm_xml(const std::string& name, const std::string& text) {
  XmlTokenizer xml(name, text);
  std::unordered_map<long long, glm::dvec2> nodes;  // id → (lon, lat)
  std::vector<OsmWay> ways;
  std::vector<OsmRelation> relations;
  std::size_t tagged_nodes = 0;
  enum class In { kNone, kNode, kWay, kRelation } in = In::kNone;
  bool node_tagged = false, saw_osm = false;
  XmlTag tag;
  for (;;) {
    WIFIXR_TRY_ASSIGN(auto more, xml.next(tag));
    if (!more) break;
    const std::string where = name + ":" + std::to_string(tag.line);
    if (tag.closing) {
      if ((tag.name == "node" && in == In::kNode) || (tag.name == "way" && in == In::kWay) ||
          (tag.name == "relation" && in == In::kRelation)) {
        if (in == In::kNode && node_tagged) ++tagged_nodes;
        in = In::kNone;
      }
      continue;
    }
    if (tag.name == "osm") {
      saw_osm = true;
    } else if (tag.name == "node") {
      const auto id = to_id(tag.attr("id"));
      const auto lat = to_double(tag.attr("lat")), lon = to_double(tag.attr("lon"));
      if (!id) return fail(where, "<node> has no numeric id");
      // Deleted or history nodes may lack coordinates; a way using them is then skipped.
      if (lat && lon && std::abs(*lat) <= 90.0 && std::abs(*lon) <= 180.0) nodes[*id] = {*lon, *lat};
      if (!tag.self_closing) {
        in = In::kNode;
        node_tagged = false;
      }
    } else if (tag.name == "way") {
      const auto id = to_id(tag.attr("id"));
      if (!id) return fail(where, "<way> has no numeric id");
      ways.push_back({*id, {}, {}});
      if (!tag.self_closing) in = In::kWay;
    } else if (tag.name == "relation") {
      const auto id = to_id(tag.attr("id"));
      if (!id) return fail(where, "<relation> has no numeric id");
      relations.push_back({*id, {}, {}});
      if (!tag.self_closing) in = In::kRelation;
    } else if (tag.name == "nd" && in == In::kWay) {
      const auto ref = to_id(tag.attr("ref"));
      if (!ref) return fail(where, "<nd> has no numeric ref");
      ways.back().nodes.push_back(*ref);
    } else if (tag.name == "member" && in == In::kRelation) {
      const auto ref = to_id(tag.attr("ref"));
      const auto* type = tag.attr("type");
      if (!ref || !type) return fail(where, "<member> needs type and a numeric ref");
      const auto* role = tag.attr("role");
      relations.back().members.push_back({*type, role ? *role : "", *ref});
    } else if (tag.name == "tag") {
      const auto* k = tag.attr("k");
      const auto* v = tag.attr("v");
      if (!k || !v) return fail(where, "<tag> needs k and v");
      if (in == In::kWay) ways.back().tags[*k] = *v;
      if (in == In::kRelation) relations.back().tags[*k] = *v;
      if (in == In::kNode) node_tagged = true;
    }
  }
  if (!saw_osm) return fail(name, "not OpenStreetMap XML: no <osm> element");

  FootprintSource out;
  auto skip = [&](const std::string& id, const std::string& category, const std::string& reason) {
    out.skipped.push_back({category, name + ": feature '" + id + "': " + reason});
  };
  out.features_read += tagged_nodes;
  if (tagged_nodes > 0) {
    out.skipped.push_back({"not a polygon", name + ": " + std::to_string(tagged_nodes) +
                                                " tagged node(s) (points, not polygons)"});
  }
  auto ring_of = [&](const std::vector<long long>& ids, GeoRing& ring) -> std::optional<long long> {
    for (long long n : ids) {
      const auto it = nodes.find(n);
      if (it == nodes.end()) return n;
      ring.push_back(it->second);
    }
    return std::nullopt;
  };
  std::unordered_map<long long, const OsmWay*> way_by_id;
  for (const auto& w : ways) way_by_id[w.id] = &w;
  for (const auto& w : ways) {
    if (w.tags.empty()) continue;  // geometry only (e.g. a relation's member)
    ++out.features_read;
    const std::string id = "way/" + std::to_string(w.id);
    if (w.nodes.size() < 4 || w.nodes.front() != w.nodes.back()) {
      skip(id, "not a polygon", "open way (first and last node differ)");
      continue;
    }
    FootprintFeature f{id, {GeoPolygon{{GeoRing{}}}}, w.tags};
    if (auto missing = ring_of(w.nodes, f.polygons[0].rings[0])) {
      skip(id, "missing nodes", "node " + std::to_string(*missing) + " is not in the file");
      continue;
    }
    out.features.push_back(std::move(f));
  }
  for (const auto& r : relations) {
    ++out.features_read;
    const std::string id = "relation/" + std::to_string(r.id);
    const auto type = r.tags.find("type");
    if (type == r.tags.end() || (type->second != "multipolygon" && type->second != "building")) {
      skip(id, "not a polygon",
           "relation type '" + (type == r.tags.end() ? std::string() : type->second) +
               "' is not multipolygon");
      continue;
    }
    if (type->second == "building") {
      skip(id, "not a polygon", "type=building relations group parts that are imported as their own ways");
      continue;
    }
    std::vector<std::vector<long long>> outer, inner;
    std::optional<std::string> problem;
    for (const auto& m : r.members) {
      if (m.type != "way") continue;
      const auto it = way_by_id.find(m.ref);
      if (it == way_by_id.end()) {
        problem = "member way " + std::to_string(m.ref) + " is not in the file";
        break;
      }
      (m.role == "inner" ? inner : outer).push_back(it->second->nodes);
    }
    if (problem) {
      skip(id, "missing nodes", *problem);
      continue;
    }
    auto outer_rings = join_rings(std::move(outer));
    auto inner_rings = join_rings(std::move(inner));
    if (!outer_rings || !inner_rings || outer_rings->empty()) {
      skip(id, "invalid geometry",
           outer_rings && inner_rings ? "no outer ring" : "member ways do not join into closed rings");
      continue;
    }
    FootprintFeature f{id, {}, r.tags};
    f.tags.erase("type");
    std::vector<GeoRing> outers, inners;
    for (const auto* list : {&*outer_rings, &*inner_rings}) {
      for (const auto& ids : *list) {
        GeoRing ring;
        if (auto missing = ring_of(ids, ring)) {
          problem = "node " + std::to_string(*missing) + " is not in the file";
          break;
        }
        (list == &*outer_rings ? outers : inners).push_back(std::move(ring));
      }
    }
    if (problem) {
      skip(id, "missing nodes", *problem);
      continue;
    }
    // Each inner ring goes to the outer ring that contains its first vertex.
    for (auto& o : outers) f.polygons.push_back(GeoPolygon{{std::move(o)}});
    for (auto& in_ring : inners) {
      GeoPolygon* home = nullptr;
      for (auto& p : f.polygons) {
        const GeoRing& o = p.rings[0];
        bool inside = false;
        const glm::dvec2 q = in_ring[0];
        for (std::size_t a = 0, b = o.size() - 1; a < o.size(); b = a++) {
          if ((o[a].y > q.y) != (o[b].y > q.y) &&
              q.x < (o[b].x - o[a].x) * (q.y - o[a].y) / (o[b].y - o[a].y) + o[a].x) {
            inside = !inside;
          }
        }
        if (inside) home = &p;
      }
      if (!home) {
        problem = "an inner ring lies outside every outer ring";
        break;
      }
      home->rings.push_back(std::move(in_ring));
    }
    if (problem) {
      skip(id, "invalid geometry", *problem);
      continue;
    }
    out.features.push_back(std::move(f));
  }
  return out;
}

Result<FootprintSource> read_osm_xml(const std::filesystem::path& path) {
  WIFIXR_TRY_ASSIGN(auto text, read_file(path, "file", kMaxLargeFileBytes));
  return parse_osm_xml(path.string(), text);
}

}  // namespace wifixr::assets
