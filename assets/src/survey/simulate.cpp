// @brief Survey simulator: radio model, walkers on campus paths, WiGLE 1.6 writer, truth grids.
#include "assets/survey/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <set>

#include "assets/bake/grid.hpp"
#include "common/atomic_file.hpp"
#include "common/parallel_for.hpp"

namespace wifixr::assets {

namespace {

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string format_time(std::int64_t t) {
  const std::int64_t days = t / 86400, secs = t % 86400;
  const std::int64_t z = days + 719468, era = z / 146097, doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100), mp = (5 * doy + 2) / 153;
  const std::int64_t d = doy - (153 * mp + 2) / 5 + 1, m = mp < 10 ? mp + 3 : mp - 9,
                     y = yoe + era * 400 + (m <= 2);
  char b[64];
  std::snprintf(b, sizeof b, "%04lld-%02lld-%02lld %02lld:%02lld:%02lld", static_cast<long long>(y),
                static_cast<long long>(m), static_cast<long long>(d), static_cast<long long>(secs / 3600),
                static_cast<long long>(secs / 60 % 60), static_cast<long long>(secs % 60));
  return b;
}

struct NetSpec {
  const char* ssid;
  const char* auth;
  int channel;
  int frequency_mhz;
  int bssids;
};

// Five 2.4 GHz networks on channels 1, 4, 6, 9, 11 as on the paper's campus, plus 5 GHz ones;
// several SSIDs have more than one BSSID.
constexpr NetSpec kNetworks[] = {
    {"eduroam", "[WPA2-EAP-CCMP][ESS]", 1, 2412, 3},   {"UMD-Guest", "[ESS]", 4, 2427, 2},
    {"eduroam", "[WPA2-EAP-CCMP][ESS]", 6, 2437, 3},   {"Lab, Net \"B\"", "[WPA2-PSK-CCMP][ESS]", 9, 2452, 1},
    {"eduroam", "[WPA2-EAP-CCMP][ESS]", 11, 2462, 2},  {"eduroam", "[WPA2-EAP-CCMP][ESS]", 36, 5180, 2},
    {"eduroam", "[WPA2-EAP-CCMP][ESS]", 149, 5745, 2}, {"LabNet-5G", "[WPA3-SAE-CCMP][ESS]", 44, 5220, 1},
};

// The draws are defined here, not by <random>'s distributions, whose algorithms each standard
// library chooses (std::mt19937_64 itself is specified bit for bit): a uniform double in [0, 1)
// from the top 53 bits of one output, a normal one by Box–Muller (second value dropped).
double unit_uniform(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}
double box_muller(double u1, double u2) {
  return std::sqrt(-2.0 * std::log(std::max(u1, 1e-300))) * std::cos(2.0 * std::numbers::pi * u2);
}
double uni(std::mt19937_64& rng) {
  return unit_uniform(rng());
}
double gauss(std::mt19937_64& rng) {
  const double u1 = uni(rng);
  return box_muller(u1, uni(rng));
}

// A uniform index below n (> 0).
std::size_t random_index(std::size_t n, std::mt19937_64& rng) {
  return static_cast<std::size_t>(uni(rng) * static_cast<double>(n)) % n;
}

// A random point inside a footprint: up to 100 tries in its bounding box, else the box's centre.
glm::dvec2 random_point_in(const CampusFootprint& bld, std::mt19937_64& rng) {
  glm::dvec2 lo = bld.ring_m[0], hi = bld.ring_m[0];
  for (const auto& p : bld.ring_m) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  for (int tries = 0; tries < 100; ++tries) {
    const glm::dvec2 q{lo.x + uni(rng) * (hi.x - lo.x), lo.y + uni(rng) * (hi.y - lo.y)};
    if (inside_polygon(bld.ring_m, q)) return q;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

GpsErrorModel::GpsErrorModel(std::uint64_t seed, double period_s) : rho_(std::exp(-period_s / 30.0)) {
  // xoshiro256** seeded by splitmix64: a small, fully specified generator (no library variance).
  for (auto& w : state_) {
    seed += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = seed;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    w = z ^ (z >> 31);
  }
}

double GpsErrorModel::uniform() {
  auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotl(state_[3], 45);
  return unit_uniform(result);
}

double GpsErrorModel::gauss() {
  const double u1 = uniform();
  return box_muller(u1, uniform());
}

GpsErrorModel::Fix GpsErrorModel::next() {
  accuracy_m_ = std::clamp(accuracy_m_ + 0.4 * gauss(), 3.0, 15.0);
  const double reported = uniform() < 0.01 ? 30.0 + 20.0 * uniform() : accuracy_m_;
  // A unit-variance AR(1) pair scaled by this fix's σ: correlated in time, and each fix's error
  // has exactly the spread its report claims (a scaled process would lag behind the report).
  if (!started_) {  // start in the stationary distribution
    east_m_ = gauss();
    north_m_ = gauss();
    started_ = true;
  } else {
    const double k = std::sqrt(1.0 - rho_ * rho_);
    east_m_ = rho_ * east_m_ + k * gauss();
    north_m_ = rho_ * north_m_ + k * gauss();
  }
  const double sigma = reported / 1.51;
  return {reported, sigma * east_m_, sigma * north_m_};
}

SurveyCampus default_survey_campus(GeoPoint origin, double size_m, int blocks) {
  SurveyCampus c;
  c.origin = origin;
  const double half = 0.5 * size_m;
  c.min_x_m = c.min_y_m = -half;
  c.max_x_m = c.max_y_m = half;
  const double pitch = size_m / blocks, street = 0.25 * pitch;
  std::mt19937_64 rng(7);
  for (int bj = 0; bj < blocks; ++bj) {
    for (int bi = 0; bi < blocks; ++bi) {
      const double x0 = -half + bi * pitch + 0.5 * street, y0 = -half + bj * pitch + 0.5 * street;
      const double w = (pitch - street) * (1.0 - 0.15 * uni(rng));
      const double d = (pitch - street) * (1.0 - 0.15 * uni(rng));
      const double h = 8.0 + 32.0 * uni(rng);
      c.buildings.push_back({{{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + d}, {x0, y0 + d}}, h});
    }
  }
  // Streets: the lines between blocks (and the campus edge ring), as polylines with shared vertices.
  for (int k = 0; k <= blocks; ++k) {
    const double s = -half + k * pitch;
    const double sc = std::clamp(s, -half + 2.0, half - 2.0);
    std::vector<glm::dvec2> ew, ns;
    for (int m = 0; m <= blocks; ++m) {
      const double t = std::clamp(-half + m * pitch, -half + 2.0, half - 2.0);
      ew.push_back({t, sc});
      ns.push_back({sc, t});
    }
    c.paths.push_back(ew);
    c.paths.push_back(ns);
  }
  return c;
}

PropagationParams propagation_params(const SimulationOptions& o) {
  PropagationParams p;
  p.path_loss_exponent = o.path_loss_exponent;
  p.wall_loss_2g4_db = o.wall_loss_2g4_db;
  p.wall_loss_5g_db = o.wall_loss_5g_db;
  p.indoor_loss_db_per_m = o.indoor_loss_db_per_m;
  p.receiver_height_m = o.receiver_height_m;
  return p;
}

RadioModel::RadioModel(const SurveyCampus& campus, const SimulationOptions& options)
    : options_(options), propagation_(campus.buildings, propagation_params(options)) {
  std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ull + 1);
  std::uint64_t next_bssid = 0x02A1B2000000ull;  // locally administered prefix
  auto add_shadow = [&] {
    std::vector<Wave> waves(64);
    for (auto& w : waves) {
      w.kx = gauss(rng) / options.shadowing_corr_m;
      w.ky = gauss(rng) / options.shadowing_corr_m;
      w.phase = 2.0 * std::numbers::pi * uni(rng);
    }
    shadow_.push_back(std::move(waves));
  };
  if (options.deployment == ApDeployment::kCampus) {
    place_campus_aps(campus, options, rng, next_bssid);
    for (std::size_t a = 0; a < aps_.size(); ++a) add_shadow();
    return;
  }
  for (const NetSpec& n : kNetworks) {
    for (int b = 0; b < n.bssids; ++b) {
      SimulatedAp ap;
      ap.bssid = next_bssid++;
      ap.ssid = n.ssid;
      ap.auth_mode = n.auth;
      ap.channel = n.channel;
      ap.frequency_mhz = n.frequency_mhz;
      ap.tx_power_dbm = n.frequency_mhz > 5000 ? 23.0 : 20.0;
      if (campus.buildings.empty()) {
        ap.position_m = {campus.min_x_m + uni(rng) * (campus.max_x_m - campus.min_x_m),
                         campus.min_y_m + uni(rng) * (campus.max_y_m - campus.min_y_m), 3.0};
      } else {
        const auto& bld = campus.buildings[random_index(campus.buildings.size(), rng)];
        const glm::dvec2 p = random_point_in(bld, rng);
        const int floors = std::max(1, static_cast<int>(bld.height_m / 3.5));
        ap.position_m = {p.x, p.y, 2.5 + 3.5 * static_cast<int>(uni(rng) * floors)};
      }
      aps_.push_back(ap);
      add_shadow();
    }
  }
}

void RadioModel::place_campus_aps(const SurveyCampus& campus, const SimulationOptions& options,
                                  std::mt19937_64& rng, std::uint64_t& next_bssid) {
  constexpr int k24[] = {1, 6, 11};
  constexpr int k5[] = {36, 40, 44, 48, 149, 153, 157, 161};
  // One physical AP: three radios (BSSIDs one apart, as vendors number them).
  auto add_radios = [&](glm::dvec3 pos) {
    const int c24 = k24[static_cast<std::size_t>(uni(rng) * 3) % 3];
    const int c5 = k5[static_cast<std::size_t>(uni(rng) * 8) % 8];
    const std::uint64_t base = next_bssid;
    next_bssid += 16;
    const SimulatedAp radios[] = {
        {base, "eduroam", "[WPA2-EAP-CCMP][ESS]", c24, 2407 + 5 * c24, pos, 17.0},
        {base + 1, "eduroam", "[WPA2-EAP-CCMP][ESS]", c5, 5000 + 5 * c5, pos, 20.0},
        {base + 2, "UMD-Guest", "[ESS]", c24, 2407 + 5 * c24, pos, 17.0},
    };
    for (const auto& r : radios) aps_.push_back(r);
  };
  std::size_t indoor = 0;
  for (const auto& bld : campus.buildings) {
    double area = 0;
    for (std::size_t i = 0, j = bld.ring_m.size() - 1; i < bld.ring_m.size(); j = i++) {
      area += (bld.ring_m[j].x - bld.ring_m[i].x) * (bld.ring_m[j].y + bld.ring_m[i].y);
    }
    const int floors = std::max(1, static_cast<int>(bld.height_m / 3.5));
    const double floor_m2 = 0.5 * std::abs(area) * floors;
    const int count = std::max(1, static_cast<int>(std::lround(floor_m2 / options.indoor_ap_floor_m2)));
    for (int k = 0; k < count; ++k) {
      const glm::dvec2 p = random_point_in(bld, rng);
      add_radios({p.x, p.y, 2.5 + 3.5 * static_cast<int>(uni(rng) * floors)});
      ++indoor;
    }
  }
  // Outdoor APs on lamp posts at path vertices (junctions and bends).
  std::vector<glm::dvec2> spots;
  for (const auto& line : campus.paths) spots.insert(spots.end(), line.begin(), line.end());
  const auto outdoor =
      static_cast<std::size_t>(std::lround(options.outdoor_ap_share * static_cast<double>(indoor)));
  for (std::size_t k = 0; k < outdoor && !spots.empty(); ++k) {
    const glm::dvec2 p = spots[random_index(spots.size(), rng)];
    add_radios({p.x, p.y, 4.0});
  }
  // APs over entrances: on the wall nearest a path vertex, just outside it.
  const auto entrances = static_cast<std::size_t>(
      std::lround(options.entrance_ap_share * static_cast<double>(campus.buildings.size())));
  for (std::size_t k = 0; k < entrances && !spots.empty(); ++k) {
    const auto& ring = campus.buildings[random_index(campus.buildings.size(), rng)].ring_m;
    glm::dvec2 best_wall{0.0}, best_out{0.0};
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const glm::dvec2 a = ring[j], e = ring[i] - ring[j];
      const double len2 = std::max(glm::dot(e, e), 1e-12);
      for (const glm::dvec2& v : spots) {
        const glm::dvec2 w = a + std::clamp(glm::dot(v - a, e) / len2, 0.0, 1.0) * e;
        const double d = glm::length(v - w);
        if (d < best_d) best_d = d, best_wall = w, best_out = v;
      }
    }
    const glm::dvec2 out = best_out - best_wall;
    const glm::dvec2 p = best_wall + (glm::length(out) > 1e-6 ? 1.5 * glm::normalize(out) : glm::dvec2(0.0));
    add_radios({p.x, p.y, 3.0});
  }
  // Two lab networks with one AP each (one SSID needs CSV quoting).
  if (!campus.buildings.empty()) {
    const auto& b0 = campus.buildings[random_index(campus.buildings.size(), rng)];
    const glm::dvec2 p = random_point_in(b0, rng);
    aps_.push_back({next_bssid++, "Lab, Net \"B\"", "[WPA2-PSK-CCMP][ESS]", 9, 2452, {p.x, p.y, 2.5}, 20.0});
    aps_.push_back({next_bssid++, "LabNet-5G", "[WPA3-SAE-CCMP][ESS]", 44, 5220, {p.x, p.y, 2.5}, 23.0});
  }
}

SimulationOptions SimulationOptions::realistic() {
  SimulationOptions o;
  o.deployment = ApDeployment::kCampus;
  o.receivers = 2;
  o.walk_together = true;
  o.sessions = 8;  // four routes, each walked by both phones: eight files
  o.session_s = 480.0;
  o.sample_period_s = 3.0;
  o.fading_sigma_db = 4.0;
  o.receiver_gain_sigma_db = 2.5;
  o.detect_p_max = 0.6;
  o.detect_mid_db = 6.0;
  o.detect_scale_db = 3.0;
  o.truth_cell_m = 8.0;
  o.ble_rows_per_minute = 2;
  o.log_changes_only = true;
  return o;
}

std::string RadioModel::network_key(std::size_t ap) const {
  return aps_[ap].ssid + "/ch" + std::to_string(aps_[ap].channel);
}

double RadioModel::rssi_dbm(std::size_t a, double x, double y) const {
  const SimulatedAp& ap = aps_[a];
  double rssi = propagation_.rssi_dbm({ap.position_m, ap.tx_power_dbm, ap.frequency_mhz}, x, y);
  double s = 0.0;
  for (const Wave& w : shadow_[a]) s += std::cos(w.kx * x + w.ky * y + w.phase);
  rssi -= options_.shadowing_sigma_db * std::sqrt(2.0 / static_cast<double>(shadow_[a].size())) * s;
  return rssi;
}

BakedLayers ground_truth_layers(const SurveyCampus& campus, const RadioModel& model, double cell_m,
                                int threads) {
  BakedLayers L;
  L.origin = campus.origin;
  L.grid = grid_covering(campus.min_x_m, campus.min_y_m, campus.max_x_m, campus.max_y_m, cell_m);
  L.mask_distance_m = 0.0;
  L.clamp_min_dbm = -130.0f;
  L.clamp_max_dbm = 0.0f;
  set_geographic_bounds(L);
  std::map<std::string, std::vector<std::size_t>> nets;
  std::vector<std::string> order;
  for (std::size_t a = 0; a < model.access_points().size(); ++a) {
    auto [it, inserted] = nets.try_emplace(model.network_key(a));
    if (inserted) order.push_back(it->first);
    it->second.push_back(a);
  }
  const GridSpec& g = L.grid;
  for (const auto& key : order) {
    const auto& aps = nets[key];
    const SimulatedAp& first = model.access_points()[aps[0]];
    LayerInfo li;
    li.key = key;
    li.ssid = first.ssid;
    li.channel = first.channel;
    auto ch = channel_from_frequency(first.frequency_mhz);
    li.band = ch ? ch->band : Band::kUnknown;
    li.security = security_from_authmode(first.auth_mode);
    li.method = "ground-truth";
    for (std::size_t a : aps) li.bssids.push_back(model.access_points()[a].bssid);
    const std::size_t base = L.values_dbm.size();
    L.values_dbm.resize(base + g.count());
    L.distance_m.resize(base + g.count(), 0.0f);
    parallel_for(static_cast<std::size_t>(g.ny), threads, [&](std::size_t j0, std::size_t j1) {
      for (std::size_t j = j0; j < j1; ++j) {
        for (int i = 0; i < g.nx; ++i) {
          double best = -1e9;
          for (std::size_t a : aps)
            best = std::max(best, model.rssi_dbm(a, g.x_m(i), g.y_m(static_cast<int>(j))));
          L.values_dbm[base + g.index(i, static_cast<int>(j))] =
              static_cast<float>(std::clamp(best, -130.0, 0.0));
        }
      }
    });
    const auto [lo, hi] =
        std::minmax_element(L.values_dbm.begin() + static_cast<std::ptrdiff_t>(base), L.values_dbm.end());
    li.min_dbm = *lo;
    li.max_dbm = *hi;
    L.layers.push_back(std::move(li));
  }
  return L;
}

namespace {

// The walkable path graph: vertices shared between polylines (within 0.5 m) are junctions.
struct PathGraph {
  std::vector<glm::dvec2> verts;
  std::vector<std::set<std::size_t>> adj;
  std::map<std::pair<std::size_t, std::size_t>, int> walked;  // times each segment was taken, all sessions

