#include "hal/can/ecu.hpp"

namespace tandem::hal::can {
namespace {

// A period has passed (a clock stepped in hundredths adds up to a hair under it).
bool due(double elapsed_s, double period_s) { return elapsed_s >= period_s - 1e-9; }

}  // namespace

Ecu::Ecu(Machine& machine, CanTransport& transport, const Clock& clock, EcuOptions options)
    : machine_(machine), clock_(clock), options_(options), link_(transport, options.address) {}

void Ecu::reject(std::uint8_t wire_id, StatusReason why, const std::string& text) {
  if (!text.empty()) link_.send(encode_reason(wire_id, text), options_.controller_address);
  const StatusReport r{wire_id, CommandState::kRejected, text.empty() ? why : StatusReason::kText};
  link_.send(encode_status(r), options_.controller_address);
  ended_ = r;
}

void Ecu::stop_machine(EcuMode mode, StatusReason why) {
  mode_ = mode;
  if (active_) {
    machine_.cancel(active_->id);
    active_->reason = reason_text(why);
  }
  (void)machine_.send({Stop{}, false});
  report(true);
}

void Ecu::handle(const Incoming& in, double now) {
  if (in.source != options_.controller_address) return;
  last_controller_s_ = now;
  const std::string& name = in.spec->name;
  if (name == "CONTROLLER_HEARTBEAT") {
    // The controller is back: new commands are taken again (nothing resumes by itself).
    if (mode_ == EcuMode::kControllerLost) mode_ = EcuMode::kActive;
    return;
  }
  if (name == "EMERGENCY_STOP") {
    stop_machine(EcuMode::kEmergencyStopped, StatusReason::kEmergencyStop);
    return;
  }
  if (name == "STOP") {
    const SignalValues v = unpack(*in.spec, in.bytes);
    const auto wire_id = static_cast<std::uint8_t>(v.count("command_id") ? v.at("command_id") : 0);
    if (active_ && (wire_id == 0 || wire_id == active_->wire_id)) machine_.cancel(active_->id);
    report(true);
    return;
  }
  auto decoded = decode_command(*in.spec, in.bytes);
  if (std::holds_alternative<std::monostate>(decoded)) return;
  if (auto* error = std::get_if<std::string>(&decoded)) {
    const std::uint8_t wire_id = in.bytes.empty() ? 0 : in.bytes[0];
    if (last_wire_id_ != wire_id) reject(wire_id, StatusReason::kUnreadable, *error);
    last_wire_id_ = wire_id;
    return;
  }
  const WireCommand& command = std::get<WireCommand>(decoded);
  if (last_wire_id_ == command.command_id) {
    report(true);  // a resend: the controller has not heard the status yet
    return;
  }
  last_wire_id_ = command.command_id;
  if (mode_ != EcuMode::kActive) {
    reject(command.command_id,
           mode_ == EcuMode::kEmergencyStopped ? StatusReason::kEmergencyStop
                                               : StatusReason::kControllerLost,
           "");
    return;
  }
  active_ = Active{command.command_id, machine_.send(command.command), std::nullopt, ""};
  report(true);
}

void Ecu::report(bool force) {
  if (!active_) {
    if (force && ended_) link_.send(encode_status(*ended_), options_.controller_address);
    return;
  }
  const CommandStatus st = machine_.status(active_->id);
  if (!force && active_->reported == st.state) return;
  const std::string text = !active_->reason.empty() ? active_->reason : st.reason;
  const bool finished_now = finished(st.state);
  StatusReport r{active_->wire_id, st.state, StatusReason::kNone};
  if (finished_now && !text.empty()) {
    link_.send(encode_reason(active_->wire_id, text), options_.controller_address);
    r.reason = StatusReason::kText;
  }
  link_.send(encode_status(r), options_.controller_address);
  active_->reported = st.state;
  if (finished_now) {
    ended_ = r;
    active_.reset();
  }
}

void Ecu::step() {
  const double now = clock_.now();
  for (const Incoming& in : link_.poll(now)) handle(in, now);
  if (mode_ == EcuMode::kActive && last_controller_s_ >= 0 &&
      now - last_controller_s_ > options_.controller_timeout_s) {
    link_.forget(options_.controller_address);
    stop_machine(EcuMode::kControllerLost, StatusReason::kControllerLost);
  }
  const bool periodic = last_state_s_ < 0 || due(now - last_state_s_, options_.state_period_s);
  report(periodic);
  if (periodic) {
    link_.send_all(encode_state(machine_.state()), options_.controller_address);
    last_state_s_ = now;
  }
  if (last_heartbeat_s_ < 0 || due(now - last_heartbeat_s_, options_.heartbeat_period_s)) {
    link_.send(encode_heartbeat(false, heartbeat_sequence_++, mode_), options_.controller_address);
    last_heartbeat_s_ = now;
  }
}

}  // namespace tandem::hal::can
