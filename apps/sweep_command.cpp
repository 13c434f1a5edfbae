// tandem rehearse TREES... --sweep N [-o DIR] [--seed S] [-j JOBS]
// N rehearsals of the same trees, each varied from its own seed (rehearsal/sweep.hpp)
// and run as its own `tandem rehearse --seed K --vary` process, a few at a time.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "apps/process_pool.hpp"
#include "common/file_io.hpp"

namespace tandem::apps {

int sweep_trees(const std::vector<std::string>& inputs, const std::string& site_file,
                const std::string& out_dir, std::uint64_t first_seed, double time_limit, int runs,
                int jobs) {
  const std::filesystem::path out(out_dir), dir = out / "runs";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::cout << dir.string() << ": error: cannot create the directory\n";
    return kUsage;
  }
  std::vector<ProcessJob> processes;
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < runs; ++k) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(k);
    const std::filesystem::path result = dir / ("seed_" + std::to_string(seed) + ".json");
    std::filesystem::remove(result, ec);  // a result left by an earlier sweep must not count
    std::vector<std::string> args = {"rehearse"};
    args.insert(args.end(), inputs.begin(), inputs.end());
    for (const std::string& a :
         {std::string("--site"), site_file, std::string("--seed"), std::to_string(seed),
          std::string("--time-limit"), std::to_string(time_limit), std::string("--vary"),
          std::string("-o"), result.string(), std::string("--no-report")}) {
      args.push_back(a);
    }
    processes.push_back({args, dir / ("seed_" + std::to_string(seed) + ".log")});
    seeds.push_back(seed);
  }
  nlohmann::json run_list = nlohmann::json::array();
  std::map<std::string, std::vector<std::uint64_t>> failures;  // kind -> seeds
  int successes = 0;
  run_processes(processes, jobs, [&](std::size_t i, const ProcessEnd& end) {
    const std::uint64_t seed = seeds[i];
    const auto text = common::read_text_file(dir / ("seed_" + std::to_string(seed) + ".json"));
    nlohmann::json r;
    if (text) r = nlohmann::json::parse(*text, nullptr, false);
    std::string kind;
    bool success = false;
    if (!r.is_object()) {
      kind = "the rehearsal " + describe_status(end.status) + " without a result; see " +
             processes[i].log.string();
    } else {
      success = r.value("success", false);
      kind = r.value("failure_kind", std::string(success ? "" : "failed"));
    }
    successes += success;
    if (!success) failures[kind].push_back(seed);
    run_list.push_back(
        {{"seed", seed},
         {"success", success},
         {"outcome", r.is_object() ? r.value("outcome", "") : kind},
         {"variation", r.is_object() ? r.value("variation", nlohmann::json()) : nlohmann::json()}});
    if (isatty(2))
      std::cerr << "\rsweep: " << run_list.size() << "/" << runs << " runs, " << successes
                << " succeeded" << std::flush;
  });
  if (isatty(2)) std::cerr << "\n";
  std::sort(run_list.begin(), run_list.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["seed"] < b["seed"]; });
  const double fraction = static_cast<double>(successes) / runs;
  std::cout << "sweep: " << successes << " of " << runs << " runs succeeded ("
            << static_cast<int>(fraction * 100 + 0.5) << "%)\n";
  nlohmann::json distinct = nlohmann::json::array();
  for (auto& [kind, which] : failures) {
    std::sort(which.begin(), which.end());
    std::cout << "  " << which.size() << " x " << kind << "\n    replay: tandem rehearse";
    for (const std::string& in : inputs) std::cout << " " << in;
    std::cout << " --site " << site_file << " --seed " << which.front() << " --vary\n";
    distinct.push_back({{"kind", kind}, {"runs", which.size()}, {"seeds", which}});
  }
  const nlohmann::json summary = {{"inputs", inputs},
                                  {"site", site_file},
                                  {"runs", runs},
                                  {"successes", successes},
                                  {"success_fraction", fraction},
                                  {"failures", distinct},
                                  {"run_list", run_list}};
  if (!write_file_atomically(out / "sweep.json", dump_json(summary) + "\n")) {
    std::cout << (out / "sweep.json").string() << ": error: cannot write the file\n";
    return kUsage;
  }
  std::cout << "wrote " << (out / "sweep.json").string() << "\n";
  return successes == runs ? kOk : kFindings;
}

}  // namespace tandem::apps
