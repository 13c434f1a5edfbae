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

/// The dialect a document is written in, and what said so.
struct DialectChoice {
  Dialect dialect = Dialect::kBtcpp4;
  std::string reason;  ///< "BTCPP_format=\"3\"", "<Action ID=...> at line 4", ...
};

/// BTCPP_format decides when present (4: btcpp4, else ros2-tms); otherwise a document
/// whose trees use v3-style `<Action ID=...>`, `<Condition ID=...>`, `<Decorator ID=...>`
/// or `<Control ID=...>` elements, or a node only BehaviorTree.CPP 3.x has (SubTreePlus,
/// BlackboardCheckInt/Double/String), is ros2-tms, and anything else btcpp4. A
/// TreeNodesModel decides nothing: Groot2 writes one in 4.x files too.
[[nodiscard]] DialectChoice choose_dialect(std::string_view xml);
[[nodiscard]] Dialect detect_dialect(std::string_view xml);

}  // namespace tandem::executor
