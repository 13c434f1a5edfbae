// tandem bench [DIR] [-o OUT] [--jobs N] [--planner offline]
// Runs every scenario under DIR (its single/, coordinated/ and broken/ folders), each
// as its own `tandem scenario` process so one crash or leak cannot spoil the others
// and each rehearsal's peak memory is measured; writes the paper's Table II.

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include <fcntl.h>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "common/file_io.hpp"
#include "rehearsal/bench_table.hpp"

extern char** environ;

namespace tandem::apps {
namespace {

struct BenchOptions {
  std::string dir = "scenarios";
  std::string out = "out/bench";
  std::string planner = "offline";
  int jobs = 0;
};

struct Job {
  std::filesystem::path file, out;
  pid_t pid = 0;
};

std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const char* sub : {"single", "coordinated", "broken"}) {
    const std::filesystem::path d = dir / sub;
    if (!std::filesystem::is_directory(d)) continue;
    for (const auto& e : std::filesystem::directory_iterator(d)) {
      if (e.path().extension() == ".json") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

pid_t spawn(const Job& job) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<std::string> args = {self, "scenario", job.file.string(), "-o", job.out.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (job.out / "log.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

void progress(std::size_t done, std::size_t total, const std::string& last) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu %-40s", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, last.c_str());
  if (!isatty(2) || done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

// The outcome a scenario process left, with its peak memory; a stand-in naming the
// failure when it left none (it crashed, or the file does not load).
nlohmann::json collect(const Job& job, int status, const rusage& usage) {
  nlohmann::json o;
  const auto text = common::read_text_file(job.out / "outcome.json");
  if (text) {
    try {
      o = nlohmann::json::parse(*text);
    } catch (const nlohmann::json::exception&) {
      o = nullptr;
    }
  }
  if (!o.is_object()) {
    const std::string how = WIFSIGNALED(status)
                                ? "killed by signal " + std::to_string(WTERMSIG(status))
                                : "exited " + std::to_string(WEXITSTATUS(status));
    o = {{"id", job.file.stem().string()},
         {"category", job.file.parent_path().filename().string()},
         {"success", false},
         {"reason", "the scenario process " + how + " without an outcome; see " +
                        (job.out / "log.txt").string()},
         {"plan", nlohmann::json::object()}};
  }
  o["peak_rss_mb"] = usage.ru_maxrss / 1024.0;  // Linux reports KiB
  o["file"] = job.file.string();
  return o;
}

int run(const BenchOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::filesystem::path> files = scenario_files(o.dir);
  if (files.empty()) {
    std::cout << o.dir << ": error: no scenario files under single/, coordinated/ or broken/\n";
    return kUsage;
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<Job> queue;
  for (const auto& f : files) {
    Job j{f, std::filesystem::path(o.out) / f.parent_path().filename() / f.stem(), 0};
    std::error_code ec;
    std::filesystem::create_directories(j.out, ec);
    // An outcome left by an earlier run must not stand in for one this run lost.
    if (!ec) std::filesystem::remove(j.out / "outcome.json", ec);
    if (ec) {
      std::cout << j.out.string() << ": error: cannot create the directory\n";
      return kUsage;
    }
    queue.push_back(j);
  }
  std::map<pid_t, Job> running;
  std::vector<nlohmann::json> outcomes;
  std::size_t next = 0;
  progress(0, queue.size(), "");
  while (outcomes.size() < queue.size()) {
    while (running.size() < static_cast<std::size_t>(jobs) && next < queue.size()) {
      Job& j = queue[next++];
      j.pid = spawn(j);
      if (j.pid < 0) {
        rusage none{};
        outcomes.push_back(collect(j, 127 << 8, none));
        continue;
      }
      running[j.pid] = j;
    }
    if (running.empty()) continue;
    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, 0, &usage);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    nlohmann::json outcome = collect(it->second, status, usage);
    const std::string label =
        outcome.value("id", "") + (outcome.value("success", false) ? " ok" : " FAILED");
    outcomes.push_back(std::move(outcome));
    running.erase(it);
    progress(outcomes.size(), queue.size(), label);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const rehearsal::BenchTable table = rehearsal::make_table(o.planner, outcomes, wall);
  const std::filesystem::path out(o.out);
  const std::string md = table.to_markdown();
  if (!write_file_atomically(out / "table2.md", md) ||
      !write_file_atomically(out / "table2.json", dump_json(table.to_json()) + "\n")) {
    std::cout << o.out << ": error: cannot write table2.md / table2.json\n";
    return kUsage;
  }
  std::cout << md << "\nwrote " << (out / "table2.md").string() << " and "
            << (out / "table2.json").string() << "\n";
  bool ok = true;
  for (const nlohmann::json& s : table.outcomes) ok = ok && s.value("success", false);
  for (const nlohmann::json& s : table.broken) ok = ok && s.value("failed_as_expected", false);
  return ok ? kOk : kFindings;
}

}  // namespace

Command add_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Run every scenario and write the paper's Table II (Markdown and JSON)");
  cmd->add_option("dir", o->dir, "Scenario directory")->capture_default_str();
  cmd->add_option("-o,--output", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--planner", o->planner, "Stage 1 planner")
      ->check(CLI::IsMember({"offline"}))
      ->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Scenarios at once (default: one per core)");
  return [o, cmd]() { return cmd->parsed() ? run(*o) : -1; };
}

}  // namespace tandem::apps