  explicit PathGraph(const std::vector<std::vector<glm::dvec2>>& paths) {
    for (const auto& line : paths) {
      for (std::size_t k = 1; k < line.size(); ++k) {
        const std::size_t a = vertex(line[k - 1]), b = vertex(line[k]);
        if (a == b) continue;
        adj[a].insert(b);
        adj[b].insert(a);
      }
    }
  }
  int& walks(std::size_t a, std::size_t b) { return walked[std::pair{std::min(a, b), std::max(a, b)}]; }

 private:
  std::size_t vertex(glm::dvec2 p) {
    for (std::size_t i = 0; i < verts.size(); ++i) {
      if (std::hypot(verts[i].x - p.x, verts[i].y - p.y) < 0.5) return i;
    }
    verts.push_back(p);
    adj.emplace_back();
    return verts.size() - 1;
  }
};

// Walks junction to junction like a surveyor covering the campus: at each junction it takes the
// least-walked segment (counts shared by all sessions; ties at random), never straight back
// unless at a dead end.
class PathWalker {
 public:
  PathWalker(PathGraph& graph, std::mt19937_64& rng) : g_(graph) {
    from_ = random_index(g_.verts.size(), rng);
    if (g_.adj[from_].empty()) from_ = 0;
    to_ = *g_.adj[from_].begin();
    prev_ = from_;
  }

