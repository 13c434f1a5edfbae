#pragma once
// Loads behavior trees from XML: BehaviorTree.CPP v4 (`BTCPP_format="4"`, compact
// `<NodeName .../>`) and the v3 form ROS2-TMS for Construction writes
// (`main_tree_to_execute`, `<Action ID="...">`, `<Decorator ID="...">`,
// `<TreeNodesModel>`). Every problem is a located diagnostic (file:line, node path).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "executor/node_registry.hpp"
#include "executor/tree.hpp"

namespace tandem::executor {

struct Substitution {
  std::string pattern;  ///< glob over the node ID or its path ('*' any run)
  std::string node;     ///< "TestAction" or "TestAction:running_ticks=2,result=FAILURE"
};

struct LoadOptions {
  std::optional<Dialect> dialect;  ///< override the detected dialect
  std::string main_tree;           ///< override main_tree_to_execute
  std::vector<Substitution> substitutions;
  const NodeRegistry* registry = nullptr;  ///< builtin_registry() when null
};

struct TreeLoadResult {
  std::unique_ptr<Tree> tree;  ///< set when there were no errors
  std::vector<common::Diagnostic> diagnostics;
};

/// `file` names the text in diagnostics. The tree's context has no clock, observer
/// or services yet: set them before ticking.
[[nodiscard]] TreeLoadResult load_tree_xml(std::string_view xml, const std::string& file,
                                           const LoadOptions& options = {});
[[nodiscard]] TreeLoadResult load_tree_file(const std::filesystem::path& path,
                                            const LoadOptions& options = {});

/// The dialect a document is written in: BTCPP_format 4 is btcpp4; 3, or no format
/// with v3-style `<Action ID=...>` elements or a TreeNodesModel, is ros2-tms.
[[nodiscard]] Dialect detect_dialect(std::string_view xml);

}  // namespace tandem::executor
