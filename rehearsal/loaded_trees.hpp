#pragma once
// The trees of a rehearsal loaded, each with the machine it drives, and the site's
// permissions with each machine writing what its own tree writes.

#include <memory>
#include <string>
#include <vector>

#include "executor/tree.hpp"
#include "rehearsal/rehearsal.hpp"

namespace tandem::rehearsal {

struct LoadedTree {
  std::string machine;
  std::unique_ptr<executor::Tree> tree;
};

struct LoadedTrees {
  std::vector<LoadedTree> trees;  ///< in the order given
  std::unique_ptr<site::Site> permissions;
};

/// Throws std::runtime_error naming a tree that does not load or whose machine cannot
/// be told.
[[nodiscard]] LoadedTrees load_trees(const site::Site& site, const std::vector<TreeSource>& trees);

}  // namespace tandem::rehearsal
