#pragma once
// Subcommands of the `tandem` program. Each registers its options on the CLI11 app
// and returns the function that runs it; the function returns the exit code.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace tandem::rehearsal {
struct TreeSource;
}

namespace tandem::apps {

/// Exit codes shared by every subcommand.
enum ExitCode : int { kOk = 0, kFindings = 1, kUsage = 2 };

using Command = std::function<int()>;

Command add_check_plan(CLI::App& app);
Command add_site_check(CLI::App& app);
Command add_bt(CLI::App& app);
Command add_compile(CLI::App& app);
Command add_plan(CLI::App& app);
Command add_verify(CLI::App& app);
Command add_normalize(CLI::App& app);
Command add_sense(CLI::App& app);
Command add_rehearse(CLI::App& app);
Command add_execute(CLI::App& app);
Command add_ecu(CLI::App& app);
Command add_run(CLI::App& app);
Command add_scenario(CLI::App& app);
Command add_bench(CLI::App& app);
Command add_corpus(CLI::App& app);
Command add_render(CLI::App& app);
Command add_blackboard(CLI::App& app);
/// The trees of `inputs` (plan directories, directories of XML trees, tree files), in
/// file order; the exit code (kUsage, with the reason printed, when none can be read).
int collect_trees(const std::vector<std::string>& inputs,
                  std::vector<rehearsal::TreeSource>& trees);
/// With `wall`, on the wall clock run `wall->speed` times faster, with the interlock
/// (`tandem execute --hal twin`).
struct WallClockRun {
  double speed = 1;
};
/// One rehearsal of trees (`tandem rehearse`, `tandem execute --hal twin`, `plan --run`).
struct TreeRehearsal {
  std::vector<std::string> inputs;  ///< plan directories, directories of XML trees, tree files
  std::string site_file;
  std::string out;  ///< result.json's path; empty: print only
  std::uint64_t seed = 1;
  double time_limit = 1800;
  bool vary = false;  ///< as run `seed` of a sweep (rehearsal/sweep.hpp)
  const WallClockRun* wall = nullptr;
  bool report = true;      ///< with `out`: replay.json, frames/ and report.html beside it
  std::string blackboard;  ///< memory (empty), a SQLite file or postgres://...
  bool btlog = false;      ///< with `out`: btlog/<machine>.btlog beside it, for Groot2
};
/// Rehearses `run`; the exit code.
int rehearse_trees(const TreeRehearsal& run);
/// `tandem rehearse ... --sweep N`: N varied runs of the trees, a few processes at a
/// time; prints the success fraction and each distinct failure with the seed that
/// replays it, and writes sweep.json under `out_dir`. The exit code.
int sweep_trees(const std::vector<std::string>& inputs, const std::string& site_file,
                const std::string& out_dir, std::uint64_t first_seed, double time_limit, int runs,
                int jobs);
/// `sense make-fixture`, under the sense command.
Command add_make_fixture(CLI::App& sense);

/// The node catalog as a prompt lists it: one line per node with its kind, children
/// and ports (direction, type, default or required).
[[nodiscard]] std::string node_catalog_text();

/// Prints the node catalog (exactly one of json / groot); the exit code.
int print_node_catalog(bool json, bool groot);

}  // namespace tandem::apps
