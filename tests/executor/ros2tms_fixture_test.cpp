// The two real trees from the paper's authors' experiment, unchanged, run together on
// scripted machines and the in-memory Global Blackboard, with a small sensing model
// that sets SENSING_* flags from what the machines did.

#include <set>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "executor/global_blackboard.hpp"
#include "executor/multi_tree_runner.hpp"
#include "executor/services.hpp"
#include "executor/trace.hpp"
#include "executor/xml_loader.hpp"
#include "hal/scripted_machine.hpp"
#include "site/site_loader.hpp"

namespace tandem::executor {
namespace {

constexpr const char* kZx200 = "tests/fixtures/ros2-tms/0818_155923_ZX200_BT_formed.xml";
constexpr const char* kMst110cr = "tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml";

struct SensingModel {
  /// LOADED becomes true this long after the soil lands in the bed.
  double latency_s = 1.0;
  /// Whether the sensor sees the load while the bucket is still over the bed. The
  /// real LiDAR does not (occlusion), which is why the authors' trees work.
  bool sees_through_bucket = false;
};

class Site {
 public:
  explicit Site(SensingModel sensing, std::optional<Dialect> dialect = std::nullopt)
      : sensing_(sensing) {
    site_ = *site::load_site_file("assets/sites/paper_site.json").site;
    flags_ = std::make_unique<MemoryGlobalBlackboard>(&site_);
    LoadOptions options;
    options.dialect = dialect;
    runner_.add("excavator", load(kZx200, options), services());
    runner_.add("dump_truck", load(kMst110cr, options), services());
  }

  /// The last status changes, for failure messages.
  std::string tail(std::size_t n = 40) const {
    const auto& events = runner_.trace();
    std::string out;
    for (std::size_t i = events.size() > n ? events.size() - n : 0; i < events.size(); ++i) {
      out += std::string(events[i].tree) + " " + format_trace_line(events[i]) + "\n";
    }
    return out;
  }

  /// Ticks both trees at 10 Hz until both end or `limit_s` passes.
  void run(double limit_s) {
    while (clock_.now() < limit_s && !runner_.step()) {
      update_sensing();
      clock_.advance(0.1);
    }
  }
  bool excavator_done() const { return runner_.result(0) == NodeStatus::kSuccess; }
  bool truck_done() const { return runner_.result(1) == NodeStatus::kSuccess; }
  Tree& excavator_tree() const { return runner_.tree(0); }

  std::vector<std::string> machine_writes() const {
    std::vector<std::string> out;
    for (const AuditEntry& a : flags_->audit()) {
      if (a.writer == "site" || a.writer == "sensing") continue;
      out.push_back(a.writer + " " + a.flag + "=" + common::to_string(a.value) +
                    (a.accepted ? "" : " REFUSED"));
    }
    return out;
  }
  static std::vector<std::string> commands(const hal::ScriptedMachine& m) {
    std::vector<std::string> out;
    for (const hal::Command& c : m.received()) {
      out.push_back(std::string(hal::command_name(c.body)) + (c.plan_only ? " (plan)" : ""));
    }
    return out;
  }

  hal::ManualClock clock_;
  hal::ScriptedMachine zx200_{"zx200", clock_, 2.0};
  hal::ScriptedMachine mst110cr_{"mst110cr_2", clock_, 3.0};
  MultiTreeRunner runner_{clock_, 10.0};

 private:
  static std::unique_ptr<Tree> load(const char* file, const LoadOptions& options) {
    TreeLoadResult r = load_tree_file(file, options);
    for (const auto& d : r.diagnostics) ADD_FAILURE() << d.format();
    return std::move(r.tree);
  }
  ExecutorServices services() {
    ExecutorServices s;
    s.flags = flags_.get();
    s.site = &site_;
    s.machines = {{"zx200", &zx200_}, {"mst110cr_2", &mst110cr_}};
    s.gate = &gate_;
    return s;
  }

  // The index of the last command named `name`, and whether it has ended.
  static std::optional<std::size_t> last(const hal::ScriptedMachine& m, std::string_view name) {
    std::optional<std::size_t> found;
    for (std::size_t i = 0; i < m.received().size(); ++i) {
      if (hal::command_name(m.received()[i].body) == name && !m.received()[i].plan_only) found = i;
    }
    return found;
  }
  bool ended(const hal::ScriptedMachine& m, std::size_t index) const {
    return m.status(index + 1).state != hal::CommandState::kRunning;
  }