  // Moves `move` metres on and returns the position.
  glm::dvec2 advance(double move, std::mt19937_64& rng) {
    const auto& verts = g_.verts;
    for (int guard = 0; guard < 64 && move > 0.0; ++guard) {
      const double seg = std::hypot(verts[to_].x - verts[from_].x, verts[to_].y - verts[from_].y);
      if (along_ + move < seg) {
        along_ += move;
        move = 0.0;
      } else {
        move -= seg - along_;
        along_ = 0.0;
        if (!turn(rng)) break;
      }
    }
    const double seg =
        std::max(1e-9, std::hypot(verts[to_].x - verts[from_].x, verts[to_].y - verts[from_].y));
    return {verts[from_].x + (verts[to_].x - verts[from_].x) * along_ / seg,
            verts[from_].y + (verts[to_].y - verts[from_].y) * along_ / seg};
  }

 private:
  // At the junction `to_`: the next segment; false at an isolated vertex.
  bool turn(std::mt19937_64& rng) {
    prev_ = from_;
    from_ = to_;
    std::vector<std::size_t> options(g_.adj[from_].begin(), g_.adj[from_].end());
    if (options.size() > 1) options.erase(std::remove(options.begin(), options.end(), prev_), options.end());
    if (g_.adj[from_].empty()) return false;
    int fewest = std::numeric_limits<int>::max();
    for (std::size_t o : options) fewest = std::min(fewest, g_.walks(from_, o));
    std::erase_if(options, [&](std::size_t o) { return g_.walks(from_, o) != fewest; });
    to_ = options[random_index(options.size(), rng)];
    ++g_.walks(from_, to_);
    return true;
  }

