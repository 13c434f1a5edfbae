// The CAN protocol's costs: packing a command from the DBC against packing the same
// bytes by hand (the strongest alternative: what a driver written for one message
// does), the receive path in frames per second (transport, reassembly, E2E check,
// decoding of the machine's state), and a command's round trip from CanMachine::send
// to its final status through an ECU, over UDP on the loopback against the in-process
// bus, with the median and the 99th percentile.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

#include <benchmark/benchmark.h>

#include "hal/can/can_machine.hpp"
#include "hal/can/ecu.hpp"
#include "hal/can/in_process_bus.hpp"
#include "hal/can/link.hpp"
#include "hal/can/udp_transport.hpp"
#include "hal/scripted_machine.hpp"

namespace {

using namespace tandem::hal;
using namespace tandem::hal::can;

void BM_PackChangePose_Dbc(benchmark::State& state) {
  const Command c{ChangePose{{0.5, -0.25, 1.0, -1.2}}, false};
  for (auto _ : state) {
    auto m = encode_command(c, 7);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_PackChangePose_Dbc);

// The same 12 bytes, each field's scaling written out by hand.
void BM_PackChangePose_ByHand(benchmark::State& state) {
  const JointTargets t{0.5, -0.25, 1.0, -1.2};
  for (auto _ : state) {
    std::vector<std::uint8_t> b(12, 0);
    b[0] = 7;
    const double joints[] = {t.swing, t.boom, t.arm, t.bucket};
    for (int k = 0; k < 4; ++k) {
      const auto raw = static_cast<std::int16_t>(std::lround(joints[k] / 0.0001));
      std::memcpy(&b[2 + 2 * static_cast<std::size_t>(k)], &raw, 2);
    }
    benchmark::DoNotOptimize(b);
  }
}
BENCHMARK(BM_PackChangePose_ByHand);

// A machine's state as it arrives: five frames each period, read, checked and applied.
void BM_ReceiveStateFrames(benchmark::State& state) {
  InProcessBus bus;
  auto ecu_end = bus.attach();
  auto controller_end = bus.attach();
  MessageLink ecu(*ecu_end, 0x20);
  MessageLink controller(*controller_end, 0x01);
  MachineState s;
  s.x = 10;
  s.joints = {0.1, 0.2, 0.3, 0.4};
  const std::vector<WireMessage> messages = encode_state(s);
  long frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < 20; ++k) ecu.send_all(messages, 0x01);
    state.ResumeTiming();
    MachineState back;
    for (const Incoming& in : controller.poll(0)) apply_state(*in.spec, in.bytes, back);
    benchmark::DoNotOptimize(back);
    frames += 20 * static_cast<long>(messages.size());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReceiveStateFrames);

// Round trips of a command that the machine finishes at once: the time from send() to
// the final status, stepping the ECU and the controller as fast as they go.
void round_trips(benchmark::State& state, CanTransport& controller_end, CanTransport& ecu_end) {
  ManualClock clock;
  ScriptedMachine machine("zx200", clock, 0.0);
  CanMachine controller("zx200", controller_end, clock);
  Ecu ecu(machine, ecu_end, clock);
  std::vector<double> us;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const CommandId id = controller.send({ReleaseBucket{0.5}, false});
    for (int k = 0; k < 100000 && controller.status(id).state == CommandState::kRunning; ++k) {
      ecu.step();
      controller.poll();
      clock.advance(1e-4);
    }
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
}

void BM_RoundTrip_InProcessBus(benchmark::State& state) {
  InProcessBus bus;
  auto a = bus.attach();
  auto b = bus.attach();
  round_trips(state, *a, *b);
}
BENCHMARK(BM_RoundTrip_InProcessBus)->Iterations(2000);

void BM_RoundTrip_UdpLoopback(benchmark::State& state) {
  std::string error;
  UdpTransport ecu_end(*parse_udp_bus("udp://127.0.0.1:0", error));
  UdpTransport controller_end(
      *parse_udp_bus("udp://127.0.0.1:0,127.0.0.1:" + std::to_string(ecu_end.local_port()), error));
  round_trips(state, controller_end, ecu_end);
}
BENCHMARK(BM_RoundTrip_UdpLoopback)->Iterations(2000);

}  // namespace

BENCHMARK_MAIN();
