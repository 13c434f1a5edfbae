// tandem execute DIR|TREE.xml... --hal twin|can [--bus udp://...] [--site SITE]
//                [--speed K] [-o result.json]
// Runs one behavior tree per machine on the wall clock: the trees tick at their rate
// however long a tick takes (a late tick skips what it passed, never bursts), and the
// site's safety rules are an interlock that stops the machines they name.

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/blackboard_options.hpp"
#include "apps/can_execution.hpp"
#include "apps/commands.hpp"

namespace tandem::apps {
namespace {

struct ExecuteOptions {
  std::vector<std::string> inputs;
  std::string site = "assets/sites/paper_site.json";
  std::string out;
  std::string hal = "twin";
  std::string bus;
  std::uint64_t seed = 1;
  double time_limit = 1800;
  double speed = 1;
  std::string blackboard;
  std::string only;
  bool btlog = false;
};

}  // namespace

Command add_execute(CLI::App& app) {
  auto o = std::make_shared<ExecuteOptions>();
  CLI::App* cmd = app.add_subcommand(
      "execute", "Run behavior trees on the wall clock against machines (the twin in-process)");
  cmd->add_option("trees", o->inputs,
                  "A plan directory (its bt/), a directory of XML trees, or tree files")
      ->required();
  cmd->add_option("--site", o->site, "Site file")->capture_default_str();
  cmd->add_option("--hal", o->hal,
                  "The machines: twin (the digital twin in this process, stepped on the wall "
                  "clock) or can (machines on CAN at --bus: tandem ecu, or real ECUs)")
      ->check(CLI::IsMember({"twin", "can"}))
      ->capture_default_str();
  cmd->add_option("--speed", o->speed,
                  "Run the wall clock K times faster (the machines and the ticks alike), so a "
                  "test runs a scenario in seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--bus", o->bus, "With --hal can: udp://HOST:PORT[,PEER_HOST:PEER_PORT]");
  cmd->add_option("-o,--output", o->out, "Write result.json here");
  cmd->add_option("--seed", o->seed, "Seed of the twin and sensing")->capture_default_str();
  add_blackboard_option(*cmd, o->blackboard);
  cmd->add_flag("--btlog", o->btlog,
                "With -o: also btlog/<machine>.btlog beside result.json (BehaviorTree.CPP's "
                "FileLogger2, for Groot2), on the twin or over CAN");
  cmd->add_option("--only", o->only,
                  "With --hal can: run this machine's tree alone, as its own computer would; the "
                  "other trees run in other processes sharing --blackboard, and sensing writes "
                  "its flags there (tandem ecu --blackboard)");
  cmd->add_option("--time-limit", o->time_limit, "Seconds (of the scaled clock) before giving up")
      ->capture_default_str();
  return [o, cmd]() {
    if (!cmd->parsed()) return -1;
    if (o->btlog && o->out.empty()) {
      std::cout << "error: --btlog writes beside result.json: give -o too\n";
      return static_cast<int>(kUsage);
    }
    if (o->hal == "can") {
      if (o->bus.empty()) {
        std::cout << "error: --hal can needs --bus udp://HOST:PORT[,PEER]\n";
        return static_cast<int>(kUsage);
      }
      CanExecution c;
      c.inputs = o->inputs;
      c.site = o->site;
      c.bus = o->bus;
      c.out = o->out;
      c.speed = o->speed;
      c.time_limit_s = o->time_limit;
      c.blackboard = o->blackboard;
      c.only = o->only;
      c.btlog = o->btlog;
      return execute_over_can(c);
    }
    if (!o->bus.empty() || !o->only.empty()) {
      std::cout << "error: --bus and --only go with --hal can\n";
      return static_cast<int>(kUsage);
    }
    const WallClockRun wall{o->speed};
    TreeRehearsal run;
    run.inputs = o->inputs;
    run.site_file = o->site;
    run.out = o->out;
    run.seed = o->seed;
    run.time_limit = o->time_limit;
    run.wall = &wall;
    run.blackboard = o->blackboard;
    run.btlog = o->btlog;
    return rehearse_trees(run);
  };
}

}  // namespace tandem::apps
