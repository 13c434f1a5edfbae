// Every node of BehaviorTree.CPP 4.10's built-in library is in tandem's catalog, of the
// same kind, with the same ports, directions and defaults. The list was printed from
// BehaviorTree.CPP 4.10.0's own factory (BehaviorTreeFactory::builtinNodes() and their
// manifests) and is kept as data: btcpp410_builtin_nodes.txt.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "executor/node_registry.hpp"

namespace tandem::executor {
namespace {

std::string direction_name(PortDirection d) {
  switch (d) {
    case PortDirection::kInput:
      return "in";
    case PortDirection::kOutput:
      return "out";
    case PortDirection::kInOut:
      return "inout";
  }
  return "?";
}

TEST(Btcpp410Catalog, EveryBuiltinNodeWithItsPortsAndDefaults) {
  std::ifstream in("tests/executor/btcpp410_builtin_nodes.txt");
  ASSERT_TRUE(in) << "tests/executor/btcpp410_builtin_nodes.txt";
  int nodes = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream words(line);
    std::string id, kind, port;
    words >> id >> kind;
    ++nodes;
    const NodeManifest* m = builtin_registry().find(id);
    if (m == nullptr) {
      ADD_FAILURE() << id << " is not in the catalog";
      continue;
    }
    EXPECT_EQ(to_string(m->kind), kind) << id;
    std::set<std::string> theirs, ours;
    while (words >> port) theirs.insert(port);
    for (const PortInfo& p : m->ports) {
      // BehaviorTree.CPP 3.x spellings tandem also reads are not 4.10's ports.
      if (p.description.find("3.x name") != std::string::npos) continue;
      ours.insert(direction_name(p.direction) + ":" + p.name + "=" + p.default_value.value_or("-"));
    }
    EXPECT_EQ(ours, theirs) << id;
  }
  EXPECT_GE(nodes, 40);
}

}  // namespace
}  // namespace tandem::executor
