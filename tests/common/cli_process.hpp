// Runs the `overtake` executable as a user would, from the source folder, and collects its exit
// status and output (stdout and stderr together). A time limit kills a hanging command: a hang
// is a failed test, not a stuck one.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace overtake::testing {

struct CliResult {
  int status = -1;  ///< exit status; -1 when killed by a signal (a crash, or the time limit)
  std::string output;
};

/// `overtake ARGS` under bash, after the shell commands `prefix` (a ulimit, say).
inline CliResult run_overtake(const std::string& args, const std::string& prefix = "", int time_limit_s = 120) {
  const std::string cmd = "cd " + std::string(OVERTAKE_SOURCE_DIR) + " && bash -c '" + prefix + " exec timeout -s KILL " +
                          std::to_string(time_limit_s) + " " + OVERTAKE_BINARY + " " + args + "' 2>&1";
  CliResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace overtake::testing
