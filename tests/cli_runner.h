#pragma once
// Runs the `handover` program (HANDOVER_CLI, set by CMake) with arguments: its exit code and its output
// (stdout and stderr together).
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace handover::testing {

struct CliResult {
  int code;
  std::string out;
};

inline CliResult runCli(const std::string& args) {
  const std::string cmd = std::string(HANDOVER_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace handover::testing
