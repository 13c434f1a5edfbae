// The recorder that made the .trace files beside it from BehaviorTree.CPP 4.10.0
// (commit 879522c7): not built with tandem and not needed by its tests, kept to show how
// each trace was made. Build it against BehaviorTree.CPP outside the repository:
//   g++ -std=c++17 -I<btcpp>/include record_btcpp4.cpp libbehaviortree_cpp.a libtinyxml2.a
// then `./a.out tree.xml`. Each tree is ticked with tickExactlyOnce() once per step; the
// directive in its XML, <!-- conformance: ticks=N set@K:key=value ... -->, says how many
// ticks and which blackboard values are set before which tick (true/false as bool,
// integers as int, anything else as string).
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/abstract_logger.h"

using namespace BT;

class TestAction : public StatefulActionNode {
 public:
  TestAction(const std::string& name, const NodeConfig& config)
      : StatefulActionNode(name, config) {}
  static PortsList providedPorts() {
    return {InputPort<int>("running_ticks", 0, "ticks RUNNING before the result"),
            InputPort<std::string>("result", "SUCCESS", "SUCCESS or FAILURE")};
  }
  NodeStatus onStart() override {
    running_ = getInput<int>("running_ticks").value();
    result_ = convertFromString<NodeStatus>(getInput<std::string>("result").value());
    ticks_ = 0;
    return step();
  }
  NodeStatus onRunning() override { return step(); }
  void onHalted() override {}

 private:
  NodeStatus step() {
    if (ticks_ < running_) {
      ++ticks_;
      return NodeStatus::RUNNING;
    }
    return result_;
  }
  int running_ = 0, ticks_ = 0;
  NodeStatus result_ = NodeStatus::SUCCESS;
};

struct Rec : public StatusChangeLogger {
  explicit Rec(TreeNode* root) : StatusChangeLogger(root) {}
  void callback(Duration, const TreeNode& node, NodeStatus prev, NodeStatus status) override {
    std::printf("%d %u %s -> %s\n", tick, node.UID(), toStr(prev, false).c_str(),
                toStr(status, false).c_str());
  }
  void flush() override {}
  int tick = 0;
};

int main(int argc, char** argv) {
  std::ifstream in(argv[1]);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  std::smatch m;
  int ticks = 1;
  std::vector<std::tuple<int, std::string, std::string>> sets;
  if (std::regex_search(xml, m, std::regex("conformance:([^>]*)-->"))) {
    std::stringstream d(m[1].str());
    std::string tok;
    while (d >> tok) {
      if (tok.rfind("ticks=", 0) == 0) ticks = std::stoi(tok.substr(6));
      if (tok.rfind("set@", 0) == 0) {
        auto colon = tok.find(':'), eq = tok.find('=');
        sets.emplace_back(std::stoi(tok.substr(4, colon - 4)),
                          tok.substr(colon + 1, eq - colon - 1), tok.substr(eq + 1));
      }
    }
  }
  BehaviorTreeFactory factory;
  factory.registerNodeType<TestAction>("TestAction");
  try {
    auto tree = factory.createTreeFromText(xml);
    Rec rec(tree.rootNode());
    for (int k = 1; k <= ticks; ++k) {
      for (auto& [at, key, value] : sets) {
        if (at != k) continue;
        auto bb = tree.rootBlackboard();
        if (value == "true" || value == "false")
          bb->set<bool>(key, value == "true");
        else if (std::regex_match(value, std::regex("-?[0-9]+")))
          bb->set<int>(key, std::stoi(value));
        else
          bb->set<std::string>(key, value);
      }
      rec.tick = k;
      const NodeStatus s = tree.tickExactlyOnce();
      std::printf("%d RETURNED %s\n", k, toStr(s, false).c_str());
    }
  } catch (const std::exception& e) {
    std::printf("EXCEPTION %s\n", e.what());
    return 1;
  }
}
