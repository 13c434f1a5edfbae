#include "hal/can/in_process_bus.hpp"

namespace tandem::hal::can {

class InProcessEndpoint final : public CanTransport {
 public:
  explicit InProcessEndpoint(InProcessBus& bus) : bus_(bus) {}
  ~InProcessEndpoint() override { bus_.detach(this); }
  InProcessEndpoint(const InProcessEndpoint&) = delete;
  InProcessEndpoint& operator=(const InProcessEndpoint&) = delete;
  bool send(const CanFrame& frame) override {
    bus_.deliver(this, frame);
    std::lock_guard lock(mutex_);
    ++stats_.frames_sent;
    stats_.bytes_sent += frame.size;
    return true;
  }
  std::vector<CanFrame> receive() override {
    std::vector<CanFrame> out = bus_.take(this);
    std::lock_guard lock(mutex_);
    stats_.frames_received += static_cast<long>(out.size());
    for (const CanFrame& f : out) stats_.bytes_received += f.size;
    return out;
  }
  TransportStats stats() const override {
    std::lock_guard lock(mutex_);
    return stats_;
  }

 private:
  InProcessBus& bus_;
  mutable std::mutex mutex_;
  TransportStats stats_;
};

std::unique_ptr<CanTransport> InProcessBus::attach() {
  auto endpoint = std::make_unique<InProcessEndpoint>(*this);
  std::lock_guard lock(mutex_);
  queues_.push_back({endpoint.get(), {}});
  return endpoint;
}

void InProcessBus::deliver(const void* from, const CanFrame& frame) {
  std::lock_guard lock(mutex_);
  for (Queue& q : queues_) {
    if (q.owner != from) q.frames.push_back(frame);
  }
}

void InProcessBus::detach(const void* endpoint) {
  std::lock_guard lock(mutex_);
  std::erase_if(queues_, [&](const Queue& q) { return q.owner == endpoint; });
}

std::vector<CanFrame> InProcessBus::take(const void* to) {
  std::lock_guard lock(mutex_);
  for (Queue& q : queues_) {
    if (q.owner != to) continue;
    std::vector<CanFrame> out(q.frames.begin(), q.frames.end());
    q.frames.clear();
    return out;
  }
  return {};
}

}  // namespace tandem::hal::can
