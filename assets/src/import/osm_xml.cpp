// @brief OpenStreetMap XML → polygon features: expat reads the XML, then ways and multipolygon
// relations are assembled into rings.
#include <expat.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "assets/import/footprints.hpp"
#include "common/parse.hpp"
#include "common/read_file.hpp"

static_assert(sizeof(XML_Char) == 1, "expat must be built for UTF-8 (XML_Char = char)");

namespace wifixr::assets {
namespace {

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

/// What the XML pass keeps, in file order.
struct OsmData {
  std::unordered_map<long long, glm::dvec2> nodes;  // id → (lon, lat)
  std::vector<OsmWay> ways;
  std::vector<OsmRelation> relations;
  std::size_t tagged_nodes = 0;
  bool saw_osm = false;
};

// An attribute's value from expat's name/value list, nullptr when absent.
const char* attr(const XML_Char** atts, const char* key) {
  for (; *atts; atts += 2) {
    if (std::strcmp(atts[0], key) == 0) return atts[1];
  }
  return nullptr;
}

// An attribute's whole text as a number (no blanks, no '+', finite), nullopt when absent or not one.
template <typename T>
std::optional<T> attribute_number(const char* s) {
  if (!s) return std::nullopt;
  const auto v = parse_number<T>(s, {}, {.trim = false, .plus = false});
  if (!v) return std::nullopt;
  return *v;
}
std::optional<long long> to_id(const char* s) {
  return attribute_number<long long>(s);
}
std::optional<double> to_double(const char* s) {
  return attribute_number<double>(s);
}

/// The elements the reader acts on; everything else is kOther.
enum class Element { kOsm, kNode, kWay, kRelation, kNd, kMember, kTag, kOther };

Element element_kind(const char* name) {
  static constexpr std::pair<const char*, Element> kNames[] = {
      {"nd", Element::kNd},   {"node", Element::kNode},     {"tag", Element::kTag},
      {"way", Element::kWay}, {"member", Element::kMember}, {"relation", Element::kRelation},
      {"osm", Element::kOsm}};
  for (const auto& [n, e] : kNames) {
    if (std::strcmp(name, n) == 0) return e;
  }
  return Element::kOther;
}

// Line breaks in `s` the way expat counts them: "\n", "\r\n" and a lone "\r".
std::size_t line_breaks(std::string_view s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    n += s[i] == '\n' || (s[i] == '\r' && (i + 1 == s.size() || s[i + 1] != '\n'));
  return n;
}

/// Runs expat over a document and collects OsmData from its element events. An element that
/// breaks the OSM rules (a <node> without an id) stops the parse with an Error at its line.
class OsmXmlReader {
 public:
  explicit OsmXmlReader(std::string name)
      : name_(std::move(name)), parser_(XML_ParserCreate(nullptr), &XML_ParserFree) {}

  /// The document in memory.
  Result<OsmData> read(std::string_view text) {
    WIFIXR_TRY(start_parser());
    constexpr std::size_t kChunk = std::size_t{1} << 24;  // XML_Parse takes an int length
    for (std::size_t off = 0;; off += kChunk) {
      const std::size_t n = std::min(kChunk, text.size() - off);
      const bool last = off + n == text.size();
      if (XML_Parse(parser_.get(), text.data() + off, static_cast<int>(n), last) != XML_STATUS_OK)
        return failure();
      if (last) break;
    }
    return std::move(data_);
  }

  /// The document read from `file` a block at a time straight into expat's buffer (one copy,
  /// and the file is never held whole).
  Result<OsmData> read(InputFile& file) {
    WIFIXR_TRY(start_parser());
    constexpr int kBlock = 1 << 20;
    for (;;) {
      void* buf = XML_GetBuffer(parser_.get(), kBlock);
      if (!buf) return fail(name_, "out of memory for the XML parser's buffer");
      WIFIXR_TRY_ASSIGN(const std::size_t n, file.read(static_cast<char*>(buf), kBlock));
      if (XML_ParseBuffer(parser_.get(), static_cast<int>(n), n == 0) != XML_STATUS_OK) return failure();
      if (n == 0) break;
    }
    return std::move(data_);
  }

 private:
  enum class In { kNone, kNode, kWay, kRelation };

  Status start_parser() {
    XML_Parser p = parser_.get();
    if (!p) return fail(name_, "cannot start the XML parser (out of memory)");
    XML_SetUserData(p, this);
    XML_SetElementHandler(p, &on_start, &on_end);
    // The other markup that may hold '<' moves the mark on (see syntax_error); text needs no
    // handler, so expat skips it without a call.
    XML_SetCommentHandler(p, [](void* self, const XML_Char*) { mark(self); });
    XML_SetProcessingInstructionHandler(p, [](void* self, const XML_Char*, const XML_Char*) { mark(self); });
    XML_SetCdataSectionHandler(p, nullptr, [](void* self) { mark(self); });
    XML_SetXmlDeclHandler(p, [](void* self, const XML_Char*, const XML_Char*, int) { mark(self); });
    XML_SetEndDoctypeDeclHandler(p, [](void* self) { mark(self); });
    XML_SetStartDoctypeDeclHandler(p, &on_doctype);
    return Ok{};
  }
  Error failure() const { return error_ ? *error_ : syntax_error(); }

