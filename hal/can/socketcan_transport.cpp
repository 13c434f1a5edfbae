#include "hal/can/socketcan_transport.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tandem::hal::can {

SocketCanTransport::SocketCanTransport(const std::string& interface) {
  if (interface.empty() || interface.size() >= IFNAMSIZ)
    throw std::runtime_error("'" + interface + "' is not a network interface name");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    throw std::runtime_error("cannot open a SocketCAN socket for " + interface + ": " +
                             std::strerror(errno) +
                             (errno == EAFNOSUPPORT ? " (this kernel has no PF_CAN)" : ""));
  }
  can_filter filter{};
  filter.can_id = CAN_EFF_FLAG;
  filter.can_mask = CAN_EFF_FLAG | CAN_RTR_FLAG;
  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, &filter, sizeof filter);
  const unsigned index = if_nametoindex(interface.c_str());
  if (index == 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("no CAN interface " + interface + ": " + why);
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot bind to " + interface + ": " + why);
  }
}

SocketCanTransport::~SocketCanTransport() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanTransport::send(const CanFrame& frame) {
  can_frame raw{};
  raw.can_id = frame.extended ? (frame.id & CAN_EFF_MASK) | CAN_EFF_FLAG : frame.id & CAN_SFF_MASK;
  raw.can_dlc = frame.size > 8 ? 8 : frame.size;
  std::memcpy(raw.data, frame.data.data(), raw.can_dlc);
  if (::write(fd_, &raw, sizeof raw) != static_cast<ssize_t>(sizeof raw)) {
    ++stats_.send_errors;
    stats_.last_error = std::string("write: ") + std::strerror(errno);
    return false;
  }
  ++stats_.frames_sent;
  stats_.bytes_sent += raw.can_dlc;
  return true;
}

std::vector<CanFrame> SocketCanTransport::receive() {
  std::vector<CanFrame> out;
  can_frame raw{};
  while (::read(fd_, &raw, sizeof raw) == static_cast<ssize_t>(sizeof raw)) {
    if (raw.can_id & (CAN_ERR_FLAG | CAN_RTR_FLAG) || raw.can_dlc > 8) {
      ++stats_.receive_errors;
      continue;
    }
    CanFrame f;
    f.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
    f.id = raw.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    f.size = raw.can_dlc;
    std::memcpy(f.data.data(), raw.data, raw.can_dlc);
    out.push_back(f);
    ++stats_.frames_received;
    stats_.bytes_received += raw.can_dlc;
  }
  return out;
}

}  // namespace tandem::hal::can