  PathGraph& g_;
  std::size_t from_ = 0, to_ = 0, prev_ = 0;
  double along_ = 0.0;
};

// A walk's true positions and, when computed once for all its receivers, the noise-free RSSI of
// every AP at each (step-major).
struct Route {
  std::vector<glm::dvec2> at;
  std::vector<double> rssi_dbm;
};

// One session's WiGLE file: receiver s % receivers on route s / receivers when walking
// together (the first receiver of a route walks it and the others replay its true positions),
// else each session walks its own.
class Session {
 public:
  Session(int s, const SimulationOptions& opt, const RadioModel& model)
      : opt_(opt),
        model_(model),
        s_(s),
        receiver_(s % opt.receivers),
        rname_(static_cast<char>('A' + receiver_ % 26)),
        walk_(opt.walk_together ? s / opt.receivers : s),
        replay_(opt.walk_together && receiver_ != 0),
        rng_(opt.seed * 1000003ull + static_cast<std::uint64_t>(walk_) * 7919ull + 17),
        // Radio draws come from the walk's generator on the ideal path (as before), else per session.
        radio_rng_(opt.seed * 0xD1B54A32D192ED03ull + static_cast<std::uint64_t>(s) * 104729ull + 3),
        last_rows_(model.access_points().size()) {
    gain_db_ = opt.receivers == 1 ? 0.0 : (receiver_ % 2 == 0 ? 1.0 : -1.0);
    if (opt.receiver_gain_sigma_db > 0.0) {
      std::mt19937_64 g(opt.seed * 0x94D049BB133111EBull + static_cast<std::uint64_t>(receiver_) + 11);
      gain_db_ = opt.receiver_gain_sigma_db * gauss(g);
    }
  }

