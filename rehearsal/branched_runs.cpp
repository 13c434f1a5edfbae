#include "rehearsal/branched_runs.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "rehearsal/shared_prefix.hpp"
#include "rehearsal/tree_tape.hpp"

namespace tandem::rehearsal {
namespace {

SweepRun failed_run(const Scenario& s, int k, const std::string& why) {
  return {s.seed + static_cast<std::uint64_t>(k), k > 0, false, why};
}

// The variant's run from the start, here, as the campaign ran every run before; its
// steps that ticked trees into `steps`.
SweepRun rehearse_alone(const Scenario& s, const site::Site& site,
                        const std::vector<TreeSource>& trees, int k, bool until_unsafe,
                        std::size_t& steps) {
  try {
    const JudgedRun run = rehearse_judged(s, site, trees, k, until_unsafe);
    steps = run.result.tick_steps;
    return run.run;
  } catch (const std::exception& e) {
    steps = 0;
    return failed_run(s, k, e.what());
  }
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

std::string read_all(int fd) {
  std::string out;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return out;
    out.append(buffer, static_cast<std::size_t>(n));
  }
}

// In a forked child: the run, judged, to the parent, and nothing else of this process.
[[noreturn]] void report_and_exit(int fd, const SweepRun& run, std::size_t steps) {
  write_all(
      fd,
      nlohmann::json{{"success", run.success}, {"reason", run.reason}, {"steps", steps}}.dump());
  ::close(fd);
  ::_exit(0);
}

// fork(2) copies only the calling thread: a process with others (a lock one of them
// holds stays held in the child) does not branch.
bool single_threaded() {
  std::error_code error;
  std::size_t threads = 0;
  for (auto it = std::filesystem::directory_iterator("/proc/self/task", error);
       !error && it != std::filesystem::directory_iterator(); it.increment(error))
    ++threads;
  return !error && threads == 1;
}

}  // namespace

BranchedRuns rehearse_branched(const Scenario& s, const site::Site& site,
                               const std::vector<TreeSource>& plan,
                               const std::vector<std::vector<TreeSource>>& variants, int k,
                               bool until_unsafe) {
  BranchedRuns out;
  out.variants.resize(variants.size());
  out.steps.assign(variants.size(), 0);
  out.shared_steps.assign(variants.size(), 0);
  RehearsalOptions options = sweep_run_options(s, site, k, until_unsafe);
  TreeTape tape;
  options.record_tape = &tape;
  // The plan's run, recorded. An error there (its trees do not load) leaves nothing to
  // share: it reaches the caller as rehearse_judged's would.
  out.plan = judge_run(s, k, options, rehearse(site, plan, options));
  if (tape.steps.empty() || !single_threaded()) {
    for (std::size_t i = 0; i < variants.size(); ++i)
      out.variants[i] = rehearse_alone(s, site, variants[i], k, until_unsafe, out.steps[i]);
    out.rerun = static_cast<int>(variants.size());
    return out;
  }
  // Where each variant parts from it. One that never does still goes on alone from the
  // last step, so that everything after it is its own run's.
  options.record_tape = nullptr;
  std::vector<std::size_t> at(variants.size());
  for (std::size_t i = 0; i < variants.size(); ++i) {
    at[i] = std::min(first_difference(tape, site, variants[i], options), tape.steps.size() - 1);
    out.shared_steps[i] = at[i];
  }
  std::vector<std::size_t> order(variants.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return at[a] < at[b]; });

  // The plan's run again, forking at each variant's step.
  std::size_t next = 0;
  int report_fd = -1;  // set in a child
  std::vector<bool> reported(variants.size(), false);
  options.branch_tape = &tape;
  options.branch = [&](std::size_t step) -> const std::vector<TreeSource>* {
    while (next < order.size() && at[order[next]] == step) {
      const std::size_t i = order[next++];
      int fds[2];
      if (::pipe(fds) != 0) continue;  // rehearsed alone below
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::close(fds[0]);
        report_fd = fds[1];
        return &variants[i];
      }
      ::close(fds[1]);
      if (pid < 0) {
        ::close(fds[0]);
        continue;
      }
      const std::string text = read_all(fds[0]);
      ::close(fds[0]);
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && j.is_object() &&
          j.value("success", nlohmann::json()).is_boolean() &&
          j.value("reason", nlohmann::json()).is_string() &&
          j.value("steps", nlohmann::json()).is_number_unsigned()) {
        out.steps[i] = j.at("steps").get<std::size_t>();
        out.variants[i] = {options.seed, k > 0, j.at("success").get<bool>(),
                           j.at("reason").get<std::string>()};
        reported[i] = true;
      }
    }
    return nullptr;
  };
  try {
    const JudgedRun run = judge_run(s, k, options, rehearse(site, plan, options));
    if (report_fd >= 0) report_and_exit(report_fd, run.run, run.result.tick_steps);
  } catch (const std::exception& e) {
    if (report_fd >= 0) report_and_exit(report_fd, failed_run(s, k, e.what()), 0);
    // The repeat went otherwise than the recorded run: share nothing.
    std::fill(reported.begin(), reported.end(), false);
    std::fprintf(stderr, "shared runs: %s; each variant rehearsed from the start\n", e.what());
  }
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (reported[i]) continue;
    out.variants[i] = rehearse_alone(s, site, variants[i], k, until_unsafe, out.steps[i]);
    out.shared_steps[i] = 0;
    ++out.rerun;
  }
  return out;
}

}  // namespace tandem::rehearsal
