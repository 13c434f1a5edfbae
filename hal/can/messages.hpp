#pragma once
// hal commands and machine state as the catalog's messages (hal/can/tandem.dbc): each
// value packed into its signal with the DBC's scaling and range, so a value the wire
// cannot carry is an error before anything is sent. The E2E bytes at a message's end
// are left for protect().

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "hal/can/dbc.hpp"
#include "hal/machine.hpp"

namespace tandem::hal::can {

/// A message of the catalog and its bytes.
struct WireMessage {
  const DbcMessage* spec = nullptr;
  std::vector<std::uint8_t> bytes;
};

/// The catalog's message of that name; throws std::logic_error for a name it lacks.
[[nodiscard]] const DbcMessage& message_named(std::string_view name);
/// The message's PDU format and priority, from its identifier in the DBC.
[[nodiscard]] std::uint8_t pdu_format_of(const DbcMessage& m);
[[nodiscard]] std::uint8_t priority_of(const DbcMessage& m);
/// The catalog's message with that PDU format, or null.
[[nodiscard]] const DbcMessage* message_with_pdu_format(std::uint8_t pdu_format);

/// A command under a wire id (1..255); or why the wire cannot carry it.
[[nodiscard]] std::variant<WireMessage, std::string> encode_command(const Command& command,
                                                                    std::uint8_t command_id);

/// A command message read back on the machine's side.
struct WireCommand {
  Command command;
  std::uint8_t command_id = 0;
};
/// Nullopt for a message that is no motion command; an error string when it is one but
/// cannot be read.
[[nodiscard]] std::variant<std::monostate, WireCommand, std::string> decode_command(
    const DbcMessage& spec, const std::vector<std::uint8_t>& bytes);

[[nodiscard]] WireMessage encode_stop(std::uint8_t command_id);
[[nodiscard]] WireMessage encode_emergency_stop(std::uint8_t reason);

/// The machine's mode in its heartbeat.
enum class EcuMode : std::uint8_t { kActive = 0, kControllerLost = 1, kEmergencyStopped = 2 };
[[nodiscard]] std::string_view to_string(EcuMode mode);

[[nodiscard]] WireMessage encode_heartbeat(bool from_controller, std::uint8_t sequence,
                                           EcuMode mode = EcuMode::kActive);

/// Why a command ended as it did, in its status.
enum class StatusReason : std::uint8_t {
  kNone = 0,
  kText = 1,  ///< a COMMAND_REASON with the machine's words came before
  kUnreadable = 2,
  kEmergencyStop = 3,
  kControllerLost = 4,
};

struct StatusReport {
  std::uint8_t command_id = 0;
  CommandState state = CommandState::kRunning;  ///< running, succeeded, failed, cancelled, rejected
  StatusReason reason = StatusReason::kNone;
};
[[nodiscard]] WireMessage encode_status(const StatusReport& status);
[[nodiscard]] StatusReport decode_status(const std::vector<std::uint8_t>& bytes);
/// The text of a reason (at most 200 bytes of it) and back.
[[nodiscard]] WireMessage encode_reason(std::uint8_t command_id, const std::string& text);
[[nodiscard]] std::pair<std::uint8_t, std::string> decode_reason(
    const std::vector<std::uint8_t>& bytes);
[[nodiscard]] std::string reason_text(StatusReason reason);

/// The machine's state as its feedback messages (values beyond a signal's range are
/// clamped to it), and one such message applied to a state.
[[nodiscard]] std::vector<WireMessage> encode_state(const MachineState& state);
/// False for a message that is no state feedback.
bool apply_state(const DbcMessage& spec, const std::vector<std::uint8_t>& bytes,
                 MachineState& state);

/// A sensing rule's result, as sensing confirmed it: the flag's index among the site's
/// default_flags, its value, and the age of the scan behind it (s, at most 65.535).
struct SensingFlag {
  std::uint8_t flag = 0;
  bool value = false;
  double age_s = 0;
};
[[nodiscard]] WireMessage encode_sensing_flag(const SensingFlag& flag);
[[nodiscard]] SensingFlag decode_sensing_flag(const std::vector<std::uint8_t>& bytes);

}  // namespace tandem::hal::can