  [[nodiscard]] std::string file_name() const {
    return "session" + std::to_string(s_ + 1) + "_receiver" + rname_ + ".csv";
  }

  // The file's text; `route` holds the true positions of the walk (written by its first
  // receiver, read by the others).
  std::string run(PathGraph& graph, const EnuFrame& frame, Route& route, std::uint64_t& wifi_rows) {
    const int steps = static_cast<int>(opt_.session_s / opt_.sample_period_s);
    const std::size_t n_ap = model_.access_points().size();
    PathWalker walker(graph, rng_);
    // Walking together, the route's noise-free RSSI is computed once, on two threads, for all
    // its receivers: its walk and altitude draws come first (they use rng_ alone there).
    std::vector<double> altitude;
    if (!replay_) {
      route.at.clear();
      route.rssi_dbm.clear();
      if (opt_.walk_together && static_cast<double>(steps) * static_cast<double>(n_ap) <= 1 << 24) {
        for (int step = 0; step < steps; ++step) {
          route.at.push_back(walker.advance(walk_step_m(), rng_));
          altitude.push_back(12.0 + 0.5 * gauss(rng_));
        }
        route.rssi_dbm.resize(static_cast<std::size_t>(steps) * n_ap);
        parallel_for(static_cast<std::size_t>(steps), 2, [&](std::size_t s0, std::size_t s1) {
          for (std::size_t st = s0; st < s1; ++st)
            for (std::size_t a = 0; a < n_ap; ++a)
              route.rssi_dbm[st * n_ap + a] = model_.rssi_dbm(a, route.at[st].x, route.at[st].y);
        });
      }
    }
    const bool cached = !route.rssi_dbm.empty();
    std::string text = "WigleWifi-1.6,appRelease=wifixr-sim-1,model=SimReceiver";
    text += rname_;
    text += ",release=1,device=sim,display=sim,board=sim,brand=wifixr,star=Sol,body=3,subBody=0\n";
    text +=
        "MAC,SSID,AuthMode,FirstSeen,Channel,Frequency,RSSI,CurrentLatitude,CurrentLongitude,AltitudeMeters,"
        "AccuracyMeters,RCOIs,MfgrId,Type\n";
    GpsErrorModel gps(opt_.seed * 0x2545F4914F6CDD1Dull + static_cast<std::uint64_t>(s_) + 1,
                      opt_.sample_period_s);
    const std::int64_t t0 = opt_.start_unix_s + static_cast<std::int64_t>(walk_) * 86400 / 2;
    for (int step = 0; step < steps; ++step) {
      const auto st = static_cast<std::size_t>(step);
      glm::dvec2 at;
      if (replay_ || !altitude.empty()) {
        at = route.at[st];
      } else {
        at = walker.advance(walk_step_m(), rng_);
        route.at.push_back(at);
      }
      const GpsErrorModel::Fix g = gps.next();
      const double reported = g.accuracy_m;
      const GeoPoint fix = frame.to_geo({at.x + g.east_m, at.y + g.north_m, 0.0});
      const std::string when = format_time(t0 + static_cast<std::int64_t>(step * opt_.sample_period_s));
      char pos[128];
      std::snprintf(pos, sizeof pos, "%.7f,%.7f,%.1f,%.1f", fix.lat_deg, fix.lon_deg,
                    altitude.empty() ? 12.0 + 0.5 * gauss(rng_) : altitude[st], reported);
      wifi_rows +=
          log_access_points(at.x, at.y, cached ? &route.rssi_dbm[st * n_ap] : nullptr, when, pos, text);
      if (opt_.ble_rows_per_minute > 0 && step % std::max(1, 60 / opt_.ble_rows_per_minute) == 0) {
        text += "f0:99:b6:" + std::string(receiver_ ? "11" : "22") + ":00:01,Fitness band,Misc [LE]," + when +
                ",0,0," + std::to_string(-70 - static_cast<int>(20 * uni(radio()))) + "," + pos + ",,,BLE\n";
      }
    }
    return text;
  }

