// tandem: plan, verify, rehearse and run coordinated work of construction machines.

#include <malloc.h>

#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"

#ifndef TANDEM_VERSION
#define TANDEM_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  using namespace tandem::apps;
  // A rehearsal allocates and frees buffers of a few hundred kB at every scan (rays,
  // points, grids). glibc would map each afresh and return freed heap to the kernel,
  // so that every scan faulted its pages in again (12,000 faults, 8% of scenario 6's
  // rehearsal): memory freed is kept for the next scan instead.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app{"tandem: behavior trees for coordinated construction machines"};
  app.set_version_flag("--version", std::string("tandem ") + TANDEM_VERSION);
  app.require_subcommand(1);
  const std::vector<Command> commands = {
      add_check_plan(app), add_site_check(app), add_bt(app),     add_compile(app),  add_plan(app),
      add_verify(app),     add_normalize(app),  add_sense(app),  add_rehearse(app), add_run(app),
      add_scenario(app),   add_bench(app),      add_corpus(app), add_execute(app),  add_ecu(app),
      add_render(app),     add_blackboard(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // --help and --version are successes; every other parse error is a usage error.
    return code == 0 ? kOk : kUsage;
  }
  // A command that did not catch what went wrong still ends with its message, never
  // with a crash.
  try {
    for (const Command& command : commands) {
      const int code = command();
      if (code >= 0) return code;
    }
  } catch (const std::exception& e) {
    std::cout << std::flush;
    std::cerr << "error: " << e.what() << "\n";
    return kFindings;
  }
  return kUsage;
}
