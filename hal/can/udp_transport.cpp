#include "hal/can/udp_transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "hal/can/cannelloni.hpp"

namespace tandem::hal::can {
namespace {

std::optional<UdpAddress> parse_address(const std::string& text, std::string& error) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos) {
    error = "'" + text + "' needs HOST:PORT";
    return std::nullopt;
  }
  UdpAddress a;
  a.host = text.substr(0, colon);
  in_addr probe{};
  if (inet_pton(AF_INET, a.host.c_str(), &probe) != 1) {
    error = "'" + a.host + "' is not a numeric IPv4 address";
    return std::nullopt;
  }
  const std::string port = text.substr(colon + 1);
  char* end = nullptr;
  const long n = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || n < 0 || n > 65535) {
    error = "'" + port + "' is not a port (0 to 65535)";
    return std::nullopt;
  }
  a.port = static_cast<std::uint16_t>(n);
  return a;
}

sockaddr_in to_sockaddr(const UdpAddress& a) {
  sockaddr_in s{};
  s.sin_family = AF_INET;
  s.sin_port = htons(a.port);
  inet_pton(AF_INET, a.host.c_str(), &s.sin_addr);
  return s;
}

}  // namespace

struct UdpTransport::Peer {
  sockaddr_in address{};
  bool known = false;
  bool fixed = false;
};

std::optional<UdpBus> parse_udp_bus(const std::string& text, std::string& error) {
  const std::string scheme = "udp://";
  if (text.rfind(scheme, 0) != 0) {
    error = "'" + text + "' is not udp://HOST:PORT[,HOST:PORT]";
    return std::nullopt;
  }
  const std::string rest = text.substr(scheme.size());
  const std::size_t comma = rest.find(',');
  UdpBus bus;
  auto local = parse_address(rest.substr(0, comma), error);
  if (!local) return std::nullopt;
  bus.local = *local;
  if (comma != std::string::npos) {
    auto peer = parse_address(rest.substr(comma + 1), error);
    if (!peer) return std::nullopt;
    bus.peer = *peer;
  }
  return bus;
}

UdpTransport::UdpTransport(const UdpBus& bus) : peer_(std::make_unique<Peer>()) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0)
    throw std::runtime_error(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  const sockaddr_in local = to_sockaddr(bus.local);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot bind " + bus.local.host + ":" +
                             std::to_string(bus.local.port) + ": " + why);
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
  if (bus.peer) {
    peer_->address = to_sockaddr(*bus.peer);
    peer_->known = peer_->fixed = true;
  }
}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpTransport::send(const CanFrame& frame) { return send_all({frame}); }

bool UdpTransport::send_all(const std::vector<CanFrame>& frames) {
  if (frames.empty()) return true;
  if (!peer_->known) {
    stats_.send_errors += static_cast<long>(frames.size());
    stats_.last_error = "no peer to send to yet (none given and none heard from)";
    return false;
  }
  // As many frames per packet as fit one Ethernet frame.
  bool ok = true;
  std::size_t at = 0;
  while (at < frames.size()) {
    std::vector<CanFrame> batch;
    std::size_t bytes = 5;
    while (at < frames.size() && bytes + 13 <= kCannelloniMaxPacket) {
      batch.push_back(frames[at++]);
      bytes += 5 + batch.back().size;
    }
    const std::vector<std::uint8_t> packet = encode_cannelloni(sequence_++, batch);
    const ssize_t sent =
        ::sendto(fd_, packet.data(), packet.size(), 0,
                 reinterpret_cast<const sockaddr*>(&peer_->address), sizeof peer_->address);
    if (sent != static_cast<ssize_t>(packet.size())) {
      stats_.send_errors += static_cast<long>(batch.size());
      stats_.last_error = std::string("sendto: ") + std::strerror(errno);
      ok = false;
      continue;
    }
    stats_.frames_sent += static_cast<long>(batch.size());
    stats_.bytes_sent += static_cast<long>(packet.size());
  }
  return ok;
}

std::vector<CanFrame> UdpTransport::receive() {
  std::vector<CanFrame> out;
  std::uint8_t buffer[65536];
  while (true) {
    sockaddr_in from{};
    socklen_t length = sizeof from;
    const ssize_t n =
        ::recvfrom(fd_, buffer, sizeof buffer, 0, reinterpret_cast<sockaddr*>(&from), &length);
    if (n < 0) break;  // EAGAIN: nothing more; other errors are counted as none arrived
    stats_.bytes_received += n;
    std::string error;
    const std::optional<CannelloniPacket> packet =
        decode_cannelloni(buffer, static_cast<std::size_t>(n), error);
    if (!packet) {
      ++stats_.receive_errors;
      stats_.last_error = error;
      continue;
    }
    if (!peer_->fixed) {
      peer_->address = from;
      peer_->known = true;
    }
    stats_.frames_received += static_cast<long>(packet->frames.size());
    out.insert(out.end(), packet->frames.begin(), packet->frames.end());
  }
  return out;
}

}  // namespace tandem::hal::can