  static void XMLCALL on_start(void* self, const XML_Char* name, const XML_Char** atts) {
    auto& r = *static_cast<OsmXmlReader*>(self);
    if (r.error_) return;
    r.mark();
    ++r.elements_;
    if (auto why = r.start(element_kind(name), atts)) r.stop(*why);
  }
  static void XMLCALL on_end(void* self, const XML_Char* name) {
    auto& r = *static_cast<OsmXmlReader*>(self);
    if (r.error_) return;
    r.mark();
    r.end(element_kind(name));
  }
  static void mark(void* self) { static_cast<OsmXmlReader*>(self)->mark(); }
  static void XMLCALL on_doctype(void* self, const XML_Char*, const XML_Char* sysid, const XML_Char* pubid,
                                 int has_internal_subset) {
    auto& r = *static_cast<OsmXmlReader*>(self);
    if (sysid || pubid || has_internal_subset)
      r.stop("a DOCTYPE with a DTD is not supported (.osm files have none)");
  }

  // Where the markup after the last complete event starts: the error lies in it.
  void mark() {
    const XML_Parser p = parser_.get();
    last_end_ = std::max(last_end_, XML_GetCurrentByteIndex(p) + XML_GetCurrentByteCount(p));
  }
  void stop(const std::string& why) {
    error_ = fail(name_ + ":" + std::to_string(XML_GetCurrentLineNumber(parser_.get())), why);
    XML_StopParser(parser_.get(), XML_FALSE);
  }

  // An expat error, placed at the line where the markup holding it starts (an unclosed quote
  // is found lines later); expat's own line and column follow when they differ.
  Error syntax_error() const {
    const XML_Parser p = parser_.get();
    const XML_Error code = XML_GetErrorCode(p);
    if (code == XML_ERROR_NO_ELEMENTS && elements_ == 0)
      return fail(name_, "not OpenStreetMap XML: no <osm> element");
    const auto line = static_cast<std::size_t>(XML_GetCurrentLineNumber(p));
    const auto column = static_cast<std::size_t>(XML_GetCurrentColumnNumber(p)) + 1;
    std::size_t start_line = line;
    // expat keeps up to 1 kB before the error (XML_CONTEXT_BYTES): enough for one tag.
    int offset = 0, size = 0;
    const char* context = XML_GetInputContext(p, &offset, &size);
    const XML_Index context_start = XML_GetCurrentByteIndex(p) - offset;
    if (context && last_end_ >= context_start && offset <= size) {
      const std::string_view before(context, static_cast<std::size_t>(offset));
      const auto lt = before.find('<', static_cast<std::size_t>(last_end_ - context_start));
      if (lt != std::string_view::npos)
        start_line = line - std::min(line - 1, line_breaks(before.substr(lt)));
    }
    std::string why = code == XML_ERROR_NO_ELEMENTS ? "the file ends inside an element (truncated?)"
                                                    : XML_ErrorString(code);
    if (start_line != line) why += " at line " + std::to_string(line) + ", column " + std::to_string(column);
    return fail(name_ + ":" + std::to_string(start_line), "malformed XML: " + why);
  }

