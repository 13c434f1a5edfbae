#include "apps/can_execution.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "apps/blackboard_options.hpp"
#include "apps/can_setup.hpp"
#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "executor/btlog.hpp"
#include "executor/flag_writers.hpp"
#include "executor/fresh_flags.hpp"
#include "executor/global_blackboard.hpp"
#include "executor/multi_tree_runner.hpp"
#include "executor/open_global_blackboard.hpp"
#include "executor/services.hpp"
#include "executor/xml_loader.hpp"
#include "hal/can/bus_bridge.hpp"
#include "hal/can/can_machine.hpp"
#include "hal/can/in_process_bus.hpp"
#include "hal/can/link.hpp"
#include "hal/can/messages.hpp"
#include "hal/steady_clock.hpp"
#include "hal/tick_scheduler.hpp"
#include "rehearsal/rehearsal.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

// The bus on its own thread: the bridge, every machine's link and the sensing flags
// that arrive, every millisecond. The tick thread reads machines through their own
// locks and takes sensing flags from a mailbox; it never waits on the network.
class BusThread {
 public:
  BusThread(hal::can::BusBridge& bridge, std::vector<hal::can::CanMachine*> machines,
            hal::can::MessageLink& sensing, const hal::SteadyClock& link_clock)
      : bridge_(bridge), machines_(std::move(machines)), sensing_(sensing), clock_(link_clock) {
    thread_ = std::thread([this] { run(); });
  }
  ~BusThread() {
    stop_ = true;
    thread_.join();
  }
  BusThread(const BusThread&) = delete;
  BusThread& operator=(const BusThread&) = delete;

  [[nodiscard]] std::vector<hal::can::SensingFlag> take_flags() {
    std::lock_guard lock(mutex_);
    return std::exchange(flags_, {});
  }

 private:
  void run() {
    while (!stop_) {
      bridge_.pump();
      for (hal::can::CanMachine* m : machines_) m->poll();
      for (const hal::can::Incoming& in : sensing_.poll(clock_.now())) {
        if (in.source != kSensingAddress || in.spec->name != "SENSING_FLAG") continue;
        std::lock_guard lock(mutex_);
        flags_.push_back(hal::can::decode_sensing_flag(in.bytes));
      }
      bridge_.pump();
      clock_.sleep_until(clock_.now() + 0.001);
    }
  }

