// A .btlog written by tandem, read back by a reader written from the format's
// documentation alone (BehaviorTree.CPP's bt_file_logger_v2.h): header, the tree's XML
// with a _uid on every node, the first timestamp, then every status change in order.

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "executor/btlog.hpp"
#include "tests/executor/tree_runner.hpp"

namespace tandem::executor {
namespace {

using testing::TreeRunner;
using testing::v4;

struct Transition {
  std::uint64_t usec;
  int uid;
  int status;
};

struct Log {
  std::string magic;
  int protocol = -1;
  std::string xml;
  std::int64_t first = 0;
  std::vector<Transition> transitions;
  std::size_t trailing = 0;  // bytes that make no whole transition
};

std::uint64_t little_endian(const std::string& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int k = bytes - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

Log read_btlog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Log log;
  log.magic = b.substr(0, 18);
  log.protocol = static_cast<unsigned char>(b.at(18));
  const auto size = static_cast<std::size_t>(little_endian(b, 19, 4));
  log.xml = b.substr(23, size);
  std::size_t at = 23 + size;
  log.first = static_cast<std::int64_t>(little_endian(b, at, 8));
  at += 8;
  for (; at + 9 <= b.size(); at += 9) {
    log.transitions.push_back({little_endian(b, at, 6),
                               static_cast<int>(little_endian(b, at + 6, 2)),
                               static_cast<int>(little_endian(b, at + 8, 1))});
  }
  log.trailing = b.size() - at;
  return log;
}

int status_code(NodeStatus s) {
  return s == NodeStatus::kIdle      ? 0
         : s == NodeStatus::kRunning ? 1
         : s == NodeStatus::kSuccess ? 2
         : s == NodeStatus::kFailure ? 3
                                     : 4;
}

TEST(Btlog, EveryTransitionReadsBackAsTheTraceHadIt) {
  TreeRunner r(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\">"
      "<ReactiveSequence><ScriptCondition code=\"go\"/><SubTree ID=\"Work\"/></ReactiveSequence>"
      "</BehaviorTree><BehaviorTree ID=\"Work\"><Sequence><TestAction running_ticks=\"2\"/>"
      "<Script code=\"done := true\"/></Sequence></BehaviorTree></root>");
  TraceRecorder trace("t", r.tree().context());
  r.tree().context().observer = &trace;
  r.tree().blackboard().set("go", true);
  for (int k = 0; k < 6; ++k) {
    if (k == 2) r.tree().blackboard().set("go", false);  // a halt on the way
    if (k == 3) r.tree().blackboard().set("go", true);
    r.tick(0.25);
  }
  ASSERT_TRUE(std::any_of(trace.events().begin(), trace.events().end(),
                          [](const TraceEvent& e) { return e.halted; }));
  const std::string path =
      (std::filesystem::temp_directory_path() / "tandem_btlog_test.btlog").string();
  ASSERT_FALSE(write_btlog(r.tree(), trace.events(), path, 1'700'000'000'000'000));
  const Log log = read_btlog(path);
  std::filesystem::remove(path);

  EXPECT_EQ(log.magic, "BTCPP4-FileLogger2");
  EXPECT_EQ(log.protocol, 1);
  EXPECT_EQ(log.first, 1'700'000'000'000'000);
  EXPECT_EQ(log.trailing, 0u);
  // The XML names every node by its uid, the subtree in a BehaviorTree of its own.
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(log.xml.c_str()), tinyxml2::XML_SUCCESS) << log.xml;
  std::set<int> uids;
  int trees = 0;
  std::vector<const tinyxml2::XMLElement*> todo = {doc.RootElement()};
  while (!todo.empty()) {
    const tinyxml2::XMLElement* e = todo.back();
    todo.pop_back();
    if (std::string(e->Name()) == "BehaviorTree") ++trees;
    if (e->Attribute("_uid") != nullptr) uids.insert(e->IntAttribute("_uid"));
    for (auto* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
      todo.push_back(c);
  }
  EXPECT_EQ(trees, 2);
  EXPECT_EQ(uids.size(), r.tree().nodes().size());
  // Every status change, in order, with its time.
  std::vector<TraceEvent> changes;
  for (const TraceEvent& e : trace.events()) {
    if (!e.halted) changes.push_back(e);
  }
  ASSERT_EQ(log.transitions.size(), changes.size());
  ASSERT_FALSE(changes.empty());
  for (std::size_t k = 0; k < changes.size(); ++k) {
    EXPECT_EQ(log.transitions[k].uid, changes[k].uid) << k;
    EXPECT_EQ(log.transitions[k].status, status_code(changes[k].to)) << k;
    EXPECT_EQ(log.transitions[k].usec,
              static_cast<std::uint64_t>(std::llround(changes[k].time * 1e6)))
        << k;
    if (k > 0) {
      EXPECT_GE(log.transitions[k].usec, log.transitions[k - 1].usec);
    }
  }
}

TEST(Btlog, ANameGroot2CannotReadIsRefused) {
  TreeRunner r(v4("<AlwaysSuccess/>"));
  r.tick();
  const auto error = write_btlog(r.tree(), {}, "run.log", 0);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("*.btlog"), std::string::npos) << *error;
}

}  // namespace
}  // namespace tandem::executor
