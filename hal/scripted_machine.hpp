#pragma once
// A machine with no physics: each command takes a fixed simulated duration on the
// injected clock, then succeeds (or fails, for commands told to fail). For tests and
// for `tandem bt run`, where trees run without the twin.

#include <map>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hal/machine.hpp"

namespace tandem::hal {

class ScriptedMachine final : public Machine {
 public:
  /// Commands last `duration_s` of clock time (plan-only commands finish at once).
  ScriptedMachine(std::string model_name, const Clock& clock, double duration_s);

  /// Makes every later command named `command` (see command_name) fail with `reason`.
  void fail_commands(std::string command, std::string reason);

  [[nodiscard]] const std::string& model_name() const override { return model_name_; }
  [[nodiscard]] CommandId send(const Command& command) override;
  [[nodiscard]] CommandStatus status(CommandId id) const override;
  void cancel(CommandId id) override;
  [[nodiscard]] MachineState state() const override { return state_; }

  /// Every command received, in order, for tests to check.
  [[nodiscard]] const std::vector<Command>& received() const { return received_; }

 private:
  struct Entry {
    double end = 0;
    bool cancelled = false;
    std::string failure;
  };
  std::string model_name_;
  const Clock& clock_;
  double duration_s_;
  std::map<std::string, std::string> failing_;
  std::map<CommandId, Entry> commands_;
  std::vector<Command> received_;
  CommandId next_id_ = 1;
  MachineState state_;
};

}  // namespace tandem::hal
