// Trace-for-trace conformance with BehaviorTree.CPP 4.10: every tree in
// tests/executor/conformance/ is ticked once per step, as BehaviorTree.CPP's
// tickExactlyOnce() does, with the blackboard values its directive sets before a tick,
// and its status changes must be those BehaviorTree.CPP recorded for it (the .trace
// file beside it names the commit it came from; README.md says how it was made).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "executor/node_registry.hpp"
#include "executor/trace.hpp"
#include "executor/xml_loader.hpp"
#include "hal/clock.hpp"

namespace tandem::executor {
namespace {

namespace fs = std::filesystem;
const fs::path kDir = "tests/executor/conformance";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Directive {
  int ticks = 1;
  struct Set {
    int before_tick;
    std::string key;
    std::string value;
  };
  std::vector<Set> sets;
};

// <!-- conformance: ticks=N set@K:key=value ... -->
Directive directive_of(const std::string& xml) {
  Directive d;
  std::smatch m;
  if (!std::regex_search(xml, m, std::regex("conformance:([^>]*)-->"))) return d;
  std::stringstream words(m[1].str());
  std::string w;
  while (words >> w) {
    if (w.rfind("ticks=", 0) == 0) d.ticks = std::stoi(w.substr(6));
    if (w.rfind("set@", 0) == 0) {
      const auto colon = w.find(':');
      const auto eq = w.find('=');
      d.sets.push_back({std::stoi(w.substr(4, colon - 4)), w.substr(colon + 1, eq - colon - 1),
                        w.substr(eq + 1)});
    }
  }
  return d;
}

// As the recorder typed them: true/false a bool, an integer an int, else a string.
Value typed(const std::string& v) {
  if (v == "true" || v == "false") return Value{v == "true"};
  if (std::regex_match(v, std::regex("-?[0-9]+"))) return Value{std::int64_t{std::stoll(v)}};
  return Value{v};
}

// The status changes (halts are not events in BehaviorTree.CPP: a halted node shows as
// its change to IDLE) and what each tick returned.
std::vector<std::string> our_trace(const fs::path& file, const Directive& d) {
  TreeLoadResult r = load_tree_xml(read(file), file.string(), {});
  std::vector<std::string> lines;
  if (!r.tree) {
    for (const auto& diag : r.diagnostics) lines.push_back("LOAD ERROR " + diag.format());
    return lines;
  }
  hal::ManualClock clock;
  TraceRecorder trace("t", r.tree->context());
  r.tree->context().clock = &clock;
  r.tree->context().observer = &trace;
  for (int k = 1; k <= d.ticks; ++k) {
    for (const Directive::Set& s : d.sets) {
      if (s.before_tick == k) r.tree->blackboard().set(s.key, typed(s.value));
    }
    const NodeStatus status = r.tree->tick();
    for (const TraceEvent& e : trace.events()) {
      if (e.halted) continue;
      lines.push_back(std::to_string(k) + " " + std::to_string(e.uid) + " " +
                      std::string(to_string(e.from)) + " -> " + std::string(to_string(e.to)));
    }
    trace.clear();
    lines.push_back(std::to_string(k) + " RETURNED " + std::string(to_string(status)));
    clock.advance(0.1);
  }
  return lines;
}

std::vector<std::string> expected_trace(const fs::path& file) {
  std::vector<std::string> lines;
  std::stringstream in(read(file));
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

TEST(Conformance, EveryTreeTracesAsBehaviorTreeCpp410Does) {
  int trees = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(kDir)) {
    if (e.path().extension() != ".xml") continue;
    ++trees;
    fs::path expected = e.path();
    expected.replace_extension(".trace");
    ASSERT_TRUE(fs::exists(expected)) << expected << " is missing";
    const Directive d = directive_of(read(e.path()));
    EXPECT_EQ(joined(our_trace(e.path(), d)), joined(expected_trace(expected)))
        << e.path().filename().string();
  }
  EXPECT_GE(trees, 60) << "the suite covers every control and decorator node";
}

// Every control and decorator node of the catalog is in at least one tree (by its 4.x
// element name or its 3.x ID), but SequenceStar (README.md says why) and the authors'
// own decorator.
TEST(Conformance, EveryControlAndDecoratorNodeIsTraced) {
  std::string all;
  for (const fs::directory_entry& e : fs::directory_iterator(kDir)) {
    if (e.path().extension() == ".xml") all += read(e.path());
  }
  const NodeRegistry& registry = builtin_registry();
  std::vector<std::string> missing;
  for (const std::string& id : registry.ids()) {
    const NodeManifest* m = registry.find(id);
    if (m->kind != NodeKind::kControl && m->kind != NodeKind::kDecorator) continue;
    if (id == "SequenceStar") continue;  // not in 4.10's default library
    // ROS2-TMS's own decorator, not BehaviorTree.CPP's: ros2tms_fixture_test.cpp has it
    if (id == "KeepRunningUntilFlgup") continue;
    const bool used = std::regex_search(all, std::regex("<" + id + "[ />]")) ||
                      all.find("ID=\"" + id + "\"") != std::string::npos;
    if (!used) missing.push_back(id);
  }
  EXPECT_TRUE(missing.empty()) << "no conformance tree uses: " << ::testing::PrintToString(missing);
}

}  // namespace
}  // namespace tandem::executor
