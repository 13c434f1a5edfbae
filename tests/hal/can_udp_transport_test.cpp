// UDP in cannelloni's framing between two real sockets on 127.0.0.1: frames arrive in
// order, the listening side learns its peer, and a packet that is not cannelloni's is
// counted and dropped, never thrown.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hal/can/udp_transport.hpp"

namespace tandem::hal::can {
namespace {

using ::testing::HasSubstr;

// Receives until `n` frames came (the loopback delivers within the send; the bound is
// only against a hang).
std::vector<CanFrame> receive_n(UdpTransport& t, std::size_t n) {
  std::vector<CanFrame> out;
  for (int tries = 0; tries < 100000 && out.size() < n; ++tries) {
    std::vector<CanFrame> more = t.receive();
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

TEST(CanUdpTransport, FramesCrossTwoSocketsAndTheListenerLearnsItsPeer) {
  std::string error;
  const auto ecu_bus = parse_udp_bus("udp://127.0.0.1:0", error);
  ASSERT_TRUE(ecu_bus) << error;
  UdpTransport ecu(*ecu_bus);
  const auto controller_bus =
      parse_udp_bus("udp://127.0.0.1:0,127.0.0.1:" + std::to_string(ecu.local_port()), error);
  ASSERT_TRUE(controller_bus) << error;
  UdpTransport controller(*controller_bus);
  // The ECU has heard from nobody: it cannot send yet, and says why.
  EXPECT_FALSE(ecu.send(CanFrame{}));
  EXPECT_THAT(ecu.stats().last_error, HasSubstr("no peer"));
  std::vector<CanFrame> sent;
  for (std::uint8_t k = 0; k < 200; ++k) {
    CanFrame f;
    f.id = 0x0C100000u | k;
    f.size = 8;
    f.data.fill(k);
    sent.push_back(f);
  }
  ASSERT_TRUE(controller.send_all(sent));
  EXPECT_EQ(receive_n(ecu, sent.size()), sent);
  ASSERT_TRUE(ecu.send(sent[5]));
  EXPECT_EQ(receive_n(controller, 1), std::vector<CanFrame>{sent[5]});
  EXPECT_EQ(controller.stats().frames_sent, 200);
  EXPECT_EQ(ecu.stats().frames_received, 200);

  // Garbage on the ECU's port: counted, nothing read from it.
  const int raw = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(ecu.local_port());
  inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  const char junk[] = "not cannelloni";
  ASSERT_EQ(::sendto(raw, junk, sizeof junk, 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
            static_cast<ssize_t>(sizeof junk));
  ::close(raw);
  for (int tries = 0; tries < 100000 && ecu.stats().receive_errors == 0; ++tries)
    (void)ecu.receive();
  EXPECT_EQ(ecu.stats().receive_errors, 1);
  EXPECT_THAT(ecu.stats().last_error, HasSubstr("version"));
}

TEST(CanUdpTransport, BadBusesAreNamed) {
  std::string error;
  EXPECT_FALSE(parse_udp_bus("tcp://1.2.3.4:5", error));
  EXPECT_THAT(error, HasSubstr("udp://"));
  EXPECT_FALSE(parse_udp_bus("udp://localhost:5", error));
  EXPECT_THAT(error, HasSubstr("numeric IPv4"));
  EXPECT_FALSE(parse_udp_bus("udp://127.0.0.1:70000", error));
  EXPECT_THAT(error, HasSubstr("not a port"));
  EXPECT_FALSE(parse_udp_bus("udp://127.0.0.1:5,127.0.0.1", error));
  EXPECT_THAT(error, HasSubstr("HOST:PORT"));
}

}  // namespace
}  // namespace tandem::hal::can
