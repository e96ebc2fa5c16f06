// @brief Hold-out evaluation of the bake against IDW, nearest neighbour, the mean and plain kriging.
#include "assets/bake/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "assets/bake/scan_bake.hpp"

namespace wifixr::assets {
namespace {

const std::set<std::string> kPredictors = {"bake", "ap-max", "idw", "nearest", "mean", "kriging", "truth"};

struct Accumulator {
  std::size_t n = 0;
  double se = 0, ae = 0, e = 0;
  void add(double err) {
    ++n;
    se += err * err;
    ae += std::abs(err);
    e += err;
  }
  [[nodiscard]] ErrorStats stats() const {
    if (n == 0) return {};
    const double k = static_cast<double>(n);
    return {n, std::sqrt(se / k), ae / k, e / k};
  }
};

struct Fold {
  std::string name;
  std::vector<bool> held_out;  // per sample
};

struct Split {
  std::vector<Sample> samples;
  std::vector<std::array<double, 2>> enu;
};

Result<std::vector<Fold>> make_folds(const Survey& survey, const std::vector<Sample>& samples,
                                     const EvalOptions& opt) {
  std::vector<Fold> folds;
  if (opt.folds == FoldKind::kFile) {
    if (survey.files.size() < 2) {
      return fail("eval-bake", "leaving one file out needs at least two survey files (got " +
                                   std::to_string(survey.files.size()) +
                                   "); add files or use --folds time:N");
    }
    for (std::size_t f = 0; f < survey.files.size(); ++f) {
      Fold fold{survey.files[f].path.filename().string(), std::vector<bool>(samples.size())};
      for (std::size_t i = 0; i < samples.size(); ++i) fold.held_out[i] = samples[i].file_index == f;
      folds.push_back(std::move(fold));
    }
    return folds;
  }
  if (opt.folds == FoldKind::kInSample) {
    folds.push_back({"nothing (in-sample)", std::vector<bool>(samples.size(), true)});
    return folds;
  }
  const int n = opt.time_blocks;
  if (n < 2) return fail("eval-bake", "time folds need at least 2 blocks (time:N with N >= 2)");
  std::set<std::int64_t> times;
  for (const Sample& s : samples) {
    if (s.time_known) times.insert(s.time_unix_s);
  }
  if (times.size() < static_cast<std::size_t>(n)) {
    return fail("eval-bake", "time:" + std::to_string(n) + " folds need at least " + std::to_string(n) +
                                 " distinct scan times, the survey has " + std::to_string(times.size()));
  }
  const double t0 = static_cast<double>(*times.begin()), t1 = static_cast<double>(*times.rbegin()) + 1.0;
  for (int k = 0; k < n; ++k) {
    Fold fold{"time block " + std::to_string(k + 1) + "/" + std::to_string(n),
              std::vector<bool>(samples.size())};
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples[i].time_known) continue;  // rows without a time always train
      const int b = std::min(
          n - 1, static_cast<int>((static_cast<double>(samples[i].time_unix_s) - t0) / (t1 - t0) * n));
      fold.held_out[i] = b == k;
    }
    folds.push_back(std::move(fold));
  }
  return folds;
}

double idw(const std::vector<KrigingPoint>& pts, double x, double y, std::size_t k, double power) {
  std::vector<std::pair<double, double>> d;  // (distance², value)
  d.reserve(pts.size());
  for (const auto& p : pts)
    d.emplace_back((p.x_m - x) * (p.x_m - x) + (p.y_m - y) * (p.y_m - y), p.value_dbm);
  k = std::min(k, d.size());
  std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
  double sw = 0, sv = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double w = 1.0 / std::pow(std::max(std::sqrt(d[i].first), 1.0), power);
    sw += w;
    sv += w * d[i].second;
  }
  return sv / sw;
}

}  // namespace

