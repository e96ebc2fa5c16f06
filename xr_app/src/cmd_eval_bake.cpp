// @brief `wifixr eval-bake FILES...`: hold-out error of the bake against simple baselines.
#include <iostream>

#include "assets/bake/evaluate.hpp"
#include "command.hpp"
#include "common/atomic_file.hpp"
#include "common/parse.hpp"
#include "survey_cli.hpp"

namespace wifixr::app {
namespace {

struct Args {
  std::vector<std::string> files;
  std::string folds = "file";
  std::string predictors = "bake,idw,nearest,mean,kriging";
  std::string json;
  std::string truth;
  BakeArgs bake;
};

Result<assets::EvalOptions> to_eval_options(const Args& a) {
  assets::EvalOptions o;
  WIFIXR_TRY_ASSIGN(o.pipeline, to_pipeline_options(a.bake));
  if (a.folds == "file") {
    o.folds = assets::FoldKind::kFile;
  } else if (a.folds == "in-sample") {
    o.folds = assets::FoldKind::kInSample;
  } else if (a.folds.rfind("time:", 0) == 0) {
    const auto blocks = parse_number<int>(a.folds.substr(5), "--folds", {.trim = false, .plus = false});
    if (!blocks || *blocks < 2 || *blocks > 1000) {
      return fail("--folds", "time:N needs a whole number of blocks N from 2 to 1000, got '" + a.folds + "'");
    }
    o.folds = assets::FoldKind::kTime;
    o.time_blocks = *blocks;
  } else {
    return fail("--folds", "expected file, time:N or in-sample, got '" + a.folds + "'");
  }
  o.predictors.clear();
  std::size_t start = 0;
  while (start <= a.predictors.size()) {
    const std::size_t comma = std::min(a.predictors.find(',', start), a.predictors.size());
    const std::string name = a.predictors.substr(start, comma - start);
    if (!name.empty()) o.predictors.push_back(name);
    start = comma + 1;
  }
  if (o.predictors.empty()) return fail("--predictors", "name at least one predictor");
  if (!a.truth.empty()) o.truth = a.truth;
  return o;
}

int run(const Args& a) {
  auto opt = to_eval_options(a);
  if (!opt.ok()) {
    std::cerr << "wifixr eval-bake: " << opt.error().message() << "\n";
    return kExitUsage;
  }
  std::vector<std::filesystem::path> files(a.files.begin(), a.files.end());
  if (files.empty()) {
    std::cerr << "wifixr eval-bake: give the survey files to evaluate on (at least two for --folds file)\n";
    return kExitUsage;
  }
  auto report = assets::evaluate_bake(files, opt.value());
  if (!report.ok()) return report_failure(report.error().message());
  std::cout << assets::format_eval(report.value());
  if (!a.json.empty()) {
    auto st = write_file_atomic(a.json, assets::eval_json(report.value()));
    if (!st.ok()) return report_failure(st.error().message());
    std::cout << "wrote " << a.json << "\n";
  }
  return kExitOk;
}

const CommandRegistrar kRegistrar{CommandSpec{
    "eval-bake",
    "Hold-out error of the bake against IDW, nearest neighbour, the mean and kriging (docs/SURVEY.md)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<Args>();
      sub.add_option("files", args->files, "Survey CSV files (WiGLE 1.4/1.6, Kismet export)");
      sub.add_option("--folds", args->folds,
                     "file (leave one file out), time:N (N time blocks) or in-sample (train and predict on "
                     "everything: the layers against their own data)")
          ->capture_default_str();
      sub.add_option(
             "--predictors", args->predictors,
             "Comma-separated: bake, ap-max (the per-AP thin-plate bake; slow), idw, nearest, mean, kriging, "
             "truth (the --truth layers as a predictor: the floor the scans' noise sets)")
          ->capture_default_str();
      sub.add_option(
          "--truth", args->truth,
          "Ground-truth layers (simulate-survey's truth.wfl): score every predictor against it too");
      sub.add_option("--json", args->json, "Also write the figures as JSON to this file");
      add_bake_options(sub, args->bake);
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace wifixr::app