  hal::can::BusBridge& bridge_;
  std::vector<hal::can::CanMachine*> machines_;
  hal::can::MessageLink& sensing_;
  const hal::SteadyClock& clock_;
  std::mutex mutex_;
  std::vector<hal::can::SensingFlag> flags_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

int execute_over_can(const CanExecution& o) {
  site::SiteLoadResult loaded = site::load_site_file(o.site);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.site) return kFindings;
  const site::Site& site = *loaded.site;
  std::vector<rehearsal::TreeSource> sources;
  if (const int code = collect_trees(o.inputs, sources); code != kOk) return code;
  std::string error;
  const std::unique_ptr<hal::can::UdpTransport> wire = open_bus(o.bus, error);
  if (!wire) {
    std::cout << "error: " << error << "\n";
    return kUsage;
  }
  // The trees, each on its machine.
  std::vector<std::pair<std::string, std::unique_ptr<executor::Tree>>> trees;
  std::map<std::string, executor::TreeFlagWrites> writes;
  for (const rehearsal::TreeSource& t : sources) {
    const std::string machine = rehearsal::machine_of_tree(t, site);
    if (machine.empty()) {
      std::cout << t.file << ": error: cannot tell which machine this tree drives\n";
      return kFindings;
    }
    executor::TreeLoadResult tree = executor::load_tree_xml(t.xml, t.file);
    if (!tree.tree) {
      print_diagnostics(std::cout, tree.diagnostics);
      return kFindings;
    }
    writes[machine] = executor::flag_writes(*tree.tree, machine);
    trees.emplace_back(machine, std::move(tree.tree));
  }
  // Every tree says what its machine writes; with --only, this process runs one of
  // them and the others run elsewhere, sharing the blackboard.
  const bool shared = !o.blackboard.empty() && o.blackboard != "memory";
  if (!o.only.empty()) {
    if (!shared) {
      std::cout << "error: --only " << o.only
                << " needs a shared --blackboard (a SQLite file, postgres://...): the other "
                   "machines' trees run in other processes and write their flags there\n";
      return kUsage;
    }
    std::string known;
    for (const auto& t : trees) known += (known.empty() ? "" : ", ") + t.first;
    std::erase_if(trees, [&](const auto& t) { return t.first != o.only; });
    if (trees.empty()) {
      std::cout << "error: --only " << o.only << ": no tree drives it (trees for: " << known
                << ")\n";
      return kUsage;
    }
  }
  const hal::SteadyClock clock(o.speed), link_clock(1.0);
  hal::can::InProcessBus bus;
  hal::can::BusBridge bridge(bus, *wire);
  std::vector<std::unique_ptr<hal::can::CanTransport>> endpoints;
  std::vector<std::unique_ptr<hal::can::CanMachine>> machines;
  std::map<std::string, hal::Machine*> by_model;
  std::vector<hal::can::CanMachine*> polled;
  for (const auto& [id, tree] : trees) {
    const site::Machine* m = site.find_machine(id);
    hal::can::CanMachineOptions c;
    c.controller_address = *controller_address(site, id);
    c.machine_address = *machine_address(site, id);
    endpoints.push_back(bus.attach());
    machines.push_back(
        std::make_unique<hal::can::CanMachine>(m->model_name, *endpoints.back(), link_clock, c));
    by_model[m->model_name] = machines.back().get();
    polled.push_back(machines.back().get());
  }
  endpoints.push_back(bus.attach());
  // Sensing sends its flags to every machine's controller; this process hears them as
  // its first machine's.
  hal::can::MessageLink sensing_link(*endpoints.back(), *controller_address(site, trees[0].first));
  BusThread io(bridge, polled, sensing_link, link_clock);
  // Every machine must be heard before a tree starts.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(o.link_wait_s));
  for (std::size_t k = 0; k < machines.size(); ++k) {
    while (!machines[k]->link_up() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!machines[k]->link_up()) {
      std::printf("error: no heartbeat from %s (0x%02X) on %s within %g s: is its ECU running?\n",
                  trees[k].first.c_str(), *machine_address(site, trees[k].first), o.bus.c_str(),
                  o.link_wait_s);
      return kFindings;
    }
  }