 private:
  std::mt19937_64& radio() { return opt_.walk_together ? radio_rng_ : rng_; }

  double walk_step_m() { return opt_.walk_speed_m_s * opt_.sample_period_s * (0.8 + 0.4 * uni(rng_)); }

  // A row for each AP heard at (x, y); how many. `noise_free`: the APs' model RSSI there, if known.
  std::size_t log_access_points(double x, double y, const double* noise_free, const std::string& when,
                                const char* pos, std::string& text) {
    const bool detect_all = opt_.detect_scale_db <= 0.0 && opt_.detect_p_max >= 1.0;
    std::size_t rows = 0;
    for (std::size_t a = 0; a < model_.access_points().size(); ++a) {
      const SimulatedAp& ap = model_.access_points()[a];
      const double model_dbm = noise_free ? noise_free[a] : model_.rssi_dbm(a, x, y);
      const double rssi = std::round(model_dbm + gain_db_ + opt_.fading_sigma_db * gauss(radio()));
      if (rssi < opt_.sensitivity_dbm || rssi > 0.0) continue;
      if (!detect_all) {
        const double z = opt_.detect_scale_db > 0.0
                             ? (rssi - opt_.sensitivity_dbm - opt_.detect_mid_db) / opt_.detect_scale_db
                             : 50.0;
        if (uni(radio()) >= opt_.detect_p_max / (1.0 + std::exp(-z))) continue;
      }
      if (opt_.log_changes_only) {
        LastRow& last = last_rows_[a];
        if (last.logged && std::abs(rssi - last.rssi_dbm) < opt_.log_change_db &&
            std::hypot(x - last.x_m, y - last.y_m) < opt_.log_move_m)
          continue;
        last = {true, rssi, x, y};
      }
      text += format_bssid(ap.bssid) + "," + csv_quote(ap.ssid) + "," + ap.auth_mode + "," + when + "," +
              std::to_string(ap.channel) + "," + std::to_string(ap.frequency_mhz) + "," +
              std::to_string(static_cast<int>(rssi)) + "," + pos + ",,,WIFI\n";
      ++rows;
    }
    return rows;
  }

