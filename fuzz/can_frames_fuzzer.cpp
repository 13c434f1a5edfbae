// What arrives from a CAN bus is untrusted: bytes read as a cannelloni packet, and as a
// stream of frames (13 bytes each: identifier, length, data) fed to the multi-frame
// reassembler and to both ends of the protocol (a CanMachine and an ECU in front of a
// scripted machine). With the first byte odd, each frame's counter and CRC are made
// right before delivery, so the fuzzer reaches what lies behind the E2E check. Nothing
// may crash, hang or leak.

#include <cstdint>
#include <string>
#include <vector>

#include "hal/can/can_machine.hpp"
#include "hal/can/cannelloni.hpp"
#include "hal/can/e2e.hpp"
#include "hal/can/ecu.hpp"
#include "hal/can/multi_frame.hpp"
#include "hal/scripted_machine.hpp"

namespace {

using namespace tandem::hal;
using namespace tandem::hal::can;

// Hands out a fixed list of frames once.
class Replay final : public CanTransport {
 public:
  explicit Replay(std::vector<CanFrame> frames) : frames_(std::move(frames)) {}
  bool send(const CanFrame&) override { return true; }
  std::vector<CanFrame> receive() override { return std::exchange(frames_, {}); }
  TransportStats stats() const override { return {}; }

 private:
  std::vector<CanFrame> frames_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  (void)decode_cannelloni(data, size, error);
  if (size == 0) return 0;
  const bool fix_e2e = data[0] & 1u;
  std::vector<CanFrame> frames;
  for (std::size_t at = 1; at + 13 <= size; at += 13) {
    CanFrame f;
    f.id = ((static_cast<std::uint32_t>(data[at]) << 24) | (data[at + 1] << 16) |
            (data[at + 2] << 8) | data[at + 3]) &
           0x1FFFFFFFu;
    f.size = static_cast<std::uint8_t>(data[at + 4] % 9);
    for (int k = 0; k < 8; ++k) f.data[static_cast<std::size_t>(k)] = data[at + 5 + k];
    if (fix_e2e && f.size >= 2) {
      std::vector<std::uint8_t> bytes(f.data.begin(), f.data.begin() + f.size);
      protect(bytes, decode_id(f.id).pdu_format, bytes[bytes.size() - 2]);
      std::copy(bytes.begin(), bytes.end(), f.data.begin());
    }
    frames.push_back(f);
  }
  Reassembler reassembler;
  double t = 0;
  for (const CanFrame& f : frames) {
    (void)reassembler.feed(f, t);
    t += 0.3;
  }
  ManualClock clock;
  ScriptedMachine machine("zx200", clock, 0.05);
  Replay to_ecu(frames), to_controller(frames);
  Ecu ecu(machine, to_ecu, clock);
  CanMachine controller("zx200", to_controller, clock);
  for (int k = 0; k < 3; ++k) {
    ecu.step();
    controller.poll();
    clock.advance(0.1);
  }
  return 0;
}