namespace {

// Everything a fold trains, and the predictions it makes from it.
struct TrainedFold {
  NetworkSet nets;
  std::optional<BakedLayers> baked, baked_ap;
  std::optional<ScanModel> corrected;  // the bake's model: its device offsets
  ScanModel raw;                       // scan values without offsets: the baselines' data
};

const float* layer_values(const std::optional<BakedLayers>& layers, const std::string& key) {
  if (!layers) return nullptr;
  for (std::size_t l = 0; l < layers->layers.size(); ++l) {
    if (layers->layers[l].key == key) return layers->values(l);
  }
  return nullptr;
}

// The per-fold work of evaluate_bake: trains on `train`, scores on `test`, adds to the sums.
class FoldScorer {
 public:
  FoldScorer(const EvalOptions& opt, const BakeArea& area, const EnuFrame& frame,
             const std::optional<BakedLayers>& truth, const BakeOptions& bake)
      : opt_(opt),
        area_(area),
        frame_(frame),
        truth_(truth),
        bake_(bake),
        np_(opt.predictors.size()),
        pooled_(np_),
        banded_(np_),
        per_net_(np_),
        against_truth_(np_),
        truth_banded_(np_),
        truth_per_net_(np_),
        truth_by_level_(np_) {
    if (truth_) truth_frame_.emplace(truth_->origin);
    plain_ = bake_;
    plain_.scan.device_offsets = false;
    plain_.scan.non_detections = false;
    ap_max_ = bake_;
    ap_max_.method = BakeMethod::kGrid;
  }

  Result<TrainedFold> train(const std::string& fold, const Split& split) const {
    TrainedFold t;
    t.nets = group_networks(split.samples, opt_.pipeline.key, opt_.pipeline.filter);
    if (t.nets.networks.empty()) return t;
    if (wants("bake")) {
      auto b = bake_layers(split.samples, t.nets, area_, bake_);
      if (!b.ok()) return fail("eval-bake", fold + ": " + b.error().message());
      t.baked = std::move(b.value());
      t.corrected.emplace(fit_scan_model(split.samples, split.enu, t.nets, bake_));
    }
    if (wants("ap-max")) {
      auto b = bake_layers(split.samples, t.nets, area_, ap_max_);
      if (!b.ok()) return fail("eval-bake", fold + ": " + b.error().message());
      t.baked_ap = std::move(b.value());
    }
    t.raw = fit_scan_model(split.samples, split.enu, t.nets, plain_);
    return t;
  }

  // Scores every held-out scan (`scans` of `test_nets`) of a network the fold trained on;
  // returns how many.
  std::size_t score(const TrainedFold& t, const NetworkSet& test_nets, const ScanTable& scans) {
    std::size_t scored = 0;
    for (std::size_t tn = 0; tn < test_nets.networks.size(); ++tn) {
      const std::string& key = test_nets.networks[tn].key;
      const auto n = std::find_if(t.nets.networks.begin(), t.nets.networks.end(),
                                  [&](const Network& net) { return net.key == key; }) -
                     t.nets.networks.begin();
      if (n == static_cast<std::ptrdiff_t>(t.nets.networks.size())) continue;
      scored += score_network(t, static_cast<std::size_t>(n), key, scans, scans.heard[tn]);
    }
    return scored;
  }

  [[nodiscard]] std::size_t scored_total() const { return pooled_.empty() ? 0 : pooled_[0].n; }
  [[nodiscard]] bool truth_shares_a_network() const { return truth_shared_; }

  std::vector<PredictorScore> scores() const {
    std::vector<PredictorScore> out;
    for (std::size_t p = 0; p < np_; ++p) {
      PredictorScore s;
      s.name = opt_.predictors[p];
      s.pooled = pooled_[p].stats();
      s.vs_truth = against_truth_[p].stats();
      for (std::size_t b = 0; b < 3; ++b) s.by_distance[b] = banded_[p][b].stats();
      for (const auto& [k, a] : per_net_[p]) s.by_network[k] = a.stats();
      for (std::size_t b = 0; b < 3; ++b) s.vs_truth_by_distance[b] = truth_banded_[p][b].stats();
      for (const auto& [k, a] : truth_per_net_[p]) s.vs_truth_by_network[k] = a.stats();
      for (std::size_t b = 0; b < 4; ++b) s.vs_truth_by_level[b] = truth_by_level_[p][b].stats();
      out.push_back(std::move(s));
    }
    return out;
  }

