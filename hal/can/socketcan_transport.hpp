#pragma once
// A real CAN interface through SocketCAN (CAN_RAW on `can0`), with a filter that lets
// through only extended frames (tandem's identifiers are all 29-bit). A kernel without
// PF_CAN (this machine's) makes the constructor throw with that reason.

#include <string>

#include "hal/can/transport.hpp"

namespace tandem::hal::can {

class SocketCanTransport final : public CanTransport {
 public:
  /// Throws std::runtime_error naming the interface and the system's reason.
  explicit SocketCanTransport(const std::string& interface);
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  bool send(const CanFrame& frame) override;
  [[nodiscard]] std::vector<CanFrame> receive() override;
  [[nodiscard]] TransportStats stats() const override { return stats_; }

 private:
  int fd_ = -1;
  TransportStats stats_;
};

}  // namespace tandem::hal::can
