#pragma once
// CAN frames over UDP in cannelloni's framing (hal/can/cannelloni.hpp): what a
// cannelloni gateway bridging a real bus speaks, and how an ECU emulator in another
// process is reached. Non-blocking; a packet that cannot be read is counted and
// dropped, never thrown.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "hal/can/transport.hpp"

namespace tandem::hal::can {

struct UdpAddress {
  std::string host = "127.0.0.1";  ///< a numeric IPv4 address
  std::uint16_t port = 0;
};

/// "udp://HOST:PORT[,HOST:PORT]": where to listen, and the peer to send to (unset: the
/// last sender heard from). Nullopt with `error` naming what is wrong.
struct UdpBus {
  UdpAddress local;
  std::optional<UdpAddress> peer;
};
[[nodiscard]] std::optional<UdpBus> parse_udp_bus(const std::string& text, std::string& error);

class UdpTransport final : public CanTransport {
 public:
  /// Binds `bus.local` (port 0: any free port). Throws std::runtime_error with the
  /// system's reason when it cannot.
  explicit UdpTransport(const UdpBus& bus);
  ~UdpTransport() override;
  UdpTransport(const UdpTransport&) = delete;
  UdpTransport& operator=(const UdpTransport&) = delete;

  bool send(const CanFrame& frame) override;
  bool send_all(const std::vector<CanFrame>& frames) override;
  [[nodiscard]] std::vector<CanFrame> receive() override;
  [[nodiscard]] TransportStats stats() const override { return stats_; }

  /// The port bound (the one chosen when 0 was asked for).
  [[nodiscard]] std::uint16_t local_port() const { return port_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  struct Peer;
  std::unique_ptr<Peer> peer_;
  std::uint8_t sequence_ = 0;
  TransportStats stats_;
};

}  // namespace tandem::hal::can
