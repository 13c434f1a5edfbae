#include "rehearsal/recording_machine.hpp"

namespace tandem::rehearsal {

hal::CommandId RecordingMachine::send(const hal::Command& command) {
  ActionRecord r;
  r.machine = id_;
  r.command = std::string(hal::command_name(command.body));
  r.plan_only = command.plan_only;
  r.start = clock_.now();
  if (std::holds_alternative<hal::SetVesselAngle>(command.body))
    r.bed_soil_m3 = inner_.state().bed_soil_m3;
  const hal::CommandId id = inner_.send(command);
  log_.push_back(std::move(r));
  open_[id] = log_.size() - 1;
  poll();
  return id;
}

bool RecordingMachine::moving() const {
  for (const auto& [id, index] : open_) {
    if (!log_[index].plan_only) return true;
  }
  return false;
}

void RecordingMachine::poll() {
  for (auto it = open_.begin(); it != open_.end();) {
    const hal::CommandStatus s = inner_.status(it->first);
    if (s.state == hal::CommandState::kRunning) {
      ++it;
      continue;
    }
    ActionRecord& r = log_[it->second];
    r.end = clock_.now();
    if (r.command == "set_vessel_angle") r.bed_soil_end_m3 = inner_.state().bed_soil_m3;
    r.status = std::string(hal::to_string(s.state));
    r.reason = s.reason;
    it = open_.erase(it);
  }
}

}  // namespace tandem::rehearsal
