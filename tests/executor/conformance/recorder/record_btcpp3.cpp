// The recorder for the ROS2-TMS dialect's traces (v3_*.trace), from BehaviorTree.CPP 3.8.8
// (commit 9d624dc7; its src/ and include/ are those of 3.8.7): as record_btcpp4.cpp, with
// Tree::tickRoot() once per step, and UIDs counted from the root's (3.8 numbers every node
// built in the process). Not built with tandem; build it against BehaviorTree.CPP 3.8:
//   g++ -std=c++17 -I<btcpp3>/include record_btcpp3.cpp libbehaviortree_cpp_v3.a
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include "behaviortree_cpp_v3/bt_factory.h"
#include "behaviortree_cpp_v3/loggers/abstract_logger.h"

using namespace BT;

class TestAction : public StatefulActionNode {
 public:
  TestAction(const std::string& name, const NodeConfiguration& config)
      : StatefulActionNode(name, config) {}
  static PortsList providedPorts() {
    return {InputPort<int>("running_ticks", 0, "ticks RUNNING before the result"),
            InputPort<std::string>("result", "SUCCESS", "SUCCESS or FAILURE")};
  }
  NodeStatus onStart() override {
    running_ = getInput<int>("running_ticks").value();
    const std::string r = getInput<std::string>("result").value();
    result_ = r == "FAILURE" ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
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
    std::printf("%d %u %s -> %s\n", tick, node.UID() - base,
                std::string(toStr(prev, false)).c_str(), std::string(toStr(status, false)).c_str());
  }
  void flush() override {}
  int tick = 0;
  unsigned base = 0;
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
    // UIDs count every node built in the process: number them from the root's.
    unsigned lowest = 65535;
    for (auto& n : tree.nodes) lowest = std::min<unsigned>(lowest, n->UID());
    Rec rec(tree.rootNode());
    rec.base = lowest - 1;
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
      const NodeStatus s = tree.tickRoot();
      std::printf("%d RETURNED %s\n", k, std::string(toStr(s, false)).c_str());
    }
  } catch (const std::exception& e) {
    std::printf("EXCEPTION %s\n", e.what());
    return 1;
  }
}
