/// @brief Runs a shell command line for end-to-end tests: exit code and combined stdout+stderr.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace wifixr::test {

struct CommandRun {
  int exit_code = -1;  ///< -1 when the command could not start or was killed by a signal
  std::string output;  ///< stdout and stderr, interleaved as written
};

inline CommandRun run_command(const std::string& command_line) {
  CommandRun r;
  FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace wifixr::test
