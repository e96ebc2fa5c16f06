// @brief Subcommand registry: each cmd_*.cpp registers itself, main.cpp stays untouched.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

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

/// Print "wifixr: <message>" to stderr and return kExitFailure.
int report_failure(const std::string& message);

}  // namespace wifixr::app
