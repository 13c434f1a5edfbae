#pragma once
// Small deliberate mistakes in a plan, as an LLM or a person makes them: a gate
// conjunct left out, an effect left out or written at the wrong moment, two steps of
// one machine swapped, a flag forgotten altogether. The differential test of the
// verifier against the twin (tandem bench --mutants) verifies and rehearses each: a
// mutant the verifier calls verified must be fine on the twin.

#include <string>
#include <vector>

#include "planner/sequence/action_sequence.hpp"

namespace tandem::planner {

struct Mutant {
  std::string description;  ///< "step 3: drop the gate conjunct SENSING_ARRIVAL_FLG==true"
  ActionSequence sequence;
};

/// Every mutant of an Action Sequence whose effects are explicit, in a fixed order:
/// each gate conjunct dropped, each effect dropped, each effect moved from on_done to
/// on_start or back, each pair of adjacent steps of one machine swapped, each flag
/// removed from every gate and write.
[[nodiscard]] std::vector<Mutant> mutants_of(const ActionSequence& sequence);

}  // namespace tandem::planner
