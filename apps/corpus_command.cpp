// tandem corpus PATH [-o DIR] [--no-rehearse] [-j N] [stage 1 options]
// Judges the instruction corpus (tests/planner/corpus/): each entry planned by stage 1
// and held to the work a person expects of it, by the verifier's count and on the twin.
// With several files and -j above 1, one process per file.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/corpus_command.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "apps/process_pool.hpp"
#include "apps/stage1.hpp"
#include "rehearsal/corpus.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

// The entries of one load, judged here, one after the other.
std::vector<rehearsal::CorpusOutcome> judge_here(const rehearsal::CorpusLoadResult& corpus,
                                                 const CorpusOptions& o) {
  std::map<std::string, rehearsal::CorpusSite> sites;
  const rehearsal::Stage1 stage1 = scenario_stage1(o.stage1);
  std::vector<rehearsal::CorpusOutcome> out;
  progress(0, corpus.entries.size(), "");
  for (const rehearsal::CorpusEntry& e : corpus.entries) {
    auto it = sites.find(e.site.string());
    if (it == sites.end())
      it =
          sites.emplace(e.site.string(), rehearsal::corpus_site(*site::load_site_file(e.site).site))
              .first;
    out.push_back(rehearsal::judge_entry(e, it->second, o.rehearse, stage1));
    progress(out.size(), corpus.entries.size(), e.id);
  }
  return out;
}

// One child process per corpus file, `jobs` at a time.
std::vector<rehearsal::CorpusOutcome> judge_in_processes(
    const std::vector<std::filesystem::path>& files, const CorpusOptions& o,
    std::vector<std::string>& lost) {
  std::vector<ProcessJob> processes;
  std::vector<std::filesystem::path> outs;
  for (const auto& f : files) {
    const std::filesystem::path dir = std::filesystem::path(o.out) / f.stem();
    if (!fresh_directory(dir, "corpus.json")) {
      lost.push_back(dir.string() + ": cannot create the directory");
      continue;
    }
    std::vector<std::string> args = {"corpus", f.string(), "-o", dir.string(), "-j", "1"};
    if (o.sample > 0) {
      args.push_back("--sample");
      args.push_back(std::to_string(o.sample));
    }
    if (!o.rehearse) args.push_back("--no-rehearse");
    if (o.stage1.planner != "offline") {
      for (std::string& a : stage1_args(o.stage1)) args.push_back(std::move(a));
    }
    processes.push_back({args, dir / "log.txt"});
    outs.push_back(dir);
  }
  std::vector<rehearsal::CorpusOutcome> all;
  std::size_t ended = 0;
  progress(0, processes.size(), "");
  run_processes(processes, o.jobs, [&](std::size_t i, const ProcessEnd& end) {
    const auto text = common::read_text_file(outs[i] / "corpus.json");
    const nlohmann::json j = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
    if (j.is_object() && j.contains("outcomes")) {
      for (const nlohmann::json& x : j["outcomes"])
        all.push_back(rehearsal::corpus_outcome_from_json(x));
    } else {
      lost.push_back(outs[i].filename().string() + ": the process " + describe_status(end.status) +
                     " without corpus.json; see " + processes[i].log.string());
    }
    progress(++ended, processes.size(), outs[i].filename().string());
  });
  return all;
}

}  // namespace

int run_corpus(const CorpusOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.stage1.bt_stage != "compiler") {
    std::cout << "error: the corpus judges stage 1; --bt-stage llm is for plans and scenarios\n";
    return kUsage;
  }
  rehearsal::CorpusLoadResult corpus = rehearsal::load_corpus(o.path);
  if (common::has_errors(corpus.diagnostics)) {
    print_diagnostics(std::cout, corpus.diagnostics);
    return kUsage;
  }
  if (o.sample > 0) {
    // A fixed sample: the first N entries of every file (each file is a category).
    std::map<std::filesystem::path, int> taken;
    std::erase_if(corpus.entries,
                  [&](const rehearsal::CorpusEntry& e) { return ++taken[e.file] > o.sample; });
  }
  std::vector<std::filesystem::path> files;
  for (const rehearsal::CorpusEntry& e : corpus.entries) {
    if (files.empty() || files.back() != e.file) files.push_back(e.file);
  }
  std::vector<std::string> lost;
  const std::vector<rehearsal::CorpusOutcome> outcomes =
      o.jobs > 1 && files.size() > 1 && !o.out.empty() ? judge_in_processes(files, o, lost)
                                                       : judge_here(corpus, o);
  const rehearsal::CorpusTable table = rehearsal::tabulate_corpus(outcomes);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string md = table.to_markdown();
  for (const std::string& l : lost) md += "\nLOST: " + l + "\n";
  char buf[128];
  std::snprintf(buf, sizeof buf, "\n%zu entries judged in %.1f s wall%s.\n", outcomes.size(), wall,
                o.rehearse ? ", each right plan rehearsed once" : " by the verifier only");
  md += buf;
  std::cout << md;
  if (!o.out.empty()) {
    nlohmann::json j = table.to_json();
    j["outcomes"] = nlohmann::json::array();
    for (const rehearsal::CorpusOutcome& x : outcomes) j["outcomes"].push_back(x.to_json());
    j["wall_time_s"] = wall;
    j["lost"] = lost;
    const std::filesystem::path dir(o.out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !write_file_atomically(dir / "corpus.md", md) ||
        !write_file_atomically(dir / "corpus.json", dump_json(j) + "\n")) {
      std::cout << o.out << ": error: cannot write corpus.md / corpus.json\n";
      return kUsage;
    }
    std::cout << "wrote " << (dir / "corpus.md").string() << "\n";
  }
  return table.not_right.empty() && lost.empty() ? kOk : kFindings;
}

Command add_corpus(CLI::App& app) {
  auto o = std::make_shared<CorpusOptions>();
  CLI::App* cmd = app.add_subcommand(
      "corpus",
      "Judge the instruction corpus: each entry planned and held to the work it asks for, by "
      "the verifier and on the twin");
  cmd->add_option("path", o->path, "A corpus directory (its *.json files) or one corpus file")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->out, "Write corpus.md and corpus.json here");
  cmd->add_flag("!--no-rehearse", o->rehearse,
                "Judge by the verifier's count of the work only (no rehearsal)");
  cmd->add_option("--sample", o->sample,
                  "Judge only the first N entries of each corpus file (a fixed sample of every "
                  "category)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("-j,--jobs", o->jobs, "Corpus files at once, one process each (needs -o)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_stage1_options(*cmd, o->stage1);
  return [o, cmd]() { return cmd->parsed() ? run_corpus(*o) : -1; };
}

}  // namespace tandem::apps
