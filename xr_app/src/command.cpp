// @brief The subcommand registry and the shared failure report.
#include "command.hpp"

#include <iostream>

namespace wifixr::app {

std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

CommandSpec*& default_command() {
  static CommandSpec* spec = nullptr;
  return spec;
}

int report_failure(const std::string& message) {
  std::cerr << "wifixr: " << message << "\n";
  return kExitFailure;
}

}  // namespace wifixr::app
