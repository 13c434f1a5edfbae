#include "hal/can/can_machine.hpp"

#include <cstdio>

namespace tandem::hal::can {
namespace {

std::string hex(std::uint8_t address) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", static_cast<unsigned>(address));
  return text;
}

// A period has passed (a clock stepped in hundredths adds up to a hair under it).
bool due(double elapsed_s, double period_s) { return elapsed_s >= period_s - 1e-9; }

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

}  // namespace

CanMachine::CanMachine(std::string model_name, CanTransport& transport, const Clock& clock,
                       CanMachineOptions options)
    : model_name_(std::move(model_name)),
      clock_(clock),
      options_(options),
      link_(transport, options.controller_address) {
  state_.valid = false;
}

CommandId CanMachine::send(const Command& command) {
  std::lock_guard lock(mutex_);
  const double now = clock_.now();
  const CommandId id = next_id_++;
  Pending p;
  p.wire_id = static_cast<std::uint8_t>((id - 1) % 255 + 1);
  p.sent_s = p.last_sent_s = now;
  if (last_heard_s_ >= 0 && now - last_heard_s_ > options_.link_timeout_s) {
    p.status = {CommandState::kLinkLost, "no heartbeat from the machine at " +
                                             hex(options_.machine_address) + " for " +
                                             seconds(now - last_heard_s_)};
    commands_[id] = std::move(p);
    return id;
  }
  auto encoded = encode_command(command, p.wire_id);
  if (auto* error = std::get_if<std::string>(&encoded)) {
    p.status = {CommandState::kRejected, "the command cannot go over CAN: " + *error};
    commands_[id] = std::move(p);
    return id;
  }
  // One command at a time: a new one cancels the one before it, as on the machine.
  if (running_) end_running(CommandState::kCancelled, "a new command took its place");
  p.message = std::get<WireMessage>(std::move(encoded));
  p.status = {CommandState::kRunning, ""};
  link_.send(p.message, options_.machine_address);
  commands_[id] = std::move(p);
  running_ = id;
  return id;
}

CommandStatus CanMachine::status(CommandId id) const {
  std::lock_guard lock(mutex_);
  const auto it = commands_.find(id);
  if (it == commands_.end()) return {CommandState::kFailed, "unknown command id"};
  return it->second.status;
}

void CanMachine::cancel(CommandId id) {
  std::lock_guard lock(mutex_);
  if (!running_ || *running_ != id) return;
  link_.send(encode_stop(commands_[id].wire_id), options_.machine_address);
  end_running(CommandState::kCancelled, "cancelled");
}

MachineState CanMachine::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

bool CanMachine::link_up() const {
  std::lock_guard lock(mutex_);
  return last_heard_s_ >= 0 && clock_.now() - last_heard_s_ <= options_.link_timeout_s;
}

EcuMode CanMachine::machine_mode() const {
  std::lock_guard lock(mutex_);
  return mode_;
}

LinkStats CanMachine::link_stats() const {
  std::lock_guard lock(mutex_);
  return link_.stats();
}

void CanMachine::emergency_stop(std::uint8_t reason) {
  std::lock_guard lock(mutex_);
  link_.send(encode_emergency_stop(reason), options_.machine_address);
  if (running_) end_running(CommandState::kCancelled, "emergency stop");
}

void CanMachine::end_running(CommandState state, const std::string& reason) {
  if (!running_) return;
  commands_[*running_].status = {state, reason};
  running_.reset();
}

void CanMachine::handle(const Incoming& in) {
  const double now = clock_.now();
  if (in.source != options_.machine_address) return;
  last_heard_s_ = now;
  const std::string& name = in.spec->name;
  if (name == "MACHINE_HEARTBEAT") {
    const SignalValues v = unpack(*in.spec, in.bytes);
    const auto mode = static_cast<std::uint8_t>(v.count("mode") ? v.at("mode") : 0);
    mode_ = mode <= 2 ? static_cast<EcuMode>(mode) : EcuMode::kActive;
    return;
  }
  if (name == "COMMAND_REASON") {
    auto [wire_id, text] = decode_reason(in.bytes);
    reasons_[wire_id] = std::move(text);
    return;
  }
  if (name == "COMMAND_STATUS") {
    const StatusReport report = decode_status(in.bytes);
    // The latest command under that wire id is the one reported on.
    for (auto it = commands_.rbegin(); it != commands_.rend(); ++it) {
      Pending& p = it->second;
      if (p.wire_id != report.command_id) continue;
      p.acknowledged = true;
      if (p.status.state != CommandState::kRunning || report.state == CommandState::kRunning) break;
      std::string reason = report.reason == StatusReason::kText ? reasons_[report.command_id]
                                                                : reason_text(report.reason);
      p.status = {report.state, std::move(reason)};
      if (running_ && *running_ == it->first) running_.reset();
      break;
    }
    return;
  }
  if (apply_state(*in.spec, in.bytes, state_)) {
    state_.stamp_s = now;
    state_.valid = true;
  }
}

void CanMachine::poll() {
  std::lock_guard lock(mutex_);
  const double now = clock_.now();
  for (const Incoming& in : link_.poll(now)) handle(in);
  if (last_heard_s_ >= 0 && now - last_heard_s_ > options_.link_timeout_s) {
    if (state_.valid) link_.forget(options_.machine_address);
    state_.valid = false;
    end_running(CommandState::kLinkLost,
                "no heartbeat from the machine at " + hex(options_.machine_address) + " for " +
                    seconds(now - last_heard_s_) + " (it stops by itself after " +
                    seconds(options_.link_timeout_s) + ")");
  }
  if (running_) {
    Pending& p = commands_[*running_];
    if (!p.acknowledged && now - p.sent_s > options_.status_timeout_s) {
      end_running(CommandState::kTimedOut, "no status from the machine at " +
                                               hex(options_.machine_address) + " within " +
                                               seconds(options_.status_timeout_s));
    } else if (!p.acknowledged && due(now - p.last_sent_s, options_.resend_period_s)) {
      link_.send(p.message, options_.machine_address);  // the ECU takes a wire id once
      p.last_sent_s = now;
    }
  }
  if (last_heartbeat_s_ < 0 || due(now - last_heartbeat_s_, options_.heartbeat_period_s)) {
    link_.send(encode_heartbeat(true, heartbeat_sequence_++), options_.machine_address);
    last_heartbeat_s_ = now;
  }
}

}  // namespace tandem::hal::can
