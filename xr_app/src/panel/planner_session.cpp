// @brief PlannerSession: lazy planner, accepted what-ifs, metrics and the volume's next layers.
#include "panel/planner_session.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "assets/survey/wigle_reader.hpp"
#include "render/baked_layers_input.hpp"

namespace wifixr::app {

namespace {

const std::vector<assets::ApEstimate> kNoAps;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

assets::BakedLayers baked_from_volume_layers(const ptf::WifiLayers& w, const assets::GeoPoint& origin) {
  assets::BakedLayers b;
  b.origin = origin;
  b.grid.x0_m = w.origin_enu_m.x;
  b.grid.y0_m = w.origin_enu_m.y;
  b.grid.cell_m = w.cell_m;
  b.grid.nx = int(w.nx);
  b.grid.ny = int(w.ny);
  set_geographic_bounds(b);
  for (const auto& n : w.networks) {
    assets::LayerInfo li;
    li.key = li.ssid = n.name;
    li.channel = n.channel;
    li.band = assets::band_from_channel(n.channel);
    li.method = "analytic";
    const auto [lo, hi] = std::minmax_element(n.values_dbm.begin(), n.values_dbm.end());
    li.min_dbm = *lo;
    li.max_dbm = *hi;
    b.clamp_min_dbm = std::min(b.clamp_min_dbm, *lo);
    b.clamp_max_dbm = std::max(b.clamp_max_dbm, *hi);
    b.layers.push_back(li);
    b.values_dbm.insert(b.values_dbm.end(), n.values_dbm.begin(), n.values_dbm.end());
  }
  b.distance_m.assign(b.values_dbm.size(), 0.0f);
  return b;
}

void rebind_networks(ptf::PtfParams& params, const ptf::WifiLayers& previous, const ptf::WifiLayers& next) {
  const ptf::PtfParams before = params;
  ptf::bind_networks(params, next);
  for (int i = 0; i < params.network_count; ++i) {
    for (int j = 0; j < before.network_count && std::size_t(j) < previous.networks.size(); ++j) {
      if (previous.networks[std::size_t(j)].name != next.networks[std::size_t(i)].name) continue;
      params.networks[i].enabled = before.networks[j].enabled;
      params.networks[i].color = before.networks[j].color;
    }
  }
  for (int i = params.network_count; i < ptf::kMaxNetworks; ++i) params.networks[i].enabled = 0;
  const int last = std::max(0, params.network_count - 1);
  params.network_a = std::clamp(params.network_a, 0, last);
  params.network_b = std::clamp(params.network_b, 0, last);
}

// A job's result, made on the worker (or inline) and applied by accept() on the frame thread.
struct PlannerSession::Outcome {
  bool fit = false;     ///< the planner's creation (else a what-if or reset)
  bool ok = false;      ///< false: refused or failed, `message` says why
  std::string message;  ///< why it failed, or (fit) what was found
  std::string what;     ///< the change's description (what-if)
  std::optional<assets::Planner> planner;
  std::vector<assets::WhatIf> changes;
  std::optional<assets::BakedLayers> layers;
  std::optional<assets::Metrics> metrics;
  std::optional<VolumeUpdate> volume;
  double ms = 0.0;
};

PlannerSession::PlannerSession(const assets::Scene& scene, const ptf::WifiLayers& shown,
                               PlannerSessionOptions options)
    : scene_(scene), shown_(shown), options_(std::move(options)) {
  if (options_.background) worker_ = std::make_unique<BackgroundWorker>();
}

PlannerSession::~PlannerSession() {
  worker_.reset();
}

void PlannerSession::start(std::string what, std::function<Outcome(std::stop_token)> job) {
  computing_ = true;
  computing_what_ = std::move(what);
  auto run = [this, job = std::move(job)](std::stop_token stop) {
    if (options_.before_job) options_.before_job(stop);
    if (stop.stop_requested()) return;  // the session is going: nobody will read the outcome
    auto outcome = std::make_unique<Outcome>(job(stop));
    std::lock_guard lock(done_mutex_);
    done_ = std::move(outcome);
  };
  if (!worker_) {
    run(std::stop_token{});
    poll();
    return;
  }
  worker_->post("planner", std::move(run));
}

bool PlannerSession::poll() {
  std::unique_ptr<Outcome> outcome;
  {
    std::lock_guard lock(done_mutex_);
    outcome = std::move(done_);
  }
  if (!outcome) return false;
  accept(std::move(*outcome));
  return true;
}

void PlannerSession::wait_for_job() {
  if (worker_) worker_->wait_idle();
}

void PlannerSession::accept(Outcome o) {
  computing_ = false;
  computing_what_.clear();
  if (!o.ok) {
    refuse(o.message);
    return;
  }
  metrics_ = std::move(o.metrics);
  failed_ = false;
  if (o.fit) {
    planner_ = std::move(o.planner);
    message_ = std::move(o.message);
    return;
  }
  current_ = std::move(o.layers);
  changes_ = std::move(o.changes);
  pending_ = std::move(o.volume);
  update_ms_ = o.ms;
  message_ = o.what + ": " + summary();
  ++outcomes_;
}

PlannerSession::Outcome PlannerSession::fit() const {
  Outcome o;
  o.fit = true;
  auto fail = [&](const std::string& why) {
    o.message = "planner: " + why;
    return std::move(o);
  };
  assets::BakedLayers base;
  if (scene_.manifest.layers) {
    auto read = assets::read_layers(*scene_.manifest.layers);
    if (!read.ok()) return fail(read.error().message());
    if (Status s =
            assets::check_layers_origin(*read, scene_.manifest.origin, scene_.manifest.layers->string());
        !s.ok())
      return fail(s.error().message());
    base = std::move(read).value();
  } else {
    base = baked_from_volume_layers(shown_, scene_.manifest.origin);
  }
  std::optional<assets::Survey> survey;
  if (scene_.manifest.survey) {
    auto s = assets::read_surveys(scene_.manifest.survey->files, {});
    if (!s.ok()) return fail(s.error().message());
    survey = std::move(s).value();
  }
  auto p = assets::Planner::create(scene_, std::move(base), assets::Requirements{},
                                   survey ? &survey->samples : nullptr, options_.threads);
  if (!p.ok()) return fail(p.error().message());
  o.metrics = p->metrics(p->layers());
  o.message = std::to_string(p->layers().layers.size()) + " networks, " +
              std::to_string(p->access_points().size()) + " estimated access points";
  o.planner = std::move(p).value();
  o.ok = true;
  return o;
}

bool PlannerSession::ensure() {
  if (planner_) return true;
  if (tried_) return false;
  tried_ = true;
  start("fitting access points", [this](std::stop_token) { return fit(); });
  return planner_.has_value();
}

const assets::BakedLayers* PlannerSession::layers() const {
  if (!planner_) return nullptr;
  return current_ ? &*current_ : &planner_->layers();
}

const std::vector<assets::ApEstimate>& PlannerSession::access_points() const {
  return planner_ ? planner_->access_points() : kNoAps;
}

PlannerSession::Outcome PlannerSession::rebuild(std::vector<assets::WhatIf> changes,
                                                const std::string& what) const {
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  o.what = what;
  auto refuse = [&](const std::string& why) {
    o.message = why;
    return std::move(o);
  };
  auto applied = planner_->apply(changes);
  if (!applied.ok()) return refuse(applied.error().message());
  if (applied->layers.empty()) return refuse("what-if (" + what + "): the last network cannot be disabled");
  // The volume draws kMaxNetworks networks: every virtual AP's, then the first others.
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < applied->layers.size(); ++i)
    if (applied->layers[i].method == "what-if-predicted" && applied->layers[i].key.ends_with(" (virtual)"))
      keep.push_back(i);
  if (keep.size() > std::size_t(ptf::kMaxNetworks))
    return refuse("what-if (" + what + "): the volume draws at most " + std::to_string(ptf::kMaxNetworks) +
                  " networks, virtual ones included");
  for (std::size_t i = 0; i < applied->layers.size() && keep.size() < std::size_t(ptf::kMaxNetworks); ++i)
    if (std::find(keep.begin(), keep.end(), i) == keep.end()) keep.push_back(i);
  std::sort(keep.begin(), keep.end());
  std::vector<std::string> select;
  for (std::size_t i : keep) select.push_back(std::to_string(i));
  VolumeUpdate update;
  if (changes.empty() && !scene_.manifest.layers) {
    update.layers = shown_;  // the analytic networks exactly as the walkthrough started with them
  } else {
    auto v = render::layers_from_bake(*applied, select, "what-if");
    if (!v.ok()) return refuse(v.error().message());
    update.layers = std::move(v).value();
  }
  auto packed = render::VolumeRenderer::pack_layers(update.layers, options_.volume_tile_cells);
  if (!packed.ok()) return refuse("volume: " + packed.error().message());
  update.packed = std::move(packed).value();
  o.volume = std::move(update);
  o.metrics = planner_->metrics(*applied);
  o.layers = std::move(applied).value();
  o.changes = std::move(changes);
  o.ok = true;
  o.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

bool PlannerSession::ask(std::vector<assets::WhatIf> changes, const std::string& what) {
  if (!ensure()) {
    if (computing_)
      refuse("what-if (" + what + "): still " + computing_what_ + "; try again when it is done");
    return false;
  }
  if (computing_) {
    refuse("what-if (" + what + "): still computing '" + computing_what_ + "'; try again when it is done");
    return false;
  }
  start(what, [this, changes = std::move(changes), what](std::stop_token) { return rebuild(changes, what); });
  return worker_ || !failed_;
}

bool PlannerSession::apply(const assets::WhatIf& change) {
  std::vector<assets::WhatIf> next = changes_;
  next.push_back(change);
  return ask(std::move(next), assets::describe(change));
}

bool PlannerSession::apply_text(const std::string& text) {
  auto w = assets::parse_what_if(text);
  if (!w.ok()) {
    refuse(w.error().message());
    return false;
  }
  return apply(*w);
}

void PlannerSession::reset() {
  ask({}, "all changes undone");
}

std::optional<VolumeUpdate> PlannerSession::take_volume_update() {
  std::optional<VolumeUpdate> out = std::move(pending_);
  pending_.reset();
  return out;
}

std::optional<ptf::WifiLayers> PlannerSession::take_volume_layers() {
  auto update = take_volume_update();
  if (!update) return std::nullopt;
  return std::move(update->layers);
}

std::vector<ApMarker> PlannerSession::markers() const {
  std::vector<ApMarker> out;
  if (!planner_) return out;
  const assets::BakedLayers& L = *layers();
  const double h =
      planner_->propagation().params().receiver_height_m + assets::ApFitOptions{}.ap_height_above_receiver_m;
  for (const auto& ap : planner_->access_points()) {
    ApMarker m;
    glm::dvec2 p = ap.position_m;
    for (const auto& c : changes_)
      if (c.kind == assets::WhatIf::Kind::kMoveAp && c.bssid == ap.bssid) p = c.position_m;
    m.position_enu_m = glm::vec3(float(p.x), float(p.y), float(h));
    m.uncertainty_m = float(ap.uncertainty_m);
    m.label = assets::format_bssid(ap.bssid);
    for (const auto& li : L.layers)
      if (std::find(li.bssids.begin(), li.bssids.end(), ap.bssid) != li.bssids.end()) m.network = li.key;
    out.push_back(m);
  }
  for (const auto& c : changes_) {
    if (c.kind != assets::WhatIf::Kind::kAddAp) continue;
    ApMarker m;
    m.position_enu_m = glm::vec3(float(c.position_m.x), float(c.position_m.y), float(c.height_m));
    m.label = "virtual " + c.ssid;
    m.network = c.ssid + "/ch" + std::to_string(c.channel) + " (virtual)";
    out.push_back(m);
  }
  return out;
}

std::string PlannerSession::summary() const {
  if (!metrics_) return "no metrics yet";
  const assets::Metrics& m = *metrics_;
  return "covered " + fmt("%.1f", 100.0 * (1.0 - m.dead_zone_share)) + " % | dead zones " +
         fmt("%.0f", m.dead_zone_area_m2) + " m2 (" + fmt("%.1f", 100.0 * m.dead_zone_share) +
         " %) | co-channel " + fmt("%.0f", assets::total_overlap_area_m2(m)) + " m2";
}

}  // namespace wifixr::app
