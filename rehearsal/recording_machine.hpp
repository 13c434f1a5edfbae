#pragma once
// A hal::Machine in front of another that records every command's start, end and
// status on the simulated clock: the action timeline of a rehearsal.

#include <map>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hal/machine.hpp"

namespace tandem::rehearsal {

struct ActionRecord {
  std::string machine;  ///< site id
  std::string command;  ///< hal command name
  bool plan_only = false;
  double start = 0, end = -1;  ///< end < 0 while it runs
  std::string status = "running";
  std::string reason;
  double bed_soil_m3 = 0;  ///< for a carrier's vessel command: the soil in its bed at the start
  /// and when it ended (negative while it runs)
  double bed_soil_end_m3 = -1;
};

class RecordingMachine final : public hal::Machine {
 public:
  RecordingMachine(std::string id, hal::Machine& inner, const hal::Clock& clock,
                   std::vector<ActionRecord>& log)
      : id_(std::move(id)), inner_(inner), clock_(clock), log_(log) {}

  [[nodiscard]] const std::string& model_name() const override { return inner_.model_name(); }
  [[nodiscard]] hal::CommandId send(const hal::Command& command) override;
  [[nodiscard]] hal::CommandStatus status(hal::CommandId id) const override {
    return inner_.status(id);
  }
  void cancel(hal::CommandId id) override { inner_.cancel(id); }
  [[nodiscard]] hal::MachineState state() const override { return inner_.state(); }

  /// Closes the records of commands that ended; call after each step.
  void poll();
  /// Whether a command that moves the machine (not a plan-only check) is running.
  [[nodiscard]] bool moving() const;

 private:
  std::string id_;
  hal::Machine& inner_;
  const hal::Clock& clock_;
  std::vector<ActionRecord>& log_;
  std::map<hal::CommandId, std::size_t> open_;  // command -> index into log_
};

}  // namespace tandem::rehearsal