  const std::unique_ptr<site::Site> permissions = executor::with_tree_writers(site, writes);
  std::unique_ptr<executor::GlobalBlackboard> opened;
  try {
    opened = executor::open_global_blackboard(o.blackboard, *permissions);
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return kUsage;
  }
  executor::GlobalBlackboard& store = *opened;
  if (shared)
    std::printf(
        "flags on %s; sensing's come from there (tandem ecu --blackboard writes them), "
        "kept fresh by its frames on the bus\n",
        describe_blackboard(o.blackboard).c_str());
  // Sensing's flags read as unknown once their last confirmation is older than the
  // site's bound: flags that sensing stopped sending turn every gate on them false.
  std::map<std::string, double, std::less<>> max_age;
  for (const site::DefaultFlag& d : site.default_flags) {
    if (d.rule) max_age[d.name] = d.rule->stale_after_s;
  }
  executor::FreshFlags flags(store, clock, max_age);
  executor::AutoConfirmGate gate;
  executor::MultiTreeRunner runner(clock, 10);
  for (auto& [machine, tree] : trees) {
    executor::ExecutorServices s;
    s.flags = &flags;
    s.site = &site;
    s.gate = &gate;
    s.machines = by_model;
    runner.add(machine, std::move(tree), s);
  }
  hal::TickScheduler ticks(
      clock, [&](double t) { clock.sleep_until(t); }, 0.1, clock.now());
  std::string outcome;
  bool failed = false;
  while (outcome.empty()) {
    const double now = ticks.wait();
    for (const hal::can::SensingFlag& f : io.take_flags()) {
      if (f.flag >= site.default_flags.size()) continue;
      const std::string& name = site.default_flags[f.flag].name;
      flags.confirm(name, now - f.age_s);
      // A shared store has sensing's own writes (tandem ecu --blackboard): the frames
      // only keep them fresh.
      if (shared) continue;
      const std::optional<executor::FlagRecord> current = store.read(name);
      const bool* was = current ? std::get_if<bool>(&current->value) : nullptr;
      if (was != nullptr && *was == f.value) continue;
      (void)flags.write(name, executor::Value{f.value}, "sensing", now);
    }
    const bool finished = runner.step();
    for (std::size_t i = 0; i < runner.size(); ++i)
      failed = failed || runner.result(i) == executor::NodeStatus::kFailure;
    if (finished || failed)
      outcome = failed ? "a tree failed" : "every tree succeeded";
    else if (now > o.time_limit_s)
      outcome = "time limit";
    // A machine that fell silent has stopped itself: its tree cannot go on, whether or
    // not a command of it was running. Machines that fell silent together (one ECU for
    // several) time out up to a heartbeat apart: each link still up is given one link
    // timeout more, so that the report names every machine lost, not only the first.
    const auto any_down = [&] {
      return std::any_of(machines.begin(), machines.end(),
                         [](const auto& m) { return !m->link_up(); });
    };
    if (any_down()) {
      const auto until =
          std::chrono::steady_clock::now() +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(hal::can::CanMachineOptions{}.link_timeout_s * 3));
      while (
          std::chrono::steady_clock::now() < until &&
          std::any_of(machines.begin(), machines.end(), [](const auto& m) { return m->link_up(); }))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (std::size_t k = 0; k < machines.size(); ++k) {
      if (machines[k]->link_up()) continue;
      char why[160];
      std::snprintf(why, sizeof why,
                    "the link to %s at 0x%02X was lost: no heartbeat for %.2f s (it stops by "
                    "itself)",
                    trees[k].first.c_str(), *machine_address(site, trees[k].first),
                    hal::can::CanMachineOptions{}.link_timeout_s);
      outcome += (outcome.empty() ? "" : "; ") + std::string(why);
      failed = true;
    }
  }
  const bool success = !failed && runner.finished();
  std::cout << (success ? "SUCCESS" : "FAILED") << ": " << outcome << "\n";
  nlohmann::json trees_json, changes = nlohmann::json::array();
  for (std::size_t i = 0; i < runner.size(); ++i) {
    const executor::NodeStatus r = runner.result(i);
    const char* result = r == executor::NodeStatus::kSuccess   ? "SUCCESS"
                         : r == executor::NodeStatus::kFailure ? "FAILURE"
                                                               : "RUNNING";
    std::cout << "  tree " << runner.machine(i) << ": " << result << "\n";
    trees_json[runner.machine(i)] = result;
    for (const std::string& line : runner.services(i).log) {
      if (r == executor::NodeStatus::kFailure) std::cout << "    " << line << "\n";
    }
  }
  for (const executor::AuditEntry& e : store.audit()) {
    changes.push_back({{"time", e.sim_time},
                       {"flag", e.flag},
                       {"value", common::to_string(e.value)},
                       {"writer", e.writer},
                       {"accepted", e.accepted}});
  }
  std::printf("  %zu ticks, %zu overruns\n", ticks.lateness().size(), ticks.overruns().size());
  for (const auto& [name, bound] : max_age) {
    if (flags.stale(name))
      std::printf("  %s reads as unknown: no confirmation from sensing within %.1f s\n",
                  name.c_str(), bound);
  }
  for (const auto& m : machines) {
    const hal::can::LinkStats s = m->link_stats();
    std::printf("  link to %s: %ld frames sent, %ld received\n", m->model_name().c_str(),
                s.transport.frames_sent, s.transport.frames_received);
  }
  if (!o.out.empty()) {
    const nlohmann::json j = {{"success", success},
                              {"outcome", outcome},
                              {"trees", trees_json},
                              {"flag_changes", changes},
                              {"bus", o.bus},
                              {"speed", o.speed},
                              {"overruns", ticks.overruns().size()}};
    if (!write_file_atomically(o.out, dump_json(j) + "\n")) {
      std::cout << o.out << ": error: cannot write the file\n";
      return kUsage;
    }
    std::cout << "wrote " << o.out << "\n";
    if (o.btlog) {
      const executor::BtlogFiles logs = executor::write_btlogs(
          runner, (std::filesystem::path(o.out).parent_path() / "btlog").string());
      if (logs.error) {
        std::cout << "error: " << *logs.error << "\n";
        return kUsage;
      }
      for (const std::string& f : logs.paths) std::cout << "wrote " << f << "\n";
    }
  }
  return success ? kOk : kFindings;
}

}  // namespace tandem::apps
