#pragma once
// Messages longer than one frame (a pose, a dig, a list of waypoints, a reason's text),
// as J1939's broadcast transport: an announcement (TP.CM, PDU format 0xEC: control byte
// 32, the message's size in bytes little-endian, the packet count, 0xFF, and the
// message's PDU format in the PGN's second byte) followed by packets (TP.DT, PDU format
// 0xEB: a sequence number from 1, then 7 bytes, the last padded with 0xFF). The
// reassembler takes one message per sender at a time and drops it on a packet out of
// sequence, a new announcement before the end, or a gap longer than 0.75 s (J1939's
// T1), counting each.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "hal/can/frame.hpp"

namespace tandem::hal::can {

inline constexpr std::uint8_t kTpConnection = 0xEC;
inline constexpr std::uint8_t kTpData = 0xEB;
inline constexpr std::size_t kMaxMessageBytes = 1785;  ///< 255 packets of 7 bytes

/// The frames that carry `message` (9 to 1785 bytes) from `from` (its priority,
/// destination and source; its PDU format is the message's).
[[nodiscard]] std::vector<CanFrame> segment(const J1939Id& from,
                                            const std::vector<std::uint8_t>& message);

struct Reassembled {
  std::uint8_t source = 0;
  std::uint8_t destination = 0;
  std::uint8_t pdu_format = 0;  ///< the message's
  std::vector<std::uint8_t> bytes;
};

struct ReassemblyStats {
  long completed = 0, out_of_sequence = 0, interrupted = 0, timed_out = 0, malformed = 0;
};

class Reassembler {
 public:
  /// A TP.CM or TP.DT frame at time `now_s`; the message once its last packet is in.
  /// Frames of other PDU formats are ignored.
  [[nodiscard]] std::optional<Reassembled> feed(const CanFrame& frame, double now_s);
  [[nodiscard]] const ReassemblyStats& stats() const { return stats_; }

 private:
  struct Pending {
    Reassembled message;
    std::size_t size = 0;
    int packets = 0, next = 1;
    double last_s = 0;
  };
  std::map<std::uint8_t, Pending> pending_;  // by source
  ReassemblyStats stats_;
};

}  // namespace tandem::hal::can
