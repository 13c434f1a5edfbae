#pragma once
// Test helper: compiled trees running together on scripted machines (one per site
// machine, found by model_name), an in-memory Global Blackboard and a multi-tree
// runner at 10 Hz. Tests drive sensing themselves between steps.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "executor/global_blackboard.hpp"
#include "executor/multi_tree_runner.hpp"
#include "executor/xml_loader.hpp"
#include "hal/scripted_machine.hpp"
#include "planner/compile/bt_compiler.hpp"
#include "site/site.hpp"

namespace tandem::planner::testing {

class ScriptedSite {
 public:
  ScriptedSite(const site::Site& site, const std::vector<CompiledTree>& trees)
      : flags(&site), runner(clock, 10.0) {
    std::map<std::string, hal::Machine*> by_model;
    for (const site::Machine& m : site.machines) {
      const double seconds = m.type == site::MachineType::kExcavator ? 2.0 : 3.0;
      machines[m.id] = std::make_unique<hal::ScriptedMachine>(m.model_name, clock, seconds);
      by_model[m.model_name] = machines[m.id].get();
    }
    for (const CompiledTree& t : trees) {
      executor::ExecutorServices s;
      s.flags = &flags;
      s.site = &site;
      s.gate = &gate;
      s.machines = by_model;
      runner.add(t.machine, std::move(executor::load_tree_xml(t.xml, t.machine).tree), s);
    }
  }

  hal::ScriptedMachine& machine(const std::string& id) { return *machines.at(id); }

  /// Sets a sensing flag when it differs, as sensing does.
  void sense(const char* flag, bool value) {
    if (flags.read(flag)->value != common::FlagValue{value}) {
      EXPECT_FALSE(flags.write(flag, value, "sensing", clock.now()));
    }
  }

  hal::ManualClock clock;
  std::map<std::string, std::unique_ptr<hal::ScriptedMachine>> machines;  // by site id
  executor::MemoryGlobalBlackboard flags;
  executor::AutoConfirmGate gate;
  executor::MultiTreeRunner runner;
};

}  // namespace tandem::planner::testing
