// @brief `wifixr survey-info FILES...`: read WiGLE/Kismet survey files and print what is in them.
#include <cstdio>
#include <iostream>

#include "assets/survey/networks.hpp"
#include "assets/survey/wigle_reader.hpp"
#include "command.hpp"
#include "survey_cli.hpp"

namespace wifixr::app {
namespace {

struct Args {
  std::vector<std::string> files;
  double max_accuracy_m = 25.0;
  std::string octal = "auto";
  std::string key = "ssid+channel";
  std::size_t list = 20;
};

// Network keys are raw SSID bytes: show control characters escaped so the table stays aligned.
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c < 0x20 || c == 0x7F) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

int run(const Args& a) {
  assets::SurveyReadOptions opt;
  if (!(a.max_accuracy_m > 0)) {
    std::cerr << "wifixr survey-info: --max-accuracy must be > 0\n";
    return kExitUsage;
  }
  opt.max_accuracy_m = a.max_accuracy_m;
  if (a.octal == "auto") {
    opt.octal_escapes = assets::OctalEscapes::kAuto;
  } else if (a.octal == "always") {
    opt.octal_escapes = assets::OctalEscapes::kAlways;
  } else if (a.octal == "never") {
    opt.octal_escapes = assets::OctalEscapes::kNever;
  } else {
    std::cerr << "wifixr survey-info: --octal expects auto, always or never\n";
    return kExitUsage;
  }
  auto key = assets::parse_network_key(a.key);
  if (!key) {
    std::cerr << "wifixr survey-info: --key expects ssid, ssid+channel or bssid\n";
    return kExitUsage;
  }
  std::vector<std::filesystem::path> paths(a.files.begin(), a.files.end());
  auto survey = assets::read_surveys(paths, opt);
  if (!survey.ok()) return report_failure(survey.error().message());
  std::cout << assets::format_summary(survey.value());
  if (survey->samples.empty()) return report_failure("no usable WiFi samples in these files");
  const auto nets = assets::group_networks(survey->samples, *key, {});
  // Same count as the summary's "networks (ssid+channel)" line under the default key.
  std::printf("networks by %s: %zu (largest first)\n", std::string(assets::network_key_name(*key)).c_str(),
              nets.networks.size());
  for (std::size_t i = 0; i < nets.networks.size() && i < a.list; ++i) {
    const auto& n = nets.networks[i];
    std::printf("  %-32s %2zu BSSID(s) %-7s ch %-3s %-7s %8zu samples\n", printable(n.key).c_str(),
                n.access_points.size(), std::string(assets::band_name(n.band)).c_str(),
                channel_label(n.channel).c_str(), std::string(assets::security_name(n.security)).c_str(),
                n.sample_count);
  }
  if (nets.networks.size() > a.list) std::printf("  ... %zu more\n", nets.networks.size() - a.list);
  return kExitOk;
}

const CommandRegistrar kRegistrar{CommandSpec{
    "survey-info", "Summarise WiGLE 1.4/1.6 or Kismet survey CSV files (rows, rejections, networks, extent)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<Args>();
      sub.add_option("files", args->files, "Survey CSV files")->required();
      sub.add_option("--max-accuracy", args->max_accuracy_m,
                     "Drop samples with GPS accuracy worse than this, metres")
          ->capture_default_str();
      sub.add_option("--octal", args->octal,
                     "Decode backslash-octal SSID escapes: auto (Kismet files), always, never")
          ->capture_default_str();
      sub.add_option("--key", args->key, "Network grouping: ssid, ssid+channel, bssid")
          ->capture_default_str();
      sub.add_option("--list", args->list, "How many networks to list")->capture_default_str();
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace wifixr::app
