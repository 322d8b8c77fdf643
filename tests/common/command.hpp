#pragma once
// Running a shell command from a test: its exit code and its output (stdout and stderr together).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace rcbf::testing {

struct CommandOutput {
  int code = -1;     // exit code; -1 if the command could not be started or did not exit normally
  std::string text;  // stdout and stderr
};

// Runs `command 2>&1` through the shell.
inline CommandOutput runCommand(const std::string& command) {
  CommandOutput o;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) o.text += buf.data();
  const int status = pclose(p);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

}  // namespace rcbf::testing