 private:
  bool wants(const char* p) const {
    return std::find(opt_.predictors.begin(), opt_.predictors.end(), p) != opt_.predictors.end();
  }

  std::size_t score_network(const TrainedFold& t, std::size_t n, const std::string& key,
                            const ScanTable& scans, const std::vector<ScanValue>& heard) {
    const auto& det = t.raw.detections[n];
    if (det.size() < bake_.min_samples) return 0;
    const float* lb = layer_values(t.baked, key);
    const float* la = layer_values(t.baked_ap, key);
    const float* lt = layer_values(truth_, key);
    if ((wants("bake") && !lb) || (wants("ap-max") && !la) || (truth_ && !lt)) return 0;
    truth_shared_ = truth_shared_ || lt;
    const double mean = mean_value_dbm(det);
    std::optional<LocalKriging> kr;
    if (wants("kriging")) kr.emplace(network_field(t.raw, n, plain_));
    for (const ScanValue& v : heard) {
      const Scan& sc = scans.scans[v.scan];
      double near2 = std::numeric_limits<double>::infinity(), near_v = 0;
      for (const auto& p : det) {
        const double d2 = (p.x_m - sc.x_m) * (p.x_m - sc.x_m) + (p.y_m - sc.y_m) * (p.y_m - sc.y_m);
        if (d2 < near2) {
          near2 = d2;
          near_v = p.value_dbm;
        }
      }
      // The held-out phone's gain, where the training data measured it (same device name).
      double offset = 0;
      const std::string& dev = scans.devices[sc.device];
      for (std::size_t d = 0; t.corrected && d < t.corrected->table.devices.size(); ++d) {
        if (t.corrected->table.devices[d] == dev) offset = t.corrected->device_offset_db[d];
      }
      double truth_dbm = 0;
      if (truth_) {
        const glm::dvec3 q = truth_frame_->to_enu(frame_.to_geo({sc.x_m, sc.y_m, 0.0}));
        truth_dbm = sample_grid(truth_->grid, lt, q.x, q.y);
      }
      const double dist = std::sqrt(near2);
      const std::size_t band = dist < kEvalBandUpper_m[0] ? 0 : dist < kEvalBandUpper_m[1] ? 1 : 2;
      for (std::size_t p = 0; p < np_; ++p) {
        const std::string& name = opt_.predictors[p];
        double pred = 0, held_out_gain = 0;
        if (name == "bake") {
          pred = sample_grid(t.baked->grid, lb, sc.x_m, sc.y_m) + offset;
          held_out_gain = offset;
        } else if (name == "ap-max") {
          pred = sample_grid(t.baked_ap->grid, la, sc.x_m, sc.y_m);
        } else if (name == "idw") {
          pred = idw(det, sc.x_m, sc.y_m, 8, 2.0);
        } else if (name == "nearest") {
          pred = near_v;
        } else if (name == "mean") {
          pred = mean;
        } else if (name == "truth") {
          pred = truth_dbm;
        } else {
          pred = kr->at(sc.x_m, sc.y_m).mean_dbm;
        }
        if (truth_) {
          const double e = pred - held_out_gain - truth_dbm;
          against_truth_[p].add(e);
          truth_banded_[p][band].add(e);
          truth_per_net_[p][key].add(e);
          std::size_t level = 0;
          while (truth_dbm >= kEvalTruthLevelUpper_dbm[level]) ++level;
          truth_by_level_[p][level].add(e);
        }
        const double err = pred - v.dbm;
        pooled_[p].add(err);
        banded_[p][band].add(err);
        per_net_[p][key].add(err);
      }
    }
    return heard.size();
  }

