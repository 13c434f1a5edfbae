// The node catalog: every registered node with ports, types, defaults and
// descriptions, as JSON or as a Groot2 <TreeNodesModel>.

#include <iostream>

#include <tinyxml2.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "executor/node_registry.hpp"

namespace tandem::apps {
namespace {

const char* direction(executor::PortDirection d) {
  switch (d) {
    case executor::PortDirection::kInput:
      return "input";
    case executor::PortDirection::kOutput:
      return "output";
    case executor::PortDirection::kInOut:
      return "inout";
  }
  return "?";
}

}  // namespace

nlohmann::json node_catalog_json() {
  nlohmann::json nodes = nlohmann::json::array();
  for (const executor::NodeManifest& m : executor::builtin_registry().all()) {
    nlohmann::json ports = nlohmann::json::array();
    for (const executor::PortInfo& p : m.ports) {
      nlohmann::json port = {{"name", p.name},
                             {"direction", direction(p.direction)},
                             {"type", p.type},
                             {"required", p.required},
                             {"description", p.description}};
      if (p.default_value) port["default"] = *p.default_value;
      ports.push_back(std::move(port));
    }
    nodes.push_back({{"id", m.id},
                     {"kind", std::string(executor::to_string(m.kind))},
                     {"description", m.description},
                     {"children", {{"min", m.min_children}, {"max", m.max_children}}},
                     {"ports", std::move(ports)}});
  }
  return {{"nodes", std::move(nodes)}};
}

std::string node_catalog_groot() {
  tinyxml2::XMLDocument doc;
  auto* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertEndChild(root);
  auto* model = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(model);
  for (const executor::NodeManifest& m : executor::builtin_registry().all()) {
    auto* e = doc.NewElement(std::string(executor::to_string(m.kind)).c_str());
    e->SetAttribute("ID", m.id.c_str());
    for (const executor::PortInfo& p : m.ports) {
      const std::string tag = std::string(direction(p.direction)) + "_port";
      auto* port = doc.NewElement(tag.c_str());
      port->SetAttribute("name", p.name.c_str());
      port->SetAttribute("type", p.type.c_str());
      if (p.default_value) port->SetAttribute("default", p.default_value->c_str());
      port->SetText(p.description.c_str());
      e->InsertEndChild(port);
    }
    model->InsertEndChild(e);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

std::string node_catalog_text() {
  std::string out;
  for (const executor::NodeManifest& m : executor::builtin_registry().all()) {
    out += "- " + m.id + " (" + std::string(executor::to_string(m.kind));
    if (m.max_children != 0) {
      out += ", " + std::to_string(m.min_children) + ".." +
             (m.max_children < 0 ? std::string("any") : std::to_string(m.max_children)) +
             " children";
    }
    out += "): " + m.description;
    for (const executor::PortInfo& p : m.ports) {
      out += "\n    " + p.name + " (" + direction(p.direction) + ", " + p.type +
             (p.default_value ? ", default " + *p.default_value
              : p.required    ? ", required"
                              : "") +
             ")" + (p.description.empty() ? "" : ": " + p.description);
    }
    out += "\n";
  }
  return out;
}

int print_node_catalog(bool json, bool groot) {
  if (json == groot) {
    std::cerr << "bt nodes: give exactly one of --json or --groot\n";
    return kUsage;
  }
  std::cout << (json ? dump_json(node_catalog_json()) + "\n" : node_catalog_groot());
  return kOk;
}

}  // namespace tandem::apps
