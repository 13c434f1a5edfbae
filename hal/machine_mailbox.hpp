#pragma once
// A machine used from another thread than the one that owns it: `send`, `cancel`,
// `status` and `state` touch only a mutex-guarded mailbox and never wait for the
// machine, and `exchange()`, called by the owner between its steps, hands the queued
// commands to the machine and brings back its state and the commands' statuses. An ECU
// answering on the bus from its own thread reads the twin this way, so its heartbeats
// never wait for a physics step.

#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "hal/machine.hpp"

namespace tandem::hal {

class MachineMailbox final : public Machine {
 public:
  /// On the owner's thread; `inner` must outlive the mailbox.
  explicit MachineMailbox(Machine& inner);

  [[nodiscard]] const std::string& model_name() const override { return model_name_; }
  /// Queued: the command's status is kRunning until an exchange() has sent it.
  [[nodiscard]] CommandId send(const Command& command) override;
  [[nodiscard]] CommandStatus status(CommandId id) const override;
  void cancel(CommandId id) override;
  /// As of the last exchange().
  [[nodiscard]] MachineState state() const override;

  /// On the owner's thread: sends what was queued, cancels what was cancelled, and takes
  /// the machine's state and the statuses of the commands still running.
  void exchange();

 private:
  Machine& inner_;
  const std::string model_name_;
  mutable std::mutex mutex_;
  CommandId next_id_ = 1;
  std::vector<std::pair<CommandId, Command>> to_send_;
  std::vector<CommandId> to_cancel_;
  std::map<CommandId, CommandStatus> statuses_;
  MachineState state_;
  std::map<CommandId, CommandId> running_;  ///< ours -> the machine's; owner's thread only
};

}  // namespace tandem::hal
