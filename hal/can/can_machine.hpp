#pragma once
// The controller's side of a machine on CAN: a hal::Machine whose commands go out as
// the catalog's messages and whose state and command status come back from its ECU.
// poll() never blocks: it reads what has arrived, sends the controller's heartbeat when
// it is due, resends a command the machine has not acknowledged yet, and ends the
// running command as link lost when the machine's heartbeat stops (its ECU stops the
// machine by itself after the same bound).

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "hal/can/link.hpp"
#include "hal/clock.hpp"
#include "hal/machine.hpp"

namespace tandem::hal::can {

struct CanMachineOptions {
  std::uint8_t controller_address = 0x01;
  std::uint8_t machine_address = 0x20;
  /// Ten heartbeats in the link bound: at 10% of frames lost, all ten of a bound go
  /// missing (and stop the machine for nothing) about once in six years of running.
  double heartbeat_period_s = 0.02;
  double link_timeout_s = 0.2;    ///< no heartbeat from the machine for this long: link lost
  double status_timeout_s = 1.0;  ///< a command with no status at all for this long: timed out
  double resend_period_s = 0.05;  ///< a command not yet acknowledged goes again this often
};

class CanMachine final : public Machine {
 public:
  /// `transport` and `clock` must outlive the machine.
  CanMachine(std::string model_name, CanTransport& transport, const Clock& clock,
             CanMachineOptions options = {});

  [[nodiscard]] const std::string& model_name() const override { return model_name_; }
  [[nodiscard]] CommandId send(const Command& command) override;
  [[nodiscard]] CommandStatus status(CommandId id) const override;
  void cancel(CommandId id) override;
  [[nodiscard]] MachineState state() const override;

  /// Reads the bus and keeps the link alive; call it often (each tick, or from a thread).
  void poll();
  /// Stops the machine at once, ahead of every other message.
  void emergency_stop(std::uint8_t reason = 1);
  /// Whether the machine's heartbeat is being heard.
  [[nodiscard]] bool link_up() const;
  /// The machine's mode from its last heartbeat.
  [[nodiscard]] EcuMode machine_mode() const;
  [[nodiscard]] LinkStats link_stats() const;

 private:
  struct Pending {
    std::uint8_t wire_id = 0;
    WireMessage message;
    CommandStatus status;
    double sent_s = 0, last_sent_s = 0;
    bool acknowledged = false;
    std::string reason;  ///< the machine's words, from COMMAND_REASON
  };
  void handle(const Incoming& in);
  void end_running(CommandState state, const std::string& reason);

  std::string model_name_;
  const Clock& clock_;
  CanMachineOptions options_;
  mutable std::mutex mutex_;
  MessageLink link_;
  std::map<CommandId, Pending> commands_;
  CommandId next_id_ = 1;
  std::optional<CommandId> running_;
  std::map<std::uint8_t, std::string> reasons_;  // wire id -> the text that came before its status
  MachineState state_;
  double last_heard_s_ = -1;
  double last_heartbeat_s_ = -1;
  std::uint8_t heartbeat_sequence_ = 0;
  EcuMode mode_ = EcuMode::kActive;
};

}  // namespace tandem::hal::can