  const EvalOptions& opt_;
  const BakeArea& area_;
  const EnuFrame& frame_;
  const std::optional<BakedLayers>& truth_;
  std::optional<EnuFrame> truth_frame_;
  BakeOptions bake_, plain_, ap_max_;
  std::size_t np_;
  std::vector<Accumulator> pooled_;
  std::vector<std::array<Accumulator, 3>> banded_;
  std::vector<std::map<std::string, Accumulator>> per_net_;
  std::vector<Accumulator> against_truth_;
  std::vector<std::array<Accumulator, 3>> truth_banded_;
  std::vector<std::map<std::string, Accumulator>> truth_per_net_;
  std::vector<std::array<Accumulator, 4>> truth_by_level_;
  bool truth_shared_ = false;
};

Result<std::optional<BakedLayers>> check_predictors(const EvalOptions& opt) {
  for (const auto& p : opt.predictors) {
    if (!kPredictors.count(p)) {
      return fail("eval-bake",
                  "unknown predictor '" + p + "' (known: bake, ap-max, idw, nearest, mean, kriging, truth)");
    }
  }
  if (opt.predictors.empty()) return fail("eval-bake", "no predictors to compare");
  const bool wants_truth =
      std::find(opt.predictors.begin(), opt.predictors.end(), "truth") != opt.predictors.end();
  if (wants_truth && !opt.truth) {
    return fail("eval-bake",
                "the truth predictor needs a ground-truth layers file (--truth, e.g. a simulated survey's "
                "truth.wfl)");
  }
  if (!opt.truth) return std::optional<BakedLayers>{};
  WIFIXR_TRY_ASSIGN(auto t, read_layers(*opt.truth));
  return std::optional<BakedLayers>{std::move(t)};
}

}  // namespace

Result<EvalReport> evaluate_bake(const std::vector<std::filesystem::path>& files, const EvalOptions& opt) {
  WIFIXR_TRY_ASSIGN(const auto truth, check_predictors(opt));
  if (files.empty()) return fail("eval-bake", "no survey files given");
  WIFIXR_TRY_ASSIGN(const auto survey, read_surveys(files, opt.pipeline.read));
  std::vector<Sample> samples = survey.samples;
  merge_duplicate_samples(samples);
  if (samples.empty()) return fail("eval-bake", "no usable WiFi samples in the survey files");
  WIFIXR_TRY_ASSIGN(const auto folds, make_folds(survey, samples, opt));

  const BakeArea area =
      opt.pipeline.area ? *opt.pipeline.area : area_around_samples(samples, opt.pipeline.margin_m);
  const EnuFrame frame(area.origin);
  const auto enu = samples_to_enu(samples, frame, opt.pipeline.bake.threads);
  BakeOptions bake = opt.pipeline.bake;
  bake.progress = nullptr;
  if (bake.file_devices.empty()) bake.file_devices = survey_devices(survey);
  FoldScorer scorer(opt, area, frame, truth, bake);

  EvalReport report;
  report.folds = opt.folds == FoldKind::kFile       ? "file"
                 : opt.folds == FoldKind::kInSample ? "in-sample"
                                                    : "time:" + std::to_string(opt.time_blocks);
  for (const Fold& fold : folds) {
    Split train, test;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (opt.folds == FoldKind::kInSample || !fold.held_out[i]) {
        train.samples.push_back(samples[i]);
        train.enu.push_back(enu[i]);
      }
      if (fold.held_out[i]) {
        test.samples.push_back(samples[i]);
        test.enu.push_back(enu[i]);
      }
    }
    FoldSummary fs{fold.name, train.samples.size(), 0, 0};
    if (train.samples.empty() || test.samples.empty()) {
      report.notes.push_back(fold.name + ": nothing to " + (train.samples.empty() ? "train on" : "predict"));
      report.fold_summaries.push_back(fs);
      continue;
    }
    const NetworkSet test_nets = group_networks(test.samples, opt.pipeline.key, NetworkFilter{});
    const ScanTable test_scans = build_scans(test.samples, test.enu, test_nets, bake.file_devices);
    fs.held_out_scans = test_scans.scans.size();
    WIFIXR_TRY_ASSIGN(const auto trained, scorer.train(fold.name, train));
    if (trained.nets.networks.empty()) {
      report.notes.push_back(fold.name + ": no network left in the training files after the filters");
      report.fold_summaries.push_back(fs);
      continue;
    }
    fs.scored = scorer.score(trained, test_nets, test_scans);
    report.fold_summaries.push_back(fs);
  }
  if (scorer.scored_total() == 0) {
    return fail(
        "eval-bake",
        "nothing to score: no held-out scan heard a network that the training files also heard (with at "
        "least " +
            std::to_string(bake.min_samples) + " training scans); the files share no network?");
  }
  if (truth && !scorer.truth_shares_a_network()) {
    return fail("eval-bake",
                opt.truth->string() +
                    ": no layer of the truth file has the key of a network the survey heard (keys "
                    "are ssid/chN with --key ssid+channel)");
  }
  report.scores = scorer.scores();
  return report;
}

