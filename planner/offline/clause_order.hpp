#pragma once
// The clauses of a reading in the order of the work, with their references resolved.
// Internal to the offline planner.

#include <vector>

#include "planner/offline/reading.hpp"

namespace tandem::planner::offline {

/// "it", "them", "the truck" (of several) name the machines spoken of last that can do
/// what the clause asks ("load it" is a truck, "return it to its initial pose" the
/// excavator), in the order written: resolved before the clauses are reordered.
void resolve_references(std::vector<Clause>& clauses, const site::Site& site);

/// The clauses in the order of the work: "before X, Y" and "Y before X" do Y first;
/// "after X, Y", "Y once X" and "Y when X" do X first. A subordinate clause that names
/// work a main clause also names ("before loading the truck, ...; then load it once")
/// only orders and is dropped; "until it has two buckets" gives its count to its main
/// clause; "once it is full", "when that is done" order and ask for nothing.
[[nodiscard]] std::vector<Clause> in_work_order(std::vector<Clause> clauses);

}  // namespace tandem::planner::offline