  struct LastRow {
    bool logged = false;
    double rssi_dbm = 0, x_m = 0, y_m = 0;
  };
  const SimulationOptions& opt_;
  const RadioModel& model_;
  int s_, receiver_;
  char rname_;
  int walk_;
  bool replay_;
  std::mt19937_64 rng_, radio_rng_;
  double gain_db_ = 0.0;
  std::vector<LastRow> last_rows_;
};

Status check_simulation(const SurveyCampus& campus, const SimulationOptions& opt) {
  if (campus.paths.empty()) return fail("simulate-survey", "the campus has no paths to walk");
  if (opt.receivers < 1 || opt.sessions < 1 || !(opt.sample_period_s > 0) || !(opt.session_s > 0)) {
    return fail("simulate-survey", "receivers, sessions, session length and sample period must be positive");
  }
  // The walk's step count is an int: a session of 1e10 s once overflowed it to no rows at all.
  if (!(opt.session_s / opt.sample_period_s <= 1e7))
    return fail("simulate-survey", "session length / sample period exceeds 10 million steps per session");
  return Ok{};
}

}  // namespace

Result<SimulatedSurvey> simulate_survey(const SurveyCampus& campus, const SimulationOptions& opt,
                                        const std::filesystem::path& out_dir) {
  WIFIXR_TRY(check_simulation(campus, opt));
  const RadioModel model(campus, opt);
  const EnuFrame frame(campus.origin);
  SimulatedSurvey result;
  result.access_points = model.access_points();
  PathGraph graph(campus.paths);
  if (graph.verts.size() < 2) return fail("simulate-survey", "the campus paths have no segments");

  std::vector<std::string> files;
  std::vector<std::string> names;
  Route route;
  for (int s = 0; s < opt.sessions; ++s) {
    Session session(s, opt, model);
    files.push_back(session.run(graph, frame, route, result.wifi_rows));
    names.push_back(session.file_name());
  }
  std::optional<BakedLayers> truth;
  if (opt.write_truth) truth = ground_truth_layers(campus, model, opt.truth_cell_m, 2);
  // Write everything only once all of it exists, each file atomically.
  for (std::size_t k = 0; k < files.size(); ++k) {
    const auto path = out_dir / names[k];
    WIFIXR_TRY(write_file_atomic(path, files[k]));
    result.csv_files.push_back(path);
  }
  if (truth) {
    result.truth_file = out_dir / "truth.wfl";
    WIFIXR_TRY(write_layers(result.truth_file, *truth));
  }
  return result;
}

}  // namespace wifixr::assets
