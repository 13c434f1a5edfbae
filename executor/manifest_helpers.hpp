#pragma once
// Short forms for writing node manifests: ports and factories. Used by the files that
// register nodes (builtin_nodes.cpp, ros2tms/ros2tms_catalog.cpp).

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "executor/node_registry.hpp"

namespace tandem::executor::manifest {

/// An input port; required unless it has a default.
inline PortInfo in(std::string name, std::string type, std::string description,
                   std::optional<std::string> default_value = std::nullopt) {
  PortInfo p{std::move(name),          PortDirection::kInput,  std::move(type),
             std::move(default_value), std::move(description), false};
  p.required = !p.default_value.has_value();
  return p;
}

/// A required port the node reads and writes.
inline PortInfo inout(std::string name, std::string type, std::string description) {
  return {std::move(name), PortDirection::kInOut,  std::move(type),
          std::nullopt,    std::move(description), true};
}

/// An output port that may be left unconnected.
inline PortInfo out(std::string name, std::string type, std::string description) {
  return {std::move(name), PortDirection::kOutput, std::move(type),
          std::nullopt,    std::move(description), false};
}

/// An input port that may be left out and has no default.
inline PortInfo optional_in(std::string name, std::string type, std::string description) {
  return {std::move(name), PortDirection::kInput,  std::move(type),
          std::nullopt,    std::move(description), false};
}

/// A factory building T from the node's config and `extra` constructor arguments.
template <typename T, typename... Extra>
std::function<std::unique_ptr<TreeNode>(NodeConfig)> make(Extra... extra) {
  return [=](NodeConfig c) -> std::unique_ptr<TreeNode> {
    return std::make_unique<T>(std::move(c), extra...);
  };
}

}  // namespace tandem::executor::manifest
