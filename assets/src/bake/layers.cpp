// @brief Baked layers file (.wfl) writer and validating reader; format in docs/LAYERS_FORMAT.md.
#include "assets/bake/layers.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "assets/survey/wigle_reader.hpp"
#include "common/atomic_file.hpp"
#include "common/json_guard.hpp"
#include "common/read_file.hpp"

namespace wifixr::assets {

namespace {

constexpr char kMagic[8] = {'W', 'I', 'F', 'I', 'X', 'R', 'L', 'Y'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 192;
constexpr std::size_t kAlign = 64;
constexpr std::size_t kCrcOffset = 184;

// Fixed header field offsets (docs/LAYERS_FORMAT.md, "Header").
enum : std::size_t {
  kOffVersion = 8,
  kOffHeaderBytes = 12,
  kOffNx = 16,
  kOffNy = 20,
  kOffLayers = 24,
  kOffFlags = 28,
  kOffOriginLat = 32,
  kOffOriginLon = 40,
  kOffOriginH = 48,
  kOffX0 = 56,
  kOffY0 = 64,
  kOffCell = 72,
  kOffSouth = 80,
  kOffWest = 88,
  kOffNorth = 96,
  kOffEast = 104,
  kOffMask = 112,
  kOffClampMin = 120,
  kOffClampMax = 124,
  kOffMetaOffset = 128,
  kOffMetaBytes = 136,
  kOffValuesOffset = 144,
  kOffDistOffset = 152,
  kOffLayerBytes = 160,
  kOffFileBytes = 168,
  kOffReserved = 176
};

template <typename T>
void put(std::vector<std::byte>& b, std::size_t off, T v) {
  std::memcpy(b.data() + off, &v, sizeof v);
}
template <typename T>
T get(std::span<const std::byte> b, std::size_t off) {
  T v;
  std::memcpy(&v, b.data() + off, sizeof v);
  return v;
}

std::size_t align_up(std::size_t n) {
  return (n + kAlign - 1) / kAlign * kAlign;
}

std::string to_hex(const std::string& s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (unsigned char c : s) {
    out += kHex[c >> 4];
    out += kHex[c & 15];
  }
  return out;
}

std::optional<std::string> from_hex(const std::string& h) {
  if (h.size() % 2) return std::nullopt;
  std::string out;
  auto nib = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < h.size(); i += 2) {
    const int a = nib(h[i]), b = nib(h[i + 1]);
    if (a < 0 || b < 0) return std::nullopt;
    out += static_cast<char>(a * 16 + b);
  }
  return out;
}

const std::array<std::uint32_t, 256>& crc_table() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

}  // namespace

std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t crc) {
  const auto& t = crc_table();
  crc = ~crc;
  for (std::byte b : bytes) crc = t[(crc ^ static_cast<std::uint8_t>(b)) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void set_geographic_bounds(BakedLayers& L) {
  const EnuFrame frame(L.origin);
  const GridSpec& g = L.grid;
  double s = 90, w = 180, n = -90, e = -180;
  for (int cj : {0, g.ny - 1}) {
    for (int ci : {0, g.nx - 1}) {
      const GeoPoint p = frame.to_geo({g.x_m(ci), g.y_m(cj), 0.0});
      s = std::min(s, p.lat_deg);
      n = std::max(n, p.lat_deg);
      w = std::min(w, p.lon_deg);
      e = std::max(e, p.lon_deg);
    }
  }
  L.south_deg = s;
  L.west_deg = w;
  L.north_deg = n;
  L.east_deg = e;
}

Status write_layers(const std::filesystem::path& path, const BakedLayers& L) {
  const std::string where = path.string();
  const std::size_t cells = L.grid.count();
  if (L.grid.nx < 2 || L.grid.ny < 2 || !(L.grid.cell_m > 0))
    return fail(where, "grid must be at least 2×2 with a positive cell size");
  if (L.layers.empty()) return fail(where, "no layers to write");
  if (L.values_dbm.size() != cells * L.layers.size() || L.distance_m.size() != cells * L.layers.size()) {
    return fail(where, "layer arrays do not match grid size × layer count (internal error)");
  }
  nlohmann::json meta = nlohmann::json::array();
  for (const auto& l : L.layers) {
    nlohmann::json bssids = nlohmann::json::array();
    for (Bssid b : l.bssids) bssids.push_back(format_bssid(b));
    meta.push_back({{"key_hex", to_hex(l.key)},
                    {"key", l.key},
                    {"ssid_hex", to_hex(l.ssid)},
                    {"ssid", l.ssid},
                    {"bssids", bssids},
                    {"band", std::string(band_name(l.band))},
                    {"channel", l.channel},
                    {"security", std::string(security_name(l.security))},
                    {"sample_count", l.sample_count},
                    {"min_dbm", l.min_dbm},
                    {"max_dbm", l.max_dbm},
                    {"method", l.method},
                    {"smoothing_m2", l.smoothing_m2}});
  }
  const std::string meta_text =
      nlohmann::json{{"layers", meta}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  const std::size_t layer_bytes = cells * sizeof(float);
  const std::size_t meta_off = kHeaderBytes;
  const std::size_t values_off = align_up(meta_off + meta_text.size());
  const std::size_t dist_off = values_off + align_up(layer_bytes * L.layers.size());
  const std::size_t total = dist_off + layer_bytes * L.layers.size();

  std::vector<std::byte> b(total, std::byte{0});
  std::memcpy(b.data(), kMagic, 8);
  put<std::uint32_t>(b, kOffVersion, kVersion);
  put<std::uint32_t>(b, kOffHeaderBytes, kHeaderBytes);
  put<std::uint32_t>(b, kOffNx, static_cast<std::uint32_t>(L.grid.nx));
  put<std::uint32_t>(b, kOffNy, static_cast<std::uint32_t>(L.grid.ny));
  put<std::uint32_t>(b, kOffLayers, static_cast<std::uint32_t>(L.layers.size()));
  put<std::uint32_t>(b, kOffFlags, 0);
  put<double>(b, kOffOriginLat, L.origin.lat_deg);
  put<double>(b, kOffOriginLon, L.origin.lon_deg);
  put<double>(b, kOffOriginH, L.origin.height_m);
  put<double>(b, kOffX0, L.grid.x0_m);
  put<double>(b, kOffY0, L.grid.y0_m);
  put<double>(b, kOffCell, L.grid.cell_m);
  put<double>(b, kOffSouth, L.south_deg);
  put<double>(b, kOffWest, L.west_deg);
  put<double>(b, kOffNorth, L.north_deg);
  put<double>(b, kOffEast, L.east_deg);
  put<double>(b, kOffMask, L.mask_distance_m);
  put<float>(b, kOffClampMin, L.clamp_min_dbm);
  put<float>(b, kOffClampMax, L.clamp_max_dbm);
  put<std::uint64_t>(b, kOffMetaOffset, meta_off);
  put<std::uint64_t>(b, kOffMetaBytes, meta_text.size());
  put<std::uint64_t>(b, kOffValuesOffset, values_off);
  put<std::uint64_t>(b, kOffDistOffset, dist_off);
  put<std::uint64_t>(b, kOffLayerBytes, layer_bytes);
  put<std::uint64_t>(b, kOffFileBytes, total);
  std::memcpy(b.data() + meta_off, meta_text.data(), meta_text.size());
  std::memcpy(b.data() + values_off, L.values_dbm.data(), layer_bytes * L.layers.size());
  std::memcpy(b.data() + dist_off, L.distance_m.data(), layer_bytes * L.layers.size());
  put<std::uint32_t>(b, kCrcOffset, crc32(b));  // computed with the CRC field still zero
  return write_file_atomic(path, b);
}

namespace {

struct ParsedHeader {
  BakedLayers layers;  // everything but the arrays
  std::size_t values_off = 0, dist_off = 0, array_bytes = 0;
};

Result<ParsedHeader> parse_header(const std::string& where, std::span<const std::byte> b) {
  if (b.size() < 8 || std::memcmp(b.data(), kMagic, 8) != 0) {
    return fail(where, "not a wifixr layers file (magic 'WIFIXRLY' missing)");
  }
  if (b.size() < kHeaderBytes) {
    return fail(where, "truncated: " + std::to_string(b.size()) + " bytes, shorter than the " +
                           std::to_string(kHeaderBytes) + "-byte header");
  }
  const auto version = get<std::uint32_t>(b, kOffVersion);
  if (version != kVersion) {
    return fail(where, "unsupported layers file version " + std::to_string(version) +
                           " (this build reads version " + std::to_string(kVersion) + ")");
  }
  const auto file_bytes = get<std::uint64_t>(b, kOffFileBytes);
  if (file_bytes != b.size()) {
    return fail(where, (b.size() < file_bytes ? "truncated: " : "trailing data: ") +
                           std::to_string(b.size()) + " bytes, header says " + std::to_string(file_bytes));
  }
  const auto stored_crc = get<std::uint32_t>(b, kCrcOffset);
  std::vector<std::byte> zero(4, std::byte{0});
  std::uint32_t crc = crc32(b.subspan(0, kCrcOffset));
  crc = crc32(zero, crc);
  crc = crc32(b.subspan(kCrcOffset + 4), crc);
  if (crc != stored_crc) return fail(where, "corrupted: CRC-32 mismatch (file damaged or modified)");

  BakedLayers L;
  L.grid.nx = static_cast<int>(get<std::uint32_t>(b, kOffNx));
  L.grid.ny = static_cast<int>(get<std::uint32_t>(b, kOffNy));
  const std::uint32_t count = get<std::uint32_t>(b, kOffLayers);
  L.origin = {get<double>(b, kOffOriginLat), get<double>(b, kOffOriginLon), get<double>(b, kOffOriginH)};
  L.grid.x0_m = get<double>(b, kOffX0);
  L.grid.y0_m = get<double>(b, kOffY0);
  L.grid.cell_m = get<double>(b, kOffCell);
  L.south_deg = get<double>(b, kOffSouth);
  L.west_deg = get<double>(b, kOffWest);
  L.north_deg = get<double>(b, kOffNorth);
  L.east_deg = get<double>(b, kOffEast);
  L.mask_distance_m = get<double>(b, kOffMask);
  L.clamp_min_dbm = get<float>(b, kOffClampMin);
  L.clamp_max_dbm = get<float>(b, kOffClampMax);
  const auto meta_off = get<std::uint64_t>(b, kOffMetaOffset),
             meta_bytes = get<std::uint64_t>(b, kOffMetaBytes);
  const auto values_off = get<std::uint64_t>(b, kOffValuesOffset),
             dist_off = get<std::uint64_t>(b, kOffDistOffset);
  const auto layer_bytes = get<std::uint64_t>(b, kOffLayerBytes);
  // A CRC only proves the bytes are as written; still check the layout is self-consistent.
  const std::uint64_t cells = static_cast<std::uint64_t>(L.grid.nx) * static_cast<std::uint64_t>(L.grid.ny);
  if (L.grid.nx < 2 || L.grid.ny < 2 || count == 0 || !(L.grid.cell_m > 0) || layer_bytes != cells * 4 ||
      meta_off < kHeaderBytes || meta_off + meta_bytes > values_off || values_off % kAlign ||
      dist_off % kAlign || values_off + layer_bytes * count > dist_off ||
      dist_off + layer_bytes * count > file_bytes) {
    return fail(where, "inconsistent header (sizes or offsets do not fit the file)");
  }
  const std::string_view meta_text(reinterpret_cast<const char*>(b.data() + meta_off), meta_bytes);
  WIFIXR_TRY(json_nesting_ok(where, meta_text));
  nlohmann::json meta =
      nlohmann::json::parse(reinterpret_cast<const char*>(b.data() + meta_off),
                            reinterpret_cast<const char*>(b.data() + meta_off + meta_bytes), nullptr, false);
  if (meta.is_discarded() || !meta.is_object() || !meta.contains("layers") || !meta["layers"].is_array() ||
      meta["layers"].size() != count) {
    return fail(where,
                "metadata block is not the expected JSON (layers array of " + std::to_string(count) + ")");
  }
  // Which layer and field a type error is about (nlohmann's own text names neither).
  std::size_t layer_index = 0;
  const char* field = "";
  auto at = [&](const nlohmann::json& m, const char* key) -> const nlohmann::json& {
    field = key;
    return m.at(key);
  };
  try {
    for (const auto& m : meta["layers"]) {
      LayerInfo li;
      auto key = from_hex(at(m, "key_hex").get<std::string>());
      auto ssid = from_hex(at(m, "ssid_hex").get<std::string>());
      if (!key || !ssid) return fail(where, "metadata: bad hex string");
      li.key = *key;
      li.ssid = *ssid;
      for (const auto& s : at(m, "bssids")) {
        auto v = parse_bssid(s.get<std::string>());
        if (!v) return fail(where, "metadata: bad BSSID");
        li.bssids.push_back(*v);
      }
      li.band = parse_band(at(m, "band").get<std::string>()).value_or(Band::kUnknown);
      li.channel = at(m, "channel").get<int>();
      const std::string sec = at(m, "security").get<std::string>();
      for (int s = 0; s <= static_cast<int>(Security::kWpa3); ++s) {
        if (security_name(static_cast<Security>(s)) == sec) li.security = static_cast<Security>(s);
      }
      li.sample_count = at(m, "sample_count").get<std::uint64_t>();
      li.min_dbm = at(m, "min_dbm").get<float>();
      li.max_dbm = at(m, "max_dbm").get<float>();
      li.method = at(m, "method").get<std::string>();
      li.smoothing_m2 = at(m, "smoothing_m2").get<double>();
      L.layers.push_back(std::move(li));
      ++layer_index;
    }
  } catch (const std::exception& e) {
    const std::string why = dynamic_cast<const nlohmann::json::type_error*>(&e) ? "has the wrong type"
                            : dynamic_cast<const nlohmann::json::out_of_range*>(&e)
                                ? "is missing or out of range"
                                : excerpt(e.what());
    return fail(where, "metadata: layer " + std::to_string(layer_index) + ": field '" + field + "' " + why);
  }
  ParsedHeader h;
  h.layers = std::move(L);
  h.values_off = values_off;
  h.dist_off = dist_off;
  h.array_bytes = layer_bytes * count;
  return h;
}

}  // namespace

Result<BakedLayers> parse_layers(const std::string& where, std::span<const std::byte> b) {
  WIFIXR_TRY_ASSIGN(auto h, parse_header(where, b));
  BakedLayers L = std::move(h.layers);
  L.values_dbm.resize(h.array_bytes / 4);
  L.distance_m.resize(h.array_bytes / 4);
  std::memcpy(L.values_dbm.data(), b.data() + h.values_off, h.array_bytes);
  std::memcpy(L.distance_m.data(), b.data() + h.dist_off, h.array_bytes);
  return L;
}

MappedLayers::~MappedLayers() {
  if (base_) ::munmap(base_, size_);
}

MappedLayers::MappedLayers(MappedLayers&& o) noexcept
    : info_(std::move(o.info_)),
      base_(o.base_),
      size_(o.size_),
      values_(o.values_),
      distances_(o.distances_) {
  o.base_ = nullptr;
  o.size_ = 0;
}

MappedLayers& MappedLayers::operator=(MappedLayers&& o) noexcept {
  if (this != &o) {
    if (base_) ::munmap(base_, size_);
    info_ = std::move(o.info_);
    base_ = o.base_;
    size_ = o.size_;
    values_ = o.values_;
    distances_ = o.distances_;
    o.base_ = nullptr;
    o.size_ = 0;
  }
  return *this;
}

Result<MappedLayers> map_layers(const std::filesystem::path& path) {
  const std::string where = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return fail(where, std::string("cannot open layers file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return fail(where, "not a regular file");
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size == 0) {
    ::close(fd);
    return fail(where, "not a wifixr layers file (empty)");
  }
  void* base = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (base == MAP_FAILED) return fail(where, std::string("cannot map layers file: ") + std::strerror(errno));
  MappedLayers m;
  m.base_ = base;
  m.size_ = size;
  // On an error `m` unmaps.
  WIFIXR_TRY_ASSIGN(auto h, parse_header(where, std::span(static_cast<const std::byte*>(base), size)));
  m.info_ = std::move(h.layers);
  m.values_ = reinterpret_cast<const float*>(static_cast<const std::byte*>(base) + h.values_off);
  m.distances_ = reinterpret_cast<const float*>(static_cast<const std::byte*>(base) + h.dist_off);
  return m;
}

Result<BakedLayers> read_layers(const std::filesystem::path& path) {
  // Regular files only (a /dev/zero layers path read forever); 4 GiB is far beyond any bake.
  WIFIXR_TRY_ASSIGN(auto bytes, read_file(path, "layers file", std::size_t{4} << 30));
  return parse_layers(path.string(), std::as_bytes(std::span(bytes.data(), bytes.size())));
}

Status check_layers_origin(const BakedLayers& L, const GeoPoint& scene_origin, const std::string& where) {
  const EnuFrame frame(scene_origin);
  const glm::dvec3 e = frame.to_enu({L.origin.lat_deg, L.origin.lon_deg, scene_origin.height_m});
  const double d = std::hypot(e.x, e.y);
  if (std::isfinite(d) && d <= 1.0) return Ok{};
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "layers baked for the origin %.6f, %.6f, %.1f km from the scene's origin %.6f, %.6f; re-bake them "
      "for this scene (wifixr bake --scene)",
      L.origin.lat_deg, L.origin.lon_deg, d / 1000.0, scene_origin.lat_deg, scene_origin.lon_deg);
  return fail(where, buf);
}

}  // namespace wifixr::assets
