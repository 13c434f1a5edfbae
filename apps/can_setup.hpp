#pragma once
// What `tandem ecu` and `tandem execute --hal can` agree on without talking: each
// machine's bus address (0x20 plus its place in the site's machine list), the address
// of the controller that drives it (0x10 plus the same: one controller per machine when
// each runs on its own computer, `execute --only`), sensing's, and how a --bus text
// becomes a UDP link.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "hal/can/udp_transport.hpp"
#include "site/site.hpp"

namespace tandem::apps {

constexpr std::uint8_t kSensingAddress = 0x30;

/// The machine's address, or nullopt for a machine the site lacks.
[[nodiscard]] std::optional<std::uint8_t> machine_address(const site::Site& site,
                                                          const std::string& id);
/// The address of the controller that drives the machine: its ECU obeys no other, and
/// stops when that one falls silent.
[[nodiscard]] std::optional<std::uint8_t> controller_address(const site::Site& site,
                                                             const std::string& id);

/// The UDP link of "udp://HOST:PORT[,HOST:PORT]"; nullptr with `error` saying why.
[[nodiscard]] std::unique_ptr<hal::can::UdpTransport> open_bus(const std::string& bus,
                                                               std::string& error);

}  // namespace tandem::apps
