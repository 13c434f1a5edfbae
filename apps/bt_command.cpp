// tandem bt run FILE.xml ...   tick one tree headless and print its trace
// tandem bt nodes --json|--groot   the node catalog

#include <chrono>
#include <fstream>
#include <iostream>
#include <istream>
#include <iterator>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "executor/btlog.hpp"
#include "executor/flag_writers.hpp"
#include "executor/global_blackboard.hpp"
#include "executor/services.hpp"
#include "executor/trace.hpp"
#include "executor/xml_loader.hpp"
#include "hal/scripted_machine.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct BtRunOptions {
  std::string file;
  int ticks = 100;
  double period_s = 0.1;
  double machine_seconds = 1.0;
  std::vector<std::string> sets, flags, substitutions;
  std::string site = "assets/sites/paper_site.json";
  std::string writer = "operator";
  std::string dialect;
  std::string btlog;  // BehaviorTree.CPP's FileLogger2 file, for Groot2
  bool interactive = false;
  bool json = false;
};

// Splits "KEY=VALUE"; false when there is no '='.
bool split_assignment(const std::string& text, std::string& key, std::string& value) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  key = text.substr(0, eq);
  value = text.substr(eq + 1);
  return true;
}

int run_bt(const BtRunOptions& o) {
  executor::LoadOptions load;
  if (o.dialect == "btcpp4") load.dialect = executor::Dialect::kBtcpp4;
  if (o.dialect == "ros2-tms") load.dialect = executor::Dialect::kRos2Tms;
  for (const std::string& s : o.substitutions) {
    std::string pattern, node;
    if (!split_assignment(s, pattern, node)) {
      std::cerr << "--substitute expects ID_PATTERN=NODE, got '" << s << "'\n";
      return kUsage;
    }
    load.substitutions.push_back({pattern, node});
  }
  site::SiteLoadResult site = site::load_site_file(o.site);
  if (!site.site) {
    print_diagnostics(std::cerr, site.diagnostics);
    return kUsage;
  }
  executor::TreeLoadResult loaded = executor::load_tree_file(o.file, load);
  if (!loaded.tree) {
    print_diagnostics(std::cout, loaded.diagnostics);
    return kFindings;
  }
  executor::Tree& tree = *loaded.tree;
  // Which semantics the tree runs with, and why (stderr: the trace on stdout is data).
  if (load.dialect) {
    std::cerr << "dialect: " << o.dialect << " (--dialect)\n";
  } else {
    std::ifstream in(o.file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const executor::DialectChoice choice = executor::choose_dialect(text);
    std::cerr << "dialect: "
              << (choice.dialect == executor::Dialect::kRos2Tms ? "ros2-tms (BehaviorTree.CPP 3.8)"
                                                                : "btcpp4 (BehaviorTree.CPP 4.x)")
              << ", from " << choice.reason << "\n";
  }

  hal::ManualClock clock;
  // The tree's writer may write what the tree writes (the operator: what the site lets it).
  std::map<std::string, executor::TreeFlagWrites> writes;
  if (o.writer != "operator") writes[o.writer] = executor::flag_writes(tree, o.writer);
  const std::unique_ptr<site::Site> permissions = executor::with_tree_writers(*site.site, writes);
  executor::MemoryGlobalBlackboard flags(permissions.get());
  executor::AutoConfirmGate auto_gate;
  executor::TerminalGate terminal_gate(std::cin, std::cerr);
  executor::ExecutorServices services;
  services.flags = &flags;
  services.site = &*site.site;
  services.gate = o.interactive ? static_cast<executor::HumanGate*>(&terminal_gate) : &auto_gate;
  services.writer = o.writer;
  std::vector<std::unique_ptr<hal::ScriptedMachine>> machines;
  for (const site::Machine& m : site.site->machines) {
    machines.push_back(
        std::make_unique<hal::ScriptedMachine>(m.model_name, clock, o.machine_seconds));
    services.machines[m.model_name] = machines.back().get();
  }
  for (const std::string& s : o.flags) {
    std::string key, value;
    if (!split_assignment(s, key, value)) {
      std::cerr << "--flag expects KEY=VALUE, got '" << s << "'\n";
      return kUsage;
    }
    // Default flags are written as their owner (sensing), the rest as the operator.
    const site::DefaultFlag* d = site.site->find_default_flag(key);
    const std::string writer = d != nullptr ? d->owner : "operator";
    if (auto refused = flags.write(key, common::parse_flag_value(value), writer, 0.0)) {
      std::cerr << "--flag " << key << ": " << *refused << "\n";
      return kUsage;
    }
  }
  for (const std::string& s : o.sets) {
    std::string key, value;
    if (!split_assignment(s, key, value)) {
      std::cerr << "--set expects KEY=VALUE, got '" << s << "'\n";
      return kUsage;
    }
    tree.blackboard().set(key, common::parse_flag_value(value));
  }

  executor::TraceRecorder trace(tree.main_tree_id(), tree.context());
  tree.context().clock = &clock;
  tree.context().observer = &trace;
  tree.context().services = &services;

  executor::NodeStatus status = executor::NodeStatus::kRunning;
  std::size_t printed = 0, logged = 0;
  const auto flush = [&] {
    for (; printed < trace.events().size(); ++printed) {
      const executor::TraceEvent& e = trace.events()[printed];
      std::cout << (o.json ? executor::format_trace_json(e) : executor::format_trace_line(e))
                << "\n";
    }
    for (; logged < services.log.size(); ++logged) std::cerr << services.log[logged] << "\n";
  };
  try {
    for (int i = 0; i < o.ticks; ++i) {
      status = tree.tick();
      flush();
      if (executor::is_completed(status)) break;
      clock.advance(o.period_s);
    }
  } catch (const executor::RuntimeError& e) {
    flush();
    std::cout << "ERROR " << e.what() << "\n";
    return kFindings;
  }
  std::cout << "RESULT " << executor::to_string(status) << "\n";
  if (!o.btlog.empty()) {
    const auto epoch_us = std::chrono::duration_cast<std::chrono::microseconds>(
                              std::chrono::system_clock::now().time_since_epoch())
                              .count();
    if (auto error = executor::write_btlog(tree, trace.events(), o.btlog, epoch_us)) {
      std::cerr << *error << "\n";
      return kUsage;
    }
    std::cerr << "wrote " << o.btlog << " (" << trace.events().size()
              << " status changes, for Groot2)\n";
  }
  return status == executor::NodeStatus::kSuccess ? kOk : kFindings;
}

}  // namespace