std::string format_eval(const EvalReport& r) {
  std::string out;
  char buf[256];
  std::size_t scored = 0;
  for (const auto& f : r.fold_summaries) scored += f.scored;
  std::snprintf(buf, sizeof buf,
                "hold-out evaluation, folds by %s: %zu folds, %zu held-out network scans scored\n",
                r.folds.c_str(), r.fold_summaries.size(), scored);
  out += buf;
  for (const auto& f : r.fold_summaries) {
    std::snprintf(buf, sizeof buf, "  held out %-28s %7zu training rows, %5zu scans, %6zu scored\n",
                  f.held_out.c_str(), f.training_rows, f.held_out_scans, f.scored);
    out += buf;
  }
  for (const auto& n : r.notes) out += "  note: " + n + "\n";
  const bool with_truth = !r.scores.empty() && r.scores[0].vs_truth.n > 0;
  out +=
      "predictor      n      RMSE dB  MAE dB  bias dB | RMSE by distance to training data: 0-10 m  10-30 m  "
      ">30 m";
  out += with_truth ? " | against the truth: RMSE dB  bias dB\n" : "\n";
  for (const auto& s : r.scores) {
    std::snprintf(buf, sizeof buf, "%-10s %7zu %9.2f %7.2f %+8.2f |", s.name.c_str(), s.pooled.n,
                  s.pooled.rmse_db, s.pooled.mae_db, s.pooled.bias_db);
    out += buf;
    for (const auto& b : s.by_distance) {
      std::snprintf(buf, sizeof buf, "  %6.2f (%zu)", b.rmse_db, b.n);
      out += buf;
    }
    if (with_truth) {
      std::snprintf(buf, sizeof buf, " | %8.2f %+8.2f", s.vs_truth.rmse_db, s.vs_truth.bias_db);
      out += buf;
    }
    out += "\n";
  }
  if (!r.scores.empty()) {
    out += "per network (" + r.scores[0].name + "): n, RMSE dB, bias dB";
    for (std::size_t p = 1; p < r.scores.size(); ++p) out += "; " + r.scores[p].name + " RMSE";
    out += "\n";
    for (const auto& [key, st] : r.scores[0].by_network) {
      std::snprintf(buf, sizeof buf, "  %-32s %6zu %7.2f %+7.2f", key.c_str(), st.n, st.rmse_db, st.bias_db);
      out += buf;
      for (std::size_t p = 1; p < r.scores.size(); ++p) {
        std::snprintf(buf, sizeof buf, "  %6.2f", r.scores[p].by_network.at(key).rmse_db);
        out += buf;
      }
      out += "\n";
    }
  }
  if (with_truth) {
    // One line per predictor: its RMSE / bias (n) in each band of `bands`.
    const auto band_table = [&](const char* title, auto bands) {
      out += title;
      for (const auto& s : r.scores) {
        std::snprintf(buf, sizeof buf, "  %-10s", s.name.c_str());
        out += buf;
        for (const auto& b : bands(s)) {
          std::snprintf(buf, sizeof buf, "  %6.2f / %+6.2f (%zu)", b.rmse_db, b.bias_db, b.n);
          out += buf;
        }
        out += "\n";
      }
    };
    band_table(
        "against the truth by distance to training data (0-10 m, 10-30 m, >30 m): RMSE / bias dB\n",
        [](const auto& s) -> const auto& { return s.vs_truth_by_distance; });
    band_table(
        "against the truth by the truth's level (< -85, -85..-75, -75..-65, >= -65 dBm): RMSE / bias dB\n",
        [](const auto& s) -> const auto& { return s.vs_truth_by_level; });
    out += "against the truth per network: n; RMSE / bias dB per predictor (";
    for (std::size_t p = 0; p < r.scores.size(); ++p) out += (p ? ", " : "") + r.scores[p].name;
    out += ")\n";
    for (const auto& [key, st] : r.scores[0].vs_truth_by_network) {
      std::snprintf(buf, sizeof buf, "  %-32s %6zu", key.c_str(), st.n);
      out += buf;
      for (const auto& s : r.scores) {
        const auto& t = s.vs_truth_by_network.at(key);
        std::snprintf(buf, sizeof buf, "  %5.2f / %+5.2f", t.rmse_db, t.bias_db);
        out += buf;
      }
      out += "\n";
    }
  }
  return out;
}