  // The reason when the element breaks the OSM rules.
  std::optional<std::string> start(Element e, const XML_Char** atts) {
    switch (e) {
      case Element::kOsm:
        data_.saw_osm = true;
        return std::nullopt;
      case Element::kNode:
        return start_node(atts);
      case Element::kWay:
      case Element::kRelation:
        return start_way_or_relation(e, atts);
      case Element::kNd:
        if (in_ != In::kWay) return std::nullopt;
        if (const auto ref = to_id(attr(atts, "ref"))) {
          data_.ways.back().nodes.push_back(*ref);
          return std::nullopt;
        }
        return "<nd> has no numeric ref";
      case Element::kMember:
        return in_ == In::kRelation ? start_member(atts) : std::nullopt;
      case Element::kTag:
        return start_tag(atts);
      case Element::kOther:
        break;
    }
    return std::nullopt;
  }
  std::optional<std::string> start_node(const XML_Char** atts) {
    const char *id_text = nullptr, *lat_text = nullptr, *lon_text = nullptr;
    for (; *atts; atts += 2) {
      const char* key = atts[0];
      if (std::strcmp(key, "id") == 0) id_text = atts[1];
      if (std::strcmp(key, "lat") == 0) lat_text = atts[1];
      if (std::strcmp(key, "lon") == 0) lon_text = atts[1];
    }
    const auto id = to_id(id_text);
    if (!id) return "<node> has no numeric id";
    const auto lat = to_double(lat_text), lon = to_double(lon_text);
    // Deleted or history nodes may lack coordinates; a way using them is then skipped.
    if (lat && lon && std::abs(*lat) <= 90.0 && std::abs(*lon) <= 180.0) data_.nodes[*id] = {*lon, *lat};
    in_ = In::kNode;
    node_tagged_ = false;
    return std::nullopt;
  }
  std::optional<std::string> start_way_or_relation(Element e, const XML_Char** atts) {
    const auto id = to_id(attr(atts, "id"));
    if (e == Element::kWay) {
      if (!id) return "<way> has no numeric id";
      data_.ways.push_back({*id, {}, {}});
      in_ = In::kWay;
    } else {
      if (!id) return "<relation> has no numeric id";
      data_.relations.push_back({*id, {}, {}});
      in_ = In::kRelation;
    }
    return std::nullopt;
  }
  std::optional<std::string> start_member(const XML_Char** atts) {
    const auto ref = to_id(attr(atts, "ref"));
    const char* type = attr(atts, "type");
    if (!ref || !type) return "<member> needs type and a numeric ref";
    const char* role = attr(atts, "role");
    data_.relations.back().members.push_back({type, role ? role : "", *ref});
    return std::nullopt;
  }
  std::optional<std::string> start_tag(const XML_Char** atts) {
    const char* k = attr(atts, "k");
    const char* v = attr(atts, "v");
    if (!k || !v) return "<tag> needs k and v";
    if (in_ == In::kWay) data_.ways.back().tags[k] = v;
    if (in_ == In::kRelation) data_.relations.back().tags[k] = v;
    if (in_ == In::kNode) node_tagged_ = true;
    return std::nullopt;
  }
  void end(Element e) {
    if ((e == Element::kNode && in_ == In::kNode) || (e == Element::kWay && in_ == In::kWay) ||
        (e == Element::kRelation && in_ == In::kRelation)) {
      if (in_ == In::kNode && node_tagged_) ++data_.tagged_nodes;
      in_ = In::kNone;
    }
  }