  void update_sensing() {
    const double now = clock_.now();
    // Arrival: the truck's first drive (LOAD_PATH) has ended and no second one started.
    const auto drives = std::count_if(
        mst110cr_.received().begin(), mst110cr_.received().end(),
        [](const hal::Command& c) { return std::holds_alternative<hal::FollowWaypoints>(c.body); });
    const bool arrived = drives == 1 && ended(mst110cr_, *last(mst110cr_, "follow_waypoints"));
    write("SENSING_ARRIVAL_FLG", arrived);
    // Loaded: soil lands while the bucket opens; the sensor sees it once the release
    // has ended and the bucket no longer hides the bed, unless it sees through it.
    if (!landed_at_) {
      if (auto release = last(zx200_, "release_bucket")) {
        if (sensing_.sees_through_bucket || ended(zx200_, *release)) landed_at_ = now;
      }
    }
    if (landed_at_ && now >= *landed_at_ + sensing_.latency_s) write("SENSING_LOADED_FLG", true);
  }
  void write(const char* flag, bool value) {
    auto current = flags_->read(flag);
    if (current && current->value == Value{value}) return;
    EXPECT_FALSE(flags_->write(flag, value, "sensing", clock_.now()));
  }

  SensingModel sensing_;
  site::Site site_;
  std::unique_ptr<MemoryGlobalBlackboard> flags_;
  AutoConfirmGate gate_;
  std::optional<double> landed_at_;
};

TEST(AuthorsTrees, RunToCompletionWithFlagsInTheOrderTheTreesImply) {
  Site s(SensingModel{});
  ASSERT_EQ(s.runner_.size(), 2u);
  EXPECT_EQ(s.excavator_tree().dialect(), Dialect::kRos2Tms);
  s.run(600);
  EXPECT_TRUE(s.excavator_done()) << s.tail();
  EXPECT_TRUE(s.truck_done()) << s.tail();
  EXPECT_THAT(
      s.machine_writes(),
      ::testing::ElementsAre(
          "excavator ZX200_INITIAL_POSE_FLG=false", "excavator MST110CR_ARRIVAL_FLG=false",
          "dump_truck ZX200_INITIAL_POSE_FLG=false", "dump_truck MST110CR_ARRIVAL_FLG=false",
          "excavator ZX200_INITIAL_POSE_FLG=true", "dump_truck MST110CR_ARRIVAL_FLG=true",
          "excavator ZX200_INITIAL_POSE_FLG=false", "excavator ZX200_INITIAL_POSE_FLG=true",
          "dump_truck MST110CR_ARRIVAL_FLG=false"));
  EXPECT_THAT(Site::commands(s.zx200_),
              ::testing::ElementsAre("change_pose", "excavate (plan)", "excavate", "change_pose",
                                     "change_pose", "change_pose (plan)", "change_pose",
                                     "release_bucket", "change_pose"));
  EXPECT_THAT(Site::commands(s.mst110cr_),
              ::testing::ElementsAre("follow_waypoints", "follow_waypoints", "set_vessel_angle",
                                     "set_vessel_angle"));
}

// DESIGN.md: a gate its own step can falsify. If sensing reports the bed loaded
// while the release still runs, 3.8 blocks the excavator's tree forever; nothing is
// halted and the machine finishes its command regardless.
TEST(AuthorsTrees, FastSensingBlocksTheExcavatorTreeUnder38) {
  Site s(SensingModel{0.0, true});
  s.run(300);
  EXPECT_FALSE(s.excavator_done());
  EXPECT_TRUE(s.excavator_tree().waiting());
  EXPECT_FALSE(s.truck_done());
  EXPECT_EQ(Site::commands(s.zx200_).back(), "release_bucket");
  EXPECT_EQ(s.zx200_.status(s.zx200_.received().size()).state, hal::CommandState::kSucceeded);
}

// The same trees with 4.x semantics: the falsified gate halts the release instead.
TEST(AuthorsTrees, FastSensingHaltsTheReleaseUnder4x) {
  Site s(SensingModel{0.0, true}, Dialect::kBtcpp4);
  s.run(300);
  EXPECT_FALSE(s.excavator_done());
  EXPECT_FALSE(s.excavator_tree().waiting());
  EXPECT_EQ(Site::commands(s.zx200_).back(), "release_bucket");
  EXPECT_EQ(s.zx200_.status(s.zx200_.received().size()).state, hal::CommandState::kCancelled);
}

}  // namespace
}  // namespace tandem::executor

namespace tandem::executor {
namespace {

TEST(AuthorsTrees, TraceIsOneOrderedJsonLinesStreamOverBothTrees) {
  Site s(SensingModel{});
  s.run(600);
  std::ostringstream out;
  s.runner_.write_json_lines(out);
  std::istringstream lines(out.str());
  std::string line;
  std::set<std::string> trees;
  double last_time = 0;
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    ASSERT_EQ(line.front(), '{');
    const auto t = line.find("\"t\":");
    const double time = std::stod(line.substr(t + 4));
    EXPECT_GE(time, last_time);
    last_time = time;
    const auto tree = line.find("\"tree\":\"");
    trees.insert(line.substr(tree + 8, line.find('"', tree + 8) - tree - 8));
  }
  EXPECT_GT(count, 100);
  EXPECT_EQ(trees, (std::set<std::string>{"excavator", "dump_truck"}));
}

}  // namespace
}  // namespace tandem::executor