std::string eval_json(const EvalReport& r) {
  auto stats = [](const ErrorStats& s) {
    return nlohmann::json{{"n", s.n}, {"rmse_db", s.rmse_db}, {"mae_db", s.mae_db}, {"bias_db", s.bias_db}};
  };
  nlohmann::json j;
  j["folds"] = r.folds;
  j["fold_summaries"] = nlohmann::json::array();
  for (const auto& f : r.fold_summaries) {
    j["fold_summaries"].push_back({{"held_out", f.held_out},
                                   {"training_rows", f.training_rows},
                                   {"held_out_scans", f.held_out_scans},
                                   {"scored", f.scored}});
  }
  j["predictors"] = nlohmann::json::array();
  for (const auto& s : r.scores) {
    nlohmann::json p{{"name", s.name}, {"pooled", stats(s.pooled)}};
    p["by_distance"] = {{"0-10m", stats(s.by_distance[0])},
                        {"10-30m", stats(s.by_distance[1])},
                        {">30m", stats(s.by_distance[2])}};
    p["by_network"] = nlohmann::json::object();
    for (const auto& [k, st] : s.by_network) p["by_network"][k] = stats(st);
    if (s.vs_truth.n > 0) {
      p["vs_truth"] = stats(s.vs_truth);
      p["vs_truth_by_distance"] = {{"0-10m", stats(s.vs_truth_by_distance[0])},
                                   {"10-30m", stats(s.vs_truth_by_distance[1])},
                                   {">30m", stats(s.vs_truth_by_distance[2])}};
      p["vs_truth_by_network"] = nlohmann::json::object();
      for (const auto& [k, st] : s.vs_truth_by_network) p["vs_truth_by_network"][k] = stats(st);
      p["vs_truth_by_level"] = {{"<-85dBm", stats(s.vs_truth_by_level[0])},
                                {"-85..-75dBm", stats(s.vs_truth_by_level[1])},
                                {"-75..-65dBm", stats(s.vs_truth_by_level[2])},
                                {">=-65dBm", stats(s.vs_truth_by_level[3])}};
    }
    j["predictors"].push_back(std::move(p));
  }
  j["notes"] = r.notes;
  return j.dump(2) + "\n";
}

}  // namespace wifixr::assets
