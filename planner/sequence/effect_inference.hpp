#pragma once
// Effects for sequences in the paper's exact format, which has no on_start/on_done:
// a generated flag's name and description say what state it stands for ("True when
// the excavator is in its initial pose"), and the steps that change that state are
// where the flag must be set or cleared. Every inferred effect is reported; a flag
// whose meaning cannot be read is an error, never a guess.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/sequence/action_sequence.hpp"
#include "site/site.hpp"

namespace tandem::planner {

/// The world state a generated flag stands for.
struct FlagMeaning {
  enum class Predicate {
    kInitialPose,  ///< excavator `machine` is in its initial pose
    kAt,           ///< `machine` stands at `place`
    kLeft,         ///< `machine` has left `place` and is not heading back to it
    kLoaded,       ///< dump truck `machine` carries a load
    kDumped,       ///< dump truck `machine` has dumped its load
    kExcavated,    ///< excavator `machine` has finished an excavate_and_release
    kLeveled,      ///< excavator `machine` has finished leveling
    kGathered,     ///< excavator `machine` has finished gathering
  };
  Predicate predicate = Predicate::kAt;
  std::string machine;
  std::string place;

  /// "dump_truck is at loading_site".
  [[nodiscard]] std::string phrase() const;
};

/// Reads a flag's meaning from its name and description. On failure returns nullopt
/// and sets `why_not` to what was missing or ambiguous.
[[nodiscard]] std::optional<FlagMeaning> read_flag_meaning(std::string_view flag,
                                                           std::string_view description,
                                                           const site::Site& site,
                                                           std::string& why_not);

struct InferredEffect {
  std::size_t step_index = 0;  ///< into ActionSequence::steps
  bool on_start = false;       ///< on_start, else on_done
  Effect effect;
};

/// Where `flag` (meaning `meaning`) must be set true and cleared, following the
/// steps in order: true when a step makes the state hold, false when one ends it.
[[nodiscard]] std::vector<InferredEffect> infer_effects(const ActionSequence& sequence,
                                                        const site::Site& site,
                                                        std::string_view flag,
                                                        const FlagMeaning& meaning);

}  // namespace tandem::planner
