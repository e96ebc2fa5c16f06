// @brief The subcommand registry and the shared failure report.
#include "command.hpp"

#include <cmath>
#include <iostream>
#include <streambuf>

#include "common/parse.hpp"

namespace wifixr::app {

std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

CommandSpec*& default_command() {
  static CommandSpec* spec = nullptr;
  return spec;
}

namespace {

std::string printable(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    out += (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f ? '?' : ch;
  }
  return out;
}

// Passes text on to `to` with control characters (but newline and tab) replaced by '?'.
class PrintableBuf : public std::streambuf {
 public:
  explicit PrintableBuf(std::streambuf* to) : to_(to) {}

 protected:
  int_type overflow(int_type ch) override {
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    return to_->sputc(clean(traits_type::to_char_type(ch)));
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i)
      if (traits_type::eq_int_type(to_->sputc(clean(s[i])), traits_type::eof())) return i;
    return n;
  }
  int sync() override { return to_->pubsync(); }

 private:
  static char clean(char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f ? '?' : ch;
  }
  std::streambuf* to_;
};

}  // namespace

void filter_control_characters() {
  // Never destroyed: the standard streams are flushed at exit after function-local statics are
  // gone (a static buffer here was used after its destruction, caught by ASan).
  static auto* out = new PrintableBuf(std::cout.rdbuf());
  static auto* err = new PrintableBuf(std::cerr.rdbuf());
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
}

int report_failure(const std::string& message) {
  std::cerr << "wifixr: " << printable(message) << "\n";
  return kExitFailure;
}

int report_usage(const std::string& command, const std::string& message) {
  std::cerr << "wifixr " << command << ": " << printable(message) << "\n";
  return kExitUsage;
}

std::optional<double> parse_finite_number(std::string_view text) {
  const auto v = parse_number<double>(text);
  if (!v) return std::nullopt;
  return *v;
}

std::optional<std::vector<double>> parse_number_list(std::string_view text, std::size_t min_n,
                                                     std::size_t max_n) {
  std::vector<double> out;
  for (;;) {
    const auto comma = text.find(',');
    auto v = parse_finite_number(text.substr(0, comma));
    if (!v) return std::nullopt;
    out.push_back(*v);
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  if (out.size() < min_n || out.size() > max_n) return std::nullopt;
  return out;
}

void require_sane_numbers(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    // CLI11 appends its validators' descriptions ("FLOAT:FLOAT in [1 - 170]"); none is shown for ours.
    if (type.starts_with("FLOAT")) {
      opt->check(CLI::Validator(
          [](std::string& v) -> std::string {
            return parse_finite_number(v) ? std::string()
                                          : "expected a finite number, got '" + printable(v) + "'";
          },
          ""));
    } else if (type.starts_with("UINT")) {
      opt->check(CLI::Validator(
          [](std::string& v) -> std::string {
            return trim_blanks(v).starts_with("-") ? "must not be negative, got '" + printable(v) + "'"
                                                   : std::string();
          },
          ""));
    }
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_sane_numbers(*sub);
}

}  // namespace wifixr::app