  std::string name_;
  std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> parser_;
  OsmData data_;
  In in_ = In::kNone;
  bool node_tagged_ = false;
  std::size_t elements_ = 0;
  XML_Index last_end_ = 0;
  std::optional<Error> error_;
};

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

/// Why a way or relation is left out: Skipped::category and the reason after its id.
struct SkipReason {
  std::string category, reason;
};
using NodeMap = std::unordered_map<long long, glm::dvec2>;

// Appends the nodes' positions to `ring`; the first id missing from the file, if any.
std::optional<long long> ring_of(const NodeMap& nodes, const std::vector<long long>& ids, GeoRing& ring) {
  for (long long n : ids) {
    const auto it = nodes.find(n);
    if (it == nodes.end()) return n;
    ring.push_back(it->second);
  }
  return std::nullopt;
}

std::optional<SkipReason> way_feature(const OsmWay& w, const NodeMap& nodes, FootprintFeature& f) {
  if (w.nodes.size() < 4 || w.nodes.front() != w.nodes.back()) {
    return SkipReason{"not a polygon", "open way (first and last node differ)"};
  }
  f.polygons = {GeoPolygon{{GeoRing{}}}};
  f.tags = w.tags;
  if (auto missing = ring_of(nodes, w.nodes, f.polygons[0].rings[0])) {
    return SkipReason{"missing nodes", "node " + std::to_string(*missing) + " is not in the file"};
  }
  return std::nullopt;
}

// Even-odd test of `q` against the ring `o`.
bool inside_ring(const GeoRing& o, glm::dvec2 q) {
  bool inside = false;
  for (std::size_t a = 0, b = o.size() - 1; a < o.size(); b = a++) {
    if ((o[a].y > q.y) != (o[b].y > q.y) &&
        q.x < (o[b].x - o[a].x) * (q.y - o[a].y) / (o[b].y - o[a].y) + o[a].x) {
      inside = !inside;
    }
  }
  return inside;
}

// One polygon per outer ring; each inner ring joins the (last) outer ring holding its first vertex.
std::optional<SkipReason> place_rings(std::vector<GeoRing> outers, std::vector<GeoRing> inners,
                                      std::vector<GeoPolygon>& polygons) {
  for (auto& o : outers) polygons.push_back(GeoPolygon{{std::move(o)}});
  for (auto& in_ring : inners) {
    GeoPolygon* home = nullptr;
    for (auto& p : polygons) {
      if (inside_ring(p.rings[0], in_ring[0])) home = &p;
    }
    if (!home) return SkipReason{"invalid geometry", "an inner ring lies outside every outer ring"};
    home->rings.push_back(std::move(in_ring));
  }
  return std::nullopt;
}

// The member ways' node lists by role ("inner", else outer); the reason when one is missing.
std::optional<SkipReason> member_ways(const OsmRelation& r,
                                      const std::unordered_map<long long, const OsmWay*>& ways,
                                      std::vector<std::vector<long long>>& outer,
                                      std::vector<std::vector<long long>>& inner) {
  for (const auto& m : r.members) {
    if (m.type != "way") continue;
    const auto it = ways.find(m.ref);
    if (it == ways.end()) {
      return SkipReason{"missing nodes", "member way " + std::to_string(m.ref) + " is not in the file"};
    }
    (m.role == "inner" ? inner : outer).push_back(it->second->nodes);
  }
  return std::nullopt;
}

std::optional<SkipReason> relation_feature(const OsmRelation& r,
                                           const std::unordered_map<long long, const OsmWay*>& ways,
                                           const NodeMap& nodes, FootprintFeature& f) {
  const auto type = r.tags.find("type");
  if (type == r.tags.end() || (type->second != "multipolygon" && type->second != "building")) {
    return SkipReason{
        "not a polygon",
        "relation type '" + (type == r.tags.end() ? std::string() : type->second) + "' is not multipolygon"};
  }
  if (type->second == "building") {
    return SkipReason{"not a polygon",
                      "type=building relations group parts that are imported as their own ways"};
  }
  std::vector<std::vector<long long>> outer, inner;
  if (auto skip = member_ways(r, ways, outer, inner)) return skip;
  auto outer_rings = join_rings(std::move(outer));
  auto inner_rings = join_rings(std::move(inner));
  if (!outer_rings || !inner_rings || outer_rings->empty()) {
    return SkipReason{"invalid geometry", outer_rings && inner_rings
                                              ? "no outer ring"
                                              : "member ways do not join into closed rings"};
  }
  std::vector<GeoRing> outers, inners;
  for (const auto* list : {&*outer_rings, &*inner_rings}) {
    for (const auto& ids : *list) {
      GeoRing ring;
      if (auto missing = ring_of(nodes, ids, ring)) {
        return SkipReason{"missing nodes", "node " + std::to_string(*missing) + " is not in the file"};
      }
      (list == &*outer_rings ? outers : inners).push_back(std::move(ring));
    }
  }
  f.tags = r.tags;
  f.tags.erase("type");
  return place_rings(std::move(outers), std::move(inners), f.polygons);
}

/// Tagged closed ways and multipolygon relations become features, in file order; the rest is
/// counted and skipped with its reason.
FootprintSource assemble(const std::string& name, const OsmData& data) {
  FootprintSource out;
  auto keep = [&](FootprintFeature&& f, const std::optional<SkipReason>& skip) {
    if (skip) {
      out.skipped.push_back({skip->category, name + ": feature '" + f.id + "': " + skip->reason});
    } else {
      out.features.push_back(std::move(f));
    }
  };
  out.features_read += data.tagged_nodes;
  if (data.tagged_nodes > 0) {
    out.skipped.push_back({"not a polygon", name + ": " + std::to_string(data.tagged_nodes) +
                                                " tagged node(s) (points, not polygons)"});
  }
  std::unordered_map<long long, const OsmWay*> way_by_id;
  for (const auto& w : data.ways) way_by_id[w.id] = &w;
  for (const auto& w : data.ways) {
    if (w.tags.empty()) continue;  // geometry only (e.g. a relation's member)
    ++out.features_read;
    FootprintFeature f{"way/" + std::to_string(w.id), {}, {}};
    const auto skip = way_feature(w, data.nodes, f);
    keep(std::move(f), skip);
  }
  for (const auto& r : data.relations) {
    ++out.features_read;
    FootprintFeature f{"relation/" + std::to_string(r.id), {}, {}};
    const auto skip = relation_feature(r, way_by_id, data.nodes, f);
    keep(std::move(f), skip);
  }
  return out;
}

}  // namespace

Result<FootprintSource> parse_osm_xml(const std::string& name, const std::string& text) {
  WIFIXR_TRY_ASSIGN(const OsmData data, OsmXmlReader(name).read(text));
  if (!data.saw_osm) return fail(name, "not OpenStreetMap XML: no <osm> element");
  return assemble(name, data);
}

Result<FootprintSource> read_osm_xml(const std::filesystem::path& path) {
  WIFIXR_TRY_ASSIGN(auto file, InputFile::open(path, "file", kMaxLargeFileBytes));
  WIFIXR_TRY_ASSIGN(const OsmData data, OsmXmlReader(path.string()).read(file));
  if (!data.saw_osm) return fail(path.string(), "not OpenStreetMap XML: no <osm> element");
  return assemble(path.string(), data);
}

}  // namespace wifixr::assets
