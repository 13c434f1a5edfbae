// tandem ecu --site SITE --machine ID[,ID...] --bus udp://LOCAL[,PEER]... [--speed K]
//            [--blackboard URI]
// The twin behind the CAN protocol, as real machines' controllers would be: one twin of
// the site, an ECU per machine named, and sensing publishing its flags at each rule's
// rate. Every --bus is a gateway onto the same bus (one per controller when each
// machine's runs on its own computer). With --blackboard, sensing also writes its flags
// there, as the site's sensing process. Runs on the wall clock until interrupted
// (SIGINT, SIGTERM) or --duration.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include "apps/blackboard_options.hpp"
#include "apps/can_setup.hpp"
#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "executor/global_blackboard.hpp"
#include "executor/open_global_blackboard.hpp"
#include "hal/can/bus_bridge.hpp"
#include "hal/can/ecu.hpp"
#include "hal/can/in_process_bus.hpp"
#include "hal/can/link.hpp"
#include "hal/can/messages.hpp"
#include "hal/machine_mailbox.hpp"
#include "hal/steady_clock.hpp"
#include "rehearsal/sensing_loop.hpp"
#include "site/site_loader.hpp"
#include "twin/world.hpp"

namespace tandem::apps {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted = true; }

struct EcuCommandOptions {
  std::string site = "assets/sites/paper_site.json";
  std::string machines;
  std::vector<std::string> buses;
  std::string blackboard;
  std::string out;
  double speed = 1;
  double duration = 0;
  double sensing_for = 0;
  std::uint64_t seed = 1;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// Says once, when it happens, that a machine stopped because its controller fell
// silent, with the monotonic time of it (comparable across processes on this computer).
void report_controller_lost(const hal::can::Ecu& ecu, const std::string& id, const site::Site& site,
                            char& was_lost) {
  const bool lost = ecu.mode() == hal::can::EcuMode::kControllerLost;
  if (lost && !was_lost) {
    const double monotonic =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    std::printf(
        "%s stopped: no heartbeat from its controller at 0x%02X for %.2f s (monotonic "
        "%.3f s)\n",
        id.c_str(), *controller_address(site, id), hal::can::EcuOptions{}.controller_timeout_s,
        monotonic);
    std::fflush(stdout);
  }
  was_lost = lost ? 1 : 0;
}

int run_ecu(const EcuCommandOptions& o) {
  site::SiteLoadResult loaded = site::load_site_file(o.site);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.site) return kFindings;
  const site::Site& site = *loaded.site;
  std::vector<std::string> ids = split(o.machines);
  if (ids.empty()) {
    for (const site::Machine& m : site.machines) ids.push_back(m.id);
  }
  std::vector<std::unique_ptr<hal::can::UdpTransport>> wires;
  for (const std::string& b : o.buses) {
    std::string error;
    wires.push_back(open_bus(b, error));
    if (!wires.back()) {
      std::cout << "error: " << error << "\n";
      return kUsage;
    }
  }
  twin::TwinOptions twin_options;
  twin_options.seed = o.seed;
  twin::World world(site, twin_options);
  // The twin and sensing run on the scaled clock; the link's bounds (heartbeats, the
  // 200 ms to a safe stop) are real seconds whatever the speed.
  const hal::SteadyClock clock(o.speed), link_clock(1.0);
  hal::can::InProcessBus bus;
  // A gateway per machine (as many --bus as --machine): the k-th carries what is sent to
  // the k-th machine's controller, as a bus of that machine's own would. Otherwise every
  // gateway carries everything.
  const bool per_machine = wires.size() > 1 && wires.size() == ids.size();
  std::vector<std::unique_ptr<hal::can::BusBridge>> bridges;
  for (std::size_t k = 0; k < wires.size(); ++k) {
    hal::can::BusBridge::Filter to_its_controller;
    if (per_machine) {
      const std::optional<std::uint8_t> controller = controller_address(site, ids[k]);
      to_its_controller = [controller](const hal::can::CanFrame& f) {
        return f.extended && controller && hal::can::decode_id(f.id).destination == *controller;
      };
    }
    bridges.push_back(std::make_unique<hal::can::BusBridge>(bus, *wires[k], to_its_controller));
  }
  std::vector<std::unique_ptr<hal::can::CanTransport>> endpoints;
  std::vector<std::unique_ptr<hal::MachineMailbox>> mailboxes;
  std::vector<std::unique_ptr<hal::can::Ecu>> ecus;
  for (const std::string& id : ids) {
    const std::optional<std::uint8_t> address = machine_address(site, id);
    if (!address) {
      std::cout << "error: --machine " << id << ": the site has no such machine\n";
      return kUsage;
    }
    endpoints.push_back(bus.attach());
    hal::can::EcuOptions e;
    e.address = *address;
    e.controller_address = *controller_address(site, id);
    mailboxes.push_back(std::make_unique<hal::MachineMailbox>(world.machine(id)));
    ecus.push_back(
        std::make_unique<hal::can::Ecu>(*mailboxes.back(), *endpoints.back(), link_clock, e));
    std::printf("ECU %s at 0x%02X\n", id.c_str(), *address);
  }
  std::unique_ptr<executor::GlobalBlackboard> flags;
  try {
    flags = executor::open_global_blackboard(o.blackboard, site);
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return kUsage;
  }
  rehearsal::SensingLoop sensing(site, world, *flags, o.seed + 1);
  sensing.set_confirming(true);
  endpoints.push_back(bus.attach());
  hal::can::MessageLink publisher(*endpoints.back(), kSensingAddress);
  std::map<std::string, std::uint8_t> flag_index;
  for (std::size_t k = 0; k < site.default_flags.size() && k < 256; ++k)
    flag_index[site.default_flags[k].name] = static_cast<std::uint8_t>(k);
  std::string on;
  for (const std::string& b : o.buses) on += (on.empty() ? "" : ", ") + b;
  std::printf("sensing at 0x%02X, on %s at %gx%s%s\n", kSensingAddress, on.c_str(), o.speed,
              o.blackboard.empty() ? "" : ", writing its flags to ",
              o.blackboard.empty() ? "" : describe_blackboard(o.blackboard).c_str());
  std::fflush(stdout);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  long published = 0;
  double lag = 0;           // the most the twin fell behind the clock, s
  double longest_step = 0;  // the longest a step of the twin and sensing took, wall s
  // The ECUs answer on the bus from a thread of their own and reach their machines
  // through mailboxes, exchanged between the twin's steps: their heartbeats never wait
  // for physics and sensing (a step with scans can take longer than their period).
  std::atomic<bool> done{false};
  std::thread bus_thread([&] {
    std::vector<char> was_lost(ecus.size(), 0);
    while (!done) {
      for (const auto& b : bridges) b->pump();
      for (std::size_t k = 0; k < ecus.size(); ++k) {
        ecus[k]->step();
        report_controller_lost(*ecus[k], ids[k], site, was_lost[k]);
      }
      for (const auto& b : bridges) b->pump();
      link_clock.sleep_until(link_clock.now() + 0.001);
    }
  });
  // An error in the twin or sensing (a store that refuses sensing's writes) ends the
  // run with its message, after the bus thread has stopped: the controllers then hear
  // no more heartbeats, and their machines stop.
  std::string failure;
  try {
    while (!interrupted && (o.duration <= 0 || clock.now() < o.duration)) {
      // The twin catches up with the clock (physics cannot skip); sensing follows it. A
      // twin too slow for --speed falls behind the clock (reported), never off the bus.
      lag = std::max(lag, clock.now() - world.time());
      const double until = link_clock.now() + 0.05;  // then look at the signals again
      while (world.time() + world.options().step_s <= clock.now() + 1e-9 &&
             link_clock.now() < until) {
        const double started = link_clock.now();
        for (const auto& m : mailboxes) m->exchange();
        world.step();
        if (o.sensing_for > 0 && world.time() > o.sensing_for) continue;  // sensing has died
        sensing.update();
        for (const auto& c : sensing.take_confirmed()) {
          // To every controller: each keeps sensing's flags fresh by them.
          for (const std::string& id : ids) {
            (void)publisher.send(hal::can::encode_sensing_flag(
                                     {flag_index.at(c.flag), c.value, world.time() - c.scan_time}),
                                 *controller_address(site, id));
          }
          ++published;
        }
        longest_step = std::max(longest_step, link_clock.now() - started);
      }
      link_clock.sleep_until(link_clock.now() + 0.001);
    }
  } catch (const std::exception& e) {
    failure = e.what();
  }
  done = true;
  bus_thread.join();
  if (!failure.empty()) {
    std::printf("error: %s\n", failure.c_str());
    return kFindings;
  }
  const twin::SoilAccount soil = world.soil();
  std::printf(
      "stopped at %.1f s: %ld sensing flags sent; the twin fell behind the clock by "
      "%.3f s at most; its longest step (with sensing) took %.1f ms\n",
      world.time(), published, lag, 1000 * longest_step);
  for (const std::string& id : ids) {
    const hal::MachineState s = world.machine(id).state();
    std::printf("  %s at (%.2f, %.2f), bed %.3f m3\n", id.c_str(), s.x, s.y, s.bed_soil_m3);
  }
  for (const site::Place& p : site.places)
    std::printf("  soil at %s: %.3f m3\n", p.name.c_str(), world.ground_soil_in(p.name));
  std::printf("  soil in all: %.6f m3\n", soil.total());
  return kOk;
}

}  // namespace

Command add_ecu(CLI::App& app) {
  auto o = std::make_shared<EcuCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "ecu", "Put the twin's machines behind the CAN protocol, as their ECUs, with sensing");
  cmd->add_option("--site", o->site, "Site file")->capture_default_str();
  cmd->add_option("--machine", o->machines,
                  "The machines to serve, by id, comma-separated (default: every machine)");
  cmd->add_option("--bus", o->buses,
                  "udp://HOST:PORT[,PEER_HOST:PEER_PORT]; one per --machine: a gateway each, "
                  "carrying what goes to that machine's controller")
      ->required();
  add_blackboard_option(*cmd, o->blackboard);
  cmd->add_option("--speed", o->speed, "Run the twin K times faster than the wall clock")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--duration", o->duration,
                  "Stop after this many seconds of the scaled clock (default: until interrupted)");
  cmd->add_option("--seed", o->seed, "Seed of the twin and sensing")->capture_default_str();
  cmd->add_option("--sensing-for", o->sensing_for,
                  "Stop sensing after this many seconds, as a sensing process that dies would "
                  "(the machines go on)");
  return [o, cmd]() {
    if (!cmd->parsed()) return -1;
    return run_ecu(*o);
  };
}

}  // namespace tandem::apps
