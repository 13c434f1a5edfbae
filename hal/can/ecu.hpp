#pragma once
// The machine's side of CAN: one hal::Machine (the twin's, or a real machine's driver)
// behind the catalog's messages, as its controller would be. step() never blocks: it
// runs the commands that arrive (each wire id once, so a resent command is not run
// twice), reports their status until the next command (a lost report is repeated),
// sends the machine's state and heartbeat, and stops the machine when the controller
// falls silent for the bound or an emergency stop arrives.

#include <cstdint>
#include <optional>

#include "hal/can/link.hpp"
#include "hal/clock.hpp"
#include "hal/machine.hpp"

namespace tandem::hal::can {

struct EcuOptions {
  std::uint8_t address = 0x20;
  std::uint8_t controller_address = 0x01;
  double heartbeat_period_s = 0.02;   ///< ten in the bound, as the controller's
  double controller_timeout_s = 0.2;  ///< silence from the controller this long: stop
  double state_period_s = 0.1;        ///< state and the last status this often
};

class Ecu {
 public:
  /// `machine`, `transport` and `clock` must outlive the ECU.
  Ecu(Machine& machine, CanTransport& transport, const Clock& clock, EcuOptions options = {});

  void step();
  [[nodiscard]] EcuMode mode() const { return mode_; }
  [[nodiscard]] LinkStats link_stats() const { return link_.stats(); }

 private:
  struct Active {
    std::uint8_t wire_id = 0;
    CommandId id = 0;
    std::optional<CommandState> reported;
    std::string reason;  ///< set when the ECU itself ends it
  };
  void handle(const Incoming& in, double now);
  void stop_machine(EcuMode mode, StatusReason why);
  void report(bool force);
  void reject(std::uint8_t wire_id, StatusReason why, const std::string& text);

  Machine& machine_;
  const Clock& clock_;
  EcuOptions options_;
  MessageLink link_;
  std::optional<Active> active_;
  std::optional<std::uint8_t> last_wire_id_;
  std::optional<StatusReport> ended_;  ///< the last command's final status, repeated
  double last_controller_s_ = -1, last_heartbeat_s_ = -1, last_state_s_ = -1;
  std::uint8_t heartbeat_sequence_ = 0;
  EcuMode mode_ = EcuMode::kActive;
};

}  // namespace tandem::hal::can
