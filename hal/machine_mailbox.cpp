#include "hal/machine_mailbox.hpp"

namespace tandem::hal {

MachineMailbox::MachineMailbox(Machine& inner)
    : inner_(inner), model_name_(inner.model_name()), state_(inner.state()) {}

CommandId MachineMailbox::send(const Command& command) {
  const std::lock_guard lock(mutex_);
  const CommandId id = next_id_++;
  to_send_.emplace_back(id, command);
  statuses_[id] = CommandStatus{};
  return id;
}

CommandStatus MachineMailbox::status(CommandId id) const {
  const std::lock_guard lock(mutex_);
  const auto it = statuses_.find(id);
  if (it == statuses_.end()) return {CommandState::kRejected, "no such command"};
  return it->second;
}

void MachineMailbox::cancel(CommandId id) {
  const std::lock_guard lock(mutex_);
  to_cancel_.push_back(id);
}

MachineState MachineMailbox::state() const {
  const std::lock_guard lock(mutex_);
  return state_;
}

void MachineMailbox::exchange() {
  std::vector<std::pair<CommandId, Command>> sends;
  std::vector<CommandId> cancels;
  {
    const std::lock_guard lock(mutex_);
    sends.swap(to_send_);
    cancels.swap(to_cancel_);
  }
  for (const auto& [ours, command] : sends) running_[ours] = inner_.send(command);
  for (const CommandId ours : cancels) {
    if (const auto it = running_.find(ours); it != running_.end()) inner_.cancel(it->second);
  }
  std::vector<std::pair<CommandId, CommandStatus>> seen;
  for (auto it = running_.begin(); it != running_.end();) {
    seen.emplace_back(it->first, inner_.status(it->second));
    it = finished(seen.back().second.state) ? running_.erase(it) : std::next(it);
  }
  const MachineState now = inner_.state();
  const std::lock_guard lock(mutex_);
  for (auto& [ours, s] : seen) statuses_[ours] = std::move(s);
  state_ = now;
}

}  // namespace tandem::hal
