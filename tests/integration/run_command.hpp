#pragma once
// Runs a shell command for the end-to-end tests: its exit code and its stdout and stderr together.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace tensegrone::testing {

struct CommandRun {
  int code = -1;       ///< exit code; -1 when the command did not exit normally
  std::string output;  ///< stdout and stderr together
};

inline CommandRun runCommand(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  CommandRun r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = p ? pclose(p) : -1;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace tensegrone::testing
