#pragma once
// A CAN bus inside one process: every endpoint receives what the others send (not its
// own frames), in order. Thread-safe, so a controller and an ECU may run on two
// threads. For tests and for `execute --hal can --bus inproc`.

#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "hal/can/transport.hpp"

namespace tandem::hal::can {

class InProcessBus {
 public:
  /// A new endpoint on the bus; the bus must outlive it.
  [[nodiscard]] std::unique_ptr<CanTransport> attach();

 private:
  friend class InProcessEndpoint;
  void deliver(const void* from, const CanFrame& frame);
  void detach(const void* endpoint);
  std::vector<CanFrame> take(const void* to);

  struct Queue {
    const void* owner = nullptr;
    std::deque<CanFrame> frames;
  };
  std::mutex mutex_;
  std::vector<Queue> queues_;
};

}  // namespace tandem::hal::can
