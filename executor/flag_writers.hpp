#pragma once
// Who may write which flag, from the trees themselves: a machine may write the flags
// its own tree writes, with the values it writes there. What a site's write rules
// still decide is the rest: default (sensing) flags belong to their owner, and writers
// without a tree (sensing, the operator) keep the rules the site gives them. So a plan
// may name its flags as it likes (DUMPTRUCK1_AT_LOADING_SITE_FLG), and a tree edited
// after compiling cannot write what its plan never did.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "site/site.hpp"

namespace tandem::executor {

class Tree;

/// What one tree writes to the Global Blackboard.
struct TreeFlagWrites {
  /// One rule per flag the tree writes by a literal name; `values` is unset when some
  /// write of it takes its value from the blackboard.
  std::vector<site::WriteRule> rules;
  /// Paths of writer nodes whose flag name comes from the blackboard (`{key}`): the
  /// flags they write cannot be known before the tree runs.
  std::vector<std::string> unnamed;
};

/// The flag writes of `tree`, as `writer`.
[[nodiscard]] TreeFlagWrites flag_writes(const Tree& tree, const std::string& writer);

/// The site with its write rules for the machines in `writes` replaced by what their
/// trees write. A machine with a writer node whose flag name is not literal keeps the
/// site's rules (nothing narrower can be said of it). Default-flag ownership is
/// unchanged: the site's owner alone writes a default flag.
[[nodiscard]] std::unique_ptr<site::Site> with_tree_writers(
    const site::Site& site, const std::map<std::string, TreeFlagWrites>& writes);

}  // namespace tandem::executor
