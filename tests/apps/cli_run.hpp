#pragma once
// Runs the real `tandem` binary (TANDEM_BINARY) as a user would: its output (stdout and
// stderr together) and exit code.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace tandem::cli_test {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline CliRun tandem(const std::string& args) {
  const std::string command = std::string(TANDEM_BINARY) + " " + args + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace tandem::cli_test
