// Runs the hernav binary as a user would, for the tests of the command line: its exit code and
// everything it printed (stdout and stderr together).
#pragma once
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hernav::test {

struct CommandRun {
  int exit_code;
  std::string out;  // stdout and stderr together
};

// Runs a shell command line: its exit code and everything it printed.
inline CommandRun run_command(const std::string& command_line) {
  CommandRun run{-1, ""};
  FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.out += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// `env` ("NAME=value ...") is set for this run only.
inline CommandRun hernav(const std::string& args, const std::string& env = "") {
  return run_command((env.empty() ? "" : "env " + env + " ") + std::string(HERNAV_BINARY) + " " + args);
}

}  // namespace hernav::test
