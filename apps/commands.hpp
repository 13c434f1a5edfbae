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
/// The trees of `inputs` (plan directories, directories of XML trees, tree files), in
/// file order; the exit code (kUsage, with the reason printed, when none can be read).
int collect_trees(const std::vector<std::string>& inputs,
                  std::vector<rehearsal::TreeSource>& trees);
/// With `wall`, on the wall clock run `wall->speed` times faster, with the interlock
/// (`tandem execute --hal twin`).
struct WallClockRun {
  double speed = 1;
};
/// Rehearses the trees of `inputs` (plan directories or XML files); with `vary`, as run
/// `seed` of a sweep (rehearsal/sweep.hpp). With `out` (result.json's path) and
/// `report`, also writes replay.json, frames/ and report.html beside it. The exit code.
int rehearse_trees(const std::vector<std::string>& inputs, const std::string& site_file,
                   const std::string& out, std::uint64_t seed, double time_limit, bool vary = false,
                   const WallClockRun* wall = nullptr, bool report = true);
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