Command add_bt(CLI::App& app) {
  CLI::App* bt =
      app.add_subcommand("bt", "Behavior trees: run one headless, list the node catalog");
  bt->require_subcommand(1);

  auto run = std::make_shared<BtRunOptions>();
  CLI::App* r = bt->add_subcommand("run", "Tick one tree headless and print every status change");
  r->add_option("file", run->file, "Tree XML (BehaviorTree.CPP v4 or ROS2-TMS v3)")->required();
  r->add_option("--ticks", run->ticks, "Maximum number of ticks")->capture_default_str();
  r->add_option("--period", run->period_s, "Simulated seconds between ticks")
      ->capture_default_str();
  r->add_option("--machine-seconds", run->machine_seconds,
                "Simulated duration of every machine command (scripted machines)")
      ->capture_default_str();
  r->add_option("--set", run->sets, "KEY=VALUE on the tree's root blackboard (repeatable)");
  r->add_option("--flag", run->flags, "KEY=VALUE on the Global Blackboard (repeatable)");
  r->add_option("--substitute", run->substitutions,
                "ID_PATTERN=NODE[:port=value,...]: build NODE (e.g. TestAction) instead of "
                "matching nodes (repeatable)");
  r->add_option("--site", run->site, "Site file (records, permissions, machines)")
      ->capture_default_str();
  r->add_option("--writer", run->writer, "Who the tree writes flags as")->capture_default_str();
  r->add_flag("--json", run->json, "Trace as JSON lines (the RESULT line stays text)");
  r->add_option("--btlog", run->btlog,
                "Also write the run as BehaviorTree.CPP's FileLogger2 log (*.btlog) for Groot2");
  r->add_flag("--interactive", run->interactive,
              "Ask on the terminal at every WaitForClick (default: confirm by itself)");
  r->add_option("--dialect", run->dialect, "Override the detected dialect")
      ->check(CLI::IsMember({"btcpp4", "ros2-tms"}));

  auto nodes_json = std::make_shared<bool>(false);
  auto nodes_groot = std::make_shared<bool>(false);
  CLI::App* n =
      bt->add_subcommand("nodes", "The node catalog: every registered node and its ports");
  n->add_flag("--json", *nodes_json, "As JSON");
  n->add_flag("--groot", *nodes_groot, "As a <TreeNodesModel> for Groot2");

  return [=]() {
    if (r->parsed()) return run_bt(*run);
    if (n->parsed()) return print_node_catalog(*nodes_json, *nodes_groot);
    return -1;
  };
}

}  // namespace tandem::apps
