#pragma once
// What a run's trees exchanged with the rest of it: every call they made to the
// machines and the human gate and every write to the Global Blackboard, each with its
// answer; the clock of every step that ticked a tree with the flags changed since the
// step before (by sensing or by the trees); and the trees' results after it. Recorded by
// proxies that stand between the trees and the real services; replayed by the same
// proxies to another set of trees without the twin. Replayed trees read the flags as
// they stood (the recorded changes and their own writes), and each of their other calls
// must equal the recorded one, bit for bit: as long as they do, those trees are
// computing what their own run would, and the run around them is the recorded one
// (rehearsal/shared_prefix.hpp).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "executor/global_blackboard.hpp"
#include "executor/node_status.hpp"
#include "executor/services.hpp"
#include "hal/clock.hpp"
#include "hal/machine.hpp"

namespace tandem::site {
class Site;
}

namespace tandem::rehearsal {

/// A replaying proxy met a call other than the tape's next one.
class TapeDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TapeEntry {
  enum class Kind : std::uint8_t { kStep, kWrite, kSend, kStatus, kCancel, kConfirm, kResults };
  Kind kind = Kind::kStep;
  /// The call's arguments, doubles bit for bit (kStep: the clock; kResults: the statuses).
  std::string key;
  std::variant<std::monostate, std::optional<std::string>, hal::CommandId, hal::CommandStatus, bool,
               std::vector<std::pair<std::string, executor::FlagRecord>>>
      answer;  ///< kStep: the flags changed since the step before
};

/// The calls of one run, in order.
struct TreeTape {
  double start = 0;                   ///< the clock when the trees were added
  std::vector<std::string> machines;  ///< the trees' machines, in the runner's order
  std::vector<TapeEntry> entries;
  /// Steps that ticked a tree, in order: the index of each one's kStep entry.
  std::vector<std::size_t> steps;
};

/// The exact text of the call's arguments that a tape compares.
[[nodiscard]] std::string key_of(const hal::Command& command);
[[nodiscard]] std::string key_of(const executor::Value& value);
[[nodiscard]] std::string key_of(double number);

/// The proxies one set of trees reaches the run through. Recording: each call goes to
/// the real service and is written to the tape. Replaying: each call is checked against
/// the tape's next entry and answered from it (TapeDiverged on any difference); nothing
/// real is touched. Live: each call goes to the real service, unrecorded.
class TapedServices {
 public:
  /// kCheck: each call goes to the real service and its answer must be the recorded
  /// one (a run repeated on its own tape; std::logic_error otherwise: not repeatable).
  enum class Mode { kRecord, kReplay, kLive, kCheck };

  /// Proxies that replay `tape` (kReplay), check the run against it (kCheck) or have
  /// gone live. `flags`, `machines` (by model name) and `gate` are the run's real
  /// services and must outlive this (a machine may be null while replaying: nothing
  /// real is asked then). In kReplay, `permissions` are what the replayed trees' own run
  /// would check their writes against: a recorded answer they would not get diverges.
  TapedServices(Mode mode, const TreeTape& tape, executor::GlobalBlackboard& flags,
                const std::map<std::string, hal::Machine*>& machines, executor::HumanGate& gate,
                const site::Site* permissions = nullptr);
  /// Proxies that record into `tape` (the run's flags in memory: each step records
  /// what changed in them).
  [[nodiscard]] static std::unique_ptr<TapedServices> recording(
      TreeTape& tape, executor::MemoryGlobalBlackboard& flags,
      const std::map<std::string, hal::Machine*>& machines, executor::HumanGate& gate);
  ~TapedServices();
  TapedServices(const TapedServices&) = delete;
  TapedServices& operator=(const TapedServices&) = delete;

  /// Services for one tree, through these proxies.
  [[nodiscard]] executor::ExecutorServices services(const site::Site& site) const;

  /// Marks a step that ticks trees at `time` (recording), or checks the tape's next
  /// entry is that step (replaying).
  void begin_step(double time);
  /// The trees' results after a step: recorded, or checked.
  void end_step(const std::vector<executor::NodeStatus>& results);

  [[nodiscard]] Mode mode() const { return mode_; }
  /// From replay to live: the replayed trees go on in the real run.
  void go_live() { mode_ = Mode::kLive; }

  /// Replaying: the flag as it stands in the recorded run.
  [[nodiscard]] std::optional<executor::FlagRecord> replayed_flag(std::string_view flag) const;
  /// Replaying: a write the tape accepted, as the memory backend keeps it.
  void replayed_write(std::string_view flag, const executor::Value& value, std::string_view writer,
                      double sim_time);

  /// One call through a proxy, as the mode says: `real()` asks the real service,
  /// `key()` gives the call's arguments. Used by the proxies (tree_tape.cpp).
  template <typename Answer, typename Real, typename Key>
  Answer call(TapeEntry::Kind kind, const Key& key, const Real& real);
  [[nodiscard]] const site::Site* permissions() const { return permissions_; }

 private:
  /// The next entry, which must be of `kind` with `key`; TapeDiverged otherwise.
  const TapeEntry& expect(TapeEntry::Kind kind, const std::string& key);

  class Flags;
  class Machine;
  class Gate;

  Mode mode_;
  const TreeTape& tape_;
  TreeTape* recording_ = nullptr;
  const executor::MemoryGlobalBlackboard* memory_ = nullptr;  ///< recording: the run's flags
  /// Recording: each flag's version at the last step. Replaying: the flags as they
  /// stand in the recorded run.
  std::map<std::string, executor::FlagRecord, std::less<>> flags_seen_;
  std::size_t cursor_ = 0;
  const site::Site* permissions_;
  std::unique_ptr<Flags> flags_;
  std::vector<std::unique_ptr<Machine>> machines_;
  std::map<std::string, hal::Machine*> by_model_;
  std::unique_ptr<Gate> gate_;
};

}  // namespace tandem::rehearsal
