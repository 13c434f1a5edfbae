#pragma once
// Runs jobs as child processes of this program (`tandem <args>`), a few at a time, so
// that one crash or leak cannot spoil the others and each one's peak memory is
// measured. The bench runs a scenario per process; a sweep a rehearsal per process.

#include <sys/resource.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tandem::apps {

struct ProcessJob {
  std::vector<std::string> args;  ///< after the program's own path
  std::filesystem::path log;      ///< stdout and stderr go here
};

struct ProcessEnd {
  int status = 0;  ///< as waitpid reports it; 127 << 8 when the process could not start
  rusage usage{};
};

/// Runs every job, `jobs` at a time (at least 1), calling `done(index, end)` as each
/// ends, in the order they end.
void run_processes(const std::vector<ProcessJob>& all, int jobs,
                   const std::function<void(std::size_t, const ProcessEnd&)>& done);

/// Creates `dir` and removes the `result` file an earlier run left there: it must not
/// stand in for one this run lost. False, having said why on stdout, when it cannot.
[[nodiscard]] bool fresh_directory(const std::filesystem::path& dir, const char* result);

/// A progress bar on stderr: "[####....] 3/15 last".
void progress(std::size_t done, std::size_t total, const std::string& last);

/// "exited 3", "killed by signal 11".
[[nodiscard]] std::string describe_status(int status);

}  // namespace tandem::apps
