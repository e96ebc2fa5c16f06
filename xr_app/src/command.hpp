// @brief Subcommand registry: each cmd_*.cpp registers itself, main.cpp stays untouched.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wifixr::app {

/// Exit codes of every subcommand: 0 success, 1 failure (message printed), 2 usage error.
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

/// One subcommand. `add` declares its options on `sub` and returns the action that runs after
/// parsing (the action prints its own error messages and returns an ExitCode).
struct CommandSpec {
  std::string name;
  std::string description;
  std::function<std::function<int()>(CLI::App& sub)> add;
};

std::vector<CommandSpec>& command_registry();

/// The action when no subcommand is given (the walkthrough); its options sit on the top level.
CommandSpec*& default_command();

struct CommandRegistrar {
  explicit CommandRegistrar(CommandSpec spec) { command_registry().push_back(std::move(spec)); }
};

struct DefaultCommandRegistrar {
  explicit DefaultCommandRegistrar(CommandSpec& spec) { default_command() = &spec; }
};

/// Print "wifixr: <message>" to stderr and return kExitFailure. Control characters in the
/// message (which may quote an input) are shown as '?', so an input cannot drive the terminal.
int report_failure(const std::string& message);

/// Prints "wifixr <command>: <message>" (control characters shown as '?') and returns kExitUsage.
int report_usage(const std::string& command, const std::string& message);

/// Routes std::cout and std::cerr through a filter that shows control characters other than
/// newline and tab as '?': messages and listings quote inputs (file names, SSIDs, option
/// values), and an escape sequence in one must not drive the user's terminal. Called by main().
void filter_control_characters();

/// The one way options' numbers are read (issue 22): the whole of `text` (surrounding blanks
/// allowed) as a decimal or exponent number, and finite. "nan", "inf", "1e999", "3x" and ""
/// give nullopt. Used by the CLI11 check that main.cpp puts on every floating-point option and
/// by the commands' own list parsers ("x,y,z").
std::optional<double> parse_finite_number(std::string_view text);

/// "a,b,c": between `min_n` and `max_n` numbers separated by commas, each parse_finite_number().
std::optional<std::vector<double>> parse_number_list(std::string_view text, std::size_t min_n,
                                                     std::size_t max_n);

/// Walks `app` and its subcommands and adds, to every option CLI11 reads as a number, a check
/// that names the option: floating-point options must be parse_finite_number(); unsigned ones
/// must not be negative (CLI11 would wrap "-1" to 2^64-1). Called once by main() after every
/// command declared its options.
void require_sane_numbers(CLI::App& app);

}  // namespace wifixr::app
