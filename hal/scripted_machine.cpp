#include "hal/scripted_machine.hpp"

namespace tandem::hal {

ScriptedMachine::ScriptedMachine(std::string model_name, const Clock& clock, double duration_s)
    : model_name_(std::move(model_name)), clock_(clock), duration_s_(duration_s) {}

void ScriptedMachine::fail_commands(std::string command, std::string reason) {
  failing_[std::move(command)] = std::move(reason);
}

CommandId ScriptedMachine::send(const Command& command) {
  // One command at a time: a new one replaces whatever still runs.
  for (auto& [id, entry] : commands_) {
    if (!entry.cancelled && clock_.now() < entry.end) entry.cancelled = true;
  }
  received_.push_back(command);
  Entry entry;
  entry.end = clock_.now() + (command.plan_only ? 0.0 : duration_s_);
  auto failing = failing_.find(std::string(command_name(command.body)));
  if (failing != failing_.end()) entry.failure = failing->second;
  const CommandId id = next_id_++;
  commands_[id] = entry;
  return id;
}

CommandStatus ScriptedMachine::status(CommandId id) const {
  auto it = commands_.find(id);
  if (it == commands_.end()) return {CommandState::kFailed, "unknown command id"};
  const Entry& e = it->second;
  if (e.cancelled) return {CommandState::kCancelled, "cancelled"};
  if (clock_.now() < e.end) return {CommandState::kRunning, ""};
  if (!e.failure.empty()) return {CommandState::kFailed, e.failure};
  return {CommandState::kSucceeded, ""};
}

void ScriptedMachine::cancel(CommandId id) {
  auto it = commands_.find(id);
  if (it != commands_.end() && clock_.now() < it->second.end) it->second.cancelled = true;
}

}  // namespace tandem::hal
