#pragma once
// Runs a shell command for a test and returns what it printed on stdout with
// its exit status (stderr goes wherever the command sends it).

#include <sys/wait.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace windbob::testing {

struct CommandResult {
  int exit_status = -1;
  std::string out;
};

inline CommandResult run_capturing_stdout(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start: " + cmd);
  CommandResult r;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace windbob::testing
