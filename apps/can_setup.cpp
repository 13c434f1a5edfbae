#include "apps/can_setup.hpp"

#include <stdexcept>

namespace tandem::apps {

std::optional<std::uint8_t> machine_address(const site::Site& site, const std::string& id) {
  for (std::size_t k = 0; k < site.machines.size(); ++k) {
    if (site.machines[k].id == id && k < 0x10) return static_cast<std::uint8_t>(0x20 + k);
  }
  return std::nullopt;
}

std::optional<std::uint8_t> controller_address(const site::Site& site, const std::string& id) {
  const std::optional<std::uint8_t> machine = machine_address(site, id);
  if (!machine) return std::nullopt;
  return static_cast<std::uint8_t>(*machine - 0x10);
}

std::unique_ptr<hal::can::UdpTransport> open_bus(const std::string& bus, std::string& error) {
  const std::optional<hal::can::UdpBus> parsed = hal::can::parse_udp_bus(bus, error);
  if (!parsed) {
    error = "--bus " + bus + ": " + error;
    return nullptr;
  }
  try {
    return std::make_unique<hal::can::UdpTransport>(*parsed);
  } catch (const std::runtime_error& e) {
    error = "--bus " + bus + ": " + e.what();
    return nullptr;
  }
}

}  // namespace tandem::apps
