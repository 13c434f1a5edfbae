// tandem bench [DIR] [-o OUT] [--jobs N] [--planner offline]
// Runs every scenario under DIR (its single/, coordinated/ and broken/ folders), each
// as its own `tandem scenario` process so one crash or leak cannot spoil the others
// and each rehearsal's peak memory is measured; writes the paper's Table II.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/corpus_command.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "apps/process_pool.hpp"
#include "apps/stage1.hpp"
#include "common/file_io.hpp"
#include "rehearsal/bench_table.hpp"
#include "rehearsal/mutant_campaign.hpp"
#include "rehearsal/scenario.hpp"
#include "render/html.hpp"

namespace tandem::apps {
namespace {

struct BenchOptions {
  std::string dir = "scenarios";
  std::string out = "out/bench";
  Stage1Options stage1;
  int jobs = 0;
  int sweep = 5;  ///< rehearsals per scenario
  bool mutants = false;
  std::string corpus;  ///< judge this instruction corpus instead of the scenarios
  int limit = 0;       ///< mutants per scenario, 0 for all
};

struct Job {
  std::filesystem::path file, out;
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

// The outcome a scenario process left, with its peak memory; a stand-in naming the
// failure when it left none (it crashed, or the file does not load).
nlohmann::json collect(const Job& job, int status, const rusage& usage, int runs) {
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
    const std::string how = describe_status(status);
    o = {{"id", job.file.stem().string()},
         {"category", job.file.parent_path().filename().string()},
         {"success", false},
         {"reason", "the scenario process " + how + " without an outcome; see " +
                        (job.out / "log.txt").string()},
         {"plan", nlohmann::json::object()},
         {"run_count", runs},
         {"run_successes", 0}};
  }
  o["peak_rss_mb"] = usage.ru_maxrss / 1024.0;  // Linux reports KiB
  o["file"] = job.file.string();
  return o;
}

// A scenario's mutants in slices of this many, each its own process: the two-truck
// scenarios have up to 250 mutants, and one process per scenario left one core with the
// longest of them for half the campaign. Each slice runs its plan twice per sweep index
// (recorded, then repeated for the mutants to branch from: rehearsal/branched_runs.hpp),
// which argues for large slices.
constexpr int kMutantsPerProcess = 40;

// The benchmark's page: Table II and a link to each scenario's report.
std::string index_html(const std::string& table_md, std::vector<nlohmann::json> outcomes,
                       const std::filesystem::path& out) {
  std::sort(outcomes.begin(), outcomes.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.value("dir", "") < b.value("dir", "");
  });
  std::string h =
      "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>tandem bench</title>"
      "<style>body{font:14px system-ui,sans-serif;margin:24px auto;max-width:1000px}"
      "td,th{border:1px solid #ddd;padding:3px 8px;text-align:left}table{border-collapse:collapse}"
      ".bad{color:#8a1c12}</style></head><body><h1>Benchmark</h1><h2>Table II</h2><pre>" +
      render::escape(table_md) +
      "</pre><h2>Scenarios</h2><table><tr><th>scenario</th><th>category</th>"
      "<th>verdict</th></tr>\n";
  for (const nlohmann::json& o : outcomes) {
    const std::string dir = o.value("dir", ""), id = o.value("id", dir);
    const bool has_report = std::filesystem::exists(out / dir / "report.html");
    const bool ok = o.value("success", false) || o.value("failed_as_expected", false);
    h += "<tr><td>" +
         (has_report ? "<a href='" + render::escape(dir + "/report.html") + "'>" +
                           render::escape(id) + "</a>"
                     : render::escape(id)) +
         "</td><td>" + render::escape(o.value("category", "")) + "</td><td" +
         (ok ? ">" : " class='bad'>") +
         render::escape(o.value("success", false) ? "success"
                        : o.value("failed_as_expected", false)
                            ? "failed as expected"
                            : "FAILED: " + o.value("reason", "")) +
         "</td></tr>\n";
  }
  return h + "</table></body></html>\n";
}

// `--mutants`: every mutant of every scenario's plan verified and rehearsed, in slices
// of a scenario's mutants per process (the largest scenarios first, so that no long
// slice starts last); the four cells over all of them.
int run_mutants(const BenchOptions& o, const std::vector<std::filesystem::path>& files, int jobs) {
  const auto start = std::chrono::steady_clock::now();
  struct Slice {
    std::filesystem::path file;
    int first = 0, count = 0, of = 0;  ///< count 0: to the last mutant
  };
  std::vector<Slice> slices;
  for (const auto& f : files) {
    if (f.parent_path().filename() == "broken") continue;  // broken on purpose already
    rehearsal::ScenarioLoadResult loaded = rehearsal::load_scenario_file(f);
    int n = 0;
    if (loaded.scenario) {
      try {
        n = rehearsal::count_mutants(*loaded.scenario, *loaded.site);
      } catch (const std::exception&) {
        n = 0;  // the scenario's own process says why
      }
    }
    if (o.limit > 0) n = std::min(n, o.limit);
    if (n == 0) {
      slices.push_back({f, 0, o.limit, 0});
      continue;
    }
    for (int first = 0; first < n; first += kMutantsPerProcess)
      slices.push_back({f, first, std::min(kMutantsPerProcess, n - first), n});
  }
  std::stable_sort(slices.begin(), slices.end(),
                   [](const Slice& a, const Slice& b) { return a.of > b.of; });
  std::vector<ProcessJob> processes;
  std::vector<std::filesystem::path> outs;
  for (const Slice& sl : slices) {
    std::filesystem::path out = std::filesystem::path(o.out) / "mutants" / sl.file.stem();
    if (sl.of > 0) out /= std::to_string(sl.first) + "-" + std::to_string(sl.first + sl.count - 1);
    if (!fresh_directory(out, "mutants.json")) return kUsage;
    std::vector<std::string> args = {"scenario",
                                     sl.file.string(),
                                     "--mutants",
                                     "--sweep",
                                     std::to_string(o.sweep),
                                     "-o",
                                     out.string(),
                                     "--from",
                                     std::to_string(sl.first)};
    if (sl.count > 0) {
      args.push_back("--limit");
      args.push_back(std::to_string(sl.count));
    }
    processes.push_back({args, out / "log.txt"});
    outs.push_back(out);
  }
  std::vector<rehearsal::MutantOutcome> all;
  std::vector<std::string> lost;
  std::size_t ended = 0;
  progress(0, processes.size(), "");
  run_processes(processes, jobs, [&](std::size_t i, const ProcessEnd& end) {
    const auto text = common::read_text_file(outs[i] / "mutants.json");
    const nlohmann::json j = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
    if (j.is_object() && j.contains("mutants")) {
      for (const nlohmann::json& m : j["mutants"]) all.push_back(rehearsal::mutant_from_json(m));
    } else {
      lost.push_back(outs[i].string() + ": the process " + describe_status(end.status) +
                     " without mutants.json; see " + processes[i].log.string());
    }
    progress(++ended, processes.size(), outs[i].lexically_relative(o.out).string());
  });
  const rehearsal::CampaignTable table = rehearsal::tabulate(all);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string md = table.to_markdown();
  for (const std::string& l : lost) md += "\nLOST: " + l + "\n";
  char buf[96];
  std::snprintf(buf, sizeof buf, "\nCampaign: %.1f s wall, %d processes at a time.\n", wall, jobs);
  md += buf;
  const std::filesystem::path out(o.out);
  nlohmann::json j = table.to_json();
  j["wall_time_s"] = wall;
  j["lost"] = lost;
  if (!write_file_atomically(out / "mutants.md", md) ||
      !write_file_atomically(out / "mutants.json", dump_json(j) + "\n")) {
    std::cout << o.out << ": error: cannot write mutants.md / mutants.json\n";
    return kUsage;
  }
  std::cout << md << "\nwrote " << (out / "mutants.md").string() << "\n";
  return table.verified_unsafe == 0 && table.normalize_worse.empty() && lost.empty() ? kOk
                                                                                     : kFindings;
}

int run(const BenchOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (!o.corpus.empty()) {
    CorpusOptions c;
    c.path = o.corpus;
    c.out = (std::filesystem::path(o.out) / "corpus").string();
    c.jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
    c.stage1 = o.stage1;
    return run_corpus(c);
  }
  if (o.sweep < 1) {
    std::cout << "error: --sweep needs at least 1\n";
    return kUsage;
  }
  const std::vector<std::filesystem::path> files = scenario_files(o.dir);
  if (files.empty()) {
    std::cout << o.dir << ": error: no scenario files under single/, coordinated/ or broken/\n";
    return kUsage;
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (o.mutants) return run_mutants(o, files, jobs);
  std::vector<Job> queue;
  std::vector<ProcessJob> processes;
  for (const auto& f : files) {
    Job j{f, std::filesystem::path(o.out) / f.parent_path().filename() / f.stem()};
    if (!fresh_directory(j.out, "outcome.json")) return kUsage;
    std::vector<std::string> args = {"scenario", j.file.string(), "-o", j.out.string()};
    if (o.sweep != 1) {
      args.push_back("--sweep");
      args.push_back(std::to_string(o.sweep));
    }
    if (o.stage1.planner != "offline" || o.stage1.bt_stage != "compiler") {
      for (std::string& a : stage1_args(o.stage1)) args.push_back(std::move(a));
    }
    processes.push_back({args, j.out / "log.txt"});
    queue.push_back(j);
  }
  std::vector<nlohmann::json> outcomes;
  progress(0, queue.size(), "");
  run_processes(processes, jobs, [&](std::size_t i, const ProcessEnd& end) {
    nlohmann::json outcome = collect(queue[i], end.status, end.usage, o.sweep);
    outcome["dir"] = queue[i].out.lexically_relative(o.out).string();
    const std::string label =
        outcome.value("id", "") + (outcome.value("success", false) ? " ok" : " FAILED");
    outcomes.push_back(std::move(outcome));
    progress(outcomes.size(), queue.size(), label);
  });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string planner =
      o.stage1.planner == "offline" ? "offline" : o.stage1.planner + " " + o.stage1.model;
  if (o.stage1.bt_stage == "llm") planner += ", trees by " + o.stage1.model;
  const rehearsal::BenchTable table = rehearsal::make_table(planner, outcomes, wall);
  const std::filesystem::path out(o.out);
  const std::string md = table.to_markdown();
  if (!write_file_atomically(out / "table2.md", md) ||
      !write_file_atomically(out / "table2.json", dump_json(table.to_json()) + "\n")) {
    std::cout << o.out << ": error: cannot write table2.md / table2.json\n";
    return kUsage;
  }
  if (!write_file_atomically(out / "index.html", index_html(md, outcomes, out))) {
    std::cout << o.out << ": error: cannot write index.html\n";
    return kUsage;
  }
  std::cout << md << "\nwrote " << (out / "table2.md").string() << ", "
            << (out / "table2.json").string() << " and " << (out / "index.html").string()
            << " (every scenario's report)\n";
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
  add_stage1_options(*cmd, o->stage1);
  cmd->add_option("-j,--jobs", o->jobs, "Scenarios at once (default: one per core)");
  cmd->add_option("--sweep", o->sweep,
                  "Rehearsals per scenario, the nominal one and varied ones; SR is over all")
      ->capture_default_str();
  cmd->add_flag("--mutants", o->mutants,
                "The verifier's differential test instead: every mutant of every plan, "
                "verified and rehearsed --sweep times; writes mutants.md and mutants.json");
  cmd->add_option("--corpus", o->corpus,
                  "Judge this instruction corpus (tests/planner/corpus) instead: each entry "
                  "planned, held to its expected work and rehearsed; a table per category")
      ->check(CLI::ExistingPath);
  cmd->add_option("--limit", o->limit, "With --mutants: only the first N mutants per scenario");
  return [o, cmd]() { return cmd->parsed() ? run(*o) : -1; };
}

}  // namespace tandem::apps
