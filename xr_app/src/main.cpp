// @brief wifixr command line: dispatches to the registered subcommands.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "command.hpp"

int main(int argc, char** argv) {
  using namespace wifixr::app;
  filter_control_characters();
  CLI::App app{"wifixr: see a campus's WiFi as PTF-shaded isosurfaces, in VR or on the desktop"};
  app.require_subcommand(0, 1);
  std::function<int()> default_action;
  if (default_command()) default_action = default_command()->add(app);
  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (auto& spec : registry) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    actions.emplace_back(sub, spec.add(*sub));
  }
  require_sane_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  try {
    for (auto& [sub, action] : actions) {
      if (sub->parsed()) return action();
    }
    if (default_action) return default_action();
  } catch (const std::bad_alloc&) {
    return report_failure("out of memory: the inputs or options ask for more memory than this machine has");
  } catch (const std::exception& e) {
    return report_failure(e.what());
  }
  return kExitUsage;
}
